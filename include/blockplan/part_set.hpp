// Sets of parts as the planner and the replay pass them: vectors of part indices.
#pragma once

#include <cstddef>
#include <vector>

namespace blockplan {

/// Every part of an assembly of `count` parts: 0, 1, …, count − 1.
std::vector<std::size_t> all_parts(std::size_t count);

/// `from` less every part of `take`, in `from`'s order (`take` in any order).
std::vector<std::size_t> without(const std::vector<std::size_t>& from, const std::vector<std::size_t>& take);

/// The parts of both sorted sets, sorted, each once.
std::vector<std::size_t> united(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b);

}  // namespace blockplan
