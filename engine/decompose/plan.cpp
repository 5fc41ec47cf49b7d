#include "blockplan/plan.hpp"

#include "blockplan/error.hpp"
#include "blockplan/part_set.hpp"

namespace blockplan {

std::vector<std::size_t> step_reference(const Plan& plan, std::size_t k) {
  BP_CHECK(k < plan.steps.size(), usage, "step " << k << " out of range");
  const RemovalStep& step = plan.steps[k];
  std::vector<std::size_t> gone = step.moving;
  for (std::size_t e = 0; e < k; ++e)
    if (plan.steps[e].parent == step.parent)
      gone.insert(gone.end(), plan.steps[e].moving.begin(), plan.steps[e].moving.end());
  return without(plan.nodes[static_cast<std::size_t>(step.parent)].parts, gone);
}

std::vector<JoinTarget> join_targets(const Plan& plan) {
  // a node's base is its remainder child's; children come after their parents
  std::vector<int> base(plan.nodes.size());
  for (std::size_t id = plan.nodes.size(); id-- > 0;) {
    base[id] = static_cast<int>(id);
    for (int c : plan.nodes[id].children)
      if (plan.nodes[static_cast<std::size_t>(c)].remainder) base[id] = base[static_cast<std::size_t>(c)];
  }
  std::vector<std::size_t> taken(plan.nodes.size(), 0);  // parts the steps so far took out of each node
  std::vector<JoinTarget> targets;
  for (const RemovalStep& step : plan.steps) {
    const auto parent = static_cast<std::size_t>(step.parent);
    taken[parent] += step.moving.size();
    // the base of what the step leaves: the parent's remainder's
    targets.push_back({base[parent], plan.nodes[parent].parts.size() - taken[parent]});
  }
  return targets;
}

std::vector<const RemovalStep*> assembly_sequence(const Plan& plan) {
  std::vector<const RemovalStep*> joins;
  for (auto it = plan.steps.rbegin(); it != plan.steps.rend(); ++it) joins.push_back(&*it);
  return joins;
}

}  // namespace blockplan
