// Subassembly identification by blocking reduction (paper §III-D, Alg. 2): each nucleus grows
// through a queue of its neighbours, those blocking the nucleus most first.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/contact.hpp"
#include "lock_memo.hpp"
#include "node_dig.hpp"

namespace blockplan::detail {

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
