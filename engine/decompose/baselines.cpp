#include "blockplan/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace blockplan {

std::vector<int> kmeans(const std::vector<Eigen::Vector3d>& points, int k, int max_iterations) {
  const int m = static_cast<int>(points.size());
  std::vector<int> cluster(static_cast<std::size_t>(m), 0);
  if (m == 0) return cluster;
  k = std::max(1, std::min(k, m));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= m;
  std::vector<Eigen::Vector3d> centres;
  int first = 0;
  for (int i = 1; i < m; ++i)
    if ((points[static_cast<std::size_t>(i)] - mean).squaredNorm() <
        (points[static_cast<std::size_t>(first)] - mean).squaredNorm())
      first = i;
  centres.push_back(points[static_cast<std::size_t>(first)]);
  std::vector<double> nearest(static_cast<std::size_t>(m), std::numeric_limits<double>::infinity());
  while (static_cast<int>(centres.size()) < k) {
    int far = -1;
    for (int i = 0; i < m; ++i) {
      auto& d = nearest[static_cast<std::size_t>(i)];
      d = std::min(d, (points[static_cast<std::size_t>(i)] - centres.back()).squaredNorm());
      if (far < 0 || d > nearest[static_cast<std::size_t>(far)]) far = i;
    }
    if (nearest[static_cast<std::size_t>(far)] == 0) break;  // fewer distinct points than k
    centres.push_back(points[static_cast<std::size_t>(far)]);
  }
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    bool moved = iteration == 0;
    for (int i = 0; i < m; ++i) {
      int best = 0;
      for (int c = 1; c < static_cast<int>(centres.size()); ++c)
        if ((points[static_cast<std::size_t>(i)] - centres[static_cast<std::size_t>(c)]).squaredNorm() <
            (points[static_cast<std::size_t>(i)] - centres[static_cast<std::size_t>(best)]).squaredNorm())
          best = c;
      if (cluster[static_cast<std::size_t>(i)] != best) cluster[static_cast<std::size_t>(i)] = best, moved = true;
    }
    if (!moved) break;
    std::vector<Eigen::Vector3d> sum(centres.size(), Eigen::Vector3d::Zero());
    std::vector<int> count(centres.size(), 0);
    for (int i = 0; i < m; ++i) {
      sum[static_cast<std::size_t>(cluster[static_cast<std::size_t>(i)])] += points[static_cast<std::size_t>(i)];
      ++count[static_cast<std::size_t>(cluster[static_cast<std::size_t>(i)])];
    }
    for (std::size_t c = 0; c < centres.size(); ++c)
      if (count[c] > 0) centres[c] = sum[c] / count[c];  // an emptied cluster keeps its centre
  }
  return cluster;
}

int morato_cluster_count(std::size_t m) { return std::max(1, static_cast<int>(std::ceil(std::sqrt(m / 2.0)))); }

std::vector<std::vector<std::size_t>> morato_sets(const Assembly& assembly, const LiaisonGraph& graph,
                                                  const std::vector<std::size_t>& parts, std::size_t base,
                                                  const Eigen::Vector3d& gravity) {
  std::vector<std::size_t> others;
  std::vector<Eigen::Vector3d> centroids;
  for (std::size_t p : parts)
    if (p != base) others.push_back(p), centroids.push_back(assembly.parts[p].mass.centroid);
  const std::vector<int> cluster = kmeans(centroids, morato_cluster_count(others.size()));
  const int k = others.empty() ? 0 : *std::max_element(cluster.begin(), cluster.end()) + 1;
  std::vector<std::vector<std::size_t>> sets;
  for (int c = 0; c < k; ++c) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < others.size(); ++i)
      if (cluster[i] == c) members.push_back(others[i]);
    for (auto& piece : connected_pieces(graph, members)) sets.push_back(std::move(piece));
  }
  auto top = [&](const std::vector<std::size_t>& set) {
    double h = -std::numeric_limits<double>::infinity();
    for (std::size_t p : set) h = std::max(h, (-assembly.parts[p].mesh.vertices * gravity).maxCoeff());
    return h;
  };
  std::stable_sort(sets.begin(), sets.end(), [&](const auto& a, const auto& b) {
    const double ta = top(a), tb = top(b);
    return ta != tb ? ta > tb : a.front() < b.front();
  });
  return sets;
}

std::vector<std::vector<std::size_t>> belhadj_sets(const Assembly& assembly, const LiaisonGraph& graph,
                                                   const std::vector<std::size_t>& parts, std::size_t base,
                                                   const FitnessWeights& weights) {
  const std::size_t n = assembly.parts.size();
  std::vector<char> in(n, 0), assigned(n, 0);
  for (std::size_t p : parts) in[p] = 1;
  assigned[base] = 1;
  std::vector<std::vector<std::pair<std::size_t, double>>> touching(n);  // (neighbour, contact area)
  for (const Contact& c : graph.contacts)
    if (in[c.a] && in[c.b]) touching[c.a].push_back({c.b, c.area}), touching[c.b].push_back({c.a, c.area});
  std::vector<std::vector<std::size_t>> sets;
  for (std::size_t nucleus : find_nuclei(assembly, graph, parts, base, weights)) {
    if (assigned[nucleus]) continue;
    std::vector<std::size_t> S{nucleus};
    // a part turned away may join later, once more of its neighbours are in the set
    std::vector<char> in_s(n, 0), queued(n, 0);
    in_s[nucleus] = assigned[nucleus] = 1;
    std::deque<std::size_t> queue;
    auto enqueue = [&](std::size_t of) {
      std::vector<std::size_t> next;
      for (const auto& [j, area] : touching[of])
        if (!assigned[j] && !queued[j]) next.push_back(j), queued[j] = 1;
      std::sort(next.begin(), next.end());
      queue.insert(queue.end(), next.begin(), next.end());
    };
    enqueue(nucleus);
    while (!queue.empty()) {
      const std::size_t p = queue.front();
      queue.pop_front();
      queued[p] = 0;
      double to_set = 0, to_rest = 0;
      for (const auto& [j, area] : touching[p]) (in_s[j] ? to_set : to_rest) += area;
      if (to_set <= to_rest) continue;
      S.push_back(p);
      in_s[p] = assigned[p] = 1;
      enqueue(p);
    }
    std::sort(S.begin(), S.end());
    sets.push_back(std::move(S));
  }
  return sets;
}

}  // namespace blockplan
