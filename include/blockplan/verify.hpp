// Replaying a plan independently: every step checked with the exact engine, trusting nothing in
// the plan but the steps themselves; every step's geometry is checked a second time by the sampled
// sweep (sampled_sweep.hpp), which shares no code with the engines' sweeps.
#pragma once

#include <string>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/progress.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/report.hpp"

namespace blockplan {

struct Verdict {
  bool valid = true;
  int step = -1;       ///< the first invalid step (0-based), or −1
  std::string reason;  ///< why it is invalid, one line
  int steps_checked = 0;
  /// Steps check_removal accepted and the sampled sweep found running into the rest, which the
  /// penetration sweep then measured as free: one line each, with how deep the deepest point went.
  /// Each is a place where the sampled sweep was wrong (penetration_sweep.hpp says where it can be).
  /// Where the penetration sweep finds the collision too, the exact engine missed it: the plan is
  /// invalid at that step, and `reason` says so.
  std::vector<std::string> settled;
};

/// Replays `steps` on `assembly` from its assembled state: each step's moving set must be part of
/// one current subassembly and connected; that subassembly must stand stably in the step's pose
/// (which, when it differs from the pose the subassembly was left in, must be declared a
/// reorientation); the set must leave the rest of it along the step's direction, free of the rest
/// and of the floor (exact engine); every piece left must stand. A set just removed may be put
/// down in any pose it stands in. At the end every subassembly must be a single part. Every step
/// check_removal accepts is swept again by the sampled sweep, and where the two disagree the
/// penetration sweep settles the step (Verdict::settled, or invalid).
Verdict verify_plan(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& exact,
                    const std::vector<PlanStep>& steps, const RemovalOptions& options = {},
                    const ProgressSink& progress = {});

/// The units a plan joined because nothing separated them (Plan::joined, plan.json "joined"), checked
/// on `assembly` loaded without them: a connected proper subset of a unit that leaves the rest of it
/// (exact engine, the one part left held where one is) in the assembly's gravity or any stable
/// resting pose of the unit hides a separable part. One line for each such unit, naming the set and
/// the pose; empty when every unit is stuck. Units of more than kSeparableUpTo parts are checked
/// part by part (each part leaving the rest).
std::vector<std::string> separable_units(const Assembly& assembly, const LiaisonGraph& graph,
                                         const GeometryEngine& exact, const std::vector<JoinedUnit>& units);
constexpr std::size_t kSeparableUpTo = 12;

}  // namespace blockplan
