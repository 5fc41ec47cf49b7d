// An engine that answers a sweep asked before from its answer. The planner checks a set against
// many references, and where their boxes leave the same obstacles in the set's way the sweeps are
// the same, bit for bit: pump-threaded's bolts were each swept out of their threaded holes twice.
#include <cstdint>
#include <cstring>
#include <optional>

#include "blockplan/geometry_engine.hpp"
#include "blockplan/sweep_memo.hpp"

namespace blockplan {
namespace {

/// The request as words: the moving parts, a separator, the obstacles flagged, then the bits of
/// the direction, distance and tolerance. `touching` is left out: it only tells the confirmed
/// engine where its voxels are not to be trusted, not what the answer is.
std::vector<std::uint64_t> key_of(const SweepRequest& request) {
  std::vector<std::uint64_t> key;
  key.reserve(request.moving.size() + 8);
  for (std::size_t s : request.moving) key.push_back(s);
  key.push_back(~std::uint64_t{0});
  for (std::size_t j = 0; j < request.obstacle.size(); ++j)
    if (request.obstacle[j]) key.push_back(j);
  for (double x :
       {request.direction.x(), request.direction.y(), request.direction.z(), request.distance, request.tolerance}) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    key.push_back(bits);
  }
  return key;
}

class RememberingEngine final : public GeometryEngine {
 public:
  RememberingEngine(const GeometryEngine& inner, SweepMemo& memo) : inner_(inner), memo_(memo) {}

  EngineKind kind() const override { return inner_.kind(); }
  double resolution() const override { return inner_.resolution(); }
  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    inner_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest& request) const override {
    if (inner_.kind() == EngineKind::voxel) return inner_.sweep(request);
    const std::vector<std::uint64_t> key = key_of(request);
    if (const auto known = memo_.find(key)) return *known;
    const SweepHit hit = inner_.sweep(request);
    memo_.keep(key, hit);
    return hit;
  }
  /// A sweep answered before is settled at once; a first look the inner engine settles is kept.
  /// A voxel engine's first looks pass by: a look costs less than its key (the key of a sweep
  /// through a 10,000-part module grid lists hundreds of obstacles), and what is worth
  /// remembering is its exact confirmations, which come through settle().
  Look first_look(const SweepRequest& request) const override {
    if (inner_.kind() == EngineKind::voxel) return inner_.first_look(request);
    const std::vector<std::uint64_t> key = key_of(request);
    if (const auto known = memo_.find(key)) return {*known, true};
    const Look look = inner_.first_look(request);
    if (look.settled) memo_.keep(key, look.hit);
    return look;
  }
  SweepHit settle(const SweepRequest& request, const SweepHit& first) const override {
    const std::vector<std::uint64_t> key = key_of(request);
    if (const auto known = memo_.find(key)) return *known;
    const SweepHit hit = inner_.settle(request, first);
    memo_.keep(key, hit);
    return hit;
  }
  SweepHit sweep_within(const SweepRequest& request, double within) const override {
    return inner_.sweep_within(request, within);
  }
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    return inner_.obstacles_met(request);
  }

 private:
  const GeometryEngine& inner_;
  SweepMemo& memo_;  ///< the planner run's, kept alive by it
};

}  // namespace

std::unique_ptr<GeometryEngine> make_remembering_engine(const GeometryEngine& inner, SweepMemo& memo) {
  return std::make_unique<RememberingEngine>(inner, memo);
}

}  // namespace blockplan
