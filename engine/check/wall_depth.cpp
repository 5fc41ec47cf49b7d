#include "wall_depth.hpp"

#include <algorithm>
#include <cmath>

namespace blockplan::detail {
namespace {

constexpr int kMaxCellsPerAxis = 48;

/// The squared distance from p to triangle (a, b, c) (Ericson, Real-Time Collision Detection §5.1.5:
/// the closest point by the Voronoi region of p).
double squared_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).squaredNorm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).squaredNorm();
  const double denom = va + vb + vc;
  if (denom == 0) return std::min({ap.squaredNorm(), bp.squaredNorm(), cp.squaredNorm()});  // degenerate
  const double v = vb / denom, w = vc / denom;
  return (p - (a + v * ab + w * ac)).squaredNorm();
}

}  // namespace

WallDepth::WallDepth(const TriMesh& mesh, double depth) : mesh_(mesh), depth_(depth) {
  const Eigen::Index tris = mesh.triangle_count();
  if (tris == 0) return;
  const Eigen::Vector3d lo = mesh.vertices.colwise().minCoeff().transpose(),
                        hi = mesh.vertices.colwise().maxCoeff().transpose();
  origin_ = lo;
  // cells no smaller than twice the depth, so that the ball around a point spans at most two per axis
  cell_ = std::max(2 * depth, (hi - lo).maxCoeff() / kMaxCellsPerAxis);
  for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_)));
  boxes_.resize(static_cast<std::size_t>(tris));
  for (Eigen::Index t = 0; t < tris; ++t) {
    Box& b = boxes_[static_cast<std::size_t>(t)];
    b.lo = mesh.corner(t, 0).cwiseMin(mesh.corner(t, 1)).cwiseMin(mesh.corner(t, 2));
    b.hi = mesh.corner(t, 0).cwiseMax(mesh.corner(t, 1)).cwiseMax(mesh.corner(t, 2));
  }
  auto range = [&](Eigen::Index t, int a, int& from, int& to) {
    const double x0 = boxes_[static_cast<std::size_t>(t)].lo[a], x1 = boxes_[static_cast<std::size_t>(t)].hi[a];
    from = std::clamp(static_cast<int>(std::floor((x0 - origin_[a]) / cell_)), 0, n_[a] - 1);
    to = std::clamp(static_cast<int>(std::floor((x1 - origin_[a]) / cell_)), 0, n_[a] - 1);
  };
  // two passes: count per cell, then fill (compressed rows)
  first_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::size_t> fill;
    if (pass == 1) {
      for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
      triangles_.resize(first_.back());
      fill.assign(first_.begin(), first_.end() - 1);
    }
    for (Eigen::Index t = 0; t < tris; ++t) {
      int r[3][2];
      for (int a = 0; a < 3; ++a) range(t, a, r[a][0], r[a][1]);
      for (int i = r[0][0]; i <= r[0][1]; ++i)
        for (int j = r[1][0]; j <= r[1][1]; ++j)
          for (int k = r[2][0]; k <= r[2][1]; ++k) {
            const std::size_t c = cell_of(i, j, k);
            if (pass == 0) ++first_[c + 1];
            else triangles_[fill[c]++] = static_cast<int>(t);
          }
    }
  }
}

std::size_t WallDepth::cell_of(int i, int j, int k) const {
  return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
}

bool WallDepth::deep(const Eigen::Vector3d& q) const {
  if (triangles_.empty()) return true;
  const double reach = depth_ * (1 - 1e-6), reach2 = reach * reach;
  int from[3], to[3];
  for (int a = 0; a < 3; ++a) {
    from[a] = std::clamp(static_cast<int>(std::floor((q[a] - reach - origin_[a]) / cell_)), 0, n_[a] - 1);
    to[a] = std::clamp(static_cast<int>(std::floor((q[a] + reach - origin_[a]) / cell_)), 0, n_[a] - 1);
  }
  for (int i = from[0]; i <= to[0]; ++i)
    for (int j = from[1]; j <= to[1]; ++j)
      for (int k = from[2]; k <= to[2]; ++k) {
        const std::size_t c = cell_of(i, j, k);
        for (std::size_t e = first_[c]; e < first_[c + 1]; ++e) {
          const int t = triangles_[e];
          const Box& b = boxes_[static_cast<std::size_t>(t)];
          const Eigen::Vector3d outside = (b.lo - q).cwiseMax(q - b.hi).cwiseMax(0.0);
          if (outside.squaredNorm() >= reach2) continue;  // its box is beyond reach: most of a cell
          if (squared_distance(q, mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2)) < reach2) return false;
        }
      }
  return true;
}

}  // namespace blockplan::detail
