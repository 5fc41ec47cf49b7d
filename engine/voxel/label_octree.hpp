// An OctoMap occupancy octree whose leaves carry the id of the part that fills them.
//
// Pruning merges eight children only when they are all occupied by the same part, so a pruned tree
// still answers "which part is here" exactly. The node stays 16 bytes: the label sits in the padding
// after OcTreeNode's float.
#pragma once

#include <octomap/OcTreeNode.h>
#include <octomap/OccupancyOcTreeBase.h>

#include <cstdint>
#include <vector>

namespace blockplan {

using PartLabel = std::uint16_t;  ///< part index + 1; 0 means "no part"
constexpr PartLabel kNoPart = 0;
constexpr PartLabel kMixedLabel = 0xFFFF;  ///< an inner node over children of different parts
constexpr std::size_t kMaxLabelledParts = 0xFFFE;

class LabelNode : public octomap::OcTreeNode {
 public:
  LabelNode() = default;
  LabelNode(const LabelNode& rhs) = default;

  bool operator==(const LabelNode& rhs) const { return rhs.value == value && rhs.label_ == label_; }
  void copyData(const LabelNode& from) {
    OcTreeNode::copyData(from);
    label_ = from.label_;
  }

  PartLabel label() const { return label_; }
  void set_label(PartLabel label) { label_ = label; }

  /// Inner nodes: the most occupied child's occupancy, and the children's common label if any.
  void updateOccupancyChildren();

  /// Creates child i without touching the owning tree's node count, so that disjoint subtrees can
  /// be built in parallel (LabelOcTree::build counts the nodes afterwards).
  LabelNode* add_child(unsigned i);

 private:
  PartLabel label_ = kNoPart;
};

class LabelOcTree : public octomap::OccupancyOcTreeBase<LabelNode> {
 public:
  explicit LabelOcTree(double resolution);
  LabelOcTree* create() const override { return new LabelOcTree(resolution); }
  std::string getTreeType() const override { return "LabelOcTree"; }

  /// Replaces the content with the given voxels, pruned. `entries` holds (Morton code << 16 | label)
  /// per voxel, sorted by code, one entry per code. Disjoint octants are built in parallel; the tree
  /// is the same for any thread count.
  void build(const std::vector<std::uint64_t>& entries);

  /// Fills the voxel at `key` with `label`. If another part already fills it, keeps that part and
  /// returns false (the caller counts the conflict).
  bool fill(const octomap::OcTreeKey& key, PartLabel label);

  /// Label of the leaf at `key` (kNoPart where empty). Valid on pruned trees.
  PartLabel label_at(const octomap::OcTreeKey& key) const;

  /// Recomputes inner nodes after lazy fills, then merges uniform octants.
  void finish();
};

}  // namespace blockplan
