#include "blockplan/schedule.hpp"

#include <algorithm>

#include "blockplan/error.hpp"

namespace blockplan {

Schedule simulate_line(const JobTree& tree, int robots) {
  BP_CHECK(robots >= 1, usage, "the line needs at least one robot, not " << robots);
  const int n = static_cast<int>(tree.children.size());
  Schedule s;
  s.robots = robots;
  if (n == 0) return s;
  std::vector<int> depth(static_cast<std::size_t>(n), 0), parent(static_cast<std::size_t>(n), -1);
  for (int v = 0; v < n; ++v)
    for (int c : tree.children[static_cast<std::size_t>(v)]) {
      BP_CHECK(c > 0 && c < n && parent[static_cast<std::size_t>(c)] < 0, input, "the tree is malformed at node " << c);
      parent[static_cast<std::size_t>(c)] = v;
    }
  // depth by walking up (nodes are few and the tree is acyclic: each node has one parent)
  for (int v = 0; v < n; ++v)
    for (int p = parent[static_cast<std::size_t>(v)], guard = 0; p >= 0;
         p = parent[static_cast<std::size_t>(p)], ++guard) {
      BP_CHECK(guard <= n, input, "the tree has a cycle");
      ++depth[static_cast<std::size_t>(v)];
    }
  std::vector<int> cost(static_cast<std::size_t>(n)), done_children(static_cast<std::size_t>(n), 0);
  std::vector<char> complete(static_cast<std::size_t>(n), 0), taken(static_cast<std::size_t>(n), 0);
  std::vector<int> available_from(static_cast<std::size_t>(n), 0);  // the step from which a node may be taken
  for (int v = 0; v < n; ++v) {
    const int c = static_cast<int>(tree.children[static_cast<std::size_t>(v)].size());
    cost[static_cast<std::size_t>(v)] = c > 0 ? c - 1 : 0;
    s.actions += cost[static_cast<std::size_t>(v)];
    if (c == 0) complete[static_cast<std::size_t>(v)] = 1;
  }
  for (int v = 0; v < n; ++v)
    if (complete[static_cast<std::size_t>(v)] && parent[static_cast<std::size_t>(v)] >= 0)
      ++done_children[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
  if (complete[0]) return s;  // a single part: nothing to do

  struct Robot {
    int job = -1, left = 0, done = 0;
  };
  std::vector<Robot> line(static_cast<std::size_t>(robots));
  auto ready = [&](int v, int step) {
    return !complete[static_cast<std::size_t>(v)] && !taken[static_cast<std::size_t>(v)] &&
           done_children[static_cast<std::size_t>(v)] ==
               static_cast<int>(tree.children[static_cast<std::size_t>(v)].size()) &&
           available_from[static_cast<std::size_t>(v)] <= step;
  };
  for (int step = 1; !complete[0]; ++step) {
    BP_CHECK(step <= s.actions + n + 1, internal, "the line simulation does not finish");
    // assignment: idle robots take the deepest available jobs
    std::vector<int> jobs;
    for (int v = 0; v < n; ++v)
      if (ready(v, step)) jobs.push_back(v);
    std::stable_sort(jobs.begin(), jobs.end(), [&](int a, int b) {
      return depth[static_cast<std::size_t>(a)] > depth[static_cast<std::size_t>(b)];
    });
    std::size_t next = 0;
    for (Robot& r : line)
      if (r.job < 0 && next < jobs.size()) {
        r.job = jobs[next++];
        r.left = cost[static_cast<std::size_t>(r.job)];
        r.done = 0;
        taken[static_cast<std::size_t>(r.job)] = 1;
      }
    // execution: one action each
    for (std::size_t k = 0; k < line.size(); ++k) {
      Robot& r = line[k];
      if (r.job < 0) continue;
      ++r.done;
      s.gantt.push_back({step, static_cast<int>(k), r.job, r.done, cost[static_cast<std::size_t>(r.job)]});
      if (--r.left > 0) continue;
      const int v = r.job;
      complete[static_cast<std::size_t>(v)] = 1;
      r.job = -1;
      if (const int p = parent[static_cast<std::size_t>(v)]; p >= 0) {
        ++done_children[static_cast<std::size_t>(p)];
        available_from[static_cast<std::size_t>(p)] = std::max(available_from[static_cast<std::size_t>(p)], step + 1);
      }
    }
    s.makespan = step;
  }
  return s;
}

std::vector<int> line_makespans(const JobTree& tree, int robots) {
  std::vector<int> makespans;
  for (int r = 1; r <= robots; ++r) makespans.push_back(simulate_line(tree, r).makespan);
  return makespans;
}

int critical_path(const JobTree& tree) {
  const std::size_t n = tree.children.size();
  if (n == 0) return 0;
  // children have higher indices than their parents in a plan's tree, but a hand-made one need not:
  // an explicit post-order
  std::vector<int> longest(n, 0);
  std::vector<std::pair<int, bool>> stack{{0, false}};
  std::vector<char> seen(n, 0);
  while (!stack.empty()) {
    auto [v, expanded] = stack.back();
    stack.pop_back();
    const auto& kids = tree.children[static_cast<std::size_t>(v)];
    if (!expanded) {
      BP_CHECK(!seen[static_cast<std::size_t>(v)], input, "the tree is malformed at node " << v);
      seen[static_cast<std::size_t>(v)] = 1;
      stack.push_back({v, true});
      for (int c : kids) {
        BP_CHECK(c >= 0 && static_cast<std::size_t>(c) < n, input, "the tree is malformed at node " << c);
        stack.push_back({c, false});
      }
      continue;
    }
    int below = 0;
    for (int c : kids) below = std::max(below, longest[static_cast<std::size_t>(c)]);
    longest[static_cast<std::size_t>(v)] = below + (kids.empty() ? 0 : static_cast<int>(kids.size()) - 1);
  }
  return longest[0];
}

int makespan_lower_bound(std::size_t parts, int robots) {
  BP_CHECK(robots >= 1, usage, "the line needs at least one robot, not " << robots);
  if (parts <= 1) return 0;
  const auto joins = static_cast<long long>(parts) - 1;
  int log2_parts = 0;
  while ((std::size_t{1} << log2_parts) < parts) ++log2_parts;
  // the smallest T whose steps hold every join, less what the last steps cannot use: j steps before
  // the end at most 2^j jobs run
  long long room = 0;  // joins that fit in T steps
  for (long long T = 1;; ++T) {
    const long long j = T - 1;
    room += j < 62 ? std::min<long long>(robots, 1LL << j) : robots;
    if (T >= log2_parts && room >= joins) return static_cast<int>(T);
  }
}

}  // namespace blockplan
