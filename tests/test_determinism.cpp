// Determinism as a user meets it: `blockplan plan` on every shipped assembly, on both engines,
// writes the same plan.json (timings aside) for one and two threads and from run to run, and on
// the paper's two products the plan is the one recorded in tests/expected/, for the default
// (makespan) objective and for the paper's (a planner that is deterministic but wrong, or changed
// by accident, fails there). A deliberate change of plans rewrites those files:
// BLOCKPLAN_UPDATE_EXPECTED=1 meson test -C build determinism, then review the diff. Its own test,
// outside suite 'memory': it runs the CLI 82 times, which the sanitized pass has no need to repeat
// (the in-process thread-count test of test_decompose.cpp is there).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "blockplan/report.hpp"
#include "support.hpp"

namespace determinism_tests {  // the stages' tests share executables (tests/meson.build)

namespace fs = std::filesystem;

namespace {

/// A plan.json as what makes the plan: each step's moving set and direction (to 1e-6, so that a
/// last-bit difference of another compiler does not count), then the makespans.
std::string plan_digest(const fs::path& file) {
  std::string out;
  char line[160];
  auto fixed = [](double v) { return std::abs(v) < 5e-7 ? 0.0 : v; };
  for (const blockplan::PlanStep& step : blockplan::read_plan_steps(file)) {
    std::vector<std::string> moving = step.moving;
    std::sort(moving.begin(), moving.end());
    out += "{";
    for (std::size_t i = 0; i < moving.size(); ++i) out += (i ? ", " : "") + moving[i];
    std::snprintf(line, sizeof line, "} along (%.6f, %.6f, %.6f)\n", fixed(step.direction.x()),
                  fixed(step.direction.y()), fixed(step.direction.z()));
    out += line;
  }
  const nlohmann::json plan = nlohmann::json::parse(test::read_text(file));
  for (const auto& row : plan.at("schedule"))
    out += "makespan " + std::to_string(row.at("makespan").get<int>()) + " on " +
           std::to_string(row.at("robots").get<int>()) + " robots\n";
  return out;
}

/// CHECKs the digest of `file` against tests/expected/determinism/`name`, or writes it there when
/// BLOCKPLAN_UPDATE_EXPECTED is set.
void check_expected(const fs::path& file, const std::string& name) {
  const fs::path expected = fs::path(BLOCKPLAN_SOURCE_ROOT) / "tests" / "expected" / "determinism" / name;
  const std::string got = plan_digest(file);
  if (std::getenv("BLOCKPLAN_UPDATE_EXPECTED")) {
    fs::create_directories(expected.parent_path());
    std::ofstream(expected) << got;
    MESSAGE("wrote " << expected.string());
    return;
  }
  REQUIRE(fs::exists(expected));
  CHECK(got == test::read_text(expected));
}

}  // namespace

TEST_CASE(
    "every shipped assembly: byte-identical plan.json for 1 and 2 threads in two runs (timings aside); "
    "the products' plans as recorded") {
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
      // two runs apart (a race shows as a difference between them as readily as between two runs
      // of two threads), on 1 and 2 threads
      for (const char* threads : {"1", "2"}) {
        const fs::path out = dir / ("plan-" + std::to_string(texts.size()) + ".json");
        const auto r = test::run_cli(
            "plan " + assembly.string() + " -q --engine " + engine + " --threads " + threads + " --out " + out.string(),
            "determinism");
        REQUIRE(r.exit_code == 0);
        texts.push_back(text_without_timings(out));
      }
      const std::string name = assembly.filename().string();
      CHECK(texts[0] == texts[1]);
      if (name != "motor_driver" && name != "module_box") continue;
      check_expected(dir / "plan-0.json", name + "-" + engine + ".txt");  // the default: the makespan objective
      const fs::path paper = dir / "plan-paper.json";
      REQUIRE(test::run_cli(
                  "plan " + assembly.string() + " -q --objective paper --engine " + engine + " --out " + paper.string(),
                  "determinism")
                  .exit_code == 0);
      check_expected(paper, name + "-" + engine + "-paper.txt");
    }
  }
}

}  // namespace determinism_tests
