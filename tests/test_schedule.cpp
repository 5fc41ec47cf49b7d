// The assembly-line simulation on trees with known makespans, and the baselines' plans.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "blockplan/baselines.hpp"
#include "blockplan/cases.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/report.hpp"
#include "blockplan/schedule.hpp"
#include "blockplan/verify.hpp"
#include "plan_check.hpp"
#include "support.hpp"

namespace schedule_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;

namespace {

/// A chain: each node splits one part off the rest (n parts: n − 1 joins, one after the other).
JobTree chain(int parts) {
  JobTree t;
  // node 2k: {k..n−1}; its children: leaf 2k+1 and node 2k+2 (the last node is a leaf)
  for (int k = 0; k < parts - 1; ++k) {
    t.children.push_back({2 * k + 1, 2 * k + 2});
    t.children.push_back({});
  }
  t.children.push_back({});
  return t;
}

/// A balanced binary tree over 2^levels leaves, nodes in breadth-first order.
JobTree balanced(int levels) {
  JobTree t;
  const int internal = (1 << levels) - 1;
  for (int v = 0; v < 2 * internal + 1; ++v)
    t.children.push_back(v < internal ? std::vector<int>{2 * v + 1, 2 * v + 2} : std::vector<int>{});
  return t;
}

}  // namespace

TEST_CASE("a chain gives no speedup") {
  for (int robots : {1, 2, 3, 8}) {
    const Schedule s = simulate_line(chain(8), robots);
    CHECK(s.makespan == 7);
    CHECK(s.actions == 7);
  }
}

TEST_CASE("a balanced binary tree: 7 joins, 4 steps with two robots, 3 with four") {
  const JobTree t = balanced(3);
  CHECK(simulate_line(t, 1).makespan == 7);
  CHECK(simulate_line(t, 2).makespan == 4);
  CHECK(simulate_line(t, 4).makespan == 3);  // one step per level: a node is available the step after its children
  CHECK(simulate_line(t, 100).makespan == 3);
  const Schedule two = simulate_line(t, 2);
  CHECK(two.gantt.size() == 7);
  CHECK(two.gantt.front().node >= 3);  // deepest first
}

TEST_CASE("12 parts joined at one node: 11 actions, one robot per job") {
  JobTree t;
  t.children.push_back({});
  for (int k = 1; k <= 12; ++k) t.children[0].push_back(k), t.children.push_back({});
  const Schedule one = simulate_line(t, 1);
  CHECK(one.actions == 11);
  CHECK(one.makespan == 11);
  CHECK(simulate_line(t, 3).makespan == 11);
}

TEST_CASE("k-means: deterministic, and splits two far groups") {
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 5; ++k) points.emplace_back(k, 0, 0), points.emplace_back(100 + k, 0, 0);
  const std::vector<int> c = kmeans(points, 2);
  for (int k = 0; k < 5; ++k) {
    CHECK(c[2 * k] == c[0]);
    CHECK(c[2 * k + 1] == c[1]);
  }
  CHECK(c[0] != c[1]);
  CHECK(kmeans(points, 2) == c);
  CHECK(morato_cluster_count(7) == 2);
  CHECK(morato_cluster_count(11) == 3);
}

TEST_CASE("every method's plan of every shipped assembly verifies, in the same tree format") {
  std::vector<Case> shipped = products::all();
  for (const Case& c : fixtures::all())
    if (c.name != "sealed_box") shipped.push_back(c);
  for (const Case& c : shipped)
    for (PlanMethod method : {PlanMethod::blocking_reduction, PlanMethod::morato, PlanMethod::belhadj}) {
      CAPTURE(c.name);
      CAPTURE(enum_name(method));
      const Assembly a = assembly_of(c);
      PlanOptions o;
      o.method = method;
      const Plan plan = plan_assembly(a, o);
      CHECK(plan.method == enum_name(method));
      const auto file = test::scratch(std::string("method_") + enum_name(method) + "_" + c.name) / "plan.json";
      test::expect_plan_verifies(a, plan, file);
      const PlanTree tree = read_plan_tree(file);
      // one join per step, a joined unit one part
      CHECK(simulate_line(tree.jobs, 1).makespan == static_cast<int>(planned_assembly(plan, a).parts.size()) - 1);
    }
}

TEST_CASE("simulate and compare on the command line") {
  const std::string md = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  const auto dir = test::scratch("cli_compare");
  auto r = test::run_cli("plan " + md + " -q --out " + (dir / "plan.json").string(), "compare_plan");
  REQUIRE(r.exit_code == 0);
  r = test::run_cli("simulate " + (dir / "plan.json").string() + " --robots 1,2 --gantt", "simulate");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("makespan") != std::string::npos);
  CHECK(r.out.find("robot 2") != std::string::npos);
  // each robot count's row ends with the lower bound for the plan's 8 parts
  for (int k : {1, 2}) {
    std::istringstream lines(r.out);
    std::string line, last;
    bool found = false;
    while (std::getline(lines, line)) {
      std::istringstream words(line);
      std::string first;
      if (!(words >> first) || first != std::to_string(k) || line.find("robot ") != std::string::npos) continue;
      for (std::string w; words >> w;) last = w;
      found = true;
      break;
    }
    CAPTURE(k);
    REQUIRE(found);
    CHECK(last == std::to_string(makespan_lower_bound(8, k)));
  }
  r = test::run_cli(
      "compare " + md + " --robots 1,2,3 --csv " + (dir / "t.csv").string() + " --markdown " + (dir / "t.md").string(),
      "compare");
  CHECK(r.exit_code == 0);
  const std::string csv = test::read_text(dir / "t.csv");
  CHECK(csv.find("method,robots,makespan,speedup,seconds\n") == 0);
  // five methods and the lower bound × three robot counts
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 19);
  for (const char* m : {"blocking-reduction,2,", "blocking-reduction-paper-strict,3,", "morato,3,", "belhadj,1,",
                        "makespan,2,", "lower-bound,3,"})
    CHECK(csv.find(m) != std::string::npos);
  // the paper-strict rows are the strict plan's line
  r = test::run_cli("plan " + md + " -q --paper-strict --out " + (dir / "strict.json").string(), "compare_strict");
  REQUIRE(r.exit_code == 0);
  const PlanTree strict = read_plan_tree(dir / "strict.json");
  CHECK(strict.method == kPaperStrictMethod);
  for (int k = 1; k <= 3; ++k)
    CHECK(csv.find("blocking-reduction-paper-strict," + std::to_string(k) + "," +
                   std::to_string(simulate_line(strict.jobs, k).makespan) + ",") != std::string::npos);
  CHECK(test::read_text(dir / "t.md").find("| method | robots | makespan | speedup | seconds |") == 0);
}

}  // namespace schedule_tests
