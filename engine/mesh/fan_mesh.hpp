// Internal: what every mesh reader ends with — vertices (x, y, z in a row) and polygons (vertex
// indices, checked by the reader) made into a TriMesh, each polygon fanned from its first corner.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan {

inline TriMesh fan_mesh(const std::vector<double>& xyz, const std::vector<std::vector<std::size_t>>& polygons) {
  TriMesh mesh;
  const auto vertices = static_cast<Eigen::Index>(xyz.size() / 3);
  mesh.vertices.resize(vertices, 3);
  for (Eigen::Index v = 0; v < vertices; ++v)
    mesh.vertices.row(v) << xyz[static_cast<std::size_t>(3 * v)], xyz[static_cast<std::size_t>(3 * v + 1)],
        xyz[static_cast<std::size_t>(3 * v + 2)];
  std::size_t triangles = 0;
  for (const auto& p : polygons)
    if (p.size() >= 3) triangles += p.size() - 2;
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles), 3);
  Eigen::Index t = 0;
  for (const auto& p : polygons)
    for (std::size_t k = 1; k + 1 < p.size(); ++k, ++t)
      mesh.triangles.row(t) << static_cast<int>(p[0]), static_cast<int>(p[k]), static_cast<int>(p[k + 1]);
  return mesh;
}

}  // namespace blockplan
