// blockplan contacts ASSEMBLY [--json] [--dot FILE]: the liaison graph and each part's freedom.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/freedom.hpp"
#include "blockplan/report.hpp"
#include "command.hpp"
#include "progress.hpp"
#include "report_text.hpp"

namespace blockplan::cli {
namespace {

struct ContactsOptions {
  std::string assembly, dot;
  bool json = false;
  LoadOptions load;
  ContactOptions contact;
  ThreadOptions threads;
  ReportOptions report;
};

void write_dot(const std::string& file, const Assembly& a, const LiaisonGraph& g) {
  std::ofstream out(file);
  BP_CHECK(out.good(), input, "cannot write " << file);
  out << "graph \"" << a.name << "\" {\n  node [shape=box, style=rounded];\n";
  for (std::size_t i = 0; i < a.parts.size(); ++i) out << "  p" << i << " [label=\"" << a.parts[i].name << "\"];\n";
  for (const Contact& c : g.contacts) {
    char label[64];
    std::snprintf(label, sizeof label, "%.4g", c.area);
    out << "  p" << c.a << " -- p" << c.b << " [label=\"" << label << "\"];\n";
  }
  out << "}\n";
}

int run(ContactsOptions o) {
  apply_threads(o.threads);
  ProgressPrinter progress("blockplan contacts", o.report);
  const Assembly a = load_for_cli(o.assembly, o.load, progress);
  o.contact.progress = progress.counter("contacts", "pairs");
  const LiaisonGraph g = find_contacts(a, o.contact);
  const std::size_t base = a.base_part();
  std::vector<Freedom> all_others, base_only;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    std::vector<std::size_t> rest;
    for (std::size_t j = 0; j < a.parts.size(); ++j)
      if (j != i) rest.push_back(j);
    all_others.push_back(local_freedom(constraint_normals(g, {i}, rest)));
    base_only.push_back(i == base ? Freedom{}
                                  : local_freedom(constraint_normals(g, {i}, std::vector<std::size_t>{base})));
    progress.report({"freedom", i + 1, a.parts.size(), "parts"});
  }
  progress.finish(std::to_string(g.contacts.size()) + " contacts");
  if (!o.dot.empty()) write_dot(o.dot, a, g);
  if (o.report.quiet) return 0;
  if (o.json) {
    nlohmann::json out{{"format", "blockplan-contacts/1"},
                       {"assembly", a.name},
                       {"units", enum_name(a.units)},
                       {"distance_tolerance", g.distance_tolerance},
                       {"base", a.parts[base].name}};
    out["contacts"] = nlohmann::json::array();
    for (const Contact& c : g.contacts) {
      nlohmann::json normals = nlohmann::json::array();
      for (const auto& n : c.normals) normals.push_back({{"direction", vec(n.direction)}, {"area", n.area}});
      nlohmann::json contact{
          {"a", a.parts[c.a].name}, {"b", a.parts[c.b].name}, {"area", c.area}, {"normals_a_to_b", normals}};
      if (!c.slide_axis.isZero()) contact["slide_axis"] = vec(c.slide_axis);
      out["contacts"].push_back(contact);
    }
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      nlohmann::json p{{"name", a.parts[i].name}, {"freedom", freedom_json(all_others[i])}};
      if (i != base) p["freedom_base_only"] = freedom_json(base_only[i]);
      out["parts"].push_back(p);
    }
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  const char* u = enum_name(a.units);
  std::printf("assembly   %s, %zu parts, %zu contacts (tolerance %.3g %s)\n\n", a.name.c_str(), a.parts.size(),
              g.contacts.size(), g.distance_tolerance, u);
  std::printf("  %-18s %-18s %12s %8s  %s\n", "part a", "part b", "area", "normals", "slides along");
  for (const Contact& c : g.contacts)
    std::printf("  %-18s %-18s %12.5g %8zu  %s\n", a.parts[c.a].name.c_str(), a.parts[c.b].name.c_str(), c.area,
                c.normals.size(), c.slide_axis.isZero() ? "" : direction_text(c.slide_axis).c_str());
  std::printf("\n  area in %s^2; freedom w.r.t. all other parts | w.r.t. the base '%s' only\n", u,
              a.parts[base].name.c_str());
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    std::printf("  %-18s %-46s | %s\n", a.parts[i].name.c_str(), freedom_text(all_others[i]).c_str(),
                i == base ? "(base)" : freedom_text(base_only[i]).c_str());
  return 0;
}

}  // namespace

void add_contacts_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<ContactsOptions>();
  CLI::App* app = root.add_subcommand("contacts", "Liaison graph and each part's local freedom (removal cone)");
  add_assembly_argument(*app, options->assembly);
  app->add_flag("--json", options->json, "machine-readable output");
  app->add_option("--dot", options->dot, "write the liaison graph for Graphviz");
  app->add_option("--contact-tolerance", options->contact.distance_tolerance,
                  "largest surface distance that counts as touching, model units (default: 5e-4 of the diagonal)")
      ->check(positive("length in model units"));
  app->add_option("--cluster-angle", options->contact.cluster_angle_deg,
                  "normals within this many degrees form one cluster")
      ->check(CLI::Range(0.01, 45.0));
  finish_command(*app, commands, options, [](const auto& o) { return run(o); });
}

}  // namespace blockplan::cli
