// Internal: the rays the voxel engine takes from meshes instead of voxels. A part too slender for
// the grid (VoxelScene::slender) is crossed on its mesh by every ray; a ray that starts at a slender
// part — the DIG's rays from a screw's centroid — is traced on every part's mesh, since the wall of
// the screw's hole lies within the ray's first voxel. Embree stays in mesh_rays.cpp.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/geometry_engine.hpp"

namespace blockplan::detail {

class MeshRays {
 public:
  /// Null when no part is slender. `slender`: one flag per part; `resolution`: the grid's edge.
  /// `exact`, if given, traces the rays from slender parts (the confirmed engine's exact engine:
  /// the same segments, no second scene of every part); else a scene of every part is built here.
  static std::unique_ptr<MeshRays> make(const Assembly& assembly, const std::vector<char>& slender, double resolution,
                                        const GeometryEngine* exact);
  ~MeshRays();

  const std::vector<char>& slender() const;
  /// Whether `origin` lies within a voxel of a slender part's bounding box.
  bool starts_at_slender(const Eigen::Vector3d& origin) const;
  /// Every part's inside segments along the ray, from the meshes, as the exact engine traces them.
  void trace_all(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                 std::vector<RaySegment>& out) const;
  /// Adds the slender parts' inside segments along the ray to `out`, paired as the exact engine
  /// pairs them, and puts all of `out` in the order the ray meets them.
  void add_slender(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                   std::vector<RaySegment>& out) const;

 private:
  struct Scenes;
  explicit MeshRays(std::unique_ptr<Scenes> scenes);
  std::unique_ptr<Scenes> scenes_;
};

}  // namespace blockplan::detail
