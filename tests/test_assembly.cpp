// Loading assemblies from assembly.json and from directories of meshes, poses, units, formats.
#include <doctest/doctest.h>

#include <cmath>

#include "blockplan/assembly.hpp"
#include "blockplan/error.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/primitives.hpp"
#include "support.hpp"

using namespace blockplan;
using Eigen::Vector3d;
namespace fs = std::filesystem;

TEST_CASE("assembly.json: poses move the meshes into the world frame") {
  const auto dir = test::scratch("assembly_pose");
  write_mesh(dir / "cube.stl", make_box({-1, -1, -1}, {1, 1, 1}));
  write_mesh(dir / "rod.stl", make_box({0, 0, 0}, {4, 1, 1}));
  // rod rotated 90° about z (quaternion xyzw = 0,0,sin45,cos45), then lifted above the cube
  test::write_text(dir / "assembly.json", R"({
    "name": "posed", "units": "cm", "gravity": [0, 0, -9.81],
    "parts": [
      {"name": "cube", "mesh": "cube.stl"},
      {"name": "rod", "mesh": "rod.stl",
       "pose": {"translation": [10, 0, 5], "rotation_xyzw": [0, 0, 0.70710678, 0.70710678]},
       "_note": "keys starting with an underscore are the user's"}
    ]})");
  const Assembly a = load_assembly(dir / "assembly.json");
  CHECK(a.name == "posed");
  CHECK(a.units == Units::cm);
  CHECK((a.gravity - Vector3d(0, 0, -1)).norm() < 1e-12);
  REQUIRE(a.parts.size() == 2);
  const Part& rod = a.parts[1];
  CHECK(rod.mass.volume == doctest::Approx(4).epsilon(1e-6));
  // rod centroid (2, 0.5, 0.5) rotated by 90° about z → (−0.5, 2, 0.5), then translated
  CHECK((rod.mass.centroid - Vector3d(9.5, 2, 5.5)).norm() < 1e-5);
  CHECK(rod.mass.bounds.sizes().y() == doctest::Approx(4).epsilon(1e-6));
  CHECK(a.find_part("rod") == 1);
  CHECK(a.find_part("nope") == -1);
  CHECK(a.warnings.empty());
}

TEST_CASE("a directory of meshes in STL, OBJ and PLY loads with identity poses") {
  const auto dir = test::scratch("assembly_dir");
  write_mesh(dir / "a_box.stl", make_box({0, 0, 0}, {2, 2, 2}));
  write_mesh(dir / "b_cyl.stl", make_cylinder({5, 5, 0}, 1, 3, 24));
  write_mesh(dir / "d_bar.obj", make_box({20, 0, 0}, {24.5, 1.25, 2}));  // OBJ text keeps 6 digits
  write_mesh(dir / "c_tet.ply", make_tetrahedron({10, 0, 0}, {13, 0, 0}, {10, 4, 0}, {10, 0, 5}));
  test::write_text(dir / "notes.txt", "not a mesh");
  const Assembly a = load_assembly(dir);
  REQUIRE(a.parts.size() == 4);
  CHECK(a.parts[0].name == "a_box");
  CHECK(a.parts[1].name == "b_cyl");
  CHECK(a.parts[2].name == "c_tet");
  CHECK(a.parts[0].mass.volume == doctest::Approx(8).epsilon(1e-6));
  CHECK(a.parts[1].mass.volume == doctest::Approx(0.5 * 24 * std::sin(2 * M_PI / 24) * 3).epsilon(1e-6));
  CHECK(a.parts[2].mass.volume == doctest::Approx(10).epsilon(1e-6));
  CHECK(a.parts[3].name == "d_bar");
  CHECK(a.parts[3].mass.volume == doctest::Approx(4.5 * 1.25 * 2).epsilon(1e-9));
  CHECK(a.units == Units::mm);
  REQUIRE(a.warnings.size() == 1);
  CHECK(a.warnings[0].message.find("assuming mm") != std::string::npos);
}

TEST_CASE("a directory holding assembly.json is read through it") {
  const auto dir = test::scratch("assembly_json_dir");
  const auto file = write_assembly(
      dir, "pair", Units::m, {{"lower", make_box({0, 0, 0}, {1, 1, 1})}, {"upper", make_box({0, 0, 1}, {1, 1, 2})}});
  CHECK(file == dir / "assembly.json");
  const Assembly a = load_assembly(dir);
  CHECK(a.units == Units::m);
  CHECK(a.parts.size() == 2);
  CHECK(a.bounds().max().z() == doctest::Approx(2));
}

TEST_CASE("touching parts pass the overlap check; overlapping ones are named with their volume") {
  const LoadOptions options;
  CHECK_NOTHROW(make_assembly("touch", Units::mm,
                              {{"a", make_box({0, 0, 0}, {10, 10, 10})},
                               {"b", make_box({10, 0, 0}, {20, 10, 10})},
                               {"c", make_box({0, 0, 10}, {20, 10, 15})},
                               {"peg", make_cylinder({5, 5, 15}, 2, 5, 16)}},
                              options));
  try {
    make_assembly("clash", Units::mm,
                  {{"a", make_box({0, 0, 0}, {10, 10, 10})}, {"b", make_box({8, 0, 0}, {18, 10, 10})}});
    FAIL("overlap not reported");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::input);
    CHECK(e.part() == "a");
    // the common volume is 2 × 10 × 10 = 200 mm³, 20% of either part
    CHECK(e.message().find("'a' and 'b' share 200 mm^3 (20% of the smaller)") != std::string::npos);
  }
}

TEST_CASE("a slight overlap within the tolerance is a warning, not an error") {
  const Assembly a = make_assembly(
      "slight", Units::mm, {{"a", make_box({0, 0, 0}, {10, 10, 10})}, {"b", make_box({9.95, 0, 0}, {20, 10, 10})}});
  REQUIRE(a.warnings.size() == 1);
  CHECK(a.warnings[0].message.find("slight overlap") == 0);
}

TEST_CASE("the overlap check finds a peg pushed into a block, and is exact along z") {
  try {
    make_assembly("nested", Units::mm,
                  {{"block", make_box({0, 0, 0}, {10, 10, 10})}, {"pin", make_box({4, 4, 7}, {6, 6, 20})}});
    FAIL("overlap not reported");
  } catch (const Error& e) {
    CHECK(e.message().find("share 12 mm^3") != std::string::npos);  // 2 × 2 × 3
  }
}

namespace {

fs::path real_cad(const std::string& name) { return fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / name; }

}  // namespace

TEST_CASE("real CAD: an M3 screw closed only up to float noise is welded (or its crack closed); neither: open") {
  const Assembly a = load_assembly(real_cad("screw-in-chassis"));
  REQUIRE(a.parts.size() == 2);
  const Part& screw = a.parts[a.find_part("TXT-1 - Chassis-1 Demi chassis-1 MB4 vis M3 x 8-1")];
  CHECK(screw.repair.near_welded_vertices == 1);
  CHECK(screw.repair.weld_distance < 2e-5);  // 1e-6 of the screw's 13 mm diagonal
  CHECK(screw.repair.holes_filled == 0);
  // without welding the same crack is a 4-edge loop of no area, closed as a hole instead; without
  // either the screw is refused, as it was before both existed
  LoadOptions exact_only;
  exact_only.repair.weld_relative = 0;
  const Assembly unwelded = load_assembly(real_cad("screw-in-chassis"), exact_only);
  const Part& crack = unwelded.parts[unwelded.find_part(screw.name)];
  CHECK(crack.repair.near_welded_vertices == 0);
  CHECK(crack.repair.holes_filled == 1);
  CHECK(crack.repair.hole_area_added < 0.01);  // a sliver: 0.0039 mm² measured, of a 13 mm screw
  exact_only.repair.hole_area_fraction = 0;
  CHECK_THROWS_WITH_AS(load_assembly(real_cad("screw-in-chassis"), exact_only),
                       doctest::Contains("open (non-watertight) mesh: 4 boundary edges"), Error);
  // the screw sits in its tapped hole at nominal size: a press fit along the hole's axis (z)
  REQUIRE(a.joints.size() == 1);
  CHECK(a.joints[0].kind == JointKind::press_fit);
  CHECK(std::abs(a.joints[0].axis.z()) > 1 - 1e-6);
}

TEST_CASE("real CAD: a bolt and nut with modelled threads are a thread joint around the bolt's axis") {
  const Assembly a = load_assembly(real_cad("bolt-nut"));
  REQUIRE(a.joints.size() == 1);
  const Joint& j = a.joints[0];
  CHECK(j.kind == JointKind::thread);
  CHECK(std::abs(j.axis.z()) > 1 - 1e-6);  // the bolt is 50 mm along z
  // the axis passes through the bolt's centre line (its centroid's x and y)
  const Part& bolt = a.parts[a.find_part("PumpWithRealBoltsAndNuts - Bolt11L")];
  CHECK((j.point.head<2>() - bolt.mass.centroid.head<2>()).norm() < 0.05);
  CHECK(j.volume == doctest::Approx(329.3).epsilon(0.01));  // 5.09% of the nut, as measured before
  CHECK(j.depth == doctest::Approx(0.5).epsilon(0.05));     // M16's thread depth at nominal size
  LoadOptions strict;
  strict.interference = InterferencePolicy::error;
  CHECK_THROWS_WITH_AS(load_assembly(real_cad("bolt-nut"), strict), doctest::Contains("as a thread"), Error);
}

TEST_CASE("real CAD: the cube frame's 20 parts load, touching in their sockets without a joint") {
  const Assembly a = load_assembly(real_cad("cube-frame"));
  CHECK(a.parts.size() == 20);
  CHECK(a.joints.empty());
  CHECK(a.faults.empty());
}
