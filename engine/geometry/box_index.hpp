// Whether a point lies in any of a set of boxes, found in constant time: a uniform grid over the
// boxes, each cell listing the boxes that overlap it. The voxel engine asks it of every ray's start
// (does the ray begin at a slender part?), and a tiling of real assemblies has hundreds of slender
// parts, so a scan of every box per ray would cost more than many rays.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

class BoxIndex {
 public:
  BoxIndex() = default;
  explicit BoxIndex(std::vector<Box3> boxes);
  bool contains(const Eigen::Vector3d& point) const;

 private:
  std::size_t cell_of(int x, int y, int z) const { return (static_cast<std::size_t>(z) * n_ + y) * n_ + x; }
  int coordinate(double p, int axis) const;

  std::vector<Box3> boxes_;
  Box3 bounds_;
  int n_ = 1;                                       ///< cells along each axis
  Eigen::Vector3d cell_ = Eigen::Vector3d::Ones();  ///< a cell's size
  std::vector<std::vector<std::size_t>> cells_;     ///< the boxes overlapping each cell
};

}  // namespace blockplan::detail
