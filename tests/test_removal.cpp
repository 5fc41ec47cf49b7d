// Removal validation on both engines: straight-line sweeps, the floor, stability, reorientation.
#include <doctest/doctest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "blockplan/assembly.hpp"
#include "blockplan/cases.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/pose_memo.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/sweep_memo.hpp"
#include "blockplan/voxel.hpp"
#include "box_index.hpp"       // engine/geometry: where rays start at slender parts
#include "convex_facets.hpp"   // engine/geometry: the exact sweep's facets
#include "repeated_pairs.hpp"  // engine/contact: which parts are copies
#include "support.hpp"
#include "voxel_scene_data.hpp"

namespace removal_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

struct Setup {
  Assembly assembly;
  LiaisonGraph graph;
  EngineSetup engine;
};

std::unique_ptr<Setup> setup(const Case& c, EngineKind kind, double resolution = 0) {
  auto s = std::make_unique<Setup>();
  s->assembly = assembly_of(c);
  s->graph = find_contacts(s->assembly);
  VoxelOptions o;
  o.resolution = resolution;
  s->engine = make_engine(s->assembly, kind, o);
  return s;
}

/// Part p alone along u, every other part an obstacle, far enough to clear the assembly.
SweepRequest part_alone_along(const Assembly& a, std::size_t p, const Vector3d& u) {
  SweepRequest q;
  q.moving = {p};
  q.obstacle.assign(a.parts.size(), 1);
  q.obstacle[p] = 0;
  q.distance = a.bounds().diagonal().norm();
  q.direction = u;
  return q;
}

std::vector<std::size_t> indices(const Assembly& a, const std::vector<std::string>& names) {
  std::vector<std::size_t> out;
  for (const auto& n : names) {
    const int p = a.find_part(n);
    REQUIRE(p >= 0);
    out.push_back(static_cast<std::size_t>(p));
  }
  return out;
}

/// Removing the named parts from all the others.
Removal remove(const Setup& s, const std::vector<std::string>& moving, std::optional<Vector3d> direction = {},
               const RemovalOptions& options = {}) {
  RemovalRequest r;
  r.moving = indices(s.assembly, moving);
  for (std::size_t p = 0; p < s.assembly.parts.size(); ++p)
    if (std::find(r.moving.begin(), r.moving.end(), p) == r.moving.end()) r.reference.push_back(p);
  r.gravity = s.assembly.gravity;
  r.direction = direction;
  return check_removal(s.assembly, s.graph, *s.engine.engine, r, options);
}

std::string blocker(const Setup& s, const Removal& r) {
  return r.blocking_part >= 0 ? s.assembly.parts[r.blocking_part].name : "";
}

/// The peg of peg_blind_hole, but flush with the block's top, with the assembly upside down:
/// its one way out points into the floor.
Case flush_peg_upside_down() {
  Case c;
  c.name = "flush_peg";
  c.parts.push_back(
      {"block", make_prism(rectangle({0, 0}, {40, 40}), {{circle_polygon({20, 20}, 5, 32), 5, 20}}, 0, 20)});
  c.parts.push_back({"peg", make_cylinder({20, 20, 5}, 5, 15, 32)});
  return c;
}

/// A box sheared along x by 3 per unit of height: it cannot stand on its top or bottom face.
TriMesh sheared_box() {
  TriMesh m = make_box({0, 0, 0}, {10, 10, 10});
  for (Eigen::Index i = 0; i < m.vertex_count(); ++i) m.vertices(i, 0) += 3 * m.vertices(i, 2);
  return m;
}

}  // namespace

TEST_CASE("clearing distance: until the moving box is past the fixed one for good") {
  const Box3 fixed(Vector3d(0, 0, 0), Vector3d(10, 10, 10));
  CHECK(clearing_distance(Box3(Vector3d(2, 2, 2), Vector3d(4, 4, 4)), fixed, Vector3d::UnitZ()) == doctest::Approx(8));
  CHECK(clearing_distance(Box3(Vector3d(2, 2, 2), Vector3d(4, 4, 4)), fixed, -Vector3d::UnitX()) == doctest::Approx(4));
  // diagonal: clear as soon as one axis is
  CHECK(clearing_distance(Box3(Vector3d(2, 2, 2), Vector3d(4, 4, 4)), fixed, Vector3d(1, 1, 0).normalized()) ==
        doctest::Approx(8 * std::sqrt(2.0)));
  // resting on top, moving up: clear at once
  CHECK(clearing_distance(Box3(Vector3d(0, 0, 10), Vector3d(5, 5, 12)), fixed, Vector3d::UnitZ()) == 0);
  // beside it, sliding along it: the other axis already separates them
  CHECK(clearing_distance(Box3(Vector3d(10, 0, 0), Vector3d(12, 5, 5)), fixed, Vector3d::UnitZ()) == 0);
}

TEST_CASE("support polygons and resting poses") {
  const Assembly a = make_assembly("one box", Units::mm, {{"box", make_box({0, 0, 0}, {40, 20, 10})}});
  const Support s = support_on_floor(a, {0}, Vector3d(0, 0, -1), 0, 1e-3);
  CHECK(s.stable);
  CHECK(s.margin == doctest::Approx(10));  // centre to the nearer long edge
  CHECK(s.polygon.size() == 4);
  const Support high = support_on_floor(a, {0}, Vector3d(0, 0, -1), -1, 1e-3);  // floor below the box
  CHECK_FALSE(high.stable);
  CHECK(std::isinf(high.margin));
  CHECK(resting_poses(a, {0}, 1e-3).size() == 6);

  const Assembly sheared = make_assembly("sheared", Units::mm, {{"box", sheared_box()}});
  const auto poses = resting_poses(sheared, {0}, 1e-3);
  // the two ±y faces and the two slanted faces; top and bottom would tip it over
  REQUIRE(poses.size() == 4);
  for (const RestingPose& p : poses) {
    CHECK(std::abs(p.gravity.z()) < 0.99);
    CHECK(p.support.margin > 0);
  }
  CHECK_FALSE(support_on_floor(sheared, {0}, Vector3d(0, 0, -1), 0, 1e-3).stable);
}

TEST_CASE("resting poses of a turned part, however finely it is divided") {
  // An n-sided prism of radius r stands on either end with the n-gon's inradius r·cos(π/n) as its
  // margin, and lies on each side face, a strip 2r·sin(π/n) wide: margin r·sin(π/n). The end
  // faces' centre vertices are on the hull without being corners of it.
  const double r = 3, length = 20;
  for (int sides : {64, 20000}) {
    CAPTURE(sides);
    const Assembly a = make_assembly("turned", Units::mm, {{"shaft", make_cylinder({10, -4, 1}, r, length, sides)}});
    const double end_margin = r * std::cos(M_PI / sides), side_margin = r * std::sin(M_PI / sides);
    const double tolerance = 1e-3;  // above the 20,000-gon's side margin (4.7e-4 mm), below the 64-gon's
    const auto poses = resting_poses(a, {0}, tolerance);
    const std::size_t lying = side_margin > tolerance ? static_cast<std::size_t>(sides) : 0;
    REQUIRE(poses.size() == 2 + lying);
    std::size_t on_ends = 0;
    for (const RestingPose& p : poses) {
      CHECK(p.gravity.norm() == doctest::Approx(1));
      // it stands on the face gravity points to: no vertex further down than the support
      CHECK((a.parts[0].mesh.vertices * p.gravity).maxCoeff() <= p.gravity.dot(p.support.polygon.front()) + 1e-9);
      if (std::abs(p.gravity.z()) > 0.5) {
        ++on_ends;
        CHECK(std::abs(p.gravity.z()) == doctest::Approx(1));
        CHECK(p.support.margin == doctest::Approx(end_margin).epsilon(1e-9));
        CHECK(p.support.polygon.size() == static_cast<std::size_t>(sides));
      } else {
        CHECK(std::abs(p.gravity.z()) < 1e-12);
        CHECK(p.support.margin == doctest::Approx(side_margin).epsilon(1e-6));
        CHECK(p.support.polygon.size() == 4);
      }
    }
    CHECK(on_ends == 2);
  }
}

TEST_CASE("resting poses: a vertex on a hull face, collinear with its edge to within rounding") {
  // Found by the pipeline property test (seed 89): p lies in the bottom face a–b–c, inside it by a
  // cross product of 4.6e-24 m² from its edge a–b, so the sliver a–p–b on the hull has a cross
  // product of exactly zero in doubles. Two tetrahedra meeting at p rest as the one they make.
  // c is placed so that the extremes along the 26 directions are c, b and the apex alone: their
  // hull is flat, so no point is thrown away before the triangulation and p reaches it.
  const double z = -0.0014563322662098576;
  const Vector3d a(-0.0064323886806702344, 0.0042212883696808095, z),
      b(-0.0044726049413251036, 0.0075217705706060985, z);
  const Vector3d p(-0.0055503603038252435, 0.0057067170422652027, z), c(-0.02, -0.01, z);
  const Vector3d apex = (a + b + c) / 3 + Vector3d(0, 0, 0.004);
  const Assembly halves = make_assembly(
      "halves", Units::m, {{"left", make_tetrahedron(c, a, p, apex)}, {"right", make_tetrahedron(c, p, b, apex)}});
  const Assembly whole = make_assembly("whole", Units::m, {{"tetrahedron", make_tetrahedron(c, a, b, apex)}});
  const auto expected = resting_poses(whole, {0}, 1e-7);
  const auto poses = resting_poses(halves, {0, 1}, 1e-7);
  REQUIRE_FALSE(expected.empty());
  REQUIRE(poses.size() == expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    CHECK((poses[k].gravity - expected[k].gravity).norm() < 1e-12);
    CHECK(poses[k].support.polygon.size() == expected[k].support.polygon.size());
    CHECK(poses[k].support.margin == doctest::Approx(expected[k].support.margin).epsilon(1e-9));
  }
}

TEST_CASE("blind peg: only along its axis, on both engines") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    const auto s = setup(fixtures::peg_blind_hole(), kind);
    const Removal r = remove(*s, {"peg"});
    REQUIRE(r.removable());
    CHECK((r.direction - Vector3d::UnitZ()).norm() < 1e-9);
    CHECK(r.distance == doctest::Approx(15));  // its foot (z 5) past the block's top (z 20)
    CHECK_FALSE(r.reoriented);
    for (const Vector3d& u : {Vector3d(1, 0, 0), Vector3d(0.05, 0, 1), Vector3d(0, -0.05, 1), Vector3d(0, 0, -1)}) {
      const Removal t = remove(*s, {"peg"}, u);
      CHECK(t.verdict == RemovalVerdict::locked);
      CHECK(blocker(*s, t) == "block");
    }
    CHECK(remove(*s, {"peg"}, Vector3d(0, 0, 2)).removable());
  }
}

TEST_CASE("a sealed part never leaves") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    const auto s = setup(fixtures::sealed_box(), kind);
    const Removal r = remove(*s, {"content"});
    CHECK(r.verdict == RemovalVerdict::locked);
    CHECK(blocker(*s, r) == "box");
    CHECK(remove(*s, {"content"}, Vector3d(0, 0, 1)).verdict == RemovalVerdict::locked);
    CHECK(r.directions_tried == 0);
  }
}

TEST_CASE("cube in the notch: the positive octant, and only it") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    const auto s = setup(fixtures::cube_notch(), kind);
    const Removal r = remove(*s, {"cube"});
    REQUIRE(r.removable());
    CHECK((r.direction - Vector3d(1, 1, 1).normalized()).norm() < 1e-6);
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz : {-1, 1}) {
          const Vector3d u(sx, sy, sz);
          CAPTURE(u.transpose());
          CHECK(remove(*s, {"cube"}, u).removable() == (sx > 0 && sy > 0 && sz > 0));
        }
    // on the octant's faces and edges it slides along the plate and still leaves
    CHECK(remove(*s, {"cube"}, Vector3d(1, 0, 0)).removable());
    CHECK(remove(*s, {"cube"}, Vector3d(1, 1, 0)).removable());
    CHECK(remove(*s, {"cube"}, Vector3d(0, 2, 1)).removable());
    CHECK_FALSE(remove(*s, {"cube"}, Vector3d(1, 1, -0.01)).removable());
  }
}

TEST_CASE("A alone is locked; A with B leaves upward") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    const auto s = setup(fixtures::a_needs_b(), kind);
    CHECK(remove(*s, {"A"}).verdict == RemovalVerdict::locked);
    const Removal ab = remove(*s, {"A", "B"});
    REQUIRE(ab.removable());
    CHECK((ab.direction - Vector3d::UnitZ()).norm() < 1e-9);
    CHECK(remove(*s, {"B"}).removable());                                // the cup lifts off A
    CHECK(remove(*s, {"base", "B"}).verdict == RemovalVerdict::locked);  // A is held between them
    CHECK(remove(*s, {"base"}).verdict == RemovalVerdict::unstable);     // A and B would float
  }
}

TEST_CASE("a moving set must be connected") {
  const auto s = setup(fixtures::table(), EngineKind::exact);
  CHECK(remove(*s, {"leg0", "leg1"}).verdict == RemovalVerdict::disconnected);
}

TEST_CASE("removing a leg of the three-legged table is unstable") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    const auto s = setup(fixtures::table(), kind);
    for (const char* leg : {"leg0", "leg1", "leg2"}) {
      const Removal r = remove(*s, {leg});
      CHECK(r.verdict == RemovalVerdict::unstable);
      CHECK(r.falling.size() == 3);  // the top on the other two legs
      CHECK(r.support_margin <= 0);
    }
    const Removal top = remove(*s, {"top"});
    CHECK(top.removable());  // each leg stands on its own foot
    CHECK(top.distance == 0);
  }
}

TEST_CASE("into the floor only: rejected, then accepted after turning the assembly over") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    const auto s = setup(flush_peg_upside_down(), kind);
    s->assembly.gravity = Vector3d(0, 0, 1);  // upside down: it stands on the block's top and the peg's end
    RemovalOptions no_turn;
    no_turn.reorient = false;
    const Removal stuck = remove(*s, {"peg"}, {}, no_turn);
    CHECK(stuck.verdict == RemovalVerdict::floor);
    const Removal r = remove(*s, {"peg"});
    REQUIRE(r.removable());
    CHECK(r.reoriented);
    CHECK((r.gravity - Vector3d(0, 0, -1)).norm() < 1e-9);  // turned back onto its bottom face
    CHECK((r.direction - Vector3d::UnitZ()).norm() < 1e-9);
    // upright, no turn is needed
    s->assembly.gravity = Vector3d(0, 0, -1);
    const Removal upright = remove(*s, {"peg"});
    CHECK(upright.removable());
    CHECK_FALSE(upright.reoriented);
  }
}

TEST_CASE("voxel and exact engines agree on every fixture at the default resolution" * test::native_only) {
  for (const Case& c : fixtures::all()) {
    const auto v = setup(c, EngineKind::voxel), e = setup(c, EngineKind::exact);
    std::vector<std::vector<std::string>> sets;
    for (const auto& p : c.parts) sets.push_back({p.name});
    if (c.name == "a_needs_b") sets.push_back({"A", "B"});
    for (const auto& set : sets) {
      CAPTURE(c.name);
      CAPTURE(set.front());
      const Removal rv = remove(*v, set), re = remove(*e, set);
      CHECK(enum_name(rv.verdict) == std::string(enum_name(re.verdict)));
      CHECK((rv.direction - re.direction).norm() < 1e-9);
      CHECK(rv.reoriented == re.reoriented);
      CHECK(rv.blocking_part == re.blocking_part);
    }
  }
}

TEST_CASE("voxel sweeps along an axis (run to run) meet what voxel-by-voxel walks meet") {
  // The same request along an axis and tilted by 1e-9 (which walks voxel by voxel; over these
  // lengths the tilt moves no ray out of its column): the same obstacle at the same distance.
  for (const Case& c : {products::module_box(), products::motor_driver(), fixtures::lip_over_block()}) {
    const auto s = setup(c, EngineKind::voxel, c.name == "lip_over_block" ? 0.5 : 1.5);
    const GeometryEngine& engine = *s->engine.engine;
    const std::size_t n = s->assembly.parts.size();
    std::vector<std::vector<std::size_t>> sets;
    for (std::size_t p = 0; p < n; ++p) sets.push_back({p});
    for (std::size_t p = 0; p + 1 < n; ++p) sets.push_back({p, p + 1});
    int hits = 0, free = 0;
    for (const auto& set : sets)
      for (int a = 0; a < 3; ++a)
        for (double sign : {1.0, -1.0}) {
          SweepRequest q;
          q.moving = set;
          q.obstacle.assign(n, 1);
          for (std::size_t m : set) q.obstacle[m] = 0;
          q.distance = s->assembly.bounds().diagonal().norm();
          q.direction = sign * Vector3d::Unit(a);
          const SweepHit along = engine.sweep(q);
          q.direction = (q.direction + Vector3d(1e-9, 1e-9, 1e-9)).normalized();
          const SweepHit walked = engine.sweep(q);
          CAPTURE(c.name);
          CAPTURE(set.front());
          CAPTURE(a);
          CAPTURE(sign);
          CHECK(along.free() == walked.free());
          CHECK(along.distance == doctest::Approx(walked.distance).epsilon(1e-9));
          q.distance = std::numeric_limits<double>::infinity();  // no bound: the same first obstacle
          q.direction = sign * Vector3d::Unit(a);
          CHECK(engine.sweep(q).part == along.part);
          // obstacles at one distance: the lowest index (the tilt decides the walk's ties)
          if (along.part != walked.part) CHECK(along.part < walked.part);
          (along.free() ? free : hits)++;
        }
    CHECK(hits > 0);
    CHECK(free > 0);
  }
}

TEST_CASE("a tilted voxel sweep meets the obstacle beyond a gap, past boxes beside its path, few or many") {
  // A 10 mm cube moving along (1, 0, 1)/√2 meets a box whose corner region it reaches when its own
  // far corner has gone 30 mm along x and z: at 30√2. Boxes beside the path (y from 20) are never
  // met; with 60 of them the sweep clips its rays to their union rather than to each.
  for (int beside : {3, 60}) {
    std::vector<PartMesh> parts{{"mover", make_box({0, 0, 0}, {10, 10, 10})},
                                {"far", make_box({40, 0, 40}, {50, 10, 50})}};
    for (int k = 0; k < beside; ++k) {
      const double x = 5.0 * (k % 12), z = 5.0 * (k / 12);
      parts.push_back({"beside" + std::to_string(k), make_box({x, 20, z}, {x + 4, 24, z + 4})});
    }
    const Assembly a = make_assembly("gap", Units::mm, parts);
    for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
      VoxelOptions o;
      o.resolution = 0.5;
      const EngineSetup e = make_engine(a, kind, o);
      SweepRequest q;
      q.moving = {0};
      q.obstacle.assign(a.parts.size(), 1);
      q.obstacle[0] = 0;
      q.direction = Vector3d(1, 0, 1).normalized();
      q.distance = 200;
      CAPTURE(beside);
      CAPTURE(enum_name(kind));
      const SweepHit hit = e.engine->sweep(q);
      CHECK(hit.part == 1);
      CHECK(hit.distance == doctest::Approx(30 * std::sqrt(2.0)).epsilon(kind == EngineKind::voxel ? 0.04 : 1e-6));
      std::vector<std::size_t> met = e.engine->obstacles_met(q);
      CHECK(met == std::vector<std::size_t>{1});
      q.distance = 40;  // short of it: free
      CHECK(e.engine->sweep(q).free());
    }
  }
}

TEST_CASE("the voxel engine reads the grid alone: a scene without its keys sweeps as one with them") {
  // tilted directions walk from the parts' surface voxels, which the engine finds in the grid
  for (const Case& c : {products::motor_driver(), fixtures::cube_notch(), fixtures::lip_over_block()}) {
    const Assembly a = assembly_of(c);
    VoxelOptions o;
    o.octrees = false;
    const VoxelScene keyed = voxelize(a, o);
    o.keep_keys = false;  // as make_engine voxelises
    const VoxelScene keyless = voxelize(a, o);
    REQUIRE(keyless.data().parts.front().keys.empty());
    const auto with = make_voxel_engine(keyed, a), without = make_voxel_engine(keyless, a);
    std::vector<Vector3d> directions;
    for (int a = 0; a < 3; ++a) directions.push_back(Vector3d::Unit(a)), directions.push_back(-Vector3d::Unit(a));
    for (double x : {-1.0, 1.0})
      for (double y : {-1.0, 1.0})
        for (double z : {-1.0, 1.0}) directions.push_back(Vector3d(x, 0.5 * y, 0.25 * z).normalized());
    int hits = 0;
    for (std::size_t p = 0; p < a.parts.size(); ++p)
      for (const Vector3d& u : directions) {
        const SweepRequest q = part_alone_along(a, p, u);
        const SweepHit h = with->sweep(q), k = without->sweep(q);
        CAPTURE(c.name);
        CAPTURE(p);
        CAPTURE(u.transpose());
        CHECK(k.part == h.part);
        CHECK(k.distance == h.distance);
        hits += !h.free();
      }
    CHECK(hits > 0);
  }
}

TEST_CASE("tight clearance: a grid coarser than the overhang decides wrongly, the exact engine right") {
  const Vector3d up = Vector3d::UnitZ();
  const auto exact = setup(fixtures::lip_over_block(), EngineKind::exact);
  const Removal e = remove(*exact, {"block"}, up);
  CHECK(e.verdict == RemovalVerdict::blocked);
  CHECK(blocker(*exact, e) == "lip");
  CHECK(e.blocked_at == doctest::Approx(5).epsilon(0.02));  // the 5 mm gap under the lip
  const auto fine = setup(fixtures::lip_over_block(), EngineKind::voxel);
  CHECK(fine->engine.engine->resolution() < 0.4);
  CHECK(blocker(*fine, remove(*fine, {"block"}, up)) == "lip");
  // 2 mm voxels: centres at odd millimetres, none under the 0.8 mm overhang at x 29.2..30
  const auto coarse = setup(fixtures::lip_over_block(), EngineKind::voxel, 2.0);
  CHECK(remove(*coarse, {"block"}, up).removable());  // wrong, and documented as such
  // left to choose, every engine finds a way out tilted away from the lip
  for (const Setup* s : {exact.get(), fine.get()}) {
    const Removal r = remove(*s, {"block"});
    REQUIRE(r.removable());
    CHECK(r.direction.x() < 0);
  }
}

TEST_CASE("removal answers do not depend on the thread count") {
  const auto s = setup(fixtures::slab_over_part(), EngineKind::voxel);
  omp_set_num_threads(1);
  const Removal one = remove(*s, {"cube"});
  omp_set_num_threads(2);
  const Removal two = remove(*s, {"cube"});
  REQUIRE(one.removable());
  CHECK(one.direction == two.direction);
  CHECK(one.directions_tried <= two.directions_tried);  // two threads sweep a wider batch
}

TEST_CASE("the products: the top covers leave upward, inner parts are held") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    const auto md = setup(products::motor_driver(), kind);
    const Removal top = remove(*md, {"top_cover"});
    REQUIRE(top.removable());
    CHECK(top.direction.z() > 0.99);
    CHECK_FALSE(remove(*md, {"motor"}).removable());
    const auto mb = setup(products::module_box(), kind);
    CHECK(remove(*mb, {"lid"}).verdict != RemovalVerdict::removable);  // the antenna passes through it
  }
}

TEST_CASE("the confirmed engine sweeps box meshes exactly at once off the axes, fine meshes on the voxels first") {
  // a block under a roof on a plate, and beside it a peg of 20,000 sides: the block's tilted sweep
  // is a few facets against thousands of surface voxels, so the exact engine answers it alone (and
  // its answer is the exact engine's own); straight up the voxels' runs answer first. The peg's
  // short tilted sweep is 20,000 facets against a few thousand voxel probes: the voxels look first.
  const Assembly a = make_assembly("roofed", Units::mm,
                                   {{"plate", make_box({-60, -60, -5}, {70, 70, 0})},
                                    {"block", make_box({0, 0, 0}, {10, 10, 10})},
                                    {"roof", make_box({0, 0, 50}, {10, 10, 52})},
                                    {"peg", make_cylinder({40, 40, 0}, 1, 4, 20000)}});
  const LiaisonGraph graph = find_contacts(a);
  const EngineSetup setup = make_engine(a, EngineKind::voxel, {}, true);
  auto request = [&](std::size_t moving, const Eigen::Vector3d& u, double distance) {
    SweepRequest q = part_alone_along(a, moving, u.normalized());
    q.touching = q.obstacle;
    q.distance = distance;
    q.tolerance = graph.distance_tolerance;
    return q;
  };
  const SweepRequest tilted = request(1, {1, 1, 2}, 60);
  const GeometryEngine::Look look = setup.engine->first_look(tilted);
  CHECK(look.settled);
  const SweepHit exact = setup.exact->sweep(tilted);
  CHECK(look.hit.part == exact.part);
  CHECK(look.hit.distance == exact.distance);
  CHECK(setup.tally->counts().exact_at_once == 1);
  // the blocking graph's question too (uncounted): every obstacle met, as the exact engine finds them
  CHECK(setup.engine->obstacles_met(tilted) == setup.exact->obstacles_met(tilted));
  setup.engine->first_look(request(1, {0, 0, 1}, 60));  // on the runs
  CHECK(setup.tally->counts().exact_at_once == 1);
  setup.engine->first_look(request(3, {1, 0, 3}, 0.5));  // the peg: on the voxels
  CHECK(setup.tally->counts().exact_at_once == 1);
  // off, every look is the voxels' first
  const EngineSetup voxels_first = make_engine(a, EngineKind::voxel, {}, true, ConfirmOptions{false});
  voxels_first.engine->first_look(tilted);
  CHECK(voxels_first.tally->counts().exact_at_once == 0);
}

TEST_CASE("the confirmed engine sweeps exactly only the first free direction of a batch, whatever the threads") {
  // a block on a plate under a roof 40 mm above it: straight up meets the roof far from the start
  // (the voxels' answer stands), while the tilted directions of the block's cone pass beside it.
  // Of each batch of directions only the first free one is read, so only it is swept exactly.
  const Assembly a = make_assembly("roofed", Units::mm,
                                   {{"plate", make_box({-60, -60, -5}, {70, 70, 0})},
                                    {"block", make_box({0, 0, 0}, {10, 10, 10})},
                                    {"roof", make_box({0, 0, 50}, {10, 10, 52})}});
  const LiaisonGraph graph = find_contacts(a);
  RemovalRequest off;
  off.moving = {1};
  off.reference = {0, 2};
  RemovalOptions options;
  options.check_stability = false;  // the roof floats: only the sweeps matter here
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    omp_set_num_threads(threads);
    // (box meshes: every sweep off the axes would be swept exactly at once, the cheaper way)
    const EngineSetup confirmed = make_engine(a, EngineKind::voxel, {}, true, ConfirmOptions{false});
    const Removal r = check_removal(a, graph, *confirmed.engine, off, options);
    REQUIRE(r.removable());
    CHECK(r.direction.z() < 0.99);  // not straight up: the roof is there
    const SweepCounts counts = confirmed.tally->counts();
    CHECK(counts.blocked_voxel >= 1);  // straight up, at the roof
    CHECK(counts.free_confirmed == 1);
    CHECK(counts.free_overturned == 0);
  }
  omp_set_num_threads(2);
}

TEST_CASE("every obstacle met, in one pass: what the first looks find one after another, on every engine") {
  // a row along x with a gap between each (A, B, C), D beside the row and E behind D: along +x A
  // meets B and C behind it, along +y D and E, along −x nothing
  const Assembly row = make_assembly("row", Units::mm,
                                     {{"A", make_box({0, 0, 0}, {10, 10, 10})},
                                      {"B", make_box({15, 2, 2}, {20, 8, 8})},
                                      {"C", make_box({30, 0, 0}, {35, 10, 10})},
                                      {"D", make_box({0, 20, 0}, {10, 25, 10})},
                                      {"E", make_box({4, 40, 4}, {6, 45, 6})}});
  const auto request = part_alone_along;
  for (EngineKind kind : {EngineKind::exact, EngineKind::voxel}) {
    VoxelOptions o;
    o.resolution = 0.5;
    const EngineSetup e = make_engine(row, kind, o);
    CAPTURE(enum_name(kind));
    CHECK(e.engine->obstacles_met(request(row, 0, Vector3d::UnitX())) == std::vector<std::size_t>{1, 2});
    CHECK(e.engine->obstacles_met(request(row, 0, Vector3d::UnitY())) == std::vector<std::size_t>{3, 4});
    CHECK(e.engine->obstacles_met(request(row, 0, -Vector3d::UnitX())).empty());
    const Vector3d tilted = Vector3d(1, 0.05, 0.02).normalized();
    CHECK(e.engine->obstacles_met(request(row, 0, tilted)) == std::vector<std::size_t>{1, 2});
  }
  // on real parts, every part and direction: the one pass gives the sets the repeated looks give
  std::vector<Vector3d> directions;
  for (int a = 0; a < 3; ++a) directions.push_back(Vector3d::Unit(a)), directions.push_back(-Vector3d::Unit(a));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  directions.push_back(Vector3d(-0.3, 1, -0.7).normalized());
  for (const Case& c : {products::module_box(), products::motor_driver(), fixtures::lip_over_block()})
    for (EngineKind kind : {EngineKind::exact, EngineKind::voxel}) {
      const auto s = setup(c, kind);
      const GeometryEngine& engine = *s->engine.engine;
      std::size_t several = 0;
      for (std::size_t p = 0; p < s->assembly.parts.size(); ++p)
        for (const Vector3d& u : directions) {
          const SweepRequest q = request(s->assembly, p, u);
          const std::vector<std::size_t> met = engine.obstacles_met(q);
          CAPTURE(c.name);
          CAPTURE(enum_name(kind));
          CAPTURE(p);
          CAPTURE(u.transpose());
          CHECK(met == engine.GeometryEngine::obstacles_met(q));
          several += met.size() > 1;
        }
      CHECK(several > 0);
    }
}

TEST_CASE("the obstacles a sweep meets, asked again among fewer, are the earlier answer's still in the way") {
  std::vector<Vector3d> directions;
  for (int a = 0; a < 3; ++a) directions.push_back(Vector3d::Unit(a)), directions.push_back(-Vector3d::Unit(a));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  const Assembly pump = load_assembly(std::filesystem::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "pump");
  for (const Assembly& a : {assembly_of(products::motor_driver()), pump}) {
    const EngineSetup confirmed = make_engine(a, EngineKind::voxel, {}, true);
    const EngineSetup exact = make_engine(a, EngineKind::exact, {});
    for (const GeometryEngine* inner : {confirmed.engine.get(), exact.engine.get()}) {
      SweepMemo answers(1 << 22);
      const auto memo = make_remembering_engine(*inner, answers);
      std::size_t asked_again = 0, several = 0;
      for (std::size_t p = 0; p < a.parts.size(); ++p)
        for (const Vector3d& u : directions) {
          const SweepRequest q = part_alone_along(a, p, u);
          const std::vector<std::size_t> all = memo->obstacles_met(q);
          several += all.size() > 1;
          // each obstacle met left out in turn, and every other part: what a fresh march finds
          for (std::size_t j = 0; j < a.parts.size(); ++j) {
            if (!q.obstacle[j]) continue;
            SweepRequest fewer = q;
            fewer.obstacle[j] = 0;
            CAPTURE(a.name);
            CAPTURE(p);
            CAPTURE(j);
            CAPTURE(u.transpose());
            CHECK(memo->obstacles_met(fewer) == inner->obstacles_met(fewer));
            ++asked_again;
          }
          // over another distance it is another sweep
          SweepRequest shorter = q;
          shorter.distance = 0.5 * q.distance;
          const std::size_t before = answers.given_again();
          CHECK(memo->obstacles_met(shorter) == inner->obstacles_met(shorter));
          CHECK(answers.given_again() == before);
        }
      CHECK(answers.given_again() == asked_again);
      CHECK(several > 0);
    }
  }
}

/// The pump and a copy of it moved by `shift` (parts n.. are the copy's), and a box lying on the
/// copy's base when `box_on_copy` (the last part): something the first pump does not have.
Assembly two_pumps(const Vector3d& shift, bool box_on_copy) {
  Assembly a = load_assembly(std::filesystem::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "pump");
  const std::size_t n = a.parts.size();
  for (std::size_t p = 0; p < n; ++p) {
    Part copy = a.parts[p];
    copy.name += " copy";
    copy.mesh = transformed(copy.mesh, Eigen::Isometry3d(Eigen::Translation3d(shift)));
    copy.mass = mass_properties(copy.mesh);
    a.parts.push_back(copy);
  }
  if (box_on_copy) {
    Box3 pump;  // the copy's
    for (std::size_t p = n; p < 2 * n; ++p) pump.extend(a.parts[p].mass.bounds);
    Part box = a.parts[n];
    box.name = "box";
    box.mesh = make_box(Vector3d(pump.min().x(), pump.min().y(), pump.max().z() + 50),
                        Vector3d(pump.max().x(), pump.max().y(), pump.max().z() + 60));
    box.mass = mass_properties(box.mesh);
    a.parts.push_back(box);
  }
  return a;
}

/// Part p of the pump (or of its copy, `copy`) along u, its own pump's parts in the way (and the box).
SweepRequest in_own_pump(const Assembly& a, std::size_t n, std::size_t p, bool copy, const Vector3d& u) {
  SweepRequest q;
  q.moving = {p + (copy ? n : 0)};
  q.obstacle.assign(a.parts.size(), 0);
  for (std::size_t j = 0; j < n; ++j) q.obstacle[j + (copy ? n : 0)] = j != p;
  if (a.parts.size() > 2 * n) q.obstacle[2 * n] = 1;
  q.distance = 300;
  q.direction = u;
  return q;
}

TEST_CASE("a sweep of a moved copy is answered by the first copy's, in the copy's parts, in any order") {
  // the second pump a non-integer way off, as a tiling's copies are (their vertices differ from the
  // first's by rounding): each sweep of a part of it among its own pump is the first pump's sweep
  const Vector3d shift(213.356627 + 1e-9, -97.0 / 3, 0);
  const Assembly a = two_pumps(shift, false);
  const std::size_t n = a.parts.size() / 2;
  const std::vector<std::size_t> shape = detail::same_shape_as(a);
  const EngineSetup exact = make_engine(a, EngineKind::exact, {});
  std::vector<Vector3d> directions;
  for (int k = 0; k < 3; ++k) directions.push_back(Vector3d::Unit(k)), directions.push_back(-Vector3d::Unit(k));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  std::atomic<std::size_t> copied{0}, copied_reversed{0};
  const auto copies = make_copies_engine(*exact.exact, a, shape, &copied);
  const auto reversed = make_copies_engine(*exact.exact, a, shape, &copied_reversed);
  std::size_t heavy = 0, blocked = 0;
  for (std::size_t p = 0; p < n; ++p)
    for (const Vector3d& u : directions) {
      const SweepRequest first = in_own_pump(a, n, p, false, u), second = in_own_pump(a, n, p, true, u);
      if (!(exact.exact->sweep_work(first) >= 256)) continue;
      ++heavy;
      const SweepHit own = exact.exact->sweep(second), of_first = exact.exact->sweep(first);
      // asked of the copy after the first pump, and of the copy first (another engine)
      (void)copies->sweep(first);
      const SweepHit later = copies->sweep(second);
      const SweepHit sooner = reversed->sweep(second);
      (void)reversed->sweep(first);
      CAPTURE(a.parts[p].name);
      CAPTURE(u.transpose());
      for (const SweepHit& h : {later, sooner}) {
        CHECK(h.part == (of_first.free() ? -1 : of_first.part + static_cast<int>(n)));
        CHECK(h.distance == of_first.distance);  // the first pump's, to the bit
        // and the copy's own sweep, to rounding: where two obstacles are met at the same distance
        // (at the start), rounding may name the other one first
        CHECK(h.free() == own.free());
        if (h.free() || own.free()) continue;
        CHECK(h.distance == doctest::Approx(own.distance).epsilon(1e-9));
        SweepRequest only = second;
        std::fill(only.obstacle.begin(), only.obstacle.end(), 0);
        only.obstacle[static_cast<std::size_t>(h.part)] = 1;
        CHECK(exact.exact->sweep(only).distance == doctest::Approx(own.distance).epsilon(1e-9));
      }
      blocked += !own.free();
    }
  CHECK(heavy >= 10);
  CHECK(blocked > 0);
  CHECK(copied.load() == heavy);           // every copy's sweep from the first pump's
  CHECK(copied_reversed.load() == heavy);  // the copy asked first: the first pump's swept, then given again

  // every other part in the way, both pumps', over a distance that does not reach the other pump:
  // the copy is still the first pump's (obstacles out of the sweep's reach need no counterpart),
  // for the first contact and for every obstacle met
  std::atomic<std::size_t> reached{0};
  const auto near = make_copies_engine(*exact.exact, a, shape, &reached);
  std::size_t near_heavy = 0;
  for (std::size_t p = 0; p < n; ++p)
    for (const Vector3d& u : directions) {
      SweepRequest first = in_own_pump(a, n, p, false, u), second = in_own_pump(a, n, p, true, u);
      for (SweepRequest* q : {&first, &second}) {
        q->distance = 20;
        std::fill(q->obstacle.begin(), q->obstacle.end(), 1);
        q->obstacle[q->moving.front()] = 0;
      }
      if (!(exact.exact->sweep_work(first) >= 256)) continue;
      ++near_heavy;
      (void)near->sweep(first);
      (void)near->obstacles_met(first);
      const SweepHit h = near->sweep(second), own = exact.exact->sweep(second);
      CAPTURE(a.parts[p].name);
      CAPTURE(u.transpose());
      CHECK(h.free() == own.free());
      if (!h.free()) CHECK(h.distance == doctest::Approx(own.distance).epsilon(1e-9));
      CHECK(near->obstacles_met(second) == exact.exact->obstacles_met(second));
    }
  CHECK(near_heavy == heavy);
  CHECK(reached.load() == 2 * heavy);

  // a box over the copy that the first pump does not have: the copy's sweep up, which meets it, is
  // its own; along most other directions the box is out of reach, and the first pump's answer holds
  const Assembly boxed = two_pumps(shift, true);
  const EngineSetup boxed_exact = make_engine(boxed, EngineKind::exact, {});
  std::atomic<std::size_t> boxed_copied{0};
  std::size_t copied_other = 0;
  const auto boxed_copies = make_copies_engine(*boxed_exact.exact, boxed, detail::same_shape_as(boxed), &boxed_copied);
  for (const Vector3d& u : directions) {
    // the whole first pump, then the whole copy, the box alone in the way (above the copy)
    SweepRequest whole = in_own_pump(boxed, n, 0, false, u);
    whole.moving.clear();
    for (std::size_t p = 0; p < n; ++p) whole.moving.push_back(p);
    std::fill(whole.obstacle.begin(), whole.obstacle.end(), 0);
    whole.obstacle[2 * n] = 1;
    (void)boxed_copies->sweep(whole);
    for (std::size_t& p : whole.moving) p += n;
    const std::size_t before = boxed_copied.load();
    const SweepHit h = boxed_copies->sweep(whole), own = boxed_exact.exact->sweep(whole);
    const bool up = u == Vector3d::UnitZ();
    CAPTURE(u.transpose());
    CHECK(h.part == own.part);
    CHECK(h.distance == own.distance);
    CHECK(h.free() == !up);
    if (up) CHECK(boxed_copied.load() == before);  // not the first pump's: the box is in its way
    else copied_other += boxed_copied.load() - before;
  }
  CHECK(copied_other >= 4);  // the box out of reach (its box off the sweep's), the first pump's
}

TEST_CASE("a moved copy's sweeps through its first copy's scene are its own, to the bit, on the exact engine") {
  // the exact engine queries a copy's triangles in the first copy's Embree scene, moved; the same
  // assembly with the first pump's triangles listed from another corner (the same surfaces, no
  // longer copies of the second's) gives the second pump scenes of its own
  const Vector3d shift(213.356627 + 1e-9, -97.0 / 3, 0);
  const Assembly shared = two_pumps(shift, false);
  const std::size_t n = shared.parts.size() / 2;
  Assembly own = shared;
  for (std::size_t p = 0; p < n; ++p) {
    Triangles& t = own.parts[p].mesh.triangles;
    for (Eigen::Index k = 0; k < t.rows(); ++k) t.row(k) = Eigen::RowVector3i(t(k, 1), t(k, 2), t(k, 0));
  }
  for (std::size_t p = 0; p < n; ++p) {
    CHECK(detail::same_shape_as(shared)[p + n] == p);
    CHECK(detail::same_shape_as(own)[p + n] == p + n);
  }
  const EngineSetup a = make_engine(shared, EngineKind::exact, {}), b = make_engine(own, EngineKind::exact, {});
  std::vector<Vector3d> directions;
  for (int k = 0; k < 3; ++k) directions.push_back(Vector3d::Unit(k)), directions.push_back(-Vector3d::Unit(k));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  auto same = [](const SweepHit& x, const SweepHit& y) {
    return x.part == y.part && x.distance == y.distance && x.first == y.first;
  };
  std::size_t blocked = 0, proven = 0;
  for (std::size_t p = 0; p < n; ++p)
    for (const Vector3d& u : directions) {
      const SweepRequest q = in_own_pump(shared, n, p, true, u);
      CAPTURE(shared.parts[p].name);
      CAPTURE(u.transpose());
      const SweepHit hit = a.exact->sweep(q);
      CHECK(same(hit, b.exact->sweep(q)));
      CHECK(same(a.exact->contact_within(q, 50), b.exact->contact_within(q, 50)));
      CHECK(a.exact->obstacles_met(q) == b.exact->obstacles_met(q));
      // the proof of a collision near the first contact: the moving part's point queries too
      if (hit.free()) continue;
      ++blocked;
      const Vector3d where = shared.parts[p + n].mesh.vertices.row(0).transpose();
      const SweepHit near = a.exact->collision_near(q, where, 5);
      CHECK(same(near, b.exact->collision_near(q, where, 5)));
      proven += !near.free();
    }
  CHECK(blocked >= 10);
  CHECK(proven > 0);
}

TEST_CASE("a sweep memo renumbered into a joined assembly answers the kept parts' sweeps, and nothing else") {
  // parts 0 and 1 of eight joined into a unit (part 0 of seven), parts 2..7 become 1..6
  auto request = [](std::vector<std::size_t> moving, std::size_t parts, std::vector<std::size_t> obstacles) {
    SweepRequest q;
    q.moving = std::move(moving);
    q.obstacle.assign(parts, 0);
    for (std::size_t j : obstacles) q.obstacle[j] = 1;
    q.direction = Vector3d::UnitZ();
    q.distance = 10;
    return q;
  };
  SweepMemo memo(1 << 20);
  memo.keep(request({5}, 8, {2, 6, 7}), SweepHit{6, 2.5});
  memo.keep(request({3}, 8, {2, 4}), SweepHit{});
  memo.keep(request({5}, 8, {1, 6}), SweepHit{1, 1.0});  // meets a part now joined
  memo.keep(request({0}, 8, {6}), SweepHit{});           // moves one
  const std::unique_ptr<SweepMemo> moved = memo.renumbered({-1, -1, 1, 2, 3, 4, 5, 6});
  std::optional<SweepHit> hit = moved->find(request({4}, 7, {1, 5, 6}));
  REQUIRE(hit);
  CHECK(hit->part == 5);
  CHECK(hit->distance == 2.5);
  hit = moved->find(request({4}, 7, {5}));  // among fewer obstacles, the one met among them
  REQUIRE(hit);
  CHECK(hit->part == 5);
  hit = moved->find(request({2}, 7, {1, 3}));
  REQUIRE(hit);
  CHECK(hit->free());
  CHECK_FALSE(moved->find(request({4}, 7, {0, 5})));  // the unit in the way: swept again
  CHECK_FALSE(moved->find(request({0}, 7, {5})));     // the unit moving
  CHECK_FALSE(moved->find(request({5}, 7, {2, 6})));  // the old numbers are not the new
  CHECK(moved->given_again() == 3);
}

TEST_CASE("a sweep asked again is answered as before, and only the same sweep") {
  std::vector<Vector3d> directions;
  for (int a = 0; a < 3; ++a) directions.push_back(Vector3d::Unit(a)), directions.push_back(-Vector3d::Unit(a));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  std::size_t confirmations = 0;
  for (const Case& c : {products::motor_driver(), fixtures::lip_over_block()}) {
    const Assembly a = assembly_of(c);
    const EngineSetup confirmed = make_engine(a, EngineKind::voxel, {}, true);
    const EngineSetup exact = make_engine(a, EngineKind::exact, {});
    for (const GeometryEngine* inner : {confirmed.engine.get(), exact.engine.get()}) {
      const bool voxels = inner->kind() == EngineKind::voxel;
      SweepMemo answers(1 << 20);
      const auto memo = make_remembering_engine(*inner, answers);
      std::size_t asked = 0, settled_again = 0;
      for (int round = 0; round < 2; ++round)
        for (std::size_t p = 0; p < a.parts.size(); ++p)
          for (const Vector3d& u : directions) {
            const SweepRequest q = part_alone_along(a, p, u);
            const SweepHit expected = inner->sweep(q);
            // the removal check's way: a first look, settled if it is not
            const GeometryEngine::Look look = memo->first_look(q);
            const SweepHit got = look.settled ? look.hit : memo->settle(q, look.hit);
            CAPTURE(c.name);
            CAPTURE(voxels);
            CAPTURE(round);
            CAPTURE(p);
            CAPTURE(u.transpose());
            CHECK(got.part == expected.part);
            CHECK(got.distance == expected.distance);
            CHECK(memo->sweep(q).distance == expected.distance);
            asked += round == 0;
            settled_again += round == 1 && !look.settled;
          }
      // exact: each first look kept, then given again to sweep() and to the second round's look and
      // sweep(); voxels: only the exact confirmations (settle) kept, and given again in round two
      CHECK(answers.given_again() == (voxels ? settled_again : 3 * asked));
      if (voxels) confirmations += settled_again;
    }
    // not the same sweep: another tolerance, another direction, another distance, one obstacle more
    SweepMemo answers(1 << 20);
    const auto memo = make_remembering_engine(*exact.engine, answers);
    SweepRequest q = part_alone_along(a, 0, Vector3d::UnitZ());
    q.obstacle[1] = 0;
    (void)memo->sweep(q);
    SweepRequest other = q;
    other.tolerance = 1e-3;
    (void)memo->sweep(other);
    other = q;
    other.direction = Vector3d(0, std::nextafter(0.0, 1.0), 1);
    (void)memo->sweep(other);
    other = q;
    other.distance = std::nextafter(q.distance, 2 * q.distance);
    (void)memo->sweep(other);
    other = q;
    other.obstacle[1] = 1;
    (void)memo->sweep(other);
    CHECK(answers.given_again() == 0);
    // a shorter sweep: answered if the longer one was free, else swept
    other = q;
    other.distance = std::nextafter(q.distance, 0.0);
    const bool free = exact.engine->sweep(q).free();
    (void)memo->sweep(other);
    CHECK(answers.given_again() == (free ? 1 : 0));
    const std::size_t before_touching = answers.given_again();
    // `touching` changes no answer
    other = q;
    other.touching.assign(a.parts.size(), 1);
    (void)memo->sweep(other);
    CHECK(answers.given_again() == before_touching + 1);
  }
  CHECK(confirmations > 0);
  // full, it keeps what it has and sweeps the rest
  const Assembly a = assembly_of(fixtures::lip_over_block());
  const EngineSetup exact = make_engine(a, EngineKind::exact, {});
  SweepMemo answers(200);  // room for one sweep
  const auto memo = make_remembering_engine(*exact.engine, answers);
  const SweepRequest up = part_alone_along(a, 0, Vector3d::UnitZ()), down = part_alone_along(a, 0, -Vector3d::UnitZ());
  for (int k = 0; k < 2; ++k) {
    CHECK(memo->sweep(up).part == exact.engine->sweep(up).part);
    CHECK(memo->sweep(down).part == exact.engine->sweep(down).part);
  }
  CHECK(answers.given_again() == 1);
}

TEST_CASE("a sweep among fewer obstacles is answered as a new sweep would be") {
  // every part swept along several directions among every other part, then among random subsets of
  // them, over its whole distance or a random shorter one: each answer the memory gives is the
  // exact engine's, bit for bit
  std::vector<Vector3d> directions;
  for (int a = 0; a < 3; ++a) directions.push_back(Vector3d::Unit(a)), directions.push_back(-Vector3d::Unit(a));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  directions.push_back(Vector3d(-0.3, 1, -0.7).normalized());
  std::mt19937 random(7);
  std::size_t answered = 0, hits_answered = 0, shorter_answered = 0, asked = 0;
  for (const Case& c : {products::motor_driver(), products::module_box(), fixtures::lip_over_block()}) {
    const Assembly a = assembly_of(c);
    const EngineSetup exact = make_engine(a, EngineKind::exact, {});
    SweepMemo answers(1 << 22);
    const auto memo = make_remembering_engine(*exact.engine, answers);
    for (std::size_t p = 0; p < a.parts.size(); ++p)
      for (const Vector3d& u : directions) {
        const SweepRequest all = part_alone_along(a, p, u);
        (void)memo->sweep(all);
        for (int trial = 0; trial < 6; ++trial) {
          SweepRequest q = all;
          for (std::size_t j = 0; j < a.parts.size(); ++j)
            if (j != p && random() % 3 == 0) q.obstacle[j] = 0;
          if (trial % 2) q.distance *= std::uniform_real_distribution<double>(0.2, 1.0)(random);
          const std::size_t before = answers.given_again();
          const SweepHit got = memo->sweep(q);
          const SweepHit expected = exact.engine->sweep(q);
          CAPTURE(c.name);
          CAPTURE(p);
          CAPTURE(u.transpose());
          CAPTURE(trial);
          CHECK(got.part == expected.part);
          CHECK(got.distance == expected.distance);
          const bool whole = q.distance == all.distance;
          asked += whole;
          if (answers.given_again() > before)
            answered += whole, hits_answered += !got.free(), shorter_answered += !whole;
        }
      }
  }
  // most of those over the whole distance are answered from memory, blocked ones among them (the
  // obstacle met first still there), and shorter free ones too
  CHECK(answered > asked / 2);
  CHECK(hits_answered > 0);
  CHECK(shorter_answered > 0);
}

TEST_CASE("a run's remembered resting poses are those found from every vertex") {
  // built from the parts' own hull corners, for sets of real parts (curved, so most vertices are
  // not corners) and of boxes (whose faces hold other boxes' corners); asked twice, the second from
  // memory
  const Assembly pump = load_assembly(test::real_cad("pump"));
  const Assembly bricks = assembly_of(products::module_box());
  std::mt19937 random(11);
  for (const Assembly* a : {&pump, &bricks}) {
    PoseMemo memo(*a);
    const double tol = default_contact_tolerance(*a);
    std::size_t compared = 0;
    for (int trial = 0; trial < 24; ++trial) {
      std::vector<std::size_t> parts;
      for (std::size_t p = 0; p < a->parts.size(); ++p)
        if (trial == 0 || random() % 3 == 0) parts.push_back(p);
      if (parts.empty()) continue;
      const std::vector<RestingPose> expected = resting_poses(*a, parts, tol);
      for (int round = 0; round < 2; ++round) {
        const std::vector<RestingPose> got = resting_poses(*a, parts, tol, &memo);
        CAPTURE(a->name);
        CAPTURE(trial);
        REQUIRE(got.size() == expected.size());
        for (std::size_t k = 0; k < got.size(); ++k) {
          CHECK((got[k].gravity - expected[k].gravity).norm() < 1e-12);
          CHECK(got[k].support.margin == doctest::Approx(expected[k].support.margin).epsilon(1e-9));
          ++compared;
        }
      }
    }
    CHECK(compared > 0);
    CHECK(memo.answered() == memo.asked() / 2);
  }
}

TEST_CASE("a moved copy of a set rests as that set does, moved, whichever is asked first") {
  const Vector3d shift(213.356627 + 1e-9, -97.0 / 3, 0);
  const Assembly a = two_pumps(shift, false);
  const std::size_t n = a.parts.size() / 2;
  const double tol = default_contact_tolerance(a);
  std::mt19937 random(23);
  PoseMemo memo(a);
  std::size_t compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<std::size_t> first, copy;
    for (std::size_t p = 0; p < n; ++p)
      if (trial == 0 || random() % 3 == 0) first.push_back(p), copy.push_back(p + n);
    if (first.empty()) continue;
    // the copy first: its poses are the first set's (found then), moved; the first set's from memory
    const std::size_t answered = memo.answered();
    const std::vector<RestingPose> moved = memo.poses(copy, tol);
    CHECK(memo.answered() == answered);
    const std::vector<RestingPose> own = memo.poses(first, tol);
    CHECK(memo.answered() == answered + 1);
    const std::vector<RestingPose> direct = resting_poses(a, copy, tol);
    CAPTURE(trial);
    REQUIRE(moved.size() == own.size());
    REQUIRE(moved.size() == direct.size());
    for (std::size_t k = 0; k < moved.size(); ++k) {
      CHECK(std::memcmp(moved[k].gravity.data(), own[k].gravity.data(), sizeof(double) * 3) == 0);
      CHECK(moved[k].support.margin == own[k].support.margin);
      CHECK(moved[k].support.stable == own[k].support.stable);
      CHECK((moved[k].support.centre_of_mass - own[k].support.centre_of_mass - shift).norm() < 1e-9);
      REQUIRE(moved[k].support.polygon.size() == own[k].support.polygon.size());
      for (std::size_t c = 0; c < own[k].support.polygon.size(); ++c)
        CHECK((moved[k].support.polygon[c] - own[k].support.polygon[c] - shift).norm() < 1e-9);
      // and what the copy's own vertices give, to rounding (which may order two poses whose
      // gravities tie to rounding the other way)
      const auto same = std::find_if(direct.begin(), direct.end(), [&](const RestingPose& d) {
        return (d.gravity - moved[k].gravity).norm() < 1e-12;
      });
      REQUIRE(same != direct.end());
      CHECK(moved[k].support.margin == doctest::Approx(same->support.margin).epsilon(1e-9));
      CHECK((moved[k].support.centre_of_mass - same->support.centre_of_mass).norm() < 1e-9);
      ++compared;
    }
  }
  CHECK(compared > 10);
  // a set of both pumps is no copy of anything before it: found on its own
  const std::size_t answered = memo.answered();
  const std::vector<RestingPose> both = memo.poses({0, n + 1}, tol);
  CHECK(memo.answered() == answered);
  CHECK(both.size() == resting_poses(a, {0, n + 1}, tol).size());
}

TEST_CASE("a set resting on a flat face of its own has that pose without its hull, bit for bit") {
  // PoseMemo::pose_on_axis answers only where it is certain to give what the hull gives: then the
  // pose is in resting_poses' list with the same gravity, margin and polygon, to the last bit
  // (the turn-over of a removal check takes it instead of the list). Walls of bricks and towers of
  // plates, whose faces hold many parts' corners; the pump, curved, where it mostly declines.
  const Assembly pump = load_assembly(test::real_cad("pump"));
  const Assembly bricks = assembly_of(generate({GeneratedKind::bricks, 100, 3}));
  const Assembly tower = assembly_of(generate({GeneratedKind::tower, 60, 3}));
  std::size_t answered = 0, declined = 0;
  std::mt19937 random(17);
  for (const Assembly* a : {&bricks, &tower, &pump}) {
    PoseMemo memo(*a);
    const double tol = default_contact_tolerance(*a);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<std::size_t> parts;
      for (std::size_t p = 0; p < a->parts.size(); ++p)
        if (trial == 0 || random() % 4 != 0) parts.push_back(p);
      const std::vector<RestingPose> all = resting_poses(*a, parts, tol);
      for (int axis = 0; axis < 6; ++axis) {
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        g[axis % 3] = axis < 3 ? 1 : -1;
        const std::optional<RestingPose> fast = memo.pose_on_axis(parts, g, tol);
        if (!fast) {
          ++declined;
          continue;
        }
        ++answered;
        CAPTURE(a->name);
        CAPTURE(trial);
        CAPTURE(axis);
        const auto same = std::find_if(all.begin(), all.end(), [&](const RestingPose& p) {
          return std::memcmp(p.gravity.data(), fast->gravity.data(), sizeof(double) * 3) == 0;
        });
        REQUIRE(same != all.end());
        CHECK(same->support.margin == fast->support.margin);
        CHECK(same->support.centre_of_mass == fast->support.centre_of_mass);
        REQUIRE(same->support.polygon.size() == fast->support.polygon.size());
        for (std::size_t k = 0; k < fast->support.polygon.size(); ++k)
          CHECK(same->support.polygon[k] == fast->support.polygon[k]);
      }
    }
  }
  CHECK(answered > 100);
  CHECK(declined > 50);
}

TEST_CASE("resting poses asked for ahead are those found when asked, in any order, from any thread") {
  // PoseMemo::prefetch finds a set's poses on the memo's own thread; a question for a set on its way
  // waits for it, one for a set still waiting finds it itself, and the order of the parts given
  // does not matter. Every answer equals resting_poses' own.
  const Assembly pump = load_assembly(test::real_cad("pump"));
  const double tol = default_contact_tolerance(pump);
  std::mt19937 random(5);
  std::vector<std::vector<std::size_t>> sets;
  for (int k = 0; k < 16; ++k) {
    std::vector<std::size_t> parts;
    for (std::size_t p = 0; p < pump.parts.size(); ++p)
      if (random() % 2 == 0) parts.push_back(p);
    if (parts.size() > 1) sets.push_back(parts);
  }
  REQUIRE(sets.size() > 8);
  std::vector<std::vector<RestingPose>> expected;
  for (const auto& parts : sets) expected.push_back(resting_poses(pump, parts, tol));
  PoseMemo memo(pump);
  for (const auto& parts : sets) memo.prefetch(parts, tol);
  std::vector<std::vector<RestingPose>> got(sets.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(2)
  for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(sets.size()) - 1; k >= 0; --k) {
    std::vector<std::size_t> reversed(sets[static_cast<std::size_t>(k)].rbegin(),
                                      sets[static_cast<std::size_t>(k)].rend());
    got[static_cast<std::size_t>(k)] = memo.poses(reversed, tol);
  }
  for (std::size_t k = 0; k < sets.size(); ++k) {
    CAPTURE(k);
    REQUIRE(got[k].size() == expected[k].size());
    for (std::size_t i = 0; i < got[k].size(); ++i) {
      CHECK((got[k][i].gravity - expected[k][i].gravity).norm() < 1e-12);
      CHECK(got[k][i].support.margin == doctest::Approx(expected[k][i].support.margin).epsilon(1e-9));
    }
  }
  // asked again: every one from memory, however the first answers were found
  const std::size_t answered = memo.answered();
  for (const auto& parts : sets) memo.poses(parts, tol);
  CHECK(memo.answered() == answered + sets.size());
  CHECK(memo.asked() == 2 * sets.size());
}

TEST_CASE("resting poses do not depend on how the hull's flat faces were triangulated") {
  // CGAL triangulates a flat face of the hull one way or another depending on where its nodes were
  // allocated (so on the thread): pump-threaded's plan changed gravity in the last bit from run to
  // run. Listing the same box's corners in another order makes it choose other diagonals.
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(0.3, Vector3d::UnitZ()) * Eigen::AngleAxisd(0.7, Vector3d(1, 2, 0).normalized())).matrix();
  int compared = 0;
  for (const Vector3d& size : {Vector3d(10, 10, 10), Vector3d(30, 7, 3.3), Vector3d(1.7, 2.9, 0.31)}) {
    TriMesh box = make_box(Vector3d::Zero(), size);
    for (Eigen::Index v = 0; v < box.vertex_count(); ++v)
      box.vertices.row(v) = (tilt * box.vertices.row(v).transpose() + Vector3d(3, -2, 40)).transpose();
    std::vector<RestingPose> first;
    for (int shift = 0; shift < static_cast<int>(box.vertex_count()); ++shift) {
      TriMesh turned = box;
      const auto n = static_cast<int>(box.vertex_count());
      for (int v = 0; v < n; ++v) turned.vertices.row((v + shift) % n) = box.vertices.row(n - 1 - v);
      for (Eigen::Index t = 0; t < box.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) turned.triangles(t, k) = (n - 1 - box.triangles(t, k) + shift) % n;
      const std::vector<RestingPose> poses =
          resting_poses(make_assembly("box", Units::mm, {{"box", turned}}), {0}, 1e-6);
      REQUIRE(poses.size() == 6);
      if (first.empty()) first = poses;
      CAPTURE(size.transpose());
      CAPTURE(shift);
      for (std::size_t i = 0; i < poses.size(); ++i) {
        CHECK(poses[i].gravity.x() == first[i].gravity.x());  // bit for bit
        CHECK(poses[i].gravity.y() == first[i].gravity.y());
        CHECK(poses[i].gravity.z() == first[i].gravity.z());
        CHECK(poses[i].support.margin == first[i].support.margin);
        ++compared;
      }
    }
  }
  CHECK(compared == 3 * 8 * 6);
}

namespace {

/// A 10 mm box, a plate 20 mm ahead of its front (x = 10), and a fin 0.1 mm thin 5 mm ahead of
/// its front at `edge` (a point near the front face's rim, x = 1), in the box's path along +x.
Assembly fin_before_plate(const Vector3d& edge) {
  const Vector3d fin = edge + Vector3d(14, 0, 0);
  return make_assembly("fin before plate", Units::mm,
                       {{"box", make_box({0, 0, 0}, {10, 10, 10})},
                        {"plate", make_box({30, -5, -5}, {31, 15, 15})},
                        {"fin", make_box(fin - Vector3d(0, 0.05, 0.5), fin + Vector3d(2, 0.05, 0.5))}});
}

}  // namespace

TEST_CASE(
    "a collision proven by rays is a collision the exact sweep finds no later; nothing is proven where the "
    "parts slide or where the only crossing lies inside the moving part as it stands" *
    test::native_only) {
  // a pin in a bore of the same radius: pushed sideways it is in the plate at once; lifted along
  // its axis it slides out and nothing can be proven
  const Assembly pin = assembly_of(fixtures::pin_through_hole());
  const EngineSetup exact = make_engine(pin, EngineKind::exact, {});
  const SweepRequest sideways = part_alone_along(pin, 1, Vector3d::UnitX());
  const SweepHit pushed = exact.engine->collision_near(sideways, Vector3d(25, 20, 5), 2);
  REQUIRE(!pushed.free());
  CHECK(pushed.part == 0);
  CHECK(!pushed.first);
  CHECK(pushed.distance < 1e-3);  // in the plate at once
  // the exact sweep's first contact is where the overlap passes ε
  CHECK(exact.engine->sweep(sideways).distance <= pushed.distance + 2 * default_contact_tolerance(pin));
  // the voxel engine's sweep along the axis says where its ray started, beside the bore, and the
  // rays from there prove it
  const EngineSetup voxels = make_engine(pin, EngineKind::voxel, {});
  SweepRequest touching = sideways;
  touching.touching.assign(pin.parts.size(), 0);
  touching.touching[0] = 1;
  const SweepHit looked = voxels.engine->sweep(touching);
  REQUIRE(looked.part == 0);
  REQUIRE(looked.where.allFinite());
  CHECK((looked.where.cast<double>() - Vector3d(20, 20, looked.where.z())).norm() ==
        doctest::Approx(5).epsilon(0.3));  // about the pin's radius from its axis
  CHECK(!exact.engine->collision_near(sideways, looked.where.cast<double>(), 2 * voxels.engine->resolution()).free());
  const SweepRequest up = part_alone_along(pin, 1, Vector3d::UnitZ());
  REQUIRE(exact.engine->sweep(up).free());
  for (const Vector3d& where : {Vector3d(20, 20, 20), Vector3d(25, 20, 5), Vector3d(25, 20, 10)})
    CHECK(exact.engine->collision_near(up, where, 6).free());

  // blocks overlapping by half a millimetre as exported: the proof is the crossing out of the
  // obstacle past the moving block's face, no nearer than the first contact
  const Assembly overlapping =
      make_assembly("overlapping", Units::mm,
                    {{"a", make_box({0, 0, 0}, {10, 10, 10})}, {"b", make_box({9.5, -2, -2}, {20, 12, 12})}});
  const EngineSetup both = make_engine(overlapping, EngineKind::exact, {});
  const SweepRequest into = part_alone_along(overlapping, 0, Vector3d::UnitX());
  const SweepHit crossed = both.engine->collision_near(into, Vector3d(10, 5, 5), 3);
  REQUIRE(!crossed.free());
  CHECK(crossed.part == 1);
  CHECK(crossed.distance == doctest::Approx(10).epsilon(0.01));
  CHECK(both.engine->sweep(into).distance <= crossed.distance + 2 * default_contact_tolerance(overlapping));
  CHECK(both.engine->collision_near(part_alone_along(overlapping, 0, -Vector3d::UnitX()), Vector3d(0, 5, 5), 3).free());

  // a part of two blocks with a pebble inside the far one as it stands: every crossing of the
  // pebble by a ray from the near block's front lies inside the moving part's start
  TriMesh two = make_box({0, 0, 0}, {2, 10, 10});
  append(two, make_box({6, 0, 0}, {10, 10, 10}));
  LoadOptions overlaps;
  overlaps.check_overlaps = false;  // the pebble lies wholly inside the far block
  const Assembly pebble =
      make_assembly("pebble", Units::mm, {{"two", two}, {"pebble", make_box({7, 1, 1}, {8, 9, 9})}}, overlaps);
  const EngineSetup inner = make_engine(pebble, EngineKind::exact, {});
  SweepRequest along = part_alone_along(pebble, 0, Vector3d::UnitX());
  along.distance = 6;  // the near block's front reaches into the pebble, the far one's nothing
  CHECK(inner.engine->collision_near(along, Vector3d(2, 5, 5), 3).free());

  // a sheet thinner than the tolerance lying on a block, lifted: a point 2ε below its top lies
  // outside it, in the block, whose top the ray crosses first; nothing is proven (a point
  // outside the moving part proves nothing), and nothing is met
  const Assembly sheet =
      make_assembly("sheet", Units::mm,
                    {{"block", make_box({0, 0, -5}, {10, 10, 0})}, {"sheet", make_box({0, 0, 0.01}, {10, 10, 0.21})}});
  const EngineSetup lifted = make_engine(sheet, EngineKind::exact, {});
  SweepRequest lift = part_alone_along(sheet, 1, Vector3d::UnitZ());
  lift.tolerance = 0.5;
  REQUIRE(lifted.engine->sweep(lift).free());
  CHECK(lifted.engine->collision_near(lift, Vector3d(5, 5, 0.21), 4).free());

  // on real parts, every part and direction where the voxels met something: what is proven from
  // where their ray started is an obstacle the exact sweep of it alone meets, about where the proof
  // says the surfaces meet: no later than that plus the proving point's depth along its ray (at
  // most 2ε over the least facing a tried triangle has, a quarter)
  std::vector<Vector3d> directions;
  for (int a = 0; a < 3; ++a) directions.push_back(Vector3d::Unit(a)), directions.push_back(-Vector3d::Unit(a));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  directions.push_back(Vector3d(-0.3, 1, -0.7).normalized());
  directions.push_back(Vector3d(0.2, -0.1, 1).normalized());
  const Assembly pump = load_assembly(std::filesystem::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "pump");
  std::size_t proven = 0, tried = 0;
  for (const Assembly& a : {assembly_of(products::motor_driver()), assembly_of(fixtures::lip_over_block()), pump}) {
    const EngineSetup real = make_engine(a, EngineKind::exact, {});
    const EngineSetup voxels = make_engine(a, EngineKind::voxel, {});
    const double radius = 2 * voxels.engine->resolution(), eps = default_contact_tolerance(a);
    for (std::size_t p = 0; p < a.parts.size(); ++p)
      for (const Vector3d& u : directions) {
        const SweepRequest q = part_alone_along(a, p, u);
        const SweepHit looked = voxels.engine->sweep(q);
        if (looked.free() || !looked.where.allFinite()) continue;
        ++tried;
        const SweepHit proof = real.engine->collision_near(q, looked.where.cast<double>(), radius);
        if (proof.free()) continue;
        ++proven;
        CAPTURE(a.name);
        CAPTURE(p);
        CAPTURE(u.transpose());
        CHECK(!proof.first);
        CHECK(proof.distance <= q.distance);
        SweepRequest alone = q;
        alone.obstacle.assign(a.parts.size(), 0);
        alone.obstacle[static_cast<std::size_t>(proof.part)] = 1;
        const SweepHit met = real.engine->sweep(alone);
        REQUIRE(!met.free());
        CHECK(met.distance <= proof.distance + 8 * eps + 1e-6 * (1 + proof.distance));
      }
  }
  CHECK(tried > 0);
  CHECK(proven > tried / 4);
}

TEST_CASE(
    "an exact sweep told how near to look finds the first contact nearer than that, or none; told to "
    "stop at a collision, one that near" *
    test::native_only) {
  // the first contact comes from the last prism swept: a plate far ahead of a box's whole front,
  // a fin nearer ahead of one edge of it, at each edge in turn (whichever of the front face's
  // triangles is swept first, the nearer contact is found after the farther one); the fin is
  // thinner than 2ε, so that its own faces swept back find nothing
  for (const Vector3d& edge : {Vector3d(1, 1, 5), Vector3d(1, 9, 5), Vector3d(1, 5, 1), Vector3d(1, 5, 9)}) {
    const Assembly a = fin_before_plate(edge);
    const EngineSetup exact = make_engine(a, EngineKind::exact, {});
    SweepRequest q = part_alone_along(a, 0, Vector3d::UnitX());
    q.tolerance = 0.2;
    CAPTURE(edge.transpose());
    const SweepHit first = exact.engine->sweep(q);
    CHECK(first.part == 2);
    CHECK(first.distance == doctest::Approx(5));
    for (const double within : {6.0, 25.0}) {
      const SweepHit near = exact.engine->sweep_within(q, within);
      CHECK(near.part == 2);
      CHECK(near.distance == first.distance);
      // told to stop at the first collision it comes upon: the fin or the plate, either real
      const SweepHit any = exact.engine->contact_within(q, within);
      REQUIRE(!any.free());
      CHECK(!any.first);
      if (within < 20) CHECK(any.part == 2);
      CHECK(any.distance == doctest::Approx(any.part == 1 ? 20 : 5));
    }
    CHECK(exact.engine->sweep_within(q, 4).free());
    CHECK(exact.engine->contact_within(q, 4).free());
  }
  // the same when only the obstacles' faces, swept back, can find it: a blade thinner than 2ε going
  // edge first sweeps no prism of its own (the plate is swept back before the pin)
  const Assembly blade = make_assembly("blade", Units::mm,
                                       {{"blade", make_box({0, 0, 0}, {10, 0.3, 10})},
                                        {"plate", make_box({30, -5, -5}, {31, 15, 15})},
                                        {"pin", make_box({15, -1, 4}, {17, 1.3, 6})}});
  const EngineSetup edge = make_engine(blade, EngineKind::exact, {});
  SweepRequest q = part_alone_along(blade, 0, Vector3d::UnitX());
  q.tolerance = 0.2;
  const SweepHit first = edge.engine->sweep(q);
  CHECK(first.part == 2);
  CHECK(first.distance == doctest::Approx(5));
  for (const double within : {5.5, 6.0, 25.0}) {
    const SweepHit near = edge.engine->sweep_within(q, within);
    CHECK(near.part == 2);
    CHECK(near.distance == first.distance);
  }
  CHECK(edge.engine->sweep_within(q, 4.5).free());
  // on real parts, every part and direction, bounds below, at, just past and well past the first
  // contact: what the whole sweep finds, if nearer than the bound; told to stop at a collision, one
  // no nearer than the first and real (the part it names, alone, is met by then), or none
  std::vector<Vector3d> directions;
  for (int a = 0; a < 3; ++a) directions.push_back(Vector3d::Unit(a)), directions.push_back(-Vector3d::Unit(a));
  directions.push_back(Vector3d(1, 0.5, 0.25).normalized());
  directions.push_back(Vector3d(-0.3, 1, -0.7).normalized());
  const Assembly pump = load_assembly(std::filesystem::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "pump");
  std::size_t not_first = 0;  // collisions the search stopped at that are not the first
  for (const Assembly& a : {assembly_of(products::motor_driver()), assembly_of(fixtures::lip_over_block()), pump}) {
    const EngineSetup exact = make_engine(a, EngineKind::exact, {});
    std::size_t nearer = 0;
    for (std::size_t p = 0; p < a.parts.size(); ++p)
      for (const Vector3d& u : directions) {
        const SweepRequest q = part_alone_along(a, p, u);
        const SweepHit whole = exact.engine->sweep(q);
        CAPTURE(a.name);
        CAPTURE(p);
        CAPTURE(u.transpose());
        const double d = whole.free() ? q.distance : whole.distance;
        for (const double within :
             {0.5 * d, d, std::nextafter(d, 2 * d + 1), 1.5 * d + 1, std::numeric_limits<double>::infinity()}) {
          const SweepHit near = exact.engine->sweep_within(q, within);
          const SweepHit expected = whole.distance < within ? whole : SweepHit{};
          CAPTURE(within);
          CHECK(near.part == expected.part);
          CHECK(near.distance == expected.distance);
          CHECK(near.part == exact.engine->GeometryEngine::sweep_within(q, within).part);
          nearer += !near.free() && within < std::numeric_limits<double>::infinity();
          const SweepHit any = exact.engine->contact_within(q, within);
          REQUIRE(any.free() == near.free());
          if (any.free()) continue;
          CHECK(!any.first);
          CHECK(any.distance >= near.distance);
          CHECK(any.distance < within);
          SweepRequest alone = q;
          alone.obstacle.assign(a.parts.size(), 0);
          alone.obstacle[static_cast<std::size_t>(any.part)] = 1;
          const SweepHit met = exact.engine->sweep(alone);
          CHECK(met.part == any.part);
          CHECK(met.distance <= any.distance);
          not_first += any.part != near.part || any.distance != near.distance;
        }
      }
    CHECK(nearer > 0);
  }
  CHECK(not_first > 0);
}

TEST_CASE("a collision not known to be the first settles only the same sweep among the same obstacles") {
  // a first contact with b settles the sweep among fewer obstacles while b is among them; a
  // collision found by a search that stopped there does not (among fewer, it may come upon another)
  const Assembly a = assembly_of(products::motor_driver());
  const SweepRequest q = part_alone_along(a, 0, Vector3d::UnitX());
  std::vector<std::size_t> obstacles;
  for (std::size_t j = 0; j < a.parts.size(); ++j)
    if (q.obstacle[j]) obstacles.push_back(j);
  REQUIRE(obstacles.size() >= 2);
  SweepRequest fewer = q;
  fewer.obstacle[obstacles[1]] = 0;
  for (const bool first : {true, false}) {
    CAPTURE(first);
    SweepMemo answers(1 << 20);
    SweepHit hit;
    hit.part = static_cast<int>(obstacles[0]);
    hit.distance = 3;
    hit.first = first;
    answers.keep(q, hit);
    const std::optional<SweepHit> same = answers.find(q);
    REQUIRE(same);
    CHECK(same->part == hit.part);
    CHECK(same->first == first);
    CHECK(answers.find(fewer).has_value() == first);
  }
}

TEST_CASE("an exact sweep through rings far apart meets only the wall beyond them, at its distance") {
  // a 2 mm bar drawn along x through square rings at 100 mm intervals, then into a fin: the bar's
  // faces meet each ring's box, never a ring; the stretches between are empty space. The fin is
  // thinner than 2ε, so that only the bar's own faces, swept past every ring, find it.
  std::vector<PartMesh> parts{{"bar", make_box({0, -1, -1}, {10, 1, 1})}};
  for (int k = 1; k <= 4; ++k) {
    const double x = 100.0 * k;
    parts.push_back({"ring" + std::to_string(k),
                     make_prism(rectangle({-3, -3}, {3, 3}), {{rectangle({-1.5, -1.5}, {1.5, 1.5}), -5, 5}}, -5, 5)});
    // the prism stands along z: turn it to face x, then move it along the path
    TriMesh& ring = parts.back().mesh;
    for (Eigen::Index v = 0; v < ring.vertices.rows(); ++v) {
      const Vector3d p = ring.vertices.row(v).transpose();
      ring.vertices.row(v) = Vector3d(p.z() + x, p.x(), p.y()).transpose();
    }
  }
  parts.push_back({"fin", make_box({530, -0.05, -0.5}, {532, 0.05, 0.5})});
  const Assembly a = make_assembly("rings", Units::mm, parts);
  const EngineSetup exact = make_engine(a, EngineKind::exact, {});
  SweepRequest q = part_alone_along(a, 0, Vector3d::UnitX());
  q.tolerance = 0.2;
  const SweepHit hit = exact.engine->sweep(q);
  CHECK(hit.part == static_cast<int>(a.parts.size()) - 1);
  CHECK(hit.distance == doctest::Approx(520));
  CHECK(exact.engine->obstacles_met(q) == std::vector<std::size_t>{a.parts.size() - 1});
  // without the fin the way is free, however long
  q.obstacle.back() = 0;
  CHECK(exact.engine->sweep(q).free());
  // a bar wider than the rings' holes meets the first ring
  SweepRequest wide = q;
  const Assembly b = make_assembly("rings, a wide bar", Units::mm, [&] {
    std::vector<PartMesh> w = parts;
    w[0].mesh = make_box({0, -2, -1}, {10, 2, 1});
    return w;
  }());
  const EngineSetup exact_b = make_engine(b, EngineKind::exact, {});
  const SweepHit first_ring = exact_b.engine->sweep(wide);
  CHECK(first_ring.part == 1);
  CHECK(first_ring.distance == doctest::Approx(85));
}

TEST_CASE("a ring slid up its axis meets the next ring, however thin its cap's triangles") {
  // Two spacers on one axis, as on the rc-car's axles: caps tessellated into 250 slivers 0.09 mm
  // wide against ε = 0.2 mm. Each prism shrunk by ε on every side kept nothing, and the lower
  // spacer slid through the upper one.
  const Polygon2 outer = circle_polygon({0, 0}, 5.25, 250), hole = circle_polygon({0, 0}, 3.5, 250);
  const Assembly rings = make_assembly(
      "rings", Units::mm,
      {{"lower", make_prism(outer, {{hole, 0, 10}}, 0, 10)}, {"upper", make_prism(outer, {{hole, 80, 90}}, 80, 90)}});
  const EngineSetup exact = make_engine(rings, EngineKind::exact, {});
  for (const Vector3d& u : {Vector3d(0, 0, 1), Vector3d(1.4e-5, 1.2e-6, 1).normalized()}) {
    SweepRequest q = part_alone_along(rings, 0, u);
    q.distance = 100;
    q.tolerance = 0.2;
    const SweepHit hit = exact.engine->sweep(q);
    CAPTURE(u.transpose());
    CHECK(hit.part == 1);
    CHECK(hit.distance == doctest::Approx(70).epsilon(0.01));
  }
  // sliding along a wall beside it is still no collision: a ring moved past a block it touches
  const Assembly beside = make_assembly(
      "beside", Units::mm,
      {{"ring", make_prism(outer, {{hole, 0, 10}}, 0, 10)}, {"block", make_box({5.25, -5, 0}, {15, 5, 40})}});
  const EngineSetup along = make_engine(beside, EngineKind::exact, {});
  SweepRequest q = part_alone_along(beside, 0, Vector3d::UnitZ());
  q.tolerance = 0.2;
  CHECK(along.engine->sweep(q).free());
}

TEST_CASE("a pin in a tilted 64-sided hole leaves along the hole's axis, not along a facet's noise") {
  // the hole's walls are 64 flats; the contact's slide axis is fitted to them, and the direction the
  // pin leaves along is that axis (a sampled direction within 1° of it is snapped onto it before it
  // is swept), so a bolt does not dig into its hole's flats as it goes
  const Eigen::Isometry3d tilt(Eigen::AngleAxisd(12 * M_PI / 180, Vector3d(1, 0.3, 0).normalized()));
  const TriMesh plate = make_prism(rectangle({-20, -20}, {20, 20}), {{circle_polygon({0, 0}, 5, 64), 0, 10}}, 0, 10);
  const TriMesh pin = make_cylinder({0, 0, -5}, 5, 25, 64);
  const Assembly a =
      make_assembly("tilted_pin", Units::mm, {{"plate", transformed(plate, tilt)}, {"pin", transformed(pin, tilt)}});
  const LiaisonGraph graph = find_contacts(a);
  REQUIRE(graph.contacts.size() == 1);
  const Vector3d axis = graph.contacts[0].slide_axis;
  REQUIRE_FALSE(axis.isZero());
  CHECK(std::abs(axis.dot(tilt.linear() * Vector3d::UnitZ())) > std::cos(1e-6));
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    const EngineSetup engine = make_engine(a, kind, {}, /*confirm=*/true);
    RemovalRequest q;
    q.moving = {static_cast<std::size_t>(a.find_part("pin"))};
    q.reference = {static_cast<std::size_t>(a.find_part("plate"))};
    RemovalOptions o;
    o.check_stability = false;  // tilted, the plate does not stand; the direction is the point
    const Removal r = check_removal(a, graph, *engine.engine, q, o);
    REQUIRE(r.removable());
    CHECK(std::acos(std::min(1.0, std::abs(r.direction.dot(axis)))) < 1e-6);
  }
}

// The exact sweep's tolerance band lies along the swept region's outside only (facet_prism.hpp):
// faces narrower than 2ε, tessellated or not, still sweep what they cover.

namespace {

/// Part 0 of `a` swept along u by the exact engine, 20 far, with ε = 0.2.
SweepHit first_part_swept(const Assembly& a, const EngineSetup& exact, const Vector3d& u) {
  SweepRequest q = part_alone_along(a, 0, u);
  q.distance = 20;
  q.tolerance = 0.2;
  return exact.engine->sweep(q);
}

}  // namespace

TEST_CASE("a pin narrower than 2ε meets a cube smaller than 3.4ε above it: the cube's face is one square") {
  // ε = 0.2. The pin's top (0.3 across) and each half of the cube's bottom (legs 0.6, inradius
  // 0.18) are emptied by ε; the square bottom keeps 0.2 × 0.2. The seed-26 random assembly, in
  // closed form: drawn up and sideways (more than 8° off head on), the pin's top reaches the cube
  // after the 2 between them, over u's rise, under the square's middle.
  const Assembly a = make_assembly(
      "pin under cube", Units::mm,
      {{"pin", make_box({-0.15, -0.15, 0}, {0.15, 0.15, 5})}, {"cube", make_box({0, -0.3, 7}, {0.6, 0.3, 7.6})}});
  const EngineSetup exact = make_engine(a, EngineKind::exact, {});
  const Vector3d u = Vector3d(0.15, 0, 1).normalized();
  const SweepHit hit = first_part_swept(a, exact, u);
  CHECK(hit.part == 1);
  CHECK(hit.distance == doctest::Approx(2 / u.z()).epsilon(1e-9));
}

TEST_CASE("a blade in a slot, both narrower than 2ε, meets the slot's end; it still leaves by the open top") {
  // ε = 0.2; the slot is 0.3 wide, the blade 0.24. The blade's front and the slot's end face are
  // both emptied by ε from side to side, but the slot's end face is backed by the block's solid on
  // three sides (concave edges to faces that do not sweep): only its top edge is the outside.
  // Drawn along the slot and up by 1 in 5 (11° off head on), the blade's front reaches the end
  // after the 4 between them, over u's run.
  const std::vector<double> xs{-5, 0, 0.3, 5.3}, ys{0, 10, 11}, zs{0, 1, 3};
  const TriMesh block = make_cell_solid(xs, ys, zs, [](int i, int j, int k) { return !(i == 1 && j == 0 && k == 1); });
  const Assembly a =
      make_assembly("slot", Units::mm, {{"blade", make_box({0.03, 2, 1}, {0.27, 6, 2.5})}, {"block", block}});
  const EngineSetup exact = make_engine(a, EngineKind::exact, {});
  const Vector3d u = Vector3d(0, 1, 0.2).normalized();
  const SweepHit hit = first_part_swept(a, exact, u);
  CHECK(hit.part == 1);
  CHECK(hit.distance == doctest::Approx(4 / u.y()).epsilon(1e-9));
  for (const Vector3d& v : {Vector3d(0, 0, 1), Vector3d(0, -1, 0), Vector3d(0, -1, 1).normalized()}) {
    CAPTURE(v.transpose());
    CHECK(first_part_swept(a, exact, v).free());  // out of the top or the open end, sliding on the floor
  }
}

TEST_CASE("a tube drawn sideways into the next one meets it where both are seen edge on") {
  // Two 62-sided tubes of radius R = 5.25, 20 apart; the first drawn along u passes L = 20·|u_x|
  // from the second's axis. Their flats near the overlap face u at a glancing angle: each is
  // narrower than 2ε across u, and the prisms shrunk by ε on their shared sides kept none of them.
  const double R = 5.25, eps = 0.2638;
  const Polygon2 outer = circle_polygon({0, 0}, R, 62), hole = circle_polygon({0, 0}, 3.5, 62);
  auto tube = [&](double y) {
    TriMesh m = make_prism(outer, {{hole, 0, 11.5}}, 0, 11.5);
    m.vertices.col(1).array() += y;
    return m;
  };
  for (const double ux : {0.471, 0.53}) {
    const Assembly a = make_assembly("tubes", Units::mm, {{"first", tube(0)}, {"second", tube(20)}});
    const EngineSetup exact = make_engine(a, EngineKind::exact, {});
    const Vector3d u = Vector3d(-ux, std::sqrt(1 - ux * ux), 0);
    SweepRequest q = part_alone_along(a, 0, u);
    q.distance = 40;
    q.tolerance = eps;
    const SweepHit hit = exact.engine->sweep(q);
    const double L = 20 * ux, along = 20 * u.y();
    CAPTURE(ux);
    if (L < 2 * R - 2 * eps) {
      // blocked between first touch (circles 2R apart) and an overlap ε deep, the flats' sagitta aside
      const double sagitta = R * (1 - std::cos(M_PI / 62));
      CHECK(hit.part == 1);
      CHECK(hit.distance >= along - std::sqrt(4 * R * R - L * L) - 2 * sagitta);
      CHECK(hit.distance <= along - std::sqrt((2 * R - eps) * (2 * R - eps) - L * L) + 2 * sagitta);
    } else {
      CHECK(hit.free());  // 10.6 from the axis: they pass 0.1 apart
    }
  }
}

TEST_CASE("the rc-car's spacers: one drawn sideways runs into the other (real CAD)") {
  // the rc-car plan's step for entretoise-3, with the rc-car's contact tolerance; the exact engine
  // let it through, and verify's penetration sweep caught it 13.68 mm on
  const Assembly a = load_assembly(test::real_cad("spacer-pair"));
  const EngineSetup exact = make_engine(a, EngineKind::exact, {});
  const int first = a.find_part("TXT-1 - Chassis-1 F4 entrtoise-3");
  REQUIRE(first >= 0);
  SweepRequest q =
      part_alone_along(a, static_cast<std::size_t>(first), Vector3d(-0.47139673682599764, 0.881921264348355, 0));
  q.distance = 77.5;
  q.tolerance = 0.2638;
  const SweepHit hit = exact.engine->sweep(q);
  CHECK(hit.part == a.find_part("TXT-1 - Chassis-1 F4 entrtoise-6"));
  CHECK(hit.distance == doctest::Approx(13.0).epsilon(0.02));
}

TEST_CASE(
    "the pump's shaft leaves its bore along the axis: the bore's flats inside its rim are no collision (real CAD)") {
  // The bore's flats lie up to 0.12 mm inside the shaft's 40 mm rim (a slight overlap), under ε;
  // the shaft's end is a fan whose last facet is a thin segment between a chord and the rim. A
  // shared side that gave way not at all, with no regard for the rim beyond it, called this a
  // collision after 0.13 mm.
  const Assembly a = load_assembly(test::real_cad("pump"));
  const LiaisonGraph graph = find_contacts(a);
  const EngineSetup exact = make_engine(a, EngineKind::exact, {});
  const int shaft = a.find_part("PumpAssembly - Shaft-1"), body = a.find_part("PumpAssembly - Pump-1");
  REQUIRE(shaft >= 0);
  REQUIRE(body >= 0);
  SweepRequest q;
  q.moving = {static_cast<std::size_t>(shaft)};
  q.obstacle.assign(a.parts.size(), 0);
  q.obstacle[static_cast<std::size_t>(body)] = 1;
  q.direction = -Vector3d::UnitY();
  q.distance = 100;
  q.tolerance = graph.distance_tolerance;
  CHECK(exact.engine->sweep(q).free());
}

TEST_CASE(
    "convex facets: a box's faces are six squares; a holed prism's caps are convex pieces, each triangle in one") {
  auto facets_of = [](const TriMesh& mesh) {
    detail::ConvexFacets out;
    detail::append_convex_facets(mesh, 1e-9, out);
    return out;
  };
  // a closed mesh: every side shared, and each neighbour names the triangle back
  const TriMesh cube = make_box({0, 0, 0}, {1, 2, 3});
  const auto around = detail::triangle_neighbours(cube);
  for (std::size_t t = 0; t < around.size(); ++t)
    for (const std::int32_t n : around[t]) {
      REQUIRE(n >= 0);
      const auto& back = around[static_cast<std::size_t>(n)];
      CHECK(std::find(back.begin(), back.end(), static_cast<std::int32_t>(t)) != back.end());
    }
  const detail::ConvexFacets box = facets_of(cube);
  REQUIRE(box.size() == 6);
  for (std::size_t f = 0; f < box.size(); ++f) CHECK(box.corner_count(f) == 4);

  const TriMesh holed = make_prism(circle_polygon({0, 0}, 5, 40), {{circle_polygon({1, 0}, 2, 24), 0, 1}}, 0, 1);
  const detail::ConvexFacets pieces = facets_of(holed);
  CHECK(pieces.size() < static_cast<std::size_t>(holed.triangle_count()));
  std::vector<int> members(pieces.size(), 0);
  for (const std::int32_t f : pieces.facet_of) {
    REQUIRE(f >= 0);
    ++members[static_cast<std::size_t>(f)];
  }
  for (std::size_t f = 0; f < pieces.size(); ++f) {
    CHECK(members[f] == static_cast<int>(pieces.corner_count(f)) - 2);  // a convex n-gon is n − 2 triangles
    const Vector3d n = holed.unit_normal(pieces.seed[f]);
    const std::size_t m = pieces.corner_count(f);
    for (std::size_t k = 0; k < m; ++k) {
      auto at = [&](std::size_t i) -> Vector3d {
        return holed.vertices.row(pieces.corners[pieces.first[f] + i % m]).transpose();
      };
      CHECK(std::abs(n.dot(at(k) - at(0))) < 1e-9);                              // flat
      CHECK((at(k + 1) - at(k)).cross(at(k + 2) - at(k + 1)).dot(n) >= -1e-12);  // convex
    }
  }
}

TEST_CASE("the box index answers as a scan of every box: boxes of any size, points inside, outside, on faces") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> at(-50, 50), size(0, 8);
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{300}}) {
    std::vector<Box3> boxes;
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Vector3d corner(at(random), at(random), at(random));
      // a flat box, a long one across everything, and small ones
      const Eigen::Vector3d extent = k == 0   ? Eigen::Vector3d(size(random), size(random), 0)
                                     : k == 1 ? Eigen::Vector3d(100, 1, 1)
                                              : Eigen::Vector3d(size(random), size(random), size(random));
      boxes.emplace_back(corner, corner + extent);
    }
    const detail::BoxIndex index(boxes);
    std::size_t inside = 0;
    for (int k = 0; k < 20000; ++k) {
      Eigen::Vector3d p(at(random), at(random), at(random));
      if (k % 10 == 0 && !boxes.empty()) p = boxes[static_cast<std::size_t>(k) % boxes.size()].min();  // a corner
      const bool scanned = std::any_of(boxes.begin(), boxes.end(), [&](const Box3& b) { return b.contains(p); });
      inside += scanned;
      REQUIRE(index.contains(p) == scanned);
    }
    if (count == 300) CHECK(inside > 1000);
  }
}

}  // namespace removal_tests
