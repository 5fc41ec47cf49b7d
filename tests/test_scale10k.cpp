// Large inputs: a generated 10,000-brick wall written to disk, loaded, planned on the voxel engine
// and replayed by verify, within the default memory budget (half the RAM); one part of a million
// triangles likewise. Its own meson test (suite slow), the longest one.
#include <doctest/doctest.h>
#include <sys/resource.h>

#include "blockplan/cases.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/verify.hpp"
#include "blockplan/voxel.hpp"
#include "plan_check.hpp"
#include "support.hpp"

namespace scale10k_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;

TEST_CASE("a 10,000-brick wall loads, plans completely and verifies") {
  const auto dir = test::scratch("scale10k");
  write_case(dir, generate({GeneratedKind::bricks, 10000, 1}));
  const Assembly a = load_assembly(dir);
  REQUIRE(a.parts.size() >= 9000);
  // plan_assembly's steps, with the contacts found once for the plan and its replay (40 s of the run)
  const LiaisonGraph graph = find_contacts(a);
  const PlanOptions options;
  const EngineOptions engine;
  const EngineSetup setup = make_engine(a, engine.kind, engine.voxel, engine.confirm_exact);
  const Plan plan = plan_blocking_reduction(a, graph, *setup.engine, options);
  test::expect_plan_verifies(a, graph, *make_exact_engine(a), plan, dir / "plan.json");
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peak_gib = static_cast<double>(usage.ru_maxrss) / (1024.0 * 1024.0);
  MESSAGE("peak memory " << peak_gib << " GiB, " << plan.validations << " removal checks, " << plan.validations_reused
                         << " reused, " << plan.digs << " DIGs");
  CHECK(peak_gib < static_cast<double>(default_memory_budget()) / double(1ull << 30));  // half the RAM
  CHECK(peak_gib < 3.0);  // measured 1.4 GiB (docs/benchmarks.md): a regression guard, not the budget
}

TEST_CASE("a part of a million triangles loads, plans and verifies") {
  const auto dir = test::scratch("million");
  // a cylinder of 250,000 sides (4 triangles each: two on the side, one per cap) on a plate
  const TriMesh peg = make_cylinder({0, 0, 5}, 10, 30, 250000);
  REQUIRE(peg.triangle_count() >= 1000000);
  write_assembly(dir, "million", Units::mm, {{"plate", make_box({-40, -40, 0}, {40, 40, 5})}, {"peg", peg}});
  const Assembly a = load_assembly(dir);
  CHECK(a.parts[1].mesh.triangle_count() >= 1000000);
  const Plan plan = plan_assembly(a, PlanOptions{});
  REQUIRE(plan.steps.size() == 1);
  CHECK(plan.steps[0].moving == std::vector<std::size_t>{1});
  CHECK(plan.steps[0].direction.z() > 0.99);  // straight up off the plate
  test::expect_plan_verifies(a, plan, dir / "plan.json");
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  MESSAGE("peak memory so far " << static_cast<double>(usage.ru_maxrss) / (1024.0 * 1024.0) << " GiB");
  CHECK(static_cast<double>(usage.ru_maxrss) * 1024.0 < static_cast<double>(default_memory_budget()));
}

}  // namespace scale10k_tests
