// The DIG as one node of the tree sees it. A part's row depends only on its cone (from contacts
// with the node's base) and on the whole scene, so a remainder that keeps its parent's base reads
// the parent's rows and only ignores the columns of parts gone since.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "blockplan/blocking.hpp"

namespace blockplan::detail {

class NodeDig {
 public:
  using Row = std::vector<DigEntry>;
  /// `dig`: rows over (at least) `parts`; `n`: the assembly's part count.
  NodeDig(std::shared_ptr<const Dig> dig, const std::vector<std::size_t>& parts, std::size_t n)
      : rows_(n, nullptr), present_(n, 0), owner_(std::move(dig)) {
    for (std::size_t p = 0; p < owner_->rows.size(); ++p) rows_[p] = &owner_->rows[p];
    for (std::size_t p : parts) present_[p] = 1;
  }
  /// The rows of `parts` kept elsewhere, `rows[p]` part p's (each outliving this DIG): the
  /// searches' DIGs share the rows they keep by part and base instead of copying them per node.
  NodeDig(std::vector<const Row*> rows, const std::vector<std::size_t>& parts)
      : rows_(std::move(rows)), present_(rows_.size(), 0) {
    for (std::size_t p : parts) present_[p] = 1;
  }
  /// τ_S = Σ_{i∈S} Σ_{j in the node, j∉S} w_ij
  double tau(const std::vector<std::size_t>& set) const {
    return tau_sum([this](std::size_t i) -> const Row& { return row(i); }, set,
                   [this](std::size_t j) { return present_[j] != 0; });
  }
  double tau(std::size_t i) const { return tau(std::vector<std::size_t>{i}); }
  /// How much part j blocks part i: w_ij.
  double w(std::size_t i, std::size_t j) const { return w_in_row(row(i), j); }

 private:
  const Row& row(std::size_t i) const {
    static const Row kNone;
    return rows_[i] ? *rows_[i] : kNone;
  }
  std::vector<const Row*> rows_;  ///< by part: its row, null where none is kept
  std::vector<char> present_;
  std::shared_ptr<const Dig> owner_;  ///< the rows' owner, when they are one DIG's (kept alive)
};

}  // namespace blockplan::detail
