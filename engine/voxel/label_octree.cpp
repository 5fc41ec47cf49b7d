#include "label_octree.hpp"

#include "octree_build.hpp"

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

LabelNode* LabelNode::add_child(unsigned i) {
  if (!children) {
    children = new octomap::AbstractOcTreeNode*[8];
    for (unsigned k = 0; k < 8; ++k) children[k] = nullptr;
  }
  auto* child = new LabelNode();
  children[i] = child;
  return child;
}

void LabelOcTree::build(const std::vector<std::uint64_t>& entries) {
  clear();
  if (entries.empty()) return;
  root = new LabelNode();
  tree_size = 1;
  size_changed = true;
  const float occupied = getClampingThresMaxLog();
  const auto same = [](std::uint64_t a, std::uint64_t b) { return (a & 0xFFFF) == (b & 0xFFFF); };
  const auto set_leaf = [occupied](LabelNode* n, std::uint64_t e) {
    n->setLogOdds(occupied);
    n->set_label(static_cast<PartLabel>(e & 0xFFFF));
  };
  const auto make_child = [](LabelNode* n, unsigned i) { return n->add_child(i); };

  // Split the top of the tree sequentially until there are enough octants to share out.
  struct Octant {
    LabelNode* node;
    int level;
    const std::uint64_t *begin, *end;
  };
  std::vector<Octant> work{{root, detail::kTreeDepth, entries.data(), entries.data() + entries.size()}};
  std::vector<LabelNode*> split;  // in top-down order
  while (work.size() < 64) {
    std::vector<Octant> next;
    bool grew = false;
    for (const Octant& o : work) {
      const auto full = std::uint64_t{1} << (3 * o.level);
      if (o.level <= 4 || static_cast<std::uint64_t>(o.end - o.begin) == full) {
        next.push_back(o);  // small, or possibly one uniform leaf: leave it to build_octant
        continue;
      }
      const int child_shift = 16 + 3 * (o.level - 1);
      for (const std::uint64_t* first = o.begin; first < o.end;) {
        const unsigned child = static_cast<unsigned>((*first >> child_shift) & 7u);
        const std::uint64_t* last = first;
        while (last < o.end && ((*last >> child_shift) & 7u) == child) ++last;
        next.push_back({o.node->add_child(child), o.level - 1, first, last});
        ++tree_size;
        first = last;
      }
      split.push_back(o.node);
      grew = true;
    }
    work.swap(next);
    if (!grew) break;
  }
  std::vector<std::size_t> created(work.size(), 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t w = 0; w < static_cast<std::ptrdiff_t>(work.size()); ++w) {
    const Octant& o = work[static_cast<std::size_t>(w)];
    created[static_cast<std::size_t>(w)] =
        detail::build_octant(o.node, o.level, o.begin, o.end, 16, same, set_leaf, make_child);
  }
  for (std::size_t c : created) tree_size += c;
  for (auto it = split.rbegin(); it != split.rend(); ++it) (*it)->updateOccupancyChildren();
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
