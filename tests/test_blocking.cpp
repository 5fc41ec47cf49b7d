// Blocking fractions and the DIG on both engines: closed forms, limits, convergence, determinism.
#include <doctest/doctest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "blockplan/blocking.hpp"
#include "blockplan/cases.hpp"
#include "blockplan/error.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/voxel.hpp"
#include "support.hpp"
#include "voxel_scene_data.hpp"

namespace blocking_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

struct Setup {
  Assembly assembly;
  LiaisonGraph contacts;
  VoxelScene scene;
  std::unique_ptr<GeometryEngine> engine;
};

std::unique_ptr<Setup> setup(const Case& c, EngineKind kind, double resolution) {
  auto s = std::make_unique<Setup>();
  s->assembly = assembly_of(c);
  s->contacts = find_contacts(s->assembly);
  if (kind == EngineKind::voxel) {
    VoxelOptions o;
    o.resolution = resolution;
    s->scene = voxelize(s->assembly, o);
    s->engine = make_voxel_engine(s->scene, s->assembly);
  } else {
    s->engine = make_exact_engine(s->assembly);
  }
  return s;
}

Dig dig_of(const Setup& s, double step, BlockingMeasure measure = BlockingMeasure::shell, int directions = 2000,
           bool base_only = false) {
  DigOptions o;
  o.base_only = base_only;
  o.step = step;
  o.directions = directions;
  o.measure = measure;
  return compute_dig(s.assembly, s.contacts, *s.engine, o);
}

double w(const Setup& s, const Dig& d, const char* blocked, const char* by) {
  return d.w(s.assembly.find_part(blocked), s.assembly.find_part(by));
}

/// A small cube on a plate under a thick cup that does not touch it.
Case cube_under_cup() {
  Case c;
  c.name = "cube_under_cup";
  c.parts.push_back({"plate", make_box({-60, -60, -5}, {60, 60, 0})});
  c.parts.push_back({"cube", make_box({-5, -5, 0}, {5, 5, 10})});
  // a thick cup: every point of a hemisphere of radius 35..45 about the cube's centroid (0, 0, 5)
  // lies in its wall (the cavity reaches at most 34.6 from the centroid)
  c.parts.push_back({"cup", make_cell_solid({-50, -20, 20, 50}, {-50, -20, 20, 50}, {0, 25, 50},
                                            [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 0); })});
  c.parts.push_back({"far", make_box({-60, 70, -5}, {60, 80, 0})});  // beside the plate, below the cube
  return c;
}

}  // namespace

TEST_CASE("slab over a part: w = t/(h+t), exact engine within 2%, voxel engine within 5% at 0.5 mm") {
  for (const auto& thickness_height : {std::pair<double, double>{4, 16}, {2, 10}, {8, 8}}) {
    const double t = thickness_height.first, h = thickness_height.second;  // named: CAPTURE's lambda
    CAPTURE(t);
    CAPTURE(h);
    const Case c = fixtures::slab_over_part(t, h);
    const double expected = t / (h + t);
    const auto exact = setup(c, EngineKind::exact, 0);
    const double step = 0.1;
    CHECK(w(*exact, dig_of(*exact, step), "cube", "slab") == doctest::Approx(expected).epsilon(0.02));
    const auto voxel = setup(c, EngineKind::voxel, 0.5);
    CHECK(w(*voxel, dig_of(*voxel, 0.5), "cube", "slab") == doctest::Approx(expected).epsilon(0.05));
    // the swept measure: the share of upward directions whose line meets the slab at all, here
    // integrated independently (ray against the slab's underside plane) over a fine spiral
    const Assembly& a = exact->assembly;
    const Box3 slab = a.parts[static_cast<std::size_t>(a.find_part("slab"))].mass.bounds;
    const Vector3d centre = a.parts[static_cast<std::size_t>(a.find_part("cube"))].mass.centroid;
    const auto fine = sample_directions(local_freedom({Vector3d::UnitZ()}), 200000);
    int through = 0;
    for (const Vector3d& u : fine) {
      const Vector3d p = centre + (slab.min().z() - centre.z()) / u.z() * u;
      through +=
          p.x() >= slab.min().x() && p.x() <= slab.max().x() && p.y() >= slab.min().y() && p.y() <= slab.max().y();
    }
    const double swept = w(*exact, dig_of(*exact, step, BlockingMeasure::swept), "cube", "slab");
    CHECK(swept == doctest::Approx(static_cast<double>(through) / fine.size()).epsilon(0.02));
    CHECK(swept >= w(*exact, dig_of(*exact, step), "cube", "slab"));
    if (t < h / 2) CHECK(swept > 3 * expected);  // why a second measure: a thin slab blocks most ways out
  }
}

TEST_CASE("a part enclosed by another's shell is blocked 1; a part out of every removal path 0") {
  for (EngineKind kind : {EngineKind::exact, EngineKind::voxel}) {
    CAPTURE(enum_name(kind));
    const auto s = setup(cube_under_cup(), kind, 1.0);
    const Dig d = dig_of(*s, 1.0, BlockingMeasure::shell, 1000);
    CHECK(w(*s, d, "cube", "cup") == doctest::Approx(1.0));
    CHECK(w(*s, d, "cube", "far") == 0);
    CHECK(w(*s, d, "cube", "plate") == 0);  // the cone is the upper hemisphere
    CHECK(d.tau(s->assembly.find_part("cube")) == doctest::Approx(1.0));
  }
}

TEST_CASE("a DIG without its cones has the same rows") {
  // the planner's DIGs leave the cones out (DigOptions::keep_cones): they are indexed by part, and a
  // cone per part of the assembly at each node was a tenth of the DIG stage on a 10,000-brick wall
  const auto s = setup(cube_under_cup(), EngineKind::voxel, 1.0);
  DigOptions o;
  o.step = 1.0;
  o.directions = 500;
  const Dig with = compute_dig(s->assembly, s->contacts, *s->engine, o);
  o.keep_cones = false;
  const Dig without = compute_dig(s->assembly, s->contacts, *s->engine, o);
  CHECK(with.freedom.size() == s->assembly.parts.size());
  CHECK(without.freedom.empty());
  CHECK(without.rows == with.rows);
  CHECK(without.entries() > 0);
}

TEST_CASE("a locked part's row is 1 for the parts that lock it") {
  const auto s = setup(fixtures::sealed_box(), EngineKind::exact, 0);
  const Dig d = dig_of(*s, 1.0);
  CHECK(d.freedom[1].type == FreedomType::locked);
  CHECK(w(*s, d, "content", "box") == 1);
  // τ within a subassembly counts only its parts: the box gone, nothing blocks the content
  const std::vector<std::size_t> content{1};
  CHECK(d.tau(content, std::vector<char>{1, 1}) == 1);
  CHECK(d.tau(content, std::vector<char>{0, 1}) == 0);
  CHECK(d.tau(content) == 1);
}

TEST_CASE("the voxel DIG converges to the exact one as the resolution refines") {
  // cones from base contacts only, as the decomposer uses them: mostly 3-DOF, a rich matrix
  const Case c = products::motor_driver();
  const auto exact = setup(c, EngineKind::exact, 0);
  double previous = 1;
  for (double r : {4.0, 2.0, 1.0}) {
    const Dig de = dig_of(*exact, r, BlockingMeasure::shell, 400, true);
    const auto voxel = setup(c, EngineKind::voxel, r);
    const Dig dv = dig_of(*voxel, r, BlockingMeasure::shell, 400, true);
    const double mean = (dv.dense() - de.dense()).cwiseAbs().mean();
    CAPTURE(r);
    CAPTURE(mean);
    CHECK(mean < previous);
    previous = mean;
  }
  // measured 0.0034, 0.0014, 0.00035 at 4, 2, 1 mm (2026-12-17); 0.0029 at 4 mm since the pegs and
  // posts, slender there, are traced on their meshes (2026-12-21): about 3x the last
  CHECK(previous <= 0.001);
}

TEST_CASE("1 and 2 threads give identical matrices, on both engines") {
  const Case c = products::module_box();
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    const auto s = setup(c, kind, 1.0);
    const int before = omp_get_max_threads();
    omp_set_num_threads(1);
    const Dig one = dig_of(*s, 1.0, BlockingMeasure::shell, 300);
    omp_set_num_threads(2);
    const Dig two = dig_of(*s, 1.0, BlockingMeasure::shell, 300);
    omp_set_num_threads(before);
    CHECK(one.rows == two.rows);
  }
}

TEST_CASE("rows asked for alone equal the same rows of the whole DIG; a row depends only on its cone") {
  const Case c = products::module_box();
  const auto s = setup(c, EngineKind::exact, 1.0);
  DigOptions o;
  o.base_only = true;
  o.directions = 300;
  o.base = s->assembly.base_part();
  const Dig all = compute_dig(s->assembly, s->contacts, *s->engine, o);
  o.rows = {1, 4, 7};
  const Dig some = compute_dig(s->assembly, s->contacts, *s->engine, o);
  for (std::size_t i = 0; i < s->assembly.parts.size(); ++i) {
    CAPTURE(i);
    const bool asked = i == 1 || i == 4 || i == 7;
    CHECK(some.rows[i] == (asked ? all.rows[i] : std::vector<DigEntry>{}));
  }
  // a part touching neither base has the same (sphere-cone) row whichever base the DIG takes
  const std::size_t other_base = 1;
  const auto far_from = [&](std::size_t i, std::size_t b) {
    const std::vector<std::size_t> n = s->contacts.neighbours(b);
    return i != b && std::find(n.begin(), n.end(), i) == n.end();
  };
  o.rows.clear();
  o.base = other_base;
  const Dig moved = compute_dig(s->assembly, s->contacts, *s->engine, o);
  int compared = 0;
  for (std::size_t i = 0; i < s->assembly.parts.size(); ++i)
    if (far_from(i, s->assembly.base_part()) && far_from(i, other_base)) {
      CAPTURE(i);
      CHECK(moved.rows[i] == all.rows[i]);
      ++compared;
    }
  CHECK(compared > 0);
  o.rows = {s->assembly.parts.size()};
  CHECK_THROWS_WITH_AS(compute_dig(s->assembly, s->contacts, *s->engine, o),
                       doctest::Contains("asked for outside its subassembly"), Error);
}

/// Tilted rays through the scene, from outside the grid and from within: points sampled densely
/// along each must lie in the part of the segment that covers them (points within 1e-6 of a
/// segment's end are skipped: there the voxel is a tie). Returns the points checked, and those in a part.
std::pair<int, int> check_tilted_rays(const Assembly& a, const VoxelScene& scene, const GeometryEngine& engine,
                                      double length) {
  std::vector<RaySegment> segments;
  int checked = 0, inside = 0;
  const Vector3d centre = a.bounds().center();
  for (int k = 0; k < 40; ++k) {
    // directions spread over the sphere (a golden-angle spiral)
    const double z = 1 - (k + 0.5) / 20.0, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2.399963 * k;
    const Vector3d u(r * std::cos(phi), r * std::sin(phi), z);
    for (const Vector3d& origin : {Vector3d(centre - length / 2 * u), Vector3d(centre + Vector3d(3.1, -2.7, 1.3))}) {
      engine.trace(origin, u, length, segments);
      for (double t = 0.013; t < length; t += 0.37) {
        bool tie = false;
        int from_ray = -1;
        for (const auto& s : segments) {
          if (std::abs(t - s.enter) < 1e-6 || std::abs(t - s.exit) < 1e-6) tie = true;
          if (t >= s.enter && t < s.exit) from_ray = s.part;
        }
        if (tie) continue;
        CHECK(from_ray == scene.part_at(Vector3d(origin + t * u)));
        ++checked;
        if (from_ray >= 0) ++inside;
      }
    }
  }
  return {checked, inside};
}

TEST_CASE("the voxel engine's rays see exactly the labelled scene") {
  const Assembly a = assembly_of(products::module_box());
  VoxelOptions o;
  o.resolution = 1.5;
  const VoxelScene scene = voxelize(a, o);
  const auto engine = make_voxel_engine(scene, a);
  std::vector<RaySegment> segments;
  SUBCASE("axis-parallel rays through voxel centres, every crossing against the tree") {
    int checked = 0;
    for (double x = 2.25; x < 160; x += 7.5)
      for (double y = 2.25; y < 100; y += 7.5) {
        const Vector3d origin(x, y, -10);
        engine->trace(origin, Vector3d::UnitZ(), 100, segments);
        for (double t = 0.75; t < 100; t += 1.5) {
          const Vector3d p = origin + t * Vector3d::UnitZ();
          int from_ray = -1;
          for (const auto& s : segments)
            if (t >= s.enter && t < s.exit) from_ray = s.part;
          CHECK(from_ray == scene.part_at(p));
          ++checked;
        }
      }
    CHECK(checked > 1000);
  }
  SUBCASE("tilted rays step over empty bricks and still see every voxel they cross") {
    const auto [checked, inside] = check_tilted_rays(a, scene, *engine, 300);
    CHECK(checked > 50000);
    CHECK(inside > 5000);
  }
}

TEST_CASE("rays step over bricks one part fills alone and still see every voxel they cross") {
  // two solid blocks, one on the other, and a thin plate on top reaching past them: most bricks of
  // the blocks are interior (filled by one part), the rest hold boundaries
  const Assembly a = make_assembly("solid", Units::mm,
                                   {{"lower", make_box({0, 0, 0}, {40, 30, 20})},
                                    {"upper", make_box({0, 0, 20}, {40, 30, 37})},
                                    {"plate", make_box({-5, 5.2, 37}, {45, 25.1, 37.9})}});
  VoxelOptions o;
  o.resolution = 0.5;
  const VoxelScene scene = voxelize(a, o);
  REQUIRE(scene.data().grid.uniform_bricks() > 100);
  const auto engine = make_voxel_engine(scene, a);
  const auto [checked, inside] = check_tilted_rays(a, scene, *engine, 120);
  CHECK(checked > 10000);
  CHECK(inside > 5000);
}

namespace {

/// A cube on a plate with three round pins 1.4 mm across standing round it: at a 1 mm edge a pin is
/// one or two voxels wide, and whether a ray from the cube meets it is decided by voxel centres.
Assembly cube_among_pins() {
  return make_assembly("pins", Units::mm,
                       {{"plate", make_box({-30, -30, -4}, {30, 30, 0})},
                        {"cube", make_box({-5, -5, 0}, {5, 5, 10})},
                        {"pin1", make_cylinder({8.3, 0.4, 0}, 0.7, 25, 12)},
                        {"pin2", make_cylinder({-2.1, 9.6, 0}, 0.7, 18, 12)},
                        {"pin3", make_cylinder({-7.7, -8.2, 0}, 0.7, 30, 12)}});
}

}  // namespace

TEST_CASE("slender parts: a mean cross-section under cells x cells voxels") {
  const Assembly a = cube_among_pins();
  CHECK(slender_parts(a, 1.0, 3) == std::vector<char>{0, 0, 1, 1, 1});
  CHECK(slender_parts(a, 1.0, 0) == std::vector<char>(5, 0));
  // a pin's mean cross-section is 1.47 mm² (12-gon of radius 0.7): slender below 3 × 0.405 mm
  CHECK(slender_parts(a, 0.41, 3) == std::vector<char>{0, 0, 1, 1, 1});
  CHECK(slender_parts(a, 0.40, 3) == std::vector<char>(5, 0));
  // the cube's 100 mm² slender only at a 3.34 mm edge; the plate's 240 mm² at 5.17 mm
  CHECK(slender_parts(a, 3.4, 3) == std::vector<char>{0, 1, 1, 1, 1});
  CHECK(slender_parts(a, 5.2, 3) == std::vector<char>{1, 1, 1, 1, 1});
  VoxelOptions o;
  o.resolution = 1;
  CHECK(voxelize(a, o).slender_count() == 3);
  o.slender_cells = 0;
  CHECK(voxelize(a, o).slender_count() == 0);
}

TEST_CASE("rays cross slender parts on their meshes: their segments and DIG entries are the exact engine's") {
  const Assembly a = cube_among_pins();
  const LiaisonGraph contacts = find_contacts(a);
  VoxelOptions o;
  o.resolution = 1;
  const VoxelScene scene = voxelize(a, o);
  o.slender_cells = 0;
  const VoxelScene voxels_only = voxelize(a, o);
  REQUIRE(scene.slender_count() == 3);
  const auto voxel = make_voxel_engine(scene, a), pure = make_voxel_engine(voxels_only, a);
  const auto exact = make_exact_engine(a);

  SUBCASE("segments: the pins' from the meshes, bit for bit; the others' from the voxels") {
    auto of = [](const std::vector<RaySegment>& segments, bool pins) {
      std::vector<std::tuple<int, double, double>> out;
      for (const RaySegment& s : segments)
        if ((s.part >= 2) == pins) out.emplace_back(s.part, s.enter, s.exit);
      return out;
    };
    std::vector<RaySegment> v, p, e;
    int pin_segments = 0, rays = 0;
    for (const Vector3d& u : sample_directions(local_freedom({Vector3d::UnitZ()}), 400))
      for (const Vector3d& origin : {Vector3d(0, 0, 5), Vector3d(1.3, -2.2, 7.9), Vector3d(-20, 3, 0.5)}) {
        voxel->trace(origin, u, 60, v);
        pure->trace(origin, u, 60, p);
        exact->trace(origin, u, 60, e);
        CHECK(of(v, true) == of(e, true));
        CHECK(of(v, false) == of(p, false));
        CHECK(std::is_sorted(v.begin(), v.end(), [](const RaySegment& x, const RaySegment& y) {
          return x.enter != y.enter ? x.enter < y.enter : x.part < y.part;
        }));
        pin_segments += static_cast<int>(of(e, true).size());
        ++rays;
      }
    CHECK(rays == 1200);
    CHECK(pin_segments > 40);  // 56 of the 1,200 rays cross a pin
  }

  SUBCASE("from a pin, every part on its mesh: the exact engine's segments, with or without its help") {
    const auto helped = make_voxel_engine(scene, a, exact.get());
    std::vector<RaySegment> v, h, e, p;
    auto of = [](const std::vector<RaySegment>& segments) {
      std::vector<std::tuple<int, double, double>> out;
      for (const RaySegment& s : segments) out.emplace_back(s.part, s.enter, s.exit);
      return out;
    };
    std::vector<Vector3d> round = sample_directions(local_freedom({Vector3d::UnitZ()}), 200);
    for (const Vector3d& u : sample_directions(local_freedom({-Vector3d::UnitZ()}), 200)) round.push_back(u);
    int plate_segments = 0, differing = 0;
    for (std::size_t pin = 2; pin < 5; ++pin) {
      // the pin's centroid, and a point just within a voxel of its box
      const Box3& box = a.parts[pin].mass.bounds;
      for (const Vector3d& origin : {a.parts[pin].mass.centroid, Vector3d(box.max().x() + 0.9, box.center().y(), 3)})
        for (const Vector3d& u : round) {
          voxel->trace(origin, u, 60, v);
          helped->trace(origin, u, 60, h);
          exact->trace(origin, u, 60, e);
          pure->trace(origin, u, 60, p);
          CHECK(of(v) == of(e));
          CHECK(of(h) == of(e));
          for (const RaySegment& s : e) plate_segments += s.part == 0;
          differing += of(p) != of(e);
        }
    }
    CHECK(plate_segments > 500);  // 924
    CHECK(differing > 1000);      // on voxels alone 1,965 of the 2,400 rays differ somewhere
  }

  SUBCASE("the DIG: every entry of a pin as blocker equals the exact engine's; on voxels alone some did not") {
    DigOptions d;
    d.step = 1;
    d.directions = 2000;
    d.base_only = true;  // the cube free to rise, its rays passing the pins
    const Dig dv = compute_dig(a, contacts, *voxel, d), dp = compute_dig(a, contacts, *pure, d),
              de = compute_dig(a, contacts, *exact, d);
    double voxels_off = 0;
    int entries = 0;
    for (std::size_t i = 0; i < a.parts.size(); ++i)
      for (std::size_t j = 2; j < a.parts.size(); ++j) {
        CAPTURE(i);
        CAPTURE(j);
        CHECK(dv.w(i, j) == de.w(i, j));
        voxels_off = std::max(voxels_off, std::abs(dp.w(i, j) - de.w(i, j)));
        entries += de.w(i, j) > 0;
      }
    // the cube's rays do meet the pins: 18 of its 2,000 directions at the busiest shell; on voxels
    // alone an entry was 9 directions off
    CHECK(de.w(1, 2) > 0.005);
    CHECK(entries >= 3);
    CHECK(voxels_off > 0.002);
  }
}

TEST_CASE("an engine made where another was answers for its own slender parts, not the other's") {
  // 0.9 mm past a pin's box: within a voxel of it at 1 mm, not at 0.45 mm (the pins slender at both)
  const Assembly a = cube_among_pins();
  const Box3& box = a.parts[2].mass.bounds;
  const Vector3d origin(box.max().x() + 0.9, box.center().y(), 3);
  const Vector3d u = Vector3d(-1, 0.05, 0.2).normalized();  // back through the pin and the cube
  const auto exact = make_exact_engine(a);
  std::vector<RaySegment> e, first, second, voxels_alone;
  exact->trace(origin, u, 60, e);
  VoxelOptions o;
  o.resolution = 1;
  {
    const VoxelScene scene = voxelize(a, o);
    make_voxel_engine(scene, a)->trace(origin, u, 60, first);
  }
  o.resolution = 0.45;
  const VoxelScene scene = voxelize(a, o);
  REQUIRE(scene.slender_count() == 3);
  make_voxel_engine(scene, a)->trace(origin, u, 60, second);
  o.slender_cells = 0;
  const VoxelScene voxels_only = voxelize(a, o);
  make_voxel_engine(voxels_only, a)->trace(origin, u, 60, voxels_alone);
  auto cube = [](const std::vector<RaySegment>& segments) {
    std::vector<std::pair<double, double>> out;
    for (const RaySegment& s : segments)
      if (s.part == 1) out.emplace_back(s.enter, s.exit);
    return out;
  };
  REQUIRE(cube(e).size() == 1);
  CHECK(cube(first) == cube(e));              // at 1 mm the ray starts at a pin: all on meshes
  CHECK(cube(second) == cube(voxels_alone));  // at 0.45 mm it does not: the cube on voxels
  CHECK(cube(second) != cube(e));
}

TEST_CASE("a pin in a bore: its row is the exact engine's, the wall of its hole no longer a voxel off") {
  // a 1.4 mm pin through a bore of its own radius in a block on a plate: at 1 mm the bore is about
  // one voxel, and the pin's rays (from its axis) meet its wall within the first voxel
  const Assembly a = make_assembly(
      "bore", Units::mm,
      {{"plate", make_box({-30, -30, -4}, {30, 30, 0})},
       {"block", make_prism(rectangle({-10, -10}, {10, 10}), {{circle_polygon({0.3, 0.2}, 0.7, 12), 0, 10}}, 0, 10)},
       {"pin", make_cylinder({0.3, 0.2, 0}, 0.7, 16, 12)}});
  const LiaisonGraph contacts = find_contacts(a);
  VoxelOptions o;
  o.resolution = 1;
  const VoxelScene scene = voxelize(a, o);
  REQUIRE(scene.slender == std::vector<char>{0, 0, 1});
  o.slender_cells = 0;
  const VoxelScene voxels_only = voxelize(a, o);
  const auto voxel = make_voxel_engine(scene, a), pure = make_voxel_engine(voxels_only, a);
  const auto exact = make_exact_engine(a);
  DigOptions d;
  d.step = 1;
  d.directions = 2000;
  d.base_only = true;
  const Dig dv = compute_dig(a, contacts, *voxel, d), dp = compute_dig(a, contacts, *pure, d),
            de = compute_dig(a, contacts, *exact, d);
  CHECK(de.w(2, 1) > 0.2);  // the block holds the pin's sides
  CHECK(dv.w(2, 1) == de.w(2, 1));
  CHECK(dv.w(2, 0) == de.w(2, 0));
  CHECK(std::abs(dp.w(2, 1) - de.w(2, 1)) > 0.01);  // on voxels alone: 38 of 2,000 directions off
}

TEST_CASE("dig CLI writes the CSV: a header of names, one row per part") {
  const auto dir = test::scratch("dig_cli");
  const auto csv = dir / "dig.csv";
  const auto r =
      test::run_cli("dig " + std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver --csv " + csv.string(), "dig");
  REQUIRE(r.exit_code == 0);
  const std::string text = test::read_text(csv);
  CHECK(text.find(",bottom_cover,top_cover,motor,") == 0);
  CHECK(std::count(text.begin(), text.end(), '\n') == 9);
  const auto bad = test::run_cli("dig x --engine gpu", "dig_bad");
  CHECK(bad.exit_code == 2);
}

}  // namespace blocking_tests
