#include "bench_objectives.hpp"

#include <omp.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bench_common.hpp"
#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/report.hpp"
#include "blockplan/schedule.hpp"

extern char** environ;

namespace blockplan::bench {
namespace {

struct TimedPlan {
  double seconds = 0;     ///< median of the repeats
  int makespan = 0;       ///< on 3 robots
  std::size_t parts = 0;  ///< planned: stuck units joined count as one
};

/// `repeats` plans of `a` with `objective`, timed.
TimedPlan timed_plan(const Assembly& a, PlanObjective objective, int repeats) {
  PlanOptions options;
  options.objective = objective;
  options.makespan.robots = 3;
  Plan plan;
  const double seconds = median_of(repeats, [&] { plan = plan_assembly(a, options, EngineOptions{}); });
  return {seconds, simulate_line(job_tree(plan), 3).makespan, plan.nodes.front().parts.size()};
}

/// The peak resident memory (bytes) of `blockplan plan PATH --objective OBJECTIVE -q` (with the
/// bench's --rigid groups), the executable beside this one, run under GNU time: a process exec'd
/// from this one would carry this one's peak in its own (Linux keeps the larger across exec), so
/// the plan runs as a child of a small process that reports that child's peak alone. 0 when it
/// could not be run (GNU time is a package of its own: scripts/bootstrap installs it).
std::size_t plan_peak_bytes(const std::string& path, const char* objective, const LoadOptions& load) {
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "blockplan";
  const std::filesystem::path scratch = std::filesystem::temp_directory_path();
  const std::string out = (scratch / "blockplan-bench-objective.plan.json").string();
  const std::string peak_file = (scratch / "blockplan-bench-objective.peak").string();
  const std::string threads = std::to_string(omp_get_max_threads());
  std::vector<std::string> args{"/usr/bin/time", "-f",      "%M", "-o", peak_file, exe.string(), "plan", path,
                                "--objective",   objective, "-q", "-o", out,       "--threads",  threads};
  for (const RigidGroup& g : load.rigid) {  // as given to the bench
    std::string members;
    for (const std::string& m : g.members) members += (members.empty() ? "" : ",") + m;
    args.push_back("--rigid");
    args.push_back(g.name + "=" + members);
  }
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return 0;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return 0;
  std::ifstream in(peak_file);
  std::size_t kb = 0;
  return in >> kb ? kb * 1024 : 0;
}

}  // namespace

void objectives_table(const std::vector<std::string>& paths, int repeats, const LoadOptions& load_options) {
  std::printf(
      "# objectives: plan end to end (voxel engine), medians of %d runs, seconds, %d thread(s); peak "
      "memory of one `blockplan plan` run each, MB; makespans on 3 robots\n",
      repeats, omp_get_max_threads());
  std::printf("%-28s %6s %9s %12s %13s %9s %12s %9s %s\n", "assembly", "parts", "paper_s", "makespan_s",
              "makespan/paper", "paper_MB", "makespan_MB", "MB_ratio", "steps on 3 robots: paper / makespan / bound");
  for (const std::string& path : paths) {
    const Assembly a = load_assembly(path, load_options);
    const TimedPlan paper = timed_plan(a, PlanObjective::paper, repeats);
    const TimedPlan makespan = timed_plan(a, PlanObjective::makespan, repeats);
    const double paper_mb = static_cast<double>(plan_peak_bytes(path, "paper", load_options)) / 1e6;
    const double makespan_mb = static_cast<double>(plan_peak_bytes(path, "makespan", load_options)) / 1e6;
    std::printf("%-28s %6zu %9.3f %12.3f %13.2f %9.1f %12.1f %9.2f %d / %d / %d\n", fs_name(path).c_str(),
                a.parts.size(), paper.seconds, makespan.seconds, makespan.seconds / paper.seconds, paper_mb,
                makespan_mb, paper_mb > 0 ? makespan_mb / paper_mb : 0.0, paper.makespan, makespan.makespan,
                makespan_lower_bound(makespan.parts, 3));
    std::fflush(stdout);
  }
}

}  // namespace blockplan::bench
