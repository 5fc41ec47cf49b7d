// Internal: the region a convex facet sweeps along a direction, less the tolerance band along the
// swept region's outside, and the first advance at which an obstacle triangle reaches into it.
//
// The sweep of a solid is its start pose plus the prisms of its front-facing facets; an obstacle
// collides when it reaches deeper than ε into that union, i.e. into the union eroded by ε. The
// erosion of a union is not the union of eroded prisms: a face tessellated into slivers narrower
// than 2ε (a cylinder's side seen edge on, a spacer's annulus, a box face's two halves) would keep
// nothing. So a prism gives way by ε only where the union ends: at its own silhouette sides and at
// the silhouette sides of the facets near it (within ε, reached across shared sides). Across a
// side shared with another sweeping facet it gives way not at all, nor across a concave edge to a
// face that does not sweep (a pocket's wall: the solid itself lies beyond it).
//
// Where the band is wider than ε: near a reflex corner of the swept region's outline (a hole's rim
// seen along its axis), or in a neighbourhood of more than 64 facets, the silhouette's lines would
// cut into the union; there the shared sides give way by ε as well (by a quarter of the facet's
// inradius to a triangle met head on, within 8°), as every side once did, and an obstacle narrower
// than 2ε lying along such a side is not seen.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "convex_facets.hpp"

namespace blockplan::detail {

/// Whether a facet with unit normal `normal` sweeps a prism along `dir` over `D`: it faces the
/// motion, and by more than a prism that ε empties on both ends.
inline bool sweeps(const Eigen::Vector3d& normal, const Eigen::Vector3d& dir, double D, double eps) {
  return normal.dot(dir) * D > 2 * eps;
}

struct FacetPrism {
  struct Plane {
    Eigen::Vector3d n;  ///< unit, outward
    double d;           ///< inside: n·x ≤ d
    /// how far the plane gives way: by ε (the ends, the silhouette), by the seam (a shared side
    /// when the neighbourhood could not be searched: first_contact), or not at all (a side shared
    /// with a sweeping facet, a concave edge)
    enum class Give : std::uint8_t { eps, seam, shared, none } give;
  };
  static constexpr int kMaxPlanes = 2 + kMaxFacetCorners + 32;
  std::array<Plane, kMaxPlanes> planes;
  int plane_count = 0;
  Eigen::Vector3d a, normal;  ///< a corner and the unit face normal
  Eigen::Vector3d u;          ///< the direction it is swept in
  double rate;                ///< normal·u > 0: how fast the face advances
  double quarter_inradius;    ///< of the facet (twice its area over its perimeter, a quarter of it)

  /// How far the face had advanced when the triangle (p, q, r) first reached deeper than ε into the
  /// prism, or +∞ if it never does: the triangle clipped to the planes, each moved in by what it
  /// gives way, then the smallest advance over the clipped polygon's corners.
  double first_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r, double eps) const;
};

/// Where a part's facets are: its mesh, the facets of the assembly, and the part's first facet and
/// first triangle in their numberings.
struct PartFacets {
  const TriMesh* mesh;
  const ConvexFacets* facets;
  std::size_t first_facet, first_triangle;
};

/// The prism of the part's facet `f` (local index) swept along `dir` over [0, D]. The facet must
/// sweep: sweeps() of its normal (its first triangle's) holds.
FacetPrism facet_prism(const PartFacets& part, std::size_t f, const Eigen::Vector3d& dir, double D, double eps);

}  // namespace blockplan::detail
