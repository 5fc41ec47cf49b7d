// Planning what real CAD exports hold: sliding fits tighter than a voxel, parts locked alone that
// leave in groups, a real pump end to end.
#include <doctest/doctest.h>
#include <omp.h>

#include <Eigen/Geometry>
#include <set>

#include "blockplan/blocking_groups.hpp"
#include "blockplan/decompose.hpp"
#include "blockplan/error.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/voxel.hpp"
#include "plan_check.hpp"
#include "support.hpp"

using namespace blockplan;
namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

const Vector3d kBore = Vector3d(1, -1, 0).normalized();

fs::path real_cad(const std::string& name) { return fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / name; }

/// A 40 mm block lying on the floor with a 10 mm bore through it (40 mm long) along the diagonal
/// (1, −1, 0)/√2 (kBore), and a 60 mm shaft `clearance` thinner in radius in it, touching it all round: it
/// slides out along the bore. Along a diagonal the voxels of the shaft's skin and of the bore's,
/// neighbours, meet as soon as the shaft moves.
Assembly shaft_in_bore(double clearance) {
  const int segments = 48;
  TriMesh block = make_prism(rectangle({-20, -20}, {20, 20}), {{circle_polygon({0, 0}, 5, segments), -20, 20}}, -20, 20);
  TriMesh shaft = make_cylinder({0, 0, -15}, 5 - clearance, 60, segments);
  // the bore's axis (z) onto the diagonal, the block's faces onto the floor
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX())).toRotationMatrix();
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
    const auto shaft = static_cast<std::size_t>(a.find_part("shaft")), block = static_cast<std::size_t>(a.find_part("block"));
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
    const auto confirmed = make_confirmed_engine(*voxels.engine, *exact, &tally);
    const Removal settled = check_removal(a, graph, *confirmed, up);
    CHECK(settled.removable());
    CHECK(tally.blocked_overturned == 1);
    CHECK(tally.free_confirmed == 0);
    // the planner at that voxel edge and on the exact engine: one step, the shaft up, verified
    for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
      PlanOptions po;
      po.engine = engine;
      po.voxel = coarse;
      const Plan plan = plan_assembly(a, po);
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
  const auto up = std::find_if(groups.begin(), groups.end(), [](const BlockingGroup& g) { return g.direction.z() > 1 - 1e-9; });
  REQUIRE(up != groups.end());
  CHECK(names_of(a, up->parts) == top);
  // both engines plan it; the first removal is the top face, upwards; every plan verifies, and
  // the plan does not depend on the thread count
  for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(engine_name(engine));
    PlanOptions po;
    po.engine = engine;
    std::vector<std::string> explained;
    po.explain = [&](const std::string& line) { explained.push_back(line); };
    const Plan plan = plan_assembly(a, po);
    REQUIRE_FALSE(plan.steps.empty());
    CHECK(names_of(a, plan.steps[0].moving) == top);
    CHECK(plan.steps[0].direction.z() > 1 - 1e-9);
    CHECK(std::any_of(explained.begin(), explained.end(),
                      [](const std::string& l) { return l.find("blocking graph along (0, 0, 1)") != std::string::npos; }));
    test::expect_plan_verifies(a, plan, test::scratch("cube-frame") / "plan.json");
    po.explain = nullptr;
    omp_set_num_threads(1);
    const std::string one = plan_json(a, plan_assembly(a, po));
    omp_set_num_threads(2);
    const std::string two = plan_json(a, plan_assembly(a, po));
    CHECK(one.substr(0, one.find("\"timings\"")) == two.substr(0, two.find("\"timings\"")));
  }
}

TEST_CASE("the pump: a shaft in its bore, screws in countersunk holes; both engines plan it and the plans verify") {
  const Assembly a = load_assembly(real_cad("pump"));
  REQUIRE(a.parts.size() == 15);
  for (EngineKind engine : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(engine_name(engine));
    PlanOptions po;
    po.engine = engine;
    const Plan plan = plan_assembly(a, po);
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
  const TriMesh housing = make_prism(rectangle({-20, -20}, {20, 20}), {{rectangle({-15, -15}, {15, 15}), 5, 40}}, 0, 40);
  const Assembly a = make_assembly("housing", Units::mm,
                                   {{"housing", housing},
                                    {"lid", make_box({-20, -20, 40}, {20, 20, 45})},
                                    {"board", make_box({-10, -10, 15}, {10, 10, 17})}});
  const auto board = static_cast<std::size_t>(a.find_part("board"));
  PlanOptions po;
  po.engine = EngineKind::exact;
  const Plan plan = plan_assembly(a, po);
  REQUIRE(plan.warnings.size() == 1);
  CHECK(plan.warnings[0].kind == "unsupported");
  CHECK(plan.warnings[0].part == "board");
  CHECK(plan.warnings[0].message.find("does not reach the floor") != std::string::npos);
  REQUIRE(plan.steps.size() == 2);
  CHECK(plan.steps[0].moving == std::vector<std::size_t>{static_cast<std::size_t>(a.find_part("lid"))});
  CHECK(plan.steps[1].moving == std::vector<std::size_t>{board});
  test::expect_plan_verifies(a, plan, test::scratch("housing") / "plan.json");
  // strict: the lid may not leave while the board floats, and the board cannot pass the lid
  po.removal.stability = StabilityRule::strict;
  CHECK_THROWS_WITH_AS(plan_assembly(a, po), doctest::Contains("cannot take apart"), Error);
  // the same on the command line: warned and planned, verified; --stability strict: exit 4
  const fs::path dir = test::scratch("housing-cli");
  write_assembly(dir, "housing", Units::mm,
                 {{"housing", housing}, {"lid", make_box({-20, -20, 40}, {20, 20, 45})}, {"board", make_box({-10, -10, 15}, {10, 10, 17})}});
  const auto planned = test::run_cli("plan " + dir.string() + " --out " + (dir / "plan.json").string(), "housing-plan");
  CHECK(planned.exit_code == 0);
  CHECK(planned.err.find("'board': {board} does not stand as assembled") != std::string::npos);
  CHECK(test::run_cli("verify " + dir.string() + " " + (dir / "plan.json").string(), "housing-verify").exit_code == 0);
  CHECK(test::run_cli("plan " + dir.string() + " --stability strict", "housing-strict").exit_code == 4);
  // given, but the board resting on a post that is taken away: that removal makes it fall
  const Assembly posted = make_assembly("posted", Units::mm,
                                        {{"housing", housing},
                                         {"post", make_box({-2, -2, 5}, {2, 2, 15})},
                                         {"board", make_box({-10, -10, 15}, {10, 10, 17})}});
  const LiaisonGraph graph = find_contacts(posted);
  const auto exact = make_exact_engine(posted);
  RemovalRequest take_post;
  take_post.moving = {static_cast<std::size_t>(posted.find_part("post"))};
  take_post.reference = {static_cast<std::size_t>(posted.find_part("housing")), static_cast<std::size_t>(posted.find_part("board"))};
  take_post.gravity = posted.gravity;
  const Removal r = check_removal(posted, graph, *exact, take_post);
  CHECK(r.verdict == RemovalVerdict::unstable);
}
