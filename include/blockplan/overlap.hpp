// Parts whose solids overlap: the common volume of every pair, for assembly validation.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan {

struct OverlapOptions {
  /// Columns across the larger side of the common bounding box (a lattice of up to this squared).
  int columns_across = 48;
  /// Optional, one each per mesh: the mesh it is a moved copy of (itself if none; load_assembly's
  /// parts that name one file turned alike), and by how much it is moved from it. A pair whose
  /// meshes are copies of an earlier pair's, both moved alike (within 1e-9 of the meshes' extent),
  /// takes that pair's volume instead of measuring its own.
  std::vector<std::size_t> copy_of;
  std::vector<Eigen::Vector3d> moved_by;
};

struct Overlap {
  std::size_t a = 0, b = 0;  ///< indices into the mesh list, a < b
  double volume = 0;         ///< common volume, model units³
  /// The overlap, earlier in the list, this one is a moved copy of (OverlapOptions::copy_of) and
  /// took its volume from, or its own index.
  std::size_t copy_of = 0;
};

/// Every pair of closed, outward-oriented meshes whose solids share volume, with the common volume:
/// exact along the thinnest axis of the pair's common bounding box, sampled across it on a lattice. Parts that merely
/// touch (coincident faces) share none. Bounding boxes prune the pairs (sort and sweep), so the cost follows the number
/// of pairs whose boxes overlap in volume, not n². Sorted by (a, b); deterministic for any thread count.
std::vector<Overlap> find_overlaps(const std::vector<const TriMesh*>& meshes, const OverlapOptions& options = {});

}  // namespace blockplan
