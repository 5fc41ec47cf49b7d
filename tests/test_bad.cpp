// The bad-input catalogue (tests/bad/<case>/case.json): every class of bad input gives its exit code
// and a one-line message with the expected words, never a crash. Repairable input (exit 0) warns.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "support.hpp"

namespace bad_tests {  // the stages' tests share executables (tests/meson.build)

namespace fs = std::filesystem;

namespace {

std::string substituted(std::string command, const fs::path& dir, const fs::path& tmp) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{dir}", dir.string()}, {"{tmp}", tmp.string()}})
    for (auto at = command.find(key); at != std::string::npos; at = command.find(key, at + value.size()))
      command.replace(at, key.size(), value);
  return command;
}

}  // namespace

TEST_CASE("every case of the bad-input catalogue exits with its code and names the problem in one line") {
  const fs::path catalogue = fs::path(BLOCKPLAN_SOURCE_ROOT) / "tests" / "bad";
  std::vector<fs::path> cases;
  for (const auto& entry : fs::directory_iterator(catalogue))
    if (entry.is_directory()) cases.push_back(entry.path());
  std::sort(cases.begin(), cases.end());
  REQUIRE(cases.size() >= 27);
  for (const fs::path& dir : cases) {
    const auto spec = nlohmann::json::parse(test::read_text(dir / "case.json"));
    const std::string name = dir.filename().string();
    CAPTURE(name);
    const auto tmp = test::scratch("bad_" + name);
    const auto r = test::run_cli(substituted(spec["command"].get<std::string>(), dir, tmp / "out"), "bad");
    CAPTURE(r.out);
    CAPTURE(r.err);
    const int code = spec["exit"].get<int>();
    CHECK(r.exit_code == code);
    // errors (2 and up) on stderr, "no" answers (1) and repair warnings (0) where they are printed
    const std::string& text = code >= 2 || code == 0 ? r.err : r.out;
    for (const auto& word : spec["words"]) CHECK(text.find(word.get<std::string>()) != std::string::npos);
    if (code >= 2) {
      // one line per fault (the catalogue says how many when a case has several), each in the format
      const auto lines = static_cast<long>(spec.value("lines", 1));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == lines);
      std::istringstream err(r.err);
      for (std::string line; std::getline(err, line);) CHECK(line.rfind("blockplan: ", 0) == 0);
    }
    CHECK(r.err.find("terminate called") == std::string::npos);
    CHECK(r.err.find("Segmentation") == std::string::npos);
  }
}

}  // namespace bad_tests
