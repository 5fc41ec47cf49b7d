// blockplan-bench: medians of repeated runs, per stage, per thread count, per assembly kind and size.
// Performance is measured here, never in timed tests. The machines are shared and noisy: compare
// ratios measured in the same run.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

#include "bench_common.hpp"
#include "bench_objectives.hpp"
#include "blockplan/blocking.hpp"
#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/freedom.hpp"
#include "blockplan/freedom_memo.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/report.hpp"
#include "blockplan/schedule.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/tiling.hpp"
#include "blockplan/verify.hpp"
#include "blockplan/voxel.hpp"
#include "cli/command.hpp"
#include "cli/gnuplot.hpp"
#include "cli/progress.hpp"

using namespace blockplan;

namespace {

using bench::fs_name;
using bench::median_of;
using bench::seconds_of;

struct Row {
  std::string kind;
  std::size_t parts;
  const char* stage;
  int threads;
  double seconds;
  std::size_t items;  // voxels for voxelize, contacts for contacts, matrix entries for DIGs, else triangles
  double speedup;
};

std::vector<Row> all_rows;

/// The process's peak resident memory so far (VmHWM), bytes.
std::size_t peak_rss() {
  std::ifstream in("/proc/self/status");
  std::string key;
  std::size_t kb = 0;
  while (in >> key)
    if (key == "VmHWM:") {
      in >> kb;
      break;
    }
  return kb * 1024;
}

/// The lock test alone: local_freedom (floating point) against local_freedom_exact (CGAL) on normal
/// sets of growing size — a seated cap (pointed cone), a bore wall (line), a bore with a floor (ray),
/// normals all round (locked). Cold: no remembered answers. lock_us is freedom_type (the class only,
/// what the planner asks), float_us local_freedom with the cone's shape, exact_us the CGAL reference.
void lock_test_table(int repeats, int exact_limit) {
  std::printf("# lock test: medians of %d calls, microseconds per call\n", repeats);
  std::printf("%-9s %7s %-7s %10s %10s %12s %8s\n", "set", "normals", "answer", "lock_us", "float_us", "exact_us",
              "ratio");
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, -0.4, 1).normalized();
  const Eigen::Vector3d b1 = axis.unitOrthogonal(), b2 = axis.cross(b1);
  for (int count : {10, 100, 1000, 10000}) {
    std::map<std::string, std::vector<Eigen::Vector3d>> sets;
    for (int k = 0; k < count; ++k) {
      const double z = 1 - u(rng) * (1 - std::cos(0.7)), a = 2 * M_PI * u(rng), r = std::sqrt(1 - z * z);
      sets["cap"].push_back(z * axis + r * (std::cos(a) * b1 + std::sin(a) * b2));
      const double w = 2 * M_PI * k / count;
      sets["bore"].push_back(std::cos(w) * b1 + std::sin(w) * b2);
      sets["all-round"].push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
    }
    sets["floored"] = sets["bore"];
    sets["floored"].back() = axis;
    for (const auto& entry : sets) {
      const std::string& name = entry.first;
      const std::vector<Eigen::Vector3d>& normals = entry.second;
      const double fast = median_of(repeats, [&] { (void)local_freedom(normals); });
      const double lock = median_of(repeats, [&] { (void)freedom_type(normals); });
      const double exact =
          count <= exact_limit ? median_of(std::min(repeats, 3), [&] { (void)local_freedom_exact(normals); }) : 0;
      std::printf("%-9s %7d %-7s %10.1f %10.1f %12.1f %8.0f\n", name.c_str(), count,
                  enum_name(local_freedom(normals).type), 1e6 * lock, 1e6 * fast, 1e6 * exact,
                  exact > 0 ? exact / fast : 0.0);
    }
  }
}

/// Each of `units` tiled by each of `grids` (write_tiling) into the system's temporary directory:
/// the tilings' directories, named <unit>-<grid>.
std::vector<std::string> tiled_assemblies(const std::vector<std::string>& units, const std::vector<std::string>& grids,
                                          const LoadOptions& load_options) {
  std::vector<std::string> out;
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "blockplan-bench-tiled";
  for (const std::string& unit : units)
    for (const std::string& grid : grids) {
      TilingRequest request;
      request.unit = unit;
      request.load = load_options;
      std::tie(request.rows, request.columns) = cli::parse_grid(grid);
      const std::filesystem::path dir = root / (std::filesystem::path(unit).filename().string() + "-" + grid);
      std::filesystem::remove_all(dir);
      write_tiling(dir, request);
      out.push_back(dir.string());
    }
  return out;
}

/// Real assemblies from disk (directories of meshes or assembly.json): loading, contacts, and the
/// planner end to end on each engine as `blockplan plan` runs it (voxels confirmed exactly), then
/// `verify`. A plan that ends infeasible is timed to its exit and marked so.
void real_assembly_table(const std::vector<std::string>& paths, int repeats, const LoadOptions& load_options) {
  std::printf("# real assemblies: medians of %d runs, seconds, %d thread(s)\n", repeats, omp_get_max_threads());
  std::printf("%-28s %6s %8s %9s %11s %11s %11s %9s %s\n", "assembly", "parts", "load_s", "contacts_s", "plan_voxel_s",
              "plan_exact_s", "exact/voxel", "verify_s", "outcome");
  for (const std::string& path : paths) {
    Assembly a;
    const double load = median_of(repeats, [&] { a = load_assembly(path, load_options); });
    LiaisonGraph graph;
    const double contacts = median_of(repeats, [&] { graph = find_contacts(a); });
    std::string outcome;
    Plan last;
    auto plan_on = [&](EngineKind engine) {
      EngineOptions eo;
      eo.kind = engine;
      return median_of(repeats, [&] {
        try {
          last = plan_assembly(a, PlanOptions{}, eo);
        } catch (const Error& e) {
          if (e.category() != ErrorCategory::infeasible) throw;
          last = Plan{};
        }
      });
    };
    const double voxel = plan_on(EngineKind::voxel);
    outcome +=
        "voxel: " + (last.steps.empty() ? std::string("infeasible") : std::to_string(last.steps.size()) + " steps");
    const double exact = plan_on(EngineKind::exact);
    outcome +=
        ", exact: " + (last.steps.empty() ? std::string("infeasible") : std::to_string(last.steps.size()) + " steps");
    double verify = 0;
    if (!last.steps.empty()) {
      // the units nothing separates were joined: the plan is of the joined assembly, and so is its replay
      const Assembly& planned = last.assembly ? *last.assembly : a;
      const LiaisonGraph planned_graph = last.assembly ? find_contacts(planned) : graph;
      const std::vector<PlanStep> replay = plan_steps(planned, last);
      const auto engine = make_exact_engine(planned);
      Verdict v;
      verify = median_of(repeats, [&] { v = verify_plan(planned, planned_graph, *engine, replay); });
      outcome +=
          v.valid ? ", " + std::to_string(v.steps_checked) + " steps verified" : ", REJECTED by verify: " + v.reason;
    }
    std::printf("%-28s %6zu %8.3f %9.3f %11.3f %11.3f %11.2f %9.3f %s\n", fs_name(path).c_str(), a.parts.size(), load,
                contacts, voxel, exact, voxel > 0 ? exact / voxel : 0.0, verify, outcome.c_str());
    std::fflush(stdout);
  }
}

void print(const Row& r) {
  all_rows.push_back(r);
  std::printf("%-12s %6zu %-19s %7d %10.4f %11.4f %12zu %10.4f %8.2f\n", r.kind.c_str(), r.parts, r.stage, r.threads,
              r.seconds, 1e3 * r.seconds / r.parts, r.items, r.items ? r.seconds / (r.items / 1e6) : 0.0, r.speedup);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"blockplan benchmark driver: medians of repeated runs per stage, thread count and size"};
  std::vector<std::string> kinds{"module-grid", "tower", "bricks"};
  std::vector<int> sizes{100, 1000, 10000};
  std::vector<int> threads{1, 2};
  int repeats = 5;
  double resolution = 1.0;
  app.add_option("--kinds", kinds, "generated kinds")->delimiter(',');
  app.add_option("--parts", sizes, "assembly sizes (parts)")->delimiter(',');
  app.add_option("--threads", threads, "thread counts to compare (speedup is against the first)")->delimiter(',');
  app.add_option("--repeats", repeats, "runs per measurement; the median is printed")->check(CLI::PositiveNumber);
  app.add_option("--resolution", resolution, "voxel edge, mm")->check(CLI::PositiveNumber);
  bool products_too = true;
  int directions = 256, exact_limit = 1000, removal_parts = 200, makespan_limit = 1000;
  std::vector<std::string> only;
  app.add_option("--stages", only,
                 "time only these stages (validate, voxelize, contacts, poses, engine, dig, removal, plan, verify); "
                 "inputs are still built")
      ->delimiter(',');
  app.add_option("--directions", directions, "directions per removal cone in the DIG stages")
      ->check(CLI::PositiveNumber);
  app.add_option("--exact-up-to", exact_limit, "run the exact engine's DIG only up to this many parts");
  app.add_option("--makespan-up-to", makespan_limit, "time the makespan objective only up to this many parts");
  app.add_option("--removal-parts", removal_parts,
                 "parts (spread evenly) whose single-part removal sweeps the removal stages time")
      ->check(CLI::PositiveNumber);
  app.add_flag("!--no-products", products_too, "skip the paper's two products");
  std::string csv, plot;
  app.add_option("--csv", csv, "also write every row as CSV (with the peak memory after each assembly)");
  app.add_option("--plot", plot, "a log-log PNG of time against parts per generated kind, with fitted exponents");
  std::vector<std::string> real;
  app.add_option("--assemblies", real,
                 "time only these assemblies from disk (directories or assembly.json): load, contacts, plan on each "
                 "engine, verify; then the paper's and the makespan objective's plan times, peak memory and "
                 "ratios")
      ->delimiter(',');
  LoadOptions load_options;
  cli::add_rigid_option(app, load_options.rigid, "--assemblies: parts to plan as one, as blockplan's --rigid");
  std::vector<std::string> tilings;
  app.add_option("--tile", tilings,
                 "--assemblies: time ROWSxCOLUMNS copies of each side by side (blockplan generate tiled) instead; "
                 "several grids (--tile 1x1,2x2,4x4) give a row each")
      ->delimiter(',');
  cli::ReportOptions report;
  app.add_option(
         "--progress", report.progress,
         "which assembly and stage is being timed, on stderr: auto (in place on a terminal; default), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  bool objectives_only = false;
  app.add_flag("--objectives", objectives_only,
               "--assemblies: only the objectives' table (the default makespan objective's and the paper's plan "
               "times, peak memory and ratios), for inputs too large to plan on the exact engine");
  bool lock_test = false;
  app.add_flag("--lock-test", lock_test,
               "time only the lock test (cone classification), floating point against exact, on normal sets of "
               "10 to 10,000 normals (exact up to --exact-up-to)");
  CLI11_PARSE(app, argc, argv);

  try {
    if (lock_test) {
      lock_test_table(repeats, exact_limit);
      return 0;
    }
    if (!real.empty()) {
      omp_set_num_threads(threads.front());
      const std::vector<std::string> inputs = tilings.empty() ? real : tiled_assemblies(real, tilings, load_options);
      const LoadOptions input_options = tilings.empty() ? load_options : LoadOptions{};
      if (!objectives_only) {
        real_assembly_table(inputs, repeats, input_options);
        std::printf("\n");
      }
      bench::objectives_table(inputs, repeats, input_options);
      return 0;
    }
    std::printf("# medians of %d runs; voxel edge %g mm; speedup against %d thread(s)\n", repeats, resolution,
                threads.front());
    std::printf("%-12s %6s %-19s %7s %10s %11s %12s %10s %8s\n", "kind", "parts", "stage", "threads", "median_s",
                "ms_per_part", "items", "s_per_M", "speedup");
    // the paper's products first, then the generated corpus
    std::vector<std::pair<std::string, std::function<Case()>>> inputs;
    if (products_too)
      for (const Case& c : products::all()) inputs.push_back({c.name, [c] { return c; }});
    for (const std::string& kind_name : kinds) {
      const GeneratedKind kind = parse_enum<GeneratedKind>(kind_name);
      for (int n : sizes) inputs.push_back({kind_name, [kind, n] { return generate({kind, n, 1}); }});
    }
    std::map<std::string, std::size_t> peak_by_input;
    cli::ProgressPrinter progress("blockplan-bench", report);
    std::size_t inputs_done = 0;
    for (const auto& [label, make] : inputs) {
      Case c;
      omp_set_num_threads(threads.front());
      progress.report({"assemblies", inputs_done++, inputs.size(), "", label + ": generate"});
      const double generate_s = median_of(repeats, [&] { c = make(); });
      std::size_t triangles = 0;
      for (const auto& p : c.parts) triangles += static_cast<std::size_t>(p.mesh.triangle_count());
      print({label, c.parts.size(), "generate", 1, generate_s, triangles, 1.0});
      Assembly a;
      std::map<std::string, std::map<int, double>> seconds_by;  // stage → threads → median
      // returns the median at the first thread count (0 when the stage is not timed)
      auto stage = [&](const char* name, const std::function<std::size_t()>& work) {
        const std::string family = std::string(name).substr(0, std::string(name).find('-'));
        if (!only.empty() && std::find(only.begin(), only.end(), family) == only.end()) {
          work();  // still build what later stages need
          return 0.0;
        }
        progress.report({"assemblies", inputs_done - 1, inputs.size(), "",
                         label + " (" + std::to_string(c.parts.size()) + " parts): " + name});
        double base = 0;
        for (int t : threads) {
          omp_set_num_threads(t);
          std::size_t items = 0;
          const double s = median_of(repeats, [&] { items = work(); });
          if (base == 0) base = s;
          seconds_by[name][t] = s;
          print({label, c.parts.size(), name, t, s, items, base / s});
        }
        return base;
      };
      stage("validate", [&] {
        a = assembly_of(c);
        return triangles;
      });
      VoxelOptions o;
      o.resolution = resolution;
      stage("voxelize", [&] { return voxelize(a, o).voxel_count(); });
      LiaisonGraph contacts;
      stage("contacts", [&] {
        contacts = find_contacts(a);
        return contacts.contacts.size();
      });
      // the stable poses of the whole assembly as one body: the convex hull of every vertex, as the
      // planner takes one whenever it turns a set over (items = vertices)
      stage("poses", [&] {
        std::vector<std::size_t> every(a.parts.size());
        std::iota(every.begin(), every.end(), std::size_t{0});
        (void)resting_poses(a, every, default_contact_tolerance(a));
        std::size_t vertices = 0;
        for (const Part& part : a.parts) vertices += static_cast<std::size_t>(part.mesh.vertices.rows());
        return vertices;
      });
      // the DIG at the same shell spacing on both engines (directions per cone: --directions)
      DigOptions dig;
      dig.step = resolution;
      dig.base_only = true;  // the decomposer's setting: mostly 3-DOF cones
      dig.directions = directions;
      // each engine's set-up as the planner gets it: the voxel scene and the engine's own index over
      // it; the exact engine's BVH
      VoxelScene scene;
      std::unique_ptr<GeometryEngine> voxel_engine, exact_engine;
      VoxelOptions planner_voxels = o;
      planner_voxels.octrees = false;  // as make_engine voxelises
      planner_voxels.keep_keys = false;
      stage("engine-voxel", [&] {
        voxel_engine.reset();
        scene = voxelize(a, planner_voxels);
        voxel_engine = make_voxel_engine(scene, a);
        return scene.voxel_count();
      });
      stage("engine-exact", [&] {
        exact_engine = make_exact_engine(a);
        return triangles;
      });
      // cold: removal cones are solved afresh in every run (each with its own memo)
      stage("dig-voxel", [&] {
        FreedomMemo freedoms;  // the run's, as the planner's DIGs share one
        DigOptions cold = dig;
        cold.freedoms = &freedoms;
        return static_cast<std::size_t>(compute_dig(a, contacts, *voxel_engine, cold).entries());
      });
      if (static_cast<int>(c.parts.size()) <= exact_limit) {
        stage("dig-exact", [&] {
          FreedomMemo freedoms;
          DigOptions cold = dig;
          cold.freedoms = &freedoms;
          return static_cast<std::size_t>(compute_dig(a, contacts, *exact_engine, cold).entries());
        });
      }
      // Removal sweeps: single parts against all the others, along each one's most-free axis and 7
      // samples of its cone (stability and turning over off: the sweep is what the engines differ in).
      // items = sweeps.
      struct Check {
        RemovalRequest request;
      };
      std::vector<Check> checks;
      const std::size_t n = a.parts.size(), stride = std::max<std::size_t>(1, n / removal_parts);
      for (std::size_t i = 0; i < n; i += stride) {
        RemovalRequest r;
        r.moving = {i};
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) r.reference.push_back(j);
        const Freedom f = local_freedom(constraint_normals(contacts, r.moving, r.reference));
        if (f.type == FreedomType::locked) continue;
        std::vector<Eigen::Vector3d> dirs{f.axis};
        for (const auto& u : sample_directions(f, 7)) dirs.push_back(u);
        for (const auto& u : dirs) {
          r.direction = u;
          checks.push_back({r});
        }
      }
      RemovalOptions sweep_only;
      sweep_only.check_stability = false;
      sweep_only.reorient = false;
      for (const auto& [engine_stage, engine] :
           {std::pair<const char*, const GeometryEngine*>{"removal-voxel", voxel_engine.get()},
            {"removal-exact", exact_engine.get()}})
        stage(engine_stage, [&, engine = engine] {
          std::size_t sweeps = 0;
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : sweeps)
          for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(checks.size()); ++k)
            sweeps += static_cast<std::size_t>(
                check_removal(a, contacts, *engine, checks[static_cast<std::size_t>(k)].request, sweep_only)
                    .directions_tried);
          return sweeps;
        });
      // The planner on each engine (contacts and voxels are the stages above), then the exact replay
      // of the voxel plan. The voxel planner confirms free sweeps exactly, as `blockplan plan` does.
      // Cones are solved afresh in every run.
      Plan voxel_plan;
      const auto confirmed = make_confirmed_engine(*voxel_engine, *exact_engine);
      std::map<std::string, double> plan_seconds;
      std::map<std::string, int> plan_makespan;  // on 3 robots
      for (const auto& [plan_stage, engine] :
           {std::pair<const char*, const GeometryEngine*>{"plan-voxel", confirmed.get()},
            {"plan-exact", exact_engine.get()}})
        plan_seconds[plan_stage] = stage(plan_stage, [&, engine = engine] {
          Plan p = plan_blocking_reduction(a, contacts, *engine, PlanOptions{});
          const std::size_t steps = p.steps.size();
          plan_makespan[plan_stage] = simulate_line(job_tree(p), 3).makespan;
          if (engine == confirmed.get()) voxel_plan = std::move(p);
          return steps;
        });
      // The makespan objective (plan --objective makespan --robots 3) beside the paper's, as a ratio
      if (c.parts.size() <= static_cast<std::size_t>(makespan_limit)) {
        for (const auto& [plan_stage, engine] :
             {std::pair<const char*, const GeometryEngine*>{"plan-makespan-voxel", confirmed.get()},
              {"plan-makespan-exact", exact_engine.get()}})
          plan_seconds[plan_stage] = stage(plan_stage, [&, engine = engine] {
            PlanOptions po;
            po.objective = PlanObjective::makespan;
            po.makespan.robots = 3;
            const Plan p = plan_blocking_reduction(a, contacts, *engine, po);
            plan_makespan[plan_stage] = simulate_line(job_tree(p), 3).makespan;
            return p.steps.size();
          });
        for (const char* e : {"voxel", "exact"}) {
          const std::string paper = std::string("plan-") + e, makespan = std::string("plan-makespan-") + e;
          if (plan_seconds[paper] > 0 && plan_seconds[makespan] > 0)
            std::printf(
                "%-12s %6zu %-19s %s: %.2fx the paper objective's time; makespan on 3 robots %d (paper %d, "
                "bound %d)\n",
                label.c_str(), c.parts.size(), "makespan/paper", e, plan_seconds[makespan] / plan_seconds[paper],
                plan_makespan[makespan], plan_makespan[paper], makespan_lower_bound(c.parts.size(), 3));
        }
      }
      // What progress costs the planner: the same exact plan with a printer listening (plain lines, as
      // `--progress always` writes them, into a stream of its own); compare with plan-exact's row.
      stage("plan-exact-progress", [&] {
        std::ostringstream lines;
        cli::ReportOptions always;
        always.progress = "always";
        cli::ProgressPrinter listener("blockplan plan", always, lines);
        PlanOptions po;
        po.progress = listener.sink();
        return plan_blocking_reduction(a, contacts, *exact_engine, po).steps.size();
      });
      const std::vector<PlanStep> replay = plan_steps(a, voxel_plan);
      stage("verify", [&] {
        const Verdict v = verify_plan(a, contacts, *exact_engine, replay);
        BP_CHECK(v.valid, internal, "the voxel plan of " << label << " does not verify: " << v.reason);
        return static_cast<std::size_t>(v.steps_checked);
      });
      // The voxel engine against the exact one, stage by stage, at each thread count: exact seconds over
      // voxel seconds (above 1: the voxels are faster), so that a regression shows as a number.
      // "planning" is what `blockplan plan` spends on either: the engine's set-up and the planner.
      for (int t : threads) {
        auto of = [&](const std::string& name) {
          const auto stage_times = seconds_by.find(name);
          if (stage_times == seconds_by.end()) return 0.0;
          const auto at = stage_times->second.find(t);
          return at == stage_times->second.end() ? 0.0 : at->second;
        };
        std::string line;
        char item[96];
        for (const char* pair : {"engine", "dig", "removal", "plan", "plan-makespan"}) {
          const double voxel = of(std::string(pair) + "-voxel"), exact = of(std::string(pair) + "-exact");
          if (voxel <= 0 || exact <= 0) continue;
          std::snprintf(item, sizeof item, "%s%s %.2fx", line.empty() ? "" : ", ", pair, exact / voxel);
          line += item;
        }
        const double voxel = of("engine-voxel") + of("plan-voxel"), exact = of("engine-exact") + of("plan-exact");
        if (of("plan-voxel") > 0 && of("plan-exact") > 0) {
          std::snprintf(item, sizeof item, "%splanning %.2fx (%.3f s against %.3f s)", line.empty() ? "" : ", ",
                        exact / voxel, voxel, exact);
          line += item;
        }
        if (!line.empty())
          std::printf("%-12s %6zu %-19s %d thread%s: %s\n", label.c_str(), c.parts.size(), "exact/voxel", t,
                      t == 1 ? "" : "s", line.c_str());
      }
      std::printf("%-12s %6zu %-19s peak memory so far %.1f MiB\n", label.c_str(), c.parts.size(), "memory",
                  peak_rss() / 1048576.0);
      peak_by_input[label + "/" + std::to_string(c.parts.size())] = peak_rss();
    }
    progress.finish(std::to_string(inputs.size()) + " assemblies");
    if (!csv.empty()) {
      std::ofstream out(csv);
      BP_CHECK(out.good(), input, "cannot write " << csv);
      out << "kind,parts,stage,threads,median_s,items,speedup,peak_rss_bytes\n";
      for (const Row& r : all_rows)
        out << r.kind << "," << r.parts << "," << r.stage << "," << r.threads << "," << r.seconds << "," << r.items
            << "," << r.speedup << "," << peak_by_input[r.kind + "/" + std::to_string(r.parts)] << "\n";
    }
    // time against parts on log-log axes, one line per stage, first thread count; the slope of a
    // least-squares line through (log parts, log seconds) is the fitted exponent
    std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, double>>> series;
    for (const Row& r : all_rows)
      if (r.threads == threads.front() && r.seconds > 0 && std::find(kinds.begin(), kinds.end(), r.kind) != kinds.end())
        series[{r.kind, r.stage}].push_back({static_cast<double>(r.parts), r.seconds});
    std::ostringstream data, script;
    script << "set terminal pngcairo size 1400,480 noenhanced\nset output '$PNG'\nset multiplot layout 1,"
           << kinds.size() << " title 'time against parts (" << threads.front() << " thread)'\n"
           << "set logscale xy\nset grid\nset key top left font ',8'\nset xlabel 'parts'\nset ylabel 'seconds'\n";
    int block = 0;
    for (const std::string& kind : kinds) {
      script << "set title '" << kind << "'\nplot ";
      bool first = true;
      for (const auto& [key, points] : series) {
        if (key.first != kind || points.size() < 2) continue;
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (const auto& [x, y] : points) {
          const double lx = std::log(x), ly = std::log(y);
          sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
        }
        const double m = static_cast<double>(points.size());
        const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
        std::printf("# fitted exponent  %-12s %-14s time ~ parts^%.2f\n", kind.c_str(), key.second.c_str(), slope);
        for (const auto& [x, y] : points) data << x << " " << y << "\n";
        data << "\n\n";
        std::ostringstream title;
        title << key.second << " (^" << std::round(slope * 100) / 100 << ")";
        script << (first ? "" : ", ") << "'$DATA' index " << block++ << " using 1:2 with linespoints title "
               << cli::gnuplot_quoted(title.str());
        first = false;
      }
      if (first) script << "1/0 notitle";
      script << "\n";
    }
    script << "unset multiplot\n";
    if (!plot.empty()) cli::plot_png(plot, data.str(), script.str());
  } catch (const Error& e) {
    std::fprintf(stderr, "blockplan-bench: %s: %s\n", category_name(e.category()), e.what());
    return exit_code(e.category());
  }
  return 0;
}
