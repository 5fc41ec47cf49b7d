// Sets that can only move together: the directional blocking graph of a subassembly (Wilson &
// Latombe's NDBG sampled at a few directions) and its strongly connected components.
//
// Along a direction d, part i is blocked by part j when i moving alone along d would run into j —
// at once (a contact normal from j into i turns against d) or later (a sweep of i meets j). A set
// closed under "is blocked by" (every part that blocks one of its parts is in it) has no blocking
// edge to the rest and can leave along d as a whole, however locked its parts are alone: a face of
// a frame whose beam ends sit in the sockets of its corners. Each strongly connected component
// together with everything it reaches is such a set, the smallest one holding that component.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "blockplan/assembly.hpp"
#include "blockplan/contact.hpp"
#include "blockplan/geometry_engine.hpp"

namespace blockplan {

struct BlockingGroupOptions {
  /// Directions tried: the six axes, then the node's contact normals (both senses) by contact area,
  /// near-repeats (within 3°) dropped, up to this many in all.
  int max_directions = 14;
  /// Surfaces this close touch (sweeps), model units; 0: the liaison graph's tolerance.
  double tolerance = 0;
};

struct BlockingGroup {
  std::vector<std::size_t> parts;  ///< sorted; never the base, never the whole node
  Eigen::Vector3d direction;       ///< unit: along it no part outside the set blocks one inside
};

/// The blocking relation itself: every part of `is_reference` (a flag per part of the assembly) that
/// keeps `moving` from translating by `distance` along `d` (unit), sorted: those touching it whose
/// contact normals turn against d, and every other the sweep meets, not only the first (the
/// engine's first look: GeometryEngine::obstacles_met; on the confirmed engine the voxels alone —
/// a proposal, whose removal is checked like any other). `tolerance`: the sweep's.
std::vector<std::size_t> parts_in_the_way(const LiaisonGraph& graph, const GeometryEngine& engine,
                                          const std::vector<std::size_t>& moving, const std::vector<char>& is_reference,
                                          const Eigen::Vector3d& d, double distance, double tolerance);

/// The closed sets of the directional blocking graphs of `parts` (the node) that do not hold `base`,
/// each once (with the first direction that gave it), smallest first, then in direction order.
/// Sweeps go to `engine`; O(directions × parts) sweeps, each repeated once per blocker found.
std::vector<BlockingGroup> blocking_groups(const Assembly& assembly, const LiaisonGraph& graph,
                                           const GeometryEngine& engine, const std::vector<std::size_t>& parts,
                                           std::size_t base, const BlockingGroupOptions& options = {});

}  // namespace blockplan
