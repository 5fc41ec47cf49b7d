// What one planner run remembers of its exact sweeps, so that a sweep asked again, or asked with
// fewer obstacles, is answered from an earlier answer (make_remembering_engine, geometry_engine.hpp,
// consults it). An object of the run, passed to the engine that uses it, not state hidden in the
// engine.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "blockplan/geometry_engine.hpp"
#include "blockplan/word_hash.hpp"

namespace blockplan {

/// The settled answers of exact sweeps, by sweep (the moving parts, direction and tolerance, bit for
/// bit), each with the obstacles and distance it was asked with, in at most about
/// `capacity_bytes` (a word per part moving and per two obstacles). One planner run owns one and
/// hands it to the engine that consults it (make_remembering_engine). Thread-safe.
///
/// An exact sweep's answer is the first contact over its obstacles, each obstacle's contact found
/// on its own, so an answer settles the same sweep among fewer obstacles: free stays free, and a
/// first contact with b stays that contact, at the same distance to the bit, while b is among the
/// obstacles. The planner checks a set against a reference that shrinks as other sets leave, and
/// the makespan search against sibling layers' references: such sweeps are settled so, exactly as
/// a new sweep would settle them. A free sweep also settles a shorter one (its path is part of the
/// longer path: a set whose reference shrank clears it sooner); a contact does not settle another
/// distance (the swept prisms are built over the sweep's length, and a contact found in a longer
/// one differs in its last bits). A collision not known to be the first (SweepHit::first, the
/// confirmed engine's proof of a blocked look) settles only the same sweep among the same obstacles.
///
/// It also keeps what GeometryEngine::obstacles_met answered (the blocking graph's sweeps, which
/// march on past every obstacle), in as much again. Each obstacle is met or not on its own (the
/// voxels' rays march through every obstacle's voxels; the exact engine tests each obstacle's
/// triangles), so an answer among more obstacles gives the same sweep's among fewer over the same
/// distance: the parts met that are still obstacles. A node's blocking graph asks the same part
/// and direction with one part fewer in the way for each part that left (pump-threaded 4×4: 29% of
/// the blocking graph's sweeps).
class SweepMemo {
 public:
  explicit SweepMemo(std::size_t capacity_bytes) : capacity_(capacity_bytes) {}
  std::optional<SweepHit> find(const SweepRequest& request);  ///< counted when found
  void keep(const SweepRequest& request, const SweepHit& hit);
  std::size_t given_again() const;  ///< answers found (sweeps' and obstacles met)
  /// obstacles_met() of the request, from an earlier answer, if one settles it (counted)
  std::optional<std::vector<std::size_t>> find_met(const SweepRequest& request);
  void keep_met(const SweepRequest& request, const std::vector<std::size_t>& met);

  /// The sweeps' answers whose moving parts and obstacles all go on into another assembly,
  /// renumbered (`new_index[p]`: part p's index there, or −1 where part p does not go on as it is;
  /// rising, as join_parts keeps the parts' order), in as many bytes: planning again after a join
  /// (pipeline.hpp) asks many of the same sweeps of parts the join left as they were, and an exact
  /// sweep depends on its parts alone. The obstacles met are left out: a voxel march's answer
  /// depends on the whole scene's labels.
  std::unique_ptr<SweepMemo> renumbered(const std::vector<std::ptrdiff_t>& new_index) const;

 private:
  /// One answer: the obstacles (rising part indices) and distance it was asked with.
  struct Answer {
    std::vector<std::uint32_t> obstacles;
    double distance = 0;
    SweepHit hit;
  };
  /// answers kept per sweep, the oldest replaced beyond (a set swept the same way against many
  /// references keeps those most recently asked, which the next references resemble most)
  static constexpr std::size_t kAnswersPerSweep = 8;
  /// a map node, its vectors and the bucket, beside the words
  static constexpr std::size_t kEntryBytes = 96;
  /// What an answer is counted as against the capacity: a word per part moving and per two
  /// obstacles, and the entry's overhead.
  static std::size_t answer_bytes(const std::vector<std::uint64_t>& key, const Answer& answer);
  struct Answers {
    std::vector<Answer> kept;
    std::size_t next = 0;  ///< the one to replace when full
  };
  /// obstacles_met(): by sweep and distance, the obstacles asked among and the ones met (rising)
  struct Met {
    std::vector<std::uint32_t> obstacles, met;
  };
  mutable std::mutex mutex_;
  std::unordered_map<std::vector<std::uint64_t>, Answers, WordsHash> sweeps_;
  std::unordered_map<std::vector<std::uint64_t>, std::vector<Met>, WordsHash> met_;
  std::size_t capacity_;                 ///< bytes, for each of the two
  std::size_t held_ = 0, held_met_ = 0;  ///< bytes, about
  std::atomic<std::size_t> given_again_{0};
};

}  // namespace blockplan
