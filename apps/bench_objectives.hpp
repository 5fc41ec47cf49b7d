// blockplan-bench --assemblies: the makespan objective beside the paper's on assemblies from disk.
#pragma once

#include <string>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan::bench {

/// Per assembly: `blockplan plan` end to end (contacts, voxels confirmed exactly, the planner) with
/// the paper's objective and with the makespan objective (3 robots), medians of `repeats` runs in
/// this process; their ratio; each one's peak memory, from one run of the `blockplan` executable
/// beside this one (a process of its own, so that the peak is that plan's alone); and the 3-robot
/// makespans beside the lower bound.
void objectives_table(const std::vector<std::string>& paths, int repeats, const LoadOptions& load_options);

}  // namespace blockplan::bench
