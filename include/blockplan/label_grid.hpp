// The labelled scene as a blocked grid: which part fills each voxel, found by index arithmetic.
//
// The grid spans the box of all parts' keys. It is cut into bricks of 8³ voxels; a brick holds its
// 512 labels only where some part is, so empty space costs 4 bytes a brick. This is what the voxel
// engine queries (a lookup is two array reads instead of a 16-level tree descent) and what the
// voxeliser fills directly from the parts' keys, without sorting them.
#pragma once

#include <octomap/OcTreeKey.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "blockplan/label_octree.hpp"

namespace blockplan {

class LabelGrid {
 public:
  static constexpr int kBrick = 8;  ///< voxels per brick edge

  LabelGrid() = default;
  /// The grid over `keys_by_part[p]` (label p + 1). A voxel two parts claim stays with the
  /// lower-numbered one, as in the labelled octree; `conflicts` counts the claims refused.
  explicit LabelGrid(const std::vector<const std::vector<octomap::OcTreeKey>*>& keys_by_part);

  /// Label at grid coordinates (key − origin_key()); kNoPart outside the grid.
  PartLabel label(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0) return kNoPart;
    const int bx = x / kBrick, by = y / kBrick, bz = z / kBrick;
    if (bx >= bricks_[0] || by >= bricks_[1] || bz >= bricks_[2]) return kNoPart;
    const std::int32_t b = index_[(static_cast<std::size_t>(bz) * bricks_[1] + by) * bricks_[0] + bx];
    if (b < 0) return kNoPart;
    return cells_[static_cast<std::size_t>(b) * kBrickCells + ((z % kBrick) * kBrick + (y % kBrick)) * kBrick +
                  (x % kBrick)];
  }
  PartLabel label_at(const octomap::OcTreeKey& key) const {
    return label(key[0] - origin_key_[0], key[1] - origin_key_[1], key[2] - origin_key_[2]);
  }

  bool empty() const { return index_.empty(); }
  int origin_key(int axis) const { return origin_key_[axis]; }  ///< key of grid coordinate 0
  int bricks(int axis) const { return bricks_[axis]; }          ///< bricks along the axis
  std::size_t conflicts() const { return conflicts_; }
  std::size_t memory_bytes() const {
    return index_.capacity() * sizeof(std::int32_t) + cells_.capacity() * sizeof(PartLabel);
  }

 private:
  static constexpr int kBrickCells = kBrick * kBrick * kBrick;

  int origin_key_[3] = {0, 0, 0};
  int bricks_[3] = {0, 0, 0};
  std::vector<std::int32_t> index_;  ///< per brick, z-major: its place in cells_ / 512, or −1 (empty)
  std::vector<PartLabel> cells_;     ///< 512 labels per allocated brick, z-major within it
  std::size_t conflicts_ = 0;
};

}  // namespace blockplan
