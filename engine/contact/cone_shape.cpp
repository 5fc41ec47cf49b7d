#include "cone_shape.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace blockplan::detail {
namespace {

/// The preferred one of ±d: larger z, then y, then x (so a vertical line reports +z).
Eigen::Vector3d canonical(const Eigen::Vector3d& d) {
  for (int k = 2; k >= 0; --k)
    if (std::abs(d[k]) > 1e-12) return d[k] > 0 ? d : Eigen::Vector3d(-d);
  return d;
}

struct Arc {
  double start = 0;  ///< radians from the plane's first basis vector
  double width = 0;  ///< radians; negative: no direction clears every constraint, by that much
};

/// In a plane: the arc of directions w with w·m ≥ 0 for every unit m in `in_plane` (2-D). 2π when
/// there is no constraint.
Arc feasible_arc(const std::vector<Eigen::Vector2d>& in_plane) {
  if (in_plane.empty()) return {0, 2 * M_PI};
  std::vector<double> angle;
  for (const auto& m : in_plane) angle.push_back(std::atan2(m.y(), m.x()));
  std::sort(angle.begin(), angle.end());
  // the smallest arc holding every constraint direction is the complement of the largest gap
  double gap = angle.front() + 2 * M_PI - angle.back();
  std::size_t after = 0;  // index of the angle that ends the largest gap
  for (std::size_t k = 1; k < angle.size(); ++k)
    if (angle[k] - angle[k - 1] > gap) gap = angle[k] - angle[k - 1], after = k;
  const double spread = 2 * M_PI - gap;
  // w must be within 90° of every direction in [first, first + spread]
  return {angle[after] + spread - M_PI / 2, M_PI - spread};
}

Eigen::Vector3d on_arc(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2, double a) {
  return (std::cos(a) * b1 + std::sin(a) * b2).normalized();
}

/// Twice the signed area of the 2-D triangle (o, a, b): positive when it turns left.
double turn(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Indices of the convex hull's corners of 2-D points, counter-clockwise (Andrew's monotone chain;
/// points on a hull edge are not corners).
std::vector<std::size_t> hull_corners(const std::vector<Eigen::Vector2d>& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x() != p[b].x() ? p[a].x() < p[b].x() : p[a].y() < p[b].y();
  });
  if (order.size() < 3) return order;
  std::vector<std::size_t> hull(2 * order.size());
  std::size_t k = 0;
  for (std::size_t i : order) {  // lower chain
    while (k >= 2 && turn(p[hull[k - 2]], p[hull[k - 1]], p[i]) <= 0) --k;
    hull[k++] = i;
  }
  for (std::size_t j = order.size() - 1, lower = k + 1; j-- > 0;) {  // upper chain
    const std::size_t i = order[j];
    while (k >= lower && turn(p[hull[k - 2]], p[hull[k - 1]], p[i]) <= 0) --k;
    hull[k++] = i;
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

/// Van Oosterom & Strackee.
double spherical_triangle_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double num = std::abs(a.dot(b.cross(c)));
  const double den = 1 + a.dot(b) + b.dot(c) + c.dot(a);
  return 2 * std::atan2(num, den);
}

Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d other = std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(other).normalized();
}

DirectionRank direction_rank(const std::vector<Eigen::Vector3d>& directions) {
  DirectionRank out;
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  for (const auto& d : directions) gram += d * d.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(gram);
  const Eigen::Vector3d values = eigen.eigenvalues().cwiseMax(0);  // ascending
  for (int k = 0; k < 3; ++k) out.axes.col(k) = eigen.eigenvectors().col(2 - k);
  // singular values above 1e-3 of the largest: eigenvalues above 1e-6 of it
  for (int k = 0; k < 3; ++k) out.rank += values[k] > 1e-6 * values[2] && values[2] > 0;
  return out;
}

void shape_interior_cone(Freedom& f) {
  f.type = FreedomType::cone;
  const auto& n = f.normals;
  if (n.empty()) {
    f.shape = ConeShape::sphere;
    f.axis = Eigen::Vector3d::UnitZ();
    f.clearance = 1;
    f.solid_angle = 4 * M_PI;
    return;
  }
  const DirectionRank r = direction_rank(n);
  if (r.rank == 1) {
    f.shape = ConeShape::half_space;
    f.solid_angle = 2 * M_PI;
    return;
  }
  if (r.rank == 2) {  // a lune whose edge is perpendicular to every normal
    f.shape = ConeShape::wedge;
    f.plane_normal = canonical(r.axes.col(2));
    const Eigen::Vector3d b1 = any_perpendicular(f.plane_normal), b2 = f.plane_normal.cross(b1);
    std::vector<Eigen::Vector2d> in_plane;
    for (const auto& m : n) in_plane.emplace_back(Eigen::Vector2d(m.dot(b1), m.dot(b2)).normalized());
    const Arc arc = feasible_arc(in_plane);
    f.arc_start = on_arc(b1, b2, arc.start);
    f.arc_angle = std::max(0.0, arc.width);
    f.solid_angle = 2 * f.arc_angle;
    return;
  }
  f.shape = ConeShape::pointed;
  // Every normal clears the axis (n·axis ≥ clearance > 0), so their central projections onto the
  // plane tangent at the axis are finite; the cone's bounding normals are the corners of their hull,
  // and its corner rays lie where two neighbouring bounding planes meet.
  const Eigen::Vector3d b1 = any_perpendicular(f.axis), b2 = f.axis.cross(b1);
  std::vector<Eigen::Vector2d> projected;
  projected.reserve(n.size());
  for (const auto& m : n) projected.emplace_back(m.dot(b1) / m.dot(f.axis), m.dot(b2) / m.dot(f.axis));
  const std::vector<std::size_t> hull = hull_corners(projected);
  std::vector<Eigen::Vector3d> corners;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector3d c = n[hull[k]].cross(n[hull[(k + 1) % hull.size()]]);
    if (c.norm() < 1e-9) continue;
    // neighbours counter-clockwise about the axis meet along e_k × e_k+1, on the axis's side
    // (det(axis, e_k, e_k+1) > 0): no sign test, which rounding decides for a corner ⊥ the axis
    const Eigen::Vector3d d = c.normalized();
    bool known = false;
    for (const auto& e : corners) known = known || e.dot(d) > 1 - 1e-9;
    if (!known) corners.push_back(d);
  }
  std::sort(corners.begin(), corners.end(), [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    return std::atan2(p.dot(b2), p.dot(b1)) < std::atan2(q.dot(b2), q.dot(b1));
  });
  f.rays = corners;
  f.solid_angle = 0;
  for (std::size_t k = 0; k < corners.size(); ++k)
    f.solid_angle += spherical_triangle_area(f.axis, corners[k], corners[(k + 1) % corners.size()]);
}

namespace {

/// The cone lies in the line through `line`: which of its two directions the normals allow. The
/// line is refitted to every balanced normal (the given equalities and those of `rest` nearly
/// perpendicular to it), so that it does not lean towards the few the caller started from.
void shape_line(Freedom& f, const Eigen::Vector3d& line, const std::vector<Eigen::Vector3d>& equalities,
                const std::vector<Eigen::Vector3d>& rest, double tol) {
  std::vector<Eigen::Vector3d> balanced = equalities;
  for (const auto& m : rest)
    if (std::abs(m.dot(line)) < kBalancedReach) balanced.push_back(m);
  const DirectionRank fit = direction_rank(balanced);
  const Eigen::Vector3d d = canonical(fit.rank == 2 && fit.axes.col(2).dot(line) != 0 ? fit.axes.col(2) : line);
  bool forward = true, backward = true;
  for (const auto& m : rest) {
    if (std::abs(m.dot(d)) < kBalancedReach) continue;  // balanced too: a facet tilted by mesh noise
    forward = forward && m.dot(d) >= -tol;
    backward = backward && m.dot(d) <= tol;
  }
  f.rays.clear();
  if (forward && backward) {
    f.type = FreedomType::line;
    f.rays = {d, -d};
    f.axis = d;
  } else if (forward || backward) {
    f.type = FreedomType::ray;
    f.axis = forward ? d : Eigen::Vector3d(-d);
    f.rays = {f.axis};
  } else {
    f.type = FreedomType::locked;
    f.axis.setZero();
  }
}

}  // namespace

void shape_flat_cone(Freedom& f, const std::vector<Eigen::Vector3d>& equalities,
                     const std::vector<Eigen::Vector3d>& rest, double tol) {
  f.type = FreedomType::locked;
  f.axis.setZero();
  const DirectionRank r = direction_rank(equalities);
  if (r.rank >= 3) return;
  if (r.rank == 2) return shape_line(f, r.axes.col(2), equalities, rest, tol);
  // rank 1: the cone lies in the plane orthogonal to the equalities
  const Eigen::Vector3d plane_normal = canonical(r.axes.col(0));
  const Eigen::Vector3d b1 = any_perpendicular(plane_normal), b2 = plane_normal.cross(b1);
  std::vector<Eigen::Vector2d> in_plane;
  for (const auto& m : rest) {
    const Eigen::Vector2d q(m.dot(b1), m.dot(b2));
    if (q.norm() >= kBalancedReach) in_plane.push_back(q.normalized());
  }
  const Arc arc = feasible_arc(in_plane);
  if (arc.width > tol) {
    f.type = FreedomType::fan;
    f.plane_normal = plane_normal;
    f.arc_start = on_arc(b1, b2, arc.start);
    f.arc_angle = arc.width;
    f.axis = arc.width >= 2 * M_PI ? canonical(f.arc_start) : on_arc(b1, b2, arc.start + arc.width / 2);
    return;
  }
  // The arc closed up to a direction (or not even that): a ray, a line (two antipodal in-plane
  // normals leave both ways along their common perpendicular), or nothing.
  shape_line(f, on_arc(b1, b2, arc.start + arc.width / 2), equalities, rest, tol);
}

}  // namespace blockplan::detail
