// Planning what real CAD exports hold: sliding fits tighter than a voxel, parts locked alone that
// leave in groups, a real pump end to end.
#include <doctest/doctest.h>
#include <omp.h>

#include <Eigen/Geometry>
#include <set>

#include "blockplan/blocking_groups.hpp"
#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/voxel.hpp"
#include "plan_check.hpp"
#include "support.hpp"

namespace planning_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
namespace fs = std::filesystem;
using Eigen::Vector3d;
using test::real_cad;

namespace {

const Vector3d kBore = Vector3d(1, -1, 0).normalized();

/// A 40 mm block lying on the floor with a 10 mm bore through it (40 mm long) along the diagonal
/// (1, −1, 0)/√2 (kBore), and a 60 mm shaft `clearance` thinner in radius in it, touching it all round: it
/// slides out along the bore. Along a diagonal the voxels of the shaft's skin and of the bore's,
/// neighbours, meet as soon as the shaft moves.
Assembly shaft_in_bore(double clearance) {
  const int segments = 48;
  TriMesh block =
      make_prism(rectangle({-20, -20}, {20, 20}), {{circle_polygon({0, 0}, 5, segments), -20, 20}}, -20, 20);
  TriMesh shaft = make_cylinder({0, 0, -15}, 5 - clearance, 60, segments);
  // the bore's axis (z) onto the diagonal, the block's faces onto the floor
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()))
          .toRotationMatrix();
  REQUIRE((turn * Vector3d::UnitZ() - kBore).norm() < 1e-12);
  for (TriMesh* m : {&block, &shaft})
    for (Eigen::Index k = 0; k < m->vertices.rows(); ++k)
      m->vertices.row(k) = (turn * Vector3d(m->vertices.row(k).transpose()) + Vector3d(0, 0, 20)).transpose();
  return make_assembly("shaft in bore", Units::mm, {{"block", block}, {"shaft", shaft}});
}

std::vector<std::string> names_of(const Assembly& a, const std::vector<std::size_t>& parts) {
  std::vector<std::string> out;
  for (std::size_t p : parts) out.push_back(a.parts[p].name);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("a shaft in a bore with less clearance than a voxel: the voxels alone call it blocked, the plan frees it") {
  // 0.03 mm and 0.01 mm: within the contact tolerance (0.05 mm here), a tenth of the voxel edge or less
  for (double clearance : {0.03, 0.01}) {
    CAPTURE(clearance);
    const Assembly a = shaft_in_bore(clearance);
    const auto shaft = static_cast<std::size_t>(a.find_part("shaft")),
               block = static_cast<std::size_t>(a.find_part("block"));
    const LiaisonGraph graph = find_contacts(a);
    REQUIRE(graph.find(shaft, block) != nullptr);
    VoxelOptions coarse;
    coarse.resolution = 0.5;  // ten times the clearance
    const EngineSetup voxels = make_engine(a, EngineKind::voxel, coarse);
    const auto exact = make_exact_engine(a);
    RemovalRequest up;
    up.moving = {shaft};
    up.reference = {block};
    up.direction = kBore;
    // the voxels alone: the shaft's voxels and the bore's share a layer, so it meets the bore at once
    const Removal by_voxels = check_removal(a, graph, *voxels.engine, up);
    CHECK(by_voxels.verdict == RemovalVerdict::blocked);
    CHECK(by_voxels.blocked_at < 2 * coarse.resolution);
    CHECK(check_removal(a, graph, *exact, up).removable());
    // confirmed: a hit that close is swept again exactly, and the exact sweep is free
    SweepTally tally;
    // (its few facets would be swept exactly at once, the cheaper way: here the voxels look first)
    const auto confirmed = make_confirmed_engine(*voxels.engine, *exact, &tally, ConfirmOptions{false});
    const Removal settled = check_removal(a, graph, *confirmed, up);
    CHECK(settled.removable());
    CHECK(tally.blocked_overturned == 1);
    CHECK(tally.free_confirmed == 0);
    // the same sweep in two halves: the voxels' look, left unsettled that close to the start, then
    // the exact sweep that settles it; a look the voxels settle themselves costs no exact sweep
    SweepRequest q;
    q.moving = {shaft};
    q.obstacle.assign(a.parts.size(), 0);
    q.obstacle[block] = 1;
    q.touching = q.obstacle;
    q.direction = kBore;
    q.distance = 30;
    q.tolerance = graph.distance_tolerance;
    const GeometryEngine::Look look = confirmed->first_look(q);
    CHECK_FALSE(look.settled);
    CHECK_FALSE(look.hit.free());
    CHECK(confirmed->settle(q, look.hit).free());
    CHECK(tally.blocked_overturned == 2);
    const GeometryEngine::Look exact_look = exact->first_look(q);
    CHECK(exact_look.settled);
    CHECK(exact_look.hit.free());
    // the planner at that voxel edge and on the exact engine: one step, the shaft up, verified
    for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
      EngineOptions po_engine;
      po_engine.kind = engine;
      po_engine.voxel = coarse;
      po_engine.confirm.exact_where_cheaper = false;
      const Plan plan = plan_assembly(a, {}, po_engine);
      REQUIRE(plan.steps.size() == 1);
      CHECK(plan.steps[0].moving == std::vector<std::size_t>{shaft});
      CHECK(std::abs(plan.steps[0].direction.dot(kBore)) > 1 - 1e-6);
      if (engine == EngineKind::voxel) CHECK(plan.sweeps.blocked_overturned >= 1);
      test::expect_plan_verifies(a, plan, test::scratch("shaft-in-bore") / "plan.json");
    }
  }
}

TEST_CASE("the cube frame: every part is locked alone, yet its top face lifts off as one group") {
  const Assembly a = load_assembly(real_cad("cube-frame"));
  REQUIRE(a.parts.size() == 20);
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  std::vector<std::size_t> all(a.parts.size());
  for (std::size_t p = 0; p < all.size(); ++p) all[p] = p;
  for (std::size_t p = 0; p < all.size(); ++p) {
    CAPTURE(a.parts[p].name);
    RemovalRequest alone;
    alone.moving = {p};
    for (std::size_t q : all)
      if (q != p) alone.reference.push_back(q);
    alone.gravity = a.gravity;
    const Removal r = check_removal(a, graph, *exact, alone);
    CHECK_FALSE(r.removable());
  }
  // the known group: along +z the smallest set with no blocking edge to the rest is the top face,
  // its 4 corners and 4 beams (everything above z = 400 mm)
  std::vector<std::string> top;
  for (const Part& p : a.parts)
    if (p.mass.bounds.min().z() > 400) top.push_back(p.name);
  std::sort(top.begin(), top.end());
  REQUIRE(top.size() == 8);
  const std::vector<BlockingGroup> groups = blocking_groups(a, graph, *exact, all, a.base_part(all));
  const auto up =
      std::find_if(groups.begin(), groups.end(), [](const BlockingGroup& g) { return g.direction.z() > 1 - 1e-9; });
  REQUIRE(up != groups.end());
  CHECK(names_of(a, up->parts) == top);
  // on the confirmed engine the groups come from the voxels' first looks alone, not one exact sweep
  // (they are proposals: each is checked before a plan takes it), and the top face is found alike
  {
    const EngineSetup voxels = make_engine(a, EngineKind::voxel, {});
    SweepTally tally;
    // (its few facets would be swept exactly at once, the cheaper way: here the voxels look first)
    const auto confirmed = make_confirmed_engine(*voxels.engine, *exact, &tally, ConfirmOptions{false});
    const std::vector<BlockingGroup> looked = blocking_groups(a, graph, *confirmed, all, a.base_part(all));
    const auto lifted =
        std::find_if(looked.begin(), looked.end(), [](const BlockingGroup& g) { return g.direction.z() > 1 - 1e-9; });
    REQUIRE(lifted != looked.end());
    CHECK(names_of(a, lifted->parts) == top);
    // the voxels' obstacles_met() alone: nothing settled, nothing swept exactly
    const SweepCounts counts = tally.counts();
    CHECK(counts.blocked_voxel + counts.free_confirmed + counts.free_overturned + counts.blocked_confirmed +
              counts.blocked_overturned ==
          0);
  }
  // both engines plan it; the first removal is the top face, upwards; every plan verifies, and
  // the plan does not depend on the thread count
  std::vector<std::vector<RemovalStep>> steps_of;
  for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(engine));
    PlanOptions po;
    EngineOptions po_engine;
    po_engine.kind = engine;
    std::vector<std::string> explained;
    po.explain = [&](const std::string& line) { explained.push_back(line); };
    const Plan plan = plan_assembly(a, po, po_engine);
    REQUIRE_FALSE(plan.steps.empty());
    CHECK(names_of(a, plan.steps[0].moving) == top);
    CHECK(plan.steps[0].direction.z() > 1 - 1e-9);
    CHECK(std::any_of(explained.begin(), explained.end(), [](const std::string& l) {
      return l.find("blocking graph along (0, 0, 1)") != std::string::npos;
    }));
    test::expect_plan_verifies(a, plan, test::scratch("cube-frame") / "plan.json");
    steps_of.push_back(plan.steps);
    po.explain = nullptr;
    omp_set_num_threads(1);
    const std::string one = plan_json(a, plan_assembly(a, po, po_engine));
    omp_set_num_threads(2);
    const std::string two = plan_json(a, plan_assembly(a, po, po_engine));
    CHECK(one.substr(0, one.find("\"timings\"")) == two.substr(0, two.find("\"timings\"")));
  }
  // and the voxel plan is the exact one, step for step: the beams F and G are mirror images about
  // the frame's mid-plane, and on a grid laid about the model's origin their voxels were not, so
  // their blocking fractions came out a direction apart and the voxel plan took G before F
  REQUIRE(steps_of[0].size() == steps_of[1].size());
  for (std::size_t k = 0; k < steps_of[0].size(); ++k) {
    CAPTURE(k);
    CHECK(names_of(a, steps_of[0][k].moving) == names_of(a, steps_of[1][k].moving));
    CHECK((steps_of[0][k].direction - steps_of[1][k].direction).norm() < 1e-9);
  }
}

TEST_CASE("the pump: a shaft in its bore, screws in countersunk holes; both engines plan it and the plans verify") {
  const Assembly a = load_assembly(real_cad("pump"));
  REQUIRE(a.parts.size() == 15);
  for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(engine));
    const Plan plan = test::plan_on(a, engine);
    CHECK(plan.steps.size() == 14);
    test::expect_plan_verifies(a, plan, test::scratch("pump") / "plan.json");
    // the shaft leaves along its bore, (0, −1, 0)
    const auto shaft = static_cast<std::size_t>(a.find_part("PumpAssembly - Shaft-1"));
    bool shaft_out = false;
    for (const RemovalStep& s : plan.steps)
      if (s.moving == std::vector<std::size_t>{shaft}) shaft_out = std::abs(s.direction.y()) > 1 - 1e-6;
    CHECK(shaft_out);
  }
}

TEST_CASE("a board held by screws the export left out floats in its housing: warned once, planned; strict refuses") {
  // an open box 40 × 40 × 40 mm with 5 mm walls and floor, a lid on it, and inside a board that
  // touches nothing (its screws were not exported)
  const TriMesh housing =
      make_prism(rectangle({-20, -20}, {20, 20}), {{rectangle({-15, -15}, {15, 15}), 5, 40}}, 0, 40);
  const Assembly a = make_assembly("housing", Units::mm,
                                   {{"housing", housing},
                                    {"lid", make_box({-20, -20, 40}, {20, 20, 45})},
                                    {"board", make_box({-10, -10, 15}, {10, 10, 17})}});
  const auto board = static_cast<std::size_t>(a.find_part("board"));
  const Plan plan = test::plan_on(a, EngineKind::exact);
  REQUIRE(plan.warnings.size() == 1);
  CHECK(plan.warnings[0].kind == "unsupported");
  CHECK(plan.warnings[0].part == "board");
  CHECK(plan.warnings[0].message.find("does not reach the floor") != std::string::npos);
  REQUIRE(plan.steps.size() == 2);
  CHECK(plan.steps[0].moving == std::vector<std::size_t>{static_cast<std::size_t>(a.find_part("lid"))});
  CHECK(plan.steps[1].moving == std::vector<std::size_t>{board});
  test::expect_plan_verifies(a, plan, test::scratch("housing") / "plan.json");
  // strict: the lid may not leave while the board floats, and the board cannot pass the lid
  PlanOptions strict;
  strict.removal.stability = StabilityRule::strict;
  strict.stuck = StuckRule::fail;
  CHECK_THROWS_WITH_AS(test::plan_on(a, EngineKind::exact, strict),
                       doctest::Contains("{housing, lid, board}: 'board' is blocked along all"), StuckError);
  // the same on the command line: warned and planned, verified; --stability strict: exit 4
  const fs::path dir = test::scratch("housing-cli");
  write_assembly(dir, "housing", Units::mm,
                 {{"housing", housing},
                  {"lid", make_box({-20, -20, 40}, {20, 20, 45})},
                  {"board", make_box({-10, -10, 15}, {10, 10, 17})}});
  const auto planned =
      test::run_cli("plan " + dir.string() + " --verbose --out " + (dir / "plan.json").string(), "housing-plan");
  CHECK(planned.exit_code == 0);
  CHECK(planned.err.find("'board': {board} does not stand as assembled") != std::string::npos);
  CHECK(test::run_cli("verify " + dir.string() + " " + (dir / "plan.json").string(), "housing-verify").exit_code == 0);
  CHECK(test::run_cli("plan " + dir.string() + " --stability strict --stuck fail", "housing-strict").exit_code == 4);
  // given, but the board resting on a post that is taken away: that removal makes it fall
  const Assembly posted = make_assembly("posted", Units::mm,
                                        {{"housing", housing},
                                         {"post", make_box({-2, -2, 5}, {2, 2, 15})},
                                         {"board", make_box({-10, -10, 15}, {10, 10, 17})}});
  const LiaisonGraph graph = find_contacts(posted);
  const auto exact = make_exact_engine(posted);
  RemovalRequest take_post;
  take_post.moving = {static_cast<std::size_t>(posted.find_part("post"))};
  take_post.reference = {static_cast<std::size_t>(posted.find_part("housing")),
                         static_cast<std::size_t>(posted.find_part("board"))};
  take_post.gravity = posted.gravity;
  const Removal r = check_removal(posted, graph, *exact, take_post);
  CHECK(r.verdict == RemovalVerdict::unstable);
}

namespace {

/// A 70 × 70 × 40 mm block with a 10 mm bore through it along z (`segments`-gon; wider than the
/// shaft is long, so that contacts sample the shaft's facets), and in it a 60 mm shaft
/// `clearance` thinner whose rings (every 2 mm) are by turns `depth` thinner still: crests and roots,
/// its facets tilting both ways along the axis as a modelled thread's flanks near the crest do
/// (`depth` 0.175: ±0.087, 5°; normals closer to radial than the 3° clustering angle would average out). Translating
/// along z keeps every point of the shaft inside the bore.
Assembly crested_shaft_in_bore(double clearance, double depth) {
  const int segments = 32;
  TriMesh block =
      make_prism(rectangle({-35, -35}, {35, 35}), {{circle_polygon({0, 0}, 5, segments), -20, 20}}, -20, 20);
  const double r = 5 - clearance / std::cos(M_PI / segments);  // its facets `clearance` inside the bore's
  const int rings = 31;
  TriMesh shaft;
  shaft.vertices.resize(rings * segments + 2, 3);
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const double angle = 2 * M_PI * k / segments, ring = i % 2 ? r - depth : r;
      shaft.vertices.row(i * segments + k) << ring * std::cos(angle), ring * std::sin(angle), -20 + 2.0 * i;
    }
  const int bottom = rings * segments, top = bottom + 1;
  shaft.vertices.row(bottom) << 0, 0, -20;
  shaft.vertices.row(top) << 0, 0, 40;
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const int a = i * segments + k, b = i * segments + (k + 1) % segments, c = a + segments, d = b + segments;
      faces.emplace_back(a, b, d);
      faces.emplace_back(a, d, c);
    }
  for (int k = 0; k < segments; ++k) {
    faces.emplace_back(bottom, (k + 1) % segments, k);
    faces.emplace_back(top, (rings - 1) * segments + k, (rings - 1) * segments + (k + 1) % segments);
  }
  shaft.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    shaft.triangles.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  for (TriMesh* m : {&block, &shaft})
    for (Eigen::Index k = 0; k < m->vertices.rows(); ++k) m->vertices(k, 2) += 20;  // the block on the floor
  return make_assembly("crested shaft", Units::mm, {{"block", block}, {"shaft", shaft}});
}

}  // namespace

TEST_CASE("a shaft whose facets tilt both ways along its bore (a thread's crests): the walls slide, the shaft leaves") {
  const Assembly a = crested_shaft_in_bore(0.02, 0.175);
  const auto shaft = static_cast<std::size_t>(a.find_part("shaft")),
             block = static_cast<std::size_t>(a.find_part("block"));
  // as sampled, the normals tilt by ±0.087 along the axis, both ways: locked
  ContactOptions raw;
  raw.bore_band_deg = raw.flank_band_deg = 0;
  const LiaisonGraph unstraightened = find_contacts(a, raw);
  REQUIRE(unstraightened.find(shaft, block) != nullptr);
  double tilt_up = 0, tilt_down = 0;
  for (const ContactNormal& n : unstraightened.find(shaft, block)->normals)
    tilt_up = std::max(tilt_up, n.direction.z()), tilt_down = std::min(tilt_down, n.direction.z());
  CHECK(tilt_up > 0.05);
  CHECK(tilt_down < -0.05);
  CHECK(local_freedom(constraint_normals(unstraightened, {shaft}, std::vector<std::size_t>{block})).type ==
        FreedomType::locked);
  // the walls surround z: straightened about it, they leave the shaft the line along z
  const LiaisonGraph graph = find_contacts(a);
  const Contact* c = graph.find(shaft, block);
  REQUIRE(c != nullptr);
  CHECK(std::abs(c->slide_axis.z()) > 1 - 1e-6);
  for (const ContactNormal& n : c->normals) CHECK(std::abs(n.direction.dot(c->slide_axis)) < 1e-12);
  const Freedom f = local_freedom(constraint_normals(graph, {shaft}, std::vector<std::size_t>{block}));
  CHECK(f.type == FreedomType::line);
  CHECK(std::abs(f.axis.z()) > 1 - 1e-6);
  // and it goes: up (down is the floor), on both engines, verified
  for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(engine));
    const Plan plan = test::plan_on(a, engine);
    REQUIRE(plan.steps.size() == 1);
    CHECK(plan.steps[0].moving == std::vector<std::size_t>{shaft});
    CHECK(plan.steps[0].direction.z() > 1 - 1e-6);
    test::expect_plan_verifies(a, plan, test::scratch("crested-shaft") / "plan.json");
  }
}

TEST_CASE("a lone part left behind is held only when asked: the removal under it otherwise fails") {
  // a 100 mm beam (the base: the largest) on a 40 mm block standing on the floor; the block slides
  // out sideways, leaving the beam in the air
  const Assembly a = make_assembly(
      "beam on block", Units::mm,
      {{"beam", make_box({-50, -10, 40}, {50, 10, 60})}, {"block", make_box({-20, -20, 0}, {20, 20, 40})}});
  const auto beam = static_cast<std::size_t>(a.find_part("beam")),
             block = static_cast<std::size_t>(a.find_part("block"));
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  RemovalRequest out;
  out.moving = {block};
  out.reference = {beam};
  out.direction = Vector3d(0, 1, 0);
  RemovalOptions ro;
  const Removal refused = check_removal(a, graph, *exact, out, ro);
  CHECK(refused.verdict == RemovalVerdict::unstable);
  ro.hold_lone_part = true;
  const Removal held = check_removal(a, graph, *exact, out, ro);
  CHECK(held.removable());
  CHECK(held.held);
  CHECK(describe(a, out, held).find("is held meanwhile") != std::string::npos);
  ro.stability = StabilityRule::strict;
  CHECK(check_removal(a, graph, *exact, out, ro).verdict == RemovalVerdict::unstable);
  // a plan that takes that step replays in memory as from plan.json (plan_steps dropped `held`, so
  // every in-memory replay — compare, study, the benchmark — called such a plan invalid; found by
  // the pipeline property test)
  Plan plan;
  RemovalStep step;
  step.moving = {block};
  step.direction = Vector3d(0, 1, 0);
  step.distance = 40;
  step.gravity = step.gravity_before = Vector3d(0, 0, -1);
  step.held = true;
  plan.steps = {step};
  CHECK(plan_steps(a, plan)[0].held);
  const Verdict replay = verify_plan(a, graph, *exact, plan_steps(a, plan));
  CAPTURE(replay.reason);
  CHECK(replay.valid);
  plan.steps[0].held = false;
  CHECK_FALSE(verify_plan(a, graph, *exact, plan_steps(a, plan)).valid);
  // two parts on the floor side by side: the one left stands, nobody holds it
  const Assembly side =
      make_assembly("side by side", Units::mm,
                    {{"big", make_box({0, 0, 0}, {40, 40, 40})}, {"small", make_box({40, 0, 0}, {60, 20, 20})}});
  const LiaisonGraph side_graph = find_contacts(side);
  const auto side_exact = make_exact_engine(side);
  RemovalRequest away;
  away.moving = {1};
  away.reference = {0};
  RemovalOptions hold;
  hold.hold_lone_part = true;
  const Removal free = check_removal(side, side_graph, *side_exact, away, hold);
  CHECK(free.removable());
  CHECK_FALSE(free.held);
}

TEST_CASE(
    "the rc-car's front bumper: the board is held while the bumper leaves it; the bumper's bowed bars keep it whole") {
  // what the rc-car's plan comes down to: the RC board stands only with the bumper, the bumper only
  // with the board; the bumper (two supports, two bars through slots in both) slides off the board
  // as one while the board is held. No part or group of the bumper then leaves in a straight line:
  // its bars are bowed (3 mm over their length) through the supports' slots.
  const Assembly a = load_assembly(real_cad("front-bumper"));
  REQUIRE(a.parts.size() == 5);
  const auto board = static_cast<std::size_t>(a.find_part("TXT-1 - C3 platine RC-1"));
  std::vector<std::string> bumper;
  for (const Part& p : a.parts)
    if (p.name != a.parts[board].name) bumper.push_back(p.name);
  std::sort(bumper.begin(), bumper.end());
  for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(engine));
    PlanOptions po;
    std::vector<std::string> explained;
    po.explain = [&](const std::string& line) { explained.push_back(line); };
    EngineOptions po_engine;
    po_engine.kind = engine;
    // the bumper alone, the board gone from it: one stuck core, its four parts
    CHECK(test::stuck_cores(a, po, po_engine) == std::vector<std::vector<std::string>>{bumper});
    // the board went first, held: nothing else leaves the five
    const auto held = std::find_if(explained.begin(), explained.end(), [](const std::string& l) {
      return l.find("{TXT-1 - C3 platine RC-1} is held meanwhile (alone it does not stand)") != std::string::npos;
    });
    CHECK(held != explained.end());
    // by default the bumper is joined into one part and the plan is complete: the board, held, off
    // the bumper
    po.explain = nullptr;
    const Plan joined = plan_assembly(a, po, po_engine);
    CHECK(test::joined_units(joined) == std::vector<std::vector<std::string>>{bumper});
    REQUIRE(joined.joined.size() == 1);
    CHECK(joined.joined[0].name == "TXT-1 - Chassis-1 Pare-chocs avant-1");
    CHECK(joined.joined[0].why == "interlocked");
    REQUIRE(joined.steps.size() == 1);
    CHECK(joined.steps[0].held);
    test::expect_plan_verifies(a, joined,
                               test::scratch("bumper-joined-" + std::string(enum_name(engine))) / "plan.json");
  }
  // the held step, replayed: it passes as held (the plan then stops: the bumper is never taken
  // apart), and fails unheld
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  RemovalRequest off;
  for (std::size_t p = 0; p < a.parts.size(); ++p)
    if (p != board) off.moving.push_back(p);
  off.reference = {board};
  off.gravity = a.gravity;
  RemovalOptions ro;
  CHECK(check_removal(a, graph, *exact, off, ro).verdict == RemovalVerdict::unstable);
  ro.hold_lone_part = true;
  const Removal r = check_removal(a, graph, *exact, off, ro);
  REQUIRE(r.removable());
  CHECK(r.held);
  Plan plan;
  RemovalStep step;
  step.moving = off.moving;
  step.direction = r.direction;
  step.distance = r.distance;
  step.gravity = step.gravity_before = a.gravity;
  step.held = true;
  plan.steps = {step};
  const Verdict replay = verify_plan(a, graph, *exact, plan_steps(a, plan));
  CAPTURE(replay.reason);
  CHECK(replay.steps_checked == 1);
  CHECK(replay.reason.rfind("the plan is incomplete", 0) == 0);
  plan.steps[0].held = false;
  const Verdict unheld = verify_plan(a, graph, *exact, plan_steps(a, plan));
  CAPTURE(unheld.reason);
  CHECK(unheld.step == 0);
  CHECK(unheld.reason.find("unable to stand") != std::string::npos);
}

TEST_CASE("the rc-car's front bumper joined as one rigid part: the board is held while it leaves; the plan verifies") {
  // the user's way out of the bowed bars: the four bumper parts, named by a pattern, as one part
  LoadOptions options;
  options.rigid = {{"front bumper", {"*Pare-chocs avant-1*"}, "--rigid"}};
  const Assembly a = load_assembly(real_cad("front-bumper"), options);
  REQUIRE(a.parts.size() == 2);
  const auto bumper = static_cast<std::size_t>(a.find_part("front bumper"));
  CHECK(a.parts[bumper].members.size() == 4);
  for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(engine));
    EngineOptions eo;
    eo.kind = engine;
    const Plan plan = plan_assembly(a, {}, eo);
    REQUIRE(plan.steps.size() == 1);
    CHECK(plan.steps[0].held);
    const auto file = test::scratch("front_bumper_rigid") / (std::string(enum_name(engine)) + ".json");
    test::expect_plan_verifies(a, plan, file);
    // the plan says which parts it took as one, and loading with what it says gives its parts
    const std::vector<RigidGroup> said = read_plan_rigid_groups(file);
    REQUIRE(said.size() == 1);
    CHECK(said[0].name == "front bumper");
    CHECK(said[0].members == a.parts[bumper].members);
    LoadOptions again;
    again.rigid = said;
    const Assembly b = load_assembly(real_cad("front-bumper"), again);
    REQUIRE(b.parts.size() == a.parts.size());
    for (std::size_t p = 0; p < a.parts.size(); ++p) CHECK(b.parts[p].name == a.parts[p].name);
    // a plan whose groups are malformed is refused as an assembly.json's would be, naming the plan
    std::string text = test::read_text(file);
    text.replace(text.find("\"rigid\""), 7, "\"rigid\": [{\"name\": \"x\", \"members\": []}], \"_was\"");
    const fs::path malformed = file.parent_path() / "malformed.plan";  // not a .json: not a plan the schema test reads
    test::write_text(malformed, text);
    try {
      read_plan_rigid_groups(malformed);
      FAIL("read malformed rigid groups");
    } catch (const Error& e) {
      CHECK(e.file() == malformed.string());
      CHECK(e.message().find("rigid[0]: unknown key 'members'") != std::string::npos);
    }
  }
}

TEST_CASE("planned again after a join, the sweeps the join left are answered from the first round: the same plan") {
  // the rc-car's front bumper, whose bars come apart only by flexing, beside the pump: the first
  // round ends at the bumper, the second plans with it joined and asks again many sweeps of the
  // pump's parts among the pump's parts, which the first round swept exactly. The bumper's parts
  // come first, so that joining them renumbers the pump's.
  Assembly a = load_assembly(real_cad("front-bumper"));
  const Assembly pump = load_assembly(real_cad("pump"));
  const Box3 pump_box = pump.bounds(), bumper_box = a.bounds();
  const Vector3d shift(bumper_box.max().x() - pump_box.min().x() + 50, bumper_box.min().y() - pump_box.min().y(),
                       bumper_box.min().z() - pump_box.min().z());
  for (Part part : pump.parts) {
    part.mesh = transformed(part.mesh, Eigen::Isometry3d(Eigen::Translation3d(shift)));
    part.mass = mass_properties(part.mesh);
    a.parts.push_back(std::move(part));
  }
  EngineOptions exact;
  exact.kind = EngineKind::exact;
  const Plan plan = plan_assembly(a, {}, exact);
  REQUIRE(plan.joined.size() == 1);
  REQUIRE(plan.assembly);
  test::expect_plan_verifies(*plan.assembly, plan, test::scratch("join_sweeps") / "plan.json");
  // the joined assembly planned from scratch: the same steps, with fewer sweeps answered as before
  const Plan fresh = plan_assembly(*plan.assembly, {}, exact);
  CHECK(fresh.joined.empty());
  REQUIRE(fresh.steps.size() == plan.steps.size());
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    CAPTURE(k);
    CHECK(fresh.steps[k].moving == plan.steps[k].moving);
    CHECK(fresh.steps[k].direction == plan.steps[k].direction);
    CHECK(fresh.steps[k].distance == plan.steps[k].distance);
  }
  MESSAGE(plan.sweeps_remembered << " sweeps answered as before, " << fresh.sweeps_remembered << " from scratch");
  CHECK(plan.sweeps_remembered > fresh.sweeps_remembered);
}

TEST_CASE("walls that only flank an axis (a cradle) are straightened within 3 degrees; the part slides both ways") {
  // a U-shaped cradle extruded 20 mm along z, its slot 20 mm wide, and in it a 20 mm cube whose
  // side faces lean inwards by `tilt` towards +z (the cube is the smaller part: contacts sample its
  // faces, so theirs are the normals that tilt)
  auto cradle_assembly = [](double tilt) {
    const Polygon2 u_shape{Eigen::Vector2d(-10, 0), Eigen::Vector2d(30, 0),  Eigen::Vector2d(30, 30),
                           Eigen::Vector2d(20, 30), Eigen::Vector2d(20, 10), Eigen::Vector2d(0, 10),
                           Eigen::Vector2d(0, 30),  Eigen::Vector2d(-10, 30)};
    TriMesh cube = make_box({0, 10, 0}, {20, 30, 20});
    for (Eigen::Index k = 0; k < cube.vertices.rows(); ++k)
      if (cube.vertices(k, 2) > 19) cube.vertices(k, 0) += cube.vertices(k, 0) < 10 ? tilt * 20 : -tilt * 20;
    return make_assembly("cradle", Units::mm, {{"cradle", make_prism(u_shape, {}, 0, 20)}, {"cube", cube}});
  };
  const Assembly a = cradle_assembly(2e-3);
  const auto cube = static_cast<std::size_t>(a.find_part("cube")),
             cradle = static_cast<std::size_t>(a.find_part("cradle"));
  ContactOptions raw;
  raw.bore_band_deg = raw.flank_band_deg = 0;
  const LiaisonGraph unstraightened = find_contacts(a, raw);
  const LiaisonGraph graph = find_contacts(a);
  REQUIRE(graph.find(cube, cradle) != nullptr);
  const Contact& c = *graph.find(cube, cradle);
  CHECK(std::abs(c.slide_axis.z()) > 1 - 1e-6);
  for (const ContactNormal& n : c.normals) CHECK(std::abs(n.direction.z()) < 1e-12);
  const std::vector<std::size_t> rest{cradle};
  const Freedom before = local_freedom(constraint_normals(unstraightened, {cube}, rest));
  const Freedom after = local_freedom(constraint_normals(graph, {cube}, rest));
  // as modelled only −z (and up the slot) is open: going +z the narrowing faces push into the walls;
  // straightened, the slot runs both ways
  CHECK(before.allows(Vector3d(0, 0, -1)));
  CHECK_FALSE(before.allows(Vector3d(0, 0, 1)));
  CHECK(after.allows(Vector3d(0, 0, 1)));
  CHECK(after.allows(Vector3d(0, 0, -1)));
  CHECK_FALSE(after.allows(Vector3d(1, 0, 0)));
  // a tilt beyond the flank band (5.7°) is a real taper: not straightened along the slot
  const LiaisonGraph tapered = find_contacts(cradle_assembly(0.1));
  REQUIRE(tapered.find(cube, cradle) != nullptr);
  CHECK(std::abs(tapered.find(cube, cradle)->slide_axis.z()) < 0.5);
}

TEST_CASE(
    "far from the origin, or with a foil finer than the default can afford: planned and verified on both engines") {
  // both refused at the default edge before (exit 5: the key range, the memory budget); found by the
  // pipeline property test
  const Vector3d far(30000, -12000, 500);
  const Assembly distant = make_assembly("far", Units::mm,
                                         {{"plate", make_box(far, far + Vector3d(100, 100, 5))},
                                          {"block", make_box(far + Vector3d(40, 40, 5), far + Vector3d(60, 60, 25))}});
  const Assembly foil = make_assembly("foil", Units::mm,
                                      {{"plate", make_box({0, 0, 0}, {1000, 1000, 10})},
                                       {"foil", make_box({0, 0, 10}, {1000, 1000, 10.2})},
                                       {"weight", make_box({400, 400, 10.2}, {600, 600, 60})}});
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    const Plan p = test::plan_on(distant, kind);
    REQUIRE(p.steps.size() == 1);
    CHECK(distant.parts[p.steps[0].moving[0]].name == "block");
    CHECK(p.steps[0].direction.isApprox(Vector3d(0, 0, 1)));
    test::expect_plan_verifies(distant, p, test::scratch(std::string("far_") + enum_name(kind)) / "plan.json");

    const Plan q = test::plan_on(foil, kind);
    REQUIRE(q.steps.size() == 2);
    CHECK(q.steps[0].direction.isApprox(Vector3d(0, 0, 1)));  // off the plate, the weight with or before the foil
    const bool warned =
        std::any_of(q.warnings.begin(), q.warnings.end(), [](const Finding& w) { return w.kind == "thin"; });
    CHECK(warned == (kind == EngineKind::voxel));
    test::expect_plan_verifies(foil, q, test::scratch(std::string("foil_") + enum_name(kind)) / "plan.json");
  }
}

}  // namespace planning_tests
