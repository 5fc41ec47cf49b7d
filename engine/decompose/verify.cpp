#include "blockplan/verify.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <optional>
#include <sstream>
#include <variant>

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

/// A step as the state before it gives it: what check_removal is asked, and how.
struct ReplayStep {
  RemovalRequest request;
  bool held = false;
};

/// Why a step of the plan is not one: the plan is invalid there (two subassemblies, a part named
/// twice, …), or, `foreign`, it names a part the assembly does not have: not a plan for it at all.
struct NotAStep {
  std::string reason;
  bool foreign = false;
};

/// The replay's subassemblies and their poses, stepped through the plan: each step's request, or
/// why the step cannot be one.
class ReplayState {
 public:
  ReplayState(const Assembly& assembly, const LiaisonGraph& graph, double tol)
      : assembly_(assembly), subs_(assembly.parts.size()), pose_(1) {
    // each subassembly's pose; none: just put down, in any pose it stands in. The assembly is as
    // given if it stands so; otherwise it was put down in some pose first.
    if (check_standing(assembly, graph, subs_.parts(0), assembly.gravity,
                       floor_height(assembly, subs_.parts(0), assembly.gravity), tol)
            .stable)
      pose_[0] = assembly.gravity;
  }

  /// Step k's request, the state moved past it; or the reason it is not a step.
  std::variant<ReplayStep, NotAStep> next(std::size_t k, const PlanStep& step) {
    const std::string at = "step " + std::to_string(k);
    ReplayStep out;
    RemovalRequest& q = out.request;
    for (const std::string& name : step.moving) {
      const int p = assembly_.find_part(name);
      if (p < 0)
        return NotAStep{at + " moves part '" + name + "', which " + assembly_.name +
                            " does not have: the plan is not for this assembly",
                        true};
      if (std::find(q.moving.begin(), q.moving.end(), static_cast<std::size_t>(p)) != q.moving.end())
        return NotAStep{at + " names part '" + name + "' twice"};
      q.moving.push_back(static_cast<std::size_t>(p));
    }
    const std::size_t s = subs_.holding(q.moving.front());
    for (std::size_t p : q.moving)
      if (subs_.holding(p) != s)
        return NotAStep{at + " moves parts of two separate subassemblies ('" + assembly_.parts[q.moving.front()].name +
                        "' and '" + assembly_.parts[p].name + "')"};
    q.reference = without(subs_.parts(s), q.moving);
    if (q.reference.empty()) return NotAStep{at + " moves a whole subassembly away from nothing"};
    if (pose_[s] && (step.gravity - *pose_[s]).norm() > 1e-6 && !step.reoriented)
      return NotAStep{at + " changes the subassembly's pose without declaring a reorientation"};
    q.gravity = step.gravity;
    q.direction = step.direction;
    out.held = step.held;  // only where the plan says so
    // the rest keeps the step's pose; the removed set is put down anew
    std::vector<std::size_t> moving_sorted = q.moving;
    std::sort(moving_sorted.begin(), moving_sorted.end());
    pose_[s] = step.gravity;
    subs_.split(s, moving_sorted);
    pose_.emplace_back();
    return out;
  }

  /// A subassembly of more than one part the steps never took apart, if any.
  const std::vector<std::size_t>* left_whole() const {
    for (std::size_t sub = 0; sub < subs_.count(); ++sub)
      if (subs_.parts(sub).size() > 1) return &subs_.parts(sub);
    return nullptr;
  }

 private:
  const Assembly& assembly_;
  SubassemblySplits subs_;
  std::vector<std::optional<Eigen::Vector3d>> pose_;
};

/// What checking one step found: the removal, and where it was accepted the sampled sweep's
/// disagreement, if any (second_opinion), with the lines it settled.
struct StepCheck {
  Removal removal;
  std::optional<std::string> collision;
  Verdict opinions;
  std::exception_ptr error;  ///< thrown inside the parallel loop, rethrown outside it
};

/// Checks `steps` side by side: each depends only on its own request.
std::vector<StepCheck> check_steps(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& exact,
                                   const std::vector<ReplayStep>& steps, std::size_t first,
                                   const RemovalOptions& options, double tol) {
  std::vector<StepCheck> out(steps.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(steps.size()); ++i) {
    const auto k = static_cast<std::size_t>(i);
    StepCheck& c = out[k];
    try {
      RemovalOptions o = options;
      o.hold_lone_part = steps[k].held;
      c.removal = check_removal(assembly, graph, exact, steps[k].request, o);
      if (c.removal.removable())
        c.collision = second_opinion(assembly, steps[k].request.moving, steps[k].request.reference, c.removal, tol,
                                     static_cast<int>(first + k), c.opinions);
    } catch (...) {
      c.error = std::current_exception();
    }
  }
  return out;
}

}  // namespace

Verdict verify_plan(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& exact,
                    const std::vector<PlanStep>& steps, const RemovalOptions& options, const ProgressSink& progress) {
  const double tol = removal_tolerance(options, graph, assembly);
  ReplayState state(assembly, graph, tol);
  Verdict opinions;  // the second opinions gathered on the way
  RemovalOptions replay = options;
  replay.reorient = false;  // a turn must be in the plan, not found here
  replay.check_stability = true;
  FreedomMemo freedoms;  // the replay's steps share cones as the planner's checks did
  replay.freedoms = &freedoms;
  // the steps a block at a time: their requests in order (each reference a copy of a
  // subassembly's parts, so not all at once), then their checks side by side, then the verdicts in
  // order, the first invalid step deciding
  const std::size_t block = 8 * static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  for (std::size_t begin = 0; begin < steps.size(); begin += block) {
    if (progress) progress({"replay", begin, steps.size(), "steps"});
    std::vector<ReplayStep> requests;
    std::optional<NotAStep> fault;  // a step that is no step, after `requests`
    for (std::size_t k = begin; k < std::min(steps.size(), begin + block) && !fault; ++k) {
      auto next = state.next(k, steps[k]);
      if (auto* not_a_step = std::get_if<NotAStep>(&next)) fault = std::move(*not_a_step);
      else requests.push_back(std::move(std::get<ReplayStep>(next)));
    }
    std::vector<StepCheck> checks = check_steps(assembly, graph, exact, requests, begin, replay, tol);
    for (std::size_t i = 0; i < checks.size(); ++i) {
      StepCheck& c = checks[i];
      const int at = static_cast<int>(begin + i);
      if (c.error) std::rethrow_exception(c.error);
      if (!c.removal.removable())
        return invalid(at, "step " + std::to_string(at) + ": " + describe(assembly, requests[i].request, c.removal),
                       at);
      for (std::string& line : c.opinions.settled) opinions.settled.push_back(std::move(line));
      if (c.collision) return {false, at, *c.collision, at, std::move(opinions.settled)};
    }
    if (fault) {
      BP_CHECK(!fault->foreign, input, fault->reason);
      const int at = static_cast<int>(begin + requests.size());
      return invalid(at, fault->reason, at);
    }
  }
  if (const std::vector<std::size_t>* parts = state.left_whole())
    return invalid(static_cast<int>(steps.size()),
                   "the plan is incomplete: " + part_set_text(assembly, *parts) + " is never taken apart",
                   static_cast<int>(steps.size()));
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
