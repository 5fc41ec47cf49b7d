// Generated assemblies of 1,000 parts of every kind: complete plans from both engines that the
// exact replay accepts (the smaller sizes are in test_decompose).
#include <doctest/doctest.h>

#include "blockplan/generate.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/report.hpp"
#include "blockplan/schedule.hpp"
#include "blockplan/verify.hpp"
#include "plan_check.hpp"
#include "support.hpp"

namespace scale_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;

TEST_CASE("1,000-part generated assemblies plan completely on both engines and verify") {
  for (GeneratedKind kind : {GeneratedKind::module_grid, GeneratedKind::tower, GeneratedKind::bricks}) {
    const Case c = generate({kind, 1000, 1});
    const Assembly a = assembly_of(c);
    const LiaisonGraph graph = find_contacts(a);
    const auto exact = make_exact_engine(a);
    for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
      CAPTURE(c.name);
      CAPTURE(enum_name(engine));
      VoxelOptions voxel;
      const EngineSetup setup = make_engine(a, engine, voxel);
      PlanOptions o;
      EngineOptions o_engine;
      o_engine.kind = engine;
      const Plan plan = plan_blocking_reduction(a, graph, *setup.engine, o);
      test::expect_plan_verifies(a, graph, *exact, plan,
                                 test::scratch("scale_" + c.name + "_" + enum_name(engine)) / "plan.json");
    }
  }
}

TEST_CASE("a 1,000-part module grid: the makespan objective meets the lower bound on 2 and 3 robots") {
  const Assembly a = assembly_of(generate({GeneratedKind::module_grid, 1000, 1}));
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  for (int robots : {2, 3}) {
    CAPTURE(robots);
    PlanOptions o;
    o.objective = PlanObjective::makespan;
    o.makespan.robots = robots;
    const Plan plan = plan_blocking_reduction(a, graph, *exact, o);
    test::expect_plan_verifies(a, graph, *exact, plan,
                               test::scratch("scale_makespan_" + std::to_string(robots)) / "plan.json");
    CHECK(simulate_line(job_tree(plan), robots).makespan == makespan_lower_bound(a.parts.size(), robots));
  }
}

}  // namespace scale_tests
