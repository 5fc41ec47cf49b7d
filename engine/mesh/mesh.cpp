#include "blockplan/mesh.hpp"

namespace blockplan {

Box3 bounds_of(const TriMesh& mesh) {
  Box3 box;  // empty
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v) box.extend(mesh.vertices.row(v).transpose());
  return box;
}

TriMesh TriMesh::from_lists(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<std::array<int, 3>>& triangles) {
  TriMesh m;
  m.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v) m.vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  m.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    m.triangles.row(static_cast<Eigen::Index>(t)) << triangles[t][0], triangles[t][1], triangles[t][2];
  return m;
}

MassProperties mass_properties(const TriMesh& mesh) {
  MassProperties out;
  out.bounds = bounds_of(mesh);
  out.centroid.setZero();
  if (mesh.triangle_count() == 0) return out;
  // Integrate relative to the box centre: the signed tetrahedra then stay small and the sums do not
  // cancel catastrophically for parts far from the origin.
  const Eigen::Vector3d origin = out.bounds.center();
  double six_volume = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // Σ 6·vol_t · (a+b+c)
  double twice_area = 0;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0) - origin;
    const Eigen::Vector3d b = mesh.corner(t, 1) - origin;
    const Eigen::Vector3d c = mesh.corner(t, 2) - origin;
    const double det = a.dot(b.cross(c));
    six_volume += det;
    moment += det * (a + b + c);
    twice_area += (b - a).cross(c - a).norm();
  }
  out.volume = six_volume / 6.0;
  out.area = twice_area / 2.0;
  // centroid of a tetrahedron (0,a,b,c) is (a+b+c)/4
  out.centroid = six_volume != 0 ? Eigen::Vector3d(origin + moment / (4.0 * six_volume)) : origin;
  return out;
}

TriMesh transformed(const TriMesh& mesh, const Eigen::Isometry3d& pose) {
  TriMesh out = mesh;
  for (Eigen::Index v = 0; v < out.vertex_count(); ++v)
    out.vertices.row(v) = (pose * Eigen::Vector3d(mesh.vertices.row(v).transpose())).transpose();
  return out;
}

void append(TriMesh& mesh, const TriMesh& other) {
  const Eigen::Index v0 = mesh.vertex_count(), t0 = mesh.triangle_count();
  mesh.vertices.conservativeResize(v0 + other.vertex_count(), 3);
  mesh.vertices.bottomRows(other.vertex_count()) = other.vertices;
  mesh.triangles.conservativeResize(t0 + other.triangle_count(), 3);
  mesh.triangles.bottomRows(other.triangle_count()) = other.triangles.array() + static_cast<int>(v0);
}

}  // namespace blockplan
