// What a long computation reports while it runs: the stage it is in and, where known, how far.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>

namespace blockplan {

struct ProgressEvent {
  ProgressEvent(std::string stage_, std::size_t done_ = 0, std::size_t total_ = 0, std::string unit_ = {},
                std::string detail_ = {})
      : stage(std::move(stage_)), done(done_), total(total_), unit(std::move(unit_)), detail(std::move(detail_)) {}

  std::string stage;      ///< "contacts", "voxels", "planning", "replay", …
  std::size_t done = 0;   ///< units of `total` finished
  std::size_t total = 0;  ///< 0: not known (a stage without counts)
  std::string unit;       ///< what is counted ("parts", "steps"); empty without counts
  /// Where in the stage, changing within it ("node 3 (120 parts): DIG 64/120 rows"); the stage's
  /// counts and estimate carry on across details.
  std::string detail;
};

/// Calls are serialised (a parallel stage reports under a lock), at most once per unit counted;
/// null: nobody listens.
using ProgressSink = std::function<void(const ProgressEvent&)>;

}  // namespace blockplan
