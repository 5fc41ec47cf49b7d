// The collision rule, and the check that applies it directly.
//
// The rule every sweep of blockplan decides by (the exact engine, the voxel engine's confirmation,
// the sampled sweep of `verify`): a set S moving along a straight line collides with a part P when,
// somewhere on the way, a point of one lies deeper than ε (the contact tolerance) inside the other,
// beyond how deep it lay there at the start. Surfaces that touch, slide along each other, or overlap
// by less than ε do not collide, and neither does a modelling overlap that the motion does not
// deepen by ε. The exact engine applies it to triangles swept into prisms shrunk by ε; the sampled
// sweep to points sampled ε inside each surface (it is wrong only where a wall is thinner than 2ε or
// a feature narrower than its sample spacing).
//
// The penetration sweep measures it: the surface points of either side (every vertex, and points
// along every edge), each carried along the line against the other side, and at each position the
// point's true depth inside the part it is in (its distance to that part's surface). It is slow, and
// `verify` runs it only to settle a step where the sampled sweep and the exact engine disagree.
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
  /// The deepest penetration beyond the start found on the way, model units (≥ ε when blocked: a
  /// blocked point's depth is measured only as far as ε beyond its start).
  double deepest = 0;
  std::size_t points = 0;  ///< surface points carried, both ways
};

/// Whether S translates along the direction until its bounds clear R's without colliding with R
/// by the rule above, and without going deeper than ε below the floor. Pairs joined by a fastened
/// joint do not collide, nor does a part that fits in a cube of edge 2ε. A point that starts more
/// than 8ε deep is counted as 8ε deep. Deterministic for any thread count.
PenetrationResult penetration_sweep(const Assembly& assembly, const PenetrationRequest& request);

}  // namespace blockplan
