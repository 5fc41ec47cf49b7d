// The assembly line (paper §IV-E): k robots build a product by the joins of its disassembly tree.
//
// Discrete time. Each step has an assignment phase, in which each idle robot takes an available job
// (a tree node whose children are all complete), deepest first, and an execution phase, in which
// each busy robot completes one action. One robot per job; a node with c children costs c − 1 join
// actions; a node finished in a step is available from the next step. Leaves (single parts) are
// complete from the start.
#pragma once

#include <cstddef>
#include <vector>

namespace blockplan {

/// A disassembly tree as the simulator sees it: children per node, node 0 the root.
struct JobTree {
  std::vector<std::vector<int>> children;
};

/// One robot's work in one step.
struct GanttEntry {
  int step = 0;   ///< 1-based
  int robot = 0;  ///< 0-based
  int node = 0;
  int action = 0;   ///< 1-based: which of the node's c − 1 joins
  int actions = 0;  ///< c − 1
};

struct Schedule {
  int robots = 0;
  int makespan = 0;  ///< steps until the root is complete
  int actions = 0;   ///< Σ (c − 1) over the nodes
  std::vector<GanttEntry> gantt;
};

/// Simulates the line with `robots` robots (≥ 1). Deterministic: among equally deep jobs, the
/// lower node index first; robots take jobs in index order.
Schedule simulate_line(const JobTree& tree, int robots);

}  // namespace blockplan
