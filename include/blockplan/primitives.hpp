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
TriMesh make_cell_solid(const std::vector<double>& xs, const std::vector<double>& ys,
                        const std::vector<double>& zs,
                        const std::function<bool(int i, int j, int k)>& filled);

}  // namespace blockplan
