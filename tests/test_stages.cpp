// The planner's decision points, each on a case built so the decision is known: the nuclei gap cut,
// each growth rule alone, the f_accept skip, the singles layer's order independence, and the two
// savings (DIG rows of the parent, remembered verdicts) against doing the work again.
#include <doctest/doctest.h>

#include "blockplan/cases.hpp"
#include "blockplan/part_set.hpp"
#include "repeated_pairs.hpp"
#include "stage_fixtures.hpp"
#include "stuck_cores.hpp"

namespace stages_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using namespace test;

namespace {

/// A plate with a cube on it, a cube on that cube, and a cube beside: the stack's lower cube leaves
/// only after the upper one.
Assembly stack() {
  return make_assembly("stack", Units::mm,
                       {{"plate", make_box({0, 0, -5}, {60, 60, 0})},
                        {"lower", make_box({5, 5, 0}, {15, 15, 10})},
                        {"upper", make_box({5, 5, 10}, {15, 15, 20})},
                        {"beside", make_box({40, 40, 0}, {50, 50, 10})}});
}

}  // namespace

TEST_CASE(
    "nuclei: the parts above the largest gap of the fitness scores; equal gaps cut at the first; no gap keeps all") {
  FitnessWeights volume_only;
  volume_only.contact_area = volume_only.liaisons = 0;
  {
    const Assembly a = boxes({20, 8, 7.6, 4, 3});  // p0 is the base
    LiaisonGraph g = graph_of(5);
    finish(g);
    // scores: 1, 0.857, 0.125, 0.053 → the largest gap lies after the second
    CHECK(find_nuclei(a, g, {0, 1, 2, 3, 4}, 0, volume_only) == std::vector<std::size_t>{1, 2});
    // without p2, the gap after p1 is the largest
    CHECK(find_nuclei(a, g, {0, 1, 3, 4}, 0, volume_only) == std::vector<std::size_t>{1});
  }
  {
    // contact areas 4, 3, 2, 1 (with the base): scores 1, 0.75, 0.5, 0.25, gaps equal → cut after the first
    FitnessWeights area_only;
    area_only.volume = area_only.liaisons = 0;
    const Assembly a = boxes({20, 5, 5, 5, 5});
    LiaisonGraph g = graph_of(5);
    for (std::size_t k = 1; k <= 4; ++k) touch(g, k, 0, {Z}, 5.0 - static_cast<double>(k));
    finish(g);
    CHECK(find_nuclei(a, g, {0, 1, 2, 3, 4}, 0, area_only) == std::vector<std::size_t>{1});
  }
  {
    // equal scores: every candidate, by index
    const Assembly a = boxes({20, 5, 5, 5});
    LiaisonGraph g = graph_of(4);
    finish(g);
    CHECK(find_nuclei(a, g, {0, 1, 2, 3}, 0, volume_only) == std::vector<std::size_t>{1, 2, 3});
  }
  {
    // liaisons only: p3 touches three parts, the others one each → p3 alone
    FitnessWeights liaisons_only;
    liaisons_only.volume = liaisons_only.contact_area = 0;
    const Assembly a = boxes({20, 5, 5, 5});
    LiaisonGraph g = graph_of(4);
    touch(g, 3, 0, {Z});
    touch(g, 3, 1, {X});
    touch(g, 3, 2, {Y});
    finish(g);
    CHECK(find_nuclei(a, g, {0, 1, 2, 3}, 0, liaisons_only) == std::vector<std::size_t>{3});
  }
}

TEST_CASE("growth: τ not rising accepts, τ rising rejects") {
  // p1 (nucleus) is blocked by its neighbour p2 (w = 0.5); p2 by nothing, or by p3 (w = 0.9)
  const Assembly a = boxes({20, 5, 5, 5});
  LiaisonGraph g = graph_of(4);
  touch(g, 0, 1, {Z});
  touch(g, 1, 2, {Z});
  touch(g, 0, 2, {Z});
  finish(g);
  CHECK(grow(a, g, dig_of(4, {{1, 2, 0.5}}), 0, {1}) == Sets{{1, 2}});            // τ 0.5 → 0
  CHECK(grow(a, g, dig_of(4, {{1, 2, 0.5}, {2, 3, 0.9}}), 0, {1}) == Sets{{1}});  // τ 0.5 → 0.9
  // equal τ joins (does not rise)
  CHECK(grow(a, g, dig_of(4, {{1, 2, 0.5}, {2, 3, 0.5}}), 0, {1}) == Sets{{1, 2}});
  // a part taken by an earlier nucleus is not grown into again, and is no nucleus of its own
  CHECK(grow(a, g, dig_of(4, {{1, 2, 0.5}}), 0, {1, 2}) == Sets{{1, 2}});
}

TEST_CASE("growth: a part that frees a locked set joins even if τ rises; one that would lock a free set never does") {
  const Assembly a = boxes({20, 5, 5, 5});
  {
    // p1 is locked: the base holds it on five sides and p2 on the sixth; with p2 it may go along +y
    LiaisonGraph g = graph_of(4);
    touch(g, 0, 1, {Z, -Z, X, -X, Y});
    touch(g, 2, 1, {-Y});
    finish(g);
    // p2 is blocked by p3 (τ rises from 0 to 0.9) and still joins
    CHECK(grow(a, g, dig_of(4, {{2, 3, 0.9}}), 0, {1}) == Sets{{1, 2}});
  }
  {
    // p1 is free (+z); p2 is held by the base on every side but one, which p1 covers: together locked
    LiaisonGraph g = graph_of(4);
    touch(g, 0, 1, {Z});
    touch(g, 0, 2, {-Z, X, -X, Y, -Y});
    touch(g, 1, 2, {-Z});
    finish(g);
    // p2 blocks p1 (w = 0.8): τ would fall from 0.8 to 0, but the set would be locked
    CHECK(grow(a, g, dig_of(4, {{1, 2, 0.8}}), 0, {1}) == Sets{{1}});
  }
}

TEST_CASE("growth: the lock tests remembered give the same sets, the same normals asked again answered from memory") {
  const Assembly a = boxes({20, 5, 5, 5});
  LiaisonGraph g = graph_of(4);
  touch(g, 0, 1, {Z, -Z, X, -X, Y});  // p1 locked until p2 joins (as above)
  touch(g, 2, 1, {-Y});
  touch(g, 0, 3, {Z, -Z, X, -X, Y});  // p3 the same, held alike by p2 on its sixth side
  touch(g, 2, 3, {-Y});
  finish(g);
  const auto dig = dig_of(4, {{2, 3, 0.9}});
  detail::LockMemo locks;
  for (const std::vector<std::size_t>& nuclei : {std::vector<std::size_t>{1}, {3}, {1, 3}, {3, 1}}) {
    const Sets fresh = grow(a, g, dig, 0, nuclei);
    CHECK(grow(a, g, dig, 0, nuclei, {false, &locks}) == fresh);
    CHECK(grow(a, g, dig, 0, nuclei, {true, &locks}) == grow(a, g, dig, 0, nuclei, {true}));
  }
  CHECK(locks.answered() > 0);
  CHECK(locks.answered() < locks.asked());
}

TEST_CASE("a LockMemo answers as freedom_type does, by the normals in their order, bit for bit") {
  const std::vector<std::vector<Eigen::Vector3d>> questions{
      {Z, -Z, X, -X, Y, -Y},                                     // boxed in: locked
      {Z, -Z, X, -X, Y},                                         // one way out: a ray
      {Z, X, -X},                                                // a fan
      {Z},                                                       // a cone
      {Eigen::Vector3d(1, 1, 1).normalized(), -Z, -X, -Y, Y, X}  // locked, tilted
  };
  detail::LockMemo memo;
  for (const auto& normals : questions) {
    const bool fresh = freedom_type(normals) == FreedomType::locked;
    CHECK(memo.locked(normals) == fresh);
    CHECK(memo.locked(normals) == fresh);
    std::vector<Eigen::Vector3d> reversed(normals.rbegin(), normals.rend());
    CHECK(memo.locked(reversed) == (freedom_type(reversed) == FreedomType::locked));
    CHECK(detail::locked_normals(normals, nullptr) == fresh);
  }
  CHECK(memo.locked(questions[0]));
  CHECK(!memo.locked(questions[1]));
  CHECK(memo.asked() == 3 * questions.size() + 2);
  // the second asking of each, and the last two; a reversed order is a question of its own, except
  // where reversing gives the same sequence (the single normal)
  CHECK(memo.answered() == questions.size() + 2 + 1);
}

TEST_CASE("same shapes (the search's twins, contact detection's repeated pairs): copies moved by a translation") {
  // boxes of 5, 5, 7 and 5 mm in a row (at x 0, 7, 14 and 23), and the first one turned a quarter
  // about z: the same box, but its vertices in another order from another corner
  Assembly a = boxes({5, 5, 7, 5});
  Part turned = a.parts[0];
  turned.name = "turned";
  const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (Eigen::Index v = 0; v < turned.mesh.vertex_count(); ++v)
    turned.mesh.vertices.row(v) =
        (quarter * turned.mesh.vertices.row(v).transpose()).transpose() + Eigen::RowVector3d(40, 0, 0);
  a.parts.push_back(turned);
  // a copy moved by a translation that is not a whole number, far out, as a tiling's are
  Part moved = a.parts[0];
  moved.mesh.vertices.rowwise() += Eigen::RowVector3d(0.1 + 1e-13, 1.0 / 3, 1e4 / 3);
  a.parts.push_back(moved);
  const std::vector<std::size_t> shape = detail::same_shape_as(a);
  CHECK(shape == std::vector<std::size_t>{0, 0, 2, 0, 4, 0});
}

TEST_CASE("growth: with lookahead a rejected neighbour joins with its own neighbour when the pair lowers τ") {
  // p1 blocked by p2 (0.5); p2 blocked by p3 (0.9): p2 alone raises τ to 0.9, p2 with p3 lowers it to 0
  const Assembly a = boxes({20, 5, 5, 5});
  LiaisonGraph g = graph_of(4);
  touch(g, 0, 1, {Z});
  touch(g, 1, 2, {Z});
  touch(g, 2, 3, {Z});
  finish(g);
  const auto dig = dig_of(4, {{1, 2, 0.5}, {2, 3, 0.9}});
  CHECK(grow(a, g, dig, 0, {1}) == Sets{{1}});
  CHECK(grow(a, g, dig, 0, {1}, {/*lookahead=*/true}) == Sets{{1, 2, 3}});
}

TEST_CASE("growth: the queue takes the most blocking neighbour first") {
  // p1 is blocked by p2 (0.3) and by p3 (0.6); p2 and p3 block each other (0.7) so only the first to
  // join keeps τ from rising: p3, the more blocking
  const Assembly a = boxes({20, 5, 5, 5});
  LiaisonGraph g = graph_of(4);
  touch(g, 0, 1, {Z});
  touch(g, 1, 2, {Z});
  touch(g, 1, 3, {Z});
  finish(g);
  const auto dig = dig_of(4, {{1, 2, 0.3}, {1, 3, 0.6}, {3, 2, 0.7}, {2, 3, 0.7}});
  // {1} τ 0.9; + p3: τ = 0.3 + 0.7 = 1.0 > 0.9, rejected; + p2: τ = 0.6 + 0.7 = 1.3, rejected
  CHECK(grow(a, g, dig, 0, {1}) == Sets{{1}});
  // with p3's row lighter, p3 joins first (τ 0.9 → 0.3 + 0.2), and then p2 (τ → 0)
  const auto lighter = dig_of(4, {{1, 2, 0.3}, {1, 3, 0.6}, {3, 2, 0.2}, {2, 3, 0.7}});
  CHECK(grow(a, g, lighter, 0, {1}) == Sets{{1, 2, 3}});
  // with p2 the more blocking, p2 comes first and raises τ (0.9 → 0.3 + 0.7): it stays out for good,
  // and p3 then joins (τ → 0.6 + 0.2): the order decides the set
  const auto p2_first = dig_of(4, {{1, 2, 0.6}, {1, 3, 0.3}, {3, 2, 0.2}, {2, 3, 0.7}});
  CHECK(grow(a, g, p2_first, 0, {1}) == Sets{{1, 3}});
}

TEST_CASE("f_accept: a set with τ above it is skipped unvalidated; at it, validated") {
  LayerBench s(stack());
  s.options.f_accept = 0.85;
  s.tau_value = 0.851;
  auto ctx = s.ctx();
  const detail::Layer skipped = detail::candidate_layer(ctx, s.node(), {{2}}, detail::empty_layer(s.node()));
  CHECK(skipped.empty());
  CHECK(s.cache.checks() == 0);
  s.tau_value = 0.85;
  const detail::Layer taken = detail::candidate_layer(ctx, s.node(), {{2}}, detail::empty_layer(s.node()));
  REQUIRE(taken.removals.size() == 1);
  CHECK(s.cache.checks() == 1);
  CHECK(taken.rest == std::vector<std::size_t>{0, 1, 3});
  // other methods validate whatever τ
  s.options.method = PlanMethod::belhadj;
  s.tau_value = 2;
  CHECK(detail::candidate_layer(ctx, s.node(), {{3}}, detail::empty_layer(s.node())).removals.size() == 1);
}

TEST_CASE("the singles layer: only parts that could leave the whole node join, so its order does not matter") {
  LayerBench s(stack());
  auto ctx = s.ctx();
  const std::vector<std::size_t> singles = detail::singles_order(ctx, s.node());
  CHECK(singles.back() == 0);  // the base last
  const detail::Layer layer = detail::singles_layer(ctx, s.node(), singles, detail::empty_layer(s.node()));
  // the lower cube could follow the upper one, but not leave the whole node: it waits for the next level
  std::vector<std::size_t> out;
  for (const auto& r : layer.removals) out.push_back(r.moving.front());
  std::sort(out.begin(), out.end());
  CHECK(out == std::vector<std::size_t>{2, 3});
  CHECK(layer.rest == std::vector<std::size_t>{0, 1});
  // each member leaves the node without the others having gone, in any order
  for (const auto& r : layer.removals) {
    RemovalRequest q;
    q.moving = r.moving;
    q.reference = {0, 1, 2, 3};
    q.reference.erase(std::find(q.reference.begin(), q.reference.end(), r.moving.front()));
    q.gravity = s.assembly.gravity;
    CHECK(check_removal(s.assembly, s.graph, *s.engine, q).removable());
  }
}

TEST_CASE("the last resort holds the one part left behind in a node of any size: the rest leaves it together") {
  // a bracket (a post, two arms out to x = 60 mm, the lower one 5 mm off the floor; the base: the
  // largest) holds a prop between its arms, and a block on the floor stands against both: the prop
  // and the block slide off along +x together. Alone the bracket tips over its post.
  const TriMesh bracket = make_cell_solid({0, 10, 40, 60}, {0, 20}, {0, 5, 10, 40, 50},
                                          [](int i, int, int k) { return i == 0 || k == 1 || k == 3; });
  LayerBench s(make_assembly("bracket", Units::mm,
                             {{"bracket", bracket},
                              {"prop", make_box({40, 0, 10}, {60, 20, 40})},
                              {"block", make_box({60, 0, 0}, {80, 20, 40})}}));
  REQUIRE(s.node().base == 0);
  RemovalRequest both;
  both.moving = {1, 2};
  both.reference = {0};
  both.gravity = s.assembly.gravity;
  CHECK(check_removal(s.assembly, s.graph, *s.engine, both).verdict == RemovalVerdict::unstable);
  auto ctx = s.ctx();
  const detail::Layer layer = detail::held_part_layer(ctx, s.node(), detail::empty_layer(s.node()));
  REQUIRE(layer.removals.size() == 1);
  CHECK(layer.removals[0].moving == std::vector<std::size_t>{1, 2});
  CHECK(layer.removals[0].held_part == 0);  // the base, tried first
  CHECK(layer.rest == std::vector<std::size_t>{0});
}

TEST_CASE("the savings change nothing: parent DIG rows and remembered verdicts against recomputing them") {
  std::vector<Case> cases{products::motor_driver(), products::module_box()};
  for (const Case& c : fixtures::all())
    if (c.name != "sealed_box") cases.push_back(c);
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const Assembly a = assembly_of(c);
    auto plan = [&](bool digs, bool verdicts) {
      PlanOptions o;
      o.reuse_digs = digs;
      o.reuse_verdicts = verdicts;
      EngineOptions e;
      e.kind = EngineKind::exact;
      return plan_assembly(a, o, e);
    };
    const Plan both = plan(true, true), no_digs = plan(false, true), no_verdicts = plan(true, false);
    for (const Plan* other : {&no_digs, &no_verdicts}) {
      REQUIRE(other->steps.size() == both.steps.size());
      for (std::size_t k = 0; k < both.steps.size(); ++k) {
        CHECK(other->steps[k].moving == both.steps[k].moving);
        CHECK((other->steps[k].direction - both.steps[k].direction).norm() == 0);
        CHECK(other->steps[k].parent == both.steps[k].parent);
      }
      REQUIRE(other->nodes.size() == both.nodes.size());
      for (std::size_t k = 0; k < both.nodes.size(); ++k) {
        CHECK(other->nodes[k].parts == both.nodes[k].parts);
        CHECK(other->nodes[k].tau == both.nodes[k].tau);
      }
    }
    // every DIG computed afresh: one per node split; every verdict checked again: one check each
    std::size_t splits = 0;
    for (const TreeNode& n : both.nodes) splits += !n.leaf() && !n.children.empty();
    CHECK(no_digs.digs == splits);
    CHECK(both.digs <= no_digs.digs);
    CHECK(no_verdicts.validations_reused == 0);
    CHECK(no_verdicts.validations == both.validations + both.validations_reused);
  }
}

TEST_CASE(
    "stuck cores: stuck pairs are the cores, those sharing a part one unit; else the node less what it needs not") {
  // a chain 0 - 1 - 2 - 3 - 4 of touching parts; which sets are stuck is the test's to say
  LiaisonGraph chain;
  chain.part_count = 5;
  for (std::size_t k = 0; k + 1 < 5; ++k) chain.contacts.push_back({k, k + 1, 1.0, {}, Eigen::Vector3d::Zero()});
  index_contacts(chain);
  const std::vector<std::size_t> node{0, 1, 2, 3, 4};
  using Sets = std::vector<std::vector<std::size_t>>;
  auto stuck_if = [](Sets stuck_sets) {
    return [stuck_sets](const std::vector<std::size_t>& parts) {
      return std::find(stuck_sets.begin(), stuck_sets.end(), parts) != stuck_sets.end();
    };
  };
  // two stuck pairs apart: two units; two sharing part 1: one
  CHECK(detail::stuck_units(node, chain, stuck_if({{0, 1}, {3, 4}, node})) == Sets{{0, 1}, {3, 4}});
  CHECK(detail::stuck_units(node, chain, stuck_if({{0, 1}, {1, 2}, node})) == Sets{{0, 1, 2}});
  // no stuck pair: the node less each part it stays stuck without; what is left needs every part
  const std::vector<std::size_t> need{1, 3, 4};
  const detail::StuckTest holds_need = [&](const std::vector<std::size_t>& p) {
    return std::includes(p.begin(), p.end(), need.begin(), need.end());
  };
  const Sets core = detail::stuck_units(node, chain, holds_need);
  REQUIRE(core == Sets{need});
  for (std::size_t p : core.front()) CHECK_FALSE(holds_need(without(core.front(), {p})));  // minimal
  // a node that is not stuck after all has no core
  CHECK(detail::stuck_units(node, chain, stuck_if({})).empty());
}

}  // namespace stages_tests
