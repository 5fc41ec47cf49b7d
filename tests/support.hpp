// Shared by the tests: scratch directories, running the CLI, small assemblies on disk.
#pragma once

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace test {

/// Marks a test case the sanitized pass leaves out (tests/meson.build): many sweeps' arithmetic,
/// which the sanitizers slow 10-20 times, over code that smaller cases beside it run instrumented.
inline const auto native_only = doctest::test_suite("native-only");

/// A small real-CAD case shipped with the tests (data/real-cad/NAME).
inline std::filesystem::path real_cad(const std::string& name) {
  return std::filesystem::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / name;
}

/// A fresh directory under the build tree's tmp, removed first if a previous run left it.
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(BLOCKPLAN_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct RunResult {
  int exit_code;
  std::string out, err;
};

/// True when a child's stderr shows LeakSanitizer's own tracer crashing during the exit-time leak
/// scan (google/sanitizers#1353): a fault of the sanitizer runtime under load, not a finding about
/// the program, which had already finished. Seen in 2 of 15 instrumented CI runs.
inline bool leak_scanner_crashed(const std::string& err) {
  return err.find("Tracer caught signal") != std::string::npos &&
         err.find("LeakSanitizer has encountered a fatal error") != std::string::npos;
}

/// Runs the blockplan executable with `args` (a shell word list), capturing both streams, in `cwd`
/// if one is given. A run whose only fault is the leak scanner's crash is run again (twice at
/// most), so that the flake neither fails a test nor switches off the leak check; any other
/// outcome is returned as it is.
inline RunResult run_cli(const std::string& args, const std::string& tag = "run",
                         const std::filesystem::path& cwd = {}) {
  const auto dir = std::filesystem::path(BLOCKPLAN_TEST_TMP) / "cli";
  std::filesystem::create_directories(dir);
  const auto out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const std::string command = (cwd.empty() ? std::string() : "cd '" + cwd.string() + "' && ") +
                              std::string(BLOCKPLAN_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
  RunResult result;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const int status = std::system(command.c_str());
    result = {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
    if (!leak_scanner_crashed(result.err)) break;
    MESSAGE("LeakSanitizer's tracer crashed after `blockplan " << args << "`; running it again");
  }
  return result;
}

}  // namespace test
