// The point of a finite point set's convex hull nearest the origin, in floating point (Gilbert,
// Johnson and Keerthi's algorithm over a support scan). For unit contact normals its distance is the
// removal cone's clearance: max over unit u of min n·u, when positive.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace blockplan::detail {

struct HullNearest {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< nearest point of the hull (≈ 0 when the hull holds the origin)
  double lower_bound = 0;            ///< proven: no hull point is nearer the origin than this (≤ |point|)
  std::vector<std::size_t> support;  ///< indices (≤ 4) whose convex combination is `point`
  std::vector<double> weights;       ///< their barycentric weights, each > 0, summing to 1
  bool converged = false;            ///< false: the iteration cap was reached first
};

/// `points`: m×3 (m ≥ 1), any scale. Stops as soon as the hull is known to come within
/// `near_enough` of the origin, or when the distance is known to relative precision 1e-12.
/// O(m) per iteration; a few tens of iterations on contact normals.
HullNearest nearest_hull_point(const std::vector<Eigen::Vector3d>& points, double near_enough,
                               int max_iterations = 200);

}  // namespace blockplan::detail
