// The convex-hull steps of resting_poses, for PoseMemo to build a set's hull from its parts' hulls.
#pragma once

#include <optional>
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

/// The pose of resting_poses_of(points, centre_of_mass, tolerance) whose gravity is `normal`, an
/// axis (one component ±1, the others 0), found without the hull when that is certain to give
/// the same pose, bit for bit: the points farthest along the axis are exactly on one plane, and
/// every other point lies at least 1e-3 of the points' extent below it. Then the hull has a face
/// on that plane whose facets no neighbour's merges with (their tilt is beyond the 1e-4 rad the
/// faces are merged within), and no other face points within 1e-3 rad of the axis. Nothing when
/// that is not certain, or when that face holds no stable pose (then the hull decides which does).
std::optional<RestingPose> pose_facing_axis(const std::vector<Eigen::Vector3d>& points,
                                            const Eigen::Vector3d& centre_of_mass, const Eigen::Vector3d& normal,
                                            double tolerance);

}  // namespace blockplan::detail
