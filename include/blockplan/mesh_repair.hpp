// Making a loaded triangle soup into a closed, consistently outward-oriented solid, or saying why not.
//
// CAD exports are closed in the modeller but not always in the file: vertices that should be one
// differ in their last float digits, a vertex lies on its neighbour's edge (a T-junction), a few
// triangles are missing along a seam. Those are repaired, each counted; a real opening is refused.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "blockplan/finding.hpp"
#include "blockplan/mesh.hpp"

namespace blockplan {

struct RepairOptions {
  /// A triangle whose area is below (degenerate_relative · bounding-box diagonal)² is degenerate.
  double degenerate_relative = 1e-12;
  /// Vertices closer than weld_relative × the mesh's bounding-box diagonal are one vertex, and a
  /// vertex that close to a boundary edge splits it (a T-junction). 0: exact matches only.
  double weld_relative = 1e-6;
  /// Upper bound on that weld distance, model units (the assembly's contact tolerance, so that
  /// welding never closes a gap that planning would see); 0: no bound.
  double weld_max = 0;
  /// A hole (a loop of boundary edges) is closed when the area that closes it is at most this
  /// fraction of the mesh's surface area; a larger one is an opening and the mesh is refused.
  double hole_area_fraction = 1e-2;
  /// Units named in messages ("mm"); empty: "units".
  std::string unit_name;
};

struct RepairReport {
  std::size_t welded_vertices = 0;       ///< duplicate vertices merged (exact coordinate match)
  std::size_t near_welded_vertices = 0;  ///< vertices merged with a neighbour within the weld distance
  double weld_distance = 0;              ///< the weld distance used, model units
  std::size_t tjunctions_split = 0;      ///< boundary edges split at a vertex lying on them
  std::size_t holes_filled = 0;          ///< small boundary loops closed
  double hole_area_added = 0;            ///< area of the triangles that closed them, model units²
  std::size_t degenerate_dropped = 0;    ///< zero-area or repeated-index triangles removed
  std::size_t flipped_triangles = 0;     ///< triangles reversed to make the orientation consistent
  std::size_t shells = 0;                ///< connected closed surfaces (a cavity counts as one)
  bool inverted = false;                 ///< the whole mesh was inside out and has been reversed

  /// One finding per repair a user should hear of (exact-duplicate welding, which every STL needs,
  /// is not one); empty when the mesh needed none. File and part are left for the caller; lengths
  /// are named in `unit_name`.
  std::vector<Finding> findings(const std::string& unit_name = "units") const;
};

/// Welds coincident vertices (exactly, then within the weld distance), drops degenerate triangles,
/// splits T-junctions, closes small holes, then requires a closed 2-manifold (every edge shared by
/// exactly two triangles) and orients each shell consistently, outward, with cavities (shells nested
/// inside an odd number of others) facing inward.
///
/// Throws Error(input) for: no triangles, a non-finite coordinate, an opening too large to be a
/// hole (the message gives the largest opening's area against the surface), a boundary that does
/// not form loops, a non-manifold edge (used three or more times), or a non-orientable surface. The
/// message names the count and the first offending location.
RepairReport repair_mesh(TriMesh& mesh, const RepairOptions& options = {});

}  // namespace blockplan
