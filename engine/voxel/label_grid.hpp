// The labelled scene as a blocked grid: which part fills each voxel, found by index arithmetic.
//
// The grid spans the box of all parts' keys. It is cut into bricks of 8³ voxels; a brick holds its
// labels only where some part is, so empty space costs 4 bytes a brick, and so does a brick one part
// fills alone (a solid part's interior). A brick of air and at most three parts holds two bits a
// voxel and its four labels, 136 bytes; only
// busier bricks hold all 512 labels (1 KB). At 1 mm, 21,966 of the 1,000-part module grid's 22,062
// bricks are of the first kind: the grid takes a seventh of the memory, and a ray's bricks stay in cache.
// This is what the voxel engine queries (a lookup is two array reads and a shift instead of a
// 16-level tree descent) and what the voxeliser fills directly from the parts' column runs, without
// sorting them.
#pragma once

// first: OcTreeKey.h uses uint16_t, size_t and std::vector without including their headers
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include "label_octree.hpp"

namespace blockplan {

/// One part's voxels in one column of keys: (x, y, z) for z in [z_begin, z_end), z_begin < z_end.
/// What the voxeliser produces and the grid is built from: 8 bytes a run, where keys took 6 a voxel.
struct ColumnRun {
  std::uint16_t x, y, z_begin, z_end;
  bool operator==(const ColumnRun& o) const { return x == o.x && y == o.y && z_begin == o.z_begin && z_end == o.z_end; }
};

class LabelGrid {
 public:
  static constexpr int kBrick = 8;  ///< voxels per brick edge
  static constexpr int kBrickCells = kBrick * kBrick * kBrick;

  LabelGrid() = default;
  /// The grid over the voxels of `runs_by_part[p]` (label p + 1). A voxel two parts claim stays
  /// with the lower-numbered one, as in the labelled octree; `conflicts` counts the claims refused.
  explicit LabelGrid(const std::vector<const std::vector<ColumnRun>*>& runs_by_part);

  /// Label at grid coordinates (key − origin_key()); kNoPart outside the grid.
  PartLabel label(int x, int y, int z) const {
    const int l = probe(x, y, z);
    return l == kEmptyBrick ? kNoPart : static_cast<PartLabel>(l);
  }
  /// The label at grid coordinates (x, y, z), or kEmptyBrick where no part is in its whole brick
  /// (and outside the grid): what a ray walk asks, so that it can step over the brick.
  static constexpr int kEmptyBrick = -1;
  int probe(int x, int y, int z) const {
    const int l = walk_probe(x, y, z);
    return l == kEmptyBrick ? l : l & kLabelBits;
  }
  /// probe(), with kWholeBrick added where the voxel's whole brick holds its label alone (one part's
  /// interior): a walk steps over such a brick as over an empty one, since it meets no boundary there.
  static constexpr int kWholeBrick = 1 << 16;
  int walk_probe(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0) return kEmptyBrick;
    if (x / kBrick >= bricks_[0] || y / kBrick >= bricks_[1] || z / kBrick >= bricks_[2]) return kEmptyBrick;
    const std::uint32_t e = index_[brick_at(x, y, z)];
    const std::uint32_t payload = e & kPayload;
    switch (e >> kTagShift) {
      case kFull:
        return full_[static_cast<std::size_t>(payload) * kBrickCells + cell_in_brick(x, y, z)];
      case kPacked:
        return packed_[payload].label(cell_in_brick(x, y, z));
      case kUniform:
        return static_cast<int>(payload) | kWholeBrick;
      default:
        return kEmptyBrick;
    }
  }
  /// The 512 labels of brick (bx, by, bz), voxel (x, y, z) of it at cell_in_brick(x, y, z): the
  /// grid's own where it holds them all, else written into `scratch` (512 labels); null where no
  /// part is.
  const PartLabel* brick_labels(int bx, int by, int bz, PartLabel* scratch) const;
  /// The label filling brick (bx, by, bz) alone (one part's interior), else kNoPart: a brick whose
  /// every column is one run, and whose inner voxels are no part's surface.
  PartLabel uniform_label(int bx, int by, int bz) const {
    const std::uint32_t b = index_[brick_at(bx * kBrick, by * kBrick, bz * kBrick)];
    return b >> kTagShift == kUniform ? static_cast<PartLabel>(b & kPayload) : kNoPart;
  }
  /// False where brick (bx, by, bz) holds no voxel labelled `label` (true where it may: a brick of
  /// more than three parts is not searched).
  bool brick_may_hold(int bx, int by, int bz, PartLabel label) const;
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
  std::size_t allocated_bricks() const { return full_.size() / kBrickCells + packed_.size() + uniform_bricks_; }
  std::size_t packed_bricks() const { return packed_.size(); }  ///< of allocated_bricks(), those of 2 or 3 labels
  /// of allocated_bricks(), those filled by one part alone: no labels stored, 4 bytes a brick
  std::size_t uniform_bricks() const { return uniform_bricks_; }
  std::size_t conflicts() const { return conflicts_; }
  std::size_t memory_bytes() const {
    return index_.capacity() * sizeof(std::uint32_t) + full_.capacity() * sizeof(PartLabel) +
           packed_.capacity() * sizeof(PackedBrick);
  }

 private:
  static constexpr int kLabelBits = 0xffff;
  /// An index_ entry: its kind in the top two bits, the rest its place in full_ or packed_, or
  /// (kUniform) the label filling it.
  enum Tag : std::uint32_t { kFull = 0, kPacked = 1, kUniform = 2, kEmpty = 3 };
  static constexpr int kTagShift = 30;
  static constexpr std::uint32_t kPayload = (1u << kTagShift) - 1;
  static constexpr std::uint32_t kNoBrick = 0xffffffffu;  ///< tag kEmpty
  static std::uint32_t entry(Tag tag, std::uint32_t payload) { return tag << kTagShift | payload; }

  /// A brick of air and at most three parts: voxel c's label is palette[code c], two bits a code,
  /// code 0 air.
  struct PackedBrick {
    PartLabel palette[4];
    std::uint64_t codes[kBrickCells / 32];
    PartLabel label(int cell) const { return palette[(codes[cell >> 5] >> ((cell & 31) * 2)) & 3]; }
  };

  // the constructor's steps (label_grid.cpp)
  using RunsByPart = std::vector<const std::vector<ColumnRun>*>;
  void span(const RunsByPart& runs_by_part);
  template <class F>
  void for_each_brick(const ColumnRun& r, F&& f);
  std::uint32_t number_bricks(const RunsByPart& runs_by_part);
  void allocate_bricks(const RunsByPart& runs_by_part, std::uint32_t allocated);
  void fill(const RunsByPart& runs_by_part);
  void merge_uniform_bricks();

  /// index_ entry of the brick holding grid voxel (x, y, z) (inside the grid)
  std::size_t brick_at(int x, int y, int z) const {
    return (static_cast<std::size_t>(z / kBrick) * bricks_[1] + y / kBrick) * bricks_[0] + x / kBrick;
  }

  int origin_key_[3] = {0, 0, 0};
  int bricks_[3] = {0, 0, 0};
  /// per brick, z-major (see entry())
  std::vector<std::uint32_t> index_;
  std::vector<PartLabel> full_;      ///< 512 labels per brick of more than three parts, z-major within it
  std::vector<PackedBrick> packed_;  ///< bricks of air and parts, or of two or three parts, in grid order
  std::size_t uniform_bricks_ = 0;
  std::size_t conflicts_ = 0;
};

}  // namespace blockplan
