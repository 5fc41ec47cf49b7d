// blockplan init DIR [--units U] [--gravity X,Y,Z] [--rigid NAME=PARTS] [--force]: the assembly.json a directory of
// meshes implies, written beside them for the user to edit (names, poses, units, gravity).
// blockplan init MODEL.step [--out DIR]: the same for a STEP file, with a mesh per product.
#include <iostream>

#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {
namespace {

struct InitOptions {
  std::string dir;
  std::string out;
  std::string units = "mm";
  StepReadOptions step;
  std::string gravity = "0,0,-1";
  bool force = false;
  std::vector<RigidGroup> rigid;
  ReportOptions report;
};

}  // namespace

void add_init_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<InitOptions>();
  CLI::App* app =
      root.add_subcommand("init", "Write the assembly.json that a directory of meshes or a STEP file implies");
  app->add_option("DIR", options->dir, "a directory of .stl, .obj or .ply files, or a STEP file (.step, .stp)")
      ->required();
  app->add_option("--out", options->out,
                  "STEP: the directory to write assembly.json and meshes/ into (default: the file's stem, here)");
  app->add_option("--deflection", options->step.deflection,
                  "STEP: largest distance from a triangle to the true surface, mm (default: 0.1 % of each product's "
                  "bounding-box diagonal)")
      ->check(positive("length in mm"));
  app->add_option("--units", options->units, "units of the meshes (mm, cm, m)")
      ->check(CLI::IsMember(enum_names<Units>()));
  app->add_option("--gravity", options->gravity, "gravity, x,y,z (Y-up CAD exports: 0,-1,0)")->type_name("X,Y,Z");
  app->add_flag("--force", options->force, "replace an existing assembly.json");
  add_rigid_option(*app, options->rigid,
                   "groups of parts to plan as one, written as the manifest's \"rigid\" list, patterns resolved");
  add_report_options(*app, options->report);
  commands.push_back({app, [options] {
                        std::error_code ec;
                        std::filesystem::path file;
                        if (std::filesystem::is_regular_file(options->dir, ec)) {
                          const std::filesystem::path step = options->dir;
                          ProgressPrinter progress("blockplan init", options->report);
                          file = write_assembly_from_step(
                              step, options->out.empty() ? step.stem() : std::filesystem::path(options->out),
                              options->step, parse_vector(options->gravity, "--gravity"), options->force,
                              progress.sink(), options->rigid);
                          progress.finish(file.string());
                        } else {
                          file = write_manifest_for_directory(options->dir, parse_enum<Units>(options->units),
                                                              parse_vector(options->gravity, "--gravity"),
                                                              options->force, options->rigid);
                        }
                        if (!options->report.quiet) std::cout << "wrote " << file.string() << "\n";
                        return 0;
                      }});
}

}  // namespace blockplan::cli
