// blockplan export ASSEMBLY plan.json --gltf plan.glb: the plan as binary glTF with its disassembly
// animation (gltf_export.hpp).
// blockplan view ASSEMBLY plan.json --out plan.html: one self-contained page that plays it in the
// browser (three.js, inlined at build time; viewer_page.hpp).
#include <cstdio>
#include <fstream>

#include "blockplan/error.hpp"
#include "blockplan/gltf_export.hpp"
#include "command.hpp"
#include "progress.hpp"
#include "viewer_page.hpp"

namespace blockplan::cli {
namespace {

std::string count(std::size_t n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); }

struct AnimateCliOptions {
  std::string assembly, plan, out;
  MotionOptions motion;
  LoadOptions load;
  ReportOptions report;
};

struct Animated {
  Assembly assembly;
  PlanTree tree;
  std::vector<PlanStep> steps;
  PlanMotion motion;
  GltfExport gltf;
};

Animated animate(const AnimateCliOptions& o, ProgressPrinter& progress) {
  Animated out;
  out.assembly = load_for_plan(o.assembly, o.plan, o.load, progress);
  out.steps = read_plan_steps(o.plan);
  out.tree = read_plan_tree_of(o.plan, out.assembly);
  progress.report({"motion"});
  try {
    out.motion = plan_motion(out.assembly, out.steps, out.tree, o.motion);
  } catch (Error& e) {
    throw e.with_file(o.plan);  // the plan does not fit the assembly, or itself: name the plan
  }
  progress.report({"glTF"});
  out.gltf = export_gltf(out.assembly, out.motion);
  return out;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  BP_CHECK(out.good(), input, "cannot write " << path);
}

int run_export(const AnimateCliOptions& o) {
  ProgressPrinter progress("blockplan export", o.report);
  const Animated a = animate(o, progress);
  write_file(o.out, a.gltf.glb);
  progress.finish(o.out);
  if (!o.report.quiet)
    std::printf("glTF       %s: %s (%s), %s, %s in %.0f s of animation (%s), %.1f MB\n", o.out.c_str(),
                count(a.assembly.parts.size(), "part").c_str(), count(a.gltf.geometries, "shape").c_str(),
                count(a.gltf.nodes, "node").c_str(), count(a.steps.size(), "step").c_str(), a.motion.duration,
                count(a.gltf.channels, "channel").c_str(), a.gltf.glb.size() / 1e6);
  return 0;
}

int run_view(const AnimateCliOptions& o) {
  ProgressPrinter progress("blockplan view", o.report);
  const Animated a = animate(o, progress);
  progress.report({"page"});
  write_file(o.out, viewer_page(a.assembly, a.tree, a.steps, a.motion, a.gltf));
  progress.finish(o.out);
  if (!o.report.quiet)
    std::printf("viewer     %s: %s, %s; open it in a browser (it needs no network)\n", o.out.c_str(),
                count(a.assembly.parts.size(), "part").c_str(), count(a.steps.size(), "step").c_str());
  return 0;
}

void add_common(CLI::App& app, AnimateCliOptions& o) {
  add_assembly_argument(app, o.assembly);
  app.add_option("PLAN", o.plan, "plan.json written by blockplan plan")->required();
  app.add_option("--seconds-per-step", o.motion.seconds_per_move, "how long each removal takes (default 1)")
      ->check(positive("number of seconds"));
  app.add_option("--seconds-per-turn", o.motion.seconds_per_turn,
                 "how long turning a subassembly over takes (default 1)")
      ->check(positive("number of seconds"));
  add_load_options(app, o.load);
  add_report_options(app, o.report);
}

}  // namespace

void add_animate_commands(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<AnimateCliOptions>();
  CLI::App* app = root.add_subcommand(
      "export", "The plan as binary glTF 2.0 (.glb): parts, tree, and the disassembly as an animation");
  add_common(*app, *options);
  app->add_option("-o,--out,--gltf", options->out, "the .glb file to write (--gltf: the same)")->required();
  commands.push_back({app, [options] { return run_export(*options); }});

  auto view = std::make_shared<AnimateCliOptions>();
  CLI::App* view_app = root.add_subcommand(
      "view", "One self-contained HTML page that plays the plan in a browser: steps, tree, animation");
  add_common(*view_app, *view);
  view_app->add_option("--out,-o", view->out, "the .html file to write")->required();
  commands.push_back({view_app, [view] { return run_view(*view); }});
}

}  // namespace blockplan::cli
