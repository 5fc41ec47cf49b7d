#include "blockplan/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/part_set.hpp"
#include "rigid_join.hpp"
#include "stuck_cores.hpp"

namespace blockplan {
namespace {

using nlohmann::json;

/// Numbers as the data supports them: a fraction or a direction to 1e-9 (−0 and rounding dust print
/// as 0, so that equal plans print equal).
double fraction(double x) {
  const double r = std::round(x * 1e9) / 1e9;
  return r == 0 ? 0.0 : r;
}

json vec(const Eigen::Vector3d& v) { return {fraction(v.x()), fraction(v.y()), fraction(v.z())}; }

/// A length to a tenth of the model's contact tolerance, rounded down to a power of ten: the
/// digits below it are the arithmetic's, not the geometry's.
class LengthRounding {
 public:
  explicit LengthRounding(const Assembly& a)
      : scale_(std::pow(10.0, 1 - std::floor(std::log10(std::max(default_contact_tolerance(a), 1e-12))))) {}
  /// x·10^d rounded, over 10^d: for d ≥ 0 an exact integer, so the quotient reads back as the
  /// shortest decimal
  double operator()(double x) const {
    const double r = std::round(x * scale_) / scale_;
    return r == 0 ? 0.0 : r;
  }

 private:
  double scale_;
};

json names_json(const Assembly& a, const std::vector<std::size_t>& parts) {
  json j = json::array();
  for (std::size_t p : parts) j.push_back(a.parts[p].name);
  return j;
}

}  // namespace

namespace {

Eigen::Vector3d read_vector(const json& j, const std::string& what) {
  BP_CHECK(j.is_array() && j.size() == 3, input, what << " must be an array of 3 numbers");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    BP_CHECK(j[static_cast<std::size_t>(k)].is_number(), input, what << " must be an array of 3 numbers");
    v[k] = j[static_cast<std::size_t>(k)].get<double>();
  }
  BP_CHECK(v.allFinite() && v.norm() > 0, input, what << " must be a non-zero finite vector");
  return v;
}

/// The parts, and the groups the plan took as one part each or joined (so that verify, animate
/// and render join them too, and say why).
void add_parts(json& out, const Assembly& a, const Plan& plan) {
  json parts = json::array();
  for (const Part& p : a.parts) parts.push_back(p.name);
  out["parts"] = parts;
  if (!plan.slender.empty()) {
    json slender = json::array();
    for (std::size_t p : plan.slender) slender.push_back(a.parts[p].name);
    out["slender"] = slender;
  }
  json rigid = json::array();
  for (const Part& p : a.parts)
    if (!p.members.empty()) rigid.push_back({{"name", p.name}, {"parts", p.members}});
  if (!rigid.empty()) out["rigid"] = rigid;
  if (!plan.joined.empty()) {
    json joined = json::array();
    for (const JoinedUnit& u : plan.joined)
      joined.push_back({{"name", u.name}, {"parts", u.parts}, {"why", u.why}, {"evidence", u.evidence}});
    out["joined"] = joined;
  }
}

json tree_json(const Assembly& a, const Plan& plan) {
  json nodes = json::array();
  for (std::size_t id = 0; id < plan.nodes.size(); ++id) {
    const TreeNode& n = plan.nodes[id];
    json node{{"id", id},
              {"parts", names_json(a, n.parts)},
              {"parent", n.parent},
              {"children", n.children},
              {"kind", n.parent < 0  ? "root"
                       : n.remainder ? "remainder"
                                     : "removed"},
              {"gravity", vec(n.gravity)}};
    if (n.step >= 0) node["step"] = n.step, node["tau"] = fraction(n.tau);
    nodes.push_back(node);
  }
  return {{"root", 0}, {"nodes", nodes}};
}

/// The disassembly's steps, and the assembly sequence (their reverse, as joins).
void add_steps(json& out, const Assembly& a, const Plan& plan, const LengthRounding& length) {
  json steps = json::array();
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const RemovalStep& s = plan.steps[k];
    steps.push_back({{"index", k},
                     {"node", s.node},
                     {"parent", s.parent},
                     {"moving", names_json(a, s.moving)},
                     {"reference_size", s.reference_size},
                     {"direction", vec(s.direction)},
                     {"distance", length(s.distance)},
                     {"reoriented", s.reoriented},
                     {"held", s.held},
                     {"gravity_before", vec(s.gravity_before)},
                     {"gravity", vec(s.gravity)}});
  }
  out["steps"] = steps;
  json sequence = json::array();
  const std::vector<JoinTarget> targets = join_targets(plan);
  for (const RemovalStep* s : assembly_sequence(plan)) {
    const JoinTarget& onto = targets[static_cast<std::size_t>(s - plan.steps.data())];
    sequence.push_back({{"join", names_json(a, s->moving)},
                        {"onto", names_json(a, plan.nodes[static_cast<std::size_t>(onto.base_node)].parts)},
                        {"onto_parts", onto.parts},
                        {"along", vec(-s->direction)},
                        {"step", s - plan.steps.data()}});
  }
  out["sequence"] = sequence;
}

/// The DIGs of each level, and the line's makespan for 1, 2, ... robots.
void add_digs_and_schedule(json& out, const Assembly& a, const Plan& plan) {
  json digs = json::array();
  for (const LevelDigRecord& d : plan.digs_per_level) {
    json entries = json::array();
    for (const auto& [i, j, w] : d.entries) entries.push_back({a.parts[i].name, a.parts[j].name, fraction(w)});
    digs.push_back({{"node", d.node}, {"base", a.parts[d.base].name}, {"entries", entries}});
  }
  out["digs"] = digs;
  json schedule = json::array();
  const std::vector<int> makespans = line_makespans(job_tree(plan));
  for (std::size_t k = 0; k < makespans.size(); ++k) {
    const int m = makespans[k];
    schedule.push_back(
        {{"robots", k + 1}, {"makespan", m}, {"speedup", fraction(m > 0 ? double(makespans[0]) / m : 1.0)}});
  }
  out["schedule"] = schedule;
}

/// Timings, and how the sweeps were settled: that depends on the thread count (candidate directions
/// are swept a batch at a time, and a batch may sweep past the first free one), so it stands with
/// the timings.
json timings_json(const Plan& plan) {
  const SweepCounts& c = plan.sweeps;
  return {{"contacts_s", plan.timings.contacts},
          {"engine_s", plan.timings.engine},
          {"dig_s", plan.timings.dig},
          {"identify_s", plan.timings.identify},
          {"validate_s", plan.timings.validate},
          {"total_s", plan.timings.total},
          {"sweeps_remembered", plan.sweeps_remembered},
          {"sweeps_of_copies", plan.sweeps_of_copies},
          {"sweeps",
           {{"free_proposed", c.free_proposed},
            {"free_confirmed", c.free_confirmed},
            {"free_overturned", c.free_overturned},
            {"blocked_by_voxels", c.blocked_voxel},
            {"blocked_confirmed", c.blocked_confirmed},
            {"blocked_proven", c.blocked_proven},
            {"blocked_overturned", c.blocked_overturned},
            {"exact_at_once", c.exact_at_once}}}};
}

}  // namespace

std::string plan_json(const Assembly& a, const Plan& plan) {
  const LengthRounding length(a);
  json out{{"format", "blockplan-plan/2"},
           {"assembly", a.name},
           {"units", enum_name(a.units)},
           {"gravity", vec(a.gravity)},
           {"method", plan.method},
           {"engine", enum_name(plan.engine)},
           {"resolution", length(plan.resolution)}};
  add_parts(out, a, plan);
  out["tree"] = tree_json(a, plan);
  add_steps(out, a, plan, length);
  add_digs_and_schedule(out, a, plan);
  out["stats"] = {{"digs", plan.digs},
                  {"validations", plan.validations},
                  {"validations_reused", plan.validations_reused},
                  {"steps", plan.steps.size()}};
  out["timings"] = timings_json(plan);
  return out.dump(2) + "\n";
}

void write_plan_json(const std::filesystem::path& file, const Assembly& assembly, const Plan& plan) {
  write_file_atomically(file, plan_json(assembly, plan));
}

namespace {

/// A DOT label of names separated by \x1f (a byte no name holds): escaped, one name a line.
std::string dot_lines(const std::string& names) {
  std::string out;
  for (char c : dot_escaped(names)) out += c == '\x1f' ? std::string("\\n") : std::string(1, c);
  return out;
}

}  // namespace

void write_tree_dot(const std::filesystem::path& file, const Assembly& a, const Plan& plan) {
  std::ostringstream out;
  out << "digraph \"" << dot_escaped(a.name) << "\" {\n"
      << "  rankdir=TB;\n  node [shape=box, fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (std::size_t id = 0; id < plan.nodes.size(); ++id) {
    const TreeNode& n = plan.nodes[id];
    out << "  n" << id << " [label=\"" << dot_lines(part_names(a, n.parts, 8, "\x1f")) << "\""
        << (n.leaf()      ? ", style=rounded"
            : n.remainder ? ", style=dashed"
                          : ", style=bold")
        << "];\n";
  }
  for (std::size_t id = 0; id < plan.nodes.size(); ++id) {
    const TreeNode& n = plan.nodes[id];
    if (n.children.empty()) continue;
    for (int c : n.children) out << "  n" << id << " -> n" << c << " [arrowhead=none, color=gray50];\n";
    // each removed set points at the remainder it leaves, labelled with its direction
    const int remainder = n.children.back();
    for (int c : n.children) {
      const TreeNode& child = plan.nodes[static_cast<std::size_t>(c)];
      if (child.step < 0) continue;
      const RemovalStep& s = plan.steps[static_cast<std::size_t>(child.step)];
      out << "  n" << c << " -> n" << remainder << " [style=dashed, constraint=false, label=\""
          << direction_text(s.direction) << (s.reoriented ? " (turned)" : "") << "\"];\n";
    }
    out << "  { rank=same;";
    for (int c : n.children) out << " n" << c << ";";
    out << " }\n";
  }
  out << "}\n";
  write_file_atomically(file, out.str());
}

std::vector<PlanStep> plan_steps(const Assembly& a, const Plan& plan) {
  std::vector<PlanStep> steps;
  for (const RemovalStep& s : plan.steps) {
    PlanStep p;
    for (std::size_t i : s.moving) p.moving.push_back(a.parts[i].name);
    p.direction = s.direction;
    p.gravity = s.gravity;
    p.reoriented = s.reoriented;
    p.held = s.held;
    p.distance = s.distance;
    steps.push_back(std::move(p));
  }
  return steps;
}

JobTree job_tree(const Plan& plan) {
  JobTree t;
  for (const TreeNode& n : plan.nodes) t.children.push_back(n.children);
  return t;
}

namespace {
json read_plan_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  BP_CHECK(in.good(), input, "cannot read " << file.string());
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // parse errors, and numbers beyond a double (out_of_range)
    BP_FAIL(input, "not valid JSON: " << e.what());
  }
  BP_CHECK(j.is_object() && j.contains("format") && j["format"] == "blockplan-plan/2", input,
           "not a blockplan plan (\"format\" must be \"blockplan-plan/2\")");
  return j;
}
}  // namespace

PlanTree read_plan_tree(const std::filesystem::path& file) {
  try {
    const json j = read_plan_json(file);
    BP_CHECK(
        j.contains("tree") && j["tree"].is_object() && j["tree"].contains("nodes") && j["tree"]["nodes"].is_array(),
        input, "no tree.nodes array");
    PlanTree t;
    t.assembly = j.value("assembly", "");
    t.method = j.value("method", "");
    const json& nodes = j["tree"]["nodes"];
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const json& n = nodes[k];
      const std::string at = "tree.nodes[" + std::to_string(k) + "]";
      BP_CHECK(n.is_object() && n.contains("children") && n["children"].is_array() && n.contains("parts") &&
                   n["parts"].is_array(),
               input, at << " needs children and parts arrays");
      std::vector<int> children;
      for (const json& c : n["children"]) {
        BP_CHECK(c.is_number_integer() && c.get<long long>() > 0 &&
                     c.get<long long>() < static_cast<long long>(nodes.size()),
                 input, at << ".children must hold node ids of this tree");
        children.push_back(c.get<int>());
      }
      std::vector<std::string> parts;
      for (const json& p : n["parts"]) {
        BP_CHECK(p.is_string(), input, at << ".parts must hold part names");
        parts.push_back(p.get<std::string>());
      }
      t.jobs.children.push_back(std::move(children));
      t.parts.push_back(std::move(parts));
    }
    BP_CHECK(!t.jobs.children.empty(), input, "the tree has no nodes");
    return t;
  } catch (Error& e) {
    throw e.with_file(file.string());
  }
}

std::vector<RigidGroup> read_plan_rigid_groups(const std::filesystem::path& file) {
  try {
    const json j = read_plan_json(file);
    if (!j.contains("rigid")) return {};
    return detail::parse_rigid_groups(j["rigid"], file.string(), "rigid");
  } catch (Error& e) {
    throw e.with_file(file.string());
  }
}

std::vector<JoinedUnit> read_plan_joined(const std::filesystem::path& file) {
  try {
    const json j = read_plan_json(file);
    std::vector<JoinedUnit> out;
    if (!j.contains("joined")) return out;
    BP_CHECK(j["joined"].is_array(), input, "\"joined\" must be a list");
    for (std::size_t k = 0; k < j["joined"].size(); ++k) {
      const json& u = j["joined"][k];
      const std::string at = "joined[" + std::to_string(k) + "]";
      BP_CHECK(u.is_object() && u.contains("name") && u["name"].is_string() && u.contains("parts") &&
                   u["parts"].is_array() && u.value("why", json()).is_string() &&
                   u.value("evidence", json()).is_string(),
               input, at << " must have a name, parts, why and evidence");
      JoinedUnit unit{u["name"].get<std::string>(), {}, u["why"].get<std::string>(), u["evidence"].get<std::string>()};
      for (const json& p : u["parts"]) {
        BP_CHECK(p.is_string(), input, at << ".parts must hold part names");
        unit.parts.push_back(p.get<std::string>());
      }
      out.push_back(std::move(unit));
    }
    return out;
  } catch (Error& e) {
    throw e.with_file(file.string());
  }
}

std::vector<PlanStep> read_plan_steps(const std::filesystem::path& file) {
  try {
    const json j = read_plan_json(file);
    BP_CHECK(j.contains("steps") && j["steps"].is_array(), input, "no \"steps\" array");
    std::vector<PlanStep> steps;
    for (std::size_t k = 0; k < j["steps"].size(); ++k) {
      const json& s = j["steps"][k];
      const std::string at = "steps[" + std::to_string(k) + "]";
      BP_CHECK(s.is_object(), input, at << " must be an object");
      PlanStep step;
      BP_CHECK(s.contains("moving") && s["moving"].is_array() && !s["moving"].empty(), input,
               at << ".moving must be a non-empty array of part names");
      for (const json& name : s["moving"]) {
        BP_CHECK(name.is_string(), input, at << ".moving must hold part names");
        step.moving.push_back(name.get<std::string>());
      }
      BP_CHECK(s.contains("direction") && s.contains("gravity"), input, at << " needs direction and gravity");
      step.direction = read_vector(s["direction"], at + ".direction").normalized();
      step.gravity = read_vector(s["gravity"], at + ".gravity").normalized();
      BP_CHECK(s.contains("reoriented") && s["reoriented"].is_boolean(), input,
               at << ".reoriented must be true or false");
      step.reoriented = s["reoriented"].get<bool>();
      if (s.contains("held")) {
        BP_CHECK(s["held"].is_boolean(), input, at << ".held must be true or false");
        step.held = s["held"].get<bool>();
      }
      if (s.contains("distance")) {
        BP_CHECK(s["distance"].is_number() && s["distance"].get<double>() >= 0, input,
                 at << ".distance must be a number ≥ 0");
        step.distance = s["distance"].get<double>();
      }
      steps.push_back(std::move(step));
    }
    return steps;
  } catch (Error& e) {
    throw e.with_file(file.string());
  }
}

}  // namespace blockplan
