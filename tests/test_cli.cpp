// The CLI as a user runs it: the happy path, and every class of bad input with its one-line error
// and exit code (usage 2, input 3, limit 5).
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "blockplan/assembly.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/names.hpp"
#include "blockplan/primitives.hpp"
#include "support.hpp"

namespace cli_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
namespace fs = std::filesystem;

namespace {

/// A two-part assembly (a plate and a block on it) whose second mesh and JSON a test may spoil.
fs::path two_parts(const std::string& name) {
  const auto dir = test::scratch("cli_" + name);
  write_assembly(dir, name, Units::mm,
                 {{"plate", make_box({0, 0, 0}, {40, 40, 5})}, {"block", make_box({10, 10, 5}, {30, 30, 15})}});
  return dir;
}

void spoil_json(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string text = test::read_text(dir / "assembly.json");
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  test::write_text(dir / "assembly.json", text);
}

/// Runs `info` and checks the exit code and that stderr's last line holds every expected fragment.
void expect_error(const std::string& args, int code, std::initializer_list<std::string> words) {
  const auto r = test::run_cli(args);
  CAPTURE(args);
  CAPTURE(r.err);
  CHECK(r.exit_code == code);
  for (const auto& w : words) CHECK(r.err.find(w) != std::string::npos);
  // one line, no crash trace
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') >= 1);
  CHECK(r.err.find("terminate called") == std::string::npos);
}

std::string mesh_of(const fs::path& dir, const std::string& part) {
  return (dir / "meshes" / (part + ".stl")).string();
}

}  // namespace

TEST_CASE("info prints the parts and validation; --json is machine-readable") {
  const auto dir = two_parts("info");
  auto r = test::run_cli("info " + dir.string());
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("parts      2") != std::string::npos);
  CHECK(r.out.find("block") != std::string::npos);
  CHECK(r.out.find("validation ok") != std::string::npos);
  r = test::run_cli("info --json " + (dir / "assembly.json").string());
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["format"] == "blockplan-info/2");
  CHECK(j["parts"].size() == 2);
  CHECK(j["parts"][1]["volume"].get<double>() == doctest::Approx(4000));
  CHECK(j["parts"][0]["area"].get<double>() == doctest::Approx(2 * (1600 + 200 + 200)));
}

TEST_CASE("voxelize writes the octrees and reports voxel-volume error per part") {
  const auto dir = two_parts("voxelize");
  const auto out = dir / "octrees";
  const auto r = test::run_cli("voxelize " + dir.string() + " --resolution 1 --out " + out.string());
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(out / "plate.bt"));
  CHECK(fs::exists(out / "block.bt"));
  CHECK(fs::exists(out / "scene.ot"));
  CHECK(r.out.find("8000") != std::string::npos);  // the plate's 40·40·5 voxels
  CHECK(r.out.find("+0.00%") != std::string::npos);
  // the bounds centre (20, 20, 7.5) is a voxel boundary or centre already at 1 mm; at 1.2 mm the grid
  // moves to make it one, and says so, since the .bt files hold coordinates relative to it
  CHECK(r.out.find("origin     (0, 0, 0) mm") != std::string::npos);
  const auto moved = test::run_cli("voxelize " + dir.string() + " --resolution 1.2 --out " + out.string());
  CHECK(moved.exit_code == 0);
  CHECK(moved.out.find("origin     (0.2, 0.2, -0.3) mm") != std::string::npos);
}

TEST_CASE("parts too slender for the edge: plan names them, plan.json lists them, voxelize marks them") {
  // at 4 mm the motor driver's pegs (8 mm across) and posts (12 mm) are under 3 x 3 voxels
  const std::string motor = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  const auto dir = test::scratch("cli_slender");
  auto r = test::run_cli("plan " + motor + " -r 4 --out " + (dir / "plan.json").string(), "slender_plan");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("voxel engine at 4 mm (4 parts too slender for it, traced on their meshes)") != std::string::npos);
  const auto j = nlohmann::json::parse(test::read_text(dir / "plan.json"));
  CHECK(j.at("slender") == nlohmann::json({"peg_front", "peg_back", "post_front", "post_back"}));
  r = test::run_cli("plan " + motor + " -r 4 --slender-cells 0 --out " + (dir / "voxels.json").string(), "slender_off");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("too slender") == std::string::npos);
  CHECK_FALSE(nlohmann::json::parse(test::read_text(dir / "voxels.json")).contains("slender"));
  r = test::run_cli("voxelize " + motor + " -r 4 --out " + (dir / "octrees").string(), "slender_voxelize");
  REQUIRE(r.exit_code == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') > 8);
  CHECK(r.out.find("slender    4 parts under 3 x 3 voxels across") != std::string::npos);
  std::size_t marked = 0;
  for (std::size_t at = r.out.find("%  slender"); at != std::string::npos; at = r.out.find("%  slender", at + 1))
    ++marked;
  CHECK(marked == 4);
  CHECK(test::run_cli("plan " + motor + " --slender-cells -1", "slender_bad").exit_code == 2);
}

TEST_CASE("every command's --help ends with examples of it") {
  for (const std::string command :
       {"info", "voxelize", "generate", "contacts", "dig", "removable", "plan", "verify", "simulate", "compare",
        "study", "render", "render-cone", "export", "view", "init"}) {
    CAPTURE(command);
    const auto r = test::run_cli(command + " --help", "help");
    CHECK(r.exit_code == 0);
    const std::size_t at = r.out.rfind("\nExamples:\n");
    REQUIRE(at != std::string::npos);
    CHECK(r.out.find("\n  blockplan " + command + " ", at) != std::string::npos);
  }
}

TEST_CASE("usage errors exit 2") {
  expect_error("", 2, {});
  expect_error("info", 2, {"ASSEMBLY"});
  expect_error("frobnicate x", 2, {});
  expect_error("voxelize x --resolution -1 --out y", 2, {"resolution"});
  expect_error("voxelize x --memory-budget 12Q --out y", 2, {"12Q"});
  // a number option that is not one says so in a line of its own, prefixed like every error
  const std::string dir = two_parts("bad_resolution").string();
  for (const std::string bad : {"-1", "0", "abc", "nan"}) {
    const auto r = test::run_cli("plan " + dir + " -r " + bad, "bad_resolution");
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(
              "blockplan: usage error: --resolution: must be a positive length in model units (got '" + bad + "')",
              0) == 0);
    CHECK(r.err.size() < 200);  // not the largest double in 309 digits
  }
  const auto unknown = test::run_cli("plan " + dir + " --bogus", "bad_option");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.rfind("blockplan: usage error: ", 0) == 0);
  CHECK(unknown.err.find("--bogus") != std::string::npos);
}

TEST_CASE("plan writes <assembly name>.plan.json where it runs unless told otherwise, and says where") {
  const fs::path dir = two_parts("default_out"), here = test::scratch("cli_default_out_cwd");
  fs::remove_all(here);
  fs::create_directories(here);
  const auto r = test::run_cli("plan " + dir.string(), "default_out", here);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const fs::path written = here / "default_out.plan.json";  // the assembly's name
  REQUIRE(fs::exists(written));
  CHECK(nlohmann::json::parse(test::read_text(written))["assembly"] == "default_out");
  CHECK(r.out.find("written    default_out.plan.json") != std::string::npos);
  CHECK(test::run_cli("verify " + dir.string() + " " + written.string(), "default_out_verify").exit_code == 0);
  // -o - : the plan on stdout, nothing else there
  const auto piped = test::run_cli("plan " + dir.string() + " -o -", "default_out_stdout", here);
  REQUIRE(piped.exit_code == 0);
  CHECK(nlohmann::json::parse(piped.out)["assembly"] == "default_out");
}

/// How many times `needle` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

TEST_CASE("plan's report: the summary first, names without the prefix they share, the base named once") {
  const std::string pump = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/real-cad/pump";
  const fs::path out = test::scratch("cli_report") / "pump.plan.json";
  // the paper's objective: its chain onto the back lid is what the report has to name compactly
  const auto r = test::run_cli("plan " + pump + " --objective paper -o " + out.string(), "report");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  std::istringstream lines(r.out);
  std::string first;
  std::getline(lines, first);
  // parts, removals, and the line's makespans on 1/2/3 robots in steps
  CHECK(first.rfind("pump: 15 parts, 14 removals; makespan ", 0) == 0);
  CHECK(first.find(" steps on 1 robot, ") != std::string::npos);
  // the export's "PumpAssembly - " said once, above the tree
  CHECK(occurrences(r.out, "PumpAssembly - ") == 1);
  CHECK(r.out.find("names      below without the \"PumpAssembly - \" they all begin with") != std::string::npos);
  // every join names the base it is built on, not the growing list of parts on it
  CHECK(occurrences(r.out, ". join ") == 14);
  CHECK(occurrences(r.out, " onto {BackLid2-1}") == 14);
  CHECK(r.out.find("and the 13 parts on it") != std::string::npos);
  CHECK(r.out.find("more}") == std::string::npos);
  // diagnostics only when asked for
  CHECK(r.out.find("\ntime ") == std::string::npos);
  CHECK(r.out.find("\nsweeps ") == std::string::npos);
  // the Y-up hint in full, the 17 other warnings counted in one line
  CHECK(occurrences(r.err, "blockplan: warning: ") == 1);
  CHECK(r.err.find("a Y-up export?") != std::string::npos);
  CHECK(r.err.find("blockplan: 17 warnings while loading (overlap 16, units 1): --verbose prints them, `blockplan "
                   "info ASSEMBLY` lists them\n") != std::string::npos);
  // plan.json: onto names the base a set joins, onto_parts counts what is on it by then
  const auto plan = nlohmann::json::parse(test::read_text(out));
  CHECK(plan["sequence"][0]["onto"] == nlohmann::json({"PumpAssembly - BackLid2-1"}));
  CHECK(plan["sequence"][0]["onto_parts"] == 1);
  CHECK(plan["sequence"][13]["onto"] == nlohmann::json({"PumpAssembly - BackLid2-1"}));
  CHECK(plan["sequence"][13]["onto_parts"] == 14);

  const auto verbose = test::run_cli("plan " + pump + " -o " + out.string() + " --verbose", "report_verbose");
  REQUIRE(verbose.exit_code == 0);
  CHECK(verbose.out.find("\ntime ") != std::string::npos);
  CHECK(occurrences(verbose.err, "blockplan: warning: ") == 11);  // ten shown, then how many more
  CHECK(verbose.err.find("slight overlap") != std::string::npos);
}

TEST_CASE("a resolution a message suggests passes every check") {
  // too fine for OctoMap's keys, and the key range's own bound too fine for the memory budget
  const std::string pump = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/real-cad/pump";
  for (const std::string asked : {"1e-4", "0.3"}) {
    CAPTURE(asked);
    const auto refused = test::run_cli("plan " + pump + " -r " + asked + " --memory-budget 16M -o -", "suggest");
    CAPTURE(refused.err);
    REQUIRE(refused.exit_code == 5);
    const std::size_t at = refused.err.find("use --resolution ");
    REQUIRE(at != std::string::npos);
    const std::string suggested = refused.err.substr(at + 17, refused.err.find(' ', at + 17) - at - 17);
    const auto planned = test::run_cli("plan " + pump + " -r " + suggested + " --memory-budget 16M -o -", "suggested");
    CAPTURE(planned.err);
    CHECK(planned.exit_code == 0);
  }
}

TEST_CASE("names are data: a Latin-1 file name and an apostrophe survive plan, plan.json, verify and render") {
  // a part file named in Latin-1 by an old CAD system, and a name with an apostrophe
  const fs::path dir = test::scratch("cli_names");
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_mesh(dir / std::string("Bague \xe9tanch\xe9it\xe9.stl"), make_box({0, 0, 0}, {40, 40, 5}));
  write_mesh(dir / "Ring o'clock.stl", make_box({10, 10, 5}, {30, 30, 15}));
  const fs::path plan = dir.parent_path() / "cli_names.plan.json";
  fs::remove(plan);
  const auto r = test::run_cli("plan '" + dir.string() + "' -o " + plan.string() + " --verbose", "names_plan");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("file name is not UTF-8: read as Latin-1") != std::string::npos);
  const std::string json = test::read_text(plan);
  CHECK(json.find("Bague \xc3\xa9tanch\xc3\xa9it\xc3\xa9") != std::string::npos);  // "Bague étanchéité", UTF-8
  CHECK(json.find("Ring o'clock") != std::string::npos);
  const auto v = test::run_cli("verify '" + dir.string() + "' " + plan.string(), "names_verify");
  CAPTURE(v.err);
  CHECK(v.exit_code == 0);
  const fs::path pictures = dir.parent_path() / "cli_names_pictures";
  fs::remove_all(pictures);
  const auto picture =
      test::run_cli("render '" + dir.string() + "' " + plan.string() + " -o " + pictures.string(), "names_render");
  CAPTURE(picture.err);
  CHECK(picture.exit_code == 0);
  CHECK(fs::exists(pictures / "dig.png"));
}

/// A file name of random pieces: quotes, shell and format characters, a newline, Latin-1 bytes and
/// UTF-8 sequences (a name that mixes the two is not UTF-8, and is read as Latin-1 whole).
std::string random_file_name(std::mt19937& random, std::size_t index) {
  static const char* const pieces[] = {"a",
                                       "Z",
                                       "7",
                                       " ",
                                       "'",
                                       "\"",
                                       "%",
                                       "%d",
                                       "%s",
                                       "$",
                                       "$HOME",
                                       "`",
                                       "\\",
                                       ";",
                                       "&",
                                       "\n",
                                       "\t",
                                       "#",
                                       "!",
                                       "~",
                                       "{",
                                       "}",
                                       "(",
                                       ")",
                                       "[",
                                       "]",
                                       "*",
                                       "?",
                                       ",",
                                       "<",
                                       ">",
                                       "|",
                                       "\xe9",
                                       "\xfc",
                                       "\xb0",
                                       "\xc3\xa9",
                                       "\xe2\x86\x92",
                                       "\xe6\x97\xa5",
                                       "-",
                                       ".",
                                       "@",
                                       "^",
                                       "="};
  std::uniform_int_distribution<std::size_t> piece(0, std::size(pieces) - 1), length(1, 8);
  // distinct, and not hidden (no leading dot); the first holds every kind of trouble for certain
  std::string name = "p" + std::to_string(index) + (index == 0 ? " %d'\"$x\n\xe9 " : " ");
  for (std::size_t k = length(random); k > 0; --k) name += pieces[piece(random)];
  return name;
}

/// Fields of each line of RFC 4180 CSV text (quoted fields may hold commas, quotes and line breaks).
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted && c == '"' && k + 1 < text.size() && text[k + 1] == '"') rows.back().back() += '"', ++k;
    else if (c == '"') quoted = !quoted;
    else if (!quoted && c == ',') rows.back().emplace_back();
    else if (!quoted && c == '\n') rows.emplace_back(1);
    else rows.back().back() += c;
  }
  if (rows.back().size() == 1 && rows.back().front().empty()) rows.pop_back();
  return rows;
}

TEST_CASE("names are data: random file names survive plan, plan.json, verify, DOT, render, view, export and CSV") {
  std::mt19937 random(20261224);
  for (int round = 0; round < 3; ++round) {
    const fs::path dir = test::scratch("cli_random_names_" + std::to_string(round)), in = dir / "meshes";
    fs::remove_all(dir);
    fs::create_directories(in);
    std::vector<std::string> expected;  // the parts' names, as UTF-8
    std::string listed;                 // the same, for the test's log
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string name = random_file_name(random, k);
      const double z = 5.0 * static_cast<double>(k);
      write_mesh(in / (name + ".stl"), make_box({10.0 * k, 10.0 * k, z}, {40.0 - 5 * k, 40.0 - 5 * k, z + 5}));
      expected.push_back(utf8_name(name));
      listed += "[" + expected.back() + "] ";
    }
    const std::string d = "'" + in.string() + "'", plan = (dir / "plan.json").string();
    const auto planned =
        test::run_cli("plan " + d + " -o " + plan + " --dot " + (dir / "tree.dot").string(), "random_names_plan");
    CAPTURE(round);
    CAPTURE(listed);
    CAPTURE(planned.err);
    REQUIRE(planned.exit_code == 0);
    // plan.json is valid UTF-8 JSON that names every part as loaded
    const auto j = nlohmann::json::parse(test::read_text(plan));
    std::vector<std::string> parts = j["parts"].get<std::vector<std::string>>(), sorted = expected;
    std::sort(parts.begin(), parts.end()), std::sort(sorted.begin(), sorted.end());
    CHECK(parts == sorted);
    CHECK(j["steps"].size() == 2);
    CHECK(test::run_cli("verify " + d + " " + plan, "random_names_verify").exit_code == 0);
    CHECK(std::system(("dot -Tsvg -o /dev/null '" + (dir / "tree.dot").string() + "'").c_str()) == 0);
    const auto pictures = test::run_cli(
        "render " + d + " " + plan + " -o " + (dir / "pictures").string() + " --size 320x240", "random_names_render");
    CAPTURE(pictures.err);
    CHECK(pictures.exit_code == 0);
    CHECK(fs::exists(dir / "pictures" / "dig.png"));
    CHECK(test::run_cli("view " + d + " " + plan + " -o " + (dir / "plan.html").string(), "random_names_view")
              .exit_code == 0);
    CHECK(test::run_cli("export " + d + " " + plan + " -o " + (dir / "plan.glb").string(), "random_names_export")
              .exit_code == 0);
    // the accuracy study's CSV: every row as many fields as the header, whatever the names hold
    const auto study =
        test::run_cli("study " + d + " --resolutions 1x --csv " + (dir / "study.csv").string(), "random_names_study");
    CAPTURE(study.err);
    REQUIRE(study.exit_code == 0);
    const auto rows = csv_rows(test::read_text(dir / "study.csv"));
    REQUIRE(rows.size() >= 2);
    for (const auto& row : rows) CHECK(row.size() == rows.front().size());
  }
}

TEST_CASE("bad files exit 3 naming the file, the part and the problem") {
  const auto missing = two_parts("missing");
  fs::remove(mesh_of(missing, "block"));
  expect_error("info " + missing.string(), 3, {mesh_of(missing, "block"), "part 'block'", "mesh file not found"});

  const auto unreadable = two_parts("unreadable");
  fs::remove(mesh_of(unreadable, "block"));
  fs::create_directory(mesh_of(unreadable, "block"));
  expect_error("info " + unreadable.string(), 3, {"part 'block'", "not a regular file"});

  const auto format = two_parts("format");
  spoil_json(format, "block.stl", "block.step");
  test::write_text(format / "meshes" / "block.step", "ISO-10303-21;");
  expect_error("info " + format.string(), 3, {"part 'block'", "unsupported mesh format '.step'"});

  const auto truncated = two_parts("truncated");
  fs::resize_file(mesh_of(truncated, "block"), 84 + 50 * 7 + 20);
  expect_error("info " + truncated.string(), 3, {"part 'block'", "truncated binary STL", "12 triangles"});

  const auto empty = two_parts("empty");
  test::write_text(mesh_of(empty, "block"), "solid empty\nendsolid empty\n");
  expect_error("info " + empty.string(), 3, {"part 'block'", "mesh"});

  const auto garbage = two_parts("garbage");
  spoil_json(garbage, "block.stl", "block.ply");
  test::write_text(garbage / "meshes" / "block.ply", "ply\nthis is not a ply file\n");
  expect_error("info " + garbage.string(), 3, {"part 'block'", "malformed PLY", "line 2"});
}

TEST_CASE("bad geometry exits 3; repairable geometry warns and loads") {
  const auto open = two_parts("open");
  TriMesh box = make_box({10, 10, 5}, {30, 30, 15});
  box.triangles.conservativeResize(10, 3);
  write_mesh(mesh_of(open, "block"), box);
  expect_error("info " + open.string(), 3, {"part 'block'", "open (non-watertight) mesh"});

  const auto nan = two_parts("nan");
  test::write_text(mesh_of(nan, "block"),
                   "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 1 0\nvertex 0 1 0\n"
                   "endloop\nendfacet\nendsolid x\n");
  expect_error("info " + nan.string(), 3, {"part 'block'"});

  const auto huge = two_parts("huge");
  write_mesh(mesh_of(huge, "block"), make_box({5e7, 0, 0}, {5e7 + 1000, 10, 10}));
  expect_error("info " + huge.string(), 3, {"part 'block'", "beyond", "wrong units"});

  const auto inverted = two_parts("inverted");
  TriMesh flipped = make_box({10, 10, 5}, {30, 30, 15});
  for (Eigen::Index t = 0; t < flipped.triangle_count(); ++t)
    std::swap(flipped.triangles(t, 1), flipped.triangles(t, 2));
  write_mesh(mesh_of(inverted, "block"), flipped);
  auto r = test::run_cli("info " + inverted.string());
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("part 'block': inverted orientation (normals pointing inward) repaired") != std::string::npos);

  // VTK's STL reader drops repeated-corner triangles itself; PLY keeps them for us to drop
  const auto degenerate = two_parts("degenerate");
  spoil_json(degenerate, "block.stl", "block.ply");
  TriMesh sliver = make_box({10, 10, 5}, {30, 30, 15});
  sliver.triangles.conservativeResize(13, 3);
  sliver.triangles.row(12) << 0, 1, 0;
  write_mesh(degenerate / "meshes" / "block.ply", sliver);
  r = test::run_cli("info " + degenerate.string());
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("part 'block': dropped 1 degenerate triangles") != std::string::npos);
}

TEST_CASE("bad assembly.json exits 3 naming what is wrong") {
  const auto malformed = two_parts("malformed");
  spoil_json(malformed, "\"parts\"", "parts");
  expect_error("info " + malformed.string(), 3, {"assembly.json", "malformed JSON", "line"});

  const auto types = two_parts("types");
  spoil_json(types, "\"translation\": [\n          0,", "\"translation\": [\n          \"zero\",");
  expect_error("info " + types.string(), 3,
               {"part 'plate'", "parts[0].pose.translation[0]: expected a number, got string"});

  const auto units = two_parts("units");
  spoil_json(units, "\"mm\"", "\"furlongs\"");
  expect_error("info " + units.string(), 3, {"unknown units 'furlongs'"});

  const auto key = two_parts("key");
  spoil_json(key, "rotation_xyzw", "rotation");
  expect_error("info " + key.string(), 3, {"part 'plate'", "unknown key 'rotation'"});

  const auto duplicate = two_parts("duplicate");
  spoil_json(duplicate, "\"name\": \"block\"", "\"name\": \"plate\"");
  expect_error("info " + duplicate.string(), 3, {"part 'plate'", "duplicate part name (parts 0 and 1)"});

  const auto twice = two_parts("twice");
  spoil_json(twice, "\"units\"", "\"gravity\": [0, 0, 1], \"units\"");  // write_assembly writes gravity too
  expect_error("info " + twice.string(), 3, {"assembly.json", "the key \"gravity\" appears twice in one object"});

  const auto quaternion = two_parts("quaternion");
  spoil_json(quaternion, "1\n        ]", "2\n        ]");
  expect_error("info " + quaternion.string(), 3, {"part 'plate'", "not a unit quaternion (norm 2)"});

  const auto overlap = two_parts("overlap");
  write_mesh(mesh_of(overlap, "block"), make_box({10, 10, 3}, {30, 30, 15}));
  expect_error("info " + overlap.string(), 3, {"part 'plate'", "'plate' and 'block' share 800 mm^3"});

  expect_error("info /nonexistent/assembly.json", 3, {"no such file or directory"});
}

TEST_CASE("voxelisation limits exit 5 and say what would fit; a vanishing part exits 3") {
  const auto dir = two_parts("limits");
  const std::string out = " --out " + (dir / "octrees").string();
  expect_error("voxelize " + dir.string() + " --resolution 0.0001" + out, 5, {"16-bit keys", "use --resolution"});
  expect_error("voxelize " + dir.string() + " --resolution 0.01 --memory-budget 1M" + out, 5,
               {"memory budget of 1 MiB", "use --resolution"});
  expect_error("voxelize " + dir.string() + " --resolution 12" + out, 3, {"part 'plate'", "vanishes"});
}

TEST_CASE("contacts prints the liaison graph and each part's freedom; --json and --dot") {
  const std::string notch = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/cube_notch";
  auto r = test::run_cli("contacts " + notch);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("cone (3 DOF) of 1.571 sr") != std::string::npos);
  const auto dot = fs::path(BLOCKPLAN_TEST_TMP) / "cli" / "liaisons.dot";
  r = test::run_cli("contacts --json --dot " + dot.string() + " " + std::string(BLOCKPLAN_SOURCE_ROOT) +
                    "/data/motor_driver");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["format"] == "blockplan-contacts/1");
  CHECK(j["contacts"].size() == 9);
  CHECK(j["base"] == "bottom_cover");
  for (const auto& p : j["parts"])
    if (p["name"] == "post_front") {
      CHECK(p["freedom"]["type"] == "locked");
      CHECK(p["freedom_base_only"]["type"] == "ray");
    }
  const std::string graph = test::read_text(dot);
  CHECK(graph.find("graph \"motor_driver\"") == 0);
  CHECK(std::count(graph.begin(), graph.end(), '-') >= 2 * 9);
}

TEST_CASE("removable answers with exit 0 or 1, says why, and reads gravity from assembly.json") {
  const std::string fixtures = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/";
  auto r = test::run_cli("removable " + fixtures + "peg_blind_hole --parts peg");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("{peg} leaves along (0, 0, 1), 15 mm to clear the rest") != std::string::npos);
  r = test::run_cli("removable " + fixtures + "peg_blind_hole --parts peg --dir 1,0,0 --engine exact");
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("locked by its contact with 'block'") != std::string::npos);
  r = test::run_cli("removable " + fixtures + "table --parts leg1 --json");
  CHECK(r.exit_code == 1);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["verdict"] == "unstable");
  CHECK(j["falling"].size() == 3);
  r = test::run_cli("removable " + fixtures + "lip_over_block --parts block --dir 0,0,1 --engine exact --json");
  CHECK(r.exit_code == 1);
  j = nlohmann::json::parse(r.out);
  CHECK(j["verdict"] == "blocked");
  CHECK(j["blocking_part"] == "lip");

  // the same peg, flush and upside down: out only after turning it over
  const auto dir = test::scratch("cli_flush_peg");
  write_assembly(dir, "flush_peg", Units::mm,
                 {{"block", make_prism(rectangle({0, 0}, {40, 40}), {{circle_polygon({20, 20}, 5, 32), 5, 20}}, 0, 20)},
                  {"peg", make_cylinder({20, 20, 5}, 5, 15, 32)}});
  auto doc = nlohmann::json::parse(test::read_text(dir / "assembly.json"));
  doc["gravity"] = {0, 0, 1};
  test::write_text(dir / "assembly.json", doc.dump(2));
  r = test::run_cli("removable " + dir.string() + " --parts peg --json");
  CHECK(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["reoriented"] == true);
  CHECK(j["gravity"][2].get<double>() == doctest::Approx(-1));
  r = test::run_cli("removable " + dir.string() + " --parts peg --no-reorient");
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("into the floor") != std::string::npos);

  expect_error("removable " + fixtures + "table --parts nosuch", 2, {"no part called 'nosuch'"});
  expect_error("removable " + fixtures + "table --parts leg1 --dir 0,0,0", 2, {"--dir must be a non-zero vector"});
  expect_error("removable " + fixtures + "table --parts leg1,leg1", 2, {"named twice"});
}

TEST_CASE("a directory of meshes takes --units and --gravity; init writes the manifest it implies") {
  const auto dir = test::scratch("cli_directory");
  // a Y-up export in centimetres: a 4 cm plate with a 2 cm block on it, stacked along y
  write_mesh(dir / "a_plate.stl", make_box({0, 0, 0}, {4, 0.5, 4}));
  write_mesh(dir / "b_block.stl", make_box({1, 0.5, 1}, {3, 1.5, 3}));
  auto r = test::run_cli("info " + dir.string() + " --units cm --gravity 0,-2,0 --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["units"] == "cm");
  CHECK(j["gravity"] == nlohmann::json({0.0, -1.0, 0.0}));
  CHECK(r.err.find("lengths read as mm") == std::string::npos);
  // without --units the directory is mm, with a warning saying how to change it
  r = test::run_cli("info " + dir.string());
  CHECK(r.err.find("directory of meshes: lengths read as mm (--units cm or --units m if they are not)") !=
        std::string::npos);
  // removable reads the gravity: the block leaves along +y, away from the floor the plate stands on
  r = test::run_cli("removable " + dir.string() + " --parts b_block --gravity 0,-1,0 --engine exact");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("(0, 1, 0)") != std::string::npos);

  r = test::run_cli("init " + dir.string() + " --units cm --gravity 0,-1,0");
  CHECK(r.exit_code == 0);
  const auto manifest = nlohmann::json::parse(test::read_text(dir / "assembly.json"));
  CHECK(manifest["units"] == "cm");
  CHECK(manifest["gravity"] == nlohmann::json({0.0, -1.0, 0.0}));
  REQUIRE(manifest["parts"].size() == 2);
  CHECK(manifest["parts"][0]["name"] == "a_plate");
  CHECK(manifest["parts"][1]["mesh"] == "b_block.stl");
  // the manifest now speaks for the directory; init refuses to overwrite it unless --force
  r = test::run_cli("info " + dir.string() + " --json");
  CHECK(nlohmann::json::parse(r.out)["units"] == "cm");
  r = test::run_cli("init " + dir.string());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("exists already (--force replaces it)") != std::string::npos);
  CHECK(test::run_cli("init " + dir.string() + " --force --units cm --gravity 0,-1,0").exit_code == 0);
  // an override of the manifest's gravity is said
  r = test::run_cli("info " + dir.string() + " --gravity 0,0,-1");
  CHECK(r.err.find("overrides the file's (0, -1, 0)") != std::string::npos);
  CHECK(test::run_cli("info " + dir.string() + " --gravity 0,0").exit_code == 2);
  CHECK(test::run_cli("info " + dir.string() + " --gravity 0,0,0").exit_code == 2);
}

TEST_CASE("info lists every fault of every part before it exits 3, as text and as JSON records") {
  const auto dir = two_parts("all_faults");
  TriMesh open = make_box({10, 10, 5}, {30, 30, 15});
  open.triangles.conservativeResize(10, 3);
  write_mesh(mesh_of(dir, "block"), open);
  fs::remove(mesh_of(dir, "plate"));
  auto r = test::run_cli("info " + dir.string());
  CHECK(r.exit_code == 3);
  CHECK(r.out.find("part 'plate'\n    refused  unreadable") != std::string::npos);
  CHECK(r.out.find("part 'block'\n    refused  open-mesh") != std::string::npos);
  CHECK(r.out.find("validation failed: 2 faults") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
  r = test::run_cli("info " + dir.string() + " --json");
  CHECK(r.exit_code == 3);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["valid"] == false);
  REQUIRE(j["faults"].size() == 2);
  CHECK(j["faults"][1]["kind"] == "open-mesh");
  CHECK(j["faults"][1]["part"] == "block");
  // every other command refuses the same way, with the same lines
  r = test::run_cli("plan " + dir.string());
  CHECK(r.exit_code == 3);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
}

TEST_CASE(
    "progress: stage lines rewritten in place on a terminal, none through a pipe, plain lines with --progress always") {
  const std::string fixture = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/cube_notch";
  // under a pseudo-terminal (script(1) from util-linux), which carries stderr to its stdout
  const auto out = test::scratch("progress") / "tty.txt";
  const std::string command =
      "script -qfec '" + std::string(BLOCKPLAN_EXE) + " plan " + fixture + " > /dev/null' /dev/null > " + out.string();
  REQUIRE(std::system(command.c_str()) == 0);
  const std::string tty = test::read_text(out);
  for (const char* stage : {"blockplan plan: loading", "blockplan plan: contacts", "voxels 2/2 parts",
                            "planning 2/2 parts apart", "blockplan plan: done in "})
    CHECK(tty.find(stage) != std::string::npos);
  CHECK(tty.find("\r\033[K") != std::string::npos);  // one line, rewritten
  // it ends with the final figures
  CHECK(tty.rfind(": 1 removal") != std::string::npos);
  CHECK(tty.rfind(": 1 removal") > tty.rfind("planning 2/2"));
  // through a pipe: no progress, and no warnings for this fixture, so stderr is empty
  const auto piped = test::run_cli("plan " + fixture + " -q");
  CHECK(piped.exit_code == 0);
  CHECK(piped.err.empty());
  // --progress always: plain lines, for logs
  const auto logged = test::run_cli("plan " + fixture + " -q --progress always");
  CHECK(logged.err.find('\r') == std::string::npos);
  std::istringstream lines(logged.err);
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) CHECK(line.rfind("blockplan plan: ", 0) == 0);
  CHECK(count >= 4);
  CHECK(logged.err.find("blockplan plan: done in ") != std::string::npos);
  // study used to print a line per run whatever stderr was; now it is progress like the rest
  const auto study =
      test::run_cli("study " + fixture + " --resolutions 2 --csv " + (out.parent_path() / "s.csv").string());
  CHECK(study.exit_code == 0);
  CHECK(study.err.empty());
  const auto compare = test::run_cli("compare " + fixture + " --engine exact --progress always");
  CHECK(compare.err.find("blockplan compare: planning and verifying 0/5 methods") != std::string::npos);
  CHECK(compare.err.find("blockplan compare: done in ") != std::string::npos);
  const auto verify =
      test::run_cli("verify " + fixture + " " + (out.parent_path() / "none.json").string() + " --progress always");
  CHECK(verify.exit_code == 3);  // no such plan: the error still comes on a line of its own
  CHECK(verify.err.find("\nblockplan: input error") != std::string::npos);
}

TEST_CASE("--quiet: every command prints nothing but errors, and still writes the files it was asked for") {
  // a directory of meshes without --units warns that it assumes mm: the warning --quiet must hide
  const fs::path root = test::scratch("quiet"), dir = root / "meshes", out = root / "out";
  fs::create_directories(dir);
  write_mesh(dir / "a_plate.stl", make_box({0, 0, 0}, {40, 40, 5}));
  write_mesh(dir / "b_block.stl", make_box({10, 10, 5}, {30, 30, 15}));
  fs::create_directories(out);
  const std::string d = dir.string(), o = out.string();
  const auto loud = test::run_cli("info " + d);
  REQUIRE(loud.exit_code == 0);
  REQUIRE(loud.err.find("lengths read as mm") != std::string::npos);
  REQUIRE(!loud.out.empty());
  struct Run {
    std::string args;
    std::string writes;  // a file the command must still write ("" if none)
  };
  const Run runs[] = {
      {"info " + d, ""},
      {"voxelize " + d + " -o " + o + "/vox", o + "/vox/scene.ot"},
      {"contacts " + d + " --dot " + o + "/contacts.dot", o + "/contacts.dot"},
      {"dig " + d + " --engine exact --csv " + o + "/dig.csv", o + "/dig.csv"},
      {"removable " + d + " --parts b_block --engine exact", ""},
      {"plan " + d + " --engine exact --out " + o + "/plan.json", o + "/plan.json"},
      {"verify " + d + " " + o + "/plan.json", ""},
      {"simulate " + o + "/plan.json", ""},
      {"compare " + d + " --engine exact --csv " + o + "/compare.csv", o + "/compare.csv"},
      {"study " + d + " --resolutions 4", ""},
      {"generate module-grid -n 10 -o " + o + "/grid", o + "/grid/assembly.json"},
      {"init " + d + " --force", d + "/assembly.json"},
  };
  for (const Run& run : runs) {
    for (const char* flag : {" -q", " --quiet"}) {
      const auto r = test::run_cli(run.args + flag, "quiet");
      CAPTURE(run.args);
      CHECK(r.exit_code == 0);
      CHECK(r.out.empty());
      CHECK(r.err.empty());
      if (!run.writes.empty()) CHECK(fs::exists(run.writes));
    }
    if (run.args.rfind("init", 0) == 0) fs::remove(dir / "assembly.json");
  }
  // errors still speak, one line, with their exit code
  const auto missing = test::run_cli("plan " + o + "/nothing -q");
  CHECK(missing.exit_code == 3);
  CHECK(std::count(missing.err.begin(), missing.err.end(), '\n') == 1);
  CHECK(missing.out.empty());
  // `removable` still answers by its exit code
  CHECK(test::run_cli("removable " + d + " --parts a_plate --dir 0,0,1 --engine exact -q").exit_code == 1);
  // a CSV sent to stdout on purpose still comes
  const auto csv = test::run_cli("study " + d + " --resolutions 4 --csv - -q");
  CHECK(csv.out.rfind("resolution,outcome,voxels,", 0) == 0);
  // --progress outranks --quiet
  const auto logged = test::run_cli("plan " + d + " -q --progress always --out " + o + "/logged.json");
  CHECK(logged.out.empty());
  CHECK(logged.err.find("blockplan plan: done in ") != std::string::npos);
  CHECK(logged.err.find("lengths read as mm") == std::string::npos);
}

TEST_CASE("progress of dig, contacts, removable, voxelize and generate: counted stages, ending with the figures") {
  const std::string fixture = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/cube_notch";
  const fs::path out = test::scratch("progress_more");
  struct Run {
    std::string args, command;
    std::vector<std::string> stages;
  };
  const std::vector<Run> runs = {
      {"dig " + fixture, "dig", {"loading", "contacts 1/1 pairs", "voxels 2/2 parts", "DIG 2/2 rows", "done in "}},
      {"dig " + fixture + " --engine exact", "dig", {"exact engine", "DIG 2/2 rows", "non-zero entries"}},
      {"contacts " + fixture,
       "contacts",
       {"loading", "contacts 1/1 pairs", "freedom 2/2 parts", "done in ", ": 1 contacts"}},
      {"removable " + fixture + " --parts cube", "removable", {"voxels 2/2 parts", "sweeps", ": removable"}},
      {"voxelize " + fixture + " -o " + (out / "vox").string(), "voxelize", {"voxels 2/2 parts", " voxels"}},
      {"generate tower -n 10 -o " + (out / "tower").string(),
       "generate",
       {"generating", "meshes ", "/10 parts", " parts"}},
  };
  for (const Run& run : runs) {
    CAPTURE(run.args);
    const auto logged = test::run_cli(run.args + " --progress always", "progress_more");
    REQUIRE(logged.exit_code == 0);
    CAPTURE(logged.err);
    for (const std::string& stage : run.stages) CHECK(logged.err.find(stage) != std::string::npos);
    std::istringstream lines(logged.err);
    std::string line, last;
    while (std::getline(lines, line)) {
      CHECK(line.rfind("blockplan " + run.command + ": ", 0) == 0);
      last = line;
    }
    CHECK(last.find(": done in ") != std::string::npos);
    // through a pipe, without --progress: nothing on stderr for this fixture
    CHECK(test::run_cli(run.args, "progress_more").err.empty());
  }
}

TEST_CASE("--rigid: the parts it names are planned as one; verify, export and info join them from the plan") {
  const std::string bumper = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/real-cad/front-bumper";
  const auto dir = test::scratch("cli_rigid");
  const std::string plan = (dir / "plan.json").string();
  // as exported, the bowed bars keep the bumper from coming apart: exit 4 where stuck units are refused
  CHECK(test::run_cli("plan " + bumper + " -q --stuck fail").exit_code == 4);
  const std::string group = " --rigid 'front bumper=*G3 support*,*bumper1-1,*bumper1-2'";
  auto r = test::run_cli("plan " + bumper + group + " --out " + plan);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find(": 2 parts, 1 removal;") != std::string::npos);
  // the plan carries the group: replayed and animated without repeating --rigid
  r = test::run_cli("verify " + bumper + " " + plan);
  CAPTURE(r.out);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("valid: 1 steps") == 0);
  CHECK(test::run_cli("export " + bumper + " " + plan + " --gltf " + (dir / "plan.glb").string() + " -q").exit_code ==
        0);
  // given again (the same group) it counts once; another group of that name refuses the plan
  CHECK(test::run_cli("verify " + bumper + " " + plan + " -q" + group).exit_code == 0);
  r = test::run_cli("verify " + bumper + " " + plan + " --rigid 'front bumper=*G3 support*'");
  CHECK(r.exit_code == 3);
  CHECK(r.err.find(plan + ": rigid group 'front bumper': a group of that name, with other parts, is also given by "
                          "--rigid") != std::string::npos);
  r = test::run_cli("info " + bumper + group);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("rigid      1 group, each planned as one part") != std::string::npos);
  CHECK(r.out.find("front bumper: 4 parts") != std::string::npos);
  // init writes the group into the manifest, its patterns resolved; plan then needs no --rigid
  const auto copy = dir / "meshes";
  fs::create_directories(copy);
  for (const auto& f : fs::directory_iterator(bumper)) fs::copy_file(f.path(), copy / f.path().filename());
  r = test::run_cli("init " + copy.string() + " --rigid 'front bumper=*nope*'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("rigid group 'front bumper': no part matches '*nope*'") != std::string::npos);
  CHECK_FALSE(fs::exists(copy / "assembly.json"));  // refused before anything is written
  REQUIRE(test::run_cli("init " + copy.string() + group + " -q").exit_code == 0);
  const auto manifest = nlohmann::json::parse(test::read_text(copy / "assembly.json"));
  REQUIRE(manifest.contains("rigid"));
  CHECK(manifest["rigid"][0]["name"] == "front bumper");
  CHECK(manifest["rigid"][0]["parts"].size() == 4);
  CHECK(manifest["rigid"][0]["parts"][0] == "TXT-1 - Chassis-1 Pare-chocs avant-1 G3 support avant-1");
  CHECK(test::run_cli("plan " + copy.string() + " -q").exit_code == 0);
}

TEST_CASE("plan names the units nothing separates first, plans them as one part; verify and simulate say so") {
  const std::string fixture = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/sealed_box_on_plate";
  const auto dir = test::scratch("cli_stuck");
  const std::string plan = (dir / "plan.json").string();
  auto r = test::run_cli("plan " + fixture + " --out " + plan, "stuck_plan");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  std::istringstream out(r.out);
  std::string summary, heading, unit, rigid;
  std::getline(out, summary), std::getline(out, heading), std::getline(out, unit), std::getline(out, rigid);
  CHECK(summary ==
        "sealed_box_on_plate: 3 parts, 2 removals; makespan 2 steps on 1 robot, 2 on 2, 2 on 3; 1 unit joined "
        "(below)");
  CHECK(heading == "1 unit could not be taken apart by straight-line motion and is planned as one part:");
  CHECK(unit.rfind("  {box, cube}: 'cube' is blocked along all ", 0) == 0);
  CHECK(unit.size() < 200);
  CHECK(rigid == "    --rigid 'box+cube=box,cube'");
  const auto j = nlohmann::json::parse(test::read_text(plan));
  REQUIRE(j.contains("joined"));
  CHECK(j["joined"][0]["name"] == "box+cube");
  CHECK(j["joined"][0]["parts"] == nlohmann::json::array({"box", "cube"}));
  CHECK(j["joined"][0]["why"] == "interlocked");
  CHECK(j["rigid"][0]["name"] == "box+cube");
  // verify reloads the assembly with the unit joined, replays the plan and says so
  r = test::run_cli("verify " + fixture + " " + plan, "stuck_verify");
  CHECK(r.exit_code == 0);
  CHECK(r.out.rfind("valid: 2 steps", 0) == 0);
  CHECK(r.err.find("blockplan: note: 1 unit the planner joined (nothing separates its parts) is one part here: "
                   "'box+cube' (2 parts)") != std::string::npos);
  r = test::run_cli("simulate " + plan, "stuck_simulate");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("joined     1 unit the planner joined") != std::string::npos);
  CHECK(test::run_cli("export " + fixture + " " + plan + " --gltf " + (dir / "plan.glb").string(), "stuck_export")
            .err.find("'box+cube' (2 parts)") != std::string::npos);
  // the --rigid line, pasted, gives the same plan
  const std::string pasted = (dir / "pasted.json").string();
  REQUIRE(
      test::run_cli("plan " + fixture + " --rigid 'box+cube=box,cube' -q --out " + pasted, "stuck_pasted").exit_code ==
      0);
  auto steps = [](const std::string& file) { return nlohmann::json::parse(test::read_text(file))["steps"].dump(); };
  CHECK(steps(pasted) == steps(plan));
  // refused: exit 4, a line for the core and one for what to do, each under 200 characters
  for (const std::string flags : {" --stuck fail", " --paper-strict"}) {
    CAPTURE(flags);
    r = test::run_cli("plan " + fixture + flags, "stuck_fail");
    CHECK(r.exit_code == 4);
    // the paper's strict stability: the cube does not stand without the box around it
    CHECK(r.err.find(flags == " --stuck fail" ? "{box, cube}: 'cube' is blocked along all"
                                              : "by the paper's rules (--paper-strict), {box, cube}: removing 'box' "
                                                "leaves 'cube' unsupported") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
    std::istringstream lines(r.err);
    for (std::string line; std::getline(lines, line);) CHECK(line.size() < 200);
  }
}

TEST_CASE("a Y-up export is warned of with the gravity to pass; --gravity auto chooses it and says so") {
  // a plate on four legs, exported Y-up: the legs point along −y. Read Z-up it rests on the plate's
  // thin edge and tips over; under (0, −1, 0) it stands on its four legs
  std::vector<PartMesh> parts{{"plate", make_box({0, 40, 0}, {100, 43, 100})}};
  for (auto [x, z] : {std::pair{10.0, 10.0}, {90.0, 10.0}, {10.0, 90.0}, {90.0, 90.0}}) {
    TriMesh leg = make_box({x - 4, 0, z - 4}, {x + 4, 40, z + 4});
    parts.push_back({"leg" + std::to_string(parts.size()), leg});
  }
  const auto dir = test::scratch("cli_y_up");
  write_assembly(dir, "table_y_up", Units::mm, parts);
  auto r = test::run_cli("info " + dir.string(), "y_up_info");
  CHECK(r.exit_code == 0);
  CAPTURE(r.err);
  CHECK(r.err.find("under gravity (0, 0, -1) it does not stand (1 part on the floor); under (0, -1, 0) it stands on "
                   "4 parts, ") != std::string::npos);
  CHECK(r.err.find("of its footprint: a Y-up export? pass --gravity 0,-1,0 (or --gravity auto)") != std::string::npos);
  r = test::run_cli("plan " + dir.string() + " --gravity auto", "y_up_auto");
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("a Y-up export?") == std::string::npos);
  CHECK(r.out.find("gravity    (0, -1, 0), chosen by --gravity auto: it stands on 4 parts, ") != std::string::npos);
  // a gravity the user gives is taken as given, even the poor one
  CHECK(test::run_cli("info " + dir.string() + " --gravity 0,0,-1", "y_up_explicit").err.find("Y-up") ==
        std::string::npos);
  // given the right gravity, or standing upright, nothing is said
  CHECK(test::run_cli("info " + dir.string() + " --gravity 0,-1,0", "y_up_given").err.find("Y-up") ==
        std::string::npos);
  const std::string md = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  CHECK(test::run_cli("info " + md, "upright").err.find("--gravity") == std::string::npos);
}

TEST_CASE("compare joins what nothing separates, as plan does, and every method plans the rest") {
  const std::string bumper = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/real-cad/front-bumper";
  const auto r = test::run_cli("compare " + bumper + " --robots 2", "compare_stuck");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("assembly   front-bumper, 2 parts; every plan verified") != std::string::npos);
  CHECK(r.out.find("joined     'TXT-1 - Chassis-1 Pare-chocs avant-1' (4 parts): nothing separates them") !=
        std::string::npos);
  for (const char* method : {"\n  blocking-reduction  ", "\n  morato  ", "\n  belhadj  ", "\n  makespan  "}) {
    CAPTURE(method);
    const auto at = r.out.find(method);
    REQUIRE(at != std::string::npos);
    CHECK(r.out.substr(at, r.out.find('\n', at + 1) - at).find("no plan") == std::string::npos);
  }
}

}  // namespace cli_tests
