// Internal: the exact engine's straight-line sweep over one Embree scene per part.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "blockplan/geometry_engine.hpp"
#include "convex_facets.hpp"
#include "embree_mesh.hpp"

namespace blockplan::detail {

/// What sweeps query: one Embree scene per part (`parts[j]`: part j's triangles alone), and the
/// parts' triangles numbered part after part (part j's from `first_triangle[j]`; one entry more
/// than parts, the last the total).
struct SweepScenes {
  std::vector<EmbreeScene> parts;
  std::vector<std::size_t> first_triangle;
  /// Each triangle's box, in the same numbering, rounded outwards to single precision.
  std::vector<Eigen::AlignedBox3f> triangle_boxes;
  /// What sweeps: every part's convex facets, part j's from `first_facet[j]` (one entry more than
  /// parts).
  ConvexFacets facets;
  std::vector<std::size_t> first_facet{0};
};

/// The moving parts' front-facing facets, each swept into a prism along the direction; an obstacle
/// triangle collides when it reaches deeper than the tolerance into a prism. Candidate
/// obstacle triangles come from sphere queries along each prism, in the scenes of the obstacles
/// whose boxes the query meets.
///
/// Only contacts nearer than `within` (model units) are looked for: a sweep told where the first
/// contact must lie skips the rest, and answers free if there is none that near.
///
/// `any`: the first query that finds a contact ends the sweep, with the nearest contact it found
/// (the moving set's facets in order, then the obstacles' swept back; along each prism, nearer
/// stretches first; in a query, every triangle in reach, whatever order Embree visits them in). It
/// is a collision with that part at that distance, though an earlier one may exist: proof enough
/// that the direction is blocked.
/// What it saves is the rest of the search, mostly facets sliding along a big part that meet
/// nothing (the rc-car's axle and spacers through its 30,644-triangle battery box: 30-50 ms a sweep).
enum class ContactSought { first, any };
SweepHit exact_sweep(const Assembly& assembly, const SweepScenes& scenes, const SweepRequest& request,
                     double within = std::numeric_limits<double>::infinity(),
                     ContactSought sought = ContactSought::first);
/// The same test, every obstacle part that collides (rising): one pass, each part's triangles
/// skipped once it is known to collide.
std::vector<std::size_t> exact_obstacles_met(const Assembly& assembly, const SweepScenes& scenes,
                                             const SweepRequest& request);

}  // namespace blockplan::detail
