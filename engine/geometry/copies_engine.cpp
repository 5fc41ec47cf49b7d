// An engine that sweeps a set that is a moved copy of a set earlier in the assembly as that first
// copy, once for all its copies. Sixteen pumps side by side sweep the same sets along the same
// directions among the same neighbours sixteen times (pump-threaded 4×4: 739 exact sweeps, 271
// different up to a translation, 35 million prism tests where 8 million answer them all).
//
// A sweep's answer is a function of the moving parts' and the obstacles' geometry, the direction,
// the distance and the tolerance. Parts of the same shape (same_shape_as: the same triangles, every
// vertex within 1e-9 of the part's size of the other's, translated) at the same offsets from one
// another (their first vertices, within as much) make the same geometry moved: the sweep of the
// first copy, among the first copy's counterparts of the obstacles, is the same sweep to within
// 1e-9 of the parts' size, a millionth of the tolerance below which surfaces only touch. The copy
// asked of is chosen from the request alone (the lowest-numbered one that has every part), so the
// answer does not depend on which copy was swept first, nor on the thread count.
#include <algorithm>
#include <atomic>
#include <optional>
#include <utility>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/sweep_memo.hpp"
#include "copy_index.hpp"
#include "forwarding_engine.hpp"

namespace blockplan {
namespace {

/// Copies of the moving set's first part tried, lowest-numbered first: beyond, a set whose
/// neighbours no earlier copy repeats (a sweep across a grid of copies, a brick of a wall) costs
/// more to look for than it saves.
constexpr std::size_t kCopiesTried = 8;
/// Facets swept, below which (box meshes, a few facets a part) an exact sweep costs about what
/// finding its copy does.
constexpr double kLeastFacets = 256;
/// Bytes of answers kept (a word a moving part and per two obstacles, SweepMemo).
constexpr std::size_t kMemoBytes = std::size_t{32} << 20;

/// A request put on the parts of another copy: the request there, and each of its parts' own.
struct MovedRequest {
  SweepRequest request;
  std::vector<std::pair<std::size_t, std::size_t>> back;  ///< (part there, part asked), rising by the first
  Eigen::Vector3d shift;                                  ///< from the parts asked to theirs
  std::size_t own(std::size_t there) const {
    const auto it = std::lower_bound(back.begin(), back.end(), std::make_pair(there, std::size_t{0}));
    return it != back.end() && it->first == there ? it->second : there;
  }
};

class CopiesEngine final : public detail::ForwardingEngine {
 public:
  CopiesEngine(const GeometryEngine& exact, const Assembly& assembly, std::vector<std::size_t> same_shape,
               std::atomic<std::size_t>* copied)
      : ForwardingEngine(exact),
        assembly_(assembly),
        index_(assembly, std::move(same_shape)),
        memo_(kMemoBytes),
        copied_(copied),
        default_tolerance_(default_contact_tolerance(assembly)) {}

  /// The first copy's sweep, remembered; the answer in the parts asked.
  SweepHit sweep(const SweepRequest& request) const override {
    if (!(inner_.sweep_work(request) >= kLeastFacets)) return inner_.sweep(request);
    const SweepRequest culled = within_reach(request);
    const std::optional<MovedRequest> moved = first_copy(culled);
    const SweepRequest& asked = moved ? moved->request : culled;
    SweepHit hit;
    if (const auto known = memo_.find(asked)) {
      hit = *known;
      if (copied_) copied_->fetch_add(1, std::memory_order_relaxed);
    } else {
      hit = inner_.sweep(asked);
      memo_.keep(asked, hit);
    }
    if (!moved || hit.free()) return hit;
    hit.part = static_cast<int>(moved->own(static_cast<std::size_t>(hit.part)));
    if (hit.where.allFinite()) hit.where -= moved->shift.cast<float>();
    return hit;
  }
  /// The same for every obstacle the sweep meets (the blocking graph's sweeps, which the confirmed
  /// engine makes exactly where that costs less): the first copy's, in the parts asked, rising.
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    if (!(inner_.sweep_work(request) >= kLeastFacets)) return inner_.obstacles_met(request);
    const SweepRequest culled = within_reach(request);
    const std::optional<MovedRequest> moved = first_copy(culled);
    const SweepRequest& asked = moved ? moved->request : culled;
    std::vector<std::size_t> met;
    if (auto known = memo_.find_met(asked)) {
      met = std::move(*known);
      if (copied_) copied_->fetch_add(1, std::memory_order_relaxed);
    } else {
      met = inner_.obstacles_met(asked);
      memo_.keep_met(asked, met);
    }
    if (!moved) return met;
    for (std::size_t& part : met) part = moved->own(part);
    std::sort(met.begin(), met.end());
    return met;
  }

 private:
  /// The request on the lowest-numbered copy before it of the moving set's first part whose
  /// parts, moved by the same offset, are all of the same shapes (the moving ones and every
  /// obstacle), among the first kCopiesTried; none if no such copy comes before it.
  std::optional<MovedRequest> first_copy(const SweepRequest& request) const {
    std::vector<std::size_t> parts = request.moving;
    for (std::size_t j = 0; j < request.obstacle.size(); ++j)
      if (request.obstacle[j]) parts.push_back(j);
    std::optional<detail::CopyIndex::Moved> there = index_.first_copy(parts, kCopiesTried);
    if (!there) return std::nullopt;
    MovedRequest moved;
    moved.shift = there->shift;
    SweepRequest& out = moved.request;
    out.direction = request.direction;
    out.distance = request.distance;
    out.tolerance = request.tolerance;
    out.obstacle.assign(request.obstacle.size(), 0);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (k < request.moving.size()) out.moving.push_back(there->parts[k]);
      else out.obstacle[there->parts[k]] = 1;
      moved.back.emplace_back(there->parts[k], parts[k]);
    }
    std::sort(moved.back.begin(), moved.back.end());
    return moved;
  }

  /// The request without the obstacles whose boxes miss the moving parts' box over the whole
  /// sweep (grown by twice the tolerance): those are never met (the exact engine culls obstacles by
  /// their boxes against the sweep's), so the copy asked of need not have them (a node of a tiling
  /// sweeps each part among every copy's parts), and a copy and its first, asked in either order,
  /// ask the same.
  SweepRequest within_reach(const SweepRequest& request) const {
    const Box3 start = bounds_of_parts(assembly_, request.moving);
    Box3 swept = start;
    swept.extend(
        Box3(start.min() + request.distance * request.direction, start.max() + request.distance * request.direction));
    const double margin = 2 * std::max(request.tolerance, default_tolerance_) + 1e-9 * (1 + swept.diagonal().norm());
    swept = Box3(swept.min().array() - margin, swept.max().array() + margin);
    SweepRequest out = request;
    out.touching.clear();
    for (std::size_t k = 0; k < out.obstacle.size(); ++k)
      if (out.obstacle[k] && !assembly_.parts[k].mass.bounds.intersects(swept)) out.obstacle[k] = 0;
    return out;
  }

  const Assembly& assembly_;
  detail::CopyIndex index_;
  mutable SweepMemo memo_;
  std::atomic<std::size_t>* copied_;
  double default_tolerance_;  ///< default_contact_tolerance: what a request's tolerance of 0 means
};

}  // namespace

std::unique_ptr<GeometryEngine> make_copies_engine(const GeometryEngine& exact, const Assembly& assembly,
                                                   std::vector<std::size_t> same_shape,
                                                   std::atomic<std::size_t>* copied) {
  return std::make_unique<CopiesEngine>(exact, assembly, std::move(same_shape), copied);
}

}  // namespace blockplan
