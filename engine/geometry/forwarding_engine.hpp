// Internal: an engine that puts every question to another, for the engines that answer a few of
// them their own way (remembering_engine.cpp, copies_engine.cpp) and pass the rest on.
#pragma once

#include <vector>

#include "blockplan/geometry_engine.hpp"

namespace blockplan::detail {

/// Every question `inner`'s (kept alive by the caller), but first_look() and settle(), which stay
/// GeometryEngine's (sweep()'s answer, settled) unless overridden, so that they go through an
/// overridden sweep(), and proposing(), which stays null: a proposing engine is asked directly.
class ForwardingEngine : public GeometryEngine {
 public:
  explicit ForwardingEngine(const GeometryEngine& inner) : inner_(inner) {}
  EngineKind kind() const override { return inner_.kind(); }
  double resolution() const override { return inner_.resolution(); }
  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    inner_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest& request) const override { return inner_.sweep(request); }
  SweepHit sweep_within(const SweepRequest& request, double within) const override {
    return inner_.sweep_within(request, within);
  }
  SweepHit contact_within(const SweepRequest& request, double within) const override {
    return inner_.contact_within(request, within);
  }
  SweepHit collision_near(const SweepRequest& request, const Eigen::Vector3d& where, double radius) const override {
    return inner_.collision_near(request, where, radius);
  }
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    return inner_.obstacles_met(request);
  }
  double sweep_work(const SweepRequest& request) const override { return inner_.sweep_work(request); }

 protected:
  const GeometryEngine& inner_;
};

}  // namespace blockplan::detail
