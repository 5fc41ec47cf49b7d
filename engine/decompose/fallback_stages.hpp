// The stages of a node's layer after the method's candidates (layer.hpp's 2.–5.), as one ordered
// list: the planner runs them in turn on the candidates' layer until one adds a set. What several
// of them read (the node's parts in the order singles are tried, its blocking-graph groups) is
// found once, when a stage first needs it.
#pragma once

#include <optional>
#include <vector>

#include "layer.hpp"

namespace blockplan::detail {

class FallbackStages {
 public:
  /// The stages `options` ask for: singles, blocking-graph groups, turned poses; under
  /// PlanOptions::paper_strict the first single part instead; then, by StabilityRule::given (with
  /// stability checked), a part left held.
  explicit FallbackStages(const PlanOptions& options);

  /// Runs the stages on `layer` while it is empty; returns it as the first stage that added a set
  /// left it (or empty).
  Layer run(LayerContext& ctx, const NodeState& node, Layer layer) const;

 private:
  /// What the stages of one node share, found on first use.
  struct Shared {
    std::optional<std::vector<std::size_t>> singles;
    std::optional<std::vector<BlockingGroup>> groups;
    const std::vector<std::size_t>& singles_of(const LayerContext& ctx, const NodeState& node);
    const std::vector<BlockingGroup>& groups_of(const LayerContext& ctx, const NodeState& node);
  };
  using Stage = Layer (*)(LayerContext&, const NodeState&, Shared&, Layer);
  std::vector<Stage> stages_;
};

}  // namespace blockplan::detail
