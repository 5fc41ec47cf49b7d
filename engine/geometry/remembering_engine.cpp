// An engine that answers a sweep from an earlier answer to the same sweep among as many obstacles
// or more (SweepMemo says when that settles it). The planner checks a set against many references:
// the reference shrinks as the layer's other sets leave, and the makespan search checks the same
// set in sibling layers.
#include <optional>

#include "blockplan/geometry_engine.hpp"
#include "blockplan/sweep_memo.hpp"
#include "forwarding_engine.hpp"

namespace blockplan {
namespace {

class RememberingEngine final : public detail::ForwardingEngine {
 public:
  RememberingEngine(const GeometryEngine& inner, SweepMemo& memo) : ForwardingEngine(inner), memo_(memo) {}

  SweepHit sweep(const SweepRequest& request) const override {
    if (inner_.kind() == EngineKind::voxel) return inner_.sweep(request);
    if (const auto known = memo_.find(request)) return *known;
    const SweepHit hit = inner_.sweep(request);
    memo_.keep(request, hit);
    return hit;
  }
  /// A sweep answered before is settled at once; a first look the inner engine settles is kept.
  /// A voxel engine's first looks pass by: a look costs less than its key (the key of a sweep
  /// through a 10,000-part module grid lists hundreds of obstacles), and what is worth
  /// remembering is its exact confirmations, which come through settle().
  Look first_look(const SweepRequest& request) const override {
    if (inner_.kind() == EngineKind::voxel) return inner_.first_look(request);
    if (const auto known = memo_.find(request)) return {*known, true};
    const Look look = inner_.first_look(request);
    if (look.settled) memo_.keep(request, look.hit);
    return look;
  }
  SweepHit settle(const SweepRequest& request, const SweepHit& first) const override {
    if (const auto known = memo_.find(request)) return *known;
    const SweepHit hit = inner_.settle(request, first);
    memo_.keep(request, hit);
    return hit;
  }
  /// From an answer among as many obstacles or more (SweepMemo), on every engine: a march of the
  /// voxels past every obstacle costs more than its key.
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    if (auto known = memo_.find_met(request)) return std::move(*known);
    std::vector<std::size_t> met = inner_.obstacles_met(request);
    memo_.keep_met(request, met);
    return met;
  }

 private:
  SweepMemo& memo_;  ///< the planner run's, kept alive by it
};

}  // namespace

std::unique_ptr<GeometryEngine> make_remembering_engine(const GeometryEngine& inner, SweepMemo& memo) {
  return std::make_unique<RememberingEngine>(inner, memo);
}

}  // namespace blockplan
