// Sets of parts as the planner and the replay pass them: vectors of part indices.
#pragma once

#include <cstddef>
#include <vector>

namespace blockplan {

/// `from` less every part of `take`, in `from`'s order (`take` in any order).
std::vector<std::size_t> without(const std::vector<std::size_t>& from, const std::vector<std::size_t>& take);

}  // namespace blockplan
