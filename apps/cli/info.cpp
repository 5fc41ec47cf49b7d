// blockplan info ASSEMBLY [--json]: what the assembly holds and what validation found.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace blockplan::cli {
namespace {

struct InfoOptions {
  std::string assembly;
  bool json = false;
  LoadOptions load;
  ThreadOptions threads;
};

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void print_json(const Assembly& a) {
  nlohmann::json out;
  out["format"] = "blockplan-info/1";
  out["name"] = a.name;
  out["source"] = a.source.string();
  out["units"] = units_name(a.units);
  out["gravity"] = vec(a.gravity);
  out["bounds"] = {{"min", vec(a.bounds().min())}, {"max", vec(a.bounds().max())}};
  for (const Part& p : a.parts) {
    out["parts"].push_back({{"name", p.name},
                            {"mesh", p.mesh_file.string()},
                            {"vertices", p.mesh.vertex_count()},
                            {"triangles", p.mesh.triangle_count()},
                            {"shells", p.repair.shells},
                            {"volume", p.mass.volume},
                            {"area", p.mass.area},
                            {"centroid", vec(p.mass.centroid)},
                            {"bounds", {{"min", vec(p.mass.bounds.min())}, {"max", vec(p.mass.bounds.max())}}}});
  }
  out["warnings"] = nlohmann::json::array();
  for (const Warning& w : a.warnings)
    out["warnings"].push_back({{"file", w.file}, {"part", w.part}, {"message", w.message}});
  out["valid"] = true;
  std::cout << out.dump(2) << "\n";
}

void print_text(const Assembly& a) {
  const char* u = units_name(a.units);
  const Box3 b = a.bounds();
  std::printf("assembly   %s  (%s)\n", a.name.c_str(), a.source.string().c_str());
  std::printf("units      %s    gravity (%g, %g, %g)\n", u, a.gravity.x(), a.gravity.y(), a.gravity.z());
  std::printf("bounds     (%g, %g, %g) .. (%g, %g, %g)  diagonal %.4g %s\n", b.min().x(), b.min().y(),
              b.min().z(), b.max().x(), b.max().y(), b.max().z(), b.diagonal().norm(), u);
  std::printf("parts      %zu\n\n", a.parts.size());
  std::printf("  %-3s %-20s %9s %13s %12s   %-28s %s\n", "#", "name", "triangles", "volume", "area",
              "centroid", "size");
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const Part& p = a.parts[i];
    const Eigen::Vector3d c = p.mass.centroid, s = p.mass.bounds.sizes();
    char centroid[64], size[64];
    std::snprintf(centroid, sizeof centroid, "(%.4g, %.4g, %.4g)", c.x(), c.y(), c.z());
    std::snprintf(size, sizeof size, "%.4g x %.4g x %.4g", s.x(), s.y(), s.z());
    std::printf("  %-3zu %-20s %9ld %13.6g %12.6g   %-28s %s\n", i, p.name.c_str(),
                static_cast<long>(p.mesh.triangle_count()), p.mass.volume, p.mass.area, centroid, size);
  }
  std::printf("\n  volume in %s^3, area in %s^2, lengths in %s\n", u, u, u);
  std::printf("validation ok: closed, oriented meshes; no overlaps beyond tolerance; %zu warning%s\n",
              a.warnings.size(), a.warnings.size() == 1 ? "" : "s");
}

}  // namespace

void add_info_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* app = root.add_subcommand("info", "Load and validate an assembly; list its parts");
  add_assembly_argument(*app, options->assembly);
  app->add_flag("--json", options->json, "machine-readable output");
  add_load_options(*app, options->load);
  add_thread_options(*app, options->threads);
  commands.push_back({app, [options] {
                        apply_threads(options->threads);
                        const Assembly a = load_for_cli(options->assembly, options->load);
                        options->json ? print_json(a) : print_text(a);
                        return 0;
                      }});
}

}  // namespace blockplan::cli
