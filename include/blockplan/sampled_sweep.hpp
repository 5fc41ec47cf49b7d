// A second opinion on a straight-line removal, for `verify`: points sampled on the moving set's
// surface, each moved ε inside it, travel along the direction; the removal is free of the rest when
// none of them enters a part of the rest (its ray crosses a rest triangle that faces it) and no point
// sampled on the rest, moved ε inside its part, is entered by the moving set travelling towards it.
// It shares no code with check_removal's sweeps (exact_sweep.cpp, the voxel engine): rays from
// samples rather than triangles clipped against prisms or voxels, and an acceleration grid of its
// own across the direction. What it can miss is a feature narrower than the sample spacing that
// enters the other side between samples on both sides; `spacing` sets that scale.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/line_check.hpp"

namespace blockplan {

/// spacing 0: S's bounding-box diagonal / 48, coarsened so that a large set casts at most about
/// 200,000 rays.
using SampledSweepRequest = LineCheckRequest;

struct SampledSweepResult {
  bool free = true;        ///< meets neither the rest nor the floor
  int blocking_part = -1;  ///< the part of R met first (the lowest index among equals), or −1
  double blocked_at = 0;   ///< how far S had gone when it met it, model units
  bool floor = false;      ///< free of R, but S goes below the floor before its bounds clear R's
  std::size_t rays = 0;    ///< samples cast, both ways
  double spacing = 0;      ///< as used, model units
};

/// Whether S translates along the direction, from where it is until its bounds clear R's, without
/// entering R deeper than ε or going deeper than ε below the floor (the lowest point of S ∪ R along
/// gravity). Pairs joined by a fastened joint (assembly.joints) do not collide, nor does a part that
/// fits in a cube of edge 2ε (below the tolerance: no point of it is ε deep). Deterministic for any
/// thread count.
SampledSweepResult sampled_sweep(const Assembly& assembly, const SampledSweepRequest& request);

}  // namespace blockplan
