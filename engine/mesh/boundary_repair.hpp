// Internal: closing a mesh whose boundary is an artefact of its export rather than of its shape.
// Used by repair_mesh after welding, before the closed-manifold check.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// Replaces the vertices by the first `count` rows of `kept` and renumbers every triangle corner v
/// to remap[v]. Returns how many vertices were merged away.
std::size_t keep_vertices(TriMesh& mesh, Vertices& kept, int count, const std::vector<int>& remap);

/// Merges every vertex into the first earlier vertex within `distance` (a grid of that cell size
/// finds them), then renumbers the triangles. Returns how many vertices were merged.
std::size_t weld_within(TriMesh& mesh, double distance);

/// Splits each edge used by one triangle only at the boundary vertices lying on it within
/// `distance` (strictly between its ends), so that both sides of a T-junction share the vertex.
/// Returns how many splits were made.
std::size_t split_tjunctions(TriMesh& mesh, double distance);

struct HoleFilling {
  std::size_t boundary_edges = 0;                        ///< edges used by one triangle, before filling
  std::size_t loops = 0;                                 ///< the loops they form
  std::size_t filled = 0;                                ///< loops closed (all of them, or none)
  double area_added = 0;                                 ///< area of the triangles added, model units²
  double largest_area = 0;                               ///< area needed to close the largest loop, model units²
  Eigen::Vector3d largest_at = Eigen::Vector3d::Zero();  ///< a vertex of that loop
  bool loops_closed = true;                              ///< false: the boundary does not decompose into loops
};

/// Closes every boundary loop when each needs at most `max_area` to close: a loop of three edges
/// by one triangle, a longer one by a fan around its centroid, each new triangle facing the way of
/// the triangle across its boundary edge. Fills nothing when one loop is larger (the caller refuses
/// the mesh with the figures returned).
HoleFilling fill_small_holes(TriMesh& mesh, double max_area);

}  // namespace blockplan::detail
