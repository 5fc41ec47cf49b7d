#include "blockplan/label_grid.hpp"

#include <algorithm>
#include <cstring>

#include "octomap_keys.hpp"

namespace blockplan {

LabelGrid::LabelGrid(const std::vector<const std::vector<octomap::OcTreeKey>*>& keys_by_part) {
  int lo[3] = {detail::kKeyMax + 1, detail::kKeyMax + 1, detail::kKeyMax + 1}, hi[3] = {-1, -1, -1};
  for (const auto* keys : keys_by_part)
    for (const auto& key : *keys)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], int(key[a])), hi[a] = std::max(hi[a], int(key[a]));
  for (int a = 0; a < 3; ++a) {
    origin_key_[a] = hi[a] >= lo[a] ? lo[a] : 0;
    bricks_[a] = hi[a] >= lo[a] ? (hi[a] - lo[a]) / kBrick + 1 : 0;
  }
  index_.assign(static_cast<std::size_t>(bricks_[0]) * bricks_[1] * bricks_[2], kNoBrick);
  auto brick_of = [&](const octomap::OcTreeKey& key) -> std::int32_t& {
    return index_[brick_at(key[0] - lo[0], key[1] - lo[1], key[2] - lo[2])];
  };
  // The bricks any part reaches, numbered in grid order and allocated at once: growing the cells
  // brick by brick copied and page-faulted them about twice over, and grid order keeps the bricks a
  // ray crosses near one another in memory.
  for (const auto* keys : keys_by_part)
    for (const auto& key : *keys) brick_of(key) = 0;
  std::int32_t allocated = 0;
  for (std::int32_t& b : index_)
    if (b == 0) b = allocated++;
  std::vector<PartLabel> cells(static_cast<std::size_t>(allocated) * kBrickCells, kNoPart);
  // in part order, so that a voxel claimed twice keeps the first part
  for (std::size_t p = 0; p < keys_by_part.size(); ++p) {
    const auto label = static_cast<PartLabel>(p + 1);
    for (const auto& key : *keys_by_part[p]) {
      PartLabel& cell = cells[static_cast<std::size_t>(brick_of(key)) * kBrickCells +
                              cell_in_brick(key[0] - lo[0], key[1] - lo[1], key[2] - lo[2])];
      if (cell == kNoPart) cell = label;
      else ++conflicts_;
    }
  }
  pack(cells);
}

namespace {

/// The brick's distinct labels in the order they first occur, if at most four.
bool palette_of(const PartLabel* cells, PartLabel palette[4], int& used) {
  used = 0;
  for (int c = 0; c < LabelGrid::kBrickCells; ++c) {
    if (c > 0 && cells[c] == cells[c - 1]) continue;  // most voxels continue their neighbour's label
    int k = 0;
    while (k < used && palette[k] != cells[c]) ++k;
    if (k == used) {
      if (used == 4) return false;
      palette[used++] = cells[c];
    }
  }
  return true;
}

}  // namespace

void LabelGrid::pack(const std::vector<PartLabel>& cells) {
  const std::size_t allocated = cells.size() / kBrickCells;
  std::vector<char> packable(allocated);
  std::size_t packed = 0;
  for (std::size_t b = 0; b < allocated; ++b) {
    PartLabel palette[4];
    int used = 0;
    packable[b] = palette_of(cells.data() + b * kBrickCells, palette, used);
    packed += packable[b] ? 1 : 0;
  }
  packed_.resize(packed);
  full_.resize((allocated - packed) * kBrickCells);
  std::int32_t next_packed = 0, next_full = 0;
  for (std::int32_t& entry : index_) {
    if (entry == kNoBrick) continue;
    const PartLabel* labels = cells.data() + static_cast<std::size_t>(entry) * kBrickCells;
    if (!packable[static_cast<std::size_t>(entry)]) {
      std::copy(labels, labels + kBrickCells, full_.begin() + static_cast<std::ptrdiff_t>(next_full) * kBrickCells);
      entry = next_full++;
      continue;
    }
    PackedBrick& brick = packed_[static_cast<std::size_t>(next_packed)];
    int used = 0;
    palette_of(labels, brick.palette, used);
    std::fill(brick.palette + used, brick.palette + 4, kNoPart);
    std::fill(std::begin(brick.codes), std::end(brick.codes), 0);
    std::uint64_t code = 0;
    for (int c = 0; c < kBrickCells; ++c) {
      if (brick.palette[code] != labels[c]) {
        code = 0;
        while (brick.palette[code] != labels[c]) ++code;
      }
      brick.codes[c >> 5] |= code << ((c & 31) * 2);
    }
    entry = kNoBrick - 1 - next_packed++;
  }
}

const PartLabel* LabelGrid::brick_labels(int bx, int by, int bz, PartLabel* scratch) const {
  const std::int32_t b = index_[brick_at(bx * kBrick, by * kBrick, bz * kBrick)];
  if (b == kNoBrick) return nullptr;
  if (b >= 0) return full_.data() + static_cast<std::size_t>(b) * kBrickCells;
  const PackedBrick& brick = packed_[static_cast<std::size_t>(kNoBrick - 1 - b)];
  // two voxels a lookup: the labels of each 4-bit pair of codes, low voxel in the low half
  std::uint32_t pairs[16];
  for (int n = 0; n < 16; ++n)
    pairs[n] = brick.palette[n & 3] | static_cast<std::uint32_t>(brick.palette[n >> 2]) << 16;
  for (int k = 0; k < kBrickCells / 32; ++k) {
    const std::uint64_t word = brick.codes[k];
    for (int i = 0; i < 16; ++i) std::memcpy(scratch + 32 * k + 2 * i, &pairs[(word >> (4 * i)) & 15], 4);
  }
  return scratch;
}

bool LabelGrid::brick_may_hold(int bx, int by, int bz, PartLabel label) const {
  const std::int32_t b = index_[brick_at(bx * kBrick, by * kBrick, bz * kBrick)];
  if (b == kNoBrick) return false;
  if (b >= 0) return true;
  const PackedBrick& brick = packed_[static_cast<std::size_t>(kNoBrick - 1 - b)];
  return std::find(std::begin(brick.palette), std::end(brick.palette), label) != std::end(brick.palette);
}

}  // namespace blockplan
