// resting_poses' answers remembered per set of parts, for one planning run.
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include "blockplan/stability.hpp"

namespace blockplan {

/// The planner asks for the resting poses of the same sets many times (a set that cannot leave in
/// its pose, from every layer that tries it; the makespan search, from sibling layers), and each
/// asks for the hull of every vertex of every part in the set: on the rc-car's makespan plan 2,253
/// hulls of 44 million points, of 461 different sets. A run keeps here each set's poses, and each
/// part's own hull corners, from which a set's hull is built: the corners of the hull of a union
/// are corners of its members' hulls, and every point on the union's hull lies on its own part's
/// hull, so the hull and its faces are those of every vertex. Owned by the run that asks (the
/// planner, `verify`) and handed to its stages through RemovalOptions::poses and LayerContext;
/// safe to share between threads; bounded.
class PoseMemo {
 public:
  explicit PoseMemo(const Assembly& assembly) : assembly_(assembly), corners_(assembly.parts.size()) {}
  /// resting_poses(assembly, parts, tolerance), or the answer given before for the same parts (as
  /// given) and tolerance.
  std::vector<RestingPose> poses(const std::vector<std::size_t>& parts, double tolerance);

  std::size_t asked() const;     ///< questions so far
  std::size_t answered() const;  ///< of them, answered from memory

 private:
  /// Part p's hull corners, found on first use.
  const std::vector<Eigen::Vector3d>& corners(std::size_t p);

  static constexpr std::size_t kMaxAnswers = 100000;  ///< past it, the memory starts again
  using Key = std::pair<std::vector<std::size_t>, double>;
  const Assembly& assembly_;
  mutable std::mutex mutex_;
  std::map<Key, std::vector<RestingPose>> answers_;
  std::vector<std::vector<Eigen::Vector3d>> corners_;  ///< by part; empty: not found yet
  std::size_t asked_ = 0, answered_ = 0;
};

/// resting_poses through `memo` when there is one.
std::vector<RestingPose> resting_poses(const Assembly& assembly, const std::vector<std::size_t>& parts,
                                       double tolerance, PoseMemo* memo);

}  // namespace blockplan
