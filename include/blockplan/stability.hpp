// Gravity: how a part set rests on the floor (paper §III-F, assumption 5).
//
// Density is uniform, so a part's mass is its volume. Parts in contact are rigidly joined, so each
// connected piece of a set (in the liaison graph) is one rigid body. The floor is a plane
// perpendicular to gravity; heights are measured against gravity (height = −gravity·p). A piece rests
// stably when it touches the floor and its centre of mass projects strictly inside the convex hull
// of its floor contact points.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/contact.hpp"

namespace blockplan {

/// The height (model units, against `gravity`, unit) of the lowest vertex of `parts`: where their floor is.
double floor_height(const Assembly& assembly, const std::vector<std::size_t>& parts, const Eigen::Vector3d& gravity);

/// The volume-weighted centroid of `parts` (model units).
Eigen::Vector3d centre_of_mass(const Assembly& assembly, const std::vector<std::size_t>& parts);

struct Support {
  bool stable = false;
  /// Distance (model units) from the centre of mass's projection to the nearest edge of the support
  /// polygon: positive inside, negative outside; −∞ when the piece does not reach the floor.
  double margin = 0;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  /// The support polygon: the convex hull of the floor contact points, on the floor, in order.
  /// Fewer than three corners when they are collinear (an edge or a point: never stable).
  std::vector<Eigen::Vector3d> polygon;
};

/// How the rigid piece `parts` rests on a floor at height `floor`: its floor contact points are the
/// vertices within `tolerance` of the floor; stable when the margin exceeds `tolerance`.
Support support_on_floor(const Assembly& assembly, const std::vector<std::size_t>& parts,
                         const Eigen::Vector3d& gravity, double floor, double tolerance);

struct StandingCheck {
  bool stable = true;
  std::vector<std::size_t> falling;  ///< the first connected piece that does not rest stably
  Support support;                   ///< of `falling`
};

/// Whether every connected piece of `parts` rests stably on the floor at height `floor`.
StandingCheck check_standing(const Assembly& assembly, const LiaisonGraph& graph, const std::vector<std::size_t>& parts,
                             const Eigen::Vector3d& gravity, double floor, double tolerance);

/// Every connected piece of `parts` that does not rest stably (empty: all stand), in the order
/// check_standing meets them.
std::vector<StandingCheck> falling_pieces(const Assembly& assembly, const LiaisonGraph& graph,
                                          const std::vector<std::size_t>& parts, const Eigen::Vector3d& gravity,
                                          double floor, double tolerance);

/// The assembled state as the given: what taking `moving` out of `before` (leaving `after`) makes
/// fall. A piece of `after` that does not stand counts only if the piece of `before` it belonged to
/// stood, or `moving` held that piece up (a contact whose normal from `moving` into it points up by
/// more than 6°). A piece that did not stand as assembled — held by fasteners the export left out,
/// by glue or friction — stays as it is until something is taken from under it.
StandingCheck newly_falling(const Assembly& assembly, const LiaisonGraph& graph, const std::vector<std::size_t>& moving,
                            const std::vector<std::size_t>& before, const std::vector<std::size_t>& after,
                            const Eigen::Vector3d& gravity, double floor, double tolerance);

/// A stable resting pose of a rigid set: the face of its convex hull it stands on.
struct RestingPose {
  Eigen::Vector3d gravity;  ///< in the assembly's frame: the face's outward normal
  Support support;          ///< on that face
};

/// Every stable resting pose of `parts` taken as one rigid body: the faces of the convex hull of
/// their vertices (coplanar hull facets merged) whose polygon holds the centre of mass's projection
/// by more than `tolerance`. Ordered by the gravity vector (deterministic).
std::vector<RestingPose> resting_poses(const Assembly& assembly, const std::vector<std::size_t>& parts,
                                       double tolerance);

/// How the whole assembly, taken as one rigid body, rests under one axis-aligned gravity: what
/// tells a Y-up CAD export (standing on a few small parts, or not at all) from its upright pose.
struct AxisRest {
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  Support support;
  double footprint_fraction = 0;   ///< the support polygon's area over the bounds' area across gravity
  std::size_t parts_on_floor = 0;  ///< parts with a vertex on the floor
  double centre_height = 0;        ///< of the centre of mass over the floor (model units)
};

/// The six axis-aligned rests of every part of `assembly`, in the order −z, −y, −x, +z, +y, +x: the
/// up axes CAD systems export with first (Z-up, Y-up).
std::vector<AxisRest> axis_rests(const Assembly& assembly, double tolerance);

/// The rest `--gravity auto` takes: the first of `rests` (axis_rests' order) that stands on at least
/// a third of its footprint, so that a table stays on its legs; where none does, the most stable:
/// a stable one first, then the largest footprint_fraction (to within 1%), then the lowest centre
/// of mass, the first of equals.
const AxisRest& most_stable_rest(const std::vector<AxisRest>& rests);

/// How the whole assembly rests under its own gravity (Assembly::gravity, axis-aligned or not).
AxisRest own_rest(const Assembly& assembly, double tolerance);
/// A poor rest: it does not stand, or stands on under a tenth of its footprint (a few dowels).
bool poor_rest(const AxisRest& rest);

/// How the assembly rests under its own gravity, for a warning: when it does not stand, or stands
/// on under a tenth of its footprint, while the rest --gravity auto would take (most_stable_rest of
/// `rests`) stands on at least a third of it and three times as much, the sentence that says so and
/// which --gravity to pass; empty otherwise.
std::string gravity_hint(const Assembly& assembly, const std::vector<AxisRest>& rests, double tolerance);

/// "on 4 parts, 62% of its footprint" (or "it does not stand").
std::string rest_text(const AxisRest& rest);

}  // namespace blockplan
