// blockplan plan ASSEMBLY [--objective makespan|paper] [--robots N] [--method M] [--engine voxel|exact]
//                [--out FILE|-] [--dot tree.dot] [--explain] [--tree auto|full|summary]: the
// disassembly tree and the assembly sequence.
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/report.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct PlanCliOptions {
  bool makespan_options_given = false;  ///< --robots, --width or --exhaustive on the command line
  bool method_given = false;            ///< --method on the command line
  /// empty: makespan, unless --paper-strict or --method asks for a method's own rule (objective_of)
  std::string objective;
  std::string assembly, method = "blocking-reduction", engine = "voxel", blocking = "shell", digs = "auto", out, dot,
                        tree = "auto", stuck = "join";
  std::vector<double> weights;
  bool explain = false;
  LoadOptions load;
  PlanOptions plan;
  EngineOptions engine_options;
  ThreadOptions threads;
  ReportOptions report;
};

/// A screenful: the terminal's height when stdout is one, else 50 lines (a pipe or file gets the same
/// text on every machine).
std::size_t screen_lines() {
  winsize size{};
  if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_row > 10)
    return static_cast<std::size_t>(size.ws_row) - 10;  // room for the plan's other lines
  return 50;
}

/// Where plan.json goes when -o is not given: <assembly name>.plan.json in the current directory,
/// the name kept to what every file system takes.
std::string default_plan_file(const std::string& name) {
  std::string safe = file_safe_name(name);
  if (safe.empty() || safe.front() == '.') safe = "assembly" + safe;
  return safe + ".plan.json";
}

/// The objective asked for; without --objective the makespan's, except where the paper's rule is
/// what was asked for: --paper-strict (the paper as written) and --method (a method's own plan, as
/// the baselines are compared).
PlanObjective objective_of(const PlanCliOptions& o) {
  if (!o.objective.empty()) return parse_enum<PlanObjective>(o.objective);
  return o.plan.paper_strict || o.method_given ? PlanObjective::paper : PlanObjective::makespan;
}

int run(PlanCliOptions o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan plan", o.report);
  const Assembly a = load_for_cli(o.assembly, o.load, progress);
  o.plan.method = parse_enum<PlanMethod>(o.method);
  o.plan.objective = objective_of(o);
  // asked for, they would change nothing under the paper's objective: say so rather than ignore them
  if (o.makespan_options_given && o.plan.objective != PlanObjective::makespan)
    throw Error(ErrorCategory::usage,
                "--robots, --width and --exhaustive apply to the makespan objective (the default), not to the "
                "paper's (--objective paper, --paper-strict or --method)");
  o.plan.stuck = parse_enum<StuckRule>(o.stuck);
  o.engine_options.kind = parse_enum<EngineKind>(o.engine);
  o.plan.memory_budget = o.engine_options.voxel.memory_budget;  // one --memory-budget for voxels and DIG rows
  o.plan.measure = parse_enum<BlockingMeasure>(o.blocking);
  o.plan.record_digs = parse_enum<DigRecords>(o.digs);
  if (!o.weights.empty()) o.plan.weights = {o.weights[0], o.weights[1], o.weights[2]};
  if (o.explain && !o.report.quiet) o.plan.explain = [](const std::string& line) { std::cout << line << "\n"; };
  o.plan.progress = progress.sink();
  const Plan plan = plan_assembly(a, o.plan, o.engine_options);
  const Assembly& planned = planned_assembly(plan, a);  // with the stuck units joined
  progress.finish(std::to_string(plan.steps.size()) + (plan.steps.size() == 1 ? " removal" : " removals"));
  print_warnings(plan.warnings, "planning");
  if (!o.dot.empty()) write_tree_dot(o.dot, planned, plan);
  if (o.out == "-") {  // plan.json is the output: no report beside it on stdout
    std::cout << plan_json(planned, plan);
    return 0;
  }
  const std::string out = o.out.empty() ? default_plan_file(planned.name) : o.out;
  write_plan_json(out, planned, plan);
  if (o.report.quiet) return 0;
  if (o.explain) std::cout << "\n";
  std::cout << plan_text(planned, plan, {parse_enum<TreeText>(o.tree), screen_lines(), o.report.verbose});
  std::cout << "\nwritten    " << out << " (blockplan verify, view, render and export read it)\n";
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<PlanCliOptions>();
  CLI::App* app = root.add_subcommand("plan", "Plan the disassembly (tree) and assembly (sequence) of an assembly");
  add_assembly_argument(*app, options->assembly);
  app->add_option("--method", options->method,
                  "plan by one method's rule (the paper's objective): blocking-reduction (the paper's), morato "
                  "(k-means) or belhadj (contact fitness); without it the makespan objective chooses among all three")
      ->check(CLI::IsMember(enum_names<PlanMethod>()))
      ->each([o = options.get()](const std::string&) { o->method_given = true; });
  add_engine_option(*app, options->engine);
  app->add_option("--out,-o", options->out,
                  "where to write plan.json (default: <assembly name>.plan.json in the current directory; - for "
                  "stdout, without the report)");
  app->add_option("--dot", options->dot, "write the tree for Graphviz (dot -Tpng tree.dot -o tree.png)");
  app->add_option("--digs", options->digs,
                  "DIGs written into plan.json: all (every level's), root (the whole assembly's), none, or auto "
                  "(default: all up to 200 parts, none above)")
      ->check(CLI::IsMember(enum_names<DigRecords>()));
  app->add_flag("!--no-confirm", options->engine_options.confirm_exact,
                "voxel engine: take removal directions the voxels find free without sweeping them again exactly");
  app->add_flag("--explain", options->explain, "print every decision with its numbers");
  app->add_option("--tree", options->tree,
                  "auto: the whole tree and sequence when they fit on a screen, a summary otherwise (default); full; "
                  "summary")
      ->check(CLI::IsMember(enum_names<TreeText>()));
  app->add_flag("--lookahead", options->plan.lookahead,
                "grow sets by a part and one of its neighbours when the part alone raises τ (not in the paper)");
  app->add_flag("--paper-strict", options->plan.paper_strict,
                "the paper's Algorithm 2 and validation as written, none of the planner's extensions; exit 4 where "
                "they give no answer (docs/PAPER.md)")
      ->excludes("--lookahead");
  app->add_option("--stuck", options->stuck,
                  "where nothing separates some parts by straight-line motion: join (default) plans each such unit as "
                  "one part, as --rigid would, and names it first in the report; fail exits 4 naming them")
      ->check(CLI::IsMember(enum_names<StuckRule>()));
  app->add_option("--objective", options->objective,
                  "makespan (default): the layer whose subtree the assembly line finishes soonest, among every "
                  "method's candidates (not in the paper); paper: each layer by the method's rule (Algorithm 2 with "
                  "the planner's extensions)")
      ->check(CLI::IsMember(enum_names<PlanObjective>()))
      ->excludes("--paper-strict");
  const auto given = [o = options.get()](const std::string&) { o->makespan_options_given = true; };
  app->add_option("--robots", options->plan.makespan.robots, "makespan objective: robots on the line (default 3)")
      ->check(CLI::Range(1, 10000))
      ->each(given);
  app->add_option("--width", options->plan.makespan.width,
                  "makespan objective: candidate layers expanded per subassembly and stage, beside the even "
                  "splits (default 1, at least 4 in subassemblies of up to 16 parts; more: slower, sometimes shorter)")
      ->check(CLI::Range(1, 1000))
      ->each(given);
  app->add_flag("--exhaustive", options->plan.makespan.exhaustive,
                "makespan objective: try every two-way split of every subassembly, for the true optimum (up to 16 "
                "parts)")
      ->each(given);
  app->add_option("--blocking", options->blocking, "shell (the paper's, default) or swept")
      ->check(CLI::IsMember(enum_names<BlockingMeasure>()));
  app->add_option("--directions", options->plan.directions, "DIG directions per removal cone")
      ->check(CLI::Range(1, 100000));
  app->add_option("--removal-directions", options->plan.removal.directions,
                  "directions tried per removal after the most-free axis")
      ->check(CLI::Range(0, 100000));
  app->add_option("--f-accept", options->plan.f_accept, "largest total blockage τ of a set worth validating")
      ->check(CLI::Range(0.0, 1e6));
  app->add_option("--weights", options->weights, "nucleus fitness weights: volume,contact-area,liaisons")
      ->delimiter(',')
      ->expected(3)
      ->check(CLI::NonNegativeNumber);
  add_voxel_options(*app, options->engine_options.voxel);
  add_stability_option(*app, options->plan.removal);
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
