// Internal: the exact engine's straight-line sweep over one Embree scene per part.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "../embree/embree_mesh.hpp"
#include "blockplan/geometry_engine.hpp"

namespace blockplan::detail {

/// The moving parts' front-facing triangles, each swept into a prism along the direction; an
/// obstacle triangle collides when it reaches deeper than the tolerance into a prism. Candidate
/// obstacle triangles come from sphere queries along each prism, in the scenes (`part_scenes[j]`:
/// part j's triangles alone) of the obstacles whose boxes the query meets.
SweepHit exact_sweep(const Assembly& assembly, const std::vector<EmbreeScene>& part_scenes,
                     const SweepRequest& request);

}  // namespace blockplan::detail
