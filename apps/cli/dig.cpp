// blockplan dig ASSEMBLY [--engine voxel|exact] [--blocking shell|swept] [--resolution R]
//               [--directions N] [--freedom all|base] [--csv FILE]: the disassembly interference graph.
#include <chrono>
#include <cstdio>

#include "blockplan/blocking.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/voxel.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct DigCliOptions {
  std::string assembly, csv, engine = "voxel", blocking = "shell", freedom = "all";
  LoadOptions load;
  VoxelOptions voxel;
  DigOptions dig;
  ThreadOptions threads;
  ReportOptions report;
};

int run(DigCliOptions o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan dig", o.report);
  const Assembly a = load_for_cli(o.assembly, o.load, progress);
  o.dig.measure = parse_enum<BlockingMeasure>(o.blocking);
  o.dig.base_only = o.freedom == "base";
  const EngineKind kind = parse_enum<EngineKind>(o.engine);
  const double resolution = o.voxel.resolution > 0 ? o.voxel.resolution : default_resolution(a);
  o.dig.step = resolution;  // both engines sample the same radii
  o.dig.memory_budget = o.voxel.memory_budget;
  const auto start = std::chrono::steady_clock::now();
  ContactOptions contact;
  contact.progress = progress.counter("contacts", "pairs");
  const LiaisonGraph contacts = find_contacts(a, contact);
  VoxelOptions voxel = o.voxel;
  voxel.resolution = resolution;
  voxel.progress = progress.counter("voxels", "parts");
  if (kind == EngineKind::exact) progress.report({"exact engine"});
  const EngineSetup setup = make_engine(a, kind, voxel);
  print_warnings(setup.warnings);
  const GeometryEngine* engine = setup.engine.get();
  const auto dig_start = std::chrono::steady_clock::now();
  o.dig.progress = progress.counter("DIG", "rows");
  const Dig dig = compute_dig(a, contacts, *engine, o.dig);
  const auto end = std::chrono::steady_clock::now();
  progress.finish(std::to_string(dig.entries()) + " non-zero entries");
  if (!o.csv.empty()) write_dig_csv(o.csv, a, dig);
  if (o.report.quiet) return 0;

  std::printf("assembly   %s, %zu parts; engine %s, blocking %s, freedom from %s contacts\n", a.name.c_str(),
              a.parts.size(), enum_name(kind), enum_name(dig.measure), o.dig.base_only ? "base" : "all");
  std::printf("shells     every %.4g %s, %d directions per cone\n\n", dig.step, enum_name(a.units), dig.directions);
  const std::size_t n = a.parts.size();
  if (n <= 16) {
    std::printf("  %-16s", "w_ij (row blocked by column)");
    std::printf("\n  %-16s", "");
    for (std::size_t j = 0; j < n; ++j) std::printf(" %6zu", j);
    std::printf(" %7s\n", "tau");
    for (std::size_t i = 0; i < n; ++i) {
      std::printf("  %2zu %-13.13s", i, a.parts[i].name.c_str());
      for (std::size_t j = 0; j < n; ++j) std::printf(" %6.3f", dig.w(i, j));
      std::printf(" %7.3f  %s\n", dig.tau(i), enum_name(dig.freedom[i].type));
    }
  } else {
    std::printf("  %zu × %zu matrix (use --csv to see it); the most blocked parts:\n", n, n);
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return dig.tau(p) > dig.tau(q); });
    for (std::size_t k = 0; k < std::min<std::size_t>(10, n); ++k)
      std::printf("  %-20s tau %.3f  %s\n", a.parts[order[k]].name.c_str(), dig.tau(order[k]),
                  enum_name(dig.freedom[order[k]].type));
  }
  std::printf("\ntime       %.3f s (contacts and %s %.3f s, DIG %.3f s)\n",
              std::chrono::duration<double>(end - start).count(), kind == EngineKind::voxel ? "voxels" : "BVH",
              std::chrono::duration<double>(dig_start - start).count(),
              std::chrono::duration<double>(end - dig_start).count());
  return 0;
}

}  // namespace

void add_dig_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<DigCliOptions>();
  CLI::App* app = root.add_subcommand("dig", "Blocking fractions: the disassembly interference graph");
  add_assembly_argument(*app, options->assembly);
  add_engine_option(*app, options->engine);
  app->add_option("--blocking", options->blocking, "shell (the paper's, default) or swept")
      ->check(CLI::IsMember(enum_names<BlockingMeasure>()));
  app->add_option("--directions", options->dig.directions, "directions sampled per removal cone")
      ->check(CLI::Range(1, 100000));
  app->add_option("--freedom", options->freedom, "cones from contacts with all parts (default) or the base only")
      ->check(CLI::IsMember({"all", "base"}));
  app->add_option("--csv", options->csv, "write the matrix: a header of part names, then one row per part");
  add_voxel_options(*app, options->voxel);
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
