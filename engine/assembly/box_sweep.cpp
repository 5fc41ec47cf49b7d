#include "box_sweep.hpp"

#include <algorithm>
#include <numeric>

namespace blockplan::detail {

std::vector<std::pair<std::size_t, std::size_t>> intersecting_box_pairs(const std::vector<Box3>& boxes) {
  const std::size_t n = boxes.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
    return boxes[p].min().x() != boxes[q].min().x() ? boxes[p].min().x() < boxes[q].min().x() : p < q;
  });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t u = 0; u < n; ++u)
    for (std::size_t v = u + 1; v < n && boxes[order[v]].min().x() <= boxes[order[u]].max().x(); ++v)
      if (boxes[order[u]].intersects(boxes[order[v]]))
        pairs.emplace_back(std::min(order[u], order[v]), std::max(order[u], order[v]));
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace blockplan::detail
