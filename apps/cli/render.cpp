// blockplan render ASSEMBLY plan.json --out DIR [--size WxH]: assembly.png, step-NN.png, exploded.png,
// tree.png (Graphviz) and dig.png (gnuplot).
// blockplan render-cone ASSEMBLY --part P --out FILE.png [--size WxH]: one part's removal cone and shells.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "blockplan/blocking.hpp"
#include "blockplan/error.hpp"
#include "blockplan/plan_pictures.hpp"
#include "blockplan/voxel.hpp"
#include "command.hpp"
#include "gnuplot.hpp"
#include "progress.hpp"
#include "virtual_display.hpp"

namespace blockplan::cli {
namespace {

constexpr std::size_t kHeatmapUpTo = 400;  ///< parts; beyond, a heatmap has more cells than pixels

RenderOptions parse_picture_size(const std::string& text) {
  const auto size = read_dimensions(text);
  BP_CHECK(size, usage, "--size must be WIDTHxHEIGHT in pixels, e.g. 1024x768 (got '" << text << "')");
  const auto [w, h] = *size;
  BP_CHECK(w >= 64 && h >= 64 && w <= 8192 && h <= 8192, usage,
           "--size " << text << " is out of range (64..8192 each way)");
  return {w, h};
}

std::string in_quotes(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\\\"") : std::string(1, c);
  return out + "\"";
}

/// The tree as plan.json has it, through Graphviz, scaled to fill the picture.
void write_tree_png(const PlanTree& tree, const std::filesystem::path& png, const RenderOptions& size) {
  std::ostringstream dot;
  dot << "digraph plan {\n  graph [dpi=96, size=\"" << size.width / 96.0 << "," << size.height / 96.0
      << "!\", ratio=fill, pad=0, margin=0, bgcolor=white];\n  node [shape=box, fontname=\"Helvetica\", "
         "fontsize=10];\n";
  for (std::size_t id = 0; id < tree.parts.size(); ++id) {
    std::string label;
    const auto& parts = tree.parts[id];
    for (std::size_t k = 0; k < parts.size() && k < 6; ++k) label += (k ? "\\n" : "") + parts[k];
    if (parts.size() > 6) label += "\\n… " + std::to_string(parts.size() - 6) + " more";
    dot << "  n" << id << " [label=" << in_quotes(label) << (parts.size() == 1 ? ", style=rounded" : "") << "];\n";
    for (int child : tree.jobs.children[id]) dot << "  n" << id << " -> n" << child << ";\n";
  }
  dot << "}\n";
  // the Graphviz source stays beside the picture, for other layouts and formats
  std::filesystem::path source = png;
  source.replace_extension(".dot");
  {
    std::ofstream out(source);
    out << dot.str();
    BP_CHECK(out.good(), input, "cannot write " << source.string());
  }
  const std::string command = "dot -Tpng -o " + in_quotes(png.string()) + " " + in_quotes(source.string()) + " 2>&1";
  BP_CHECK(std::system(command.c_str()) == 0, internal,
           "Graphviz's dot failed on " << source.string() << " (scripts/bootstrap installs graphviz)");
}

/// The whole assembly's DIG as the planner's first level computes it (freedom from base contacts),
/// on the exact engine, as a labelled heatmap.
void write_dig_png(const Assembly& a, const std::filesystem::path& png, const RenderOptions& size) {
  const LiaisonGraph graph = find_contacts(a);
  const auto engine = make_exact_engine(a);
  DigOptions d;
  d.base_only = true;
  d.directions = 128;
  d.step = default_resolution(a);
  const Dig dig = compute_dig(a, graph, *engine, d);
  std::ostringstream data;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    for (std::size_t j = 0; j < a.parts.size(); ++j) data << (j ? " " : "") << dig.w(i, j);
    data << "\n";
  }
  std::ostringstream script;
  script << "set terminal pngcairo size " << size.width << "," << size.height << " noenhanced\nset output '$PNG'\n"
         << "set title "
         << gnuplot_quoted("DIG of " + a.name + ": w_ij, row i blocked by column j (freedom from base contacts)")
         << "\n"
         << "set palette defined (0 'white', 0.25 '#fde0a0', 0.6 '#f08030', 1 '#900000')\nset cbrange [0:1]\n"
         << "set cblabel 'w_ij'\nset yrange [] reverse\nset xlabel 'blocking part j'\nset ylabel 'blocked part i'\n"
         << "set size ratio -1\nunset key\n";
  const bool labelled = a.parts.size() <= 40;
  if (labelled) {
    script << "set xtics rotate by 60 right font ',8' (";
    for (std::size_t k = 0; k < a.parts.size(); ++k)
      script << (k ? ", " : "") << gnuplot_tic_label(a.parts[k].name) << " " << k;
    script << ")\nset ytics font ',8' (";
    for (std::size_t k = 0; k < a.parts.size(); ++k)
      script << (k ? ", " : "") << gnuplot_tic_label(a.parts[k].name) << " " << k;
    script << ")\n";
  }
  script << "plot '$DATA' matrix with image";
  if (labelled && a.parts.size() <= 20)
    script << ", '$DATA' matrix using 1:2:($3 > 0 ? sprintf('%.2f', $3) : '') with labels font ',7'";
  script << "\n";
  plot_png(png, data.str(), script.str());
}

struct RenderCliOptions {
  std::string assembly, plan, out, size = "1024x768", part;
  LoadOptions load;
  ThreadOptions threads;
  ReportOptions report;
};

int run_render(const RenderCliOptions& o) {
  apply_threads(o.threads);
  const RenderOptions size = parse_picture_size(o.size);
  ProgressPrinter progress("blockplan render", o.report);
  const Assembly a = load_for_plan(o.assembly, o.plan, o.load, progress);
  const std::vector<PlanStep> steps = read_plan_steps(o.plan);
  const PlanTree tree = read_plan_tree_of(o.plan, a);
  const VirtualDisplay display(size.width, size.height);
  std::vector<std::filesystem::path> files = render_plan(a, steps, o.out, size, progress.sink());
  files.push_back(std::filesystem::path(o.out) / "tree.png");
  progress.report({"tree (Graphviz)"});
  write_tree_png(tree, files.back(), size);
  if (a.parts.size() <= kHeatmapUpTo) {
    files.push_back(std::filesystem::path(o.out) / "dig.png");
    progress.report({"DIG heatmap"});
    write_dig_png(a, files.back(), size);
  }
  progress.finish(std::to_string(files.size()) + " pictures");
  if (o.report.quiet) return 0;
  if (a.parts.size() > kHeatmapUpTo) {
    std::printf("dig.png    not drawn: %zu parts (a heatmap is drawn up to %zu)\n", a.parts.size(), kHeatmapUpTo);
  }
  std::printf("pictures   %zu in %s (%dx%d): assembly, %zu steps, exploded, tree%s\n", files.size(), o.out.c_str(),
              size.width, size.height, steps.size(), a.parts.size() <= kHeatmapUpTo ? ", dig" : "");
  return 0;
}

int run_render_cone(const RenderCliOptions& o) {
  apply_threads(o.threads);
  const RenderOptions size = parse_picture_size(o.size);
  ProgressPrinter progress("blockplan render-cone", o.report);
  const Assembly a = load_for_cli(o.assembly, o.load, progress);
  const int part = a.find_part(o.part);
  BP_CHECK(part >= 0, usage, o.assembly << ": no part named '" << o.part << "'");
  progress.report({"contacts"});
  const LiaisonGraph graph = find_contacts(a);
  progress.report({"exact engine"});
  const auto engine = make_exact_engine(a);
  progress.report({"cone and shells"});
  const Picture picture = cone_picture(a, graph, *engine, static_cast<std::size_t>(part));
  const VirtualDisplay display(size.width, size.height);
  render_picture(a, picture, o.out, size);
  progress.finish(o.out);
  if (o.report.quiet) return 0;
  for (const std::string& note : picture.notes) std::printf("%s\n", note.c_str());
  std::printf("picture    %s (%dx%d)\n", o.out.c_str(), size.width, size.height);
  return 0;
}

}  // namespace

void add_render_commands(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<RenderCliOptions>();
  CLI::App* app =
      root.add_subcommand("render", "Pictures of a plan: the assembly, every step, exploded, the tree, the DIG");
  add_assembly_argument(*app, options->assembly);
  app->add_option("PLAN", options->plan, "plan.json written by blockplan plan")->required();
  app->add_option("--out,-o", options->out, "directory for the PNG files (created)")->required();
  app->add_option("--size", options->size, "picture size in pixels, WIDTHxHEIGHT (default 1024x768)");
  finish_command(*app, commands, options, [](const auto& o) { return run_render(o); });

  auto cone = std::make_shared<RenderCliOptions>();
  CLI::App* cone_app =
      root.add_subcommand("render-cone", "Picture of one part's removal cone and shells (paper Figs. 1-3)");
  add_assembly_argument(*cone_app, cone->assembly);
  cone_app->add_option("--part", cone->part, "the part's name")->required();
  cone_app->add_option("--out,-o", cone->out, "the PNG file to write")->required();
  cone_app->add_option("--size", cone->size, "picture size in pixels, WIDTHxHEIGHT (default 1024x768)");
  add_load_options(*cone_app, cone->load);
  add_thread_options(*cone_app, cone->threads);
  add_report_options(*cone_app, cone->report);
  commands.push_back({cone_app, [cone] { return run_render_cone(*cone); }});
}

}  // namespace blockplan::cli
