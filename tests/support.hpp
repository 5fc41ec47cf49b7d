// Shared by the tests: scratch directories, running the CLI, small assemblies on disk.
#pragma once

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace test {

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

/// Runs the blockplan executable with `args` (a shell word list), capturing both streams.
inline RunResult run_cli(const std::string& args, const std::string& tag = "run") {
  const auto dir = std::filesystem::path(BLOCKPLAN_TEST_TMP) / "cli";
  std::filesystem::create_directories(dir);
  const auto out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const std::string command = std::string(BLOCKPLAN_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

}  // namespace test
