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
/// The makespans on 1, 2, …, `robots` robots, in that order.
std::vector<int> line_makespans(const JobTree& tree, int robots = 3);

/// The longest chain of joins from a leaf to the root: Σ (c − 1) over the nodes on the path. No
/// line, however many robots, finishes the tree sooner.
int critical_path(const JobTree& tree);

/// No tree of `parts` parts finishes sooner on `robots` robots: every tree has parts − 1 joins, and
/// j steps before the end at most 2^j jobs can run (the jobs running then are unordered, and the
/// joins above each of them, c − 1 for a node of c children, fit in the j steps left; c ≤ 2^(c − 1)),
/// so the last steps leave robots idle: the smallest T ≥ ⌈log2 parts⌉ with
/// Σ_{j<T} min(robots, 2^j) ≥ parts − 1. On 3 robots: about ⌈(parts + 2) / 3⌉.
int makespan_lower_bound(std::size_t parts, int robots);

}  // namespace blockplan
