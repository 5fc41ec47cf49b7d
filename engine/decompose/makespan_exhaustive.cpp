#include "makespan_exhaustive.hpp"

#include <algorithm>
#include <sstream>

#include "blockplan/error.hpp"

namespace blockplan::detail {
namespace {

/// Σ of profile[i] for i ≥ j, for every j.
std::vector<int> suffix_sums(const std::vector<int>& profile) {
  std::vector<int> s(profile.size(), 0);
  for (std::size_t j = profile.size(); j-- > 0;) s[j] = profile[j] + (j + 1 < profile.size() ? s[j + 1] : 0);
  return s;
}

/// Whether a subtree of profile `q` is at least as good as one of `p` wherever it ends up: no
/// deeper, and no more joins at or below any depth.
bool dominates(const std::vector<int>& q, const std::vector<int>& p) {
  if (q.size() > p.size()) return false;
  const std::vector<int> sq = suffix_sums(q), sp = suffix_sums(p);
  for (std::size_t j = 0; j < sq.size(); ++j)
    if (sq[j] > sp[j]) return false;
  return true;
}

}  // namespace

ExhaustiveSearch::ExhaustiveSearch(SplitSource& source, int robots, std::function<void(const std::string&)> explain,
                                   std::function<std::string(const std::vector<std::size_t>&)> names)
    : source_(source), robots_(robots), explain_(std::move(explain)), names_(std::move(names)) {
  BP_CHECK(robots_ >= 1, usage, "the makespan objective needs at least one robot, not " << robots_);
}

const ExhaustiveSearch::Node& ExhaustiveSearch::solve(const NodeState& node) {
  const NodeKey key = key_of(node);
  if (auto it = nodes_.find(key); it != nodes_.end()) return it->second;
  Node out;
  if (node.parts.size() == 1) {
    out.front.push_back(Entry{});
    return nodes_.emplace(key, std::move(out)).first->second;
  }
  // every proper subset leaving: the base's own too (S holding the base leaves the rest behind)
  const std::vector<std::size_t>& parts = node.parts;
  const std::size_t subsets = std::size_t{1} << parts.size();
  for (std::size_t mask = 1; mask + 1 < subsets; ++mask) {
    std::vector<std::size_t> S;
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (mask >> k & 1) S.push_back(parts[k]);
    if (!source_.connected(S)) continue;
    std::optional<Layer> layer = source_.split(node, S);
    ++splits_;
    if (!layer) continue;
    const std::vector<NodeState> children = source_.children(node, *layer);
    const Node& moved = solve(children[0]);
    const Node& rest = solve(children[1]);
    if (moved.front.empty() || rest.front.empty()) continue;  // a piece nothing takes apart
    const int split = static_cast<int>(out.splits.size());
    out.splits.push_back({*layer, key_of(children[0]), key_of(children[1])});
    for (std::size_t i = 0; i < moved.front.size(); ++i)
      for (std::size_t j = 0; j < rest.front.size(); ++j) {
        const std::vector<int>&a = moved.front[i].profile, &b = rest.front[j].profile;
        Entry e;
        e.profile.assign(1 + std::max(a.size(), b.size()), 0);
        e.profile[0] = 1;
        for (std::size_t d = 0; d < a.size(); ++d) e.profile[d + 1] += a[d];
        for (std::size_t d = 0; d < b.size(); ++d) e.profile[d + 1] += b[d];
        e.split = split;
        e.moved = static_cast<int>(i);
        e.rest = static_cast<int>(j);
        if (std::any_of(out.front.begin(), out.front.end(),
                        [&](const Entry& f) { return dominates(f.profile, e.profile); }))
          continue;
        out.front.erase(std::remove_if(out.front.begin(), out.front.end(),
                                       [&](const Entry& f) { return dominates(e.profile, f.profile); }),
                        out.front.end());
        out.front.push_back(std::move(e));
      }
  }
  return nodes_.emplace(key, std::move(out)).first->second;
}

JobTree ExhaustiveSearch::jobs(const NodeKey& key, int entry) const {
  JobTree t;
  struct Item {
    const NodeKey* key;
    int entry, id;
  };
  t.children.emplace_back();
  std::vector<Item> stack{{&key, entry, 0}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const Node& n = nodes_.at(*item.key);
    const Entry& e = n.front[static_cast<std::size_t>(item.entry)];
    if (e.split < 0) continue;
    const Split& s = n.splits[static_cast<std::size_t>(e.split)];
    for (const auto& [child, child_entry] : {std::pair{&s.moved, e.moved}, std::pair{&s.rest, e.rest}}) {
      const int id = static_cast<int>(t.children.size());
      t.children.emplace_back();
      t.children[static_cast<std::size_t>(item.id)].push_back(id);
      stack.push_back({child, child_entry, id});
    }
  }
  return t;
}

void ExhaustiveSearch::choose(const NodeKey& key, int entry) {
  const Node& n = nodes_.at(key);
  const Entry& e = n.front[static_cast<std::size_t>(entry)];
  if (e.split < 0) return;
  const Split& s = n.splits[static_cast<std::size_t>(e.split)];
  chosen_[key] = s.layer;
  choose(s.moved, e.moved);
  choose(s.rest, e.rest);
}

void ExhaustiveSearch::no_tree() {
  // the smallest subassembly that no split takes apart holds the knot: its stuck cores, as the
  // planner finds them
  const NodeKey* smallest = nullptr;
  for (const auto& [key, solved] : nodes_)
    if (solved.front.empty() && (!smallest || key.first.size() < smallest->first.size())) smallest = &key;
  if (smallest)
    source_.no_layer(source_.node(smallest->first, {smallest->second[0], smallest->second[1], smallest->second[2]}));
}

const Layer& ExhaustiveSearch::layer(const NodeState& node) {
  if (node.parts.size() <= 1) return leaf_;
  if (!searched_) {
    searched_ = true;
    BP_CHECK(node.parts.size() <= kExhaustiveUpTo, limit,
             "the exhaustive makespan search takes up to " << kExhaustiveUpTo << " parts (every connected subset of "
                                                           << "each subassembly is checked), not "
                                                           << node.parts.size());
    const Node& root = solve(node);
    if (root.front.empty()) no_tree();
    BP_CHECK(!root.front.empty(), infeasible,
             "no tree of two-way splits takes apart " << names_(node.parts)
                                                      << ": try the makespan objective without --exhaustive");
    int best = -1, best_makespan = 0;
    for (std::size_t k = 0; k < root.front.size(); ++k) {
      const int makespan = simulate_line(jobs(key_of(node), static_cast<int>(k)), robots_).makespan;
      if (best < 0 || makespan < best_makespan ||
          (makespan == best_makespan &&
           root.front[k].profile.size() < root.front[static_cast<std::size_t>(best)].profile.size()))
        best = static_cast<int>(k), best_makespan = makespan;
    }
    if (explain_) {
      std::ostringstream s;
      s << "exhaustive: " << nodes_.size() << " subassemblies, " << splits_ << " connected sets checked; "
        << root.front.size() << " trees on the root's front; the best finishes in " << best_makespan << " on "
        << robots_ << (robots_ == 1 ? " robot" : " robots");
      explain_(s.str());
    }
    choose(key_of(node), best);
  }
  auto it = chosen_.find(key_of(node));
  BP_CHECK(it != chosen_.end(), internal, "the exhaustive search has no layer for " << names_(node.parts));
  return it->second;
}

}  // namespace blockplan::detail
