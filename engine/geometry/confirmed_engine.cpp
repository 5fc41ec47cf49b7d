#include "blockplan/geometry_engine.hpp"

namespace blockplan {
namespace {

/// The voxel engine's answers, except that a sweep it finds free is swept again by the exact
/// engine, whose answer is taken. Voxels can miss a graze shallower than about half a voxel (a
/// brick's underside passing over a neighbour's stud at 4 mm voxels); the exact sweep cannot. Only
/// free answers are rechecked: they are few (most candidate directions are blocked) and they are the
/// ones a plan is made of.
class ConfirmedEngine final : public GeometryEngine {
 public:
  ConfirmedEngine(const GeometryEngine& fast, const GeometryEngine& exact) : fast_(fast), exact_(exact) {}
  EngineKind kind() const override { return fast_.kind(); }
  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    fast_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest& request) const override {
    const SweepHit hit = fast_.sweep(request);
    return hit.free() ? exact_.sweep(request) : hit;
  }
  double resolution() const override { return fast_.resolution(); }

 private:
  const GeometryEngine& fast_;
  const GeometryEngine& exact_;
};

}  // namespace

std::unique_ptr<GeometryEngine> make_confirmed_engine(const GeometryEngine& fast, const GeometryEngine& exact) {
  return std::make_unique<ConfirmedEngine>(fast, exact);
}

}  // namespace blockplan
