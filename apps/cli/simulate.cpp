// blockplan simulate plan.json --robots 1,2,3 [--gantt]: the assembly line's makespan and speedup.
#include <cstdio>

#include "blockplan/report.hpp"
#include "blockplan/schedule.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct SimulateCliOptions {
  std::string plan;
  std::vector<int> robots{1, 2, 3};
  bool gantt = false;
  ReportOptions report;  // the simulation is instant: --quiet only checks that the plan reads
};

std::string node_label(const PlanTree& t, int node) {
  std::string s = "{";
  const auto& parts = t.parts[static_cast<std::size_t>(node)];
  for (std::size_t k = 0; k < parts.size() && k < 4; ++k) s += (k ? ", " : "") + parts[k];
  if (parts.size() > 4) s += ", … " + std::to_string(parts.size() - 4) + " more";
  return s + "}";
}

int run(const SimulateCliOptions& o) {
  const PlanTree t = read_plan_tree(o.plan);
  if (o.report.quiet) return 0;
  std::printf("line       %s, %s plan: %zu tree nodes\n", t.assembly.c_str(), t.method.c_str(), t.jobs.children.size());
  if (const std::string note = joined_note(o.plan); !note.empty()) std::printf("joined     %s\n", note.c_str());
  std::printf("\n");
  // no tree of these parts does better than the bound (schedule.hpp)
  std::printf("  %6s %9s %8s %8s %6s\n", "robots", "makespan", "speedup", "actions", "bound");
  const int one = simulate_line(t.jobs, 1).makespan;
  const std::size_t parts = t.parts.empty() ? 0 : t.parts.front().size();
  std::vector<Schedule> schedules;
  for (int k : o.robots) {
    schedules.push_back(simulate_line(t.jobs, k));
    const Schedule& s = schedules.back();
    std::printf("  %6d %9d %8.2f %8d %6d\n", k, s.makespan, s.makespan ? double(one) / s.makespan : 1.0, s.actions,
                makespan_lower_bound(parts, k));
  }
  if (o.gantt)
    for (const Schedule& s : schedules) {
      std::printf("\ngantt, %d robot%s (step: robot does join a/b of node)\n", s.robots, s.robots == 1 ? "" : "s");
      for (const GanttEntry& e : s.gantt)
        std::printf("  %4d  robot %d  join %d/%d of node %d %s\n", e.step, e.robot + 1, e.action, e.actions, e.node,
                    node_label(t, e.node).c_str());
    }
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<SimulateCliOptions>();
  CLI::App* app =
      root.add_subcommand("simulate", "Assembly-line simulation of a plan: makespan and speedup for k robots");
  app->add_option("PLAN", options->plan, "plan.json written by blockplan plan")->required();
  app->add_option("--robots", options->robots, "robot counts, e.g. 1,2,3")->delimiter(',')->check(CLI::Range(1, 10000));
  app->add_flag("--gantt", options->gantt, "print which robot does which join at each step");
  add_report_options(*app, options->report);
  commands.push_back({app, [options] { return run(*options); }});
}

}  // namespace blockplan::cli
