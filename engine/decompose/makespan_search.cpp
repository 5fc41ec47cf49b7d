#include "makespan_search.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "blockplan/error.hpp"

namespace blockplan::detail {
namespace {

int ceil_log2(std::size_t m) {
  int k = 0;
  while ((std::size_t{1} << k) < m) ++k;
  return k;
}

/// Appends the subtree of `key` below node `at` of `jobs`.
void append_subtree(JobTree& jobs, int at, const NodeKey& key,
                    const std::function<const std::vector<NodeKey>*(const NodeKey&)>& children_of) {
  const std::vector<NodeKey>* kids = key.first.size() > 1 ? children_of(key) : nullptr;
  if (!kids) return;
  for (const NodeKey& child : *kids) {
    const int id = static_cast<int>(jobs.children.size());
    jobs.children.emplace_back();
    jobs.children[static_cast<std::size_t>(at)].push_back(id);
    append_subtree(jobs, id, child, children_of);
  }
}

}  // namespace

NodeKey key_of(const NodeState& node) { return {node.parts, {node.gravity.x(), node.gravity.y(), node.gravity.z()}}; }

MakespanSearch::MakespanSearch(SplitSource& source, const MakespanOptions& options, std::size_t parts,
                               std::function<void(const std::string&)> explain,
                               std::function<std::string(const std::vector<std::size_t>&)> names)
    : source_(source), options_(options), explain_(std::move(explain)), names_(std::move(names)), parts_(parts) {
  BP_CHECK(options_.robots >= 1, usage, "the makespan objective needs at least one robot, not " << options_.robots);
  BP_CHECK(options_.width >= 1, usage, "the makespan search needs a width of at least 1, not " << options_.width);
}

const Layer& MakespanSearch::layer(const NodeState& node) {
  if (node.parts.size() <= 1) return leaf_;
  return solve(node).layer;
}

int MakespanSearch::critical_path_bound(const std::vector<std::size_t>& parts) const {
  if (parts.size() <= 1) return 0;
  // every set that leaves is one connected piece, so each split leaves at most one piece fewer
  // behind: a node of p pieces has a chain of p − 1 joins
  return std::max(ceil_log2(parts.size()), static_cast<int>(source_.pieces(parts)) - 1);
}

std::pair<int, int> MakespanSearch::score(const std::vector<Key>& children) const {
  auto children_of = [this](const Key& k) -> const std::vector<Key>* {
    auto it = solved_.find(k);
    return it == solved_.end() ? nullptr : &it->second.children;
  };
  JobTree jobs;
  jobs.children.emplace_back();
  for (const Key& child : children) {
    const int id = static_cast<int>(jobs.children.size());
    jobs.children.emplace_back();
    jobs.children[0].push_back(id);
    append_subtree(jobs, id, child, children_of);
  }
  return {simulate_line(jobs, options_.robots).makespan, critical_path(jobs)};
}

/// The search of one node: the layers its stages offer, best estimate first, then (a small node
/// still short of its bound) its two-way splits; each expanded (its children solved) and kept if
/// its subtree finishes sooner, then with a shorter critical path, than the best so far.
class MakespanSearch::NodeSearch {
 public:
  NodeSearch(MakespanSearch& search, const NodeState& node)
      : search_(search),
        node_(node),
        bound_(std::max(makespan_lower_bound(node.parts.size(), search.options_.robots),
                        search.critical_path_bound(node.parts))),
        frugal_(search.counts_.expanded >= kExpansionBudget),
        width_(frugal_                          ? 1
               : node.parts.size() <= kWideUpTo ? std::max(search.options_.width, kSmallNodeWidth)
                                                : search.options_.width) {}

  std::optional<Solved> run() {
    for (OptionStage stage : {OptionStage::even, OptionStage::slices, OptionStage::hubs, OptionStage::methods}) {
      if (settled()) break;
      // slices where the even stage split nothing (its halves cut through interlocked cells), and
      // not in nodes small enough for every two-way split: elsewhere they bought no step and cost
      // a tenth of the pump's search
      if (stage == OptionStage::slices && (best_ || node_.parts.size() <= kSplitsUpTo)) continue;
      // hubs where the two-way splits are not tried: those try every set with the base already
      if (stage == OptionStage::hubs && node_.parts.size() <= kSplitsUpTo) continue;
      try_stage(stage);
    }
    if (node_.parts.size() <= kSplitsUpTo && !settled()) try_splits();
    if (!best_) search_.source_.no_layer(node_);
    search_.counts_.pruned += pruned_;
    if (search_.explain_) search_.say(explanation());
    return std::move(best_);
  }

 private:
  /// Nothing can finish sooner than the best so far, or not by more than 2% (the methods' layers
  /// of a node of many units do not beat an even split by one step, and cost most of the search).
  bool done() const { return best_ && best_->makespan <= bound_ + bound_ / 50; }
  /// Done, or past the budget with a layer found: then the first stage that gives a layer decides
  /// (two stages' subtrees at every node make the nodes solved grow with the square of the parts:
  /// a 300-brick wall took 12,380 nodes for a tree of 600).
  bool settled() const { return done() || (frugal_ && best_); }
  /// No option whose estimate is this can beat the best found.
  bool hopeless(int estimate) const { return best_ && std::max(bound_, estimate) >= best_->makespan; }

  void expand(const LayerOption& option, const std::vector<NodeState>& children) {
    ++expanded_;
    ++search_.counts_.expanded;
    Solved candidate;
    candidate.layer = option.layer;
    for (const NodeState& child : children) {
      if (child.parts.size() > 1) search_.solve(child);
      candidate.children.push_back(key_of(child));
    }
    std::tie(candidate.makespan, candidate.critical) = search_.score(candidate.children);
    const bool better = !best_ || candidate.makespan < best_->makespan ||
                        (candidate.makespan == best_->makespan && candidate.critical < best_->critical);
    if (better) {
      if (best_) runner_up_ = best_->makespan, runner_up_source_ = best_source_;
      best_ = std::move(candidate);
      best_source_ = option.source;
    } else if (runner_up_ < 0 || candidate.makespan < runner_up_) {
      runner_up_ = candidate.makespan, runner_up_source_ = option.source;
    }
  }

  /// The stage's layers not seen before, ranked by removals plus the children's bound, the first
  /// `width` that are not hopeless expanded.
  void try_stage(OptionStage stage) {
    struct Ranked {
      LayerOption option;
      int estimate;
    };
    std::vector<Ranked> ranked;
    for (LayerOption& o : search_.source_.options(node_, stage)) {
      if (!seen_.insert(taken_sets(o.layer)).second) continue;
      Ranked r{std::move(o), 0};
      // the children's parts are the sets and the rest; their poses (a resting pose each, a hull
      // to find) only if the option is expanded
      int below = search_.critical_path_bound(r.option.layer.rest);
      for (const LayerRemoval& removal : r.option.layer.removals) {
        std::vector<std::size_t> parts = removal.moving;
        std::sort(parts.begin(), parts.end());
        below = std::max(below, search_.critical_path_bound(parts));
      }
      r.estimate = static_cast<int>(r.option.layer.removals.size()) + below;
      ranked.push_back(std::move(r));
    }
    offered_ += ranked.size();
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Ranked& x, const Ranked& y) { return x.estimate < y.estimate; });
    int expanded_here = 0;
    for (const Ranked& r : ranked) {
      if (hopeless(r.estimate)) {
        ++pruned_;  // nor can the rest (sorted by estimate)
        continue;
      }
      // at the root the paper's own layer is expanded whatever its rank, so that the plan is not
      // worse than the paper's first layer with the best found below it (its many sets rank it
      // low: one join each)
      const bool paper = r.option.source == "paper" && node_.parts.size() == search_.parts_;
      if (!paper && expanded_here == width_) continue;
      if (!paper) ++expanded_here;
      expand(r.option, search_.source_.searched_children(node_, r.option.layer));
    }
  }

  /// Two-way splits, each estimated from its parts alone and validated only when its turn comes
  /// (most of a node's subsets do not leave).
  void try_splits() {
    std::vector<std::pair<int, std::vector<std::size_t>>> splits;
    const std::size_t subsets = std::size_t{1} << node_.parts.size();
    for (std::size_t mask = 1; mask + 1 < subsets; ++mask) {
      std::vector<std::size_t> S, rest;
      for (std::size_t k = 0; k < node_.parts.size(); ++k) (mask >> k & 1 ? S : rest).push_back(node_.parts[k]);
      if (!search_.source_.connected(S) || seen_.count({S})) continue;
      splits.push_back({1 + std::max(search_.critical_path_bound(S), search_.critical_path_bound(rest)), std::move(S)});
    }
    std::stable_sort(splits.begin(), splits.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    int validated = 0, expanded_here = 0;
    for (std::size_t k = 0; k < splits.size(); ++k) {
      if (hopeless(splits[k].first)) {
        pruned_ += splits.size() - k;
        break;
      }
      if (validated++ == kSplitsValidated || expanded_here == width_) break;
      std::optional<Layer> layer = search_.source_.split(node_, splits[k].second);
      if (!layer) continue;
      ++offered_;
      ++expanded_here;
      expand({"split", *layer}, search_.source_.searched_children(node_, *layer));
    }
  }

  std::string explanation() const {
    const int robots = search_.options_.robots;
    std::ostringstream s;
    s << "makespan " << search_.names_(node_.parts) << ": " << offered_ << " layers, " << expanded_ << " expanded, "
      << pruned_ << " pruned; " << best_source_ << " (" << best_->layer.removals.size()
      << (best_->layer.removals.size() == 1 ? " set" : " sets") << ") finishes in " << best_->makespan << " on "
      << robots << (robots == 1 ? " robot" : " robots") << " (bound " << bound_ << "), critical path "
      << best_->critical;
    if (runner_up_ >= 0)
      s << "; next " << runner_up_source_ << " " << runner_up_ << " (+" << runner_up_ - best_->makespan << ")";
    return s.str();
  }

  MakespanSearch& search_;
  const NodeState& node_;
  const int bound_;
  const bool frugal_;  ///< the search is past its budget of expansions
  const int width_;
  std::optional<Solved> best_;
  std::string best_source_, runner_up_source_;
  int runner_up_ = -1, expanded_ = 0;  ///< expanded: in all stages; the width applies to each
  std::size_t offered_ = 0, pruned_ = 0;
  std::set<std::vector<std::vector<std::size_t>>> seen_;
};

const MakespanSearch::Solved& MakespanSearch::solve(const NodeState& node) {
  const Key key = key_of(node);
  if (auto it = solved_.find(key); it != solved_.end()) return it->second;
  // every node, however large: a wall's halves are copies of one another too, and a key (four words
  // a part) costs less memory than the subtree solved again
  std::vector<std::int64_t> twin = source_.twin_key(node);
  if (!twin.empty() && !untwinned_.count(key))
    if (const auto it = twins_.find(twin); it != twins_.end() && solved_.count(it->second)) {
      ++counts_.adopted;
      if (explain_) say("makespan " + names_(node.parts) + ": a copy of " + names_(it->second.first) + ", moved");
      return adopt(key, it->second);
    }
  ++counts_.nodes;
  std::optional<Solved> best = NodeSearch(*this, node).run();
  if (!twin.empty()) twins_.emplace(std::move(twin), key);
  return solved_.emplace(key, std::move(*best)).first->second;
}

const MakespanSearch::Solved& MakespanSearch::adopt(const Key& target, const Key& twin) {
  const Solved& from = solved_.at(twin);
  std::map<std::size_t, std::size_t> renamed;
  for (std::size_t k = 0; k < twin.first.size(); ++k) renamed[twin.first[k]] = target.first[k];
  auto rename = [&](std::vector<std::size_t> parts, bool sorted) {
    for (std::size_t& p : parts) p = renamed.at(p);
    if (sorted) std::sort(parts.begin(), parts.end());
    return parts;
  };
  Solved out;
  out.layer = from.layer;
  for (LayerRemoval& r : out.layer.removals) {
    r.moving = rename(r.moving, false);
    // what the twin's check found rests on the twin's parts; the planner checks the layer again
    r.removal.depends_on.clear(), r.removal.falling.clear();
    r.removal.blocking_part = -1;
  }
  out.layer.rest = rename(out.layer.rest, true);
  for (const Key& child : from.children) {
    Key renamed_child{rename(child.first, true), child.second};
    // (a child forgotten since is solved on its own when it is reached)
    if (renamed_child.first.size() > 1 && !solved_.count(renamed_child) && solved_.count(child))
      adopt(renamed_child, child);
    out.children.push_back(std::move(renamed_child));
  }
  out.makespan = from.makespan, out.critical = from.critical;
  adopted_.insert(target);
  return solved_.emplace(target, std::move(out)).first->second;
}

void MakespanSearch::forget(const NodeState& node) {
  const Key key = key_of(node);
  solved_.erase(key);
  adopted_.erase(key);
  untwinned_.insert(key);
}

}  // namespace blockplan::detail
