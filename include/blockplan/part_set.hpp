// Sets of parts as the planner and the replay pass them: vectors of part indices.
#pragma once

#include <cstddef>
#include <vector>

namespace blockplan {

/// `from` less every part of `take`, in `from`'s order (`take` in any order).
/// Every part of an assembly of `count` parts: 0, 1, …, count − 1.
std::vector<std::size_t> all_parts(std::size_t count);

std::vector<std::size_t> without(const std::vector<std::size_t>& from, const std::vector<std::size_t>& take);

}  // namespace blockplan
