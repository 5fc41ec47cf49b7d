// How deep a point lies in its own part: the sampled sweep (sampled_sweep.cpp) moves each sample ε
// inside its part and counts a collision where that point enters another part, which holds the
// engines to something only if the point is ε deep — at least ε from every face of its part. In a
// wall or a thread tooth thinner than 2ε the moved point lies within ε of the far face, or past it
// (a random assembly's shell with 6 µm walls and ε = 7.5 µm put its samples in the cavity, where its
// content sat; the threaded pump's bolt teeth put theirs in the mating part's groove).
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

class WallDepth {
 public:
  /// `mesh`: one part's triangles; `depth`: how far from every triangle a point must be, model
  /// units (> 0).
  WallDepth(const TriMesh& mesh, double depth);
  /// Whether q lies at least `depth` (less a relative 1e-6, for the face a sample was moved from)
  /// from every triangle of the mesh.
  bool deep(const Eigen::Vector3d& q) const;

 private:
  std::size_t cell_of(int i, int j, int k) const;
  const TriMesh& mesh_;
  double depth_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1;
  int n_[3] = {1, 1, 1};
  struct Box {
    Eigen::Vector3d lo, hi;
  };
  std::vector<Box> boxes_;          ///< per triangle
  std::vector<std::size_t> first_;  ///< per cell, into triangles_ (compressed rows)
  std::vector<int> triangles_;
};

}  // namespace blockplan::detail
