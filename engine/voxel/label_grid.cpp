#include "label_grid.hpp"

#include <algorithm>
#include <cstring>

#include "octomap_keys.hpp"

namespace blockplan {

LabelGrid::LabelGrid(const std::vector<const std::vector<ColumnRun>*>& runs_by_part) {
  span(runs_by_part);
  allocate_bricks(runs_by_part, number_bricks(runs_by_part));
  fill(runs_by_part);
  merge_uniform_bricks();
}

/// The grid: from the lowest key any run reaches, as many bricks as reach the highest.
void LabelGrid::span(const RunsByPart& runs_by_part) {
  int lo[3] = {detail::kKeyMax + 1, detail::kKeyMax + 1, detail::kKeyMax + 1}, hi[3] = {-1, -1, -1};
  for (const auto* runs : runs_by_part)
    for (const ColumnRun& r : *runs) {
      const int first[3] = {r.x, r.y, r.z_begin}, last[3] = {r.x, r.y, r.z_end - 1};
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], first[a]), hi[a] = std::max(hi[a], last[a]);
    }
  for (int a = 0; a < 3; ++a) {
    origin_key_[a] = hi[a] >= lo[a] ? lo[a] : 0;
    bricks_[a] = hi[a] >= lo[a] ? (hi[a] - lo[a]) / kBrick + 1 : 0;
  }
  index_.assign(static_cast<std::size_t>(bricks_[0]) * bricks_[1] * bricks_[2], kNoBrick);
}

/// f(index_ entry, z begin, z end) for each brick the run passes through, from the bottom up, with
/// the part of the run inside it (grid coordinates).
template <class F>
void LabelGrid::for_each_brick(const ColumnRun& r, F&& f) {
  const int x = r.x - origin_key_[0], y = r.y - origin_key_[1], z_end = r.z_end - origin_key_[2];
  for (int z = r.z_begin - origin_key_[2]; z < z_end;) {
    const int z_stop = std::min(z_end, (z / kBrick + 1) * kBrick);
    f(index_[brick_at(x, y, z)], z, z_stop);
    z = z_stop;
  }
}

/// The bricks any part reaches, numbered in grid order (how many): allocated at once, since growing
/// the cells brick by brick copied and page-faulted them about twice over, and grid order keeps the
/// bricks a ray crosses near one another in memory.
std::uint32_t LabelGrid::number_bricks(const RunsByPart& runs_by_part) {
  for (const auto* runs : runs_by_part)
    for (const ColumnRun& r : *runs) for_each_brick(r, [](std::uint32_t& b, int, int) { b = 0; });
  std::uint32_t allocated = 0;
  for (std::uint32_t& b : index_)
    if (b == 0) b = allocated++;
  return allocated;
}

/// Each brick's labels in part order, air first, up to four: which bricks pack is known before any
/// is filled, so the bricks are written once, packed or whole, with no 1 KB-a-brick draft.
void LabelGrid::allocate_bricks(const RunsByPart& runs_by_part, std::uint32_t allocated) {
  struct Palette {
    PartLabel labels[4] = {kNoPart, kNoPart, kNoPart, kNoPart};
    std::uint8_t used = 1;  // air, whether or not the brick has any
  };
  std::vector<Palette> palettes(static_cast<std::size_t>(allocated));
  for (std::size_t p = 0; p < runs_by_part.size(); ++p) {
    const auto label = static_cast<PartLabel>(p + 1);
    for (const ColumnRun& r : *runs_by_part[p])
      for_each_brick(r, [&](std::uint32_t b, int, int) {
        Palette& palette = palettes[static_cast<std::size_t>(b)];
        if (palette.used > 4 || palette.labels[palette.used - 1] == label) return;  // held whole, or seen
        if (palette.used < 4) palette.labels[palette.used] = label;
        ++palette.used;  // 5: more than four labels
      });
  }
  packed_.reserve(static_cast<std::size_t>(
      std::count_if(palettes.begin(), palettes.end(), [](const Palette& p) { return p.used <= 4; })));
  std::uint32_t whole = 0;
  for (std::uint32_t& b : index_) {
    if (b == kNoBrick) continue;
    const Palette& palette = palettes[static_cast<std::size_t>(b)];
    if (palette.used > 4) {
      b = entry(kFull, whole++);
      continue;
    }
    b = entry(kPacked, static_cast<std::uint32_t>(packed_.size()));
    packed_.emplace_back();  // all codes 0: air
    std::copy(std::begin(palette.labels), std::end(palette.labels), packed_.back().palette);
  }
  full_.assign(static_cast<std::size_t>(whole) * kBrickCells, kNoPart);
}

/// The labels, in part order, so that a voxel claimed twice keeps the first part.
void LabelGrid::fill(const RunsByPart& runs_by_part) {
  for (std::size_t p = 0; p < runs_by_part.size(); ++p) {
    const auto label = static_cast<PartLabel>(p + 1);
    for (const ColumnRun& r : *runs_by_part[p]) {
      const int x = r.x - origin_key_[0], y = r.y - origin_key_[1];
      for_each_brick(r, [&](std::uint32_t b, int z_begin, int z_end) {
        if (b >> kTagShift == kFull) {
          PartLabel* cells = full_.data() + static_cast<std::size_t>(b & kPayload) * kBrickCells;
          for (int z = z_begin; z < z_end; ++z) {
            PartLabel& l = cells[cell_in_brick(x, y, z)];
            if (l == kNoPart) l = label;
            else ++conflicts_;
          }
          return;
        }
        PackedBrick& brick = packed_[b & kPayload];
        std::uint64_t code = 1;
        while (brick.palette[code] != label) ++code;
        for (int z = z_begin; z < z_end; ++z) {
          const int cell = cell_in_brick(x, y, z);
          std::uint64_t& word = brick.codes[cell >> 5];
          const int shift = (cell & 31) * 2;
          if ((word >> shift) & 3) ++conflicts_;
          else word |= code << shift;
        }
      });
    }
  }
}

/// A brick one part fills alone needs no labels: its index entry names the part (a walk steps over
/// it whole). Solid parts' interiors are mostly such bricks; the packed bricks left keep grid order.
void LabelGrid::merge_uniform_bricks() {
  std::size_t kept = 0;
  for (std::uint32_t& b : index_) {
    if (b >> kTagShift != kPacked) continue;
    const PackedBrick& brick = packed_[b & kPayload];
    const bool filled = std::all_of(std::begin(brick.codes), std::end(brick.codes),
                                    [](std::uint64_t w) { return w == 0x5555555555555555u; });  // every code 1
    if (filled) {
      b = entry(kUniform, brick.palette[1]);
      ++uniform_bricks_;
    } else {
      packed_[kept] = brick;
      b = entry(kPacked, static_cast<std::uint32_t>(kept++));
    }
  }
  packed_.resize(kept);
  packed_.shrink_to_fit();
}

const PartLabel* LabelGrid::brick_labels(int bx, int by, int bz, PartLabel* scratch) const {
  const std::uint32_t b = index_[brick_at(bx * kBrick, by * kBrick, bz * kBrick)];
  switch (b >> kTagShift) {
    case kFull:
      return full_.data() + static_cast<std::size_t>(b & kPayload) * kBrickCells;
    case kUniform:
      std::fill(scratch, scratch + kBrickCells, static_cast<PartLabel>(b & kPayload));
      return scratch;
    case kEmpty:
      return nullptr;
  }
  const PackedBrick& brick = packed_[b & kPayload];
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
  const std::uint32_t b = index_[brick_at(bx * kBrick, by * kBrick, bz * kBrick)];
  switch (b >> kTagShift) {
    case kFull:
      return true;
    case kUniform:
      return (b & kPayload) == label;
    case kEmpty:
      return false;
  }
  const PackedBrick& brick = packed_[b & kPayload];
  return std::find(std::begin(brick.palette), std::end(brick.palette), label) != std::end(brick.palette);
}

}  // namespace blockplan
