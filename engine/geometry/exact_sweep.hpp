// Internal: the exact engine's straight-line sweep over an Embree scene of every part (geometry id =
// part index).
#pragma once

#include <embree3/rtcore.h>

#include "blockplan/geometry_engine.hpp"

namespace blockplan::detail {

/// The moving parts' front-facing triangles, each swept into a prism along the direction; an
/// obstacle triangle collides when it reaches deeper than the tolerance into a prism. Candidate
/// obstacle triangles come from sphere queries along each prism.
SweepHit exact_sweep(const Assembly& assembly, RTCScene scene, const SweepRequest& request);

}  // namespace blockplan::detail
