#include "blockplan/part_set.hpp"

#include <algorithm>
#include <iterator>
#include <numeric>

namespace blockplan {

std::vector<std::size_t> all_parts(std::size_t count) {
  std::vector<std::size_t> out(count);
  std::iota(out.begin(), out.end(), std::size_t{0});
  return out;
}

std::vector<std::size_t> without(const std::vector<std::size_t>& from, const std::vector<std::size_t>& take) {
  std::vector<std::size_t> sorted_take = take, out;
  std::sort(sorted_take.begin(), sorted_take.end());
  for (std::size_t p : from)
    if (!std::binary_search(sorted_take.begin(), sorted_take.end(), p)) out.push_back(p);
  return out;
}

std::vector<std::size_t> united(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  std::vector<std::size_t> out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace blockplan
