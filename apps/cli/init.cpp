// blockplan init DIR [--units U] [--gravity X,Y,Z] [--force]: the assembly.json a directory of
// meshes implies, written beside them for the user to edit (names, poses, units, gravity).
#include <iostream>

#include "command.hpp"

namespace blockplan::cli {
namespace {

struct InitOptions {
  std::string dir;
  std::string units = "mm";
  std::string gravity = "0,0,-1";
  bool force = false;
};

}  // namespace

void add_init_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<InitOptions>();
  CLI::App* app = root.add_subcommand("init", "Write the assembly.json that a directory of meshes implies");
  app->add_option("DIR", options->dir, "a directory of .stl, .obj or .ply files")->required();
  app->add_option("--units", options->units, "units of the meshes (mm, cm, m)")->check(CLI::IsMember({"mm", "cm", "m"}));
  app->add_option("--gravity", options->gravity, "gravity, x,y,z (Y-up CAD exports: 0,-1,0)")->type_name("X,Y,Z");
  app->add_flag("--force", options->force, "replace an existing assembly.json");
  commands.push_back({app, [options] {
                        const auto file = write_manifest_for_directory(options->dir, parse_units(options->units),
                                                                       parse_vector(options->gravity, "--gravity"),
                                                                       options->force);
                        std::cout << "wrote " << file.string() << "\n";
                        return 0;
                      }});
}

}  // namespace blockplan::cli
