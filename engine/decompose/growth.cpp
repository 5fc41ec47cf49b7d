#include "growth.hpp"

#include <algorithm>
#include <cstring>
#include <queue>
#include <sstream>

#include "blockplan/freedom.hpp"
#include "blockplan/text.hpp"

namespace blockplan::detail {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

/// Whether S's contacts with the rest of the node (flags `in_w`; S itself is skipped) leave it no
/// direction.
bool locked(const LiaisonGraph& graph, const std::vector<std::size_t>& S, const std::vector<char>& in_w,
            LockMemo* memo) {
  const std::vector<Eigen::Vector3d> normals = constraint_normals(graph, S, in_w);
  if (normals.empty()) return false;
  return locked_normals(normals, memo);
}

/// The growth of the sets of one node (grow_sets): what is assigned to a set and what has been
/// evaluated, across the nuclei.
class Growth {
 public:
  explicit Growth(const GrowthRequest& r)
      : r_(r),
        a_(*r.assembly),
        graph_(*r.graph),
        dig_(*r.dig),
        in_w_(a_.parts.size(), 0),
        assigned_(a_.parts.size(), 0),
        evaluated_(a_.parts.size(), 0) {
    for (std::size_t p : r.parts) in_w_[p] = 1;
    assigned_[r.base] = 1;
  }

  std::vector<std::vector<std::size_t>> run() {
    std::vector<std::vector<std::size_t>> sets;
    for (std::size_t nucleus : r_.nuclei)
      if (!assigned_[nucleus]) sets.push_back(grow(nucleus));
    return sets;
  }

 private:
  /// "sorted by the degree to which each blocks the nucleus part": w_nj, fixed when enqueued; then
  /// by index
  using Entry = std::pair<double, std::size_t>;
  struct Later {
    bool operator()(const Entry& x, const Entry& y) const {
      return x.first != y.first ? x.first < y.first : x.second > y.second;
    }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, Later>;

  /// The neighbours of p in the node, through p's own contacts.
  std::vector<std::size_t> neighbours(std::size_t p) const {
    std::vector<std::size_t> out;
    for (std::size_t k : graph_.contacts_of[p]) {
      const Contact& c = graph_.contacts[k];
      const std::size_t other = c.a == p ? c.b : c.a;
      if (in_w_[other]) out.push_back(other);
    }
    return out;
  }

  void enqueue_neighbours(std::size_t nucleus, std::size_t of, Queue& queue) const {
    for (std::size_t j : neighbours(of))
      if (!assigned_[j] && !evaluated_[j]) queue.push({dig_.w(nucleus, j), j});
  }

  /// The set the nucleus grows into. "Parts that have neither been evaluated nor assigned to
  /// another subassembly": a part evaluated for one nucleus is not evaluated for a later one.
  std::vector<std::size_t> grow(std::size_t nucleus) {
    std::vector<std::size_t> S{nucleus};
    assigned_[nucleus] = evaluated_[nucleus] = 1;
    Queue queue;
    enqueue_neighbours(nucleus, nucleus, queue);
    bool is_locked = locked(graph_, S, in_w_, r_.locks);
    double tau = dig_.tau(S);
    while (!queue.empty()) {
      const std::size_t p = queue.top().second;
      queue.pop();
      if (assigned_[p] || evaluated_[p]) continue;
      evaluated_[p] = 1;
      std::vector<std::size_t> grown = S;
      grown.push_back(p);
      const bool grown_locked = locked(graph_, grown, in_w_, r_.locks);
      double grown_tau = dig_.tau(grown);
      bool accept = decide(S, p, tau, grown_tau, is_locked, grown_locked);
      std::size_t partner = kNone;
      if (!accept && r_.lookahead && grown_tau > tau + 1e-12 && !grown_locked) {
        partner = lookahead_partner(S, p, grown, tau);
        if (partner != kNone) {
          grown.push_back(partner);
          grown_tau = dig_.tau(grown);
          accept = true;
          if (r_.explain)
            r_.explain("    with " + a_.parts[partner].name + " (lookahead): τ " + std::to_string(tau) + " → " +
                       std::to_string(grown_tau) + ", accept both");
        }
      }
      if (!accept) continue;
      S = std::move(grown);
      assigned_[p] = 1;
      is_locked = false;
      tau = grown_tau;
      enqueue_neighbours(nucleus, p, queue);
      if (partner != kNone) assigned_[partner] = evaluated_[partner] = 1, enqueue_neighbours(nucleus, partner, queue);
      else is_locked = grown_locked;
    }
    std::sort(S.begin(), S.end());
    return S;
  }

  /// Whether p joins S: when it frees a locked set, never when it would lock a free one, else when
  /// τ does not rise; explained as asked.
  bool decide(const std::vector<std::size_t>& S, std::size_t p, double tau, double grown_tau, bool is_locked,
              bool grown_locked) const {
    bool accept;
    const char* why;
    if (is_locked && !grown_locked) accept = true, why = "frees the locked set";
    else if (!is_locked && grown_locked) accept = false, why = "would lock the set";
    else if (grown_tau <= tau + 1e-12) accept = true, why = "τ does not rise";
    else accept = false, why = "τ rises";
    if (r_.explain) {
      std::ostringstream s;
      s << "  grow " << part_set_text(a_, S, 8) << " + " << a_.parts[p].name << ": τ " << tau << " → " << grown_tau
        << (is_locked ? " (locked)" : "") << (grown_locked ? " (locked after)" : "") << ", "
        << (accept ? "accept" : "reject") << ": " << why;
      r_.explain(s.str());
    }
    return accept;
  }

  /// One step further: p together with one of its own free neighbours, if that pair lowers τ (the
  /// lowest such, by index among equals), or kNone.
  std::size_t lookahead_partner(const std::vector<std::size_t>& S, std::size_t p, const std::vector<std::size_t>& grown,
                                double tau) const {
    std::size_t partner = kNone;
    double best_tau = tau + 1e-12;
    for (std::size_t q : neighbours(p)) {
      if (assigned_[q] || q == p || std::find(S.begin(), S.end(), q) != S.end()) continue;
      std::vector<std::size_t> pair = grown;
      pair.push_back(q);
      const double pair_tau = dig_.tau(pair);
      if (pair_tau <= best_tau && !locked(graph_, pair, in_w_, r_.locks) && (partner == kNone || pair_tau < best_tau))
        best_tau = pair_tau, partner = q;
    }
    return partner;
  }

  const GrowthRequest& r_;
  const Assembly& a_;
  const LiaisonGraph& graph_;
  const NodeDig& dig_;
  std::vector<char> in_w_, assigned_, evaluated_;
};

}  // namespace

bool LockMemo::locked(const std::vector<Eigen::Vector3d>& normals) {
  std::vector<std::uint64_t> key(3 * normals.size());
  for (std::size_t k = 0; k < normals.size(); ++k) std::memcpy(&key[3 * k], normals[k].data(), 3 * sizeof(double));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++asked_;
    if (const auto it = answers_.find(key); it != answers_.end()) {
      ++answered_;
      return it->second;
    }
  }
  const bool answer = freedom_type(normals) == FreedomType::locked;
  std::lock_guard<std::mutex> lock(mutex_);
  if (answers_.size() >= kMaxAnswers) answers_.clear();
  answers_.emplace(std::move(key), answer);
  return answer;
}

std::size_t LockMemo::asked() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return asked_;
}

std::size_t LockMemo::answered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return answered_;
}

bool locked_normals(const std::vector<Eigen::Vector3d>& normals, LockMemo* memo) {
  return memo ? memo->locked(normals) : freedom_type(normals) == FreedomType::locked;
}

std::vector<std::vector<std::size_t>> grow_sets(const GrowthRequest& r) { return Growth(r).run(); }

}  // namespace blockplan::detail
