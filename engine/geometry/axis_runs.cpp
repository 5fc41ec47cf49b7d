#include "axis_runs.hpp"

#include <algorithm>

namespace blockplan::detail {

namespace {

/// Passes over the grid's allocated bricks, in ascending order along the axis so that each
/// column's runs come in order. A run that reaches a brick's far face and goes on in the next brick
/// with the same label is one run: each column's latest run's label and end join them, alike in
/// every pass.
class BrickWalk {
 public:
  BrickWalk(const LabelGrid& grid, int axis)
      : grid_(grid), axis_(axis), u_((axis + 1) % 3), w_((axis + 2) % 3), extent_u_(grid.bricks(u_) * B) {
    const std::size_t columns = static_cast<std::size_t>(extent_u_) * grid.bricks(w_) * B;
    last_label_.resize(columns);
    last_end_.resize(columns);
  }
  std::size_t columns() const { return last_label_.size(); }

  /// emit(column, begin, end, label) for each new run, extend(column, end) where the latest run of
  /// the column goes on.
  template <class Emit, class Extend>
  void pass(Emit&& emit, Extend&& extend) {
    std::fill(last_label_.begin(), last_label_.end(), kNoPart);
    std::fill(last_end_.begin(), last_end_.end(), -1);
    int brick[3];
    for (brick[axis_] = 0; brick[axis_] < grid_.bricks(axis_); ++brick[axis_])
      for (brick[w_] = 0; brick[w_] < grid_.bricks(w_); ++brick[w_])
        for (brick[u_] = 0; brick[u_] < grid_.bricks(u_); ++brick[u_])
          if (const PartLabel whole = grid_.uniform_label(brick[0], brick[1], brick[2]); whole != kNoPart)
            uniform_brick(whole, brick, emit, extend);
          else if (const PartLabel* cells = grid_.brick_labels(brick[0], brick[1], brick[2], scratch_))
            for (int iw = 0; iw < B; ++iw)
              for (int iu = 0; iu < B; ++iu) column_in_brick(cells, brick, iu, iw, emit, extend);
  }

 private:
  static constexpr int B = LabelGrid::kBrick;

  /// A brick one part fills: each of its columns one run, its cells not read.
  template <class Emit, class Extend>
  void uniform_brick(PartLabel label, const int brick[3], Emit& emit, Extend& extend) {
    const int base = brick[axis_] * B;
    for (int iw = 0; iw < B; ++iw)
      for (int iu = 0; iu < B; ++iu) add(column_of(brick, iu, iw), base, base + B, label, emit, extend);
  }

  std::size_t column_of(const int brick[3], int iu, int iw) const {
    return static_cast<std::size_t>(brick[u_] * B + iu) + static_cast<std::size_t>(brick[w_] * B + iw) * extent_u_;
  }

  /// The run [begin, end) of `label` in `column`: the column's latest run goes on, or a new one starts.
  template <class Emit, class Extend>
  void add(std::size_t column, int begin, int end, PartLabel label, Emit& emit, Extend& extend) {
    if (last_label_[column] == label && last_end_[column] == begin) extend(column, end);
    else emit(column, begin, end, label);
    last_label_[column] = label, last_end_[column] = end;
  }

  /// The runs of one column of a brick: cells (iu, iw, 0 .. B) along the axis.
  /// The cells are read at a stride (cell_in_brick's layout: x fastest, then y, then z), without
  /// cell_in_brick's signed modulo per cell: a sixth of building the runs on the pump tiles.
  template <class Emit, class Extend>
  void column_in_brick(const PartLabel* cells, const int brick[3], int iu, int iw, Emit& emit, Extend& extend) {
    const std::size_t column = column_of(brick, iu, iw);
    const int base = brick[axis_] * B;
    const PartLabel* along = cells + iu * stride_[u_] + iw * stride_[w_];
    const int stride = stride_[axis_];
    for (int ia = 0; ia < B;) {
      const PartLabel label = along[ia * stride];
      int end = ia + 1;
      while (end < B && along[end * stride] == label) ++end;
      if (label != kNoPart) add(column, base + ia, base + end, label, emit, extend);
      ia = end;
    }
  }

  static constexpr int stride_[3] = {1, B, B* B};  ///< a step along each axis in a brick's cells
  const LabelGrid& grid_;
  const int axis_, u_, w_, extent_u_;
  std::vector<PartLabel> last_label_;
  std::vector<std::int32_t> last_end_;
  PartLabel scratch_[LabelGrid::kBrickCells];
};

/// A bit per run, set on each column's last (`first`: where each column's runs start).
std::vector<std::uint64_t> column_ends(const std::vector<std::uint32_t>& first, std::size_t runs) {
  std::vector<std::uint64_t> out((runs + 63) / 64, 0);
  for (std::size_t c = 0; c + 1 < first.size(); ++c) {
    if (first[c] == first[c + 1]) continue;
    const std::size_t k = first[c + 1] - 1;
    out[k / 64] |= std::uint64_t{1} << (k % 64);
  }
  return out;
}

/// Each part's runs, as gaps from the one before (7 bits a byte), each list sized first so that it
/// is allocated once.
std::vector<std::vector<std::uint8_t>> part_run_lists(const std::vector<AxisRuns::Run>& runs, std::size_t parts) {
  std::vector<std::vector<std::uint8_t>> out(parts);
  std::vector<std::uint32_t> previous(parts, 0);
  std::vector<std::size_t> bytes(parts, 0);
  auto gap_bytes = [](std::uint32_t gap) {
    std::size_t n = 1;
    while (gap >>= 7) ++n;
    return n;
  };
  for (std::uint32_t k = 0; k < runs.size(); ++k) {
    const std::size_t p = runs[k].label - 1u;
    bytes[p] += gap_bytes(k - previous[p]);
    previous[p] = k;
  }
  for (std::size_t p = 0; p < parts; ++p) out[p].reserve(bytes[p]);
  std::fill(previous.begin(), previous.end(), 0);
  for (std::uint32_t k = 0; k < runs.size(); ++k) {
    const std::size_t p = runs[k].label - 1u;
    std::uint32_t gap = k - previous[p];
    previous[p] = k;
    for (; gap >= 0x80; gap >>= 7) out[p].push_back(static_cast<std::uint8_t>(gap | 0x80));
    out[p].push_back(static_cast<std::uint8_t>(gap));
  }
  return out;
}

}  // namespace

AxisRuns::AxisRuns(const LabelGrid& grid, int axis, std::size_t parts) : part_runs_(parts) {
  if (grid.empty()) return;
  // two passes: the first counts each column's runs, the second writes them
  BrickWalk walk(grid, axis);
  const std::size_t columns = walk.columns();
  std::vector<std::uint32_t> first(columns + 1, 0);  // where each column's runs start in runs_
  walk.pass([&](std::size_t column, int, int, PartLabel) { ++first[column + 1]; }, [](std::size_t, int) {});
  for (std::size_t c = 0; c < columns; ++c) first[c + 1] += first[c];
  runs_.resize(first[columns]);
  std::vector<std::uint32_t> next(first.begin(), first.end() - 1);  // where column c's next run goes
  walk.pass(
      [&](std::size_t column, int begin, int end, PartLabel label) {
        runs_[next[column]++] = {static_cast<std::uint16_t>(begin), static_cast<std::uint16_t>(end - 1), label};
      },
      [&](std::size_t column, int end) { runs_[next[column] - 1].last = static_cast<std::uint16_t>(end - 1); });
  column_last_ = column_ends(first, runs_.size());
  part_runs_ = part_run_lists(runs_, parts);
}

std::size_t AxisRuns::memory_bytes() const {
  std::size_t bytes = runs_.capacity() * sizeof(Run) + column_last_.capacity() * sizeof(std::uint64_t);
  for (const auto& p : part_runs_) bytes += p.capacity();
  return bytes;
}

}  // namespace blockplan::detail
