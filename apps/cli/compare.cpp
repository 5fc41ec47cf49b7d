// blockplan compare ASSEMBLY --robots 1,2,3 [--csv FILE] [--markdown FILE]: the paper's table
// (Tables II–III) for all three methods, the paper-strict blocking reduction and the makespan
// objective (one plan per robot count), each plan verified with the exact engine first, and the
// lower bound no tree beats.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>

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

/// The rows of makespan_lower_bound: a bound, not a plan (no seconds).
constexpr const char* kLowerBoundRow = "lower-bound";

struct Row {
  std::string method;
  int robots, makespan;
  double speedup, seconds;
};

/// The table for `a`, whose joined parts (Part::members) are stuck units compare joined.
int compare(const Assembly& a, const CompareCliOptions& o, ProgressPrinter& progress);

int run(const CompareCliOptions& o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan compare", o.report);
  Assembly a = load_for_cli(o.assembly, o.load, progress);
  // parts nothing separates are joined first, as `plan` joins them, so that every method plans the
  // same parts
  for (std::size_t round = 0;; ++round) {
    try {
      return compare(a, o, progress);
    } catch (const StuckError& e) {
      if (round >= kJoinRoundsUpTo) throw;
      a = join_stuck_cores(a, e.cores());
    }
  }
}

int compare(const Assembly& a, const CompareCliOptions& o, ProgressPrinter& progress) {
  progress.report({"contacts"});
  const LiaisonGraph graph = find_contacts(a);
  progress.report({"engines"});
  const EngineSetup setup = make_engine(a, parse_enum<EngineKind>(o.engine), o.voxel, /*confirm=*/true);
  print_warnings(setup.warnings);
  const auto exact = make_exact_engine(a);
  std::vector<Row> rows;
  std::vector<std::string> failures;  ///< a method with no plan: why, one line each
  // the paper's three methods and the strict reading plan once for every robot count; the makespan
  // objective plans for each robot count in turn
  struct Method {
    PlanMethod method;
    bool paper_strict;
    bool makespan;
  };
  const Method methods[] = {{PlanMethod::blocking_reduction, false, false},
                            {PlanMethod::blocking_reduction, true, false},
                            {PlanMethod::morato, false, false},
                            {PlanMethod::belhadj, false, false},
                            {PlanMethod::blocking_reduction, false, true}};
  const std::size_t count = std::size(methods);
  for (std::size_t m = 0; m < count; ++m) {
    progress.report({"planning and verifying", m, count, "methods"});
    const std::vector<int> lines = methods[m].makespan ? o.robots : std::vector<int>{0};
    for (int line : lines) {
      PlanOptions po;
      po.method = methods[m].method;
      po.paper_strict = methods[m].paper_strict;
      po.lookahead = o.lookahead && !po.paper_strict;  // the paper's rule alone
      if (methods[m].makespan) {
        po.objective = PlanObjective::makespan;
        po.makespan.robots = line;
      }
      const std::string name = po.paper_strict       ? kPaperStrictMethod
                               : methods[m].makespan ? kMakespanMethod
                                                     : enum_name(po.method);
      const auto start = std::chrono::steady_clock::now();
      std::optional<Plan> plan;
      try {
        plan = plan_blocking_reduction(a, graph, *setup.engine, po);
      } catch (const Error& e) {
        // the paper's rules may have no answer where the planner's extensions do: a row without a plan
        if (e.category() != ErrorCategory::infeasible || !po.paper_strict) throw;
        failures.push_back(name + ": " + e.message().substr(0, e.message().find('\n')));  // its first core
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::vector<int> reported = line ? std::vector<int>{line} : o.robots;
      if (!plan) {
        for (int k : reported) rows.push_back({name, k, -1, 0, seconds});
        continue;
      }
      RemovalOptions rules;
      if (po.paper_strict) rules.stability = StabilityRule::strict;
      const Verdict v = verify_plan(a, graph, *exact, plan_steps(a, *plan), rules);
      BP_CHECK(v.valid, internal, "the " << name << " plan does not verify: " << v.reason);
      const JobTree jobs = job_tree(*plan);
      const int one = simulate_line(jobs, 1).makespan;
      for (int k : reported) {
        const int makespan = simulate_line(jobs, k).makespan;
        rows.push_back({name, k, makespan, makespan ? double(one) / makespan : 1.0, seconds});
      }
    }
  }
  // what no tree can beat (schedule.hpp), as a row per robot count
  for (int k : o.robots) {
    const int bound = makespan_lower_bound(a.parts.size(), k);
    rows.push_back({kLowerBoundRow, k, bound, bound ? double(a.parts.size() - 1) / bound : 1.0, 0});
  }
  progress.finish(std::to_string(count - failures.size()) + " of " + std::to_string(count) +
                  " methods planned and verified");
  if (!o.csv.empty()) {
    std::ofstream out(o.csv);
    BP_CHECK(out.good(), input, "cannot write " << o.csv);
    out << "method,robots,makespan,speedup,seconds\n";
    for (const Row& r : rows)
      if (r.makespan < 0) out << r.method << "," << r.robots << ",,," << r.seconds << "\n";  // no plan
      else if (r.method == kLowerBoundRow)
        out << r.method << "," << r.robots << "," << r.makespan << "," << r.speedup << ",\n";
      else out << r.method << "," << r.robots << "," << r.makespan << "," << r.speedup << "," << r.seconds << "\n";
  }
  if (!o.markdown.empty()) {
    std::ofstream out(o.markdown);
    BP_CHECK(out.good(), input, "cannot write " << o.markdown);
    out << "| method | robots | makespan | speedup | seconds |\n|---|---|---|---|---|\n";
    char line[160];
    for (const Row& r : rows) {
      if (r.makespan < 0)
        std::snprintf(line, sizeof line, "| %s | %d | no plan | | %.3f |\n", r.method.c_str(), r.robots, r.seconds);
      else if (r.method == kLowerBoundRow)
        std::snprintf(line, sizeof line, "| %s | %d | %d | %.2f | |\n", r.method.c_str(), r.robots, r.makespan,
                      r.speedup);
      else
        std::snprintf(line, sizeof line, "| %s | %d | %d | %.2f | %.3f |\n", r.method.c_str(), r.robots, r.makespan,
                      r.speedup, r.seconds);
      out << line;
    }
  }
  if (o.report.quiet) return 0;
  std::printf("assembly   %s, %zu parts; every plan verified with the exact engine\n", a.name.c_str(), a.parts.size());
  for (const Part& p : a.parts)
    if (!p.members.empty() &&
        std::none_of(o.load.rigid.begin(), o.load.rigid.end(), [&](const RigidGroup& g) { return g.name == p.name; }))
      std::printf("joined     '%s' (%zu parts): nothing separates them, so every method plans them as one part\n",
                  p.name.c_str(), p.members.size());
  std::printf("\n");
  std::printf("  %-32s %6s %9s %8s %9s\n", "method", "robots", "makespan", "speedup", "seconds");
  for (const Row& r : rows)
    if (r.makespan < 0)
      std::printf("  %-32s %6d %9s %8s %9.3f\n", r.method.c_str(), r.robots, "no plan", "", r.seconds);
    else if (r.method == kLowerBoundRow)
      std::printf("  %-32s %6d %9d %8.2f %9s\n", r.method.c_str(), r.robots, r.makespan, r.speedup, "");
    else std::printf("  %-32s %6d %9d %8.2f %9.3f\n", r.method.c_str(), r.robots, r.makespan, r.speedup, r.seconds);
  for (const std::string& f : failures) std::printf("\n  no plan: %s\n", f.c_str());
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<CompareCliOptions>();
  CLI::App* app = root.add_subcommand(
      "compare",
      "The paper's comparison: blocking reduction (default and --paper-strict), Morato and Belhadj, the "
      "makespan objective, and the lower bound");
  add_assembly_argument(*app, options->assembly);
  app->add_option("--robots", options->robots, "robot counts, e.g. 1,2,3")->delimiter(',')->check(CLI::Range(1, 10000));
  app->add_option("--csv", options->csv, "write method,robots,makespan,speedup,seconds");
  app->add_option("--markdown", options->markdown, "write the same as a markdown table");
  app->add_flag("--lookahead", options->lookahead, "the default blocking reduction with --lookahead");
  add_engine_option(*app, options->engine);
  add_voxel_options(*app, options->voxel);
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
