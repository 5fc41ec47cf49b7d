// Closed, outward-oriented meshes of parametric solids, for fixtures, generators and tests.
// All lengths in model units.
#pragma once

#include <functional>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan {

/// Axis-aligned box [lo, hi]: 8 vertices, 12 triangles.
TriMesh make_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// Right prism over a regular `segments`-gon inscribed in a circle of `radius` about the z axis
/// through `base` (the centre of the bottom face), `height` tall. Vertex 0 of the polygon lies on +x.
/// Volume: segments/2 · radius² · sin(2π/segments) · height.
TriMesh make_cylinder(const Eigen::Vector3d& base, double radius, double height, int segments);

/// Tetrahedron on four points in any order (oriented outward here).
TriMesh make_tetrahedron(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                         const Eigen::Vector3d& d);

/// Union of the cells [xs[i], xs[i+1]] × [ys[j], ys[j+1]] × [zs[k], zs[k+1]] for which filled(i, j, k),
/// as one closed mesh whose faces all lie on the grid planes (so neighbouring solids built on the same
/// planes meet face to face). Notches, slots, blind square holes and frames are a few cells each.
/// The filled cells must not meet only along an edge or a corner (that is non-manifold).
TriMesh make_cell_solid(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& zs,
                        const std::function<bool(int i, int j, int k)>& filled);

}  // namespace blockplan

namespace blockplan {

using Polygon2 = std::vector<Eigen::Vector2d>;  ///< simple polygon, either orientation, model units

/// Regular `segments`-gon inscribed in the circle (centre, radius); vertex k at angle
/// phase + 2πk/segments. make_cylinder and round holes use the same points, so a pin built with the
/// same centre, radius and segments fits its hole face to face.
Polygon2 circle_polygon(const Eigen::Vector2d& centre, double radius, int segments, double phase = 0);

/// Solid of revolution about the z axis through `base`: the closed `profile` polygon, points (r, z)
/// with r ≥ 0 (z relative to base.z), turned through a full circle in `segments` steps, the k-th at
/// angle 2πk/segments as circle_polygon places them. Points with r = 0 lie on the axis (a pin's end);
/// an edge may run along the axis. Outward oriented. Bolts, nuts, threads as rings of flanks.
TriMesh make_lathe(const Eigen::Vector3d& base, const Polygon2& profile, int segments);

/// Axis-aligned rectangle [lo, hi].
Polygon2 rectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

/// A prismatic hole through part of a prism: the polygon, extruded over [z_from, z_to]. A hole must
/// reach the top or the bottom of the prism (or both: a through hole); one reaching only the top is
/// a blind hole with a floor at z_from.
struct PrismHole {
  Polygon2 polygon;
  double z_from = 0, z_to = 0;
};

/// Prism over the simple polygon `outer` from z0 to z1 with the given holes (strictly inside
/// `outer`, disjoint). Caps are triangulated with CGAL's constrained Delaunay triangulation, without
/// added points. Volume: area(outer)·(z1 − z0) − Σ area(hole)·(z_to − z_from).
TriMesh make_prism(const Polygon2& outer, const std::vector<PrismHole>& holes, double z0, double z1);

}  // namespace blockplan
