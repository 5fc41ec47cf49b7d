// Replaying a plan independently: every step checked with the exact engine, trusting nothing in
// the plan but the steps themselves, and every step's geometry checked a second time by the
// sampled sweep (sampled_sweep.hpp), which shares no code with the engines' sweeps.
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
};

/// Replays `steps` on `assembly` from its assembled state: each step's moving set must be part of
/// one current subassembly and connected; that subassembly must stand stably in the step's pose
/// (which, when it differs from the pose the subassembly was left in, must be declared a
/// reorientation); the set must leave the rest of it along the step's direction, free of the rest
/// and of the floor (exact engine); every piece left must stand. A set just removed may be put
/// down in any pose it stands in. At the end every subassembly must be a single part. A step that
/// check_removal accepts but the sampled sweep finds running into the rest or the floor is invalid,
/// its reason naming the sampled sweep.
Verdict verify_plan(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& exact,
                    const std::vector<PlanStep>& steps, const RemovalOptions& options = {},
                    const ProgressSink& progress = {});

}  // namespace blockplan
