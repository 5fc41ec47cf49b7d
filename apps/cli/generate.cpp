// blockplan generate KIND --parts N --seed S --out DIR: a large assembly with a known disassembly,
// or (KIND random) the small random assembly of the property test's seed S, to reproduce a failure,
// or (KIND tiled --unit ASSEMBLY --grid NxM) copies of a real assembly side by side.
#include <chrono>
#include <cstdio>

#include "blockplan/error.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/random_assembly.hpp"
#include "blockplan/tiling.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct GenerateOptions {
  std::string kind, out, unit, grid = "2x2";
  int parts = 100;
  std::uint64_t seed = 1;
  double gap = -1;
  LoadOptions load;
  ReportOptions report;
};

int run_tiled(const GenerateOptions& o) {
  if (o.unit.empty()) throw Error(ErrorCategory::usage, "generate tiled needs --unit ASSEMBLY");
  TilingRequest request;
  request.unit = o.unit;
  request.load = o.load;
  std::tie(request.rows, request.columns) = parse_grid(o.grid);
  request.gap = o.gap;
  ProgressPrinter progress("blockplan generate", o.report);
  const auto file = write_tiling(o.out, request, progress.sink());
  progress.finish(o.grid + " copies");
  if (o.report.quiet) return 0;
  std::printf("%s: %d x %d copies of %s, each part's mesh written once\n", file.string().c_str(), request.rows,
              request.columns, o.unit.c_str());
  return 0;
}

int run_random(const GenerateOptions& o) {
  const RandomAssembly r = random_assembly(o.seed);
  const auto file = write_case(o.out, r.assembly);
  if (o.report.quiet) return 0;
  std::printf("%s: %s\n", file.string().c_str(), r.assembly.description.c_str());
  return 0;
}

int run(const GenerateOptions& o) {
  if (o.kind == "random") return run_random(o);
  if (o.kind == "tiled") return run_tiled(o);
  GenerateRequest request;
  request.kind = parse_enum<GeneratedKind>(o.kind);
  request.parts = o.parts;
  request.seed = o.seed;
  ProgressPrinter progress("blockplan generate", o.report);
  const auto start = std::chrono::steady_clock::now();
  progress.report({"generating"});
  const Case c = generate(request);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto file = write_case(o.out, c, progress.sink());
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish(std::to_string(c.parts.size()) + " parts");
  if (o.report.quiet) return 0;
  std::printf("%s: %zu parts (asked %d), %zu designed contacts\n", file.string().c_str(), c.parts.size(), o.parts,
              c.liaisons.size());
  std::printf("generated in %.3f s, written in %.3f s\n", build_s, total_s - build_s);
  return 0;
}

}  // namespace

void add_generate_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* app = root.add_subcommand("generate", "Generate a large assembly with a known disassembly");
  app->add_option("KIND", options->kind,
                  "module-grid, tower, bricks or frame (cube cells sharing beams); random: the 1-8 part assembly of "
                  "the property test's seed (--parts does not apply); tiled: --grid copies of --unit side by side")
      ->required()
      ->check(CLI::IsMember([] {
        std::vector<std::string> kinds = enum_names<GeneratedKind>();
        kinds.push_back("random");
        kinds.push_back("tiled");
        return kinds;
      }()));
  app->add_option("--parts,-n", options->parts, "part count, 10..10000 (the result is within 10%)")
      ->check(CLI::Range(10, 10000));
  app->add_option("--seed,-s", options->seed, "random seed: the same seed gives the same assembly");
  app->add_option("--out,-o", options->out, "output directory (assembly.json + meshes/)")->required();
  app->add_option("--unit", options->unit,
                  "tiled: the assembly to copy (assembly.json, a directory holding one, a directory of meshes, or a "
                  "STEP file)");
  app->add_option("--grid", options->grid, "tiled: ROWSxCOLUMNS copies on the floor (default 2x2)");
  app->add_option("--gap", options->gap,
                  "tiled: space between neighbouring copies, model units (default: a tenth of the unit's larger "
                  "extent on the floor)")
      ->check(CLI::NonNegativeNumber);
  add_load_options(*app, options->load);
  add_report_options(*app, options->report);
  commands.push_back({app, [options] { return run(*options); }});
}

}  // namespace blockplan::cli
