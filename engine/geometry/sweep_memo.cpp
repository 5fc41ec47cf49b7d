#include "blockplan/sweep_memo.hpp"

#include <algorithm>
#include <cstring>

namespace blockplan {
namespace {

/// The sweep as words: the moving parts, a separator, then the bits of the direction and tolerance.
/// The distance is the answers' (SweepMemo). `touching` is left out: it only tells the confirmed
/// engine where its voxels are not to be trusted, not what the answer is.
std::vector<std::uint64_t> sweep_key(const SweepRequest& request) {
  std::vector<std::uint64_t> key(request.moving.begin(), request.moving.end());
  key.push_back(~std::uint64_t{0});
  for (double x : {request.direction.x(), request.direction.y(), request.direction.z(), request.tolerance}) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    key.push_back(bits);
  }
  return key;
}

/// The same with the distance's bits: obstacles met over another distance are another answer.
std::vector<std::uint64_t> met_key(const SweepRequest& request) {
  std::vector<std::uint64_t> key = sweep_key(request);
  std::uint64_t bits;
  std::memcpy(&bits, &request.distance, sizeof bits);
  key.push_back(bits);
  return key;
}

std::vector<std::uint32_t> obstacles_of(const SweepRequest& request) {
  std::vector<std::uint32_t> out;
  for (std::size_t j = 0; j < request.obstacle.size(); ++j)
    if (request.obstacle[j]) out.push_back(static_cast<std::uint32_t>(j));
  return out;
}

/// What `known`, found over `known_distance` among `known_obstacles`, says of the same sweep over
/// `distance` among `obstacles` (a subset of those), if anything (see SweepMemo). A collision not
/// known to be the first settles only the same sweep among the same obstacles: among fewer, the
/// search that found it may come upon another first, and what the memo gives must not depend on
/// which was asked first.
std::optional<SweepHit> implied(const std::vector<std::uint32_t>& obstacles, double distance, const SweepHit& known,
                                const std::vector<std::uint32_t>& known_obstacles, double known_distance) {
  if (known.free()) return distance <= known_distance ? std::optional<SweepHit>(known) : std::nullopt;
  if (distance != known_distance) return std::nullopt;
  const bool met_among =
      known.first ? std::binary_search(obstacles.begin(), obstacles.end(), static_cast<std::uint32_t>(known.part))
                  : obstacles == known_obstacles;
  return met_among ? std::optional<SweepHit>(known) : std::nullopt;
}

}  // namespace

std::size_t SweepMemo::answer_bytes(const std::vector<std::uint64_t>& key, const Answer& answer) {
  return (key.size() + answer.obstacles.size() / 2) * sizeof(std::uint64_t) + kEntryBytes;
}

std::optional<SweepHit> SweepMemo::find(const SweepRequest& request) {
  const std::vector<std::uint64_t> key = sweep_key(request);
  const std::vector<std::uint32_t> obstacles = obstacles_of(request);
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = sweeps_.find(key);
  if (it == sweeps_.end()) return std::nullopt;
  for (const Answer& a : it->second.kept) {
    if (!std::includes(a.obstacles.begin(), a.obstacles.end(), obstacles.begin(), obstacles.end())) continue;
    if (const std::optional<SweepHit> hit = implied(obstacles, request.distance, a.hit, a.obstacles, a.distance)) {
      given_again_.fetch_add(1, std::memory_order_relaxed);
      return hit;
    }
  }
  return std::nullopt;
}

void SweepMemo::keep(const SweepRequest& request, const SweepHit& hit) {
  std::vector<std::uint64_t> key = sweep_key(request);
  Answer answer{obstacles_of(request), request.distance, hit};
  const std::size_t bytes = answer_bytes(key, answer);
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = sweeps_.find(key);
  if (it != sweeps_.end() && it->second.kept.size() == kAnswersPerSweep) {
    // full: the oldest answer gives way (its bytes, about the same, counted once)
    Answers& answers = it->second;
    answers.kept[answers.next] = std::move(answer);
    answers.next = (answers.next + 1) % kAnswersPerSweep;
    return;
  }
  if (held_ + bytes > capacity_) return;
  held_ += bytes;
  Answers& answers = it != sweeps_.end() ? it->second : sweeps_.emplace(std::move(key), Answers{}).first->second;
  answers.kept.push_back(std::move(answer));
}

std::optional<std::vector<std::size_t>> SweepMemo::find_met(const SweepRequest& request) {
  const std::vector<std::uint64_t> key = met_key(request);
  const std::vector<std::uint32_t> obstacles = obstacles_of(request);
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = met_.find(key);
  if (it == met_.end()) return std::nullopt;
  for (const Met& m : it->second) {
    if (!std::includes(m.obstacles.begin(), m.obstacles.end(), obstacles.begin(), obstacles.end())) continue;
    std::vector<std::size_t> out;
    for (std::uint32_t j : m.met)
      if (request.obstacle[j]) out.push_back(j);
    given_again_.fetch_add(1, std::memory_order_relaxed);
    return out;
  }
  return std::nullopt;
}

void SweepMemo::keep_met(const SweepRequest& request, const std::vector<std::size_t>& met) {
  std::vector<std::uint64_t> key = met_key(request);
  Met answer{obstacles_of(request), std::vector<std::uint32_t>(met.begin(), met.end())};
  const std::size_t bytes =
      key.size() * sizeof(std::uint64_t) + (answer.obstacles.size() + answer.met.size()) * 4 + kEntryBytes;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (held_met_ + bytes > capacity_) return;
  held_met_ += bytes;
  met_[std::move(key)].push_back(std::move(answer));
}

std::size_t SweepMemo::given_again() const { return given_again_.load(std::memory_order_relaxed); }

std::unique_ptr<SweepMemo> SweepMemo::renumbered(const std::vector<std::ptrdiff_t>& new_index) const {
  auto out = std::make_unique<SweepMemo>(capacity_);
  auto moved = [&](std::uint64_t p, std::uint64_t& to) {
    if (p >= new_index.size() || new_index[p] < 0) return false;
    to = static_cast<std::uint64_t>(new_index[p]);
    return true;
  };
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, answers] : sweeps_) {
    // the moving parts, then the separator and the direction's and tolerance's bits (sweep_key)
    std::vector<std::uint64_t> renamed = key;
    bool kept = true;
    for (std::size_t i = 0; kept && renamed[i] != ~std::uint64_t{0}; ++i) kept = moved(key[i], renamed[i]);
    if (!kept) continue;
    Answers into;
    for (const Answer& a : answers.kept) {
      Answer b = a;
      bool all = true;
      for (std::uint32_t& j : b.obstacles) {
        std::uint64_t to = 0;
        if (!(all = moved(j, to))) break;
        j = static_cast<std::uint32_t>(to);
      }
      if (!all) continue;
      if (!b.hit.free()) {
        std::uint64_t to = 0;
        if (!moved(static_cast<std::uint64_t>(b.hit.part), to)) continue;
        b.hit.part = static_cast<int>(to);
      }
      into.kept.push_back(std::move(b));
    }
    if (into.kept.empty()) continue;
    for (const Answer& b : into.kept) out->held_ += answer_bytes(renamed, b);
    into.next = into.kept.size() % kAnswersPerSweep;
    out->sweeps_.emplace(std::move(renamed), std::move(into));
  }
  return out;
}

}  // namespace blockplan
