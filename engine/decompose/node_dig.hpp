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
  /// `dig`: rows over (at least) `parts`; `n`: the assembly's part count.
  NodeDig(std::shared_ptr<const Dig> dig, const std::vector<std::size_t>& parts, std::size_t n)
      : dig_(std::move(dig)), present_(n, 0) {
    for (std::size_t p : parts) present_[p] = 1;
  }
  /// τ_S = Σ_{i∈S} Σ_{j in the node, j∉S} w_ij
  double tau(const std::vector<std::size_t>& set) const { return dig_->tau(set, present_); }
  double tau(std::size_t i) const { return tau(std::vector<std::size_t>{i}); }
  /// How much part j blocks part i: w_ij.
  double w(std::size_t i, std::size_t j) const { return dig_->w(i, j); }

 private:
  std::shared_ptr<const Dig> dig_;
  std::vector<char> present_;
};

}  // namespace blockplan::detail
