// Subassembly identification by blocking reduction (paper §III-D, Alg. 2): each nucleus grows
// through a queue of its neighbours, those blocking the nucleus most first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/contact.hpp"
#include "blockplan/word_hash.hpp"
#include "node_dig.hpp"

namespace blockplan::detail {

/// The growth loop's lock test, remembered: a set's constraint normals come in contact order, and
/// congruent parts in like places (the bricks of a wall, the units of a tiling) give the same normals
/// over and over, across a node's nuclei and across the makespan search's nodes.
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

struct GrowthRequest {
  const Assembly* assembly = nullptr;
  const LiaisonGraph* graph = nullptr;
  std::vector<std::size_t> parts;   ///< the node W
  std::size_t base = 0;             ///< never joins a set
  std::vector<std::size_t> nuclei;  ///< in the order they grow
  const NodeDig* dig = nullptr;
  /// PlanOptions::lookahead: a rejected neighbour may join with one of its own neighbours.
  bool lookahead = false;
  std::function<void(const std::string&)> explain;  ///< each decision as a line; null: silent
  LockMemo* locks = nullptr;                        ///< the run's lock tests (null: each computed)
};

/// One set per nucleus not taken by an earlier one, sorted, in nucleus order. A neighbour joins
/// when it frees a locked set, never when it would lock a free one, else when τ_S does not rise.
/// The queue is keyed by how much each candidate blocks the nucleus part, w_nj, once; a part
/// evaluated for one nucleus is not evaluated for a later one (docs/PAPER.md, §III-D).
std::vector<std::vector<std::size_t>> grow_sets(const GrowthRequest& request);

}  // namespace blockplan::detail
