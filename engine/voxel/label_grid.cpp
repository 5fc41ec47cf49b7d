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
  // in part order, so that a voxel claimed twice keeps the first part
  for (std::size_t p = 0; p < keys_by_part.size(); ++p) {
    const auto label = static_cast<PartLabel>(p + 1);
    for (const auto& key : *keys_by_part[p]) {
      const int x = key[0] - lo[0], y = key[1] - lo[1], z = key[2] - lo[2];
      std::int32_t& b =
          index_[(static_cast<std::size_t>(z / kBrick) * bricks_[1] + y / kBrick) * bricks_[0] + x / kBrick];
      if (b < 0) {
        b = static_cast<std::int32_t>(cells_.size() / kBrickCells);
        cells_.resize(cells_.size() + kBrickCells, kNoPart);
      }
      PartLabel& cell = cells_[static_cast<std::size_t>(b) * kBrickCells +
                               ((z % kBrick) * kBrick + (y % kBrick)) * kBrick + (x % kBrick)];
      if (cell == kNoPart) cell = label;
      else ++conflicts_;
    }
  }
}

}  // namespace blockplan
