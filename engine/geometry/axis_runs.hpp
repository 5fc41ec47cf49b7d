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

#include "blockplan/label_grid.hpp"

namespace blockplan::detail {

class AxisRuns {
 public:
  /// Voxels [begin, last] along the axis (grid coordinates, which fit 16 bits as keys do), all of
  /// part label − 1; flagged where its column starts and ends, so that a scan along a column knows
  /// where to stop without an index over all columns.
  struct Run {
    std::uint16_t begin, last;
    PartLabel label;
    bool column_first, column_last;
  };

  AxisRuns() = default;
  /// The runs of `grid` along `axis` (0, 1, 2); labels 1..parts index part_runs().
  AxisRuns(const LabelGrid& grid, int axis, std::size_t parts);

  bool empty() const { return runs_.empty(); }
  /// Column by column, each column's runs in ascending order along the axis.
  const std::vector<Run>& runs() const { return runs_; }
  /// The places in runs() of the runs labelled part + 1.
  const std::vector<std::uint32_t>& part_runs(std::size_t part) const { return part_runs_[part]; }
  std::size_t memory_bytes() const;

 private:
  std::vector<Run> runs_;
  std::vector<std::vector<std::uint32_t>> part_runs_;
};

}  // namespace blockplan::detail
