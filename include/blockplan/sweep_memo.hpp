// What one planner run remembers of its exact sweeps, so that a sweep asked again is answered from
// its first answer (make_remembering_engine, geometry_engine.hpp, consults it). An object of the
// run, passed to the engine that uses it, not state hidden in the engine.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "blockplan/geometry_engine.hpp"

namespace blockplan {

/// The settled answers of exact sweeps, by request (the moving parts, the obstacles flagged, the
/// direction, distance and tolerance, bit for bit; not `touching`, which changes no answer), in at
/// most about `capacity_bytes` (a key is a word per part moving and per obstacle flagged). One
/// planner run owns one and hands it to the engine that consults it (make_remembering_engine).
/// Thread-safe.
class SweepMemo {
 public:
  explicit SweepMemo(std::size_t capacity_bytes) : capacity_(capacity_bytes) {}
  std::optional<SweepHit> find(const std::vector<std::uint64_t>& key);  ///< counted when found
  void keep(const std::vector<std::uint64_t>& key, const SweepHit& hit);
  std::size_t given_again() const;  ///< answers found

 private:
  struct KeyHash {
    std::size_t operator()(const std::vector<std::uint64_t>& key) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (std::uint64_t w : key) h = (h ^ w) * 0x100000001b3ULL, h ^= h >> 29;
      return static_cast<std::size_t>(h);
    }
  };
  /// a map node, its key's vector and the bucket, beside the key's words
  static constexpr std::size_t kEntryBytes = 96;
  std::mutex mutex_;
  std::unordered_map<std::vector<std::uint64_t>, SweepHit, KeyHash> answers_;
  std::size_t capacity_;  ///< bytes
  std::size_t held_ = 0;  ///< bytes, about
  std::atomic<std::size_t> given_again_{0};
};

}  // namespace blockplan
