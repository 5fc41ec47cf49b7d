// Internal: seconds since a moment, for the planner's and the study's timings.
#pragma once

#include <chrono>

namespace blockplan::detail {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace blockplan::detail
