// blockplan voxelize ASSEMBLY [--resolution R] --out DIR: octrees per part and a coloured scene.
#include <chrono>
#include <cstdio>

#include "blockplan/voxel.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct VoxelizeOptions {
  std::string assembly, out;
  LoadOptions load;
  VoxelOptions voxel;
  ThreadOptions threads;
  ReportOptions report;
};

int run(const VoxelizeOptions& o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan voxelize", o.report);
  const Assembly a = load_for_cli(o.assembly, o.load, progress);
  VoxelOptions voxel = o.voxel;
  voxel.progress = progress.counter("voxels", "parts");
  const auto start = std::chrono::steady_clock::now();
  const VoxelScene scene = voxelize(a, voxel);
  progress.finish(std::to_string(scene.voxel_count()) + " voxels");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_warnings(scene.warnings);
  const auto files = write_octrees(scene, a, o.out);
  if (o.report.quiet) return 0;

  const char* u = enum_name(a.units);
  std::printf("assembly   %s, %zu parts\n", a.name.c_str(), a.parts.size());
  std::printf("resolution %.6g %s\n", scene.resolution, u);
  // the .bt files and scene.ot hold model coordinates minus this (+ 0.0: no "-0")
  std::printf("origin     (%.6g, %.6g, %.6g) %s: the octrees' coordinates are relative to it\n\n",
              scene.origin.x() + 0.0, scene.origin.y() + 0.0, scene.origin.z() + 0.0, u);
  std::printf("  %-3s %-20s %10s %13s %13s %9s\n", "#", "name", "voxels", "voxel vol", "mesh vol", "error");
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const PartVoxels& p = scene.parts[i];
    std::printf("  %-3zu %-20s %10zu %13.6g %13.6g %+8.2f%%%s\n", i, a.parts[i].name.c_str(), p.voxel_count,
                p.voxel_volume, p.mesh_volume, 100 * p.relative_error(), scene.slender[i] ? "  slender" : "");
  }
  std::printf("\nvoxels     %zu in %.3f s; octrees hold %.1f MiB\n", scene.voxel_count(), seconds,
              scene.memory_bytes() / 1048576.0);
  const VoxelGridStats grid = scene.grid_stats();
  std::printf("grid       %zu bricks of %d³ hold parts: %zu filled by one part, %zu packed, %zu whole; %.1f MiB\n",
              grid.bricks, grid.brick, grid.uniform, grid.packed, grid.bricks - grid.uniform - grid.packed,
              grid.memory_bytes / 1048576.0);
  if (scene.slender_count())
    std::printf(
        "slender    %zu parts under %g x %g voxels across: the voxel engine's rays cross them on their meshes\n",
        scene.slender_count(), o.voxel.slender_cells, o.voxel.slender_cells);
  std::printf("wrote      %zu part octrees (.bt) and scene.ot to %s\n", files.size() - 1, o.out.c_str());
  return 0;
}

}  // namespace

void add_voxelize_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<VoxelizeOptions>();
  CLI::App* app = root.add_subcommand("voxelize", "Voxelise every part into OctoMap octrees");
  add_assembly_argument(*app, options->assembly);
  app->add_option("--out,-o", options->out, "output directory for <part>.bt and scene.ot")->required();
  add_voxel_options(*app, options->voxel);
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
