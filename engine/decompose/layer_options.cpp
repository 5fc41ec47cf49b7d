#include "layer_options.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include "blockplan/baselines.hpp"
#include "blockplan/part_set.hpp"
#include "growth.hpp"

namespace blockplan::detail {
namespace {

using Sets = std::vector<std::vector<std::size_t>>;

Sets largest_first(Sets sets) {
  std::stable_sort(sets.begin(), sets.end(), [](const auto& x, const auto& y) { return x.size() > y.size(); });
  return sets;
}

class Options {
 public:
  Options(LayerContext& ctx, const NodeState& node) : ctx_(ctx), node_(node) {}

  void add(const std::string& source, Layer layer) {
    if (layer.empty()) return;
    if (!seen_.insert(taken_sets(layer)).second) return;
    out_.push_back({source, std::move(layer)});
  }
  void add_sets(const std::string& source, const Sets& sets) {
    // generators often propose the same sets (a module's pieces, clusters and nuclei): validated once
    if (sets.empty() || !proposed_.insert(sets).second) return;
    add(source, ordered_layer(ctx_, node_, sets, empty_layer(node_)));
  }
  /// The largest connected piece of `members` alone, with what keeps it in (blockers(); not the
  /// base) added, until it leaves or kClosureSteps rounds. The closing probes sweep the most-free
  /// axis only (a set of hundreds of parts blocked in every direction would sweep them all); the
  /// closed set is then validated as any other.
  void add_closed(const std::string& source, const std::vector<std::size_t>& members) {
    std::vector<std::size_t> S = largest_first(connected_pieces(ctx_.graph, members)).front();
    for (int step = 0; step <= kClosureSteps; ++step) {
      RemovalQuery q;
      q.node = node_.id;
      q.moving = S;
      q.reference = without(node_.parts, S);
      q.gravity = node_.gravity;
      q.directions = 0;
      if (q.reference.empty()) return;
      const Removal r = ctx_.cache.check(q);
      if (r.removable() || step == kClosureSteps) return add_sets(source, {S});
      const std::vector<std::size_t> in_the_way = blockers(q, r);
      if (in_the_way.empty() || std::binary_search(in_the_way.begin(), in_the_way.end(), node_.base)) return;
      S = united(S, in_the_way);
    }
  }
  /// The base with `members`, leaving the rest of the node: where the base alone joins the node's
  /// other pieces (a lid and its screws), each half's largest piece is one part, and this is the
  /// even split. The rest may be many pieces; the search's bound counts them.
  void add_hub(const std::string& source, const std::vector<std::size_t>& members) {
    const std::vector<std::size_t> S = united(members, {node_.base});
    if (connected_pieces(ctx_.graph, S).size() != 1) return;
    add(source, lone_set_layer(ctx_, node_, S));
  }
  std::vector<LayerOption> take() { return std::move(out_); }
  const std::vector<LayerOption>& so_far() const { return out_; }

 private:
  /// What keeps `q.moving` from being lifted out, sorted: the parts of the rest whose contacts
  /// forbid lifting it, every part its lift meets (not only the first), and the piece its leaving
  /// would make fall; failing those (a set that leaves sideways), the part the check names. Half of
  /// a grid of modules is held by a bridge over each module on the cut and leaves the bridges of the
  /// other half lying on nothing: one part per step closed 6 of them, and the 6,000-part grid was
  /// split a module at a time, 1,500 nodes of thousands of parts.
  std::vector<std::size_t> blockers(const RemovalQuery& q, const Removal& r) const {
    const Assembly& a = ctx_.assembly;
    const Eigen::Vector3d up = -node_.gravity;
    std::vector<char> is_reference(a.parts.size(), 0);
    for (std::size_t p : q.reference) is_reference[p] = 1;
    std::vector<std::size_t> out = parts_in_the_way(
        ctx_.graph, ctx_.cache.engine(), q.moving, is_reference, up,
        clearing_distance(bounds_of_parts(a, q.moving), bounds_of_parts(a, q.reference), up), ctx_.tolerance);
    if (r.verdict == RemovalVerdict::unstable) out = united(out, r.falling);
    if (out.empty() && r.blocking_part >= 0 &&
        (r.verdict == RemovalVerdict::blocked || r.verdict == RemovalVerdict::locked))
      out.push_back(static_cast<std::size_t>(r.blocking_part));
    return out;
  }

  LayerContext& ctx_;
  const NodeState& node_;
  std::set<Sets> seen_;      ///< the sets of the layers kept
  std::set<Sets> proposed_;  ///< the sets validated, as proposed
  std::vector<LayerOption> out_;
};

/// `parts` cut by a plane across `axis` between two centroids, as near the middle as the centroids
/// allow (parts whose centroids lie within `tolerance` of each other stay on one side): the two
/// sides, or nothing when every centroid is at one place.
std::optional<std::pair<Sets::value_type, Sets::value_type>> sliced(const Assembly& a, std::vector<std::size_t> parts,
                                                                    int axis, double tolerance) {
  auto at = [&](std::size_t p) { return a.parts[p].mass.centroid[axis]; };
  std::stable_sort(parts.begin(), parts.end(), [&](std::size_t x, std::size_t y) { return at(x) < at(y); });
  std::size_t cut = 0;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (at(parts[i]) - at(parts[i - 1]) <= tolerance) continue;
    const auto off = [&](std::size_t k) { return k > parts.size() / 2 ? 2 * k - parts.size() : parts.size() - 2 * k; };
    if (cut == 0 || off(i) < off(cut)) cut = i;
  }
  if (cut == 0) return std::nullopt;
  std::vector<std::size_t> low(parts.begin(), parts.begin() + static_cast<std::ptrdiff_t>(cut));
  std::vector<std::size_t> high(parts.begin() + static_cast<std::ptrdiff_t>(cut), parts.end());
  std::sort(low.begin(), low.end());
  std::sort(high.begin(), high.end());
  return std::make_pair(std::move(low), std::move(high));
}

/// Two-means clusters of `parts` (cluster[i] for parts[i]) with each of its `pieces` of which a
/// tenth or less lies in one cluster moved whole into the other: units side by side are halved
/// whole, not cut where a part of one (a long screw) lies nearer the other's centre. Larger
/// minorities stay (on a grid of bridged modules, moving those made the halves uneven); so do the
/// clusters where that would leave one empty.
std::vector<int> whole_pieces(const Sets& pieces, const std::vector<std::size_t>& parts,
                              const std::vector<int>& cluster) {
  std::vector<int> whole = cluster;
  for (const std::vector<std::size_t>& piece : pieces) {
    std::vector<std::size_t> at;  // the piece's places in `parts` (both sorted)
    int votes[2] = {0, 0};
    for (std::size_t p : piece) {
      at.push_back(static_cast<std::size_t>(std::lower_bound(parts.begin(), parts.end(), p) - parts.begin()));
      ++votes[cluster[at.back()]];
    }
    const int to = votes[1] > votes[0] ? 1 : 0;
    if (10 * votes[1 - to] > static_cast<int>(piece.size())) continue;
    for (std::size_t i : at) whole[i] = to;
  }
  // one piece, or every piece moved one way: the clusters as two-means found them
  const auto first = std::count(whole.begin(), whole.end(), 0);
  return first == 0 || first == static_cast<std::ptrdiff_t>(whole.size()) ? cluster : whole;
}

/// The node's non-base parts in two by their centroids (two-means, each piece nine tenths in one
/// cluster wholly in it), or nothing when they do not fall in two.
std::optional<std::pair<std::vector<std::size_t>, std::vector<std::size_t>>> halves_of(
    const Assembly& a, const std::vector<std::size_t>& others, const Sets& pieces) {
  if (others.size() < 2) return std::nullopt;
  std::vector<Eigen::Vector3d> centroids;
  for (std::size_t p : others) centroids.push_back(a.parts[p].mass.centroid);
  const std::vector<int> cluster = whole_pieces(pieces, others, kmeans(centroids, 2));
  std::pair<std::vector<std::size_t>, std::vector<std::size_t>> out;
  for (std::size_t i = 0; i < others.size(); ++i) (cluster[i] == 0 ? out.first : out.second).push_back(others[i]);
  if (out.first.empty() || out.second.empty()) return std::nullopt;
  return out;
}

}  // namespace

Sets taken_sets(const Layer& layer) {
  Sets out;
  for (const LayerRemoval& r : layer.removals) {
    std::vector<std::size_t> m = r.moving;
    std::sort(m.begin(), m.end());
    out.push_back(std::move(m));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<LayerOption> layer_options(LayerContext& ctx, const NodeState& node, const OptionInputs& in,
                                       OptionStage stage) {
  const Assembly& a = ctx.assembly;
  Options options(ctx, node);
  const std::vector<std::size_t> others = without(node.parts, {node.base});
  if (stage == OptionStage::even) {
    const Sets pieces = largest_first(connected_pieces(ctx.graph, others));
    if (const auto halves = halves_of(a, others, pieces))
      for (const std::vector<std::size_t>* half : {&halves->first, &halves->second})
        options.add_closed("halves", *half);
    options.add_sets("pieces", pieces);
  } else if (stage == OptionStage::hubs) {
    const Sets pieces = largest_first(connected_pieces(ctx.graph, others));
    if (pieces.size() >= 3)
      if (const auto halves = halves_of(a, others, pieces))
        for (const std::vector<std::size_t>* half : {&halves->first, &halves->second}) options.add_hub("hub", *half);
  } else if (stage == OptionStage::slices) {
    const double tolerance = 1e-6 * bounds_of_parts(a, node.parts).diagonal().norm();
    for (int axis = 0; axis < 3 && others.size() >= 2; ++axis)
      if (const auto sides = sliced(a, others, axis, tolerance))
        for (const std::vector<std::size_t>* side : {&sides->first, &sides->second}) options.add_closed("slice", *side);
  } else {
    options.add("paper", in.paper);
    if (in.dig && !in.nuclei.empty()) {
      GrowthRequest grow;
      grow.assembly = &a;
      grow.graph = &ctx.graph;
      grow.parts = node.parts;
      grow.base = node.base;
      grow.nuclei = in.nuclei;
      grow.dig = in.dig;
      grow.lookahead = !ctx.options.lookahead;
      grow.locks = in.locks;
      options.add(grow.lookahead ? "lookahead" : "no-lookahead",
                  candidate_layer(ctx, node, grow_sets(grow), empty_layer(node)));
    }
    options.add_sets("morato", morato_sets(a, ctx.graph, node.parts, node.base, node.gravity));
    options.add_sets("belhadj", belhadj_sets(a, ctx.graph, node.parts, node.base, ctx.options.weights));
  }
  // merged and largest from the options so far: copies, since adding grows the list
  const std::vector<LayerOption> found = options.so_far();
  for (const LayerOption& o : found) {
    if (o.layer.removals.size() < 2) continue;
    std::vector<std::size_t> all;
    const std::vector<std::size_t>* biggest = nullptr;
    for (const LayerRemoval& r : o.layer.removals) {
      all.insert(all.end(), r.moving.begin(), r.moving.end());
      if (!biggest || r.moving.size() > biggest->size()) biggest = &r.moving;
    }
    std::sort(all.begin(), all.end());
    if (connected_pieces(ctx.graph, all).size() == 1) options.add_sets("merged " + o.source, {all});
    if (biggest->size() >= 2) {
      std::vector<std::size_t> S = *biggest;
      std::sort(S.begin(), S.end());
      options.add_sets("largest " + o.source, {S});
    }
  }
  return options.take();
}

}  // namespace blockplan::detail
