// Internal: the broad phase shared by the overlap check and contact detection.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// Every pair (a, b), a < b, of boxes that intersect (closed: touching faces count), sorted, found
/// by sorting on min x and sweeping: the cost follows the number of pairs, not n².
std::vector<std::pair<std::size_t, std::size_t>> intersecting_box_pairs(const std::vector<Box3>& boxes);

}  // namespace blockplan::detail
