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
    const int l = probe(x, y, z);
    return l == kEmptyBrick ? kNoPart : static_cast<PartLabel>(l);
  }
  /// The label at grid coordinates (x, y, z), or kEmptyBrick where no part is in its whole brick
  /// (and outside the grid): what a ray walk asks, so that it can step over the brick.
  static constexpr int kEmptyBrick = -1;
  int probe(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0) return kEmptyBrick;
    if (x / kBrick >= bricks_[0] || y / kBrick >= bricks_[1] || z / kBrick >= bricks_[2]) return kEmptyBrick;
    const std::int32_t b = index_[brick_at(x, y, z)];
    if (b < 0) return kEmptyBrick;
    return cells_[static_cast<std::size_t>(b) * kBrickCells + cell_in_brick(x, y, z)];
  }
  /// The 512 labels of brick (bx, by, bz), voxel (x, y, z) of it at cell_in_brick(x, y, z), or null
  /// where no part is.
  const PartLabel* brick_cells(int bx, int by, int bz) const {
    const std::int32_t b = index_[(static_cast<std::size_t>(bz) * bricks_[1] + by) * bricks_[0] + bx];
    return b < 0 ? nullptr : cells_.data() + static_cast<std::size_t>(b) * kBrickCells;
  }
  /// the voxel's place among its brick's labels (coordinates taken modulo kBrick)
  static int cell_in_brick(int x, int y, int z) {
    return ((z % kBrick) * kBrick + (y % kBrick)) * kBrick + (x % kBrick);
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

  /// index_ entry of the brick holding grid voxel (x, y, z) (inside the grid)
  std::size_t brick_at(int x, int y, int z) const {
    return (static_cast<std::size_t>(z / kBrick) * bricks_[1] + y / kBrick) * bricks_[0] + x / kBrick;
  }

  int origin_key_[3] = {0, 0, 0};
  int bricks_[3] = {0, 0, 0};
  std::vector<std::int32_t> index_;  ///< per brick, z-major: its place in cells_ / 512, or −1 (empty)
  std::vector<PartLabel> cells_;     ///< 512 labels per allocated brick, z-major within it
  std::size_t conflicts_ = 0;
};

}  // namespace blockplan
