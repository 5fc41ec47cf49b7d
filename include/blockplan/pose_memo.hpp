// resting_poses' answers remembered per set of parts, for one planning run.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include "blockplan/stability.hpp"

namespace blockplan {

namespace detail {
class CopyIndex;  // engine/contact/copy_index.hpp
}

/// The planner asks for the resting poses of the same sets many times (a set that cannot leave in
/// its pose, from every layer that tries it; the makespan search, from sibling layers), and each
/// asks for the hull of every vertex of every part in the set: on the rc-car's makespan plan 2,253
/// hulls of 44 million points, of 461 different sets. A run keeps here each set's poses, and each
/// part's own hull corners, from which a set's hull is built: the corners of the hull of a union
/// are corners of its members' hulls, and every point on the union's hull lies on its own part's
/// hull, so the hull and its faces are those of every vertex. Owned by the run that asks (the
/// planner, `verify`) and handed to its stages through RemovalOptions::poses and LayerContext;
/// safe to share between threads; bounded.
///
/// A set that is a moved copy of a set numbered before it (the same shapes at the same offsets from
/// one another: a tiling's copies, bricks of a wall) gets that set's poses, moved: the gravity and
/// margins the same, the centre of mass and support polygon shifted. The set asked of is chosen
/// from the set alone (detail::CopyIndex::first_copy), so the answer does not depend on which was
/// asked first.
///
/// A set's poses can also be asked for ahead (prefetch): they are then found on a thread of the
/// memo's own while the planner works on, which is otherwise serial. The answer is a function of
/// the set alone, found the same way on either thread, so plans do not depend on which found it.
class PoseMemo {
 public:
  explicit PoseMemo(const Assembly& assembly);
  /// The same, given each part's shape (detail::same_shape_as of the assembly), which the caller
  /// has already found.
  PoseMemo(const Assembly& assembly, std::vector<std::size_t> same_shape);
  ~PoseMemo();  ///< stops the prefetching thread, if one was started
  PoseMemo(const PoseMemo&) = delete;
  PoseMemo& operator=(const PoseMemo&) = delete;

  /// resting_poses(assembly, parts, tolerance), or the answer given before for the same set of parts
  /// (in any order) and tolerance. Waits for a prefetch of the same set under way.
  std::vector<RestingPose> poses(const std::vector<std::size_t>& parts, double tolerance);
  /// Starts finding poses(parts, tolerance) on the memo's thread, for a question expected soon;
  /// nothing if it is known or on its way. Of the sets waiting, the oldest are dropped past a few
  /// (the planner has moved on from them).
  void prefetch(const std::vector<std::size_t>& parts, double tolerance);

  /// Of poses(parts, tolerance), the one whose gravity is the axis `gravity`, found without the
  /// hull where that is certain to give the same pose (a set resting on a flat face of its own);
  /// nothing when it is not certain or there is no such pose. A wall of bricks that can only leave
  /// through the floor is turned onto its top this way, never hulled.
  std::optional<RestingPose> pose_on_axis(const std::vector<std::size_t>& parts, const Eigen::Vector3d& gravity,
                                          double tolerance);

  std::size_t asked() const;     ///< questions so far
  std::size_t answered() const;  ///< of them, answered from memory (or from a prefetch)

 private:
  using Key = std::pair<std::vector<std::size_t>, double>;  ///< the parts sorted, the tolerance
  static Key key_of(const std::vector<std::size_t>& parts, double tolerance);
  /// The set whose poses answer the key's (its first copy's, or its own), and the shift from the
  /// key's parts to that set's.
  std::pair<Key, Eigen::Vector3d> asked_of(const Key& key) const;
  /// The poses of the key's own set, from memory or found (what poses() moves).
  std::vector<RestingPose> own_poses(Key key);
  /// Part p's hull corners, found on first use.
  const std::vector<Eigen::Vector3d>& corners(std::size_t p);
  /// The corners of every part of `parts`, in that order.
  std::vector<Eigen::Vector3d> corners(const std::vector<std::size_t>& parts);
  /// The poses of the set, found (no lock held).
  std::vector<RestingPose> find(const Key& key);
  /// The answer kept (the lock held).
  void keep(Key key, const std::vector<RestingPose>& poses);
  void prefetching();  ///< the memo's thread

  static constexpr std::size_t kMaxAnswers = 100000;  ///< past it, the memory starts again
  static constexpr std::size_t kMaxWaiting = 4;       ///< prefetches waiting, at most
  const Assembly& assembly_;
  std::unique_ptr<const detail::CopyIndex> copies_;
  mutable std::mutex mutex_;
  std::map<Key, std::vector<RestingPose>> answers_;
  std::vector<std::vector<Eigen::Vector3d>> corners_;  ///< by part; empty: not found yet
  std::size_t asked_ = 0, answered_ = 0;
  std::deque<Key> waiting_;          ///< prefetches not started, oldest first
  std::optional<Key> finding_;       ///< the prefetch under way
  std::condition_variable changed_;  ///< a prefetch waits, or one was found, or the memo stops
  std::thread thread_;
  bool stopping_ = false;
};

/// resting_poses through `memo` when there is one.
std::vector<RestingPose> resting_poses(const Assembly& assembly, const std::vector<std::size_t>& parts,
                                       double tolerance, PoseMemo* memo);

}  // namespace blockplan
