// Internal: building a pruned OctoMap tree bottom-up from a sorted list of leaf voxels.
//
// Inserting voxels one by one allocates every leaf and every inner node, then prune() frees most of
// them again; for solid parts that allocation is most of the cost. Building from Morton-sorted
// voxels creates only the nodes of the pruned tree: an octant that is full (and uniform) becomes one
// leaf at once. The result is node for node the tree that insertion followed by prune() gives.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>  // not self-contained: needs the standard headers first

namespace blockplan::detail {

constexpr int kTreeDepth = 16;

/// Interleaves the key bits as OctoMap numbers children (x → 1, y → 2, z → 4 at every level), so
/// sorting by this code lists the voxels octant by octant.
inline std::uint64_t morton_code(const octomap::OcTreeKey& k) {
  auto spread = [](std::uint64_t v) {  // 16 bits → every third bit
    v = (v | (v << 32)) & 0x001F00000000FFFFull;
    v = (v | (v << 16)) & 0x001F0000FF0000FFull;
    v = (v | (v << 8)) & 0x100F00F00F00F00Full;
    v = (v | (v << 4)) & 0x10C30C30C30C30C3ull;
    v = (v | (v << 2)) & 0x1249249249249249ull;
    return v;
  };
  return spread(k[0]) | (spread(k[1]) << 1) | (spread(k[2]) << 2);
}

/// Stable LSD radix sort on the 48 code bits starting at bit `shift` (equal codes keep their order).
void radix_sort_codes(std::vector<std::uint64_t>& values, int shift);

/// Fills `node`, which covers 8^level voxels, from entries[begin, end): all inside that octant and
/// sorted, each carrying its Morton code at bit `shift`, no code twice. `same(a, b)` says whether two leaves may
/// merge; `set_leaf(node, entry)` writes a leaf; `make_child(node, i)` creates child i. Returns the
/// number of nodes created below `node`.
template <class Node, class Same, class SetLeaf, class MakeChild>
std::size_t build_octant(Node* node, int level, const std::uint64_t* begin, const std::uint64_t* end, int shift,
                         const Same& same, const SetLeaf& set_leaf, const MakeChild& make_child) {
  const auto count = static_cast<std::uint64_t>(end - begin);
  if (count == (std::uint64_t{1} << (3 * level))) {
    bool uniform = true;
    for (const std::uint64_t* e = begin + 1; e < end && uniform; ++e) uniform = same(*begin, *e);
    if (uniform) {
      set_leaf(node, *begin);
      return 0;
    }
  }
  std::size_t created = 0;
  const int child_shift = shift + 3 * (level - 1);
  for (const std::uint64_t* first = begin; first < end;) {
    const unsigned child = static_cast<unsigned>((*first >> child_shift) & 7u);
    const std::uint64_t* last = first;
    while (last < end && ((*last >> child_shift) & 7u) == child) ++last;
    Node* c = make_child(node, child);
    created += 1 + build_octant(c, level - 1, first, last, shift, same, set_leaf, make_child);
    first = last;
  }
  node->updateOccupancyChildren();
  return created;
}

}  // namespace blockplan::detail
