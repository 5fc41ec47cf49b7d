#include "axis_runs.hpp"

#include <algorithm>
#include <array>

namespace blockplan::detail {

namespace {

/// The runs of the columns of one row of bundles: a bundle is the B × B columns through one brick
/// across the axis, walked brick by brick along it, so that every brick is decoded once and a
/// column's runs are complete (in order) when its bundle is done. A run that reaches a brick's far
/// face and goes on in the next brick with the same label is one run.
class BundleRow {
 public:
  BundleRow(const LabelGrid& grid, int axis) : grid_(grid), axis_(axis), u_((axis + 1) % 3), w_((axis + 2) % 3) {}

  /// Appends to `runs` the runs of every non-empty column of bundles (·, bw), bundle after bundle,
  /// each column's in ascending order, and to `ends` the place in `runs` of each column's last.
  void walk(int bw, std::vector<AxisRuns::Run>& runs, std::vector<std::uint32_t>& ends) {
    int brick[3];
    brick[w_] = bw;
    for (brick[u_] = 0; brick[u_] < grid_.bricks(u_); ++brick[u_]) {
      for (auto& column : columns_) column.clear();
      for (brick[axis_] = 0; brick[axis_] < grid_.bricks(axis_); ++brick[axis_])
        if (const PartLabel whole = grid_.uniform_label(brick[0], brick[1], brick[2]); whole != kNoPart)
          for (int c = 0; c < B * B; ++c) add(c, brick[axis_] * B, brick[axis_] * B + B, whole);
        else if (const PartLabel* cells = grid_.brick_labels(brick[0], brick[1], brick[2], scratch_))
          for (int iw = 0; iw < B; ++iw)
            for (int iu = 0; iu < B; ++iu) column_in_brick(cells, brick[axis_] * B, iu, iw);
      for (const auto& column : columns_) {
        if (column.empty()) continue;
        runs.insert(runs.end(), column.begin(), column.end());
        ends.push_back(static_cast<std::uint32_t>(runs.size() - 1));
      }
    }
  }

 private:
  static constexpr int B = LabelGrid::kBrick;

  /// The run [begin, end) of `label` in column c of the bundle: the column's latest run goes on, or
  /// a new one starts.
  void add(int c, int begin, int end, PartLabel label) {
    std::vector<AxisRuns::Run>& column = columns_[static_cast<std::size_t>(c)];
    if (!column.empty() && column.back().label == label && column.back().last + 1 == begin)
      column.back().last = static_cast<std::uint16_t>(end - 1);
    else column.push_back({static_cast<std::uint16_t>(begin), static_cast<std::uint16_t>(end - 1), label});
  }

  /// The runs of one column of a brick: cells (iu, iw, 0 .. B) along the axis, read at a stride
  /// (cell_in_brick's layout: x fastest, then y, then z).
  void column_in_brick(const PartLabel* cells, int base, int iu, int iw) {
    const PartLabel* along = cells + iu * stride_[u_] + iw * stride_[w_];
    const int stride = stride_[axis_];
    for (int ia = 0; ia < B;) {
      const PartLabel label = along[ia * stride];
      int end = ia + 1;
      while (end < B && along[end * stride] == label) ++end;
      if (label != kNoPart) add(iu + iw * B, base + ia, base + end, label);
      ia = end;
    }
  }

  static constexpr int stride_[3] = {1, B, B* B};  ///< a step along each axis in a brick's cells
  const LabelGrid& grid_;
  const int axis_, u_, w_;
  std::array<std::vector<AxisRuns::Run>, B * B> columns_;
  PartLabel scratch_[LabelGrid::kBrickCells];
};

/// A bit per run, set on each column's last (`ends`: their places, ascending).
std::vector<std::uint64_t> column_ends(const std::vector<std::uint32_t>& ends, std::size_t runs) {
  std::vector<std::uint64_t> out((runs + 63) / 64, 0);
  for (const std::uint32_t k : ends) out[k / 64] |= std::uint64_t{1} << (k % 64);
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
  // each row of bundles on its own, in parallel, then joined in order: the same runs for any
  // thread count, each brick decoded once, and no index over every column of the grid
  const auto rows = static_cast<std::size_t>(grid.bricks((axis + 2) % 3));
  std::vector<std::vector<Run>> row_runs(rows);
  std::vector<std::vector<std::uint32_t>> row_ends(rows);
#pragma omp parallel
  {
    BundleRow row(grid, axis);
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t bw = 0; bw < static_cast<std::ptrdiff_t>(rows); ++bw)
      row.walk(static_cast<int>(bw), row_runs[static_cast<std::size_t>(bw)], row_ends[static_cast<std::size_t>(bw)]);
  }
  std::size_t total = 0, columns = 0;
  for (std::size_t r = 0; r < rows; ++r) total += row_runs[r].size(), columns += row_ends[r].size();
  runs_.reserve(total);
  std::vector<std::uint32_t> ends;
  ends.reserve(columns);
  for (std::size_t r = 0; r < rows; ++r) {
    const auto offset = static_cast<std::uint32_t>(runs_.size());
    for (const std::uint32_t k : row_ends[r]) ends.push_back(offset + k);
    runs_.insert(runs_.end(), row_runs[r].begin(), row_runs[r].end());
    std::vector<Run>().swap(row_runs[r]);  // freed as it is joined
  }
  column_last_ = column_ends(ends, runs_.size());
  part_runs_ = part_run_lists(runs_, parts);
}

std::size_t AxisRuns::memory_bytes() const {
  std::size_t bytes = runs_.capacity() * sizeof(Run) + column_last_.capacity() * sizeof(std::uint64_t);
  for (const auto& p : part_runs_) bytes += p.capacity();
  return bytes;
}

}  // namespace blockplan::detail
