#include "blockplan/sweep_memo.hpp"

namespace blockplan {

std::optional<SweepHit> SweepMemo::find(const std::vector<std::uint64_t>& key) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = answers_.find(key);
  if (it == answers_.end()) return std::nullopt;
  given_again_.fetch_add(1, std::memory_order_relaxed);
  return it->second;
}

void SweepMemo::keep(const std::vector<std::uint64_t>& key, const SweepHit& hit) {
  const std::size_t bytes = key.size() * sizeof(std::uint64_t) + kEntryBytes;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (held_ + bytes > capacity_) return;
  if (answers_.emplace(key, hit).second) held_ += bytes;
}

std::size_t SweepMemo::given_again() const { return given_again_.load(std::memory_order_relaxed); }

}  // namespace blockplan
