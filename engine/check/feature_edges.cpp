// Feature edges and the index over them (feature_edges.hpp).
#include "feature_edges.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace blockplan::detail {

std::vector<std::pair<int, int>> feature_edges(const TriMesh& m) {
  const Eigen::Index tris = m.triangle_count();
  std::vector<std::array<long long, 3>> edges;  // (low vertex, high vertex, triangle)
  edges.reserve(static_cast<std::size_t>(tris) * 3);
  std::vector<Eigen::Vector3d> normals(static_cast<std::size_t>(tris));
  for (Eigen::Index t = 0; t < tris; ++t) {
    const Eigen::Vector3d n = (m.corner(t, 1) - m.corner(t, 0)).cross(m.corner(t, 2) - m.corner(t, 0));
    normals[static_cast<std::size_t>(t)] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int v = m.triangles(t, k), w = m.triangles(t, (k + 1) % 3);
      edges.push_back({std::min(v, w), std::max(v, w), t});
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int, int>> out;
  const double cos_fold = std::cos(kFoldDeg * M_PI / 180);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
    const bool feature = j - i != 2 || normals[static_cast<std::size_t>(edges[i][2])].dot(
                                           normals[static_cast<std::size_t>(edges[i + 1][2])]) < cos_fold;
    if (feature) out.emplace_back(static_cast<int>(edges[i][0]), static_cast<int>(edges[i][1]));
    i = j;
  }
  return out;
}

namespace {

constexpr std::int64_t kSpan = 1 << 20;  ///< cells per axis the key can tell apart

double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s = std::clamp(ab.dot(p - a) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace

std::int64_t FeatureEdgeIndex::key(const Eigen::Vector3d& p) const {
  auto c = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell_)) & (kSpan - 1); };
  return (c(p.x()) * kSpan + c(p.y())) * kSpan + c(p.z());
}

// Each edge is walked in steps of cell/2; every point of the edge is then within cell/4 of a step,
// so its ε-neighbourhood lies in the boxes of half-width ε + cell/4 ≤ cell/2 round the steps, and
// each of those boxes meets at most two cells a side. A query then looks in its own cell only.
FeatureEdgeIndex::FeatureEdgeIndex(const TriMesh& mesh, double eps, double largest_cell,
                                   const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>& keep)
    : eps_(eps) {
  std::vector<double> lengths;
  for (const auto& [v, w] : feature_edges(mesh)) {
    const Eigen::Vector3d a = mesh.vertices.row(v).transpose(), b = mesh.vertices.row(w).transpose();
    if (!keep(a, b)) continue;
    segments_.emplace_back(a, b);
    lengths.push_back((b - a).norm());
  }
  const double smallest = 4 * eps;
  double median = smallest;
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    median = lengths[lengths.size() / 2];
  }
  cell_ = std::clamp(median, smallest, std::max(largest_cell, smallest));
  const double reach = eps_ + cell_ / 4;
  for (std::size_t id = 0; id < segments_.size(); ++id) {
    const auto& [a, b] = segments_[id];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (cell_ / 2))));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector3d x = a + (static_cast<double>(s) / steps) * (b - a);
      for (int dx = -1; dx <= 1; dx += 2)
        for (int dy = -1; dy <= 1; dy += 2)
          for (int dz = -1; dz <= 1; dz += 2) {
            std::vector<std::uint32_t>& bin = cells_[key(x + reach * Eigen::Vector3d(dx, dy, dz))];
            if (bin.empty() || bin.back() != id) bin.push_back(static_cast<std::uint32_t>(id));
          }
    }
  }
}

bool FeatureEdgeIndex::near(const Eigen::Vector3d& p) const {
  const auto it = cells_.find(key(p));
  if (it == cells_.end()) return false;
  for (std::uint32_t id : it->second)
    if (segment_distance(p, segments_[id].first, segments_[id].second) < eps_) return true;
  return false;
}

}  // namespace blockplan::detail
