// How the voxel engine voxelises an assembly: the options alone, so that the planner's and the
// CLI's headers name them without OctoMap.
#pragma once

#include <cstddef>
#include <functional>

namespace blockplan {

struct VoxelOptions {
  /// Voxel edge, model units; 0 picks default_resolution().
  double resolution = 0;
  /// Refuse (Error limit) when the estimated memory exceeds this many bytes; 0: half the RAM.
  std::size_t memory_budget = 0;
  /// Warn when a part's voxel volume differs from its mesh volume by more than this fraction.
  double volume_warning = 0.05;
  /// Also build each part's OcTree and the labelled scene OcTree (PartVoxels::tree, VoxelScene::labels:
  /// octovis files, tree queries). The planner's engine reads the keys and the label grid alone and
  /// leaves them off: at 1,000 parts they were half of the voxel set-up's time.
  bool octrees = true;
  /// Called after each part, from one thread at a time: (parts done, parts in all).
  std::function<void(std::size_t, std::size_t)> progress;
};

}  // namespace blockplan
