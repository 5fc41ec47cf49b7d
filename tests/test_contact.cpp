// Contacts and the liaison graph on the exact meshes; freedom of the fixtures from their contacts.
#include <doctest/doctest.h>
#include <omp.h>

#include <cmath>
#include <set>

#include "blockplan/cases.hpp"
#include "blockplan/contact.hpp"
#include "blockplan/contact_memo.hpp"
#include "blockplan/freedom.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/tiling.hpp"
#include "support.hpp"

namespace contact_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

using NamePair = std::pair<std::string, std::string>;

std::set<NamePair> found_liaisons(const Assembly& a, const LiaisonGraph& g) {
  std::set<NamePair> out;
  for (const Contact& c : g.contacts) out.insert(std::minmax(a.parts[c.a].name, a.parts[c.b].name));
  return out;
}

/// Equal sets, or a message naming what is missing and what is extra.
bool same_liaisons(const std::set<NamePair>& found, const std::set<NamePair>& designed) {
  for (const auto& p : designed)
    if (!found.count(p)) MESSAGE("missing contact " << p.first << " - " << p.second);
  for (const auto& p : found)
    if (!designed.count(p)) MESSAGE("unexpected contact " << p.first << " - " << p.second);
  return found == designed;
}

std::set<NamePair> designed_liaisons(const Case& c) {
  std::set<NamePair> out;
  for (const auto& [p, q] : c.liaisons) out.insert(std::minmax(p, q));
  return out;
}

/// Freedom of the named parts against every other part.
Freedom freedom_of(const Assembly& a, const LiaisonGraph& g, const std::vector<std::string>& names) {
  std::vector<std::size_t> moving, rest;
  for (const auto& name : names) moving.push_back(static_cast<std::size_t>(a.find_part(name)));
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    if (std::find(moving.begin(), moving.end(), i) == moving.end()) rest.push_back(i);
  return local_freedom(constraint_normals(g, moving, rest));
}

double polygon_side(double r, int n) { return 2 * r * std::sin(M_PI / n); }
double polygon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * M_PI / n); }

}  // namespace

TEST_CASE("contact areas and normals of the fixtures in closed form") {
  {
    const Assembly a = assembly_of(fixtures::cube_notch());
    const LiaisonGraph g = find_contacts(a);
    REQUIRE(g.contacts.size() == 1);
    const Contact& c = g.contacts[0];
    CHECK(c.area == doctest::Approx(1200).epsilon(0.01));  // floor and two walls, 20 × 20 each
    REQUIRE(c.normals.size() == 3);
    for (const Vector3d& axis :
         {Vector3d(Vector3d::UnitX()), Vector3d(Vector3d::UnitY()), Vector3d(Vector3d::UnitZ())}) {
      bool found = false;
      for (const auto& n : c.normals) found = found || (n.direction - axis).norm() < 1e-9;  // plate → cube
      CHECK(found);
    }
  }
  {
    const Assembly a = assembly_of(fixtures::peg_blind_hole());
    const LiaisonGraph g = find_contacts(a);
    REQUIRE(g.contacts.size() == 1);
    // 32 wall facets 15 deep plus the floor disc
    CHECK(g.contacts[0].area == doctest::Approx(32 * polygon_side(5, 32) * 15 + polygon_area(5, 32)).epsilon(0.01));
    CHECK(g.contacts[0].normals.size() == 33);
  }
  {
    const Assembly a = assembly_of(fixtures::pin_through_hole());
    const LiaisonGraph g = find_contacts(a);
    REQUIRE(g.contacts.size() == 1);
    CHECK(g.contacts[0].area == doctest::Approx(32 * polygon_side(5, 32) * 10).epsilon(0.01));
  }
}

TEST_CASE("each fixture gets its exact class and cone from its own contacts") {
  auto single = [](const Case& c, const std::string& part) {
    const Assembly a = assembly_of(c);
    return freedom_of(a, find_contacts(a), {part});
  };
  const Freedom cube = single(fixtures::cube_notch(), "cube");
  CHECK(cube.type == FreedomType::cone);
  CHECK(cube.solid_angle == doctest::Approx(M_PI / 2).epsilon(0.01));
  const Freedom peg = single(fixtures::peg_blind_hole(), "peg");
  CHECK(peg.type == FreedomType::ray);
  CHECK((peg.axis - Vector3d::UnitZ()).norm() < 1e-6);
  const Freedom pin = single(fixtures::pin_through_hole(), "pin");
  CHECK(pin.type == FreedomType::line);
  CHECK((pin.axis - Vector3d::UnitZ()).norm() < 1e-6);
  const Freedom slot = single(fixtures::block_in_slot(), "block");
  CHECK(slot.type == FreedomType::fan);
  CHECK(slot.arc_angle == doctest::Approx(M_PI).epsilon(1e-6));
  CHECK(std::abs(slot.plane_normal.y()) == doctest::Approx(1));
  CHECK(single(fixtures::sealed_box(), "content").type == FreedomType::locked);
  const Freedom slab_cube = single(fixtures::slab_over_part(), "cube");
  CHECK(slab_cube.shape == ConeShape::half_space);  // on the plate, the slab does not touch it
}

TEST_CASE("A needs B (Fig. 7): A alone is locked, {A, B} leaves upward") {
  const Assembly a = assembly_of(fixtures::a_needs_b());
  const LiaisonGraph g = find_contacts(a);
  CHECK(freedom_of(a, g, {"A"}).type == FreedomType::locked);
  const Freedom both = freedom_of(a, g, {"A", "B"});
  CHECK(both.type == FreedomType::cone);
  CHECK(both.shape == ConeShape::half_space);
  CHECK((both.axis - Vector3d::UnitZ()).norm() < 1e-9);
}

TEST_CASE("the liaison graphs of the paper's products match their READMEs") {
  for (const Case& c : products::all()) {
    CAPTURE(c.name);
    const Assembly a = assembly_of(c);
    CHECK(same_liaisons(found_liaisons(a, find_contacts(a)), designed_liaisons(c)));
  }
}

TEST_CASE("the designed contacts of every fixture and generated assembly are found, and no others") {
  for (const Case& c : fixtures::all()) {
    CAPTURE(c.name);
    const Assembly a = assembly_of(c);
    CHECK(same_liaisons(found_liaisons(a, find_contacts(a)), designed_liaisons(c)));
  }
  for (GeneratedKind kind :
       {GeneratedKind::module_grid, GeneratedKind::tower, GeneratedKind::bricks, GeneratedKind::frame}) {
    const std::string kind_name = enum_name(kind);
    CAPTURE(kind_name);
    const Case c = generate({kind, 300, 5});
    const Assembly a = assembly_of(c);
    CHECK(same_liaisons(found_liaisons(a, find_contacts(a)), designed_liaisons(c)));
  }
}

TEST_CASE("contacts are the same for 1 and 2 threads") {
  const Assembly a = assembly_of(generate({GeneratedKind::bricks, 200, 2}));
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const LiaisonGraph one = find_contacts(a);
  omp_set_num_threads(2);
  const LiaisonGraph two = find_contacts(a);
  omp_set_num_threads(before);
  REQUIRE(one.contacts.size() == two.contacts.size());
  for (std::size_t k = 0; k < one.contacts.size(); ++k) {
    CHECK(one.contacts[k].a == two.contacts[k].a);
    CHECK(one.contacts[k].b == two.contacts[k].b);
    CHECK(one.contacts[k].area == two.contacts[k].area);
    REQUIRE(one.contacts[k].normals.size() == two.contacts[k].normals.size());
    for (std::size_t n = 0; n < one.contacts[k].normals.size(); ++n)
      CHECK(one.contacts[k].normals[n].direction == two.contacts[k].normals[n].direction);
  }
}

TEST_CASE("a part short of its neighbour by more than the tolerance is not in contact") {
  const Assembly a = make_assembly(
      "gap", Units::mm, {{"a", make_box({0, 0, 0}, {10, 10, 10})}, {"b", make_box({10.5, 0, 0}, {20, 10, 10})}});
  ContactOptions o;
  o.distance_tolerance = 0.1;
  CHECK(find_contacts(a, o).contacts.empty());
  o.distance_tolerance = 0.6;  // a modelled clearance fit counts when the user says so
  const LiaisonGraph g = find_contacts(a, o);
  REQUIRE(g.contacts.size() == 1);
  CHECK(g.contacts[0].area == doctest::Approx(100).epsilon(0.02));
  CHECK((g.contacts[0].normals[0].direction - Vector3d::UnitX()).norm() < 1e-9);
}

namespace {

/// find_contacts, and how many pairs it sampled (its progress's total).
std::pair<LiaisonGraph, std::size_t> contacts_sampling(const Assembly& a, bool share) {
  ContactOptions o;
  o.share_repeated_pairs = share;
  std::size_t sampled = 0;
  o.progress = [&](std::size_t, std::size_t total) { sampled = total; };
  LiaisonGraph g = find_contacts(a, o);
  return {std::move(g), sampled};
}

/// The same contacts as sampling each pair gives, up to its noise: a copy's samples that fall
/// within rounding of the tolerance or of a box's edge come out either way, so the same pair
/// translated gives areas a few 1e-4 apart and cluster means a few 1e-5 rad apart, which may swap
/// two clusters of near-equal area. Each normal is matched to the nearest of the other's.
void check_same_contacts(const LiaisonGraph& shared, const LiaisonGraph& sampled) {
  REQUIRE(shared.contacts.size() == sampled.contacts.size());
  double worst_area = 0, worst_cluster = 0, worst_direction = 0, worst_axis = 0;
  for (std::size_t k = 0; k < shared.contacts.size(); ++k) {
    const Contact &c = shared.contacts[k], &d = sampled.contacts[k];
    CAPTURE(k);
    CHECK(c.a == d.a);
    CHECK(c.b == d.b);
    worst_area = std::max(worst_area, std::abs(c.area - d.area) / d.area);
    worst_axis = std::max(worst_axis, (c.slide_axis - d.slide_axis).norm());
    REQUIRE(c.normals.size() == d.normals.size());
    for (const ContactNormal& n : c.normals) {
      const ContactNormal* nearest = &d.normals.front();
      for (const ContactNormal& m : d.normals)
        if ((m.direction - n.direction).norm() < (nearest->direction - n.direction).norm()) nearest = &m;
      worst_direction = std::max(worst_direction, (nearest->direction - n.direction).norm());
      worst_cluster = std::max(worst_cluster, std::abs(n.area - nearest->area) / c.area);
    }
  }
  MESSAGE("worst: area " << worst_area << ", cluster " << worst_cluster << ", normal " << worst_direction
                         << ", slide axis " << worst_axis);
  CHECK(worst_area < 1e-3);       // of the contact's area (measured 5e-4 on the tiled pump)
  CHECK(worst_cluster < 1e-3);    // a cluster's area, as a fraction of its contact's (2e-4)
  CHECK(worst_direction < 1e-3);  // radians: 0.06°, against 3° between clusters (6e-5)
  CHECK(worst_axis < 1e-6);       // (4e-9)
}

}  // namespace

TEST_CASE("a pair that repeats another gets its contact: a tiled pump and a brick wall, as if each were sampled") {
  const Assembly pump = load_assembly(std::filesystem::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "pump");
  const std::size_t kinds = contacts_sampling(pump, true).second;
  TilingRequest request;
  request.unit = std::filesystem::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "pump";
  request.rows = request.columns = 2;
  const auto dir = test::scratch("contact-tiled-pump");
  const Assembly tiled = load_assembly(write_tiling(dir, request));
  const auto [shared, sampled_shared] = contacts_sampling(tiled, true);
  const auto [each, sampled_each] = contacts_sampling(tiled, false);
  check_same_contacts(shared, each);
  CHECK(sampled_each == 4 * contacts_sampling(pump, false).second);  // the copies do not touch
  CHECK(sampled_shared == kinds);                                    // and add no kind of pair

  const Assembly wall = assembly_of(generate({GeneratedKind::bricks, 300, 3}));
  const auto [wall_shared, wall_sampled_shared] = contacts_sampling(wall, true);
  const auto [wall_each, wall_sampled_each] = contacts_sampling(wall, false);
  check_same_contacts(wall_shared, wall_each);
  CHECK(wall_sampled_shared * 10 < wall_sampled_each);  // a few kinds of brick and neighbour
}

TEST_CASE("after a join, the pairs the join left as they were are taken from the memo: the same graph, to the bit") {
  // as the planner does when it joins a stuck unit and plans again: the pump's lid joined with two
  // of its screws, and its ring with its shaft
  const Assembly pump = load_assembly(test::real_cad("pump"));
  ContactMemo memo;
  ContactOptions remembering;
  remembering.memo = &memo;
  const LiaisonGraph first = find_contacts(pump, remembering);
  CHECK(memo.given_again() == 0);
  CHECK(memo.size() >= first.contacts.size());
  auto index = [&](const char* name) {
    const int p = pump.find_part(name);
    REQUIRE(p >= 0);
    return static_cast<std::size_t>(p);
  };
  const std::vector<std::vector<std::size_t>> units = {
      {index("PumpAssembly - Lid-1"), index("PumpAssembly - Screw1-1"), index("PumpAssembly - Screw2-1")},
      {index("PumpAssembly - Ring-1"), index("PumpAssembly - Shaft-1")}};
  const Assembly joined = join_parts(pump, units, {"lid unit", "body unit"});
  std::vector<std::ptrdiff_t> kept(pump.parts.size(), -1);
  std::size_t both_kept = 0;  // contacts of the first graph between parts the join left
  for (std::size_t p = 0; p < pump.parts.size(); ++p)
    if (const int q = joined.find_part(pump.parts[p].name); q >= 0) kept[p] = q;
  for (const Contact& c : first.contacts) both_kept += kept[c.a] >= 0 && kept[c.b] >= 0;
  ContactMemo moved = memo.renumbered(kept);
  ContactOptions again;
  again.memo = &moved;
  const LiaisonGraph taken = find_contacts(joined, again), sampled = find_contacts(joined);
  CHECK(both_kept > 0);
  CHECK(moved.given_again() >= both_kept);  // and the pairs that touch nowhere
  REQUIRE(taken.contacts.size() == sampled.contacts.size());
  for (std::size_t k = 0; k < taken.contacts.size(); ++k) {
    const Contact &c = taken.contacts[k], &d = sampled.contacts[k];
    CAPTURE(joined.parts[d.a].name);
    CAPTURE(joined.parts[d.b].name);
    CHECK(c.a == d.a);
    CHECK(c.b == d.b);
    CHECK(c.area == d.area);
    CHECK(c.slide_axis == d.slide_axis);
    REQUIRE(c.normals.size() == d.normals.size());
    for (std::size_t n = 0; n < c.normals.size(); ++n) {
      CHECK(c.normals[n].direction == d.normals[n].direction);
      CHECK(c.normals[n].area == d.normals[n].area);
    }
  }
  // a pair whose order turns is sampled again (of two parts alike, the first is the one sampled)
  ContactMemo turned = memo.renumbered({1, 0});
  CHECK(turned.size() == 0);
}

TEST_CASE("pairs of the same shapes at another offset, or of shapes a little apart, are sampled each") {
  const TriMesh cube = make_box({0, 0, 0}, {10, 10, 10});
  auto moved = [](TriMesh m, const Vector3d& by) {
    m.vertices.rowwise() += by.transpose();
    return m;
  };
  // 0 below 1 and 2 beside 3: the same cubes, touching across z and across x
  const Assembly a = make_assembly(
      "offsets", Units::mm,
      {{"0", cube}, {"1", moved(cube, {0, 0, 10})}, {"2", moved(cube, {100, 0, 0})}, {"3", moved(cube, {110, 0, 0})}});
  const auto [g, sampled] = contacts_sampling(a, true);
  CHECK(sampled == 2);
  REQUIRE(g.contacts.size() == 2);
  CHECK((g.contacts[0].normals[0].direction - Vector3d::UnitZ()).norm() < 1e-9);
  CHECK((g.contacts[1].normals[0].direction - Vector3d::UnitX()).norm() < 1e-9);
  // 0 below 1 and 2 below 3, but 3's top corner a micrometre out: not the same shape
  TriMesh bent = moved(cube, {100, 0, 10});
  Eigen::Index top = 0;
  for (Eigen::Index v = 0; v < bent.vertex_count(); ++v)
    if (bent.vertices.row(v).sum() > bent.vertices.row(top).sum()) top = v;
  bent.vertices(top, 2) += 1e-3;
  const Assembly b = make_assembly(
      "bent", Units::mm, {{"0", cube}, {"1", moved(cube, {0, 0, 10})}, {"2", moved(cube, {100, 0, 0})}, {"3", bent}});
  CHECK(contacts_sampling(b, true).second == 2);
  // and the same cubes in the same places are sampled once
  const Assembly c = make_assembly(
      "same", Units::mm,
      {{"0", cube}, {"1", moved(cube, {0, 0, 10})}, {"2", moved(cube, {100, 0, 0})}, {"3", moved(cube, {100, 0, 10})}});
  CHECK(contacts_sampling(c, true).second == 1);
  CHECK(contacts_sampling(c, false).second == 2);
}

}  // namespace contact_tests
