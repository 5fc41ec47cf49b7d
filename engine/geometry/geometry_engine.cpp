// What every engine shares: the engine names, and the default answers to sweep_within(),
// contact_within(), collision_near() and obstacles_met().
#include "blockplan/geometry_engine.hpp"

#include <algorithm>

#include "blockplan/error.hpp"

namespace blockplan {

SweepHit GeometryEngine::sweep_within(const SweepRequest& request, double within) const {
  const SweepHit hit = sweep(request);
  return hit.distance < within ? hit : SweepHit{};
}

SweepHit GeometryEngine::contact_within(const SweepRequest& request, double within) const {
  return sweep_within(request, within);
}

SweepHit GeometryEngine::collision_near(const SweepRequest&, const Eigen::Vector3d&, double) const { return {}; }

std::vector<std::size_t> GeometryEngine::obstacles_met(const SweepRequest& request) const {
  SweepRequest rest = request;
  std::vector<std::size_t> met;
  for (;;) {
    const SweepHit hit = first_look(rest).hit;
    if (hit.free()) break;
    met.push_back(static_cast<std::size_t>(hit.part));
    rest.obstacle[static_cast<std::size_t>(hit.part)] = 0;
  }
  std::sort(met.begin(), met.end());
  return met;
}

}  // namespace blockplan
