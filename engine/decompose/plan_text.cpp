// The plan as a person reads it: a summary line first, the units joined, then the tree and the
// assembly sequence (or a summary of a tree too long to read), the timings only when asked for.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/part_set.hpp"
#include "blockplan/report.hpp"
#include "rigid_join.hpp"
#include "stuck_cores.hpp"

namespace blockplan {

namespace {

/// Part names as the report prints them: the prefix every part's name shares (an export's
/// "PumpAssembly - ") said once, above the tree, and left out below it.
class ReportNames {
 public:
  explicit ReportNames(const Assembly& a) : assembly_(a) {
    std::vector<std::string> names;
    for (const Part& p : a.parts) names.push_back(p.name);
    prefix_ = common_name_prefix(names);
  }
  const std::string& prefix() const { return prefix_; }
  /// "{a, b, … 3 more}"
  std::string set(const std::vector<std::size_t>& parts, std::size_t shown = 6) const {
    std::string s = "{";
    for (std::size_t k = 0; k < parts.size() && k < shown; ++k)
      s += (k ? ", " : "") + assembly_.parts[parts[k]].name.substr(prefix_.size());
    if (parts.size() > shown) s += ", … " + std::to_string(parts.size() - shown) + " more";
    return s + "}";
  }

 private:
  const Assembly& assembly_;
  std::string prefix_;
};

/// Every node's depth (the root's 0), in one pass: a node comes after its parent.
std::vector<std::size_t> node_depths(const Plan& plan) {
  std::vector<std::size_t> depth(plan.nodes.size(), 0);
  for (std::size_t id = 1; id < plan.nodes.size(); ++id)
    depth[id] = depth[static_cast<std::size_t>(plan.nodes[id].parent)] + 1;
  return depth;
}

/// "pump: 15 parts, 14 removals; makespan 14 steps on 1 robot, 8 on 2, 6 on 3", and the units joined.
std::string summary_line(const Assembly& a, const Plan& plan) {
  std::ostringstream s;
  s << a.name << ": " << a.parts.size() << (a.parts.size() == 1 ? " part, " : " parts, ") << plan.steps.size()
    << (plan.steps.size() == 1 ? " removal" : " removals");
  const std::vector<int> makespans = line_makespans(job_tree(plan));
  s << "; makespan " << makespans[0] << (makespans[0] == 1 ? " step" : " steps") << " on 1 robot";
  for (std::size_t k = 1; k < makespans.size(); ++k) s << ", " << makespans[k] << " on " << k + 1;
  if (!plan.joined.empty())
    s << "; " << plan.joined.size() << (plan.joined.size() == 1 ? " unit" : " units") << " joined (below)";
  return s.str() + "\n";
}

/// How it was planned: the engine, its resolution, the parts traced on their meshes, the tree's depth.
std::string engine_line(const Assembly& a, const Plan& plan, const std::vector<std::size_t>& depths) {
  std::ostringstream s;
  s << "planned    on the " << enum_name(plan.engine) << " engine at " << length_text(plan.resolution, a);
  if (!plan.slender.empty())
    s << " (" << plan.slender.size()
      << (plan.slender.size() == 1 ? " part too slender for it, traced on its mesh)"
                                   : " parts too slender for it, traced on their meshes)");
  s << "; tree depth " << *std::max_element(depths.begin(), depths.end()) << "\n";
  if (!a.gravity_chosen.empty())
    s << "gravity    " << direction_text(a.gravity) << ", chosen by --gravity auto: " << a.gravity_chosen << "\n";
  return s.str();
}

/// "out along (0, 0, 1), 24.2 mm": a removal's motion.
std::string motion_text(const Assembly& a, const RemovalStep& st) {
  // 0: its bounds are clear of the rest's from the start (a part on top)
  std::string s = "out along " + direction_text(st.direction) + ", " +
                  (st.distance > 0 ? length_text(st.distance, a) : std::string("clear at once"));
  if (st.reoriented) s += ", after turning over (gravity now " + direction_text(st.gravity) + ")";
  if (st.held) s += ", the part left held";
  return s;
}

/// The whole tree: each removed set with its motion, each remainder by its size, the base by name.
std::string tree_text(const Assembly& a, const Plan& plan, const ReportNames& names) {
  std::ostringstream s;
  s << "\ndisassembly tree (each set taken out of the subassembly above it, in order)\n";
  std::function<void(int, const std::string&, bool)> draw = [&](int id, const std::string& indent, bool last) {
    const TreeNode& n = plan.nodes[static_cast<std::size_t>(id)];
    s << indent << (id == 0 ? "" : last ? "└─ " : "├─ ");
    if (id == 0) s << "all " << n.parts.size() << " parts";
    else if (n.step >= 0)
      s << names.set(n.parts) << "  " << motion_text(a, plan.steps[static_cast<std::size_t>(n.step)]);
    else if (n.children.empty()) s << names.set(n.parts) << "  base";
    else s << "remainder, " << n.parts.size() << " parts";
    s << "\n";
    const std::string next = id == 0 ? indent : indent + (last ? "   " : "│  ");
    for (std::size_t k = 0; k < n.children.size(); ++k) draw(n.children[k], next, k + 1 == n.children.size());
  };
  draw(0, "  ", true);
  return s.str();
}

/// The removals reversed, each join onto the base it is built on: "onto {Base} and the 3 parts on it".
std::string sequence_text(const Plan& plan, const ReportNames& names) {
  std::ostringstream s;
  s << "\nassembly sequence (the removals reversed)\n";
  std::size_t k = 1;
  const std::vector<JoinTarget> targets = join_targets(plan);
  for (const RemovalStep* st : assembly_sequence(plan)) {
    const JoinTarget& onto = targets[static_cast<std::size_t>(st - plan.steps.data())];
    const std::vector<std::size_t>& base = plan.nodes[static_cast<std::size_t>(onto.base_node)].parts;
    s << "  " << k++ << ". join " << names.set(st->moving) << " onto " << names.set(base, 3);
    if (onto.parts > base.size()) {
      const std::size_t more = onto.parts - base.size();
      s << " and the " << more << (more == 1 ? " part" : " parts") << " on it";
    }
    s << " along " << direction_text(-st->direction) << "\n";
  }
  return s.str();
}

/// The largest subassemblies that leave as one (a remainder is only what is left), largest first,
/// ties in tree order.
std::string largest_subassemblies_text(const Plan& plan, const ReportNames& names,
                                       const std::vector<std::size_t>& depths) {
  std::vector<std::size_t> order;
  for (std::size_t id = 1; id < plan.nodes.size(); ++id)
    if (plan.nodes[id].parts.size() > 1 && plan.nodes[id].step >= 0) order.push_back(id);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
    return plan.nodes[p].parts.size() > plan.nodes[q].parts.size();
  });
  if (order.empty()) return "  every removal takes a single part\n";
  std::ostringstream s;
  s << "  largest subassemblies taken out (of " << order.size() << "):\n";
  constexpr std::size_t kLargest = 5;
  for (std::size_t k = 0; k < order.size() && k < kLargest; ++k) {
    const TreeNode& n = plan.nodes[order[k]];
    s << "    " << n.parts.size() << " parts at depth " << depths[order[k]] << ", along "
      << direction_text(plan.steps[static_cast<std::size_t>(n.step)].direction) << ": " << names.set(n.parts, 3)
      << "\n";
  }
  return s.str();
}

/// What a tree too long to read is like: its depth, its widest layers, its largest subassemblies.
std::string tree_summary_text(const Plan& plan, const ReportNames& names, const std::vector<std::size_t>& depths) {
  std::ostringstream s;
  std::size_t subassemblies = 0, leaves = 0, widest = 0, widest_node = 0;
  std::vector<std::size_t> per_depth;
  for (std::size_t id = 0; id < plan.nodes.size(); ++id) {
    const TreeNode& n = plan.nodes[id];
    (n.parts.size() > 1 ? subassemblies : leaves) += 1;
    const std::size_t d = depths[id];
    if (per_depth.size() <= d) per_depth.resize(d + 1, 0);
    ++per_depth[d];
    if (n.children.size() > widest) widest = n.children.size(), widest_node = id;
  }
  const auto busiest =
      static_cast<std::size_t>(std::max_element(per_depth.begin(), per_depth.end()) - per_depth.begin());
  s << "\ndisassembly tree (summary: --tree full prints all of it; plan.json has it)\n"
    << "  depth " << per_depth.size() - 1 << "; " << subassemblies << " subassemblies and " << leaves
    << " single parts in " << plan.nodes.size() << " nodes\n"
    << "  widest layer: " << widest << " sets taken from " << names.set(plan.nodes[widest_node].parts, 2) << " ("
    << plan.nodes[widest_node].parts.size() << " parts)\n"
    << "  most nodes at one depth: " << per_depth[busiest] << " at depth " << busiest << "\n";
  return s.str() + largest_subassemblies_text(plan, names, depths);
}

/// Timings and how the sweeps were settled (--verbose).
std::string diagnostics_text(const Plan& plan) {
  char line[320];
  const PlanTimings& t = plan.timings;
  std::snprintf(line, sizeof line,
                "time       %.3f s: contacts %.3f, %s %.3f, DIG %.3f (%zu), identify %.3f, validate %.3f (%zu checks, "
                "%zu reused, %zu sweeps as asked before, %zu as a copy's)\n",
                t.total, t.contacts, plan.engine == EngineKind::voxel ? "voxels" : "BVH", t.engine, t.dig, plan.digs,
                t.identify, t.validate, plan.validations, plan.validations_reused, plan.sweeps_remembered,
                plan.sweeps_of_copies);
  std::string s = line;
  const SweepCounts& c = plan.sweeps;
  if (c.free_proposed + c.free_confirmed + c.free_overturned + c.blocked_voxel + c.blocked_confirmed +
          c.blocked_overturned + c.exact_at_once ==
      0)
    return s;
  std::snprintf(line, sizeof line,
                "sweeps     voxels free %zu (%zu taken as the search's proposals; exact: %zu free, %zu blocked); "
                "voxels blocked %zu (%zu taken, %zu near the start or a contact settled exactly: %zu blocked, %zu "
                "of them proven by rays, %zu free); %zu swept exactly at once, the cheaper way\n",
                c.free_proposed + c.free_confirmed + c.free_overturned, c.free_proposed, c.free_confirmed,
                c.free_overturned, c.blocked_voxel + c.blocked_confirmed + c.blocked_overturned, c.blocked_voxel,
                c.blocked_confirmed + c.blocked_overturned, c.blocked_confirmed, c.blocked_proven, c.blocked_overturned,
                c.exact_at_once);
  return s + line;
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

std::string joined_text(const Assembly& a, const Plan& plan) {
  if (plan.joined.empty()) return {};
  std::ostringstream s;
  const std::size_t n = plan.joined.size();
  s << n << (n == 1 ? " unit" : " units") << " could not be taken apart by straight-line motion and "
    << (n == 1 ? "is" : "are") << " planned as one part" << (n == 1 ? ":\n" : " each:\n");
  const std::vector<std::string> loaded = detail::loaded_names(a, all_parts(a.parts.size()));
  for (const JoinedUnit& u : plan.joined)
    s << "  " << detail::stuck_line(u.parts, u.evidence) << "\n    "
      << detail::rigid_option_text(u.name, u.parts, loaded) << "\n";
  return s.str();
}

std::string plan_text(const Assembly& a, const Plan& plan, const PlanTextOptions& options) {
  const ReportNames names(a);
  const std::vector<std::size_t> depths = node_depths(plan);
  std::string s = summary_line(a, plan) + joined_text(a, plan) + engine_line(a, plan, depths);
  if (!names.prefix().empty()) s += "names      below without the \"" + names.prefix() + "\" they all begin with\n";
  const std::string whole =
      options.tree == TreeText::summary ? "" : tree_text(a, plan, names) + sequence_text(plan, names);
  const bool fits = options.tree == TreeText::full ||
                    (options.tree == TreeText::automatic && line_count(whole) <= options.screen_lines);
  s += fits ? whole : tree_summary_text(plan, names, depths);
  if (options.verbose) s += "\n" + diagnostics_text(plan);
  return s;
}

}  // namespace blockplan
