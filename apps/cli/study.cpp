// blockplan study ASSEMBLY [--resolutions auto|r1,2x,...] [--csv FILE] [--plot FILE.png] [--shard i/n --jsonl FILE]
// blockplan study --merge FILE... [--csv FILE] [--plot FILE.png]
// Accuracy against resolution: one run per resolution; runs are independent, so --shard i/n runs
// every n-th (from the i-th) and writes one JSON line per run, and --merge rebuilds the table. A
// run that cannot voxelise or plan is a row with its outcome; the study goes on.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/study.hpp"
#include "blockplan/text.hpp"
#include "blockplan/voxel.hpp"
#include "command.hpp"
#include "gnuplot.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct StudyCliOptions {
  std::string assembly, csv, plot, jsonl, shard = "0/1";
  std::vector<std::string> resolutions;
  std::vector<std::string> merge;
  LoadOptions load;
  PlanOptions plan;
  ThreadOptions threads;
  ReportOptions report;
};

std::pair<int, int> parse_shard(const std::string& text) {
  int i = -1, n = 0;
  char slash = 0, extra = 0;
  std::istringstream s(text);
  s >> i >> slash >> n;
  BP_CHECK(!s.fail() && slash == '/' && !(s >> extra) && n >= 1 && i >= 0 && i < n, usage,
           "--shard must be i/n with 0 ≤ i < n, not '" << text << "'");
  return {i, n};
}

/// The factors of the default edge `--resolutions auto` stands for, coarsest first.
constexpr double kAutoFactors[] = {4, 2, 1, 0.5, 0.25};

/// --resolutions as edges in model units: absolute lengths, NX (N times the default edge) and
/// auto (the default edge times 4, 2, 1, 1/2 and 1/4, less those the memory budget refuses, each
/// named on stderr).
std::vector<double> study_resolutions(const std::vector<std::string>& given, const Assembly& a, std::size_t budget,
                                      const ReportOptions& report) {
  const double edge = default_resolution(a);
  std::vector<double> out;
  for (const std::string& text : given.empty() ? std::vector<std::string>{"auto"} : given) {
    if (text == "auto") {
      for (double f : kAutoFactors) {
        const std::size_t bytes = estimate_voxels(a, f * edge).bytes;
        if (bytes <= (budget ? budget : default_memory_budget())) {
          out.push_back(f * edge);
        } else if (!report.quiet) {
          std::fprintf(stderr, "blockplan study: leaving out %gx (%s): voxelising would need about %s\n", f,
                       length_text(f * edge, a).c_str(), bytes_text(static_cast<double>(bytes)).c_str());
        }
      }
      continue;
    }
    const bool relative = !text.empty() && (text.back() == 'x' || text.back() == 'X');
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(text.substr(0, text.size() - (relative ? 1 : 0)), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    BP_CHECK(used == text.size() - (relative ? 1 : 0) && used > 0 && std::isfinite(value) && value > 0, usage,
             "--resolutions takes positive lengths in model units, NX (N times the default edge) or auto, not '"
                 << text << "'");
    out.push_back(relative ? value * edge : value);
  }
  return out;
}

void write_csv(const std::string& file, const std::vector<StudyRow>& rows) {
  std::ostringstream s;
  s << study_csv_header() << "\n";
  for (const StudyRow& r : rows) s << study_csv_line(r) << "\n";
  if (file.empty() || file == "-") {
    std::cout << s.str();
    return;
  }
  std::ofstream out(file);
  BP_CHECK(out.good(), input, "cannot write " << file);
  out << s.str();
}

void write_plot(const std::string& png, const std::vector<StudyRow>& rows) {
  BP_CHECK(!rows.empty(), usage, "nothing to plot");
  std::ostringstream data;
  data.precision(9);
  for (const StudyRow& r : rows)
    if (r.voxels > 0)  // a run refused before voxelising measured nothing to plot
      data << r.resolution << " " << std::max(r.mean_abs_dw, 1e-9) << " " << std::max(r.max_abs_dw, 1e-9) << " "
           << r.voxelize_s << " " << r.dig_s << " " << r.plan_s << "\n";
  // the first-order reference passes through the coarsest run's mean error
  const StudyRow& coarse = *std::max_element(rows.begin(), rows.end(),
                                             [](const auto& a, const auto& b) { return a.resolution < b.resolution; });
  std::ostringstream script;
  script.precision(9);
  script << "set terminal pngcairo size 1200,480 noenhanced\nset output '$PNG'\nset multiplot layout 1,2 title "
         << gnuplot_quoted(rows.front().assembly + ": voxel engine against the exact engine") << "\n"
         << "set logscale xy\nset grid\nset key top left\nset xlabel 'voxel edge (model units)'\n"
         << "set ylabel '|w_voxel - w_exact|'\n"
         << "plot '$DATA' using 1:2 with linespoints title 'mean', '' using 1:3 with linespoints title 'max', "
         << std::max(coarse.mean_abs_dw, 1e-9) << "*(x/" << coarse.resolution
         << ") with lines dashtype 2 title 'first order'\n"
         << "set ylabel 'seconds'\n"
         << "plot '$DATA' using 1:4 with linespoints title 'voxelise', '' using 1:5 with linespoints title 'DIG', "
            "'' using 1:6 with linespoints title 'plan'\nunset multiplot\n";
  plot_png(png, data.str(), script.str());
}

/// The exact engine's plan of `a` as `plan` makes it (plan_assembly): with the parts nothing
/// separates joined, which the study then plans as one, so that the exact plan every run compares
/// with exists. Names each joined unit on stderr.
Plan plan_joining_what_nothing_separates(const Assembly& a, const StudyCliOptions& o) {
  EngineOptions exact;
  exact.kind = EngineKind::exact;
  Plan plan = plan_assembly(a, o.plan, exact);
  if (!o.report.quiet)
    for (const JoinedUnit& unit : plan.joined)
      std::fprintf(stderr,
                   "blockplan study: joined '%s' (%zu parts): nothing separates them, so the study plans "
                   "them as one part\n",
                   unit.name.c_str(), unit.parts.size());
  return plan;
}

int run(const StudyCliOptions& o) {
  apply_threads(o.threads);
  std::vector<StudyRow> rows;
  if (!o.merge.empty()) {
    BP_CHECK(o.assembly.empty() && o.resolutions.empty(), usage, "--merge takes result files only");
    for (const std::string& file : o.merge) {
      std::ifstream in(file);
      BP_CHECK(in.good(), input, "cannot read " << file);
      std::string line;
      for (int k = 1; std::getline(in, line); ++k) {
        if (line.empty()) continue;
        try {
          rows.push_back(study_row_from_json(line));
        } catch (Error& e) {
          throw e.with_file(file + ":" + std::to_string(k));
        }
      }
    }
    std::sort(rows.begin(), rows.end(), [](const StudyRow& a, const StudyRow& b) { return a.run < b.run; });
  } else {
    BP_CHECK(!o.assembly.empty(), usage, "study needs an ASSEMBLY (or --merge FILES)");
    const auto [shard, shards] = parse_shard(o.shard);
    ProgressPrinter progress("blockplan study", o.report);
    const Assembly loaded = load_for_cli(o.assembly, o.load, progress);
    progress.report({"exact plan"});
    const Plan joining = plan_joining_what_nothing_separates(loaded, o);
    const Assembly& a = planned_assembly(joining, loaded);
    progress.report({"contacts"});
    const LiaisonGraph graph = find_contacts(a);
    const std::vector<double> resolutions = study_resolutions(o.resolutions, a, o.plan.memory_budget, o.report);
    std::size_t mine = 0, done = 0;  // this shard's runs
    for (std::size_t k = 0; k < resolutions.size(); ++k)
      if (static_cast<int>(k % static_cast<std::size_t>(shards)) == shard) ++mine;
    std::ofstream jsonl;
    if (!o.jsonl.empty()) {
      jsonl.open(o.jsonl);
      BP_CHECK(jsonl.good(), input, "cannot write " << o.jsonl);
    }
    for (std::size_t k = 0; k < resolutions.size(); ++k) {
      if (static_cast<int>(k % static_cast<std::size_t>(shards)) != shard) continue;
      progress.report({"resolutions", done, mine, "runs"});
      rows.push_back(run_study(a, graph, resolutions[k], o.plan, static_cast<int>(k)));
      if (jsonl.is_open()) jsonl << study_json_line(rows.back()) << "\n" << std::flush;
      ++done;
    }
    progress.finish(std::to_string(done) + " runs");
    if (jsonl.is_open()) return 0;  // a shard: the merge writes the table
  }
  if (!(o.report.quiet && o.csv.empty())) write_csv(o.csv, rows);  // `--csv -` asks for stdout even then
  if (!o.plot.empty()) write_plot(o.plot, rows);
  return 0;
}

}  // namespace

void add_study_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<StudyCliOptions>();
  CLI::App* app =
      root.add_subcommand("study", "Accuracy against resolution: voxel engine against exact, per resolution");
  app->add_option("ASSEMBLY", options->assembly, "assembly.json, a directory holding one, or a directory of meshes");
  app->add_option("--resolutions", options->resolutions,
                  "voxel edges: model units (0.5), times the default edge (2x), or auto (default: 4x,2x,1x,0.5x,0.25x "
                  "within the memory budget)")
      ->delimiter(',');
  app->add_option("--csv", options->csv, "write the table here (default: stdout)");
  app->add_option("--plot", options->plot, "write error and time against resolution as a PNG");
  app->add_option("--shard", options->shard, "run every n-th run from the i-th, as i/n (default 0/1: all)");
  app->add_option("--jsonl", options->jsonl, "write one JSON line per run (for --merge) instead of the table");
  app->add_option("--merge", options->merge, "rebuild the table (and plot) from --jsonl files")->expected(1, 1 << 20);
  app->add_option("--directions", options->plan.directions, "DIG directions per cone")->check(CLI::Range(1, 100000));
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
