// blockplan removable ASSEMBLY --parts a,b,... [--dir x,y,z] [--engine voxel|exact] [--json]: can this
// set of parts leave the rest in a straight line, along which direction, how far, or what stops it.
// Exit 0 when it can, 1 when it cannot (like grep), other codes for errors.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/voxel.hpp"
#include "command.hpp"
#include "progress.hpp"
#include "report_text.hpp"

namespace blockplan::cli {
namespace {

struct RemovableCliOptions {
  std::string assembly, engine = "voxel";
  std::vector<std::string> parts;
  std::vector<double> direction;
  bool json = false, no_reorient = false;
  LoadOptions load;
  VoxelOptions voxel;
  RemovalOptions removal;
  ThreadOptions threads;
  ReportOptions report;
};

nlohmann::json names(const Assembly& a, const std::vector<std::size_t>& parts) {
  nlohmann::json j = nlohmann::json::array();
  for (std::size_t p : parts) j.push_back(a.parts[p].name);
  return j;
}

int run(RemovableCliOptions o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan removable", o.report);
  const Assembly a = load_for_cli(o.assembly, o.load, progress);
  RemovalRequest request;
  std::vector<char> moving(a.parts.size(), 0);
  for (const std::string& name : o.parts) {
    const int p = a.find_part(name);
    BP_CHECK(p >= 0, usage, "no part called '" << name << "' in " << a.source.string());
    BP_CHECK(!moving[p], usage, "part '" << name << "' is named twice in --parts");
    moving[p] = 1;
    request.moving.push_back(static_cast<std::size_t>(p));
  }
  for (std::size_t p = 0; p < a.parts.size(); ++p)
    if (!moving[p]) request.reference.push_back(p);
  request.gravity = a.gravity;
  if (!o.direction.empty()) {
    const Eigen::Vector3d u(o.direction[0], o.direction[1], o.direction[2]);
    BP_CHECK(u.allFinite() && u.norm() > 0, usage, "--dir must be a non-zero vector");
    request.direction = u;
  }
  o.removal.reorient = !o.no_reorient;

  const EngineKind kind = parse_enum<EngineKind>(o.engine);
  const auto start = std::chrono::steady_clock::now();
  ContactOptions contact;
  contact.progress = progress.counter("contacts", "pairs");
  const LiaisonGraph graph = find_contacts(a, contact);
  VoxelOptions voxel = o.voxel;
  voxel.progress = progress.counter("voxels", "parts");
  if (kind == EngineKind::exact) progress.report({"exact engine"});
  const EngineSetup setup = make_engine(a, kind, voxel);
  print_warnings(setup.warnings);
  const auto check_start = std::chrono::steady_clock::now();
  progress.report({"sweeps"});
  const Removal r = check_removal(a, graph, *setup.engine, request, o.removal);
  const auto end = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(end - check_start).count();
  progress.finish(r.removable() ? "removable" : "not removable");
  if (o.report.quiet) return r.removable() ? 0 : 1;

  if (o.json) {
    nlohmann::json out{{"format", "blockplan-removable/1"},
                       {"assembly", a.name},
                       {"units", enum_name(a.units)},
                       {"engine", enum_name(kind)},
                       {"resolution", setup.engine->resolution()},
                       {"moving", names(a, request.moving)},
                       {"verdict", enum_name(r.verdict)},
                       {"removable", r.removable()},
                       {"freedom", freedom_json(r.freedom)},
                       {"gravity_before", vec(request.gravity.normalized())},
                       {"directions_tried", r.directions_tried},
                       {"seconds", seconds}};
    if (r.removable()) {
      out["direction"] = vec(r.direction);
      out["distance"] = r.distance;
      out["reoriented"] = r.reoriented;
      out["gravity"] = vec(r.gravity);
    }
    if (r.blocking_part >= 0) {
      out["blocking_part"] = a.parts[r.blocking_part].name;
      if (r.verdict == RemovalVerdict::blocked)
        out["blocked_direction"] = vec(r.direction), out["blocked_at"] = r.blocked_at;
    }
    if (!r.falling.empty()) {
      out["falling"] = names(a, r.falling);
      out["reaches_floor"] = std::isfinite(r.support_margin);
      if (std::isfinite(r.support_margin)) out["support_margin"] = r.support_margin;
    }
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%s\n", describe(a, request, r).c_str());
    std::printf("  freedom against the rest: %s\n", freedom_text(r.freedom).c_str());
    std::printf("  engine %s (resolution %.4g %s); %d sweeps in %.3f s; setup %.3f s\n", enum_name(kind),
                setup.engine->resolution(), enum_name(a.units), r.directions_tried, seconds,
                std::chrono::duration<double>(check_start - start).count());
  }
  return r.removable() ? 0 : 1;
}

}  // namespace

void add_removable_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<RemovableCliOptions>();
  CLI::App* app =
      root.add_subcommand("removable", "Can a set of parts leave the rest in a straight line? (exit 0: yes, 1: no)");
  add_assembly_argument(*app, options->assembly);
  app->add_option("--parts", options->parts, "the moving set, comma-separated part names")->required()->delimiter(',');
  app->add_option("--dir", options->direction, "try only this direction, x,y,z (any length)")
      ->delimiter(',')
      ->expected(3);
  add_engine_option(*app, options->engine);
  app->add_option("--directions", options->removal.directions,
                  "directions sampled from the set's freedom after its most-free axis")
      ->check(CLI::Range(0, 100000));
  app->add_flag("--no-reorient", options->no_reorient, "never turn the subassembly over when only the floor blocks");
  app->add_flag("--json", options->json, "machine-readable output");
  add_voxel_options(*app, options->voxel);
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
