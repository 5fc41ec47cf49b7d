// The whole pipeline on random small assemblies (random_assembly.hpp): the invariants of
// pipeline_check.hpp on a few hundred seeds. A failing seed is reproduced with
//   blockplan generate random --seed S --out DIR && blockplan plan DIR
// BLOCKPLAN_PROPERTY_SEEDS=N runs seeds 1..N instead (longer hunts); BLOCKPLAN_PROPERTY_VERBOSE=1
// prints each seed's outcome, time and first refusal.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>

#include "pipeline_check.hpp"

namespace pipeline_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;

namespace {

int seed_count() {
  const char* env = std::getenv("BLOCKPLAN_PROPERTY_SEEDS");
  return env ? std::atoi(env) : 200;
}

}  // namespace

TEST_CASE("random assemblies: every plan verifies, every refusal says why, engines and thread counts agree") {
  const int seeds = seed_count();
  const bool verbose = std::getenv("BLOCKPLAN_PROPERTY_VERBOSE") != nullptr;
  std::map<std::string, int> outcomes;
  int failed = 0, held = 0, turned = 0, disputed = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RandomAssembly r = random_assembly(static_cast<std::uint64_t>(seed));
    const auto start = std::chrono::steady_clock::now();
    const test::PipelineOutcome o = test::check_pipeline(r);
    if (verbose)
      std::cout << "seed " << seed << " "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s: load "
                << o.load << ", voxel " << o.voxel << ", exact " << o.exact << ": " << o.message << "\n  "
                << r.assembly.description << "\n";
    ++outcomes[o.load == "ok" ? "voxel " + o.voxel + ", exact " + o.exact : "load " + o.load];
    held += o.held_steps > 0, turned += o.reoriented_steps > 0;
    if (!o.second_opinions.empty()) {
      ++disputed;
      for (const std::string& line : o.second_opinions)
        MESSAGE("seed " << seed << ": second opinion: " << line << "\n  " << r.assembly.description);
    }
    if (!o.ok()) {
      ++failed;
      for (const std::string& v : o.violations)
        MESSAGE("seed " << seed << ": " << v << "\n  " << r.assembly.description);
    }
  }
  for (const auto& [outcome, count] : outcomes) std::cout << count << " × " << outcome << "\n";
  std::cout << held << " with a part held, " << turned << " with a subassembly turned over, " << disputed
            << " where the sampled sweep disputes a step (docs/guide.md, \"Planning real CAD\")\n";
  CHECK(failed == 0);
  // the generator must keep producing every kind of answer, or the test no longer tests them
  if (seeds >= 200) {
    CHECK(outcomes["voxel planned, exact planned"] >= seeds / 2);
    CHECK(outcomes["load input error"] >= seeds / 10);
    CHECK(outcomes["voxel planned, joined, exact planned, joined"] >= seeds / 20);
    CHECK(turned >= 1);  // held steps are rarer; test_planning replays one in memory
  }
}

TEST_CASE("random assemblies with their first two parts joined rigid: the same invariants hold") {
  // the joined part may overlap within (the first two parts are often placed into each other),
  // touch nothing of its own, carry joints: every plan still verifies on both engines and thread counts
  const int seeds = std::min(seed_count(), 100);
  int failed = 0, planned = 0, rescued = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RandomAssembly r = random_assembly(static_cast<std::uint64_t>(seed));
    if (r.assembly.parts.size() < 3) continue;
    LoadOptions load;
    load.rigid = {{"joined", {r.assembly.parts[0].name, r.assembly.parts[1].name}, "--rigid"}};
    const test::PipelineOutcome o = test::check_pipeline(r, 2, 0, load);
    planned += o.voxel.rfind("planned", 0) == 0;
    if (o.load == "ok" && r.overlaps()) {  // loaded joined: was it refused apart (an overlap within)?
      try {
        assembly_of(r.assembly);
      } catch (const Error&) {
        ++rescued;
      }
    }
    if (!o.ok()) {
      ++failed;
      for (const std::string& v : o.violations)
        MESSAGE("seed " << seed << " (joined): " << v << "\n  " << r.assembly.description);
    }
  }
  std::cout << "joined: " << planned << " planned, " << rescued << " refused apart and loaded joined\n";
  CHECK(failed == 0);
  if (seeds >= 100) {
    CHECK(planned >= seeds / 4);
    CHECK(rescued >= 1);
  }
}

TEST_CASE("random assemblies: the same seed or bytes give the same assembly; the empty input is one too") {
  const RandomAssembly a = random_assembly(7), b = random_assembly(7), c = random_assembly(8);
  REQUIRE(a.assembly.parts.size() == b.assembly.parts.size());
  for (std::size_t k = 0; k < a.assembly.parts.size(); ++k) {
    CHECK(a.assembly.parts[k].name == b.assembly.parts[k].name);
    CHECK(a.assembly.parts[k].mesh.vertices == b.assembly.parts[k].mesh.vertices);
  }
  CHECK(a.assembly.description != c.assembly.description);
  const RandomAssembly empty = random_assembly(nullptr, 0);
  CHECK(empty.assembly.parts.size() == 1);
  CHECK(test::check_pipeline(empty).ok());
}

}  // namespace pipeline_tests
