// The growth loop's lock test, remembered (growth.hpp): a set's constraint normals come in contact
// order, and congruent parts in like places (the bricks of a wall, the units of a tiling) give the
// same normals over and over, across a node's nuclei and across the makespan search's nodes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "blockplan/word_hash.hpp"

namespace blockplan::detail {

class LockMemo {
 public:
  /// freedom_type(normals) == FreedomType::locked, or the answer given before for the same
  /// normals in the same order, bit for bit (the classification may depend on the order within
  /// its tolerance, so only the very same question shares an answer).
  bool locked(const std::vector<Eigen::Vector3d>& normals);

  std::size_t asked() const;     ///< questions so far
  std::size_t answered() const;  ///< of them, answered from memory

 private:
  /// At most this many answers; past it, the memory starts again.
  static constexpr std::size_t kMaxAnswers = 100000;
  mutable std::mutex mutex_;
  std::unordered_map<std::vector<std::uint64_t>, bool, WordsHash> answers_;  ///< by the normals' bits
  std::size_t asked_ = 0, answered_ = 0;
};

/// The lock test through `memo`, or computed afresh without one.
bool locked_normals(const std::vector<Eigen::Vector3d>& normals, LockMemo* memo);

}  // namespace blockplan::detail
