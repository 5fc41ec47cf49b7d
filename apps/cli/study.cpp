// blockplan study ASSEMBLY --resolutions r1,r2,... [--csv FILE] [--plot FILE.png] [--shard i/n --jsonl FILE]
// blockplan study --merge FILE... [--csv FILE] [--plot FILE.png]
// Accuracy against resolution: one run per resolution; runs are independent, so --shard i/n runs
// every n-th (from the i-th) and writes one JSON line per run, and --merge rebuilds the table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "blockplan/error.hpp"
#include "blockplan/study.hpp"
#include "command.hpp"
#include "gnuplot.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct StudyCliOptions {
  std::string assembly, csv, plot, jsonl, shard = "0/1";
  std::vector<double> resolutions;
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
    BP_CHECK(!o.resolutions.empty(), usage, "study needs --resolutions r1,r2,...");
    const auto [shard, shards] = parse_shard(o.shard);
    ProgressPrinter progress("blockplan study", o.report);
    const Assembly a = load_for_cli(o.assembly, o.load, progress);
    progress.report({"contacts"});
    const LiaisonGraph graph = find_contacts(a);
    std::size_t mine = 0, done = 0;  // this shard's runs
    for (std::size_t k = 0; k < o.resolutions.size(); ++k)
      if (static_cast<int>(k % static_cast<std::size_t>(shards)) == shard) ++mine;
    std::ofstream jsonl;
    if (!o.jsonl.empty()) {
      jsonl.open(o.jsonl);
      BP_CHECK(jsonl.good(), input, "cannot write " << o.jsonl);
    }
    for (std::size_t k = 0; k < o.resolutions.size(); ++k) {
      if (static_cast<int>(k % static_cast<std::size_t>(shards)) != shard) continue;
      progress.report({"resolutions", done, mine, "runs"});
      rows.push_back(run_study(a, graph, o.resolutions[k], o.plan, static_cast<int>(k)));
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
  app->add_option("--resolutions", options->resolutions, "voxel edges, model units, e.g. 4,2,1")
      ->delimiter(',')
      ->check(positive("length in model units"));
  app->add_option("--csv", options->csv, "write the table here (default: stdout)");
  app->add_option("--plot", options->plot, "write error and time against resolution as a PNG");
  app->add_option("--shard", options->shard, "run every n-th run from the i-th, as i/n (default 0/1: all)");
  app->add_option("--jsonl", options->jsonl, "write one JSON line per run (for --merge) instead of the table");
  app->add_option("--merge", options->merge, "rebuild the table (and plot) from --jsonl files")->expected(1, 1 << 20);
  app->add_option("--directions", options->plan.directions, "DIG directions per cone")->check(CLI::Range(1, 100000));
  add_load_options(*app, options->load);
  add_thread_options(*app, options->threads);
  add_report_options(*app, options->report);
  commands.push_back({app, [options] { return run(*options); }});
}

}  // namespace blockplan::cli
