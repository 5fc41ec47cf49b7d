// Accuracy-vs-resolution studies: the columns, their values on the tight-clearance fixture,
// sharding and merging (by hand and through GNU parallel), the plot.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>

#include "blockplan/cases.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/study.hpp"
#include "blockplan/voxel.hpp"
#include "support.hpp"

using namespace blockplan;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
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
  for (const char* column : {"resolution", "voxels", "memory_bytes", "voxelize_s", "dig_s", "plan_s", "mean_abs_dw",
                             "max_abs_dw", "removal_agreement", "plan_equal", "tree_equal", "plan_valid", "slender"})
    CHECK(std::find(rows[0].begin(), rows[0].end(), column) != rows[0].end());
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

  // through GNU parallel, as the README shows (locally; --sshlogin spreads the same over hosts)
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
