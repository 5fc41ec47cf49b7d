// Internal to the checks: where a mesh's feature edges are, so that a point sampled on the surface
// and moved ε inside can be known to be ε deep. It is not, within ε of any feature edge of its part
// — its own triangle's or a neighbour's: a fan of slivers round a hole puts a sample a hair from the
// hole's rim while its own triangle's sides are far off.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// A fold of more than this between two triangles is a feature edge.
constexpr double kFoldDeg = 10;

/// The mesh's feature edges as vertex index pairs: its borders (sides not shared by exactly two
/// triangles) and its folds of more than kFoldDeg.
std::vector<std::pair<int, int>> feature_edges(const TriMesh& mesh);

/// The feature edges of one part, binned so that "is p within ε of one" looks in one cell.
class FeatureEdgeIndex {
 public:
  /// `keep(a, b)` says which edges can matter (e.g. those over a footprint). Cells are as long as
  /// the kept edges' median, between 4ε and `largest_cell`: a cell then holds a few edges and an
  /// edge crosses a few cells, whether the part has a dozen long edges or the rim of a cylinder of
  /// 250,000 sides (in cells of the sample spacing, 16,000 rim edges a cell; in cells of 4ε, a
  /// box's long edges walked in thousands of steps).
  FeatureEdgeIndex(const TriMesh& mesh, double eps, double largest_cell,
                   const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>& keep);
  /// Whether p lies within ε of a feature edge.
  bool near(const Eigen::Vector3d& p) const;

 private:
  std::int64_t key(const Eigen::Vector3d& p) const;
  double eps_, cell_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace blockplan::detail
