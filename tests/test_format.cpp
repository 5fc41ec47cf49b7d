// The sources keep the house style: every C++ file under engine/, include/, apps/ and tests/ is as
// clang-format (with the repository's .clang-format) would write it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

namespace fs = std::filesystem;

TEST_CASE("every C++ source is formatted as .clang-format says (clang-format --dry-run --Werror)") {
  const fs::path root = BLOCKPLAN_SOURCE_ROOT;
  REQUIRE(fs::exists(root / ".clang-format"));
  REQUIRE_MESSAGE(std::system("clang-format --version > /dev/null 2>&1") == 0,
                  "clang-format is not installed (scripts/bootstrap installs it)");
  std::vector<fs::path> sources;
  for (const char* dir : {"engine", "include", "apps", "tests"})
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      const auto ext = entry.path().extension();
      if (entry.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) sources.push_back(entry.path());
    }
  std::sort(sources.begin(), sources.end());
  REQUIRE(sources.size() > 100);
  const auto log = test::scratch("format") / "clang-format.txt";
  for (const fs::path& source : sources) {
    CAPTURE(source.string());
    const std::string command =
        "clang-format --style=file --dry-run --Werror '" + source.string() + "' > '" + log.string() + "' 2>&1";
    const bool clean = std::system(command.c_str()) == 0;
    const std::string complaint = clean ? "" : test::read_text(log);
    INFO(complaint);
    CHECK_MESSAGE(clean, "run clang-format -i on it");
  }
}
