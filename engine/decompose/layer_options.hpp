// The ways to split a node that the makespan objective chooses between (makespan_search.hpp): the
// candidate layers of every method, and sets that split the node more evenly. Each is validated
// like any layer (layer.hpp); which one the plan takes is the search's business.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "growth.hpp"
#include "layer.hpp"
#include "node_dig.hpp"

namespace blockplan::detail {

/// One way to split a node, and which generator proposed it (for --explain).
struct LayerOption {
  std::string source;
  Layer layer;
};

/// What the generators read besides the layer context.
struct OptionInputs {
  const NodeDig* dig = nullptr;     ///< the node's DIG (τ, growth)
  std::vector<std::size_t> nuclei;  ///< find_nuclei of the node
  Layer paper;                      ///< OptionStage::methods: the default planner's layer (possibly empty)
  LockMemo* locks = nullptr;        ///< the run's lock tests, for growth (null: each computed)
};

/// The sets a layer takes out, each sorted, in order: two layers with the same are the same split.
std::vector<std::vector<std::size_t>> taken_sets(const Layer& layer);

/// Closing a set under what blocks it: at most this many rounds of additions.
constexpr int kClosureSteps = 6;

/// The generators in four stages, so that a node split evenly at once costs no more (the search
/// asks for a later one only when the best so far can still be beaten).
enum class OptionStage {
  /// halves: a two-means split of the non-base parts by centroid (a piece nine tenths in one
  ///         cluster wholly in it): each cluster's largest piece, alone, with the parts it runs
  ///         into added until it leaves (kClosureSteps);
  /// pieces: the connected pieces of the node without its base, largest first.
  even,
  /// slice: the non-base parts cut in two by a plane across x, y or z between centroids, as near
  ///        the middle as they allow; each side's largest piece, closed as the halves are. A
  ///        frame's cells and a bracket's bolts interlock across any cut but such a plane, which
  ///        two-means rarely finds (the search asks for slices where the even stage gave nothing).
  slices,
  /// hub: the base with each two-means half of the other parts (as the halves' clusters), leaving
  ///      the other half, where the non-base parts fall into three pieces or more: a lid's screws
  ///      touch the lid alone, and each half's largest piece is one screw (the search asks for hubs
  ///      in nodes larger than its two-way splits reach, which try every set with the base).
  hubs,
  /// paper: the default planner's layer (OptionInputs::paper); lookahead: blocking-reduction growth
  /// with the other --lookahead setting; morato, belhadj: the baselines' sets, in their order.
  methods,
};

/// The stage's options, distinct by the sets they take out, each followed by `merged` (the union of
/// an option's sets, when connected, alone) and `largest` (its largest set alone). `ctx` should be
/// silent: the options' validations are not the plan's.
std::vector<LayerOption> layer_options(LayerContext& ctx, const NodeState& node, const OptionInputs& in,
                                       OptionStage stage);

}  // namespace blockplan::detail
