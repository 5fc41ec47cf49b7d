#include "blockplan/label_grid.hpp"

#include <algorithm>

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
  index_.assign(static_cast<std::size_t>(bricks_[0]) * bricks_[1] * bricks_[2], -1);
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
  cells_.assign(static_cast<std::size_t>(allocated) * kBrickCells, kNoPart);
  // in part order, so that a voxel claimed twice keeps the first part
  for (std::size_t p = 0; p < keys_by_part.size(); ++p) {
    const auto label = static_cast<PartLabel>(p + 1);
    for (const auto& key : *keys_by_part[p]) {
      PartLabel& cell = cells_[static_cast<std::size_t>(brick_of(key)) * kBrickCells +
                               cell_in_brick(key[0] - lo[0], key[1] - lo[1], key[2] - lo[2])];
      if (cell == kNoPart) cell = label;
      else ++conflicts_;
    }
  }
}

}  // namespace blockplan
