// Internal: candidate contact pairs that repeat one another — the same two shapes at the same
// offset: the copies of a tiling, the bricks of a wall, identical fasteners in identical fittings —
// so that contact detection examines one pair of each kind and gives the others its contact.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan::detail {

/// For each part, the first part whose mesh is the same up to a translation (the same triangles,
/// and every vertex, less the mesh's first, within 1e-9 of the part's size of the other's); its own
/// index when none comes before it.
std::vector<std::size_t> same_shape_as(const Assembly& assembly);

/// For each pair k of `pairs` (a < b): the first pair j ≤ k, both `eligible`, whose parts have the
/// shapes of k's in the same order at the same offset (their meshes' first vertices apart by the same
/// vector, within 1e-9 of the larger part's size), so that pair k is pair j translated; k itself
/// when none comes before it or k is not eligible.
std::vector<std::size_t> repeated_pairs(const Assembly& assembly,
                                        const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                        const std::vector<char>& eligible);

}  // namespace blockplan::detail
