// A node's precedence layer (paper §III-E, §III-F): the sets that leave the node, in order, each
// validated against what the earlier ones left. The stages below each take the layer as it stands
// and give it back with what they added; the planner (decompose.cpp) runs them in turn until one
// adds something:
//   1. the candidate sets of the method: for blocking reduction those with τ_S ≤ f_accept, the
//      freest (lowest τ_S) first; the baselines' in their order;
//   2. single parts, least blocked first (those that could leave the whole node join one another);
//   3. the closed sets of the directional blocking graphs, smallest first;
//   4. each stable resting pose of the node, the smallest turn first: single parts, then 3.;
//   5. by the given rule: one part left behind, held, while the rest of the node leaves it.
// PlanOptions::paper_strict runs 1, each set in some stable pose, and instead of 2 the paper's
// fallback: one single part, the freest that leaves; nothing after.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "blockplan/blocking_groups.hpp"
#include "blockplan/decompose.hpp"
#include "removal_cache.hpp"

namespace blockplan::detail {

/// The node being split.
struct NodeState {
  int id = -1;
  std::vector<std::size_t> parts;  ///< W, sorted
  std::size_t base = 0;
  Eigen::Vector3d gravity{0, 0, -1};  ///< the pose it is split in
};

/// One set accepted into the layer.
struct LayerRemoval {
  std::vector<std::size_t> moving;
  std::size_t reference_size = 0;  ///< parts it left behind
  int held_part = -1;              ///< Removal::held: the one part left, held meanwhile
  double tau = 0;                  ///< τ_S within the node
  Removal removal;
  Eigen::Vector3d gravity_before{0, 0, -1};  ///< the pose before (differs from removal.gravity when turned)
  bool turned = false;                       ///< the node was turned onto another resting pose first
  Eigen::Vector3d pose{0, 0, -1};            ///< the pose it was checked in (RemovalQuery::gravity)
  bool hold_lone_part = false;               ///< RemovalQuery::hold_lone_part of its check
};

struct Layer {
  std::vector<LayerRemoval> removals;  ///< in the order they are carried out
  std::vector<std::size_t> rest;       ///< the node less the sets out, sorted
  Eigen::Vector3d gravity{0, 0, -1};   ///< the pose now
  bool empty() const { return removals.empty(); }
};

/// What every stage reads. The cache remembers verdicts across nodes.
struct LayerContext {
  const Assembly& assembly;
  const LiaisonGraph& graph;
  const GeometryEngine& engine;
  const PlanOptions& options;
  double tolerance;  ///< removal_tolerance
  RemovalCache& cache;
  std::function<double(const std::vector<std::size_t>&)> tau;  ///< τ_S within the node; 0 without a DIG
  std::function<void(const std::string&)> explain;             ///< null: silent
  PoseMemo* poses = nullptr;                                   ///< the run's resting poses; null: found each time
};

/// The layer before anything leaves: the whole node, in its pose.
Layer empty_layer(const NodeState& node);

/// `proposed` (a layer of `node` found with other checks: GeometryEngine::proposing) checked again
/// through ctx.cache, each removal as it was asked, against what the ones before it left: the
/// layer with the answers of ctx.cache (a direction may differ), or nothing when one of its sets
/// does not leave so.
std::optional<Layer> confirmed_layer(LayerContext& ctx, const NodeState& node, const Layer& proposed);

/// Stage 1: `sets`, each validated against what is left; for blocking reduction in rising τ_S (equal
/// τ in the order given), sets with τ_S above f_accept skipped unvalidated; for the baselines in
/// the order given.
Layer candidate_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::vector<std::size_t>>& sets,
                      Layer layer);

/// `sets`, each validated against what is left, in the order given, none skipped for its τ (the
/// baselines' stage 1, and the makespan objective's other candidates).
Layer ordered_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::vector<std::size_t>>& sets,
                    Layer layer);

/// `S` alone leaving the whole node: in the node's pose, else in each other stable resting pose (the
/// smallest turn first), else, for a two-part node by the given rule, with the other part held
/// (MakespanOptions::exhaustive's splits: every way a set may leave; held_part_layer holds a part in
/// nodes of any size, but only where nothing else splits them, which a search over splits would
/// have to establish first).
Layer lone_set_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& S);

/// The parts stage 2 and 4 try, in order: all but the base by τ (stable), then the base.
std::vector<std::size_t> singles_order(const LayerContext& ctx, const NodeState& node);

/// Stage 2: the first single part that leaves, then every further one that could leave the whole
/// node (so that the layer's removals do not depend on each other's order), in the node's pose.
Layer singles_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& singles, Layer layer);

/// Stage 2 of PlanOptions::paper_strict (the paper's fallback to single-part removal): the first of
/// `singles` but the base that leaves, alone in the layer.
Layer first_single_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& singles,
                         Layer layer);

/// The directional blocking graphs' sets of the node (stage 3), at any node size: one sweep per
/// part and direction (each recording every part it meets), computed once per node and shared by
/// its stages (the node's pose and its turned poses).
std::vector<BlockingGroup> node_blocking_groups(const LayerContext& ctx, const NodeState& node);
constexpr std::size_t kBlockingGroupsTried = 24;  ///< the smallest this many are validated

/// Stage 3: the first of `groups` that leaves in `pose`; `turned_from`: the pose before a turn.
Layer group_layer(LayerContext& ctx, const NodeState& node, const std::vector<BlockingGroup>& groups, Layer layer,
                  const Eigen::Vector3d& pose, std::optional<Eigen::Vector3d> turned_from);

/// Stage 4: in each other resting pose of the node, the smallest turn first, the first single part
/// that leaves, else the first group.
Layer turned_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& singles,
                   const std::vector<BlockingGroup>& groups, Layer layer);

/// Stage 5 (StabilityRule::given): all parts but one leave while that one is held (the base first,
/// then the others, the freest rest first; in nodes of more than kHeldPartsUpTo parts the base
/// alone), in the node's pose, then in each other resting pose.
Layer held_part_layer(LayerContext& ctx, const NodeState& node, Layer layer);
constexpr std::size_t kHeldPartsUpTo = 40;  ///< beyond, each try sweeps nearly the whole node

}  // namespace blockplan::detail
