// STEP assemblies: files written here with OpenCASCADE (products, nested instances, placements,
// units) read back as parts with exact names, poses and volumes, and planned like their STL twins.
#include <doctest/doctest.h>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Controller.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "blockplan/assembly.hpp"
#include "blockplan/cases.hpp"
#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/report.hpp"
#include "blockplan/schedule.hpp"
#include "blockplan/step_read.hpp"
#include "module.hpp"
#include "plan_check.hpp"
#include "support.hpp"

namespace step_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;
namespace fs = std::filesystem;

namespace {

/// An XCAF document built product by product, written as STEP.
class StepBuilder {
 public:
  StepBuilder() {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));  // the writer's statistics
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", document_);
    tool_ = XCAFDoc_DocumentTool::ShapeTool(document_->Main());
    XCAFDoc_DocumentTool::SetLengthUnit(document_, 0.001);  // the document's lengths are mm
  }
  ~StepBuilder() { XCAFApp_Application::GetApplication()->Close(document_); }

  TDF_Label part(const std::string& name, const TopoDS_Shape& shape) {
    const TDF_Label label = tool_->AddShape(shape, false);
    TDataStd_Name::Set(label, name.c_str());
    return label;
  }
  TDF_Label assembly(const std::string& name) {
    const TDF_Label label = tool_->NewShape();
    TDataStd_Name::Set(label, name.c_str());
    return label;
  }
  void place(const TDF_Label& parent, const TDF_Label& child, const gp_Trsf& where = {}) {
    tool_->AddComponent(parent, child, TopLoc_Location(where));
  }
  /// `unit`: the length unit the file states ("MM", "INCH"); the document's lengths are mm.
  void write(const fs::path& file, const char* unit = "MM") {
    tool_->UpdateAssemblies();
    STEPControl_Controller::Init();  // declares write.step.unit, which the writer reads when it is made
    Interface_Static::SetCVal("write.step.unit", unit);
    STEPCAFControl_Writer writer;
    writer.SetNameMode(true);
    REQUIRE(writer.Transfer(document_, STEPControl_AsIs));
    REQUIRE(writer.Write(file.string().c_str()) == IFSelect_RetDone);
    Interface_Static::SetCVal("write.step.unit", "MM");
  }

 private:
  Handle(TDocStd_Document) document_;
  Handle(XCAFDoc_ShapeTool) tool_;
};

TopoDS_Shape box(const Vector3d& lo, const Vector3d& hi) {
  return BRepPrimAPI_MakeBox(gp_Pnt(lo.x(), lo.y(), lo.z()), gp_Pnt(hi.x(), hi.y(), hi.z())).Shape();
}

TopoDS_Shape cylinder(const Vector3d& base, double radius, double height) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(base.x(), base.y(), base.z()), gp::DZ()), radius, height).Shape();
}

std::vector<std::string> names_of(const Assembly& a) {
  std::vector<std::string> names;
  for (const Part& p : a.parts) names.push_back(p.name);
  return names;
}

gp_Trsf translation(double x, double y, double z) {
  gp_Trsf t;
  t.SetTranslation(gp_Vec(x, y, z));
  return t;
}

/// The fixture cube_notch (engine/cases/fixtures.cpp) as STEP: a 40×40×30 plate less its corner
/// cell [20,40]²×[10,30], and the cube that fills it.
fs::path write_cube_notch(const fs::path& file, const char* unit = "MM") {
  StepBuilder step;
  const TDF_Label root = step.assembly("notch");
  const TopoDS_Shape plate = BRepAlgoAPI_Cut(box({0, 0, 0}, {40, 40, 30}), box({20, 20, 10}, {40, 40, 30})).Shape();
  step.place(root, step.part("plate", plate));
  step.place(root, step.part("cube", box({0, 0, 0}, {20, 20, 20})), translation(20, 20, 10));
  step.write(file, unit);
  return file;
}

}  // namespace

TEST_CASE("STEP: the cube in a notch reads as its two products, placed, with exact volumes") {
  const auto dir = test::scratch("step_notch");
  const Assembly a = load_assembly(write_cube_notch(dir / "notch.step"));
  CHECK(a.name == "notch");
  CHECK(a.units == Units::mm);
  CHECK(a.step_file_units == "millimetre");
  REQUIRE(a.parts.size() == 2);
  CHECK(names_of(a) == std::vector<std::string>{"plate_1", "cube_1"});
  CHECK(a.parts[0].mass.volume == doctest::Approx(40 * 40 * 30 - 20 * 20 * 20).epsilon(1e-9));
  CHECK(a.parts[1].mass.volume == doctest::Approx(8000).epsilon(1e-9));
  CHECK((a.parts[1].mass.bounds.min() - Vector3d(20, 20, 10)).norm() < 1e-9);
  CHECK((a.parts[1].pose.translation - Vector3d(20, 20, 10)).norm() < 1e-12);
  CHECK(a.parts[1].mesh_file == dir / "notch.step");
  // the tree: the root, then one node per instance
  REQUIRE(a.step_tree.size() == 3);
  CHECK(a.step_tree[0].parent == -1);
  CHECK(a.step_tree[2].product == "cube");
  CHECK(a.step_tree[2].part == 1);
}

TEST_CASE("STEP: the same product read from STEP and from STL gives the same plan") {
  const auto dir = test::scratch("step_same_plan");
  const Assembly from_step = load_assembly(write_cube_notch(dir / "notch.step"));
  const Case fixture = fixtures::cube_notch();
  const Assembly from_stl = load_assembly(write_assembly(dir / "stl", "notch", Units::mm, fixture.parts));
  for (const EngineKind engine : {EngineKind::exact, EngineKind::voxel}) {
    PlanOptions options;
    EngineOptions options_engine;
    options_engine.kind = engine;
    const Plan a = plan_assembly(from_step, options, options_engine),
               b = plan_assembly(from_stl, options, options_engine);
    REQUIRE(a.steps.size() == 1);
    REQUIRE(b.steps.size() == 1);
    CHECK(from_step.parts[a.steps[0].moving[0]].name == "cube_1");
    CHECK(from_stl.parts[b.steps[0].moving[0]].name == "cube");
    CHECK((a.steps[0].direction - b.steps[0].direction).norm() < 1e-9);
    CHECK(a.steps[0].distance == doctest::Approx(b.steps[0].distance));
    // the notch's removal cone is the +x+y+z octant
    CHECK(a.steps[0].direction.minCoeff() >= -1e-9);
    test::expect_plan_verifies(from_step, a, dir / "plan.json");
  }
}

TEST_CASE("STEP: a file in inches reads in mm, and says its unit") {
  const auto dir = test::scratch("step_inch");
  const Assembly mm = load_assembly(write_cube_notch(dir / "mm.step", "MM"));
  const Assembly inch = load_assembly(write_cube_notch(dir / "inch.step", "INCH"));
  CHECK(test::read_text(dir / "inch.step").find("'INCH'") != std::string::npos);
  CHECK(inch.step_file_units == "INCH");
  CHECK(inch.units == Units::mm);
  REQUIRE(inch.parts.size() == 2);
  for (std::size_t p = 0; p < 2; ++p) {
    CHECK(inch.parts[p].mass.volume == doctest::Approx(mm.parts[p].mass.volume).epsilon(1e-9));
    CHECK((inch.parts[p].mass.bounds.min() - mm.parts[p].mass.bounds.min()).norm() < 1e-9);
    CHECK((inch.parts[p].mass.bounds.max() - mm.parts[p].mass.bounds.max()).norm() < 1e-9);
  }
}

TEST_CASE("STEP: nested, instanced sub-assemblies compose their placements and share one tessellation") {
  // a base plate; a 'pair' sub-assembly of two pins placed twice, the second turned 90° about z
  const auto dir = test::scratch("step_nested");
  {
    StepBuilder step;
    const TDF_Label root = step.assembly("rig");
    step.place(root, step.part("base", box({-50, -50, -5}, {50, 50, 0})));
    const TDF_Label pin = step.part("pin", cylinder({0, 0, 0}, 2, 10));
    const TDF_Label pair = step.assembly("pair");
    step.place(pair, pin, translation(-5, 0, 0));
    step.place(pair, pin, translation(5, 0, 0));
    step.place(root, pair, translation(-20, 0, 0));
    gp_Trsf turned;
    turned.SetRotation(gp_Ax1(gp::Origin(), gp::DZ()), M_PI / 2);
    step.place(root, pair, translation(20, 0, 0) * turned);
    step.write(dir / "rig.stp");
  }
  const Assembly a = load_assembly(dir / "rig.stp");
  REQUIRE(a.parts.size() == 5);
  CHECK(names_of(a) ==
        std::vector<std::string>{"base_1", "pair_1/pin_1", "pair_1/pin_2", "pair_2/pin_1", "pair_2/pin_2"});
  // pin axes: (−25, 0), (−15, 0); the turned pair's at (20, −5), (20, 5)
  const Vector3d axes[] = {{-25, 0, 5}, {-15, 0, 5}, {20, -5, 5}, {20, 5, 5}};
  for (int k = 0; k < 4; ++k) {
    const Part& pin = a.parts[static_cast<std::size_t>(k + 1)];
    CAPTURE(pin.name);
    CHECK((pin.mass.centroid - axes[k]).norm() < 1e-9);
    CHECK(pin.mesh.triangle_count() == a.parts[1].mesh.triangle_count());
    CHECK(pin.mass.volume == doctest::Approx(a.parts[1].mass.volume).epsilon(1e-12));
  }
  CHECK(std::abs(a.parts[3].pose.rotation.angularDistance(
            Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ())))) < 1e-12);
  // a tessellated pin of radius 2 with the default deflection (0.1 % of its diagonal) is within
  // 0.5 % of the true cylinder's volume, and inside it
  CHECK(a.parts[1].mass.volume < M_PI * 4 * 10);
  CHECK(a.parts[1].mass.volume > 0.995 * M_PI * 4 * 10);
  const Plan plan = plan_assembly(a);
  CHECK(plan.steps.size() == 4);
  test::expect_plan_verifies(a, plan, dir / "plan.json");
}

TEST_CASE("STEP: a bolt through two plates with a nut comes apart along its axis, head up") {
  const auto dir = test::scratch("step_bolt");
  {
    StepBuilder step;
    const TDF_Label root = step.assembly("joint");
    const TopoDS_Shape hole = cylinder({20, 20, -1}, 5.5, 12);
    const TopoDS_Shape plate = BRepAlgoAPI_Cut(box({0, 0, 0}, {40, 40, 5}), hole).Shape();
    const TDF_Label plate_label = step.part("plate", plate);
    step.place(root, plate_label);
    step.place(root, plate_label, translation(0, 0, 5));
    const TopoDS_Shape bolt = BRepAlgoAPI_Fuse(cylinder({20, 20, -4}, 5, 14), cylinder({20, 20, 10}, 9, 4)).Shape();
    step.place(root, step.part("bolt", bolt));
    const TopoDS_Shape nut = BRepAlgoAPI_Cut(cylinder({20, 20, -4}, 9, 4), cylinder({20, 20, -5}, 5.5, 6)).Shape();
    step.place(root, step.part("nut", nut));
    step.write(dir / "joint.step");
  }
  const Assembly a = load_assembly(dir / "joint.step");
  CHECK(names_of(a) == std::vector<std::string>{"plate_1", "plate_2", "bolt_1", "nut_1"});
  CHECK(a.joints.empty());
  for (const EngineKind engine : {EngineKind::exact, EngineKind::voxel}) {
    const Plan plan = test::plan_on(a, engine);
    REQUIRE(plan.steps.size() == 3);
    // nothing is threaded, so every part slides along the common axis; the bolt's head stops it
    // going down through the plates, so whichever set holds it leaves the rest upwards (in the
    // frame it is taken apart in: a turned-over set has gravity +z)
    for (const RemovalStep& step : plan.steps) {
      CHECK(std::abs(std::abs(step.direction.z()) - 1) < 1e-9);
      if (std::count(step.moving.begin(), step.moving.end(), std::size_t{2}))
        CHECK(step.direction.z() * -step.gravity_before.z() > 0);
    }
    test::expect_plan_verifies(a, plan, dir / "plan.json");
  }
}

TEST_CASE("STEP: init writes an assembly.json with one mesh per product that loads as the STEP file does") {
  const auto dir = test::scratch("step_init");
  write_cube_notch(dir / "notch.step");
  const auto r = test::run_cli("init " + (dir / "notch.step").string() + " --out " + (dir / "edit").string());
  REQUIRE(r.exit_code == 0);
  const Assembly a = load_assembly(dir / "edit");
  const Assembly b = load_assembly(dir / "notch.step");
  REQUIRE(a.parts.size() == b.parts.size());
  CHECK(fs::exists(dir / "edit" / "meshes" / "cube.stl"));
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    CHECK(a.parts[p].name == b.parts[p].name);
    CHECK(a.parts[p].mass.volume == doctest::Approx(b.parts[p].mass.volume).epsilon(1e-6));  // STL: floats
    CHECK((a.parts[p].mass.centroid - b.parts[p].mass.centroid).norm() < 1e-4);
  }
  // it refuses to overwrite, as for a directory of meshes
  CHECK(test::run_cli("init " + (dir / "notch.step").string() + " --out " + (dir / "edit").string()).exit_code == 2);
}

TEST_CASE("STEP: bad files are refused in one line naming the file") {
  const auto dir = test::scratch("step_bad");
  test::write_text(dir / "mesh.step", "solid cube\nendsolid cube\n");
  test::write_text(dir / "cut.step", "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\n");
  {
    StepBuilder step;  // a product whose shape is a lone edge
    step.place(step.assembly("wires"),
               step.part("edge", BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0)).Shape()));
    step.write(dir / "wires.step");
  }
  const std::pair<const char*, const char*> cases[] = {
      {"mesh.step", "not a STEP file"}, {"cut.step", "unreadable STEP file"}, {"wires.step", "holds no solid"}};
  for (const auto& bad : cases) {  // no structured binding: clang 14 cannot capture one in CAPTURE
    const char* file = bad.first;
    const char* words = bad.second;
    CAPTURE(file);
    try {
      load_assembly(dir / file);
      FAIL("loaded");
    } catch (const Error& e) {
      CHECK(e.category() == ErrorCategory::input);
      CHECK(e.file() == (dir / file).string());
      CHECK(e.message().find(words) != std::string::npos);
    }
    const auto r = test::run_cli("info " + (dir / file).string());
    CHECK(r.exit_code == 3);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("STEP: the CAx-IF AS1 assembly (Pro/ENGINEER, inches) reads as its 18 solids and plans") {
  const fs::path file = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "as1" / "as1_pe_203.stp";
  const Assembly a = load_assembly(file);
  CHECK(a.name == "AS1_PE_ASM");
  CHECK(a.step_file_units == "INCH");
  REQUIRE(a.parts.size() == 18);
  std::map<std::string, std::vector<std::size_t>> by_product;  // the last path component less its ordinal
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const std::string& name = a.parts[p].name;
    const std::string last = name.substr(name.rfind('/') + 1);
    by_product[last.substr(0, last.rfind('_'))].push_back(p);
  }
  CHECK(by_product["PLATE"].size() == 1);
  CHECK(by_product["L-BRACKET"].size() == 2);
  CHECK(by_product["BOLT"].size() == 6);
  CHECK(by_product["NUT"].size() == 8);
  CHECK(by_product["ROD"].size() == 1);
  CHECK(a.find_part("L_BRACKET_ASSEMBLY_ASM_2/NUT_BOLT_ASSEMBLY_ASM_3/BOLT_1") >= 0);
  CHECK(a.find_part("ROD_ASM_1/NUT_2") >= 0);
  // instances of one product: one tessellation, so equal volumes to the last bits of the placement
  for (const auto& [product, parts] : by_product)
    for (std::size_t p : parts)
      CHECK(a.parts[p].mass.volume == doctest::Approx(a.parts[parts[0]].mass.volume).epsilon(1e-9));
  // the placements put the whole in the box the file's coordinates give, in inches: x −150..50,
  // y −27..60, z −75..75 (the extremes are plane faces, so the tessellation reaches them)
  const Box3 b = a.bounds();
  CHECK((b.min() - 25.4 * Vector3d(-150, -27, -75)).norm() < 1e-6);
  CHECK((b.max() - 25.4 * Vector3d(50, 60, 75)).norm() < 1e-6);
  // the construction geometry beside each part's solid is listed, not planned
  const auto skipped =
      std::count_if(a.step_tree.begin(), a.step_tree.end(), [](const StepNode& n) { return !n.skipped.empty(); });
  CHECK(skipped == 18);
  const Plan plan = plan_assembly(a);
  CHECK(plan.steps.size() == 17);
  test::expect_plan_verifies(a, plan, test::scratch("step_as1") / "plan.json");
  // the makespan objective (`plan`'s default): the brackets, bolts and rod slide off the plate and
  // its nuts as one set (a plane between them; two-means cuts through a bracket's bolts), and each
  // side is taken apart on its own: the line's bound on 3 robots, where the paper's rule joins 16 of
  // 17 in a chain
  CHECK(simulate_line(job_tree(plan), 3).makespan == 16);
  PlanOptions makespan;
  makespan.objective = PlanObjective::makespan;
  makespan.makespan.robots = 3;
  const Plan parallel = plan_assembly(a, makespan);
  test::expect_plan_verifies(a, parallel, test::scratch("step_as1") / "makespan.plan.json");
  CHECK(simulate_line(job_tree(parallel), 3).makespan == makespan_lower_bound(a.parts.size(), 3));
  CHECK(simulate_line(job_tree(parallel), 2).makespan == makespan_lower_bound(a.parts.size(), 2));
}

TEST_CASE("STEP: info shows the instance tree; plan and verify run on the file from the command line") {
  const auto dir = test::scratch("step_cli");
  write_cube_notch(dir / "notch.step");
  const auto info = test::run_cli("info " + (dir / "notch.step").string());
  CHECK(info.exit_code == 0);
  CHECK(info.out.find("STEP tree  (file units millimetre, read as mm)") != std::string::npos);
  CHECK(info.out.find("    cube_1  (cube)  -> part 1") != std::string::npos);
  const auto json = test::run_cli("info --json " + (dir / "notch.step").string());
  CHECK(json.out.find("\"file_units\": \"millimetre\"") != std::string::npos);
  const auto plan =
      test::run_cli("plan " + (dir / "notch.step").string() + " -q --out " + (dir / "plan.json").string());
  CHECK(plan.exit_code == 0);
  CHECK(test::read_text(dir / "plan.json").find("\"cube_1\"") != std::string::npos);
  const auto verify = test::run_cli("verify " + (dir / "notch.step").string() + " " + (dir / "plan.json").string());
  CHECK(verify.exit_code == 0);
}

TEST_CASE("STEP: a 1,000-part file of instanced rows reads with every placement composed") {
  // 100 rows (10 × 10, 30 mm apart) of 10 parts (a block and a peg in turn, 12 mm apart); docs/guide.md
  // quotes the time and memory of `blockplan info` on the file this leaves
  const auto dir = test::scratch("step_grid");
  {
    StepBuilder step;
    const TDF_Label root = step.assembly("grid");
    const TDF_Label block = step.part("block", box({0, 0, 0}, {10, 10, 10}));
    const TDF_Label peg = step.part("peg", cylinder({5, 5, 0}, 4, 10));
    const TDF_Label row = step.assembly("row");
    for (int k = 0; k < 10; ++k) step.place(row, k % 2 ? peg : block, translation(12.0 * k, 0, 0));
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) step.place(root, row, translation(0, 30.0 * i, 30.0 * j));
    step.write(dir / "grid.step");
  }
  const Assembly a = load_assembly(dir / "grid.step");
  REQUIRE(a.parts.size() == 1000);
  CHECK(a.parts[0].name == "row_1/block_1");
  CHECK(a.parts[999].name == "row_100/peg_5");
  // row 100 is (i, j) = (9, 9); its fifth peg is the row's tenth part, 108 mm along
  CHECK((a.parts[999].mass.bounds.min() - Vector3d(109, 271, 270)).norm() < 1e-9);
  std::set<std::string> names;
  for (const Part& p : a.parts) names.insert(p.name);
  CHECK(names.size() == 1000);
}

TEST_CASE("STEP: damaged copies of AS1 end in exit 0 or 3 with one line, never a crash") {
  // as a file damaged in a mail gateway or a half-finished download: 5 to 300 bytes replaced by
  // STEP punctuation and digits. OpenCASCADE dereferences what such entities leave null (most of
  // these crashed blockplan with a segmentation fault when it read STEP in its own process)
  const fs::path as1 = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "real-cad" / "as1" / "as1_pe_203.stp";
  const std::string original = test::read_text(as1);
  const std::string alphabet = "0123456789(),#=;.E-";
  const fs::path dir = test::scratch("step_damaged");
  std::mt19937_64 rng(203);
  int refused = 0;
  for (int copy = 0; copy < 20; ++copy) {
    std::string bytes = original;
    const std::size_t changes = 5 + rng() % 296;
    for (std::size_t k = 0; k < changes; ++k) bytes[rng() % bytes.size()] = alphabet[rng() % alphabet.size()];
    const fs::path file = dir / ("damaged" + std::to_string(copy) + ".stp");
    test::write_text(file, bytes);
    const auto r = test::run_cli("info " + file.string() + " -q", "step_damaged");
    CAPTURE(copy);
    CAPTURE(r.err);
    CHECK((r.exit_code == 0 || r.exit_code == 3));
    if (r.exit_code == 3) {
      ++refused;
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK(r.err.rfind("blockplan: input error: " + file.string() + ": ", 0) == 0);
    }
  }
  CHECK(refused >= 10);  // the damage is real: most copies are refused
  // a reader that takes too long or needs too much memory is stopped, and says so
  StepReadOptions hurried;
  hurried.time_limit_s = 0.01;
  CHECK_THROWS_WITH_AS(read_step(as1, hurried), doctest::Contains("OpenCASCADE took more than 0.01 s"), Error);
  StepReadOptions starved;
  starved.memory_limit = std::size_t{48} << 20;
  try {
    read_step(as1, starved);
  } catch (const Error& e) {
    CHECK((e.category() == ErrorCategory::input || e.category() == ErrorCategory::limit));
  }
  // the child's answer is the model read in this process, to the byte
  StepReadOptions here;
  here.isolate = false;
  const StepModel own = read_step(as1, here), isolated = read_step(as1);
  CHECK(own.name == isolated.name);
  CHECK(own.file_units == isolated.file_units);
  CHECK(own.tree.size() == isolated.tree.size());
  CHECK(own.shapes.size() == isolated.shapes.size());
  REQUIRE(own.parts.size() == isolated.parts.size());
  for (std::size_t k = 0; k < own.parts.size(); ++k) {
    CHECK(own.parts[k].name == isolated.parts[k].name);
    CHECK(own.parts[k].placement.matrix() == isolated.parts[k].placement.matrix());
    CHECK(own.parts[k].mesh.vertices == isolated.parts[k].mesh.vertices);
    CHECK(own.parts[k].mesh.triangles == isolated.parts[k].mesh.triangles);
  }
}

TEST_CASE(
    "modules: loaded from BLOCKPLAN_MODULE_DIR first; a missing or broken one is named, with where it was sought") {
  using detail::module_table;
  // the STEP module from the build tree, its table the same on every call
  const void* step = module_table("step");
  CHECK(step != nullptr);
  CHECK(module_table("step") == step);
  CHECK_THROWS_WITH_AS(module_table("no-such"),
                       doctest::Contains("blockplan's module libblockplan-no-such.so is missing (looked in "), Error);
  try {
    module_table("no-such");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::internal);
    // the build tree's engine folder, where meson puts the modules
    const fs::path built = fs::path(BLOCKPLAN_EXE).parent_path().parent_path() / "engine";
    CHECK(e.message().find("(looked in " + built.string() + ")") != std::string::npos);
  }
  // a file of that name that is no shared object: dlopen's complaint, naming the file
  const auto dir = test::scratch("modules");
  test::write_text(dir / "libblockplan-broken.so", "not an ELF file\n");
  ::setenv("BLOCKPLAN_MODULE_DIR", dir.c_str(), 1);
  const std::string broken = "cannot load blockplan's module " + (dir / "libblockplan-broken.so").string();
  CHECK_THROWS_WITH_AS(module_table("broken"), doctest::Contains(broken.c_str()), Error);
  ::unsetenv("BLOCKPLAN_MODULE_DIR");
}

}  // namespace step_tests
