#include "blockplan/verify.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/freedom_memo.hpp"
#include "blockplan/part_set.hpp"
#include "blockplan/penetration_sweep.hpp"
#include "blockplan/sampled_sweep.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/subassembly_splits.hpp"
#include "blockplan/text.hpp"

namespace blockplan {
namespace {

Verdict invalid(int step, const std::string& reason, int checked) { return {false, step, reason, checked, {}}; }

/// The step swept again by the sampled sweep, which shares no code with check_removal's; where it
/// finds a collision the exact engine did not, the penetration sweep settles it: a line in the
/// verdict's `settled` if the step is free after all, and the reason the plan is invalid if not.
std::optional<std::string> second_opinion(const Assembly& assembly, const std::vector<std::size_t>& moving,
                                          const std::vector<std::size_t>& reference, const Removal& r, double tol,
                                          int step, Verdict& v) {
  LineCheckRequest line;
  line.moving = moving;
  line.reference = reference;
  line.direction = r.direction;
  line.gravity = r.gravity;
  line.tolerance = tol;
  if (sampled_sweep(assembly, line).free) return std::nullopt;
  const PenetrationResult p = penetration_sweep(assembly, line);
  const std::string what =
      "step " + std::to_string(step) + ": " + part_set_text(assembly, moving) + " along " + direction_text(r.direction);
  if (p.free) {
    v.settled.push_back(what + " is free by the penetration sweep (deepest " + length_text(p.deepest, assembly) +
                        " beyond the start, under the " + length_text(tol, assembly) + " tolerance)");
    return std::nullopt;
  }
  if (p.floor) return what + " goes below the floor by the penetration sweep (the exact engine found it free)";
  return what + " meets '" + assembly.parts[static_cast<std::size_t>(p.blocking_part)].name + "' after " +
         length_text(p.blocked_at, assembly) + ", deeper than the " + length_text(tol, assembly) +
         " tolerance, by the penetration sweep (the exact engine found the way free)";
}

}  // namespace

Verdict verify_plan(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& exact,
                    const std::vector<PlanStep>& steps, const RemovalOptions& options, const ProgressSink& progress) {
  const std::size_t n = assembly.parts.size();
  const double tol = removal_tolerance(options, graph, assembly);
  SubassemblySplits subs(n);
  // each subassembly's pose; none: just put down, in any pose it stands in. The assembly is as
  // given if it stands so; otherwise it was put down in some pose first.
  std::vector<std::optional<Eigen::Vector3d>> pose(1);
  if (check_standing(assembly, graph, subs.parts(0), assembly.gravity,
                     floor_height(assembly, subs.parts(0), assembly.gravity), tol)
          .stable)
    pose[0] = assembly.gravity;
  Verdict opinions;  // the second opinions gathered on the way
  RemovalOptions replay = options;
  replay.reorient = false;  // a turn must be in the plan, not found here
  replay.check_stability = true;
  FreedomMemo freedoms;  // the replay's steps share cones as the planner's checks did
  replay.freedoms = &freedoms;

  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (progress) progress({"replay", k, steps.size(), "steps"});
    const PlanStep& step = steps[k];
    const int at = static_cast<int>(k);
    RemovalRequest q;
    for (const std::string& name : step.moving) {
      const int p = assembly.find_part(name);
      BP_CHECK(p >= 0, input,
               "step " << k << " moves part '" << name << "', which " << assembly.name
                       << " does not have: the plan is not for this assembly");
      if (std::find(q.moving.begin(), q.moving.end(), static_cast<std::size_t>(p)) != q.moving.end())
        return invalid(at, "step " + std::to_string(k) + " names part '" + name + "' twice", at);
      q.moving.push_back(static_cast<std::size_t>(p));
    }
    const std::size_t s = subs.holding(q.moving.front());
    for (std::size_t p : q.moving)
      if (subs.holding(p) != s)
        return invalid(at,
                       "step " + std::to_string(k) + " moves parts of two separate subassemblies ('" +
                           assembly.parts[q.moving.front()].name + "' and '" + assembly.parts[p].name + "')",
                       at);
    std::vector<std::size_t> moving_sorted = q.moving;
    std::sort(moving_sorted.begin(), moving_sorted.end());
    q.reference = without(subs.parts(s), q.moving);
    if (q.reference.empty())
      return invalid(at, "step " + std::to_string(k) + " moves a whole subassembly away from nothing", at);
    if (pose[s] && (step.gravity - *pose[s]).norm() > 1e-6 && !step.reoriented)
      return invalid(
          at, "step " + std::to_string(k) + " changes the subassembly's pose without declaring a reorientation", at);
    q.gravity = step.gravity;
    q.direction = step.direction;
    replay.hold_lone_part = step.held;  // only where the plan says so
    const Removal r = check_removal(assembly, graph, exact, q, replay);
    if (!r.removable()) return invalid(at, "step " + std::to_string(k) + ": " + describe(assembly, q, r), at);
    if (const auto collision = second_opinion(assembly, q.moving, q.reference, r, tol, at, opinions))
      return {false, at, *collision, at, std::move(opinions.settled)};

    // the rest keeps the step's pose; the removed set is put down anew
    pose[s] = step.gravity;
    subs.split(s, moving_sorted);
    pose.emplace_back();
  }
  for (std::size_t sub = 0; sub < subs.count(); ++sub)
    if (const std::vector<std::size_t>& parts = subs.parts(sub); parts.size() > 1) {
      return invalid(static_cast<int>(steps.size()),
                     "the plan is incomplete: " + part_set_text(assembly, parts) + " is never taken apart",
                     static_cast<int>(steps.size()));
    }
  if (progress) progress({"replay", steps.size(), steps.size(), "steps"});
  opinions.steps_checked = static_cast<int>(steps.size());
  return opinions;
}

namespace {

/// The parts of `assembly` a unit's loaded names make up: a rigid group by its members.
std::vector<std::size_t> unit_parts(const Assembly& assembly, const JoinedUnit& unit) {
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < assembly.parts.size(); ++p) {
    const Part& part = assembly.parts[p];
    const std::string& first = part.members.empty() ? part.name : part.members.front();
    if (std::find(unit.parts.begin(), unit.parts.end(), first) != unit.parts.end()) out.push_back(p);
  }
  return out;
}

/// The sets tried leaving a unit: every connected proper subset, or each single part of a large one.
std::vector<std::vector<std::size_t>> leaving_sets(const LiaisonGraph& graph, const std::vector<std::size_t>& unit) {
  std::vector<std::vector<std::size_t>> out;
  if (unit.size() > kSeparableUpTo) {
    for (std::size_t p : unit) out.push_back({p});
    return out;
  }
  for (std::size_t mask = 1; mask + 1 < (std::size_t{1} << unit.size()); ++mask) {
    std::vector<std::size_t> S;
    for (std::size_t k = 0; k < unit.size(); ++k)
      if (mask >> k & 1) S.push_back(unit[k]);
    if (connected_pieces(graph, S).size() == 1) out.push_back(std::move(S));
  }
  return out;
}

}  // namespace

std::vector<std::string> separable_units(const Assembly& assembly, const LiaisonGraph& graph,
                                         const GeometryEngine& exact, const std::vector<JoinedUnit>& units) {
  std::vector<std::string> out;
  for (const JoinedUnit& u : units) {
    const std::vector<std::size_t> unit = unit_parts(assembly, u);
    if (unit.size() < 2) {
      out.push_back("joined unit '" + u.name + "' does not name two parts of " + assembly.name);
      continue;
    }
    std::vector<Eigen::Vector3d> poses{assembly.gravity};
    for (const RestingPose& pose : resting_poses(assembly, unit, removal_tolerance({}, graph, assembly)))
      poses.push_back(pose.gravity);
    RemovalOptions rules;
    rules.hold_lone_part = true;
    bool separable = false;
    for (const std::vector<std::size_t>& S : leaving_sets(graph, unit)) {
      RemovalRequest q;
      q.moving = S;
      q.reference = without(unit, S);
      for (const Eigen::Vector3d& g : poses) {
        q.gravity = g;
        const Removal r = check_removal(assembly, graph, exact, q, rules);
        if (!r.removable()) continue;
        out.push_back("joined unit '" + u.name + "' hides a separable part: " + part_set_text(assembly, S) +
                      " leaves the rest of it along " + direction_text(r.direction) + " (gravity " + direction_text(g) +
                      ")");
        separable = true;
        break;
      }
      if (separable) break;
    }
  }
  return out;
}

}  // namespace blockplan
