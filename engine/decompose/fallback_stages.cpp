#include "fallback_stages.hpp"

namespace blockplan::detail {

const std::vector<std::size_t>& FallbackStages::Shared::singles_of(const LayerContext& ctx, const NodeState& node) {
  if (!singles) singles = singles_order(ctx, node);
  return *singles;
}

const std::vector<BlockingGroup>& FallbackStages::Shared::groups_of(const LayerContext& ctx, const NodeState& node) {
  if (!groups) groups = node_blocking_groups(ctx, node);
  return *groups;
}

FallbackStages::FallbackStages(const PlanOptions& options) {
  if (options.paper_strict) {
    // the paper's fallback: one single part, the freest that leaves in some stable pose
    stages_.push_back([](LayerContext& ctx, const NodeState& node, Shared& shared, Layer layer) {
      return first_single_layer(ctx, node, shared.singles_of(ctx, node), std::move(layer));
    });
  } else {
    // single parts, then blocking-graph groups, then both in the turned poses
    stages_.push_back([](LayerContext& ctx, const NodeState& node, Shared& shared, Layer layer) {
      return singles_layer(ctx, node, shared.singles_of(ctx, node), std::move(layer));
    });
    // (parts locked alone may leave together)
    stages_.push_back([](LayerContext& ctx, const NodeState& node, Shared& shared, Layer layer) {
      return group_layer(ctx, node, shared.groups_of(ctx, node), std::move(layer), node.gravity, std::nullopt);
    });
    stages_.push_back([](LayerContext& ctx, const NodeState& node, Shared& shared, Layer layer) {
      const std::vector<std::size_t>& singles = shared.singles_of(ctx, node);
      return turned_layer(ctx, node, singles, shared.groups_of(ctx, node), std::move(layer));
    });
  }
  // the last resort, by the given rule: one part left behind is held while the rest leaves
  // (whoever joins the rest onto it holds it anyway)
  if (options.removal.check_stability && options.removal.stability == StabilityRule::given)
    stages_.push_back([](LayerContext& ctx, const NodeState& node, Shared&, Layer layer) {
      return held_part_layer(ctx, node, std::move(layer));
    });
}

Layer FallbackStages::run(LayerContext& ctx, const NodeState& node, Layer layer) const {
  Shared shared;
  for (const Stage& stage : stages_) {
    if (!layer.empty()) break;
    layer = stage(ctx, node, shared, std::move(layer));
  }
  return layer;
}

}  // namespace blockplan::detail
