#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <set>
#include <tuple>
#include <vector>

#include "blockplan/geometry_engine.hpp"

namespace blockplan {
namespace {

/// The sweeps whose voxels said free and whose exact sweep was blocked, by set, direction and
/// tolerance (bit for bit): where a proposal must not take the voxels' word. Only grows, and only
/// from exact sweeps, so what it holds when a search starts does not depend on the thread count.
class OverturnedSweeps {
 public:
  void add(const SweepRequest& request) {
    const std::lock_guard<std::mutex> lock(mutex_);
    keys_.insert(key_of(request));
  }
  bool has(const SweepRequest& request) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return keys_.count(key_of(request)) > 0;
  }

 private:
  using Key = std::tuple<std::vector<std::size_t>, std::array<std::uint64_t, 4>>;
  static Key key_of(const SweepRequest& request) {
    std::array<std::uint64_t, 4> bits{};
    const double values[4] = {request.direction.x(), request.direction.y(), request.direction.z(), request.tolerance};
    std::memcpy(bits.data(), values, sizeof values);
    return {request.moving, bits};
  }
  mutable std::mutex mutex_;
  std::set<Key> keys_;
};

/// The voxel engine's answers where they are sure, the exact engine's elsewhere
/// (make_confirmed_engine says which). Free answers are few (most candidate directions are
/// blocked) and they are the ones a plan is made of; blocked answers at a contact are the ones a
/// fit tighter than a voxel gets wrong. The proposing one (`proposes`) takes a free answer on the
/// voxels' word unless the checking one, which shares `overturned`, has found it blocked exactly.
class ConfirmedEngine final : public GeometryEngine {
 public:
  ConfirmedEngine(const GeometryEngine& fast, const GeometryEngine& exact, SweepTally* tally,
                  std::shared_ptr<OverturnedSweeps> overturned, ConfirmOptions options, bool proposes)
      : fast_(fast),
        exact_(exact),
        tally_(tally),
        overturned_(std::move(overturned)),
        options_(options),
        proposes_(proposes) {
    if (!proposes_) proposing_ = std::make_unique<ConfirmedEngine>(fast, exact, tally, overturned_, options, true);
  }
  EngineKind kind() const override { return fast_.kind(); }
  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    fast_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest& request) const override {
    const Look look = first_look(request);
    return look.settled ? look.hit : settle(request, look.hit);
  }
  /// The voxels' answer, settled where it is blocked far from the start and from any contact (and,
  /// proposing, where it is free and not known to be overturned).
  Look first_look(const SweepRequest& request) const override {
    if (options_.exact_where_cheaper && exact_is_cheaper(request)) {
      count(&SweepTally::exact_at_once);
      return {exact_.sweep(request), true};
    }
    const SweepHit hit = fast_.sweep(request);
    if (hit.free() && proposes_ && !overturned_->has(request)) {
      count(&SweepTally::free_proposed);
      return {hit, true};
    }
    if (hit.free() || !far_and_clear(request, hit)) return {hit, false};
    count(&SweepTally::blocked_voxel);
    return {hit, true};
  }
  /// A blocked look is settled by an exact sweep told to look no farther than a little past the
  /// voxels' hit (the voxels see a contact up to a voxel late, or a contact shallower than the
  /// tolerance early), and to stop at the first collision it comes upon: a blocked direction needs
  /// one collision for proof, not the first (SweepHit::first). Only if nothing is that near is the
  /// whole sweep made. A blocked look at a contact is mostly a set sliding along a big part: every
  /// prism of its sliding faces meets that part's triangles and nothing deeper than the tolerance.
  /// Before any sweep, a few rays from the moving parts beside where the voxels met it try to
  /// prove the collision (GeometryEngine::collision_near): a shaft pushed sideways in its bore, a
  /// part pressed into the plate it stands on.
  SweepHit settle(const SweepRequest& request, const SweepHit& first) const override {
    SweepHit sure;
    if (!first.free()) {
      const double within = first.distance + 2 * (fast_.resolution() + request.tolerance);
      if (first.where.allFinite()) {
        sure = exact_.collision_near(request, first.where.cast<double>(), 2 * fast_.resolution());
        if (!sure.free()) count(&SweepTally::blocked_proven);
      }
      if (sure.free()) sure = exact_.contact_within(request, within);
    }
    if (sure.free()) sure = exact_.sweep(request);
    if (first.free() && !sure.free()) overturned_->add(request);
    if (first.free()) count(sure.free() ? &SweepTally::free_confirmed : &SweepTally::free_overturned);
    else count(sure.free() ? &SweepTally::blocked_overturned : &SweepTally::blocked_confirmed);
    return sure;
  }
  /// The voxels' answer alone (the exact one where it costs far less): the blocking graph's sets
  /// are proposals, each removal is checked.
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    if (options_.exact_where_cheaper && exact_is_cheaper(request)) return exact_.obstacles_met(request);
    return fast_.obstacles_met(request);
  }
  double resolution() const override { return fast_.resolution(); }
  const GeometryEngine* proposing() const override { return proposing_.get(); }

 private:
  /// A voxel sweep off the axes probes a ray per surface voxel and voxel of its path; an exact one
  /// sweeps a prism per facet. On box meshes (a few facets a part) a tilted voxel sweep cost 36
  /// times the exact one (the module box's makespan plan: 198 ms against 5.5 ms), and most of
  /// them are free, so swept exactly anyway. Measured over the planning of nine real and generated
  /// assemblies, a facet's prism costs 65 to 2,900 ns and a voxel probe 0.4 to 4 ns; at 1,000
  /// probes to the facet the exact sweep is chosen where it wins by far and never where it loses
  /// much (the rc-car: 1% more sweep time; the module box 33 times less, the 1,000-part module
  /// grid 1.9 times).
  bool exact_is_cheaper(const SweepRequest& request) const {
    constexpr double kProbesPerFacet = 1000;
    const double voxel = fast_.sweep_work(request), exact = exact_.sweep_work(request);
    return exact * kProbesPerFacet < voxel;  // false if either is unknown (NaN)
  }
  bool far_and_clear(const SweepRequest& request, const SweepHit& hit) const {
    const bool at_contact = !request.touching.empty() && request.touching[static_cast<std::size_t>(hit.part)];
    return hit.distance > 2 * fast_.resolution() && !at_contact;
  }
  void count(std::atomic<std::size_t> SweepTally::*counter) const {
    if (tally_) (tally_->*counter).fetch_add(1, std::memory_order_relaxed);
  }

  const GeometryEngine& fast_;
  const GeometryEngine& exact_;
  SweepTally* tally_;
  std::shared_ptr<OverturnedSweeps> overturned_;  ///< shared by the checking engine and its proposing one
  ConfirmOptions options_;
  bool proposes_;
  std::unique_ptr<ConfirmedEngine> proposing_;  ///< the checking one's
};

}  // namespace

std::unique_ptr<GeometryEngine> make_confirmed_engine(const GeometryEngine& fast, const GeometryEngine& exact,
                                                      SweepTally* tally, ConfirmOptions options) {
  return std::make_unique<ConfirmedEngine>(fast, exact, tally, std::make_shared<OverturnedSweeps>(), options, false);
}

}  // namespace blockplan
