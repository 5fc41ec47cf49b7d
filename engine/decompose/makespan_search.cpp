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
    : source_(source), options_(options), explain_(std::move(explain)), names_(std::move(names)), budget_(8 * parts) {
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

const MakespanSearch::Solved& MakespanSearch::solve(const NodeState& node) {
  const Key key = key_of(node);
  if (auto it = solved_.find(key); it != solved_.end()) return it->second;
  ++counts_.nodes;
  const int bound = std::max(makespan_lower_bound(node.parts.size(), options_.robots), critical_path_bound(node.parts));
  const int width = counts_.expanded >= budget_ ? 1 : options_.width;
  std::optional<Solved> best;
  std::string best_source, runner_up_source;
  int runner_up = -1, expanded = 0;  // expanded: in all stages; the width applies to each
  std::size_t offered = 0, pruned = 0;
  std::set<std::vector<std::vector<std::size_t>>> seen;

  // solves the option's children and keeps it if its subtree finishes sooner (then with a
  // shorter critical path) than the best so far
  auto expand = [&](const LayerOption& option, const std::vector<NodeState>& children) {
    ++expanded;
    ++counts_.expanded;
    Solved candidate;
    candidate.layer = option.layer;
    for (const NodeState& child : children) {
      if (child.parts.size() > 1) solve(child);
      candidate.children.push_back(key_of(child));
    }
    std::tie(candidate.makespan, candidate.critical) = score(candidate.children);
    const bool better = !best || candidate.makespan < best->makespan ||
                        (candidate.makespan == best->makespan && candidate.critical < best->critical);
    if (better) {
      if (best) runner_up = best->makespan, runner_up_source = best_source;
      best = std::move(candidate);
      best_source = option.source;
    } else if (runner_up < 0 || candidate.makespan < runner_up) {
      runner_up = candidate.makespan, runner_up_source = option.source;
    }
  };
  // no option whose estimate is this can beat the best found
  auto hopeless = [&](int estimate) { return best && std::max(bound, estimate) >= best->makespan; };

  for (OptionStage stage : {OptionStage::even, OptionStage::methods}) {
    if (best && best->makespan <= bound) break;  // nothing can finish sooner
    struct Ranked {
      LayerOption option;
      int estimate;
      std::vector<NodeState> children;
    };
    std::vector<Ranked> ranked;
    for (LayerOption& o : source_.options(node, stage)) {
      if (!seen.insert(taken_sets(o.layer)).second) continue;
      Ranked r{std::move(o), 0, {}};
      r.children = source_.children(node, r.option.layer);
      int below = 0;
      for (const NodeState& c : r.children) below = std::max(below, critical_path_bound(c.parts));
      r.estimate = static_cast<int>(r.option.layer.removals.size()) + below;
      ranked.push_back(std::move(r));
    }
    offered += ranked.size();
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Ranked& x, const Ranked& y) { return x.estimate < y.estimate; });
    int expanded_here = 0;
    for (const Ranked& r : ranked) {
      if (hopeless(r.estimate)) {
        ++pruned;  // nor can the rest (sorted by estimate)
        continue;
      }
      if (expanded_here++ == width) break;
      expand(r.option, r.children);
    }
  }

  // a small node still short of its bound: two-way splits, each estimated from its parts alone and
  // validated only when its turn comes (most of a node's subsets do not leave)
  if (node.parts.size() <= kSplitsUpTo && (!best || best->makespan > bound)) {
    std::vector<std::pair<int, std::vector<std::size_t>>> splits;
    const std::size_t subsets = std::size_t{1} << node.parts.size();
    for (std::size_t mask = 1; mask + 1 < subsets; ++mask) {
      std::vector<std::size_t> S, rest;
      for (std::size_t k = 0; k < node.parts.size(); ++k) (mask >> k & 1 ? S : rest).push_back(node.parts[k]);
      if (!source_.connected(S) || seen.count({S})) continue;
      splits.push_back({1 + std::max(critical_path_bound(S), critical_path_bound(rest)), std::move(S)});
    }
    std::stable_sort(splits.begin(), splits.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    int validated = 0, expanded_here = 0;
    for (std::size_t k = 0; k < splits.size(); ++k) {
      if (hopeless(splits[k].first)) {
        pruned += splits.size() - k;
        break;
      }
      if (validated++ == kSplitsValidated || expanded_here == width) break;
      std::optional<Layer> layer = source_.split(node, splits[k].second);
      if (!layer) continue;
      ++offered;
      ++expanded_here;
      expand({"split", *layer}, source_.children(node, *layer));
    }
  }

  if (!best) source_.no_layer(node);
  counts_.pruned += pruned;
  if (explain_) {
    std::ostringstream s;
    s << "makespan " << names_(node.parts) << ": " << offered << " layers, " << expanded << " expanded, " << pruned
      << " pruned; " << best_source << " (" << best->layer.removals.size()
      << (best->layer.removals.size() == 1 ? " set" : " sets") << ") finishes in " << best->makespan << " on "
      << options_.robots << (options_.robots == 1 ? " robot" : " robots") << " (bound " << bound << "), critical path "
      << best->critical;
    if (runner_up >= 0)
      s << "; next " << runner_up_source << " " << runner_up << " (+" << runner_up - best->makespan << ")";
    say(s.str());
  }
  return solved_.emplace(key, std::move(*best)).first->second;
}

}  // namespace blockplan::detail
