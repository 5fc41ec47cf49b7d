// The reference cone classifier, exact: CGAL's LP/QP solver over three variables (seen only here).
// It solves one exact program per normal, so it is for tests, benchmarks and local_freedom's rare
// fallback, not for planning.
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <optional>

#include "blockplan/freedom.hpp"
#include "cone_shape.hpp"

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

Freedom classify_exactly(std::vector<Eigen::Vector3d> normals, const FreedomOptions& options) {
  Freedom f;
  const double tol = options.tolerance;
  f.normals = std::move(normals);
  const auto& n = f.normals;
  if (n.empty()) {
    detail::shape_interior_cone(f);
    return f;
  }
  // A 3-DOF cone has an axis clearing every normal by more than the tolerance.
  if (const auto u = shortest_clearing(n, tol); u && 1 / u->norm() > tol) {
    f.axis = u->normalized();
    f.clearance = 1 / u->norm();
    detail::shape_interior_cone(f);
    return f;
  }
  // No interior: the normals the cone cannot lean along (balanced by others) are equalities; the
  // cone lives in their orthogonal space.
  std::vector<Eigen::Vector3d> equalities, rest;
  for (std::size_t i = 0; i < n.size(); ++i)
    (reach_along(n, i, tol) < detail::kBalancedReach ? equalities : rest).push_back(n[i]);
  detail::shape_flat_cone(f, equalities, rest, tol);
  return f;
}

}  // namespace

Freedom local_freedom_exact(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options) {
  return classify_exactly(detail::unique_unit_normals(normals), options);
}

}  // namespace blockplan
