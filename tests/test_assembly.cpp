// Loading assemblies from assembly.json and from directories of meshes, poses, units, formats.
#include <doctest/doctest.h>

#include <cmath>
#include <type_traits>

#include "blockplan/assembly.hpp"
#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/names.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/text.hpp"
#include "support.hpp"

namespace assembly_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;
namespace fs = std::filesystem;

TEST_CASE("parts move without copying their meshes") {
  // a std::vector<Part> that grows moves its parts only if moving cannot throw; else it copies
  // every mesh (an eighth of loading sixteen pumps side by side)
  CHECK(std::is_nothrow_move_constructible_v<MassProperties>);
  CHECK(std::is_nothrow_move_constructible_v<Part>);
  CHECK(std::is_nothrow_move_assignable_v<Part>);
  std::vector<Part> parts(1);
  parts[0].mesh = make_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  parts[0].mass = mass_properties(parts[0].mesh);
  const double* vertices = parts[0].mesh.vertices.data();
  parts.reserve(parts.capacity() + 1);  // the parts move to new storage
  CHECK(parts[0].mesh.vertices.data() == vertices);
  CHECK(parts[0].mass.volume == doctest::Approx(1));
  CHECK(parts[0].mass.bounds.max() == Eigen::Vector3d::Ones());
}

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

TEST_CASE("a mesh file named by several parts is read once and placed for each; unreadable, each part says so") {
  const auto dir = test::scratch("assembly_shared_file");
  write_mesh(dir / "rod.stl", make_box({0, 0, 0}, {4, 1, 1}));
  test::write_text(dir / "plate.stl", "not a mesh at all\n");
  test::write_text(dir / "assembly.json", R"({
    "name": "shared", "units": "mm",
    "parts": [
      {"name": "rod 1", "mesh": "rod.stl"},
      {"name": "rod 2", "mesh": "rod.stl", "pose": {"translation": [0, 5, 0]}},
      {"name": "rod 3", "mesh": "rod.stl", "pose": {"translation": [0, 0, 3], "rotation_xyzw": [0, 0, 0.70710678, 0.70710678]}},
      {"name": "plate 1", "mesh": "plate.stl"},
      {"name": "plate 2", "mesh": "plate.stl", "pose": {"translation": [50, 0, 0]}}
    ]})");
  LoadOptions keep_going;
  keep_going.keep_going = true;
  const Assembly a = load_assembly(dir, keep_going);
  REQUIRE(a.parts.size() == 5);
  CHECK((a.parts[0].mass.centroid - Vector3d(2, 0.5, 0.5)).norm() < 1e-6);
  CHECK((a.parts[1].mass.centroid - Vector3d(2, 5.5, 0.5)).norm() < 1e-6);
  CHECK((a.parts[2].mass.centroid - Vector3d(-0.5, 2, 3.5)).norm() < 1e-5);
  // both parts of the unreadable file are faults, with the same reason
  std::vector<std::string> unreadable;
  for (const Finding& f : a.faults)
    if (f.kind == "unreadable") unreadable.push_back(f.part + ": " + f.message);
  REQUIRE(unreadable.size() == 2);
  CHECK(unreadable[0].rfind("plate 1: ", 0) == 0);
  CHECK(unreadable[1].rfind("plate 2: ", 0) == 0);
  CHECK(unreadable[0].substr(9) == unreadable[1].substr(9));
}

TEST_CASE("parts naming one mesh file, turned alike, are each its first part's repair moved") {
  // a pin with one triangle of its cap missing (a small hole, closed by the repair), named by three
  // parts moved a non-integer way and by one turned a quarter
  const auto dir = test::scratch("assembly_shared_repair");
  TriMesh pin = make_cylinder({0, 0, 0}, 1, 4, 64);
  TriMesh holed = pin;
  holed.triangles.conservativeResize(pin.triangle_count() - 1, 3);
  holed.triangles.row(holed.triangle_count() - 1) = pin.triangles.row(pin.triangle_count() - 1);
  write_mesh(dir / "pin.stl", holed);
  test::write_text(dir / "assembly.json", R"({
    "name": "pins", "units": "mm",
    "parts": [
      {"name": "pin 1", "mesh": "pin.stl"},
      {"name": "pin 2", "mesh": "pin.stl", "pose": {"translation": [213.356627, 1.0, 0]}},
      {"name": "pin 3", "mesh": "pin.stl", "pose": {"translation": [0, 2.7182818, 0]}},
      {"name": "pin 4", "mesh": "pin.stl", "pose": {"translation": [5, 5, 0], "rotation_xyzw": [0, 0, 0.70710678, 0.70710678]}}
    ]})");
  const Assembly a = load_assembly(dir);
  REQUIRE(a.parts.size() == 4);
  const Part& first = a.parts[0];
  CHECK(first.repair.holes_filled == 1);
  std::size_t hole_warnings = 0;
  for (const Warning& w : a.warnings) hole_warnings += w.kind == "hole-filled";
  CHECK(hole_warnings == 4);  // each part says so
  for (std::size_t k = 1; k < a.parts.size(); ++k) {
    const Part& p = a.parts[k];
    CAPTURE(p.name);
    CHECK(p.repair.holes_filled == 1);
    CHECK(p.mesh.triangle_count() == first.mesh.triangle_count());
    CHECK(p.mass.volume == doctest::Approx(first.mass.volume).epsilon(1e-9));
    if (k == 3) {  // turned: repaired on its own, the same repair
      CHECK((p.mass.centroid -
             Vector3d(5 - first.mass.centroid.y(), 5 + first.mass.centroid.x(), first.mass.centroid.z()))
                .norm() < 1e-6);
      continue;
    }
    // moved: the first's mesh moved, vertex for vertex, triangle for triangle
    const Vector3d shift = p.pose.translation;
    CHECK((p.mesh.triangles.array() == first.mesh.triangles.array()).all());
    for (Eigen::Index v = 0; v < p.mesh.vertex_count(); ++v)
      CHECK(p.mesh.vertices.row(v) == first.mesh.vertices.row(v) + shift.transpose());
  }

  // an open mesh named by two parts: each is refused, for the same reason
  TriMesh open = pin;
  open.triangles.conservativeResize(pin.triangle_count() / 2, 3);
  write_mesh(dir / "open.stl", open);
  test::write_text(dir / "assembly.json", R"({
    "name": "open", "units": "mm",
    "parts": [
      {"name": "open 1", "mesh": "open.stl"},
      {"name": "open 2", "mesh": "open.stl", "pose": {"translation": [10, 0, 0]}},
      {"name": "pin", "mesh": "pin.stl", "pose": {"translation": [20, 0, 0]}}
    ]})");
  LoadOptions keep_going;
  keep_going.keep_going = true;
  const Assembly refused = load_assembly(dir, keep_going);
  REQUIRE(refused.faults.size() == 2);
  CHECK(refused.faults[0].part == "open 1");
  CHECK(refused.faults[1].part == "open 2");
  CHECK(refused.faults[0].kind == "open-mesh");
  CHECK(refused.faults[1].kind == refused.faults[0].kind);
  CHECK(refused.faults[1].message == refused.faults[0].message);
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
  CHECK(a.warnings[0].message.find("lengths read as mm") != std::string::npos);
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

using test::real_cad;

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

TEST_CASE("rigid groups: their parts become one, which may overlap within, with their mass and joints") {
  // left and right are one unit; top is pressed 0.2 mm into right (a planar fit, 2% of either), and
  // left overlaps right's neighbour `inner` by 20%: a fault between two parts, nothing within one
  LoadOptions options;
  options.rigid = {{"pair", {"left", "r*", "inner"}, "--rigid"}};
  const Assembly a = make_assembly("rigid", Units::mm,
                                   {{"left", make_box({0, 0, 0}, {10, 10, 10})},
                                    {"top", make_box({20, 0, 9.8}, {30, 10, 20})},
                                    {"right", make_box({20, 0, 0}, {30, 10, 10})},
                                    {"inner", make_box({8, 0, 0}, {18, 10, 10})}},
                                   options);
  REQUIRE(a.parts.size() == 2);
  const Part& pair = a.parts[0];  // where its first part was
  CHECK(pair.name == "pair");
  CHECK(pair.members == std::vector<std::string>{"left", "right", "inner"});
  CHECK(pair.mesh.triangle_count() == 36);
  CHECK(pair.mass.volume == doctest::Approx(3000));  // summed: the 200 mm³ left and inner share count twice
  CHECK((pair.mass.centroid - Vector3d((5 + 25 + 13) / 3.0, 5, 5)).norm() < 1e-9);
  CHECK(pair.repair.shells == 3);
  CHECK(a.parts[1].name == "top");
  CHECK(a.parts[1].members.empty());
  // the fit between top and right is now between top and the pair, its normal still from a into b
  REQUIRE(a.joints.size() == 1);
  CHECK(a.joints[0].a == 0);
  CHECK(a.joints[0].b == 1);
  CHECK(a.joints[0].kind == JointKind::planar);
  CHECK(a.joints[0].axis.z() > 0.99);  // from the pair (below) up into top
  for (const Warning& w : a.warnings) CHECK(w.message.find("'left' and 'inner'") == std::string::npos);

  // without the group the same parts are refused: left and inner overlap by 20%
  CHECK_THROWS_AS(
      make_assembly("unjoined", Units::mm,
                    {{"left", make_box({0, 0, 0}, {10, 10, 10})}, {"inner", make_box({8, 0, 0}, {18, 10, 10})}}),
      Error);
}

TEST_CASE("rigid groups: a group given twice counts once; clashes are refused naming the group") {
  const std::vector<PartMesh> parts = {{"a", make_box({0, 0, 0}, {1, 1, 1})},
                                       {"b", make_box({1, 0, 0}, {2, 1, 1})},
                                       {"c", make_box({2, 0, 0}, {3, 1, 1})},
                                       {"d", make_box({3, 0, 0}, {4, 1, 1})}};
  LoadOptions twice;
  twice.rigid = {{"g", {"a", "b"}, "assembly.json"}, {"g", {"b", "[ab]"}, "plan.json"}};
  const Assembly a = make_assembly("twice", Units::mm, parts, twice);
  REQUIRE(a.parts.size() == 3);
  CHECK(a.parts[0].members == std::vector<std::string>{"a", "b"});

  auto refusal = [&](std::vector<RigidGroup> groups) {
    LoadOptions options;
    options.rigid = std::move(groups);
    try {
      make_assembly("clash", Units::mm, parts, options);
    } catch (const Error& e) {
      return std::make_pair(e.category(), std::string(e.what()));
    }
    FAIL("joined what should be refused");
    return std::make_pair(ErrorCategory::internal, std::string());
  };
  const auto [kind, other_parts] = refusal({{"g", {"a", "b"}, "assembly.json"}, {"g", {"c", "d"}, "plan.json"}});
  CHECK(kind == ErrorCategory::input);
  CHECK(other_parts.find("plan.json") != std::string::npos);
  CHECK(other_parts.find("rigid group 'g': a group of that name, with other parts, is also given by assembly.json") !=
        std::string::npos);
  const auto [cli, named_like] = refusal({{"c", {"a", "b"}, "--rigid"}});
  CHECK(cli == ErrorCategory::usage);
  CHECK(named_like.find("rigid group 'c': it is named like a part it does not hold") != std::string::npos);
  CHECK(refusal({{"g", {"a", "e*"}, "--rigid"}}).second.find("no part matches 'e*'") != std::string::npos);
  CHECK(refusal({{"g", {"a", "a"}, "--rigid"}}).second.find("holds one part only ('a')") != std::string::npos);

  CHECK(parse_rigid_group("front bumper=x,y*").members == std::vector<std::string>{"x", "y*"});
  CHECK(parse_rigid_group("front bumper=x,y*").name == "front bumper");
  CHECK_THROWS_AS(parse_rigid_group("x,y"), Error);
  CHECK_THROWS_AS(parse_rigid_group("=x,y"), Error);
  CHECK_THROWS_AS(parse_rigid_group("g=x,,y"), Error);
}

TEST_CASE("rigid groups: assembly.json lists them, a pattern naming many") {
  const auto dir = test::scratch("assembly_rigid_json");
  write_mesh(dir / "base.stl", make_box({0, 0, 0}, {10, 10, 2}));
  write_mesh(dir / "bar1.stl", make_box({0, 0, 2}, {10, 1, 3}));
  write_mesh(dir / "bar2.stl", make_box({0, 9, 2}, {10, 10, 3}));
  test::write_text(dir / "assembly.json", R"({
    "name": "bars", "units": "mm",
    "parts": [{"name": "base", "mesh": "base.stl"}, {"name": "bar1", "mesh": "bar1.stl"},
              {"name": "bar2", "mesh": "bar2.stl"}],
    "rigid": [{"name": "frame", "parts": ["bar?"]}]})");
  const Assembly a = load_assembly(dir);
  REQUIRE(a.parts.size() == 2);
  CHECK(a.parts[1].name == "frame");
  CHECK(a.parts[1].members == std::vector<std::string>{"bar1", "bar2"});
  CHECK(a.parts[1].mass.volume == doctest::Approx(20));
  CHECK(a.file_of(a.parts[1]) == (dir / "assembly.json").string());  // no mesh file of its own
}

TEST_CASE("a set of parts prints the prefix its names share once, cut at a space") {
  CHECK(common_name_prefix({"PumpAssembly - Screw1-1", "PumpAssembly - Screw2-1"}) == "PumpAssembly - ");
  CHECK(name_set_text({"PumpAssembly - Screw1-1", "PumpAssembly - Screw2-1"}) == "PumpAssembly - {Screw1-1, Screw2-1}");
  CHECK(name_set_text({"box", "content"}) == "{box, content}");
  CHECK(name_set_text({"Box", "Box 2"}) == "{Box, Box 2}");  // no name is left empty
  CHECK(name_set_text({"a b c", "a b d", "a x"}, 2) == "a {b c, b d, … 1 more}");
  CHECK(name_set_text({"lone part"}) == "{lone part}");
}

TEST_CASE("names: UTF-8 kept as it is, anything else read as Latin-1; output files appear whole") {
  CHECK(valid_utf8("Bague \xc3\xa9tanch\xc3\xa9it\xc3\xa9"));
  CHECK(valid_utf8("Ring o'clock $HOME 100% \"x\""));
  CHECK_FALSE(valid_utf8("Bague \xe9tanch\xe9it\xe9"));  // Latin-1
  CHECK_FALSE(valid_utf8("\xc0\xaf"));                   // an overlong '/'
  CHECK_FALSE(valid_utf8("\xed\xa0\x80"));               // a surrogate
  CHECK_FALSE(valid_utf8("\xe2\x82"));                   // cut short
  CHECK(utf8_name("Bague \xe9tanch\xe9it\xe9") == "Bague \xc3\xa9tanch\xc3\xa9it\xc3\xa9");
  CHECK(utf8_name("d\xe2\x80\x99\xc3\xa9tanch\xc3\xa9it\xc3\xa9") == "d\xe2\x80\x99\xc3\xa9tanch\xc3\xa9it\xc3\xa9");
  CHECK(csv_field("plain") == "plain");
  CHECK(csv_field("a,b \"c\"") == "\"a,b \"\"c\"\"\"");
  CHECK(dot_escaped("say \"hi\" \\") == "say \\\"hi\\\" \\\\");

  const fs::path dir = test::scratch("atomic");
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomically(dir / "plan.json", "{}\n");
  CHECK(test::read_text(dir / "plan.json") == "{}\n");
  write_file_atomically(dir / "plan.json", "{\"a\": 1}\n");  // replaced whole
  CHECK(test::read_text(dir / "plan.json") == "{\"a\": 1}\n");
  CHECK_THROWS_WITH_AS(write_file_atomically(dir / "missing" / "plan.json", "{}"), doctest::Contains("cannot write"),
                       Error);
  std::size_t files = 0;
  for (const auto& item : fs::directory_iterator(dir)) files += item.is_regular_file();
  CHECK(files == 1);  // no temporary left behind
}

}  // namespace assembly_tests
