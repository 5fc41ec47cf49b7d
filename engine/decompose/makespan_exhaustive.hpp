// MakespanOptions::exhaustive: the true optimum of the makespan objective over trees of two-way
// splits (each node: any connected set, the base's too, that leaves the rest in some stable pose:
// lone_set_layer), for assemblies small enough to try every such set (kExhaustiveUpTo parts). A
// layer of several sets is a chain of such splits that finishes no later, so nothing is lost.
//
// A binary tree's joins are unit jobs of an in-tree, and the line takes the deepest first: Hu's
// highest-level-first rule, optimal for in-trees, whose makespan depends only on how many joins lie
// at each depth (the profile) and rises with every suffix sum of it. So each node keeps the
// profiles of its subtrees that no other beats at every depth (a Pareto front), built from its
// splits' fronts; the root's front holds an optimal tree, picked by simulating each.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "makespan_search.hpp"

namespace blockplan::detail {

class ExhaustiveSearch {
 public:
  ExhaustiveSearch(SplitSource& source, int robots, std::function<void(const std::string&)> explain,
                   std::function<std::string(const std::vector<std::size_t>&)> names);

  /// The layer of `node` in the optimal tree. The first call is the root (it runs the search; Error
  /// limit above kExhaustiveUpTo parts, StuckError when no tree of two-way splits exists); later
  /// calls ask for nodes of that tree.
  const Layer& layer(const NodeState& node);

 private:
  struct Entry {
    std::vector<int> profile;   ///< joins at each depth below the node, the node's own first
    int split = -1;             ///< into Node::splits; −1 for a leaf
    int moved = -1, rest = -1;  ///< entries of the split's two children
  };
  struct Split {
    Layer layer;
    NodeKey moved, rest;
  };
  struct Node {
    std::vector<Split> splits;
    std::vector<Entry> front;
  };
  const Node& solve(const NodeState& node);
  JobTree jobs(const NodeKey& key, int entry) const;
  void choose(const NodeKey& key, int entry);
  /// No tree exists: the stuck cores of the smallest subassembly without one (SplitSource::no_layer).
  void no_tree();

  SplitSource& source_;
  int robots_;
  std::function<void(const std::string&)> explain_;
  std::function<std::string(const std::vector<std::size_t>&)> names_;
  std::map<NodeKey, Node> nodes_;
  std::map<NodeKey, Layer> chosen_;
  std::size_t splits_ = 0;
  bool searched_ = false;
  Layer leaf_;
};

}  // namespace blockplan::detail
