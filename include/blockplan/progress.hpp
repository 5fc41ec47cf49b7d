// What a long computation reports while it runs: the stage it is in and, where known, how far.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace blockplan {

struct ProgressEvent {
  std::string stage;      ///< "contacts", "voxels", "planning", "replay", …
  std::size_t done = 0;   ///< units of `total` finished
  std::size_t total = 0;  ///< 0: not known (a stage without counts)
  std::string unit;       ///< what is counted ("parts", "steps"); empty without counts
};

/// Calls are serialised (a parallel stage reports under a lock), at most once per unit counted;
/// null: nobody listens.
using ProgressSink = std::function<void(const ProgressEvent&)>;

}  // namespace blockplan
