// Triangle meshes and their closed-form mass properties.
//
// A TriMesh is an indexed triangle list in double precision. For a closed mesh the triangles are
// ordered counter-clockwise seen from outside (outward normals), which is what mesh_repair makes of
// any loaded mesh.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace blockplan {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  ///< V×3, model units
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;    ///< F×3, vertex indices
using Box3 = Eigen::AlignedBox3d;

struct TriMesh {
  Vertices vertices;
  Triangles triangles;

  /// The mesh of these points and triangles (corner indices into `points`), as generators build them.
  static TriMesh from_lists(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<std::array<int, 3>>& triangles);

  Eigen::Index vertex_count() const { return vertices.rows(); }
  Eigen::Index triangle_count() const { return triangles.rows(); }
  Eigen::Vector3d corner(Eigen::Index triangle, int k) const {
    return vertices.row(triangles(triangle, k)).transpose();
  }
  /// The triangle's unit normal, outward on a closed mesh (its corners counter-clockwise).
  Eigen::Vector3d unit_normal(Eigen::Index triangle) const {
    return (corner(triangle, 1) - corner(triangle, 0)).cross(corner(triangle, 2) - corner(triangle, 0)).normalized();
  }
};

struct MassProperties {
  double volume = 0;         ///< model units³, positive for an outward-oriented closed mesh
  Eigen::Vector3d centroid;  ///< volume centroid, model units
  double area = 0;           ///< surface area, model units²
  Box3 bounds;               ///< axis-aligned bounding box of the vertices

  MassProperties() = default;
  MassProperties(const MassProperties&) = default;
  MassProperties& operator=(const MassProperties&) = default;
  /// Copying fixed-size Eigen values throws nothing, but Eigen's AlignedBox does not say so, and
  /// without a move that does, a Part could not move without throwing either: a growing
  /// std::vector<Part> copied every part's mesh (an eighth of loading sixteen pumps side by side).
  MassProperties(MassProperties&& other) noexcept
      : volume(other.volume), centroid(other.centroid), area(other.area), bounds(other.bounds) {}
  MassProperties& operator=(MassProperties&& other) noexcept {
    volume = other.volume, centroid = other.centroid, area = other.area, bounds = other.bounds;
    return *this;
  }
};

/// Volume, volume centroid (divergence theorem over the triangles), area and bounds. Exact up to
/// rounding for any closed mesh; the volume is signed (negative when the mesh is inside out).
MassProperties mass_properties(const TriMesh& mesh);

Box3 bounds_of(const TriMesh& mesh);

/// The mesh with every vertex mapped by `pose` (rigid motion).
TriMesh transformed(const TriMesh& mesh, const Eigen::Isometry3d& pose);

/// Appends `other` to `mesh` (indices shifted), e.g. to build one part from several shells.
void append(TriMesh& mesh, const TriMesh& other);

}  // namespace blockplan
