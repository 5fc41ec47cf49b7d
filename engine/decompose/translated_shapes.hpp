// Which parts are one shape moved by a translation: the identity the makespan search's twins rest
// on (SplitSource::twin_key). Found from the meshes themselves, so that copies a generator wrote
// into files of their own (the bricks of a wall, the units of a tower) match as well as the copies a
// tiling draws from one file.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "blockplan/assembly.hpp"

namespace blockplan::detail {

struct TranslatedShapes {
  /// Per part its shape's number: parts with the same number have meshes with the same triangles,
  /// each vertex at the same offset from the mesh's first vertex to a millionth of a model unit
  /// (world frame, so a copy turned differently is another shape); −1 for an empty mesh.
  std::vector<int> shape;
  std::vector<Eigen::Vector3d> anchor;  ///< per part: its mesh's first vertex, world frame
};

TranslatedShapes translated_shapes(const Assembly& assembly);

}  // namespace blockplan::detail
