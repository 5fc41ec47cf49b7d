#include "growth.hpp"

#include <algorithm>
#include <queue>
#include <sstream>

#include "blockplan/freedom.hpp"
#include "blockplan/text.hpp"

namespace blockplan::detail {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

/// Whether S's contacts with the rest of the node (flags `in_w`; S itself is skipped) leave it no
/// direction.
bool locked(const LiaisonGraph& graph, const std::vector<std::size_t>& S, const std::vector<char>& in_w) {
  const std::vector<Eigen::Vector3d> normals = constraint_normals(graph, S, in_w);
  if (normals.empty()) return false;
  return freedom_type(normals) == FreedomType::locked;
}

}  // namespace

std::vector<std::vector<std::size_t>> grow_sets(const GrowthRequest& r) {
  const Assembly& a = *r.assembly;
  const LiaisonGraph& graph = *r.graph;
  const NodeDig& dig = *r.dig;
  auto names = [&](const std::vector<std::size_t>& parts) { return part_set_text(a, parts, 8); };
  std::vector<char> in_w(a.parts.size(), 0), assigned(a.parts.size(), 0);
  for (std::size_t p : r.parts) in_w[p] = 1;
  assigned[r.base] = 1;
  // the neighbours of p in the node, through p's own contacts
  auto neighbours = [&](std::size_t p) {
    std::vector<std::size_t> out;
    for (std::size_t k : graph.contacts_of[p]) {
      const Contact& c = graph.contacts[k];
      const std::size_t other = c.a == p ? c.b : c.a;
      if (in_w[other]) out.push_back(other);
    }
    return out;
  };

  std::vector<std::vector<std::size_t>> sets;
  // "parts that have neither been evaluated nor assigned to another subassembly": a part evaluated
  // for one nucleus is not evaluated for a later one
  std::vector<char> evaluated(a.parts.size(), 0);
  for (std::size_t nucleus : r.nuclei) {
    if (assigned[nucleus]) continue;
    std::vector<std::size_t> S{nucleus};
    assigned[nucleus] = 1;
    evaluated[nucleus] = 1;
    // "sorted by the degree to which each blocks the nucleus part": w_nj, fixed when enqueued; then by
    // index
    using Entry = std::pair<double, std::size_t>;
    auto later = [](const Entry& x, const Entry& y) {
      return x.first != y.first ? x.first < y.first : x.second > y.second;
    };
    std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
    auto enqueue_neighbours = [&](std::size_t of) {
      for (std::size_t j : neighbours(of))
        if (!assigned[j] && !evaluated[j]) queue.push({dig.w(nucleus, j), j});
    };
    enqueue_neighbours(nucleus);
    bool is_locked = locked(graph, S, in_w);
    double tau = dig.tau(S);
    while (!queue.empty()) {
      const std::size_t p = queue.top().second;
      queue.pop();
      if (assigned[p] || evaluated[p]) continue;
      evaluated[p] = 1;
      std::vector<std::size_t> grown = S;
      grown.push_back(p);
      const bool grown_locked = locked(graph, grown, in_w);
      double grown_tau = dig.tau(grown);
      bool accept;
      const char* why;
      if (is_locked && !grown_locked) accept = true, why = "frees the locked set";
      else if (!is_locked && grown_locked) accept = false, why = "would lock the set";
      else if (grown_tau <= tau + 1e-12) accept = true, why = "τ does not rise";
      else accept = false, why = "τ rises";
      if (r.explain) {
        std::ostringstream s;
        s << "  grow " << names(S) << " + " << a.parts[p].name << ": τ " << tau << " → " << grown_tau
          << (is_locked ? " (locked)" : "") << (grown_locked ? " (locked after)" : "") << ", "
          << (accept ? "accept" : "reject") << ": " << why;
        r.explain(s.str());
      }
      std::size_t partner = kNone;
      if (!accept && r.lookahead && grown_tau > tau + 1e-12 && !grown_locked) {
        // one step further: p together with one of its own free neighbours, if that pair lowers τ
        double best_tau = tau + 1e-12;
        for (std::size_t q : neighbours(p)) {
          if (assigned[q] || q == p || std::find(S.begin(), S.end(), q) != S.end()) continue;
          std::vector<std::size_t> pair = grown;
          pair.push_back(q);
          const double pair_tau = dig.tau(pair);
          if (pair_tau <= best_tau && !locked(graph, pair, in_w) && (partner == kNone || pair_tau < best_tau))
            best_tau = pair_tau, partner = q;
        }
        if (partner != kNone) {
          grown.push_back(partner);
          grown_tau = dig.tau(grown);
          accept = true;
          if (r.explain)
            r.explain("    with " + a.parts[partner].name + " (lookahead): τ " + std::to_string(tau) + " → " +
                      std::to_string(grown_tau) + ", accept both");
        }
      }
      if (!accept) continue;
      S = std::move(grown);
      assigned[p] = 1;
      is_locked = false;
      tau = grown_tau;
      enqueue_neighbours(p);
      if (partner != kNone) assigned[partner] = evaluated[partner] = 1, enqueue_neighbours(partner);
      else is_locked = grown_locked;
    }
    std::sort(S.begin(), S.end());
    sets.push_back(std::move(S));
  }
  return sets;
}

}  // namespace blockplan::detail
