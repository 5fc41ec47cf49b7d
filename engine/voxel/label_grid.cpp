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

  // Each brick's labels in part order, air first, up to four: which bricks pack is known before any
  // is filled, so the bricks are written once, packed or whole, with no 1 KB-a-brick draft beside
  // the parts' keys (at 10,000 parts that draft was a quarter of the set-up's peak).
  struct Palette {
    PartLabel labels[4] = {kNoPart, kNoPart, kNoPart, kNoPart};
    std::uint8_t used = 1;  // air, whether or not the brick has any
  };
  std::vector<Palette> palettes(static_cast<std::size_t>(allocated));
  for (std::size_t p = 0; p < keys_by_part.size(); ++p) {
    const auto label = static_cast<PartLabel>(p + 1);
    std::int32_t last = -1;  // a part's keys come column by column: most repeat the brick before
    for (const auto& key : *keys_by_part[p]) {
      const std::int32_t b = brick_of(key);
      if (b == last) continue;
      last = b;
      Palette& palette = palettes[static_cast<std::size_t>(b)];
      if (palette.used > 4 || palette.labels[palette.used - 1] == label) continue;  // held whole, or seen
      if (palette.used < 4) palette.labels[palette.used] = label;
      ++palette.used;  // 5: more than four labels
    }
  }
  std::int32_t packed = 0, whole = 0;
  for (std::int32_t& b : index_) {
    if (b == kNoBrick) continue;
    b = palettes[static_cast<std::size_t>(b)].used <= 4 ? kNoBrick - 1 - packed++ : whole++;
  }
  packed_.resize(static_cast<std::size_t>(packed));  // all codes 0: air
  full_.assign(static_cast<std::size_t>(whole) * kBrickCells, kNoPart);
  for (std::size_t b = 0, k = 0; b < palettes.size(); ++b) {
    if (palettes[b].used > 4) continue;
    PackedBrick& brick = packed_[k++];
    std::copy(std::begin(palettes[b].labels), std::end(palettes[b].labels), brick.palette);
    std::fill(std::begin(brick.codes), std::end(brick.codes), 0);
  }
  // in part order, so that a voxel claimed twice keeps the first part
  for (std::size_t p = 0; p < keys_by_part.size(); ++p) {
    const auto label = static_cast<PartLabel>(p + 1);
    for (const auto& key : *keys_by_part[p]) {
      const std::int32_t b = brick_of(key);
      const int cell = cell_in_brick(key[0] - lo[0], key[1] - lo[1], key[2] - lo[2]);
      if (b >= 0) {
        PartLabel& l = full_[static_cast<std::size_t>(b) * kBrickCells + cell];
        if (l == kNoPart) l = label;
        else ++conflicts_;
        continue;
      }
      PackedBrick& brick = packed_[static_cast<std::size_t>(kNoBrick - 1 - b)];
      std::uint64_t& word = brick.codes[cell >> 5];
      const int shift = (cell & 31) * 2;
      if ((word >> shift) & 3) {
        ++conflicts_;
        continue;
      }
      std::uint64_t code = 1;
      while (brick.palette[code] != label) ++code;
      word |= code << shift;
    }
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
