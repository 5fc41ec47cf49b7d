#include "octree_build.hpp"

#include <array>

namespace blockplan::detail {

void radix_sort_codes(std::vector<std::uint64_t>& values, int shift) {
  std::vector<std::uint64_t> scratch(values.size());
  for (int pass = 0; pass < 6; ++pass) {
    const int bit = shift + 8 * pass;
    std::array<std::size_t, 257> offset{};
    for (std::uint64_t v : values) ++offset[((v >> bit) & 0xFF) + 1];
    for (int b = 0; b < 256; ++b) offset[b + 1] += offset[b];
    for (std::uint64_t v : values) scratch[offset[(v >> bit) & 0xFF]++] = v;
    values.swap(scratch);
  }
}

}  // namespace blockplan::detail
