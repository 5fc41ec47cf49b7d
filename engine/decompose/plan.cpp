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

std::vector<const RemovalStep*> assembly_sequence(const Plan& plan) {
  std::vector<const RemovalStep*> joins;
  for (auto it = plan.steps.rbegin(); it != plan.steps.rend(); ++it) joins.push_back(&*it);
  return joins;
}

}  // namespace blockplan
