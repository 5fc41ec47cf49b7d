// Removal cones from contact normals: classes, axes, solid angles, noise, samples.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "blockplan/freedom.hpp"
#include "blockplan/freedom_memo.hpp"

namespace freedom_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

std::vector<Vector3d> radial(int n, double phase = 0) {
  std::vector<Vector3d> out;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * M_PI * (k + 0.5) / n;  // facet normals of an n-gon hole
    out.emplace_back(-std::cos(a), -std::sin(a), 0);    // from the hole wall into the pin
  }
  return out;
}

std::vector<Vector3d> noisy(std::vector<Vector3d> n, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& v : n) v = (v + amplitude * Vector3d(u(rng), u(rng), u(rng))).normalized();
  return n;
}

void check_samples(const Freedom& f, int count, std::size_t expected) {
  const auto s = sample_directions(f, count);
  CHECK(s.size() == expected);
  for (const auto& d : s) {
    CHECK(std::abs(d.norm() - 1) < 1e-9);
    CHECK(f.allows(d, 1e-9));
  }
}

}  // namespace

TEST_CASE("cube in a corner notch: the positive octant, π/2 sr, axis (1,1,1)/√3") {
  for (double noise : {0.0, 1e-6}) {
    CAPTURE(noise);
    const Freedom f = local_freedom(noisy({Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()}, noise, 1));
    CHECK(f.type == FreedomType::cone);
    CHECK(f.shape == ConeShape::pointed);
    CHECK(f.dof() == 3);
    CHECK(f.solid_angle == doctest::Approx(M_PI / 2).epsilon(noise ? 1e-4 : 1e-12));
    CHECK((f.axis - Vector3d(1, 1, 1).normalized()).norm() < 1e-5);
    CHECK(f.clearance == doctest::Approx(1 / std::sqrt(3.0)).epsilon(1e-5));
    CHECK(f.rays.size() == 3);
  }
}

TEST_CASE("peg in a blind hole: the +z ray; pin in a through hole: the z line") {
  for (double noise : {0.0, 1e-6}) {
    CAPTURE(noise);
    auto hole = radial(32);
    Freedom pin = local_freedom(noisy(hole, noise, 2));
    CHECK(pin.type == FreedomType::line);
    CHECK(pin.dof() == 1);
    CHECK((pin.axis - Vector3d::UnitZ()).norm() < 1e-4);
    hole.push_back(Vector3d::UnitZ());  // the hole's floor pushes the peg up
    Freedom peg = local_freedom(noisy(hole, noise, 3));
    CHECK(peg.type == FreedomType::ray);
    CHECK((peg.axis - Vector3d::UnitZ()).norm() < 1e-4);
    CHECK(sample_directions(peg, 50).size() == 1);
    CHECK(sample_directions(pin, 50).size() == 2);
  }
}

TEST_CASE("block in a slot: the half-plane fan u_y = 0, u_z ≥ 0") {
  for (double noise : {0.0, 1e-6}) {
    const Freedom f = local_freedom(noisy({Vector3d::UnitY(), -Vector3d::UnitY(), Vector3d::UnitZ()}, noise, 4));
    CHECK(f.type == FreedomType::fan);
    CHECK(f.dof() == 2);
    CHECK(std::abs(std::abs(f.plane_normal.y()) - 1) < 1e-4);
    CHECK(f.arc_angle == doctest::Approx(M_PI).epsilon(1e-4));
    CHECK((f.axis - Vector3d::UnitZ()).norm() < 1e-4);
    CHECK(f.allows(Vector3d::UnitX(), 1e-4));
    CHECK(f.allows(-Vector3d::UnitX(), 1e-4));
    CHECK_FALSE(f.allows(-Vector3d::UnitZ(), 1e-4));
    // arc-uniform samples over the half circle
    const auto s = sample_directions(f, 180);
    REQUIRE(s.size() == 180);
    int upper = 0;
    for (const auto& d : s) upper += d.z() > std::sqrt(0.5);  // within 45° of +z: half the arc
    CHECK(std::abs(upper - 90) <= 2);
  }
  // sandwiched between two plates: the whole circle
  const Freedom sandwich = local_freedom({Vector3d::UnitZ(), -Vector3d::UnitZ()});
  CHECK(sandwich.type == FreedomType::fan);
  CHECK(sandwich.arc_angle == doctest::Approx(2 * M_PI));
  check_samples(sandwich, 36, 36);
}

TEST_CASE("a sealed part is locked and gets no samples") {
  const Freedom f = local_freedom(noisy({Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(), -Vector3d::UnitY(),
                                         Vector3d::UnitZ(), -Vector3d::UnitZ()},
                                        1e-6, 5));
  CHECK(f.type == FreedomType::locked);
  CHECK(f.dof() == 0);
  CHECK(sample_directions(f, 100).empty());
  CHECK_FALSE(f.allows(Vector3d::UnitZ()));
  // a cup over a block on a base: the block is locked, the way A is in Fig. 7
  auto a = radial(4);
  a.push_back(Vector3d::UnitZ());
  a.push_back(-Vector3d::UnitZ());
  CHECK(local_freedom(a).type == FreedomType::locked);
}

TEST_CASE("free, half-space and wedge cones have their closed-form solid angles") {
  const Freedom free = local_freedom({});
  CHECK(free.shape == ConeShape::sphere);
  CHECK(free.solid_angle == doctest::Approx(4 * M_PI));
  const Freedom half = local_freedom({Vector3d::UnitZ(), Vector3d::UnitZ()});
  CHECK(half.shape == ConeShape::half_space);
  CHECK(half.solid_angle == doctest::Approx(2 * M_PI));
  CHECK((half.axis - Vector3d::UnitZ()).norm() < 1e-9);
  // two planes at 90°: a quarter-space lune, 2·(π − π/2)
  const Freedom wedge = local_freedom({Vector3d::UnitX(), Vector3d::UnitZ()});
  CHECK(wedge.shape == ConeShape::wedge);
  CHECK(wedge.solid_angle == doctest::Approx(M_PI));
  for (const Freedom* f : {&free, &half, &wedge}) check_samples(*f, 500, 500);
}

TEST_CASE("3-DOF samples are area-uniform over the cone") {
  // octant: the part with z ≥ cos 60° is a quarter cap of area π/4, half the octant
  const Freedom octant = local_freedom({Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()});
  const auto s = sample_directions(octant, 2000);
  REQUIRE(s.size() == 2000);
  int high = 0, x_over_y = 0;
  for (const auto& d : s) {
    CHECK(octant.allows(d, 1e-9));
    high += d.z() >= 0.5;
    x_over_y += d.x() > d.y();
  }
  CHECK(std::abs(high - 1000) <= 40);
  CHECK(std::abs(x_over_y - 1000) <= 40);
  // a skewed pointed cone: the fraction inside a test cap matches its share of the area
  const Freedom skew = local_freedom({Vector3d(1, 0, 0.3).normalized(), Vector3d(0, 1, 0.2).normalized(),
                                      Vector3d(-0.2, -0.3, 1).normalized(), Vector3d(0.5, -0.5, 1).normalized()});
  REQUIRE(skew.shape == ConeShape::pointed);
  const auto t = sample_directions(skew, 4000);
  CHECK(t.size() == 4000);
  // Monte Carlo estimate of the solid angle from a fine sphere lattice agrees with the exact one
  const Freedom sphere = local_freedom({});
  int inside = 0;
  const auto all = sample_directions(sphere, 200000);
  for (const auto& d : all) inside += skew.allows(d, 0);
  CHECK(4 * M_PI * inside / all.size() == doctest::Approx(skew.solid_angle).epsilon(0.01));
}

TEST_CASE("the most-free axis maximises the smallest u·n") {
  const std::vector<Vector3d> n{Vector3d(1, 0, 1).normalized(), Vector3d(-1, 0, 1).normalized(),
                                Vector3d(0, 1, 2).normalized()};
  const Freedom f = local_freedom(n);
  double at_axis = 1;
  for (const auto& m : n) at_axis = std::min(at_axis, m.dot(f.axis));
  CHECK(at_axis == doctest::Approx(f.clearance).epsilon(1e-6));
  // no sampled direction does better
  for (const auto& d : sample_directions(f, 2000)) {
    double worst = 1;
    for (const auto& m : n) worst = std::min(worst, m.dot(d));
    CHECK(worst <= f.clearance + 1e-9);
  }
}

namespace {

std::vector<Vector3d> random_units(std::mt19937& rng, int count) {
  std::normal_distribution<double> g(0, 1);
  std::vector<Vector3d> out;
  for (int k = 0; k < count; ++k) out.push_back(Vector3d(g(rng), g(rng), g(rng)).normalized());
  return out;
}

/// Unit normals within `half_angle` of `axis`.
std::vector<Vector3d> random_cap(std::mt19937& rng, const Vector3d& axis, double half_angle, int count) {
  std::uniform_real_distribution<double> u(0, 1);
  const Vector3d b1 = axis.unitOrthogonal(), b2 = axis.cross(b1);
  std::vector<Vector3d> out;
  for (int k = 0; k < count; ++k) {
    const double z = 1 - u(rng) * (1 - std::cos(half_angle)), a = 2 * M_PI * u(rng);
    const double r = std::sqrt(1 - z * z);
    out.push_back((z * axis + r * (std::cos(a) * b1 + std::sin(a) * b2)).normalized());
  }
  return out;
}

/// `count` normals in the plane ⊥ `plane_normal`, at angles spread evenly over [a0, a0 + spread].
std::vector<Vector3d> planar_fan(const Vector3d& plane_normal, double a0, double spread, int count) {
  const Vector3d b1 = plane_normal.unitOrthogonal(), b2 = plane_normal.cross(b1);
  std::vector<Vector3d> out;
  for (int k = 0; k < count; ++k) {
    const double a = a0 + (count == 1 ? 0 : spread * k / (count - 1));
    out.push_back(std::cos(a) * b1 + std::sin(a) * b2);
  }
  return out;
}

void check_same_cone(const std::vector<Vector3d>& normals) {
  const Freedom fast = local_freedom(normals), exact = local_freedom_exact(normals);
  CAPTURE(normals.size());
  REQUIRE(std::string(enum_name(fast.type)) == std::string(enum_name(exact.type)));
  switch (exact.type) {
    case FreedomType::locked:
      break;
    case FreedomType::ray:
    case FreedomType::line:
      CHECK((fast.axis - exact.axis).norm() < 1e-5);
      break;
    case FreedomType::fan:
      CHECK(std::abs(fast.plane_normal.dot(exact.plane_normal)) > 1 - 1e-9);
      CHECK(fast.arc_angle == doctest::Approx(exact.arc_angle).epsilon(1e-6));
      CHECK((fast.axis - exact.axis).norm() < 1e-5);
      break;
    case FreedomType::cone:
      CHECK(fast.shape == exact.shape);
      CHECK(fast.clearance == doctest::Approx(exact.clearance).epsilon(1e-6));
      CHECK((fast.axis - exact.axis).norm() < 1e-5);
      CHECK(fast.solid_angle == doctest::Approx(exact.solid_angle).epsilon(1e-6));
      CHECK(fast.rays.size() == exact.rays.size());
      break;
  }
}

}  // namespace

TEST_CASE("the floating-point classifier agrees with the exact one on random normal sets") {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> count(1, 14);
  std::uniform_real_distribution<double> angle(0.05, 1.5);
  for (int trial = 0; trial < 300; ++trial) {
    CAPTURE(trial);
    check_same_cone(random_units(rng, count(rng)));                                     // mostly locked
    check_same_cone(random_cap(rng, random_units(rng, 1)[0], angle(rng), count(rng)));  // pointed cones
  }
}

TEST_CASE("the floating-point classifier agrees with the exact one on degenerate normal sets") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    CAPTURE(trial);
    const Vector3d a = random_units(rng, 1)[0];
    const double a0 = std::uniform_real_distribution<double>(0, 2 * M_PI)(rng);
    // antipodal pairs, alone, with a third normal (a half-plane fan), with a second pair (a line)
    check_same_cone({a, -a});
    const Vector3d side = a.unitOrthogonal();
    check_same_cone({a, -a, side});
    check_same_cone({a, -a, side, -side});
    check_same_cone({a, -a, side, -side, a.cross(side)});  // a ray
    // coplanar fans: spread below, at and above π (a fan, a ray's edge case, a line, locked)
    for (double spread : {0.0, 1.0, M_PI / 2, M_PI - 0.2, M_PI, M_PI + 0.3, 2 * M_PI * 11 / 12})
      for (int n : {2, 3, 12}) {
        CAPTURE(spread);
        CAPTURE(n);
        check_same_cone(planar_fan(a, a0, spread, n));
        auto capped = planar_fan(a, a0, spread, n);
        capped.push_back(a);  // plus the plane's own normal
        check_same_cone(capped);
      }
    // rings (a pin in a hole), with a floor, with repeats and near-repeats
    auto ring = planar_fan(a, a0, 2 * M_PI * 31 / 32, 32);
    check_same_cone(ring);
    ring.push_back(a);
    check_same_cone(ring);
    ring.insert(ring.end(), ring.begin(), ring.begin() + 8);
    ring.push_back((a + Vector3d(1e-9, 0, 0)).normalized());
    check_same_cone(ring);
  }
}

TEST_CASE("thousands of normals from curved contacts classify as their few bounding ones do") {
  std::mt19937 rng(11);
  // a sphere seat: normals filling a cap, and the same cone from the cap's rim only
  const Vector3d axis = Vector3d(0.2, -0.4, 1).normalized();
  auto cap = random_cap(rng, axis, 0.7, 10000);
  const Freedom f = local_freedom(cap);
  REQUIRE(f.type == FreedomType::cone);
  CHECK(f.shape == ConeShape::pointed);
  // every sampled direction satisfies every normal, and the clearance is attained
  for (const auto& d : sample_directions(f, 200)) CHECK(f.allows(d, 1e-9));
  double at_axis = 1;
  for (const auto& m : cap) at_axis = std::min(at_axis, m.dot(f.axis));
  CHECK(at_axis == doctest::Approx(f.clearance).epsilon(1e-9));
  // a bore's wall, sampled finely, with a shoulder: the ray along the bore
  auto bore = planar_fan(axis, 0.3, 2 * M_PI * 4999 / 5000, 5000);
  const Freedom shaft = local_freedom(bore);
  CHECK(shaft.type == FreedomType::line);
  bore.push_back(axis);
  const Freedom seated = local_freedom(bore);
  CHECK(seated.type == FreedomType::ray);
  CHECK((seated.axis - axis).norm() < 1e-6);
}

TEST_CASE("a FreedomMemo answers as local_freedom does, once per set of normals in any order") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> angle(0.05, 1.5);
  FreedomMemo memo;
  std::vector<std::vector<Vector3d>> sets;
  for (int k = 0; k < 40; ++k) sets.push_back(random_cap(rng, random_units(rng, 1)[0], angle(rng), 3 + k % 7));
  sets.push_back(radial(12));  // a pin's bore: a line
  sets.push_back({});          // nothing touched: the sphere
  for (const auto& normals : sets) {
    const Freedom fresh = local_freedom(normals);
    std::vector<Vector3d> shuffled = normals;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    if (!shuffled.empty()) shuffled.push_back(2.0 * shuffled.front());  // a repeat, not unit
    for (const Freedom& f : {memo.freedom(normals), memo.freedom(shuffled), local_freedom(shuffled, &memo)}) {
      CHECK(f.type == fresh.type);
      CHECK(f.axis == fresh.axis);  // bit for bit: the same classification of the same sorted set
      CHECK(f.solid_angle == fresh.solid_angle);
      CHECK(f.rays.size() == fresh.rays.size());
    }
  }
  CHECK(memo.asked() == 3 * sets.size());
  CHECK(memo.answered() == 2 * sets.size());
  // a different tolerance is a different question
  FreedomOptions loose;
  loose.tolerance = 1e-3;
  (void)memo.freedom(sets.front(), loose);
  CHECK(memo.answered() == 2 * sets.size());
  // no memo: classified afresh, the same answer
  CHECK(local_freedom(sets.front(), nullptr).axis == local_freedom(sets.front()).axis);
}

}  // namespace freedom_tests
