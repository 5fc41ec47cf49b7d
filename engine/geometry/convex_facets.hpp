// Internal: a mesh's coplanar neighbouring triangles merged into convex polygons, the faces the
// exact engine sweeps. Shrinking a triangle's prism by ε on every side loses what lies within ε of
// a diagonal that only the tessellation drew: a box face's two halves, each shrunk, miss a corner
// that reaches 2.5ε into the face's middle. Shrinking the convex polygon the triangles make
// together is the erosion of the face itself.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// The most corners a facet gets; larger coplanar regions are split (a clipped triangle then has at
/// most 3 + kMaxFacetCorners + 2 corners).
inline constexpr int kMaxFacetCorners = 32;

/// Facets of one or more meshes, each a convex polygon of one mesh's vertices, counter-clockwise
/// about its outward normal, in flat arrays.
struct ConvexFacets {
  /// facet f's corners are corners[first[f] .. first[f + 1]) (one entry more than facets)
  std::vector<std::uint32_t> first{0};
  std::vector<std::int32_t> corners;  ///< vertex indices in the facet's mesh
  /// the triangle across the side from corner k to k + 1 (local index in the mesh, as
  /// triangle_neighbours gives it), or −1
  std::vector<std::int32_t> across;
  std::vector<std::int32_t> seed;  ///< per facet: one of its triangles (its normal is the facet's)
  /// per triangle of the meshes appended, in order: the facet it lies in
  std::vector<std::int32_t> facet_of;

  std::size_t size() const { return first.size() - 1; }
  std::size_t corner_count(std::size_t f) const { return first[f + 1] - first[f]; }
};

/// Each triangle's neighbours (local indices): across the side from corner k to k + 1, or −1 where
/// that side is not shared by exactly two triangles. Sides are matched by their corners' vertex
/// indices (a validated mesh is a closed 2-manifold).
std::vector<std::array<std::int32_t, 3>> triangle_neighbours(const TriMesh& mesh);

/// Appends `mesh`'s facets to `out`. A triangle joins a facet across a shared side when its corner
/// off that side lies within `flatness` of the plane of the facet's first triangle, the two normals
/// agree to 0.1° and the polygon stays convex; every triangle lands in exactly one facet.
void append_convex_facets(const TriMesh& mesh, double flatness, ConvexFacets& out);

/// Appends each of `found` (facets found on their own, as append_convex_facets gives them to an
/// empty set), in order, to `out`, as if they had been found there: what lets meshes find their
/// facets side by side.
void join_facets(const std::vector<ConvexFacets>& found, ConvexFacets& out);

}  // namespace blockplan::detail
