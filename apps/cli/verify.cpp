// blockplan verify ASSEMBLY plan.json: replays every step with the exact engine. Exit 0: valid;
// 1: invalid (the first invalid step is named); 3: the plan does not belong to the assembly.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "blockplan/error.hpp"
#include "blockplan/verify.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct VerifyCliOptions {
  std::string assembly, plan;
  LoadOptions load;
  RemovalOptions removal;
  ThreadOptions threads;
  ReportOptions report;
};

int run(const VerifyCliOptions& o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan verify", o.report);
  const Assembly a = load_for_plan(o.assembly, o.plan, o.load, progress);
  const std::vector<PlanStep> steps = read_plan_steps(o.plan);
  const auto start = std::chrono::steady_clock::now();
  progress.report({"contacts"});
  const LiaisonGraph graph = find_contacts(a);
  progress.report({"exact engine"});
  const auto engine = make_exact_engine(a);
  // a unit the planner joined must be stuck: one that hides a separable part makes the plan
  // invalid, however well its steps replay
  if (const std::vector<JoinedUnit> joined = read_plan_joined(o.plan); !joined.empty()) {
    progress.report({"joined units"});
    LoadOptions apart = o.load;
    for (const RigidGroup& g : read_plan_rigid_groups(o.plan))
      if (std::none_of(joined.begin(), joined.end(), [&](const JoinedUnit& u) { return u.name == g.name; }))
        apart.rigid.push_back(g);
    const Assembly whole = load_assembly(o.assembly, apart);
    const LiaisonGraph whole_graph = find_contacts(whole);
    const std::vector<std::string> wrong = separable_units(whole, whole_graph, *make_exact_engine(whole), joined);
    if (!wrong.empty()) {
      progress.finish("invalid: a joined unit comes apart");
      if (!o.report.quiet) std::printf("invalid: %s\n", wrong.front().c_str());
      return 1;
    }
  }
  const Verdict v = [&] {
    try {
      return verify_plan(a, graph, *engine, steps, o.removal, progress.sink());
    } catch (Error& e) {
      throw e.with_file(o.plan);  // a plan of another assembly: name the plan
    }
  }();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish(v.valid ? "valid" : "invalid at step " + std::to_string(v.steps_checked));
  if (!o.report.quiet)
    for (const std::string& line : v.settled) std::printf("settled: %s\n", line.c_str());
  if (v.valid) {
    if (!o.report.quiet)
      std::printf("valid: %d steps replayed with the exact engine take %s apart completely (%.3f s)\n", v.steps_checked,
                  a.name.c_str(), seconds);
    return 0;
  }
  if (!o.report.quiet) std::printf("invalid: %s\n", v.reason.c_str());
  return 1;
}

}  // namespace

void add_verify_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<VerifyCliOptions>();
  CLI::App* app = root.add_subcommand("verify", "Replay a plan's steps with the exact engine (exit 0: valid, 1: not)");
  add_assembly_argument(*app, options->assembly);
  app->add_option("PLAN", options->plan, "plan.json written by blockplan plan")->required();
  add_stability_option(*app, options->removal);
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
