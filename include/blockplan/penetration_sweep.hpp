// The collision rule, and the check that applies it directly.
//
// The rule every sweep of blockplan decides by (the exact engine, the voxel engine's confirmation,
// the sampled sweep of `verify`): a set S moving along a straight line collides with a part P when,
// somewhere on the way, S and P overlap by more than ε (the contact tolerance) where they did not
// overlap at the start: a point of one lies deeper than ε inside the other, beyond how deep it lay
// there at the start, and ε clear of S's start pose. Surfaces that touch, slide along each other,
// or overlap by less than ε do not collide, and neither does a modelling overlap that the motion
// does not deepen by ε, nor one that it only shrinks (a tab modelled into the part it is drawn out
// of, where P's surface sinks deeper inside S as S leaves). The exact engine applies it to
// convex facets swept into prisms that give way by ε along the swept region's outside (the prisms
// lie outside S's start; facet_prism.hpp says where the band can be too wide); the sampled sweep to
// points sampled ε inside each surface (it is wrong only where a wall is thinner than 2ε or a
// feature narrower than its sample spacing).
//
// The penetration sweep measures it: the surface points of either side (every vertex, and points
// along every edge), each carried along the line against the other side, and at each position the
// point's true depth inside the part it is in (its distance to that part's surface) and, once it
// lies deeper than at the start, how far it is outside S's start pose. A point of P measures the
// new overlap's thickness by the smaller of the two, so a layer between ε and 2ε thick that only P's
// points reach can pass. It is slow, and `verify` runs it only to settle a step where the sampled
// sweep and the exact engine disagree.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/line_check.hpp"

namespace blockplan {

/// spacing: of the points along edges and over faces; 0: ε/2. The deepest point of an edge lies
/// within half of it of a sample, so depths are measured to within spacing/2.
using PenetrationRequest = LineCheckRequest;

struct PenetrationResult {
  bool free = true;        ///< no point goes deeper than ε beyond its start, nor S below the floor
  int blocking_part = -1;  ///< the part of R it collides with first (the lowest index among equals)
  double blocked_at = 0;   ///< how far S had gone then, model units
  bool floor = false;      ///< free of R, but S goes below the floor before its bounds clear R's
  /// The deepest new overlap found on the way (a point's depth beyond its start, or how far it is
  /// outside S's start if that is less), model units (≥ ε when blocked: a blocked point's depth is
  /// measured only as far as ε beyond its start).
  double deepest = 0;
  std::size_t points = 0;  ///< surface points carried, both ways
};

/// Whether S translates along the direction until its bounds clear R's without colliding with R
/// by the rule above, and without going deeper than ε below the floor. Pairs joined by a fastened
/// joint do not collide, nor does a part that fits in a cube of edge 2ε. A point that starts more
/// than 8ε deep is counted as 8ε deep. Deterministic for any thread count.
PenetrationResult penetration_sweep(const Assembly& assembly, const PenetrationRequest& request);

}  // namespace blockplan
