// Determinism as a user meets it: `blockplan plan` on every shipped assembly, on both engines,
// writes the same plan.json (timings aside) for one and two threads and from run to run. Its own
// test, outside suite 'memory': it runs the CLI 78 times, which the sanitized pass has no need to
// repeat (the in-process thread-count test of test_decompose.cpp is there).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

namespace fs = std::filesystem;

TEST_CASE("every shipped assembly: byte-identical plan.json for 1 and 2 threads and across runs (timings aside)") {
  const fs::path data = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data";
  std::vector<fs::path> shipped{data / "motor_driver", data / "module_box"};
  for (const auto& entry : fs::directory_iterator(data / "fixtures"))
    if (entry.is_directory() && entry.path().filename() != "sealed_box") shipped.push_back(entry.path());
  std::sort(shipped.begin() + 2, shipped.end());
  shipped.push_back(data / "real-cad" / "as1" / "as1_pe_203.stp");  // its bolts rest on tilted hull faces
  // the file's text with its timings block cut out (a top-level member: from its key to its brace)
  auto text_without_timings = [](const fs::path& file) {
    std::string text = test::read_text(file);
    const auto at = text.find("\n  \"timings\": {");
    REQUIRE(at != std::string::npos);
    const auto end = text.find("\n  }", at);
    REQUIRE(end != std::string::npos);
    text.erase(at, end + 4 - at);
    REQUIRE(text.find("\"tree\"") != std::string::npos);
    return text;
  };
  const auto dir = test::scratch("determinism");
  for (const fs::path& assembly : shipped) {
    CAPTURE(assembly.string());
    for (const char* engine : {"voxel", "exact"}) {
      CAPTURE(engine);
      std::vector<std::string> texts;
      for (const char* threads : {"1", "2", "2"}) {
        const fs::path out = dir / ("plan-" + std::to_string(texts.size()) + ".json");
        const auto r = test::run_cli(
            "plan " + assembly.string() + " -q --engine " + engine + " --threads " + threads + " --out " + out.string(),
            "determinism");
        REQUIRE(r.exit_code == 0);
        texts.push_back(text_without_timings(out));
      }
      CHECK(texts[0] == texts[1]);  // 1 and 2 threads
      CHECK(texts[1] == texts[2]);  // runs
    }
  }
}
