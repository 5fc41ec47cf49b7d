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
  /// leaves them off, and the keys too (keep_keys): at 1,000 parts they were half of the voxel set-up's time.
  bool octrees = true;
  /// Keep each part's keys (PartVoxels::keys) once the grid and the octrees hold them: octovis
  /// export and tests read them. The planner's engine reads the label grid alone and drops them
  /// (6 bytes a voxel: 34 MB of the 1,000-part module grid's scene).
  bool keep_keys = true;
  /// Parts slender for the grid (slender_parts: a mean cross-section under slender_cells² voxels)
  /// have the voxel engine's rays traced on their meshes; 0: every ray on the voxels alone. Measured
  /// on the rc-car at its 2.06 mm edge: the DIG entries of its M3 screws and 4.4 mm axles were off
  /// by up to 34 of 128 directions on voxels, with 40 % of its parts under 3 × 3 voxels.
  double slender_cells = 3;
  /// Called after each part, from one thread at a time: (parts done, parts in all).
  std::function<void(std::size_t, std::size_t)> progress;
};

}  // namespace blockplan
