// What both cone classifiers share once they know the cone's interior (its most-free axis) or the
// constraints it must meet with equality: the cone's shape, corners, arcs and solid angle.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "blockplan/freedom.hpp"

namespace blockplan::detail {

/// `f.normals` (unit) hold a cone with interior about `f.axis` (unit), clearance `f.clearance` > 0:
/// sets the 3-DOF shape (half-space, wedge or pointed with its corner rays) and the solid angle.
/// O(m log m) in the number of normals.
void shape_interior_cone(Freedom& f);

/// A normal along which the cone (widened by the tolerance) reaches less than this is balanced by
/// the others: an equality. Well above the tolerance, because facets of a real mesh that should be
/// parallel (a bore's wall and its axis) are tilted by float noise of a few 1e-4.
constexpr double kBalancedReach = 1e-3;

/// The cone of `f.normals` has no interior: `equalities` (k×3) are normals it meets with equality and
/// `rest` the others. Sets locked, ray, line or fan. The rest may still hold equalities the caller did
/// not find (normals that, seen in the equalities' orthogonal space, balance each other): they are
/// found here, so a partial equality set is enough.
void shape_flat_cone(Freedom& f, const std::vector<Eigen::Vector3d>& equalities,
                     const std::vector<Eigen::Vector3d>& rest, double tolerance);

/// Unit normals, sorted, exact repeats removed: the same constraint from two contacts (a post's
/// two holes have the same facet normals) counts once, and the order of the input does not matter.
std::vector<Eigen::Vector3d> unique_unit_normals(const std::vector<Eigen::Vector3d>& normals);

/// local_freedom of normals unique_unit_normals has already made unit, sorted and free of repeats.
Freedom local_freedom_of_unique(std::vector<Eigen::Vector3d> normals, const FreedomOptions& options);

/// The rank of a set of directions (singular values above 1e-3 of the largest) and the eigenvectors
/// of its 3×3 Gram matrix, largest first: for rank 1 the first spans the set, for rank 2 the last is
/// its normal.
struct DirectionRank {
  int rank = 0;
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
DirectionRank direction_rank(const std::vector<Eigen::Vector3d>& directions);

/// Solid angle (steradians) of the spherical triangle with unit corners a, b, c.
double spherical_triangle_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
/// A unit vector perpendicular to v (unit), chosen the same way everywhere.
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& v);

}  // namespace blockplan::detail
