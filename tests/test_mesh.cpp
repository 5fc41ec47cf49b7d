// Mass properties against closed forms; mesh repair and its refusals.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "blockplan/error.hpp"
#include "blockplan/mesh.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/mesh_repair.hpp"
#include "blockplan/primitives.hpp"
#include "support.hpp"

namespace mesh_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

void check_relative(double got, double want, double tolerance = 1e-9) {
  CHECK(std::abs(got - want) <= tolerance * std::abs(want));
}

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Vector3d(120.5, -40.25, 1000);
  return pose;
}

std::string error_of(TriMesh mesh) {
  try {
    repair_mesh(mesh);
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::input);
    return e.message();
  }
  return "";
}

}  // namespace

TEST_CASE("box: volume, centroid and area in closed form, also after a rigid motion") {
  const TriMesh box = make_box({1, 2, 3}, {4, 7, 11});  // 3 × 5 × 8
  MassProperties m = mass_properties(box);
  check_relative(m.volume, 120);
  check_relative(m.area, 2 * (15 + 24 + 40));
  CHECK((m.centroid - Vector3d(2.5, 4.5, 7)).norm() < 1e-12);
  const MassProperties moved = mass_properties(transformed(box, some_pose()));
  check_relative(moved.volume, 120);
  check_relative(moved.area, 158);
  CHECK((moved.centroid - some_pose() * Vector3d(2.5, 4.5, 7)).norm() < 1e-9 * 1000);
}

TEST_CASE("cylinder (regular prism): volume, centroid and area in closed form") {
  const int n = 96;
  const double r = 7.5, h = 20;
  const TriMesh cyl = make_cylinder({10, -5, 2}, r, h, n);
  const MassProperties m = mass_properties(cyl);
  const double polygon_area = 0.5 * n * r * r * std::sin(2 * M_PI / n);
  const double side = 2 * r * std::sin(M_PI / n);
  check_relative(m.volume, polygon_area * h);
  check_relative(m.area, 2 * polygon_area + n * side * h);
  CHECK((m.centroid - Vector3d(10, -5, 12)).norm() < 1e-12 * 20);
}

TEST_CASE("tetrahedron: volume |det|/6 and centroid at the vertex mean, for either vertex order") {
  const Vector3d a(0, 0, 0), b(3, 0, 0), c(0, 4, 0), d(0, 0, 5);
  for (const TriMesh& t : {make_tetrahedron(a, b, c, d), make_tetrahedron(a, c, b, d)}) {
    const MassProperties m = mass_properties(t);
    check_relative(m.volume, 3.0 * 4 * 5 / 6);
    CHECK((m.centroid - (a + b + c + d) / 4).norm() < 1e-12);
    const double slanted = 0.5 * (b - c).cross(d - c).norm();
    check_relative(m.area, 6 + 7.5 + 10 + slanted);
  }
}

TEST_CASE("cell solid: a plate with a corner notch is closed, with the notch's volume missing") {
  const TriMesh plate = make_cell_solid({0, 20, 40}, {0, 20, 40}, {0, 10, 20},
                                        [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 1); });
  TriMesh copy = plate;
  const RepairReport report = repair_mesh(copy);
  CHECK(report.findings().empty());
  CHECK(report.shells == 1);
  check_relative(mass_properties(plate).volume, 40 * 40 * 20 - 20 * 20 * 10);
}

TEST_CASE("repair welds a triangle soup and drops degenerate triangles") {
  const TriMesh box = make_box({0, 0, 0}, {1, 1, 1});
  TriMesh soup;
  soup.vertices.resize(box.triangle_count() * 3 + 3, 3);
  soup.triangles.resize(box.triangle_count() + 1, 3);
  for (Eigen::Index t = 0; t < box.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      soup.vertices.row(3 * t + k) = box.corner(t, k).transpose();
      soup.triangles(t, k) = static_cast<int>(3 * t + k);
    }
  const Eigen::Index last = box.triangle_count();
  soup.vertices.row(3 * last) << 0, 0, 0;  // a sliver with a repeated corner
  soup.vertices.row(3 * last + 1) << 1, 0, 0;
  soup.vertices.row(3 * last + 2) << 0, 0, 0;
  soup.triangles.row(last) << static_cast<int>(3 * last), static_cast<int>(3 * last + 1),
      static_cast<int>(3 * last + 2);
  const RepairReport report = repair_mesh(soup);
  CHECK(soup.vertex_count() == 8);
  CHECK(report.degenerate_dropped == 1);
  CHECK(soup.triangle_count() == 12);
  check_relative(mass_properties(soup).volume, 1);
}

TEST_CASE("repair turns an inside-out mesh outward and fixes single flipped triangles") {
  TriMesh box = make_cylinder({0, 0, 0}, 1, 2, 12);
  const double volume = mass_properties(box).volume;
  TriMesh inverted = box;
  for (Eigen::Index t = 0; t < inverted.triangle_count(); ++t)
    std::swap(inverted.triangles(t, 1), inverted.triangles(t, 2));
  RepairReport r = repair_mesh(inverted);
  CHECK(r.inverted);
  check_relative(mass_properties(inverted).volume, volume);

  TriMesh odd = box;
  std::swap(odd.triangles(3, 1), odd.triangles(3, 2));
  std::swap(odd.triangles(7, 1), odd.triangles(7, 2));
  r = repair_mesh(odd);
  CHECK(r.flipped_triangles == 2);
  CHECK_FALSE(r.inverted);
  check_relative(mass_properties(odd).volume, volume);
}

TEST_CASE("a hollow part keeps its cavity facing inward") {
  TriMesh shell = make_box({0, 0, 0}, {10, 10, 10});
  TriMesh cavity = make_box({2, 2, 2}, {8, 8, 8});  // outward as built: must be turned inward
  append(shell, cavity);
  const RepairReport r = repair_mesh(shell);
  CHECK(r.shells == 2);
  check_relative(mass_properties(shell).volume, 1000 - 216);
}

TEST_CASE("repair refuses open, non-manifold, non-finite and empty meshes") {
  TriMesh open = make_box({0, 0, 0}, {1, 1, 1});
  open.triangles.conservativeResize(11, 3);
  CHECK(error_of(open).find("open (non-watertight) mesh: 3 boundary edges") == 0);

  TriMesh fin = make_box({0, 0, 0}, {1, 1, 1});
  TriMesh extra;
  extra.vertices = fin.vertices;
  extra.triangles = fin.triangles.topRows(1);  // one triangle repeated: its edges are used 3 times
  append(fin, extra);
  // the appended copy has its own vertices, welded onto the originals
  CHECK(error_of(fin).find("non-manifold mesh") == 0);

  TriMesh nan = make_box({0, 0, 0}, {1, 1, 1});
  nan.vertices(5, 1) = std::nan("");
  CHECK(error_of(nan).find("non-finite coordinate") == 0);

  CHECK(error_of(TriMesh{}).find("empty mesh") == 0);
}

TEST_CASE("prisms with through and blind holes are closed, outward and of the closed-form volume") {
  const int n = 32;
  auto disc = [&](double r) { return 0.5 * n * r * r * std::sin(2 * M_PI / n); };
  const Polygon2 l_shape = {{0, 0}, {60, 0}, {60, 20}, {20, 20}, {20, 50}, {0, 50}};  // area 60·20 + 20·30 = 1800
  const TriMesh plate = make_prism(l_shape,
                                   {{circle_polygon({10, 10}, 4, n), 0, 8},     // through
                                    {circle_polygon({45, 10}, 3, n), 5, 8},     // blind from the top
                                    {circle_polygon({10, 40}, 2.5, n), 0, 6}},  // blind from below
                                   0, 8);
  TriMesh copy = plate;
  const RepairReport r = repair_mesh(copy);
  CHECK(r.findings().empty());  // nothing flipped: every triangle was built facing out
  CHECK(r.shells == 1);
  check_relative(mass_properties(plate).volume, 1800 * 8 - disc(4) * 8 - disc(3) * 3 - disc(2.5) * 6);
  // a pin made with the same circle fits its hole: same vertices on the wall
  const TriMesh pin = make_cylinder({45, 10, 5}, 3, 10, n);
  for (Eigen::Index v = 0; v < n; ++v) {
    bool found = false;
    for (Eigen::Index w = 0; w < plate.vertex_count() && !found; ++w)
      found = (plate.vertices.row(w) - pin.vertices.row(v)).norm() == 0;
    CHECK(found);
  }
}

TEST_CASE("prism refuses a hole that reaches neither face") {
  // the hole's own check, not another one the same call could trip
  CHECK_THROWS_WITH_AS(make_prism(rectangle({0, 0}, {10, 10}), {{circle_polygon({5, 5}, 2, 12), 2, 4}}, 0, 6),
                       doctest::Contains("a prism hole must span part of [z0, z1] and reach the top or the bottom"),
                       Error);
}

namespace {

/// Reads `text` as a mesh file with extension `ext`, repaired, and returns its volume.
double volume_of_file(const std::string& name, const std::string& text) {
  const auto file = test::scratch("readers") / name;
  std::ofstream(file, std::ios::binary) << text;
  TriMesh mesh = read_mesh(file);
  repair_mesh(mesh);
  return mass_properties(mesh).volume;
}

std::string binary_ply_cube(bool big_endian) {
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 8\nproperty double x\nproperty double y\nproperty double z\n"
                  "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, int size) {
    const auto* b = static_cast<const char*>(p);
    for (int k = 0; k < size; ++k) s += b[big_endian ? size - 1 - k : k];
  };
  for (int v = 0; v < 8; ++v)
    for (int k = 0; k < 3; ++k) {
      const double x = 2.0 * ((v >> k) & 1);
      put(&x, 8);
    }
  // quads, outward: -z, +z, -y, +y, -x, +x (vertex v has x = bit 0, y = bit 1, z = bit 2)
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s += char(4);
    for (int i : q) put(&i, 4);
  }
  return s;
}

}  // namespace

TEST_CASE("our mesh readers: STL, OBJ and PLY in their forms give the same cube") {
  // a 2 mm cube: volume 8
  CHECK(volume_of_file("cube.obj",
                       "# comment\nv 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 0 0 2\nv 2 0 2\nv 2 2 2\nv 0 2 2\nvn 0 0 1\n"
                       "f 1 4 3 2\nf 5/1 6/1 7/1 8/1\nf 1//1 2//1 6//1 5//1\nf -5/1/1 -1/1/1 -2/1/1 -6/1/1\n"
                       "f 1 5 8 4\nf 2 3 7 6\n") == doctest::Approx(8));
  CHECK(volume_of_file("cube_le.ply", binary_ply_cube(false)) == doctest::Approx(8));
  CHECK(volume_of_file("cube_be.ply", binary_ply_cube(true)) == doctest::Approx(8));
  const auto box = test::scratch("readers_stl");
  write_mesh(box / "box.stl", make_box({0, 0, 0}, {2, 2, 2}));  // binary, through PCL
  TriMesh binary = read_mesh(box / "box.stl");
  repair_mesh(binary);
  CHECK(mass_properties(binary).volume == doctest::Approx(8));
  CHECK_THROWS_WITH_AS(volume_of_file("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
                       doctest::Contains("vertex index 3 out of range"), Error);
  const std::string whole = binary_ply_cube(false);
  CHECK_THROWS_WITH_AS(volume_of_file("bad.ply", whole.substr(0, whole.size() - 10)),  // cut in the last face
                       doctest::Contains("the binary data ends in element 'face'"), Error);
}

namespace {

/// A 40 mm cube cut into n × n × n cells (12 n² surface triangles).
TriMesh fine_cube(int n) {
  std::vector<double> lines;
  for (int i = 0; i <= n; ++i) lines.push_back(40.0 * i / n);
  return make_cell_solid(lines, lines, lines, [](int, int, int) { return true; });
}

/// The mesh with every triangle's corners stored separately (as STL stores them), each coordinate
/// moved by up to `noise`, as a CAD export's float rounding does.
TriMesh noisy_soup(const TriMesh& mesh, double noise) {
  TriMesh soup;
  soup.vertices.resize(3 * mesh.triangle_count(), 3);
  soup.triangles.resize(mesh.triangle_count(), 3);
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Index v = 3 * t + k;
      // deterministic, different for every stored corner, within ±noise
      const Vector3d jitter(std::sin(1.3 * v), std::cos(2.1 * v), std::sin(0.7 * v + 1));
      soup.vertices.row(v) = (mesh.corner(t, k) + noise * jitter).transpose();
      soup.triangles(t, k) = static_cast<int>(v);
    }
  return soup;
}

}  // namespace

TEST_CASE("a cracked export: corners that differ by float noise are welded, and the solid is whole") {
  const TriMesh cube = make_box({0, 0, 0}, {40, 40, 40});  // diagonal 69.3: weld distance 6.9e-5
  TriMesh cracked = noisy_soup(cube, 2e-5);
  const RepairReport r = repair_mesh(cracked);
  CHECK(r.welded_vertices == 0);        // no two stored corners are equal
  CHECK(r.near_welded_vertices == 28);  // 36 stored corners onto the 8 of the cube
  CHECK(cracked.vertex_count() == 8);
  CHECK(r.weld_distance == doctest::Approx(1e-6 * std::sqrt(3.0) * 40));
  check_relative(mass_properties(cracked).volume, 64000, 1e-5);
  REQUIRE(r.findings().size() == 1);
  CHECK(r.findings()[0].kind == "weld");

  // the weld distance never exceeds its bound (the contact tolerance): noise beyond it stays open
  TriMesh wide = noisy_soup(cube, 1e-3);
  RepairOptions bounded;
  bounded.weld_max = 1e-5;  // the contact tolerance bounds the weld distance
  TriMesh bounded_copy = noisy_soup(cube, 2e-5);
  const RepairReport rb = repair_mesh(bounded_copy, {});
  CHECK(rb.near_welded_vertices == 28);
  CHECK_THROWS_WITH_AS(repair_mesh(wide, bounded), doctest::Contains("open (non-watertight) mesh"), Error);
}

TEST_CASE("a T-junction (a vertex on its neighbour's edge) is split so that the edges pair") {
  // a 2 × 2 × 1 slab whose top is two large triangles while its sides are cut at x = 1 and y = 1:
  // the sides' top midpoints lie on the top triangles' edges
  TriMesh slab = make_cell_solid({0, 1, 2}, {0, 1, 2}, {0, 1}, [](int, int, int) { return true; });
  Eigen::Index kept = 0;
  for (Eigen::Index t = 0; t < slab.triangle_count(); ++t) {
    const bool top = slab.corner(t, 0).z() == 1 && slab.corner(t, 1).z() == 1 && slab.corner(t, 2).z() == 1;
    if (!top) slab.triangles.row(kept++) = slab.triangles.row(t);
  }
  slab.triangles.conservativeResize(kept, 3);
  auto vertex_at = [&](double x, double y, double z) {
    for (Eigen::Index v = 0; v < slab.vertex_count(); ++v)
      if ((slab.vertices.row(v).transpose() - Vector3d(x, y, z)).norm() == 0) return static_cast<int>(v);
    FAIL("no vertex at (" << x << ", " << y << ", " << z << ")");
    return -1;
  };
  const int a = vertex_at(0, 0, 1), b = vertex_at(2, 0, 1), c = vertex_at(2, 2, 1), d = vertex_at(0, 2, 1);
  slab.triangles.conservativeResize(kept + 2, 3);
  slab.triangles.row(kept) << a, b, c;
  slab.triangles.row(kept + 1) << a, c, d;
  const RepairReport r = repair_mesh(slab);
  CHECK(r.tjunctions_split == 4);  // one midpoint on each of the top's four border edges
  CHECK(r.holes_filled == 0);
  check_relative(mass_properties(slab).volume, 4);
  CHECK(r.findings().front().kind == "t-junction");
}

TEST_CASE("a small hole is closed with the area it lacked; a real opening is refused with its size") {
  const TriMesh whole = fine_cube(4);  // a triangle is 50 mm², 0.52% of the surface
  REQUIRE(whole.triangle_count() == 192);
  TriMesh holed = whole;
  holed.triangles.row(100) = holed.triangles.row(191);  // one triangle missing (moved over)
  holed.triangles.conservativeResize(191, 3);
  RepairReport r = repair_mesh(holed);
  CHECK(r.holes_filled == 1);
  check_relative(r.hole_area_added, 50);  // half a 10 × 10 cell
  check_relative(mass_properties(holed).volume, 64000);
  check_relative(mass_properties(holed).area, 9600);

  // a whole cell missing (25 mm², 0.26%): a four-edge loop closed by a fan around its centroid
  TriMesh square = fine_cube(8);
  Eigen::Index kept = 0;
  for (Eigen::Index t = 0; t < square.triangle_count(); ++t) {
    const Vector3d c = (square.corner(t, 0) + square.corner(t, 1) + square.corner(t, 2)) / 3;
    const bool in_cell = c.z() == 40 && c.x() > 10 && c.x() < 15 && c.y() > 10 && c.y() < 15;
    if (!in_cell) square.triangles.row(kept++) = square.triangles.row(t);
  }
  REQUIRE(kept == 12 * 64 - 2);
  square.triangles.conservativeResize(kept, 3);
  r = repair_mesh(square);
  CHECK(r.holes_filled == 1);
  check_relative(r.hole_area_added, 25);
  check_relative(mass_properties(square).volume, 64000);

  // the whole top (16 cells, 1/6 of the surface) missing: an opening, not a hole
  TriMesh open = whole;
  kept = 0;
  for (Eigen::Index t = 0; t < open.triangle_count(); ++t)
    if (!(open.corner(t, 0).z() == 40 && open.corner(t, 1).z() == 40 && open.corner(t, 2).z() == 40))
      open.triangles.row(kept++) = open.triangles.row(t);
  open.triangles.conservativeResize(kept, 3);
  RepairOptions mm;
  mm.unit_name = "mm";
  try {
    repair_mesh(open, mm);
    FAIL("an open top was accepted");
  } catch (const Error& e) {
    CHECK(e.message().find("open (non-watertight) mesh: 16 boundary edges in 1 opening") == 0);
    CHECK(e.message().find("needs 1.6e+03 mm^2 to close (20% of the surface") !=
          std::string::npos);  // of the 8000 mm² left
  }
}

TEST_CASE("a tiny solid far from the origin keeps its orientation: its volume is summed about itself") {
  // a 4 µm box 2 cm out (in cm): summed about the origin, its terms of 1e-15 drowned its 1e-16 volume
  // and repair turned it inside out ("encloses no volume"; found by the pipeline property test)
  // and a 1e-9 box 1e6 out: counted from the origin, its weld cells had indices beyond any integer
  // (fuzz_pipeline, UBSan float-cast-overflow; the sanitized suite runs this too)
  for (double out : {2.0, 200.0, -3000.0, 1e6}) {
    CAPTURE(out);
    const Vector3d lo(out, -out / 2, out / 3);
    const double size = out < 1e5 ? 1 : 1e-3;  // at 1e6 the coordinates' own noise is 1e-10
    TriMesh box = make_box(lo, lo + size * Vector3d(4e-6, 3.8e-6, 7.6e-6));
    const double volume = std::pow(size, 3) * 4e-6 * 3.8e-6 * 7.6e-6;
    CHECK(mass_properties(box).volume == doctest::Approx(volume).epsilon(1e-6));
    const RepairReport report = repair_mesh(box, RepairOptions{});
    CHECK_FALSE(report.inverted);
    CHECK(mass_properties(box).volume == doctest::Approx(volume).epsilon(1e-6));
  }
}

}  // namespace mesh_tests
