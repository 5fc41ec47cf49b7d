// local_freedom's answers remembered per set of normals, for one planning run.
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include "blockplan/freedom.hpp"

namespace blockplan {

/// Identical parts in identical surroundings (fasteners, generated modules) ask local_freedom the
/// same question many times, from the DIG and from every removal check; the answer depends only on
/// the set of normals and the tolerance, so a run keeps it here. Owned by the run that asks (the
/// planner, `verify`) and handed to its stages through DigOptions::freedoms and
/// RemovalOptions::freedoms; safe to share between threads; bounded.
class FreedomMemo {
 public:
  /// local_freedom(normals, options), or the answer given before for the same normals (in any
  /// order, repeats and lengths aside) and tolerance.
  Freedom freedom(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options = {});

  std::size_t asked() const;     ///< questions so far
  std::size_t answered() const;  ///< of them, answered from memory

 private:
  /// At most this many answers; past it, the memory starts again (an endless stream of new sets).
  static constexpr std::size_t kMaxAnswers = 100000;
  using Key = std::pair<std::vector<double>, double>;  ///< sorted unit normals' coordinates, tolerance
  mutable std::mutex mutex_;
  std::map<Key, Freedom> answers_;
  std::size_t asked_ = 0, answered_ = 0;
};

/// local_freedom through `memo` when there is one.
Freedom local_freedom(const std::vector<Eigen::Vector3d>& normals, FreedomMemo* memo,
                      const FreedomOptions& options = {});

}  // namespace blockplan
