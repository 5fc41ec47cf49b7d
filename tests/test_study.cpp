// Accuracy-vs-resolution studies: the columns, their values on the tight-clearance fixture,
// sharding and merging (by hand and through GNU parallel), the plot.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>

#include "blockplan/cases.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/study.hpp"
#include "blockplan/voxel.hpp"
#include "support.hpp"

namespace study_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
namespace fs = std::filesystem;

namespace {

/// The CSV's cells, a field in double quotes taken whole (an outcome naming parts holds commas).
std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
      else if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.emplace_back();
      else cells.back() += c;
    }
    rows.push_back(cells);
  }
  return rows;
}

/// The column named `name` of a CSV's rows (header first).
std::vector<std::string> column(const std::vector<std::vector<std::string>>& rows, const std::string& name) {
  const auto at = std::find(rows.front().begin(), rows.front().end(), name);
  REQUIRE(at != rows.front().end());
  std::vector<std::string> out;
  for (std::size_t r = 1; r < rows.size(); ++r)
    out.push_back(rows[r][static_cast<std::size_t>(at - rows.front().begin())]);
  return out;
}

/// The CSV without its timing columns (*_s), which differ from run to run.
std::string without_timings(const std::string& text) {
  const auto rows = csv_cells(text);
  std::vector<std::size_t> keep;
  for (std::size_t c = 0; c < rows.front().size(); ++c)
    if (rows.front()[c].size() < 2 || rows.front()[c].substr(rows.front()[c].size() - 2) != "_s") keep.push_back(c);
  std::ostringstream out;
  for (const auto& r : rows) {
    for (std::size_t c : keep) out << r[c] << ";";
    out << "\n";
  }
  return out.str();
}

}  // namespace

TEST_CASE("a study of the lip fixture at 2 and 1 mm: errors fall, the coarse plan is caught") {
  const Assembly a = assembly_of(fixtures::lip_over_block());
  const LiaisonGraph graph = find_contacts(a);
  const StudyRow coarse = run_study(a, graph, 2.0, {}), fine = run_study(a, graph, 1.0, {}, 1);
  CHECK(fine.voxels > 7 * coarse.voxels);  // 8× in the limit
  CHECK(fine.memory_bytes > coarse.memory_bytes);
  CHECK(coarse.voxelize_s > 0);
  CHECK(coarse.dig_s > 0);
  CHECK(coarse.plan_s > 0);
  CHECK(fine.mean_abs_dw < coarse.mean_abs_dw);
  CHECK(fine.max_abs_dw <= coarse.max_abs_dw);
  // measured (2026-12-17): mean 0.0072 and max 0.031 at 2 mm, 0.00065 and 0.0078 at 1 mm; about 3x
  CHECK(coarse.mean_abs_dw <= 0.02);
  CHECK(coarse.max_abs_dw <= 0.1);
  CHECK(fine.mean_abs_dw <= 0.002);
  CHECK(fine.max_abs_dw <= 0.025);
  // at 2 mm the voxel planner lifts the block through the lip: some sweeps disagree, the plan differs
  // from the exact engine's and verify rejects it; at 1 mm all is well
  CHECK(coarse.removal_agreement < 1);
  CHECK_FALSE(coarse.plan_equal);
  CHECK(coarse.tree_equal);  // the same sets leave: it is the block's direction that is wrong
  CHECK_FALSE(coarse.plan_valid);
  CHECK(fine.removal_agreement == 1);
  CHECK(fine.plan_equal);
  CHECK(fine.tree_equal);
  CHECK(fine.plan_valid);
  CHECK(fine.sweeps > 0);
  // the exact plan's sweeps, asked of the voxels alone: at 2 mm they let the block up through the
  // lip (the exact engine meets it after the 5 mm gap); at 1 mm they agree on every one
  CHECK(coarse.exact_sweeps > 0);
  CHECK(coarse.false_free >= 1);
  CHECK(coarse.worst_false_free.find("{block} along (0, 0, 1): the exact engine meets lip after 5") == 0);
  CHECK(fine.exact_sweeps > 0);
  CHECK(fine.false_free == 0);
  CHECK(fine.false_blocked == 0);
  CHECK(fine.worst_false_free.empty());
  // the confirmed engine settles what the voxels cannot be sure of, and at 2 mm overturns the lift
  CHECK(coarse.settled_exactly > 0);
  CHECK(coarse.overturned >= 1);
  CHECK(fine.settled_exactly > 0);
  CHECK(fine.overturned == 0);
  auto slender = [&a](double r) {
    const auto flags = slender_parts(a, r, VoxelOptions{}.slender_cells);
    return static_cast<std::size_t>(std::count(flags.begin(), flags.end(), 1));
  };
  CHECK(coarse.slender == slender(2.0));
  CHECK(fine.slender == slender(1.0));
  // a row survives its JSON line
  const StudyRow back = study_row_from_json(study_json_line(coarse));
  CHECK(study_csv_line(back) == study_csv_line(coarse));
}

TEST_CASE("a study counts the parts too slender for its edge: the motor driver's pegs and posts at 4 mm") {
  const Assembly a = assembly_of(products::motor_driver());
  const LiaisonGraph graph = find_contacts(a);
  const StudyRow coarse = run_study(a, graph, 4.0, {}), fine = run_study(a, graph, 1.0, {}, 1);
  CHECK(coarse.slender == 4);  // two pegs (8 mm across) and two posts (12 mm): under 3 × 4 mm
  CHECK(fine.slender == 0);
  CHECK(fine.mean_abs_dw < coarse.mean_abs_dw);
}

TEST_CASE("a study tells a plan that differs only in the order within a layer: the brick wall's copies") {
  // The wall's bricks are translated copies that tie in the exact τ, each on the grid at its own
  // sub-voxel offset, so the voxel τ breaks the ties: at the default edge the voxel plan takes the
  // top row's bricks in another order (from its third step), in the same layers.
  const Assembly a = assembly_of(generate({GeneratedKind::bricks, 100, 1}));
  const LiaisonGraph graph = find_contacts(a);
  const StudyRow row = run_study(a, graph, default_resolution(a), {});
  CHECK_FALSE(row.plan_equal);
  CHECK(row.tree_equal);
  CHECK(row.plan_valid);
  CHECK(study_row_from_json(study_json_line(row)).tree_equal);
}

TEST_CASE("study on the command line: every column, shards merged equal one run, a PNG") {
  const std::string lip = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/lip_over_block";
  const auto dir = test::scratch("cli_study");
  const std::string one = (dir / "one.csv").string(), png = (dir / "study.png").string();
  auto r = test::run_cli("study " + lip + " --resolutions 4,2,1 --csv " + one + " --plot " + png, "study");
  REQUIRE(r.exit_code == 0);
  const auto rows = csv_cells(test::read_text(one));
  REQUIRE(rows.size() == 4);
  for (const char* name :
       {"resolution", "outcome", "voxels", "memory_bytes", "voxelize_s", "dig_s", "plan_s", "mean_abs_dw", "max_abs_dw",
        "removal_agreement", "plan_equal", "tree_equal", "plan_valid", "slender"})
    CHECK(std::find(rows[0].begin(), rows[0].end(), name) != rows[0].end());
  const std::string image = test::read_text(png);
  CHECK(image.size() > 5000);
  CHECK(image.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));

  // by hand: two shards, then the merge
  for (int i : {0, 1}) {
    r = test::run_cli("study " + lip + " --resolutions 4,2,1 --shard " + std::to_string(i) + "/2 --jsonl " +
                          (dir / ("part" + std::to_string(i) + ".jsonl")).string(),
                      "study_shard");
    REQUIRE(r.exit_code == 0);
  }
  const std::string merged = (dir / "merged.csv").string();
  r = test::run_cli(
      "study --merge " + (dir / "part1.jsonl").string() + " " + (dir / "part0.jsonl").string() + " --csv " + merged,
      "study_merge");
  REQUIRE(r.exit_code == 0);
  CHECK(without_timings(test::read_text(merged)) == without_timings(test::read_text(one)));

  // through GNU parallel, as docs/guide.md shows (locally; --sshlogin spreads the same over hosts)
  const std::string command = "cd " + dir.string() + " && parallel --will-cite " + std::string(BLOCKPLAN_EXE) +
                              " study " + lip + " --resolutions 4,2,1 --shard {}/3 --jsonl gnu{}.jsonl ::: 0 1 2 " +
                              "2>/dev/null && " + BLOCKPLAN_EXE + " study --merge gnu0.jsonl gnu1.jsonl gnu2.jsonl" +
                              " --csv gnu.csv";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(without_timings(test::read_text(dir / "gnu.csv")) == without_timings(test::read_text(one)));

  r = test::run_cli("study " + lip + " --resolutions 1 --shard 2/2", "study_bad_shard");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--shard must be i/n") != std::string::npos);
}

TEST_CASE("a study goes on past a resolution where a part vanishes or the budget is exceeded: a row each") {
  // a 0.5 mm foil on a plate: no voxel centre lies inside it at 4 mm; a 10 µm edge needs more than
  // the 256 MiB budget given
  const Assembly a = make_assembly(
      "foil", Units::mm, {{"plate", make_box({0, 0, 0}, {40, 40, 5})}, {"foil", make_box({10, 10, 5}, {30, 30, 5.5})}});
  const LiaisonGraph graph = find_contacts(a);
  PlanOptions options;
  options.memory_budget = std::size_t{256} << 20;
  const StudyRow coarse = run_study(a, graph, 4.0, options, 0), fine = run_study(a, graph, 0.25, options, 1),
                 tiny = run_study(a, graph, 0.01, options, 2);
  CHECK(coarse.outcome == "vanished: foil");
  CHECK(coarse.voxels == 0);
  CHECK(fine.outcome == "ok");
  CHECK(fine.plan_valid);
  CHECK(tiny.outcome.rfind("over budget: ", 0) == 0);
  CHECK(tiny.outcome.find("GiB") != std::string::npos);
  CHECK(tiny.voxels == 0);
  // outcomes survive the JSON line of a shard
  for (const StudyRow& row : {coarse, fine, tiny})
    CHECK(study_row_from_json(study_json_line(row)).outcome == row.outcome);
}

TEST_CASE("study of the real-CAD pump at 4 and 1 mm: a part vanishes, the voxel-only plan is infeasible, exit 0") {
  const std::string pump = test::real_cad("pump").string();
  const auto dir = test::scratch("study_pump");
  const std::string csv = (dir / "pump.csv").string();
  const auto r = test::run_cli("study " + pump + " --resolutions 4,1 --csv " + csv + " -q", "study_pump");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = csv_cells(test::read_text(csv));
  REQUIRE(rows.size() == 3);
  const auto outcome = column(rows, "outcome");
  CHECK(outcome[0].rfind("vanished: ", 0) == 0);
  CHECK(outcome[1].rfind("infeasible: ", 0) == 0);
  CHECK(outcome[1].find("Screw3-1") != std::string::npos);  // the screw the voxels see blocked in its seat
  // what could still be measured was: the DIG against the exact one, the sweeps made until then
  CHECK(std::stod(column(rows, "voxels")[1]) > 0);
  CHECK(std::stod(column(rows, "sweeps")[1]) > 0);
  CHECK(column(rows, "plan_valid")[1] == "false");
  // why: at 1 mm the voxels see the screw meet the pump face to face as it leaves its hole, where
  // the exact engine finds the way free (a fit tighter than a voxel); `plan` settles it exactly
  CHECK(std::stod(column(rows, "false_blocked")[1]) >= 1);
  CHECK(column(rows, "worst_false_blocked")[1].find("Screw3-1} along (0, -1, 0): the voxels meet PumpAssembly - "
                                                    "Pump-1 after 0 mm, the exact engine finds it free") !=
        std::string::npos);
  CHECK(std::stod(column(rows, "overturned")[1]) >= 1);
}

TEST_CASE("--resolutions relative to the default edge: 2x,1x, and auto for 4x to 0.25x") {
  const std::string lip = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/lip_over_block";
  const double edge = default_resolution(load_assembly(lip));
  const auto dir = test::scratch("study_relative");
  const std::string relative = (dir / "relative.csv").string(), automatic = (dir / "auto.csv").string();
  auto r = test::run_cli("study " + lip + " --resolutions 2x,1x,0.5 --csv " + relative, "study_relative");
  REQUIRE(r.exit_code == 0);
  auto res = column(csv_cells(test::read_text(relative)), "resolution");
  REQUIRE(res.size() == 3);
  CHECK(std::stod(res[0]) == doctest::Approx(2 * edge));
  CHECK(std::stod(res[1]) == doctest::Approx(edge));
  CHECK(std::stod(res[2]) == doctest::Approx(0.5));
  r = test::run_cli("study " + lip + " --csv " + automatic, "study_auto");  // auto is the default
  REQUIRE(r.exit_code == 0);
  res = column(csv_cells(test::read_text(automatic)), "resolution");
  REQUIRE(res.size() == 5);
  const double factors[] = {4, 2, 1, 0.5, 0.25};
  for (std::size_t k = 0; k < 5; ++k) CHECK(std::stod(res[k]) == doctest::Approx(factors[k] * edge));
  r = test::run_cli("study " + lip + " --resolutions 2y", "study_bad_relative");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--resolutions takes positive lengths in model units, NX") != std::string::npos);
}

}  // namespace study_tests
