// Making a loaded triangle soup into a closed, consistently outward-oriented solid, or saying why not.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan {

struct RepairOptions {
  /// A triangle whose area is below (degenerate_relative · bounding-box diagonal)² is degenerate.
  double degenerate_relative = 1e-12;
};

struct RepairReport {
  std::size_t welded_vertices = 0;       ///< duplicate vertices merged (exact coordinate match)
  std::size_t degenerate_dropped = 0;    ///< zero-area or repeated-index triangles removed
  std::size_t flipped_triangles = 0;     ///< triangles reversed to make the orientation consistent
  std::size_t shells = 0;                ///< connected closed surfaces (a cavity counts as one)
  bool inverted = false;                 ///< the whole mesh was inside out and has been reversed

  /// One human-readable line per repair made; empty when the mesh needed none.
  std::vector<std::string> warnings() const;
};

/// Welds exactly coincident vertices, drops degenerate triangles, then requires a closed 2-manifold
/// (every edge shared by exactly two triangles) and orients each shell consistently, outward, with
/// cavities (shells nested inside an odd number of others) facing inward.
///
/// Throws Error(input) for: no triangles, a non-finite coordinate, an open surface (edges used once),
/// a non-manifold edge (used three or more times), or a non-orientable surface. The message names
/// the count and the first offending location.
RepairReport repair_mesh(TriMesh& mesh, const RepairOptions& options = {});

}  // namespace blockplan
