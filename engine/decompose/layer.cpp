#include "layer.hpp"

#include <algorithm>
#include <sstream>

#include "blockplan/part_set.hpp"
#include "blockplan/pose_memo.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/text.hpp"

namespace blockplan::detail {
namespace {

std::string names(const Assembly& a, const std::vector<std::size_t>& parts) { return part_set_text(a, parts, 8); }

void say(const LayerContext& ctx, const std::string& line) {
  if (ctx.explain) ctx.explain(line);
}

/// One removal tried: accepted (with the reference it leaves), or refused (empty).
struct Attempt {
  std::optional<LayerRemoval> removal;
  std::vector<std::size_t> reference;
  bool stuck_in_every_pose = false;  ///< refused, and no other pose would take it (stuck_in_every_pose)
};

/// S leaving what is left of the layer, in `pose`.
Attempt attempt(LayerContext& ctx, const NodeState& node, const Layer& layer, const std::vector<std::size_t>& S,
                const Eigen::Vector3d& pose, std::optional<Eigen::Vector3d> turned_from = std::nullopt,
                bool hold_lone_part = false) {
  RemovalQuery q;
  q.node = node.id;
  q.moving = S;
  q.reference = without(layer.rest, S);
  q.gravity = pose;
  q.hold_lone_part = hold_lone_part;
  const Removal r = ctx.cache.check(q);
  Attempt out;
  if (ctx.explain) {
    const double tau = ctx.tau(S);
    RemovalRequest request;
    request.moving = S;
    request.reference = q.reference;
    request.gravity = pose;
    std::ostringstream s;
    s << "  validate (τ " << tau << "): " << describe(ctx.assembly, request, r);
    say(ctx, s.str());
  }
  if (!r.removable()) {
    out.stuck_in_every_pose = stuck_in_every_pose(r);
    return out;
  }
  LayerRemoval removal;
  removal.moving = S;
  removal.reference_size = q.reference.size();
  removal.held_part = r.held ? static_cast<int>(q.reference.front()) : -1;
  removal.tau = ctx.tau(S);  // (only where S leaves: τ of a large set reads all its rows)
  removal.removal = r;
  removal.gravity_before = turned_from.value_or(pose);
  removal.turned = turned_from.has_value();
  removal.pose = pose;
  removal.hold_lone_part = hold_lone_part;
  out.removal = std::move(removal);
  out.reference = std::move(q.reference);
  return out;
}

/// `parts` by rising key(p), equal keys in the order given.
template <class Key>
std::vector<std::size_t> by_rising(const std::vector<std::size_t>& parts, const Key& key) {
  std::vector<std::pair<double, std::size_t>> keyed;
  for (std::size_t p : parts) keyed.push_back({key(p), p});
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::size_t> out;
  for (const auto& entry : keyed) out.push_back(entry.second);
  return out;
}

/// The stable resting poses of `parts` other than `g`, the smallest turn from it first.
std::vector<Eigen::Vector3d> other_poses(const LayerContext& ctx, const std::vector<std::size_t>& parts,
                                         const Eigen::Vector3d& g) {
  std::vector<RestingPose> poses = resting_poses(ctx.assembly, parts, ctx.tolerance, ctx.poses);
  std::stable_sort(poses.begin(), poses.end(),
                   [&](const RestingPose& x, const RestingPose& y) { return x.gravity.dot(g) > y.gravity.dot(g); });
  std::vector<Eigen::Vector3d> out;
  for (const RestingPose& pose : poses)
    if ((pose.gravity - g).norm() >= 1e-9) out.push_back(pose.gravity);
  return out;
}

/// PlanOptions::paper_strict: S leaving in the pose the layer is in, else in the first other stable
/// resting pose of what is left that lets it (the smallest turn first): the paper requires "a
/// stably-supported pose to exist for each step".
Attempt attempt_in_some_pose(LayerContext& ctx, const NodeState& node, const Layer& layer,
                             const std::vector<std::size_t>& S) {
  Attempt here = attempt(ctx, node, layer, S, layer.gravity);
  // the poses are not looked for where none could help (their hull is most of a refused split's cost)
  if (here.removal || here.stuck_in_every_pose) return here;
  for (const Eigen::Vector3d& pose : other_poses(ctx, layer.rest, layer.gravity)) {
    say(ctx, "  turned to rest on gravity " + direction_text(pose) + ":");
    if (Attempt turned = attempt(ctx, node, layer, S, pose, layer.gravity); turned.removal) return turned;
  }
  return here;
}

/// The layer with the accepted removal added: its reference is what is left, its pose the pose now.
Layer accepted(Layer layer, Attempt attempt) {
  layer.rest = std::move(attempt.reference);
  layer.gravity = attempt.removal->removal.gravity;
  layer.removals.push_back(std::move(*attempt.removal));
  return layer;
}

}  // namespace

Layer empty_layer(const NodeState& node) {
  Layer layer;
  layer.rest = node.parts;
  layer.gravity = node.gravity;
  return layer;
}

std::optional<Layer> confirmed_layer(LayerContext& ctx, const NodeState& node, const Layer& proposed) {
  Layer layer = empty_layer(node);
  for (const LayerRemoval& r : proposed.removals) {
    const std::optional<Eigen::Vector3d> turned_from =
        r.turned ? std::optional(r.gravity_before) : std::optional<Eigen::Vector3d>();
    Attempt a = attempt(ctx, node, layer, r.moving, r.pose, turned_from, r.hold_lone_part);
    // a removal turned another way leaves the rest in another pose than the proposal's next sets
    // were checked in
    if (!a.removal || (a.removal->removal.gravity - r.removal.gravity).norm() > 1e-12) return std::nullopt;
    a.removal->tau = r.tau;
    layer = accepted(std::move(layer), std::move(a));
  }
  return layer;
}

Layer candidate_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::vector<std::size_t>>& sets,
                      Layer layer) {
  const bool reduction = ctx.options.method == PlanMethod::blocking_reduction;
  if (!reduction) return ordered_layer(ctx, node, sets, std::move(layer));
  // each set with its τ_S, computed once; blocking reduction takes the paper's "removal actions with
  // the freest part access first" (equal τ in nucleus order), the baselines their own order
  std::vector<std::pair<double, const std::vector<std::size_t>*>> order;
  for (const auto& S : sets) order.push_back({ctx.tau(S), &S});
  std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [tau, set] : order) {
    const std::vector<std::size_t>& S = *set;
    if (tau > ctx.options.f_accept) {
      std::ostringstream s;
      s << "  skip " << names(ctx.assembly, S) << ": τ " << tau << " > f_accept " << ctx.options.f_accept;
      say(ctx, s.str());
      continue;
    }
    if (Attempt a = ctx.options.paper_strict ? attempt_in_some_pose(ctx, node, layer, S)
                                             : attempt(ctx, node, layer, S, layer.gravity);
        a.removal)
      layer = accepted(std::move(layer), std::move(a));
  }
  return layer;
}

Layer ordered_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::vector<std::size_t>>& sets,
                    Layer layer) {
  for (const auto& S : sets)
    if (Attempt a = attempt(ctx, node, layer, S, layer.gravity); a.removal)
      layer = accepted(std::move(layer), std::move(a));
  return layer;
}

Layer lone_set_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& S) {
  Layer layer = empty_layer(node);
  if (Attempt a = attempt_in_some_pose(ctx, node, layer, S); a.removal) return accepted(std::move(layer), std::move(a));
  if (node.parts.size() != 2 || !ctx.options.removal.check_stability ||
      ctx.options.removal.stability != StabilityRule::given)
    return layer;
  std::vector<Eigen::Vector3d> poses{node.gravity};
  for (const Eigen::Vector3d& pose : other_poses(ctx, node.parts, node.gravity)) poses.push_back(pose);
  for (std::size_t k = 0; k < poses.size(); ++k)
    if (Attempt a = attempt(ctx, node, layer, S, poses[k], k == 0 ? std::nullopt : std::optional(node.gravity), true);
        a.removal)
      return accepted(std::move(layer), std::move(a));
  return layer;
}

std::vector<std::size_t> singles_order(const LayerContext& ctx, const NodeState& node) {
  std::vector<std::size_t> singles =
      by_rising(without(node.parts, {node.base}), [&](std::size_t p) { return ctx.tau({p}); });
  singles.push_back(node.base);
  return singles;
}

Layer singles_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& singles, Layer layer) {
  say(ctx, "  no group leaves: trying single parts");
  for (std::size_t p : singles) {
    if (!layer.empty()) {
      // a further single joins the layer only if it could leave the whole node, so that the
      // layer's removals do not depend on each other's order (a precedence layer), and only in the
      // pose the layer began in
      if (p == node.base || (layer.gravity - node.gravity).norm() > 1e-12) break;
      RemovalQuery whole;
      whole.node = node.id;
      whole.moving = {p};
      whole.reference = without(node.parts, {p});
      whole.gravity = layer.gravity;
      if (!ctx.cache.check(whole).removable()) continue;
    }
    Attempt a = attempt(ctx, node, layer, {p}, layer.gravity);
    if (a.removal) layer = accepted(std::move(layer), std::move(a));
  }
  return layer;
}

Layer first_single_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& singles,
                         Layer layer) {
  say(ctx, "  no set leaves: trying single parts (one, the freest that leaves in some stable pose)");
  for (std::size_t p : singles) {
    if (p == node.base) continue;
    Attempt a = attempt_in_some_pose(ctx, node, layer, {p});
    if (a.removal) return accepted(std::move(layer), std::move(a));
  }
  return layer;
}

std::vector<BlockingGroup> node_blocking_groups(const LayerContext& ctx, const NodeState& node) {
  BlockingGroupOptions options;
  options.tolerance = ctx.tolerance;
  std::vector<BlockingGroup> groups =
      blocking_groups(ctx.assembly, ctx.graph, ctx.cache.engine(), node.parts, node.base, options);
  say(ctx, "  no single part leaves: " + std::to_string(groups.size()) + " sets of the directional blocking graphs");
  return groups;
}

Layer group_layer(LayerContext& ctx, const NodeState& node, const std::vector<BlockingGroup>& groups, Layer layer,
                  const Eigen::Vector3d& pose, std::optional<Eigen::Vector3d> turned_from) {
  for (std::size_t k = 0; k < std::min(groups.size(), kBlockingGroupsTried); ++k) {
    const BlockingGroup& group = groups[k];
    say(ctx, "  blocking graph along " + direction_text(group.direction) + ": " + names(ctx.assembly, group.parts));
    if (Attempt a = attempt(ctx, node, layer, group.parts, pose, turned_from); a.removal)
      return accepted(std::move(layer), std::move(a));
  }
  return layer;
}

Layer turned_layer(LayerContext& ctx, const NodeState& node, const std::vector<std::size_t>& singles,
                   const std::vector<BlockingGroup>& groups, Layer layer) {
  // in this pose every single removal leaves something that cannot stand (a plate held up by the one
  // post left in it): turn the node onto its other stable resting poses and try again
  const Eigen::Vector3d g = layer.gravity;
  for (const Eigen::Vector3d& pose : other_poses(ctx, node.parts, g)) {
    say(ctx, "  turning the subassembly to rest on gravity " + direction_text(pose));
    for (std::size_t p : singles)
      if (Attempt a = attempt(ctx, node, layer, {p}, pose, g); a.removal)
        return accepted(std::move(layer), std::move(a));
    if (Layer turned = group_layer(ctx, node, groups, layer, pose, g); !turned.empty()) return turned;
  }
  return layer;
}

Layer held_part_layer(LayerContext& ctx, const NodeState& node, Layer layer) {
  const Eigen::Vector3d g = layer.gravity;
  std::vector<Eigen::Vector3d> poses{g};
  for (const RestingPose& pose : resting_poses(ctx.assembly, node.parts, ctx.tolerance, ctx.poses))
    if ((pose.gravity - g).norm() > 1e-9) poses.push_back(pose.gravity);
  // the part to hold: the base first (what the rest is joined onto), then the others, the freest
  // rest first (equal τ in part order)
  std::vector<std::size_t> held{node.base};
  if (node.parts.size() <= kHeldPartsUpTo)
    for (std::size_t p :
         by_rising(without(node.parts, {node.base}), [&](std::size_t q) { return ctx.tau(without(node.parts, {q})); }))
      held.push_back(p);
  for (std::size_t k = 0; k < poses.size(); ++k)
    for (std::size_t p : held)
      if (Attempt a = attempt(ctx, node, layer, without(node.parts, {p}), poses[k],
                              k == 0 ? std::nullopt : std::optional(g), true);
          a.removal)
        return accepted(std::move(layer), std::move(a));
  return layer;
}

}  // namespace blockplan::detail
