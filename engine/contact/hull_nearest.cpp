#include "hull_nearest.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace blockplan::detail {
namespace {

struct SimplexNearest {
  Eigen::Vector3d point;
  std::vector<std::size_t> support;
  std::vector<double> weights;
};

/// Nearest point of the simplex spanned by ≤ 4 points: the smallest among the affine projections of
/// the origin onto each face that fall inside their face. Brute force over the 15 faces is cheap and,
/// unlike Johnson's recursive sub-algorithm, needs no care on flat or needle simplices: a degenerate
/// face is skipped, and its own faces answer for it.
SimplexNearest nearest_in_simplex(const std::vector<Eigen::Vector3d>& p, const std::vector<std::size_t>& index) {
  const int m = static_cast<int>(index.size());
  SimplexNearest best{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), {}, {}};
  double best_norm = std::numeric_limits<double>::infinity();
  for (int size = 1; size <= m; ++size)
    for (int mask = 1; mask < (1 << m); ++mask) {
      if (__builtin_popcount(static_cast<unsigned>(mask)) != size) continue;
      std::vector<int> face;
      for (int k = 0; k < m; ++k)
        if (mask & (1 << k)) face.push_back(k);
      const Eigen::Vector3d& base = p[index[static_cast<std::size_t>(face[0])]];
      // fixed capacity: no heap, no threaded products for a 3×3 problem
      Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3> edges(3, size - 1);
      for (int k = 1; k < size; ++k) edges.col(k - 1) = p[index[static_cast<std::size_t>(face[k])]] - base;
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> mu =
          Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>::Zero(size - 1);
      if (size > 1) {
        const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3> gram = edges.transpose() * edges;
        // a flat face (collinear triangle, coplanar tetrahedron) has no unique projection
        const double scale = gram.diagonal().maxCoeff();
        const double det = gram.determinant();
        if (!(std::abs(det) > 1e-20 * std::pow(scale, size - 1))) continue;
        mu = gram.ldlt().solve(-edges.transpose() * base);
      }
      std::vector<double> lambda(static_cast<std::size_t>(size));
      lambda[0] = 1 - mu.sum();
      for (int k = 1; k < size; ++k) lambda[static_cast<std::size_t>(k)] = mu[k - 1];
      if (*std::min_element(lambda.begin(), lambda.end()) < 0) continue;
      const Eigen::Vector3d x = size == 4 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(base + edges * mu);
      const double norm = x.norm();
      // smaller faces first, so among equals the minimal support wins
      if (norm < best_norm * (1 - 1e-14)) {
        best_norm = norm;
        best.point = x;
        best.support.clear();
        best.weights.clear();
        for (int k = 0; k < size; ++k)
          if (lambda[static_cast<std::size_t>(k)] > 0) {
            best.support.push_back(index[static_cast<std::size_t>(face[k])]);
            best.weights.push_back(lambda[static_cast<std::size_t>(k)]);
          }
      }
    }
  return best;
}

}  // namespace

HullNearest nearest_hull_point(const std::vector<Eigen::Vector3d>& points, double near_enough, int max_iterations) {
  HullNearest out;
  out.support = {0};
  out.weights = {1};
  out.point = points[0];
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const Eigen::Vector3d& v = out.point;
    const double vv = v.squaredNorm();
    if (std::sqrt(vv) <= near_enough) {
      out.converged = true;
      return out;
    }
    // support point in direction −v: the hull's extreme point towards the origin
    std::size_t best = 0;
    double best_dot = points[0].dot(v);
    for (std::size_t i = 1; i < points.size(); ++i) {
      const double d = points[i].dot(v);
      if (d < best_dot) best_dot = d, best = i;
    }
    out.lower_bound = std::max(out.lower_bound, best_dot / std::sqrt(vv));
    const bool known = std::find(out.support.begin(), out.support.end(), best) != out.support.end();
    if (known || vv - best_dot <= 1e-12 * vv) {
      out.converged = true;
      return out;
    }
    std::vector<std::size_t> simplex = out.support;
    simplex.push_back(best);
    SimplexNearest next = nearest_in_simplex(points, simplex);
    if (!(next.point.squaredNorm() < vv)) {  // no progress: rounding has the last word
      out.converged = true;
      return out;
    }
    out.point = next.point;
    out.support = std::move(next.support);
    out.weights = std::move(next.weights);
    if (out.support.size() == 4) {  // the origin is inside a tetrahedron of the points
      out.point.setZero();
      out.lower_bound = 0;
      out.converged = true;
      return out;
    }
  }
  return out;
}

}  // namespace blockplan::detail
