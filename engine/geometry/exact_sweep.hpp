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

/// What sweeps query: one Embree scene per shape (`scenes[scene_of[j]]`: part j's triangles alone,
/// or those of the first part it is a moved copy of, detail::same_shape_as, `offset[j]` away), and
/// the parts' triangles numbered part after part (part j's from `first_triangle[j]`; one entry more
/// than parts, the last the total). A hundred pumps side by side build fifteen scenes, not 1,500.
struct SweepScenes {
  std::vector<EmbreeScene> scenes;
  std::vector<std::size_t> scene_of;
  std::vector<Eigen::Vector3d> offset;  ///< from the geometry of part j's scene to part j's
  std::vector<double> slack;            ///< how far part j's vertices lie from its scene's, moved by the offset
  std::vector<std::size_t> first_triangle;
  /// Each triangle's box, in the same numbering, rounded outwards to single precision.
  std::vector<Eigen::AlignedBox3f> triangle_boxes;
  /// What sweeps: every part's convex facets, part j's from `first_facet[j]` (one entry more than
  /// parts).
  ConvexFacets facets;
  std::vector<std::size_t> first_facet{0};
};

/// rtcPointQuery of the ball about `centre` of `radius` (model units, the caller's margins for single
/// precision included) in part j's scene, calling `visit` with `state` for its triangles: the same
/// triangles of part j whether its scene is its own or a copy's. In a copy's, the ball is moved by
/// the offset and grown by what single precision costs in either frame, and the triangles a visit
/// reads are part j's own (the same numbering), so a sweep's answer is the same to the bit.
void query_part(const SweepScenes& scenes, std::size_t part, const Eigen::Vector3d& centre, double radius,
                RTCPointQueryFunction visit, void* state);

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
