// Cone classification in floating point: the hull of the normals nearest the origin (GJK) gives
// the cone's interior; without one, the normals that hold the origin between them are equalities.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "blockplan/freedom.hpp"
#include "cone_shape.hpp"
#include "hull_nearest.hpp"

namespace blockplan {
namespace {

constexpr double kGolden = 0.6180339887498949;  // frac of the golden ratio

/// Arvo's area-preserving map from the unit square onto the spherical triangle (a, b, c).
Eigen::Vector3d sample_spherical_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                          double u, double v) {
  const double area = detail::spherical_triangle_area(a, b, c);
  auto angle_at = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
    const Eigen::Vector3d t1 = (q - p.dot(q) * p).normalized(), t2 = (r - p.dot(r) * p).normalized();
    return std::acos(std::clamp(t1.dot(t2), -1.0, 1.0));
  };
  const double alpha = angle_at(a, b, c);
  const double cos_c = std::clamp(a.dot(b), -1.0, 1.0);
  const double area_hat = u * area;
  const double s = std::sin(area_hat - alpha), t = std::cos(area_hat - alpha);
  const double uu = t - std::cos(alpha), vv = s + std::sin(alpha) * cos_c;
  const double q =
      std::clamp(((vv * t - uu * s) * std::cos(alpha) - vv) / ((vv * s + uu * t) * std::sin(alpha)), -1.0, 1.0);
  const Eigen::Vector3d c_hat = q * a + std::sqrt(std::max(0.0, 1 - q * q)) * (c - c.dot(a) * a).normalized();
  const double z = 1 - v * (1 - c_hat.dot(b));
  return (z * b + std::sqrt(std::max(0.0, 1 - z * z)) * (c_hat - c_hat.dot(b) * b).normalized()).normalized();
}

}  // namespace

int Freedom::dof() const {
  switch (type) {
    case FreedomType::locked:
      return 0;
    case FreedomType::ray:
    case FreedomType::line:
      return 1;
    case FreedomType::fan:
      return 2;
    case FreedomType::cone:
      return 3;
  }
  return 0;
}

bool Freedom::allows(const Eigen::Vector3d& u, double tolerance) const {
  if (type == FreedomType::locked) return false;
  if (type == FreedomType::cone) {
    for (const auto& n : normals)
      if (n.dot(u) < -tolerance) return false;
    return true;
  }
  // A cone without interior lies in a line or a plane: u must lie there too (to the reach below
  // which a normal counts as balanced), and only the normals that are not balanced across that
  // line or plane bound it; a balanced one, tilted by mesh noise, would refuse its own axis.
  const double off = type == FreedomType::fan ? std::abs(u.dot(plane_normal)) : u.cross(axis).norm();
  if (off > detail::kBalancedReach) return false;
  for (const auto& n : normals) {
    const double across =
        type == FreedomType::fan ? (n - n.dot(plane_normal) * plane_normal).norm() : std::abs(n.dot(axis));
    if (across >= detail::kBalancedReach && n.dot(u) < -tolerance) return false;
  }
  return true;
}

namespace detail {

std::vector<Eigen::Vector3d> unique_unit_normals(const std::vector<Eigen::Vector3d>& normals) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& n : normals)
    if (n.norm() > 0) out.push_back(n.normalized());
  const auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() != b.y() ? a.y() < b.y() : a.z() < b.z();
  };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() <= 1e-12; }),
            out.end());
  return out;
}

}  // namespace detail

namespace {

/// A normal that holds the origin in the hull with this much weight or more is an equality: every
/// direction of the cone is within tolerance / weight of its plane, the reach below which the exact
/// classifier also calls a normal balanced.
constexpr double kEqualityWeight = 0.01;

/// Classifies `f.normals` (unit, non-empty); `with_shape`: also the 3-DOF cone's shape, corners and
/// solid angle, which the lock test does not need.
void classify(Freedom& f, const FreedomOptions& options, bool with_shape) {
  const double tol = options.tolerance;
  const auto& n = f.normals;
  const detail::HullNearest nearest = detail::nearest_hull_point(n, tol);
  // GJK stalls only when thousands of normals lie within rounding of the hull's nearest face
  if (!nearest.converged) {
    f = local_freedom_exact(n, options);
    return;
  }
  if (nearest.point.norm() > tol) {
    f.type = FreedomType::cone;
    f.axis = nearest.point.normalized();
    f.clearance = nearest.point.norm();
    if (with_shape) detail::shape_interior_cone(f);
    return;
  }
  std::vector<Eigen::Vector3d> equalities, rest;
  std::vector<char> is_equality(n.size(), 0);
  for (std::size_t k = 0; k < nearest.support.size(); ++k)
    if (nearest.weights[k] >= kEqualityWeight) is_equality[nearest.support[k]] = 1;
  for (std::size_t i = 0; i < n.size(); ++i) (is_equality[i] ? equalities : rest).push_back(n[i]);
  detail::shape_flat_cone(f, equalities, rest, tol);
}

Freedom classify(std::vector<Eigen::Vector3d> normals, const FreedomOptions& options) {
  Freedom f;
  f.normals = std::move(normals);
  if (f.normals.empty()) detail::shape_interior_cone(f);
  else classify(f, options, true);
  return f;
}

}  // namespace

FreedomType freedom_type(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options) {
  Freedom f;
  f.normals.reserve(normals.size());
  for (const auto& n : normals)
    if (n.squaredNorm() > 0) f.normals.push_back(n.normalized());
  if (f.normals.empty()) return FreedomType::cone;
  classify(f, options, false);
  return f.type;
}

namespace detail {

Freedom local_freedom_of_unique(std::vector<Eigen::Vector3d> normals, const FreedomOptions& options) {
  return classify(std::move(normals), options);
}

}  // namespace detail

Freedom local_freedom(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options) {
  return classify(detail::unique_unit_normals(normals), options);
}

std::vector<Eigen::Vector3d> sample_directions(const Freedom& f, int count) {
  std::vector<Eigen::Vector3d> out;
  if (count <= 0) return out;
  switch (f.type) {
    case FreedomType::locked:
      return out;
    case FreedomType::ray:
    case FreedomType::line:
      return f.rays;
    case FreedomType::fan: {
      const Eigen::Vector3d b2 = f.plane_normal.cross(f.arc_start);
      const bool full = f.arc_angle >= 2 * M_PI - 1e-12;
      for (int k = 0; k < count; ++k) {
        const double a = full ? 2 * M_PI * k / count : f.arc_angle * (k + 0.5) / count;
        out.push_back((std::cos(a) * f.arc_start + std::sin(a) * b2).normalized());
      }
      return out;
    }
    case FreedomType::cone:
      break;
  }
  // area-uniform: z uniform along an axis (Archimedes), azimuth by the golden ratio
  auto spiral = [&](const Eigen::Vector3d& pole, const Eigen::Vector3d& start, double z_lo, double z_hi,
                    double azimuth_width) {
    const Eigen::Vector3d b2 = pole.cross(start);
    for (int k = 0; k < count; ++k) {
      const double z = z_hi - (z_hi - z_lo) * (k + 0.5) / count;
      const double a = azimuth_width * std::fmod(k * kGolden, 1.0);
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      out.push_back((z * pole + r * (std::cos(a) * start + std::sin(a) * b2)).normalized());
    }
  };
  switch (f.shape) {
    case ConeShape::sphere:
      spiral(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), -1, 1, 2 * M_PI);
      break;
    case ConeShape::half_space:
      spiral(f.axis, detail::any_perpendicular(f.axis), 0, 1, 2 * M_PI);
      break;
    case ConeShape::wedge:
      spiral(f.plane_normal, f.arc_start, -1, 1, f.arc_angle);
      break;
    case ConeShape::pointed: {
      // split among the triangles (axis, corner k, corner k+1) by area, largest remainders first
      const std::size_t m = f.rays.size();
      std::vector<double> area(m);
      for (std::size_t k = 0; k < m; ++k)
        area[k] = detail::spherical_triangle_area(f.axis, f.rays[k], f.rays[(k + 1) % m]);
      std::vector<int> share(m);
      std::vector<std::pair<double, std::size_t>> remainder;
      int given = 0;
      for (std::size_t k = 0; k < m; ++k) {
        const double exact = count * area[k] / f.solid_angle;
        share[k] = static_cast<int>(std::floor(exact));
        given += share[k];
        remainder.push_back({exact - share[k], k});
      }
      std::stable_sort(remainder.begin(), remainder.end(), [](auto& p, auto& q) { return p.first > q.first; });
      for (int k = 0; given < count; ++k, ++given) ++share[remainder[static_cast<std::size_t>(k) % m].second];
      for (std::size_t k = 0; k < m; ++k)
        for (int i = 0; i < share[k]; ++i)
          out.push_back(sample_spherical_triangle(f.axis, f.rays[k], f.rays[(k + 1) % m], (i + 0.5) / share[k],
                                                  std::fmod(i * kGolden + 0.5, 1.0)));
      break;
    }
  }
  return out;
}

}  // namespace blockplan
