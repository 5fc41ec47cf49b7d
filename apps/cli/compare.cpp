// blockplan compare ASSEMBLY --robots 1,2,3 [--csv FILE] [--markdown FILE]: the paper's table
// (Tables II–III) for all three methods, each plan verified with the exact engine first.
#include <chrono>
#include <cstdio>
#include <fstream>

#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/report.hpp"
#include "blockplan/verify.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct CompareCliOptions {
  std::string assembly, engine = "voxel", csv, markdown;
  std::vector<int> robots{1, 2, 3};
  LoadOptions load;
  VoxelOptions voxel;
  ThreadOptions threads;
  ReportOptions report;
  bool lookahead = false;
};

struct Row {
  std::string method;
  int robots, makespan;
  double speedup, seconds;
};

int run(const CompareCliOptions& o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan compare", o.report);
  const Assembly a = load_for_cli(o.assembly, o.load, progress);
  progress.report({"contacts"});
  const LiaisonGraph graph = find_contacts(a);
  progress.report({"engines"});
  const EngineSetup setup = make_engine(a, parse_engine(o.engine), o.voxel, /*confirm=*/true);
  if (setup.scene) print_warnings(setup.scene->warnings);
  const auto exact = make_exact_engine(a);
  std::vector<Row> rows;
  const PlanMethod methods[] = {PlanMethod::blocking_reduction, PlanMethod::morato, PlanMethod::belhadj};
  for (std::size_t m = 0; m < 3; ++m) {
    const PlanMethod method = methods[m];
    progress.report({"planning and verifying", m, 3, "methods"});
    PlanOptions po;
    po.method = method;
    po.lookahead = o.lookahead;
    const auto start = std::chrono::steady_clock::now();
    const Plan plan = plan_blocking_reduction(a, graph, *setup.engine, po);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Verdict v = verify_plan(a, graph, *exact, plan_steps(a, plan));
    BP_CHECK(v.valid, internal, "the " << method_name(method) << " plan does not verify: " << v.reason);
    const JobTree jobs = job_tree(plan);
    const int one = simulate_line(jobs, 1).makespan;
    for (int k : o.robots) {
      const int m = simulate_line(jobs, k).makespan;
      rows.push_back({method_name(method), k, m, m ? double(one) / m : 1.0, seconds});
    }
  }
  progress.finish("3 methods planned and verified");
  if (!o.csv.empty()) {
    std::ofstream out(o.csv);
    BP_CHECK(out.good(), input, "cannot write " << o.csv);
    out << "method,robots,makespan,speedup,seconds\n";
    for (const Row& r : rows)
      out << r.method << "," << r.robots << "," << r.makespan << "," << r.speedup << "," << r.seconds << "\n";
  }
  if (!o.markdown.empty()) {
    std::ofstream out(o.markdown);
    BP_CHECK(out.good(), input, "cannot write " << o.markdown);
    out << "| method | robots | makespan | speedup | seconds |\n|---|---|---|---|---|\n";
    char line[160];
    for (const Row& r : rows) {
      std::snprintf(line, sizeof line, "| %s | %d | %d | %.2f | %.3f |\n", r.method.c_str(), r.robots, r.makespan,
                    r.speedup, r.seconds);
      out << line;
    }
  }
  if (o.report.quiet) return 0;
  std::printf("assembly   %s, %zu parts; every plan verified with the exact engine\n\n", a.name.c_str(),
              a.parts.size());
  std::printf("  %-20s %6s %9s %8s %9s\n", "method", "robots", "makespan", "speedup", "seconds");
  for (const Row& r : rows)
    std::printf("  %-20s %6d %9d %8.2f %9.3f\n", r.method.c_str(), r.robots, r.makespan, r.speedup, r.seconds);
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<CompareCliOptions>();
  CLI::App* app = root.add_subcommand("compare", "The paper's comparison: blocking reduction, Morato and Belhadj");
  add_assembly_argument(*app, options->assembly);
  app->add_option("--robots", options->robots, "robot counts, e.g. 1,2,3")->delimiter(',')->check(CLI::Range(1, 10000));
  app->add_option("--csv", options->csv, "write method,robots,makespan,speedup,seconds");
  app->add_option("--markdown", options->markdown, "write the same as a markdown table");
  app->add_flag("--lookahead", options->lookahead, "blocking reduction with --lookahead");
  add_engine_option(*app, options->engine);
  add_voxel_options(*app, options->voxel);
  add_load_options(*app, options->load);
  add_thread_options(*app, options->threads);
  add_report_options(*app, options->report);
  commands.push_back({app, [options] { return run(*options); }});
}

}  // namespace blockplan::cli
