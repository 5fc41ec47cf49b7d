#include "blockplan/blocking_groups.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "blockplan/removal.hpp"

namespace blockplan {
namespace {

/// Directions of the node's contacts, both senses, by contact area, after the six axes.
std::vector<Eigen::Vector3d> candidate_directions(const LiaisonGraph& graph, const std::vector<char>& in_node,
                                                  int max_directions) {
  std::vector<std::pair<double, Eigen::Vector3d>> weighted;
  for (const Contact& c : graph.contacts)
    if (in_node[c.a] && in_node[c.b])
      for (const ContactNormal& n : c.normals) {
        weighted.push_back({n.area, n.direction.normalized()});
        weighted.push_back({n.area, -n.direction.normalized()});
      }
  std::stable_sort(weighted.begin(), weighted.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < 3; ++k) out.push_back(Eigen::Vector3d::Unit(k)), out.push_back(-Eigen::Vector3d::Unit(k));
  const double near = std::cos(3 * M_PI / 180);
  for (const auto& entry : weighted) {
    const Eigen::Vector3d& d = entry.second;
    if (static_cast<int>(out.size()) >= max_directions) break;
    if (std::none_of(out.begin(), out.end(), [&](const Eigen::Vector3d& e) { return e.dot(d) > near; }))
      out.push_back(d);
  }
  return out;
}

/// Strongly connected components (Tarjan, iterative), numbered in the order they complete: a
/// component's successors complete before it.
std::vector<int> components(const std::vector<std::vector<int>>& edges, int& count) {
  const int n = static_cast<int>(edges.size());
  std::vector<int> index(n, -1), low(n, 0), comp(n, -1), stack;
  std::vector<char> on_stack(n, 0);
  int next = 0;
  count = 0;
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    std::vector<std::pair<int, std::size_t>> call{{root, 0}};
    index[root] = low[root] = next++;
    stack.push_back(root), on_stack[root] = 1;
    while (!call.empty()) {
      auto& [v, k] = call.back();
      if (k < edges[v].size()) {
        const int w = edges[v][k++];
        if (index[w] < 0) {
          index[w] = low[w] = next++;
          stack.push_back(w), on_stack[w] = 1;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back(), on_stack[w] = 0;
          comp[w] = count;
        } while (w != v);
        ++count;
      }
      const int done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    }
  }
  return comp;
}

}  // namespace

std::vector<std::size_t> parts_in_the_way(const LiaisonGraph& graph, const GeometryEngine& engine,
                                          const std::vector<std::size_t>& moving, const std::vector<char>& is_reference,
                                          const Eigen::Vector3d& d, double distance, double tolerance) {
  SweepRequest q;
  q.moving = moving;
  q.obstacle = is_reference;
  q.touching.assign(is_reference.size(), 0);
  std::vector<std::size_t> out;
  for (std::size_t p : moving)
    for (std::size_t k : graph.contacts_of[p]) {
      const Contact& c = graph.contacts[k];
      const std::size_t other = c.a == p ? c.b : c.a;
      if (!is_reference[other]) continue;
      q.touching[other] = 1;
      const double sense = c.b == p ? 1.0 : -1.0;  // normals point from a into b
      if (std::any_of(c.normals.begin(), c.normals.end(),
                      [&](const ContactNormal& m) { return sense * m.direction.dot(d) < -1e-3; }))
        out.push_back(other);
    }
  for (std::size_t p : out) q.obstacle[p] = 0;  // met at once: not swept
  q.direction = d;
  q.distance = distance;
  q.tolerance = tolerance;
  for (std::size_t p : engine.obstacles_met(q)) out.push_back(p);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<BlockingGroup> blocking_groups(const Assembly& assembly, const LiaisonGraph& graph,
                                           const GeometryEngine& engine, const std::vector<std::size_t>& parts,
                                           std::size_t base, const BlockingGroupOptions& options) {
  const std::size_t n = parts.size();
  std::vector<BlockingGroup> out;
  if (n < 3) return out;  // two parts: a set is a single part, which the planner has tried
  const double tol = options.tolerance > 0 ? options.tolerance : graph.distance_tolerance;
  std::vector<char> in_node(assembly.parts.size(), 0);
  std::vector<int> local(assembly.parts.size(), -1);
  for (std::size_t k = 0; k < n; ++k) in_node[parts[k]] = 1, local[parts[k]] = static_cast<int>(k);
  const Box3 node_box = bounds_of_parts(assembly, parts);
  std::map<std::vector<std::size_t>, std::size_t> seen;  // set → index in out

  for (const Eigen::Vector3d& d : candidate_directions(graph, in_node, options.max_directions)) {
    // blocked_by[i]: the parts that stop part i moving alone along d
    std::vector<std::vector<int>> blocked_by(n);
#pragma omp parallel for schedule(dynamic, 1) if (n > 1)
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii), p = parts[i];
      std::vector<char> others = in_node;
      others[p] = 0;
      // the engine's first look: settling each look exactly, as sweep() does, was 23 s of the
      // rc-car's 28 s of voxel planning (two threads; the same plan)
      for (std::size_t part : parts_in_the_way(graph, engine, {p}, others, d,
                                               clearing_distance(assembly.parts[p].mass.bounds, node_box, d), tol))
        blocked_by[i].push_back(local[part]);
      std::sort(blocked_by[i].begin(), blocked_by[i].end());
    }
    int count = 0;
    const std::vector<int> comp = components(blocked_by, count);
    // a component's closure: itself and every component it reaches; components complete after
    // their successors, so one pass in completion order has each successor's closure ready
    std::vector<std::vector<char>> closure(static_cast<std::size_t>(count), std::vector<char>(n, 0));
    std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < n; ++i) members[static_cast<std::size_t>(comp[i])].push_back(i);
    for (int c = 0; c < count; ++c) {
      auto& mine = closure[static_cast<std::size_t>(c)];
      for (std::size_t i : members[static_cast<std::size_t>(c)]) {
        mine[i] = 1;
        for (int j : blocked_by[i])
          if (comp[static_cast<std::size_t>(j)] != c) {
            const auto& theirs = closure[static_cast<std::size_t>(comp[static_cast<std::size_t>(j)])];
            for (std::size_t k = 0; k < n; ++k) mine[k] = mine[k] || theirs[k];
          }
      }
      std::vector<std::size_t> set;
      for (std::size_t k = 0; k < n; ++k)
        if (mine[k]) set.push_back(parts[k]);
      if (mine[static_cast<std::size_t>(local[base])] || set.size() == n) continue;
      std::sort(set.begin(), set.end());
      if (seen.count(set)) continue;
      seen[set] = out.size();
      out.push_back({set, d});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const BlockingGroup& x, const BlockingGroup& y) { return x.parts.size() < y.parts.size(); });
  return out;
}

}  // namespace blockplan
