// The label grid cut into columns along one axis, each column held as its runs of one label: what a
// straight-line sweep along that axis needs, in memory that follows the parts' surfaces (a run per
// boundary crossing) rather than their volume.
//
// A sweep along an axis moves every voxel of the moving parts down its own column, so the first
// obstacle it meets is found by stepping from run to run instead of from voxel to voxel (a 40 mm
// beam at 0.5 mm is one run, not 80 voxels).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "label_grid.hpp"

namespace blockplan::detail {

class AxisRuns {
 public:
  /// Voxels [begin, last] along the axis (grid coordinates, which fit 16 bits as keys do), all of
  /// part label − 1.
  struct Run {
    std::uint16_t begin, last;
    PartLabel label;
  };

  AxisRuns() = default;
  /// The runs of `grid` along `axis` (0, 1, 2); labels 1..parts are the parts of for_each_run_of().
  AxisRuns(const LabelGrid& grid, int axis, std::size_t parts);

  bool empty() const { return runs_.empty(); }
  /// Column by column, each column's runs in ascending order along the axis.
  const std::vector<Run>& runs() const { return runs_; }
  /// Whether run k is the last or the first of its column: where a scan along a column stops,
  /// without an index over all columns.
  bool column_last(std::size_t k) const { return (column_last_[k / 64] >> (k % 64)) & 1; }
  bool column_first(std::size_t k) const { return k == 0 || column_last(k - 1); }
  /// f(k) for the place k in runs() of every run labelled part + 1, ascending.
  template <class F>
  void for_each_run_of(std::size_t part, F&& f) const {
    const std::vector<std::uint8_t>& gaps = part_runs_[part];
    std::uint32_t k = 0;
    for (std::size_t i = 0; i < gaps.size();) {
      std::uint32_t gap = 0;
      for (int shift = 0;; shift += 7) {
        const std::uint8_t byte = gaps[i++];
        gap |= static_cast<std::uint32_t>(byte & 0x7f) << shift;
        if (!(byte & 0x80)) break;
      }
      k += gap;
      f(k);
    }
  }
  std::size_t memory_bytes() const;

 private:
  std::vector<Run> runs_;
  std::vector<std::uint64_t> column_last_;  ///< a bit a run: 6 bytes a run, where two flags made it 8
  /// Per part, the places of its runs in runs_ as gaps from the one before (the first from 0), 7 bits
  /// a byte, high bit set where more follow: most gaps span a column's few runs, so a place takes one
  /// byte where an index took four (72 MB of the 10,000-part module grid's 500 MB).
  std::vector<std::vector<std::uint8_t>> part_runs_;
};

}  // namespace blockplan::detail
