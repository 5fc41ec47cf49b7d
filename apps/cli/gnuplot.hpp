// Plots through gnuplot (a well-kept tool, installed by scripts/bootstrap): the data goes to a file
// beside the picture, the script to gnuplot's standard input.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "blockplan/error.hpp"

namespace blockplan::cli {

/// Text as a gnuplot single-quoted string: a quote inside is doubled, nothing else is special
/// there (names with apostrophes, `%`, `$` or backslashes are labels, not syntax).
inline std::string gnuplot_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c == '\n' ? ' ' : c);
  return out + "'";
}

/// A tic label: gnuplot reads the labels of `set xtics ("label" position, …)` as format strings, so
/// a `%` in a name (`Ring 50%`) must be doubled, then quoted.
inline std::string gnuplot_tic_label(const std::string& text) {
  std::string escaped;
  for (char c : text) escaped += c == '%' ? std::string("%%") : std::string(1, c);
  return gnuplot_quoted(escaped);
}

/// Writes `data` to <png>.dat and runs `script` (which reads the data file as '$DATA' and writes
/// to '$PNG', both substituted here, quoted: a path may hold an apostrophe) through gnuplot. Throws Error(internal)
/// when gnuplot is missing or fails.
inline void plot_png(const std::filesystem::path& png, const std::string& data, std::string script) {
  const std::filesystem::path dat = png.string() + ".dat";
  {
    std::ofstream out(dat);
    BP_CHECK(out.good(), input, "cannot write " << dat.string());
    out << data;
  }
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"'$DATA'", gnuplot_quoted(dat.string())},
                                   {"'$PNG'", gnuplot_quoted(png.string())}})
    for (std::size_t at = script.find(key); at != std::string::npos; at = script.find(key, at + value.size()))
      script.replace(at, key.size(), value);
  FILE* pipe = popen("gnuplot 2>&1", "w");
  BP_CHECK(pipe, internal, "cannot start gnuplot (scripts/bootstrap installs it)");
  std::fputs(script.c_str(), pipe);
  const int status = pclose(pipe);
  BP_CHECK(status == 0, internal,
           "gnuplot failed on " << png.string() << " (is it installed? scripts/bootstrap installs it)");
}

}  // namespace blockplan::cli
