#include "axis_runs.hpp"

#include <algorithm>

namespace blockplan::detail {

AxisRuns::AxisRuns(const LabelGrid& grid, int axis, std::size_t parts) : part_runs_(parts) {
  constexpr int B = LabelGrid::kBrick;
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  const int extent_u = grid.bricks(u) * B;
  const std::size_t columns = static_cast<std::size_t>(extent_u) * grid.bricks(w) * B;
  if (grid.empty()) return;
  // where each column's runs start in runs_ (only while building)
  std::vector<std::uint32_t> first(columns + 1, 0);

  // Two passes over the allocated bricks, in ascending order along the axis so that each column's
  // runs come in order: the first counts each column's runs, the second writes them. A run that
  // reaches a brick's far face and goes on in the next brick with the same label is one run; `last`
  // (the label of each column's latest run and where it ended) joins them, alike in both passes.
  std::vector<PartLabel> last_label(columns);
  std::vector<std::int32_t> last_end(columns);
  PartLabel scratch[LabelGrid::kBrickCells];
  auto pass = [&](auto&& emit, auto&& extend) {
    std::fill(last_label.begin(), last_label.end(), kNoPart);
    std::fill(last_end.begin(), last_end.end(), -1);
    int brick[3];
    for (brick[axis] = 0; brick[axis] < grid.bricks(axis); ++brick[axis])
      for (brick[w] = 0; brick[w] < grid.bricks(w); ++brick[w])
        for (brick[u] = 0; brick[u] < grid.bricks(u); ++brick[u]) {
          const PartLabel* cells = grid.brick_labels(brick[0], brick[1], brick[2], scratch);
          if (!cells) continue;
          const int base = brick[axis] * B;
          for (int iw = 0; iw < B; ++iw)
            for (int iu = 0; iu < B; ++iu) {
              const std::size_t column =
                  static_cast<std::size_t>(brick[u] * B + iu) + static_cast<std::size_t>(brick[w] * B + iw) * extent_u;
              int cell[3];
              cell[u] = iu, cell[w] = iw;
              for (int ia = 0; ia < B;) {
                cell[axis] = ia;
                const PartLabel label = cells[LabelGrid::cell_in_brick(cell[0], cell[1], cell[2])];
                int end = ia + 1;
                for (; end < B; ++end) {
                  cell[axis] = end;
                  if (cells[LabelGrid::cell_in_brick(cell[0], cell[1], cell[2])] != label) break;
                }
                if (label != kNoPart) {
                  if (last_label[column] == label && last_end[column] == base + ia) extend(column, base + end);
                  else emit(column, base + ia, base + end, label);
                  last_label[column] = label, last_end[column] = base + end;
                }
                ia = end;
              }
            }
        }
  };
  pass([&](std::size_t column, int, int, PartLabel) { ++first[column + 1]; }, [](std::size_t, int) {});
  for (std::size_t c = 0; c < columns; ++c) first[c + 1] += first[c];
  runs_.resize(first[columns]);
  std::vector<std::uint32_t> next(first.begin(), first.end() - 1);  // where column c's next run goes
  pass(
      [&](std::size_t column, int begin, int end, PartLabel label) {
        runs_[next[column]++] = {static_cast<std::uint16_t>(begin), static_cast<std::uint16_t>(end - 1), label};
      },
      [&](std::size_t column, int end) { runs_[next[column] - 1].last = static_cast<std::uint16_t>(end - 1); });

  column_last_.assign((runs_.size() + 63) / 64, 0);
  for (std::size_t c = 0; c < columns; ++c) {
    if (first[c] == first[c + 1]) continue;
    const std::size_t k = first[c + 1] - 1;
    column_last_[k / 64] |= std::uint64_t{1} << (k % 64);
  }
  // each part's gaps, sized first so that each list is allocated once
  std::vector<std::uint32_t> previous(parts, 0);
  std::vector<std::size_t> bytes(parts, 0);
  auto gap_bytes = [](std::uint32_t gap) {
    std::size_t n = 1;
    while (gap >>= 7) ++n;
    return n;
  };
  for (std::uint32_t k = 0; k < runs_.size(); ++k) {
    const std::size_t p = runs_[k].label - 1u;
    bytes[p] += gap_bytes(k - previous[p]);
    previous[p] = k;
  }
  for (std::size_t p = 0; p < parts; ++p) part_runs_[p].reserve(bytes[p]);
  std::fill(previous.begin(), previous.end(), 0);
  for (std::uint32_t k = 0; k < runs_.size(); ++k) {
    const std::size_t p = runs_[k].label - 1u;
    std::uint32_t gap = k - previous[p];
    previous[p] = k;
    for (; gap >= 0x80; gap >>= 7) part_runs_[p].push_back(static_cast<std::uint8_t>(gap | 0x80));
    part_runs_[p].push_back(static_cast<std::uint8_t>(gap));
  }
}

std::size_t AxisRuns::memory_bytes() const {
  std::size_t bytes = runs_.capacity() * sizeof(Run) + column_last_.capacity() * sizeof(std::uint64_t);
  for (const auto& p : part_runs_) bytes += p.capacity();
  return bytes;
}

}  // namespace blockplan::detail
