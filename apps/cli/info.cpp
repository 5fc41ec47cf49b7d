// blockplan info ASSEMBLY [--json]: what the assembly holds and what validation found — every
// repair, every joint and every fault of every part, before exit 3 if anything is refused.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "progress.hpp"
#include "report_text.hpp"

namespace blockplan::cli {
namespace {

struct InfoOptions {
  std::string assembly;
  bool json = false;
  LoadOptions load;
  ThreadOptions threads;
  ReportOptions report;  // loading is the work here: --quiet leaves the exit code to say if it is valid
};

nlohmann::json records(const std::vector<Finding>& findings) {
  nlohmann::json out = nlohmann::json::array();
  for (const Finding& f : findings)
    out.push_back(
        {{"file", f.file}, {"part", f.part}, {"kind", f.kind}, {"message", f.message}, {"numbers", f.numbers}});
  return out;
}

void print_json(const Assembly& a) {
  nlohmann::json out;
  out["format"] = "blockplan-info/2";
  out["name"] = a.name;
  out["source"] = a.source.string();
  out["units"] = enum_name(a.units);
  out["gravity"] = vec(a.gravity);
  const Box3 bounds = a.bounds();
  if (!bounds.isEmpty()) out["bounds"] = {{"min", vec(bounds.min())}, {"max", vec(bounds.max())}};
  out["parts"] = nlohmann::json::array();
  for (const Part& p : a.parts) {
    const Eigen::Quaterniond& q = p.pose.rotation;
    nlohmann::json part = {
        {"name", p.name},
        {"mesh", p.mesh_file.string()},
        {"pose", {{"translation", vec(p.pose.translation)}, {"rotation_xyzw", {q.x(), q.y(), q.z(), q.w()}}}}};
    if (p.mass.volume > 0)
      part.update({{"vertices", p.mesh.vertex_count()},
                   {"triangles", p.mesh.triangle_count()},
                   {"shells", p.repair.shells},
                   {"volume", p.mass.volume},
                   {"area", p.mass.area},
                   {"centroid", vec(p.mass.centroid)},
                   {"bounds", {{"min", vec(p.mass.bounds.min())}, {"max", vec(p.mass.bounds.max())}}}});
    if (!p.members.empty()) part["members"] = p.members;
    out["parts"].push_back(part);
  }
  out["joints"] = nlohmann::json::array();
  for (const Joint& j : a.joints)
    out["joints"].push_back({{"a", a.parts[j.a].name},
                             {"b", a.parts[j.b].name},
                             {"kind", enum_name(j.kind)},
                             {"axis", vec(j.axis)},
                             {"point", vec(j.point)},
                             {"volume", j.volume},
                             {"area", j.area},
                             {"depth", j.depth}});
  if (!a.step_tree.empty()) {
    out["step"] = {{"file_units", a.step_file_units}, {"tree", nlohmann::json::array()}};
    for (const StepNode& node : a.step_tree) {
      nlohmann::json item = {{"name", node.name}, {"product", node.product}, {"parent", node.parent}};
      if (node.part >= 0) item["part"] = a.parts[static_cast<std::size_t>(node.part)].name;
      if (!node.skipped.empty()) item["skipped"] = node.skipped;
      out["step"]["tree"].push_back(item);
    }
  }
  out["warnings"] = records(a.warnings);
  out["faults"] = records(a.faults);
  out["valid"] = a.faults.empty();
  std::cout << out.dump(2) << "\n";
}

/// The STEP instance tree, indented, each solid with the part it became.
void print_step_tree(const Assembly& a) {
  std::vector<int> depth(a.step_tree.size(), 0);
  std::size_t skipped = 0;
  std::printf("\nSTEP tree  (file units %s, read as mm)\n",
              a.step_file_units.empty() ? "not stated" : a.step_file_units.c_str());
  for (std::size_t i = 0; i < a.step_tree.size(); ++i) {
    const StepNode& node = a.step_tree[i];
    if (node.parent >= 0) depth[i] = depth[static_cast<std::size_t>(node.parent)] + 1;
    std::string line(static_cast<std::size_t>(2 + 2 * depth[i]), ' ');
    line += node.name;
    if (node.name != node.product && node.name.rfind("solid_", 0) != 0) line += "  (" + node.product + ")";
    if (node.part >= 0) line += "  -> part " + std::to_string(node.part);
    if (!node.skipped.empty()) {
      line += "  skipped: " + node.skipped;
      ++skipped;
    }
    std::printf("%s\n", line.c_str());
  }
  if (skipped > 0) std::printf("  %zu shape%s skipped (no solid)\n", skipped, skipped == 1 ? "" : "s");
}

void print_findings(const char* label, const std::vector<Finding>& findings) {
  // part by part: the assembly's own findings first, then each part's in part order
  std::string current = "\x01";
  for (const Finding& f : findings) {
    if (f.part != current) {
      current = f.part;
      std::printf("  %s\n", f.part.empty() ? "(assembly)" : ("part '" + f.part + "'").c_str());
    }
    std::printf("    %-8s %-14s %s\n", label, f.kind.c_str(), f.message.c_str());
  }
}

void print_text(const Assembly& a) {
  const char* u = enum_name(a.units);
  const Box3 b = a.bounds();
  std::printf("assembly   %s  (%s)\n", a.name.c_str(), a.source.string().c_str());
  std::printf("units      %s    gravity (%g, %g, %g)\n", u, a.gravity.x(), a.gravity.y(), a.gravity.z());
  if (!b.isEmpty())
    std::printf("bounds     (%g, %g, %g) .. (%g, %g, %g)  diagonal %.4g %s\n", b.min().x(), b.min().y(), b.min().z(),
                b.max().x(), b.max().y(), b.max().z(), b.diagonal().norm(), u);
  std::printf("parts      %zu\n\n", a.parts.size());
  std::printf("  %-3s %-20s %9s %13s %12s   %-28s %s\n", "#", "name", "triangles", "volume", "area", "centroid",
              "size");
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const Part& p = a.parts[i];
    if (!(p.mass.volume > 0)) {
      std::printf("  %-3zu %-20s %9s\n", i, p.name.c_str(), "refused");
      continue;
    }
    const Eigen::Vector3d c = p.mass.centroid, s = p.mass.bounds.sizes();
    char centroid[64], size[64];
    std::snprintf(centroid, sizeof centroid, "(%.4g, %.4g, %.4g)", c.x(), c.y(), c.z());
    std::snprintf(size, sizeof size, "%.4g x %.4g x %.4g", s.x(), s.y(), s.z());
    std::printf("  %-3zu %-20s %9ld %13.6g %12.6g   %-28s %s\n", i, p.name.c_str(),
                static_cast<long>(p.mesh.triangle_count()), p.mass.volume, p.mass.area, centroid, size);
  }
  std::printf("\n  volume in %s^3, area in %s^2, lengths in %s\n", u, u, u);
  if (!a.step_tree.empty()) print_step_tree(a);
  std::size_t groups = 0;
  for (const Part& p : a.parts) groups += p.members.empty() ? 0 : 1;
  if (groups > 0) {
    std::printf("\nrigid      %zu group%s, each planned as one part\n", groups, groups == 1 ? "" : "s");
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      if (a.parts[i].members.empty()) continue;
      std::printf("  %-3zu %s: %zu parts\n", i, a.parts[i].name.c_str(), a.parts[i].members.size());
      for (const std::string& m : a.parts[i].members) std::printf("        %s\n", m.c_str());
    }
  }
  if (!a.joints.empty()) {
    std::printf("\njoints     %zu (interference fits, planned as fastened joints)\n", a.joints.size());
    for (const Joint& j : a.joints)
      std::printf("  %-10s %s + %s  %s (%.4g, %.4g, %.4g) through (%.4g, %.4g, %.4g)  %.4g %s^3, %.3g %s deep\n",
                  enum_name(j.kind), a.parts[j.a].name.c_str(), a.parts[j.b].name.c_str(),
                  j.kind == JointKind::planar ? "normal" : "axis", j.axis.x(), j.axis.y(), j.axis.z(), j.point.x(),
                  j.point.y(), j.point.z(), j.volume, u, j.depth, u);
  }
  if (!a.warnings.empty() || !a.faults.empty()) std::printf("\nfindings\n");
  print_findings("refused", a.faults);
  print_findings("warning", a.warnings);
  if (a.faults.empty())
    std::printf("\nvalidation ok: closed, oriented meshes; overlaps within tolerance or fits; %zu warning%s\n",
                a.warnings.size(), a.warnings.size() == 1 ? "" : "s");
  else
    std::printf("\nvalidation failed: %zu fault%s (listed above), %zu warning%s\n", a.faults.size(),
                a.faults.size() == 1 ? "" : "s", a.warnings.size(), a.warnings.size() == 1 ? "" : "s");
  std::fflush(stdout);
}

}  // namespace

void add_info_command(CLI::App& root, Commands& commands) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* app =
      root.add_subcommand("info", "Load and validate an assembly; list its parts, joints, repairs and faults");
  add_assembly_argument(*app, options->assembly);
  app->add_flag("--json", options->json, "machine-readable output (\"format\": \"blockplan-info/2\")");
  add_load_options(*app, options->load);
  add_thread_options(*app, options->threads);
  add_report_options(*app, options->report);
  commands.push_back({app, [options] {
                        apply_threads(options->threads);
                        // listing what loading found is this command's job
                        if (!options->report.quiet) set_warning_display(WarningDisplay::full);
                        const Assembly a = load_with_faults(options->assembly, options->load);
                        if (!options->report.quiet) options->json ? print_json(a) : print_text(a);
                        refuse_faults(a);
                        return 0;
                      }});
}

}  // namespace blockplan::cli
