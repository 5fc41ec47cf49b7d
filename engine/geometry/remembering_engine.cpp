// An engine that answers a sweep asked before from its answer. The planner checks a set against
// many references, and where their boxes leave the same obstacles in the set's way the sweeps are
// the same, bit for bit: pump-threaded's bolts were each swept out of their threaded holes twice.
#include <cstdint>
#include <cstring>
#include <mutex>
#include <optional>
#include <unordered_map>

#include "blockplan/geometry_engine.hpp"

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

struct KeyHash {
  std::size_t operator()(const std::vector<std::uint64_t>& key) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (std::uint64_t w : key) h = (h ^ w) * 0x100000001b3ULL, h ^= h >> 29;
    return static_cast<std::size_t>(h);
  }
};

class RememberingEngine final : public GeometryEngine {
 public:
  RememberingEngine(const GeometryEngine& inner, std::size_t capacity_bytes, std::atomic<std::size_t>* remembered)
      : inner_(inner), capacity_(capacity_bytes), remembered_(remembered) {}

  EngineKind kind() const override { return inner_.kind(); }
  double resolution() const override { return inner_.resolution(); }
  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    inner_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest& request) const override {
    if (inner_.kind() == EngineKind::voxel) return inner_.sweep(request);
    const std::vector<std::uint64_t> key = key_of(request);
    if (const auto known = find(key)) return *known;
    const SweepHit hit = inner_.sweep(request);
    keep(key, hit);
    return hit;
  }
  /// A sweep answered before is settled at once; a first look the inner engine settles is kept.
  /// A voxel engine's first looks pass by: a look costs less than its key (the key of a sweep
  /// through a 10,000-part module grid lists hundreds of obstacles), and what is worth
  /// remembering is its exact confirmations, which come through settle().
  Look first_look(const SweepRequest& request) const override {
    if (inner_.kind() == EngineKind::voxel) return inner_.first_look(request);
    const std::vector<std::uint64_t> key = key_of(request);
    if (const auto known = find(key)) return {*known, true};
    const Look look = inner_.first_look(request);
    if (look.settled) keep(key, look.hit);
    return look;
  }
  SweepHit settle(const SweepRequest& request, const SweepHit& first) const override {
    const std::vector<std::uint64_t> key = key_of(request);
    if (const auto known = find(key)) return *known;
    const SweepHit hit = inner_.settle(request, first);
    keep(key, hit);
    return hit;
  }
  SweepHit sweep_within(const SweepRequest& request, double within) const override {
    return inner_.sweep_within(request, within);
  }
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    return inner_.obstacles_met(request);
  }

 private:
  std::optional<SweepHit> find(const std::vector<std::uint64_t>& key) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = answers_.find(key);
    if (it == answers_.end()) return std::nullopt;
    if (remembered_) remembered_->fetch_add(1, std::memory_order_relaxed);
    return it->second;
  }
  void keep(const std::vector<std::uint64_t>& key, const SweepHit& hit) const {
    const std::size_t bytes = key.size() * sizeof(std::uint64_t) + kEntryBytes;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (held_ + bytes > capacity_) return;
    if (answers_.emplace(key, hit).second) held_ += bytes;
  }
  /// a map node, its key's vector and the bucket, beside the key's words
  static constexpr std::size_t kEntryBytes = 96;

  const GeometryEngine& inner_;
  std::size_t capacity_;  ///< bytes
  std::atomic<std::size_t>* remembered_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::vector<std::uint64_t>, SweepHit, KeyHash> answers_;
  mutable std::size_t held_ = 0;  ///< bytes, about
};

}  // namespace

std::unique_ptr<GeometryEngine> make_remembering_engine(const GeometryEngine& inner, std::size_t capacity_bytes,
                                                        std::atomic<std::size_t>* remembered) {
  return std::make_unique<RememberingEngine>(inner, capacity_bytes, remembered);
}

}  // namespace blockplan
