// Cone classification with CGAL's exact linear/quadratic programming (seen only here).
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

#include "blockplan/freedom.hpp"

namespace blockplan {
namespace {

using Program = CGAL::Quadratic_program<double>;
using Solution = CGAL::Quadratic_program_solution<CGAL::Gmpzf>;

/// Bland's rule: full pricing, no cycling. The default partial pricing trips an internal
/// precondition on some degenerate programs (many normals on few distinct planes); ours are tiny.
CGAL::Quadratic_program_options solver_options() {
  CGAL::Quadratic_program_options options;
  options.set_pricing_strategy(CGAL::QP_BLAND);
  return options;
}

constexpr double kGolden = 0.6180339887498949;  // frac of the golden ratio

/// The shortest u with n·u ≥ 1 for every normal n (|u_k| ≤ 1/tol), if any. Its direction is the
/// most-free axis and 1/|u| its clearance (max over unit u of min n·u): the dual of the point of the
/// normals' hull nearest the origin, with three variables whatever the number of normals, which is
/// where the exact solver is fast.
std::optional<Eigen::Vector3d> shortest_clearing(const std::vector<Eigen::Vector3d>& n, double tol) {
  Program qp(CGAL::LARGER, true, -1 / tol, true, 1 / tol);
  for (int k = 0; k < 3; ++k) qp.set_d(k, k, 2.0);
  for (std::size_t i = 0; i < n.size(); ++i) {
    for (int k = 0; k < 3; ++k) qp.set_a(k, static_cast<int>(i), n[i][k]);
    qp.set_b(static_cast<int>(i), 1.0);
  }
  const Solution s = CGAL::solve_quadratic_program(qp, CGAL::Gmpzf(), solver_options());
  if (s.is_infeasible()) return std::nullopt;
  Eigen::Vector3d u;
  int k = 0;
  for (auto it = s.variable_values_begin(); it != s.variable_values_end() && k < 3; ++it) u[k++] = CGAL::to_double(*it);
  return u;
}

/// How far the cone, widened by `tol`, reaches along n_i: max n_i·u over n_j·u ≥ −tol for all j and
/// |u_k| ≤ 1. About zero exactly when n_i is balanced by the others (the cone lies in its plane).
double reach_along(const std::vector<Eigen::Vector3d>& n, std::size_t i, double tol) {
  Program lp(CGAL::LARGER, true, -1, true, 1);
  for (std::size_t j = 0; j < n.size(); ++j) {
    for (int k = 0; k < 3; ++k) lp.set_a(k, static_cast<int>(j), n[j][k]);
    lp.set_b(static_cast<int>(j), -tol);
  }
  for (int k = 0; k < 3; ++k) lp.set_c(k, -n[i][k]);  // minimise −n_i·u
  const Solution s = CGAL::solve_linear_program(lp, CGAL::Gmpzf(), solver_options());
  return -CGAL::to_double(s.objective_value());
}

Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d other = std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(other).normalized();
}

/// The preferred one of ±d: larger z, then y, then x (so a vertical line reports +z).
Eigen::Vector3d canonical(const Eigen::Vector3d& d) {
  for (int k = 2; k >= 0; --k)
    if (std::abs(d[k]) > 1e-12) return d[k] > 0 ? d : Eigen::Vector3d(-d);
  return d;
}

/// In the plane spanned by (b1, b2): the arc of directions w with w·m ≥ 0 for every m in `in_plane`
/// (2D vectors); returns (start angle, width). Width 2π when there is no constraint.
std::pair<double, double> feasible_arc(const std::vector<Eigen::Vector2d>& in_plane) {
  if (in_plane.empty()) return {0, 2 * M_PI};
  std::vector<double> angle;
  for (const auto& m : in_plane) angle.push_back(std::atan2(m.y(), m.x()));
  std::sort(angle.begin(), angle.end());
  // the smallest arc holding every constraint direction is the complement of the largest gap
  double gap = angle.front() + 2 * M_PI - angle.back();
  std::size_t after = 0;  // index of the angle that ends the largest gap
  for (std::size_t k = 1; k < angle.size(); ++k)
    if (angle[k] - angle[k - 1] > gap) gap = angle[k] - angle[k - 1], after = k;
  const double first = angle[after], spread = 2 * M_PI - gap;
  const double last = first + spread;
  // w must be within 90° of every direction in [first, last]
  return {last - M_PI / 2, std::max(0.0, M_PI - spread)};
}

Eigen::Vector3d on_arc(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2, double a) {
  return (std::cos(a) * b1 + std::sin(a) * b2).normalized();
}

/// Solid angle of the spherical triangle (a, b, c) (Van Oosterom & Strackee).
double spherical_triangle_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double num = std::abs(a.dot(b.cross(c)));
  const double den = 1 + a.dot(b) + b.dot(c) + c.dot(a);
  return 2 * std::atan2(num, den);
}

void classify_cone(Freedom& f, const std::vector<Eigen::Vector3d>& n, double tol) {
  f.type = FreedomType::cone;
  if (n.empty()) {
    f.shape = ConeShape::sphere;
    f.axis = Eigen::Vector3d::UnitZ();
    f.clearance = 1;
    f.solid_angle = 4 * M_PI;
    return;
  }
  Eigen::Matrix<double, Eigen::Dynamic, 3> rows(static_cast<Eigen::Index>(n.size()), 3);
  for (std::size_t i = 0; i < n.size(); ++i) rows.row(static_cast<Eigen::Index>(i)) = n[i].transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeFullV);
  const auto sv = svd.singularValues();
  const int rank = static_cast<int>((sv.array() > 1e-3 * sv(0)).count());
  if (rank == 1) {
    f.shape = ConeShape::half_space;
    f.solid_angle = 2 * M_PI;
    return;
  }
  if (rank == 2) {  // a lune whose edge is perpendicular to every normal
    f.shape = ConeShape::wedge;
    f.plane_normal = canonical(svd.matrixV().col(2));
    const Eigen::Vector3d b1 = any_perpendicular(f.plane_normal), b2 = f.plane_normal.cross(b1);
    std::vector<Eigen::Vector2d> in_plane;
    for (const auto& m : n) in_plane.emplace_back(m.dot(b1), m.dot(b2));
    const auto [start, width] = feasible_arc(in_plane);
    f.arc_start = on_arc(b1, b2, start);
    f.arc_angle = width;
    f.solid_angle = 2 * width;
    return;
  }
  f.shape = ConeShape::pointed;
  // corners: intersections of two constraint planes that satisfy all constraints
  std::vector<Eigen::Vector3d> corners;
  for (std::size_t i = 0; i < n.size(); ++i)
    for (std::size_t j = i + 1; j < n.size(); ++j) {
      const Eigen::Vector3d c = n[i].cross(n[j]);
      if (c.norm() < 1e-9) continue;
      for (const Eigen::Vector3d& d : {Eigen::Vector3d(c.normalized()), Eigen::Vector3d(-c.normalized())}) {
        bool inside = true;
        for (const auto& m : n) inside = inside && m.dot(d) >= -tol;
        bool known = false;
        for (const auto& e : corners) known = known || e.dot(d) > 1 - 1e-9;
        if (inside && !known) corners.push_back(d);
      }
    }
  const Eigen::Vector3d b1 = any_perpendicular(f.axis), b2 = f.axis.cross(b1);
  std::sort(corners.begin(), corners.end(), [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    return std::atan2(p.dot(b2), p.dot(b1)) < std::atan2(q.dot(b2), q.dot(b1));
  });
  f.rays = corners;
  for (std::size_t k = 0; k < corners.size(); ++k)
    f.solid_angle += spherical_triangle_area(f.axis, corners[k], corners[(k + 1) % corners.size()]);
}

/// Arvo's area-preserving map from the unit square onto the spherical triangle (a, b, c).
Eigen::Vector3d sample_spherical_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                          double u, double v) {
  const double area = spherical_triangle_area(a, b, c);
  auto angle_at = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
    const Eigen::Vector3d t1 = (q - p.dot(q) * p).normalized(), t2 = (r - p.dot(r) * p).normalized();
    return std::acos(std::clamp(t1.dot(t2), -1.0, 1.0));
  };
  const double alpha = angle_at(a, b, c);
  const double cos_c = std::clamp(a.dot(b), -1.0, 1.0);
  const double area_hat = u * area;
  const double s = std::sin(area_hat - alpha), t = std::cos(area_hat - alpha);
  const double uu = t - std::cos(alpha), vv = s + std::sin(alpha) * cos_c;
  const double q = std::clamp(((vv * t - uu * s) * std::cos(alpha) - vv) / ((vv * s + uu * t) * std::sin(alpha)), -1.0, 1.0);
  const Eigen::Vector3d c_hat = q * a + std::sqrt(std::max(0.0, 1 - q * q)) * (c - c.dot(a) * a).normalized();
  const double z = 1 - v * (1 - c_hat.dot(b));
  return (z * b + std::sqrt(std::max(0.0, 1 - z * z)) * (c_hat - c_hat.dot(b) * b).normalized()).normalized();
}

}  // namespace

const char* freedom_type_name(FreedomType type) {
  switch (type) {
    case FreedomType::locked: return "locked";
    case FreedomType::ray: return "ray";
    case FreedomType::line: return "line";
    case FreedomType::fan: return "fan";
    case FreedomType::cone: return "cone";
  }
  return "?";
}

int Freedom::dof() const {
  switch (type) {
    case FreedomType::locked: return 0;
    case FreedomType::ray:
    case FreedomType::line: return 1;
    case FreedomType::fan: return 2;
    case FreedomType::cone: return 3;
  }
  return 0;
}

bool Freedom::allows(const Eigen::Vector3d& u, double tolerance) const {
  if (type == FreedomType::locked) return false;
  for (const auto& n : normals)
    if (n.dot(u) < -tolerance) return false;
  return true;
}

namespace {

/// Unit normals, sorted, exact repeats removed: the same constraint from two contacts (a post's
/// two holes have the same facet normals) counts once.
std::vector<Eigen::Vector3d> canonical_normals(const std::vector<Eigen::Vector3d>& normals) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& n : normals)
    if (n.norm() > 0) out.push_back(n.normalized());
  const auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() != b.y() ? a.y() < b.y() : a.z() < b.z();
  };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
              return (a - b).norm() <= 1e-12;
            }),
            out.end());
  return out;
}

Freedom classify(std::vector<Eigen::Vector3d> normals, const FreedomOptions& options);

}  // namespace

// Identical parts in identical surroundings (fasteners, generated modules) ask the same question
// many times: the answer depends only on the set of normals, so it is remembered.
using AnswerKey = std::pair<std::vector<double>, double>;
std::mutex answers_mutex;
std::map<AnswerKey, Freedom> answers;

void forget_freedom_answers() {
  std::lock_guard<std::mutex> lock(answers_mutex);
  answers.clear();
}

Freedom local_freedom(const std::vector<Eigen::Vector3d>& normals_in, const FreedomOptions& options) {
  using Key = AnswerKey;
  auto& mutex = answers_mutex;
  auto& cache = answers;
  std::vector<Eigen::Vector3d> normals = canonical_normals(normals_in);
  Key key{{}, options.tolerance};
  for (const auto& n : normals) key.first.insert(key.first.end(), {n.x(), n.y(), n.z()});
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  Freedom f = classify(std::move(normals), options);
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() > 100000) cache.clear();  // bounded memory on endless streams of new sets
  cache.emplace(std::move(key), f);
  return f;
}

namespace {

Freedom classify(std::vector<Eigen::Vector3d> normals, const FreedomOptions& options) {
  Freedom f;
  const double tol = options.tolerance;
  f.normals = std::move(normals);
  const auto& n = f.normals;
  if (n.empty()) {
    classify_cone(f, n, tol);
    return f;
  }
  // A 3-DOF cone has an axis clearing every normal by more than the tolerance.
  if (const auto u = shortest_clearing(n, tol); u && 1 / u->norm() > tol) {
    f.axis = u->normalized();
    f.clearance = 1 / u->norm();
    classify_cone(f, n, tol);
    return f;
  }
  // No interior: the normals the cone cannot lean along (balanced by others) are equalities; the
  // cone lives in their orthogonal space.
  constexpr double kBalancedReach = 1e-3;
  std::vector<char> balanced(n.size(), 0);
  for (std::size_t i = 0; i < n.size(); ++i) balanced[i] = reach_along(n, i, tol) < kBalancedReach;
  Eigen::Matrix<double, Eigen::Dynamic, 3> eq(0, 3);
  std::vector<Eigen::Vector3d> rest;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (balanced[i]) {
      eq.conservativeResize(eq.rows() + 1, 3);
      eq.row(eq.rows() - 1) = n[i].transpose();
    } else {
      rest.push_back(n[i]);
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(eq, Eigen::ComputeFullV);
  const auto sv = svd.singularValues();
  const int rank = static_cast<int>((sv.array() > 1e-3 * sv(0)).count());
  if (rank >= 3) return f;  // locked
  if (rank == 2) {
    const Eigen::Vector3d d = canonical(svd.matrixV().col(2));
    bool forward = true, backward = true;
    for (const auto& m : rest) {
      forward = forward && m.dot(d) >= -tol;
      backward = backward && m.dot(d) <= tol;
    }
    if (forward && backward) {
      f.type = FreedomType::line;
      f.rays = {d, -d};
      f.axis = d;
    } else if (forward || backward) {
      f.type = FreedomType::ray;
      f.axis = forward ? d : Eigen::Vector3d(-d);
      f.rays = {f.axis};
    }
    return f;
  }
  // rank 1: a fan in the plane orthogonal to the balanced normals
  f.type = FreedomType::fan;
  f.plane_normal = canonical(svd.matrixV().col(0));
  const Eigen::Vector3d b1 = any_perpendicular(f.plane_normal), b2 = f.plane_normal.cross(b1);
  std::vector<Eigen::Vector2d> in_plane;
  for (const auto& m : rest) {
    const Eigen::Vector2d q(m.dot(b1), m.dot(b2));
    if (q.norm() > tol) in_plane.push_back(q.normalized());
  }
  const auto [start, width] = feasible_arc(in_plane);
  f.arc_start = on_arc(b1, b2, start);
  f.arc_angle = width;
  f.axis = width >= 2 * M_PI ? canonical(f.arc_start) : on_arc(b1, b2, start + width / 2);
  if (width <= tol) {  // the arc closed up: a single ray
    f.type = FreedomType::ray;
    f.rays = {f.axis};
  }
  return f;
}

}  // namespace

std::vector<Eigen::Vector3d> sample_directions(const Freedom& f, int count) {
  std::vector<Eigen::Vector3d> out;
  if (count <= 0) return out;
  switch (f.type) {
    case FreedomType::locked: return out;
    case FreedomType::ray:
    case FreedomType::line: return f.rays;
    case FreedomType::fan: {
      const Eigen::Vector3d b2 = f.plane_normal.cross(f.arc_start);
      const bool full = f.arc_angle >= 2 * M_PI - 1e-12;
      for (int k = 0; k < count; ++k) {
        const double a = full ? 2 * M_PI * k / count : f.arc_angle * (k + 0.5) / count;
        out.push_back((std::cos(a) * f.arc_start + std::sin(a) * b2).normalized());
      }
      return out;
    }
    case FreedomType::cone: break;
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
    case ConeShape::sphere: spiral(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), -1, 1, 2 * M_PI); break;
    case ConeShape::half_space: spiral(f.axis, any_perpendicular(f.axis), 0, 1, 2 * M_PI); break;
    case ConeShape::wedge: spiral(f.plane_normal, f.arc_start, -1, 1, f.arc_angle); break;
    case ConeShape::pointed: {
      // split among the triangles (axis, corner k, corner k+1) by area, largest remainders first
      const std::size_t m = f.rays.size();
      std::vector<double> area(m);
      for (std::size_t k = 0; k < m; ++k) area[k] = spherical_triangle_area(f.axis, f.rays[k], f.rays[(k + 1) % m]);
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
