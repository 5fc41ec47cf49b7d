// The convex-hull steps of resting_poses, for PoseMemo to build a set's hull from its parts' hulls.
#pragma once

#include <vector>

#include <Eigen/Core>
#include "blockplan/stability.hpp"

namespace blockplan::detail {

/// `mesh`'s vertices added to `points`.
void append_vertices(const TriMesh& mesh, std::vector<Eigen::Vector3d>& points);

/// The points on the boundary of the convex hull of `points` (corners, and points on its faces and
/// edges), sorted; all of `points` if they span no solid.
std::vector<Eigen::Vector3d> hull_corners(const std::vector<Eigen::Vector3d>& points);

/// The stable resting poses of a rigid body whose vertices are `points` (or include its hull's
/// boundary points: the answer is the same), as resting_poses.
std::vector<RestingPose> resting_poses_of(const std::vector<Eigen::Vector3d>& points,
                                          const Eigen::Vector3d& centre_of_mass, double tolerance);

}  // namespace blockplan::detail
