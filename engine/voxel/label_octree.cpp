#include "blockplan/label_octree.hpp"


namespace blockplan {

void LabelNode::updateOccupancyChildren() {
  setLogOdds(getMaxChildLogOdds());
  PartLabel common = kNoPart;
  bool first = true;
  for (unsigned i = 0; i < 8; ++i) {
    if (!children || !children[i]) {
      common = kMixedLabel;
      break;
    }
    const PartLabel l = static_cast<const LabelNode*>(children[i])->label();
    if (first) common = l, first = false;
    else if (l != common) common = kMixedLabel;
  }
  label_ = common;
}

LabelOcTree::LabelOcTree(double resolution) : OccupancyOcTreeBase<LabelNode>(resolution) {}

bool LabelOcTree::fill(const octomap::OcTreeKey& key, PartLabel label) {
  LabelNode* node = setNodeValue(key, getClampingThresMaxLog(), /*lazy_eval=*/true);
  if (node->label() != kNoPart && node->label() != label) return false;
  node->set_label(label);
  return true;
}

PartLabel LabelOcTree::label_at(const octomap::OcTreeKey& key) const {
  const LabelNode* node = search(key);
  return node ? node->label() : kNoPart;
}

void LabelOcTree::finish() {
  updateInnerOccupancy();
  prune();
}

}  // namespace blockplan
