// Internal: the rays the voxel engine takes from meshes instead of voxels. A part too slender for
// the grid (VoxelScene::slender) is crossed on its mesh by every ray; a ray that starts at a slender
// part — the DIG's rays from a screw's centroid — crosses every part near it on its mesh too, since
// the wall of the screw's hole lies within the first voxel of the ray. Embree stays in mesh_rays.cpp.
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
  static std::unique_ptr<MeshRays> make(const Assembly& assembly, const std::vector<char>& slender, double resolution);
  ~MeshRays();

  /// Which parts a ray from `origin` crosses on their meshes: 0, the slender parts; 1, from within
  /// a voxel of a slender part's bounding box, also every part whose box comes within two voxels of
  /// such a box.
  int set_for(const Eigen::Vector3d& origin) const;
  /// One flag per part: the parts of set `set`.
  const std::vector<char>& parts(int set) const;
  /// Adds the ray's inside segments of the parts of set `set`, paired as the exact engine pairs
  /// them, to `out`, and puts all of `out` in the order the ray meets them.
  void trace(int set, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const;
  std::size_t count(int set) const;

 private:
  struct Scenes;
  explicit MeshRays(std::unique_ptr<Scenes> scenes);
  std::unique_ptr<Scenes> scenes_;
};

}  // namespace blockplan::detail
