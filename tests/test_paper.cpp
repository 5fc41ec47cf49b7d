// The paper as written (docs/PAPER.md): each sentence of §III-D that admits another reading, on a case
// built so that the other reading changes the outcome, the paper's asserted (the planner follows
// it in both modes); --paper-strict (PlanOptions::paper_strict) plans of both products verified
// under the paper's stability rule; where the paper's rules have no answer, exit 4 naming the
// subassembly.
#include <doctest/doctest.h>

#include <omp.h>
#include <sstream>

#include <cctype>
#include <nlohmann/json.hpp>

#include "blockplan/cases.hpp"
#include "blockplan/error.hpp"
#include "blockplan/report.hpp"
#include "blockplan/verify.hpp"
#include "plan_check.hpp"
#include "stage_fixtures.hpp"
#include "support.hpp"

namespace paper_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using namespace test;

namespace {

/// Two cubes stacked in a 10 mm square pocket of a block, face to face with its walls: the lower
/// cube is locked until the upper one has gone.
Assembly pocket_stack() {
  return make_assembly("pocket_stack", Units::mm,
                       {{"block", make_cell_solid({0, 10, 20, 30}, {0, 10, 20, 30}, {0, 10, 30},
                                                  [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 1); })},
                        {"lower", make_box({10, 10, 10}, {20, 20, 20})},
                        {"upper", make_box({10, 10, 20}, {20, 20, 30})}});
}

}  // namespace

TEST_CASE("item 1: candidate sets are validated freest first (lowest τ_S), which changes the layer") {
  // the order the nuclei grew in puts the lower cube first (τ 0.6), the upper second (τ 0.1)
  const std::vector<std::vector<std::size_t>> sets{{1}, {2}};
  for (const bool strict : {false, true}) {
    CAPTURE(strict);
    LayerBench s(pocket_stack());
    s.options.paper_strict = strict;
    s.taus = {{{1}, 0.6}, {{2}, 0.1}};
    auto ctx = s.ctx();
    const detail::Layer layer = detail::candidate_layer(ctx, s.node(), sets, detail::empty_layer(s.node()));
    // the upper cube first, and then the lower one is free: both in the layer
    CHECK(moved(layer) == Sets{{2}, {1}});
    CHECK(layer.rest == std::vector<std::size_t>{0});
  }
  // in the order given (as the baselines validate theirs) the lower cube is tried first, still
  // locked under the upper one: the upper alone leaves, the lower waits a level
  LayerBench s(pocket_stack());
  s.options.method = PlanMethod::belhadj;
  auto ctx = s.ctx();
  const detail::Layer given = detail::candidate_layer(ctx, s.node(), sets, detail::empty_layer(s.node()));
  CHECK(moved(given) == Sets{{2}});
  CHECK(given.rest == std::vector<std::size_t>{0, 1});
}

TEST_CASE("item 2: the growth queue is keyed by how much each neighbour blocks the nucleus part, not the set") {
  // nucleus N = p1 on the base p0; N's neighbours A = p2 and C = p4; A's neighbour B = p3
  const Assembly a = boxes({20, 5, 5, 5, 5});
  LiaisonGraph g = graph_of(5);
  for (std::size_t k = 1; k <= 4; ++k) touch(g, 0, k, {Z});
  touch(g, 1, 2, {Z});
  touch(g, 1, 4, {Z});
  touch(g, 2, 3, {Z});
  finish(g);
  const auto dig =
      dig_of(5, {{1, 2, 0.6}, {1, 4, 0.2}, {1, 0, 0.1}, {2, 3, 0.5}, {3, 4, 0.4}, {4, 0, 0.1}, {4, 3, 0.3}});
  // {N} τ 0.9; A (key w_NA = 0.6) joins: τ 0.8. Then B is queued beside C. Keyed by the nucleus
  // (w_NB = 0 against w_NC = 0.2), C comes first and raises τ (0.8 → 1.0): it stays out, and B joins
  // after it. Keyed by how much each blocks the set when queued (w_NB + w_AB = 0.5), B would come
  // first and join (τ 0.7), and C after it would join too (τ 0.2): {1, 2, 3, 4}.
  CHECK(grow(a, g, dig, 0, {1}) == Sets{{1, 2, 3}});
}

TEST_CASE("item 3: a part evaluated for one nucleus is not evaluated again for the next") {
  // nuclei N1 = p1 and N2 = p2 both touch P = p3; P's row: 0.3 on the base
  const Assembly a = boxes({20, 5, 5, 5});
  LiaisonGraph g = graph_of(4);
  for (std::size_t k = 1; k <= 3; ++k) touch(g, 0, k, {Z});
  touch(g, 1, 3, {Z});
  touch(g, 2, 3, {Z});
  finish(g);
  const auto dig = dig_of(4, {{1, 3, 0.1}, {2, 3, 0.5}, {3, 0, 0.3}});
  // for N1, P raises τ (0.1 → 0.3): rejected. For N2, P would lower it (0.5 → 0.3), but it was
  // evaluated ("parts that have neither been evaluated nor assigned"): it stays with the base in
  // the remainder. Evaluated afresh for each nucleus, it would join N2: {{1}, {2, 3}}.
  CHECK(grow(a, g, dig, 0, {1, 2}) == Sets{{1}, {2}});
  // with N2 first, P joins it (τ 0.5 → 0.3), and N1, a neighbour of P not yet taken, then joins
  // them (τ stays 0.3): the paper's reading makes the sets depend on the nuclei's order
  CHECK(grow(a, g, dig, 0, {2, 1}) == Sets{{1, 2, 3}});
}

TEST_CASE("item 4: τ_S is taken over the level's subassembly: the base and the other sets count, parts gone do not") {
  // the node is p0..p3 of five parts; p4 has left at an earlier level
  const auto dig = dig_of(5, {{1, 0, 0.2}, {1, 2, 0.3}, {1, 4, 0.7}, {2, 1, 0.1}, {2, 3, 0.05}});
  const detail::NodeDig node(dig, {0, 1, 2, 3}, 5);
  CHECK(node.tau({1}) == doctest::Approx(0.5));          // the base and p2, not p4
  CHECK(node.tau({1, 2}) == doctest::Approx(0.25));      // the set's own columns left out
  CHECK(node.tau({2, 3}) == doctest::Approx(0.1));       // p2 blocked by p1, outside the set
  const detail::NodeDig whole(dig, {0, 1, 2, 3, 4}, 5);  // at the root: the entire assembly
  CHECK(whole.tau({1}) == doctest::Approx(1.2));
}

TEST_CASE("the strict plans of both products verify under the paper's stability rule, with no extension used") {
  for (const Case& c : {products::motor_driver(), products::module_box()}) {
    const Assembly a = assembly_of(c);
    for (const EngineKind kind : {EngineKind::exact, EngineKind::voxel}) {
      CAPTURE(c.name);
      CAPTURE(enum_name(kind));
      PlanOptions o;
      o.paper_strict = true;
      EngineOptions e;
      e.kind = kind;
      const Plan plan = plan_assembly(a, o, e);
      CHECK(plan.method == std::string(kPaperStrictMethod));
      REQUIRE(plan.steps.size() == a.parts.size() - 1);
      const LiaisonGraph graph = find_contacts(a);
      const auto exact = make_exact_engine(a);
      expect_plan_verifies(a, graph, *exact, plan, scratch("paper_" + c.name + "_" + enum_name(kind)) / "plan.json");
      RemovalOptions strict;
      strict.stability = StabilityRule::strict;
      const Verdict v = verify_plan(a, graph, *exact, plan_steps(a, plan), strict);
      CAPTURE(v.reason);
      CHECK(v.valid);
      for (const RemovalStep& step : plan.steps) {
        CHECK_FALSE(step.held);
        // the base of the subassembly a set leaves never moves
        const std::vector<std::size_t>& parent = plan.nodes[static_cast<std::size_t>(step.parent)].parts;
        const std::size_t base = a.base_part(parent);
        CHECK(std::find(step.moving.begin(), step.moving.end(), base) == step.moving.end());
      }
      // a layer of single parts holds one: the fallback is one single-part removal
      for (const TreeNode& n : plan.nodes) {
        std::size_t singles = 0;
        for (int child : n.children)
          singles += !plan.nodes[static_cast<std::size_t>(child)].remainder &&
                     plan.nodes[static_cast<std::size_t>(child)].parts.size() == 1;
        if (singles > 1) {
          // then every single of the layer was a grown set (a nucleus alone), validated by τ: the
          // steps leave in rising τ
          double last = -1;
          for (int child : n.children) {
            const TreeNode& k = plan.nodes[static_cast<std::size_t>(child)];
            if (k.remainder) continue;
            CHECK(k.tau >= last - 1e-12);
            last = k.tau;
          }
        }
      }
    }
  }
}

TEST_CASE("strict plans are the same on one and two threads") {
  const Assembly a = assembly_of(products::module_box());
  PlanOptions o;
  o.paper_strict = true;
  // the tree and the steps as plan.json writes them, its timings aside
  auto text = [&] {
    nlohmann::json j = nlohmann::json::parse(plan_json(a, plan_assembly(a, o)));
    j.erase("timings");
    return j.dump();
  };
  omp_set_num_threads(1);
  const std::string one = text();
  omp_set_num_threads(2);
  const std::string two = text();
  CHECK(one == two);
}

TEST_CASE("where the paper's rules have no answer: exit 4 naming the subassembly; what strict cannot combine with") {
  // the cube frame: every part locked alone, it comes apart only by sets of the directional blocking
  // graphs, which the paper does not have
  const std::string frame = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/real-cad/cube-frame";
  const auto r = run_cli("plan " + frame + " --paper-strict --engine exact -q", "paper_frame");
  CHECK(r.exit_code == 4);
  // one short line for the stuck core the paper's rules leave (strict implies --stuck fail), one
  // that counts them
  CHECK(r.err.rfind("blockplan: infeasible: by the paper's rules (--paper-strict), {", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) CHECK(line.size() < 200);
  // compare gives the strict method a row without a plan, and says why; the others plan (the default
  // by the blocking-graph sets)
  const auto csv = scratch("paper_compare") / "frame.csv";
  const auto c = run_cli("compare " + frame + " --engine exact --robots 2 --csv " + csv.string(), "paper_compare");
  CHECK(c.exit_code == 0);
  CHECK(c.out.find("no plan: blocking-reduction-paper-strict: by the paper's rules (--paper-strict), {") !=
        std::string::npos);
  const std::string rows = read_text(csv);
  CHECK(rows.find("blocking-reduction-paper-strict,2,,,") != std::string::npos);
  for (const std::string m : {"\nblocking-reduction,2,", "\nmorato,2,", "\nbelhadj,2,"}) {
    CAPTURE(m);
    const auto at = rows.find(m);
    REQUIRE(at != std::string::npos);
    CHECK(std::isdigit(static_cast<unsigned char>(rows[at + m.size()])));  // a makespan
  }
  const std::string md = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  CHECK(run_cli("plan " + md + " --paper-strict --lookahead -q", "paper_lookahead").exit_code == 2);
  CHECK(run_cli("plan " + md + " --paper-strict --method morato -q", "paper_morato").exit_code == 2);
  PlanOptions o;
  o.paper_strict = true;
  o.method = PlanMethod::belhadj;
  const Assembly a = assembly_of(products::motor_driver());
  CHECK_THROWS_WITH_AS(plan_assembly(a, o), doctest::Contains("it does not apply to --method belhadj"), Error);
}

}  // namespace paper_tests
