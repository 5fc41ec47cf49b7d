// What a VoxelScene holds behind its figures: the parts' OctoMap trees and keys, and the labelled
// grid (and octree) the voxel engine queries. The engine's stages and the tests of the voxel stage
// read it through VoxelScene::data(); the public API never shows OctoMap.
#pragma once

#include <octomap/OcTree.h>

#include <memory>
#include <vector>

#include "blockplan/voxel.hpp"
#include "label_grid.hpp"
#include "label_octree.hpp"

namespace blockplan {

/// One part's occupancy, beside its figures (PartVoxels).
struct PartOccupancy {
  std::unique_ptr<octomap::OcTree>
      tree;  ///< pruned; every voxel at the clamped occupied log-odds; null unless VoxelOptions::octrees. Read-only:
             ///< built without OctoMap's ray buffers, so insertRay/insertPointCloud must not be called on it
  std::vector<octomap::OcTreeKey>
      keys;  ///< every voxel, column by column (y, then x, then z); empty unless VoxelOptions::keep_keys
};

struct VoxelSceneData {
  std::vector<PartOccupancy> parts;     ///< in assembly order
  LabelGrid grid;                       ///< label = part index + 1, what the voxel engine queries
  std::unique_ptr<LabelOcTree> labels;  ///< the same labels as an octree, pruned; null unless VoxelOptions::octrees

  /// Index of the part filling the voxel at `key`, else -1.
  int part_at(const octomap::OcTreeKey& key) const {
    const PartLabel label = grid.label_at(key);
    return label == kNoPart ? -1 : static_cast<int>(label) - 1;
  }
};

}  // namespace blockplan
