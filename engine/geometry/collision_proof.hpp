// Internal: a blocked sweep proven by a few rays, where the exact sweep would search every facet.
#pragma once

#include <embree3/rtcore.h>

#include "blockplan/assembly.hpp"
#include "blockplan/geometry_engine.hpp"
#include "exact_sweep.hpp"

namespace blockplan::detail {

/// A collision of the sweep within its distance, proven by one point c of a moving part s, else
/// free (which proves nothing). Its distance is where the ray shows the two surfaces meeting: how
/// far s had gone when its surface, where the ray leaves it, reached the obstacle's.
///
/// The proof: c lies inside s, farther than the tolerance ε from its surface, and the ray from c
/// along the direction crosses an obstacle's surface at a distance t within the sweep's, at a
/// point x outside s as it stands (or on its surface, within a sixteenth of ε: a contact). By t,
/// the ball of radius ε about x lies inside s moved by t, so inside the region the sweep passes
/// through, and x is on the obstacle: its surface reaches deeper than ε into that region, which is
/// what a collision is (exact_sweep.hpp). As x lies outside s's start, the start pose, which the
/// sweep's region holds anyway, does not account for it.
///
/// The points tried: each front-facing triangle of a moving part within `radius` of `where`
/// (nearest first, a few), its centroid moved 2ε inwards. Inside s is read from the first crossing
/// of s's surface along the ray both ways (each must leave s; its mesh is closed and outward), clear
/// of the surface from a ball query. `whole` holds every part (geometry id = part index, the
/// context-filter flag set), as the exact engine's rays use.
SweepHit prove_collision(const Assembly& assembly, RTCScene whole, const SweepScenes& scenes,
                         const SweepRequest& request, const Eigen::Vector3d& where, double radius);

}  // namespace blockplan::detail
