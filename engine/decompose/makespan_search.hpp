// The makespan objective (PlanObjective::makespan, decompose.hpp): which layer each node is split
// into, chosen by how soon the line of MakespanOptions::robots robots finishes the subtree it leads
// to (schedule.hpp). The planner supplies the ways to split a node (SplitSource); the search solves
// nodes depth first, remembering each node's choice by its parts and pose, so a subassembly reached
// by two routes is solved once.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "blockplan/decompose.hpp"
#include "blockplan/schedule.hpp"
#include "layer_options.hpp"

namespace blockplan::detail {

/// What the search asks of the planner.
class SplitSource {
 public:
  virtual ~SplitSource() = default;
  /// The node of `parts` (sorted) in pose `gravity`, its base chosen as the planner does; id −1.
  virtual NodeState node(std::vector<std::size_t> parts, const Eigen::Vector3d& gravity) const = 0;
  /// The distinct non-empty layers the stage's generators give (layer_options.hpp).
  virtual std::vector<LayerOption> options(const NodeState& node, OptionStage stage) = 0;
  /// Throws Error(infeasible) as the default planner does: no option takes `node` apart.
  [[noreturn]] virtual void no_layer(const NodeState& node) = 0;
  /// MakespanOptions::exhaustive: `moving` leaving the rest of `node`, as a one-removal layer, or
  /// nothing when it cannot.
  virtual std::optional<Layer> split(const NodeState& node, const std::vector<std::size_t>& moving) = 0;
  /// The nodes a layer gives: each removed set in the pose it is put down in, then the remainder.
  virtual std::vector<NodeState> children(const NodeState& node, const Layer& layer) const = 0;
  /// children(), except that a removed single part keeps the pose it left in: the makespan search
  /// never takes a leaf apart nor reads its pose, and finding the pose a part is put down in is a
  /// hull (on pump-threaded, most of the search's hulls were of single parts).
  virtual std::vector<NodeState> searched_children(const NodeState& node, const Layer& layer) const = 0;
  /// How many connected pieces `parts` form in the liaison graph.
  virtual std::size_t pieces(const std::vector<std::size_t>& parts) const = 0;
  /// The same words for nodes that are copies of one another moved by a translation (each part, in
  /// index order, of the same shape at the same offset from the first part, shapes as
  /// detail::same_shape_as finds them; the node in the same pose), so that part k of one stands
  /// where part k of the other does; empty where a part has no mesh. Copies side by side (generate tiled), the
  /// bricks of a wall and a product's repeated units are solved once.
  virtual std::vector<std::int64_t> twin_key(const NodeState& node) const = 0;
  bool connected(const std::vector<std::size_t>& parts) const { return pieces(parts) == 1; }
};

/// A node's identity to the searches: its parts and pose (the base follows from the parts).
using NodeKey = std::pair<std::vector<std::size_t>, std::array<double, 3>>;
NodeKey key_of(const NodeState& node);

/// Expansions past which each node expands one layer (and only its first stage's), whatever the
/// assembly's size, so that no product makes the search exponential: 300 keep a product of up to 37
/// parts at the 8 per part it needs (pump-threaded, 27 parts: 15 steps on 2 robots at 200
/// expansions, 14 at 213); on large assemblies the first expansions find the splits the large nodes
/// keep, and more bought no step on any frame, grid, wall, tower or tiling measured, up to 10,000
/// parts.
constexpr std::size_t kExpansionBudget = 300;
/// Nodes of up to this many parts, still short of their bound after the generators' options, try
/// two-way splits (every connected subset, the base's too, leaving in any stable pose: what the
/// exhaustive search tries), the most promising first, at most kSplitsValidated of them validated.
constexpr std::size_t kSplitsUpTo = 8;
constexpr int kSplitsValidated = 16;
/// Nodes of up to kWideUpTo parts expand at least kSmallNodeWidth layers per stage: their checks
/// are cheap, and a narrower search misses the optimum on small fixtures (six cubes on a plate).
constexpr std::size_t kWideUpTo = 16;
constexpr int kSmallNodeWidth = 4;

struct SearchCounts {
  std::size_t nodes = 0;     ///< nodes solved
  std::size_t expanded = 0;  ///< options whose subtrees were solved and scored
  std::size_t pruned = 0;    ///< options whose lower bound could not beat the best found
  std::size_t adopted = 0;   ///< nodes given a twin's subtree, its parts renamed
};

class MakespanSearch {
 public:
  /// `parts`: the assembly's part count (the root is the node of all of them).
  MakespanSearch(SplitSource& source, const MakespanOptions& options, std::size_t parts,
                 std::function<void(const std::string&)> explain,
                 std::function<std::string(const std::vector<std::size_t>&)> names);

  /// The layer chosen for `node` (solving it and everything below it first). A node of one part
  /// has none.
  const Layer& layer(const NodeState& node);
  /// Forgets the layer chosen for `node` (what is below it stays solved): the next layer() solves
  /// it again, with what the source has learnt since (a proposal that did not hold).
  void forget(const NodeState& node);
  /// Whether the layer of `node` was a twin's, renamed (its checks were the twin's parts', so the
  /// planner checks it again on its own).
  bool adopted(const NodeState& node) const { return adopted_.count(key_of(node)) > 0; }
  const SearchCounts& counts() const { return counts_; }

 private:
  using Key = NodeKey;
  struct Solved {
    Layer layer;
    std::vector<Key> children;
    int makespan = 0, critical = 0;  ///< of the subtree on the line's robots
  };
  const Solved& solve(const NodeState& node);
  /// The subtree solved for `twin` with its parts renamed to those of `target` (part k for part k),
  /// every node below it too.
  const Solved& adopt(const Key& target, const Key& twin);
  class NodeSearch;  ///< one node's search: its options, expanded and kept (makespan_search.cpp)
  /// No subtree of a node of `parts` has a shorter critical path: ⌈log2 parts⌉, and pieces − 1.
  int critical_path_bound(const std::vector<std::size_t>& parts) const;
  /// A node whose children are solved, scored on the line: makespan, critical path.
  std::pair<int, int> score(const std::vector<Key>& children) const;
  void say(const std::string& line) const {
    if (explain_) explain_(line);
  }

  SplitSource& source_;
  MakespanOptions options_;
  std::function<void(const std::string&)> explain_;
  std::function<std::string(const std::vector<std::size_t>&)> names_;
  std::map<Key, Solved> solved_;
  std::map<std::vector<std::int64_t>, Key> twins_;  ///< by twin key: the first node solved with it
  std::set<Key> adopted_;                           ///< solved_ entries adopted from a twin
  std::set<Key> untwinned_;                         ///< forgotten: solved on their own since
  SearchCounts counts_;
  std::size_t parts_;  ///< the root's
  Layer leaf_;
};

}  // namespace blockplan::detail
