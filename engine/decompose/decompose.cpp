#include "blockplan/decompose.hpp"

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <sstream>

#include "blockplan/baselines.hpp"
#include "blockplan/error.hpp"
#include "blockplan/part_set.hpp"
#include "blockplan/pose_memo.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/text.hpp"
#include "elapsed.hpp"
#include "fallback_stages.hpp"
#include "growth.hpp"
#include "layer.hpp"
#include "layer_options.hpp"
#include "makespan_exhaustive.hpp"
#include "makespan_search.hpp"
#include "node_dig.hpp"
#include "node_digs.hpp"
#include "removal_cache.hpp"
#include "repeated_pairs.hpp"
#include "stuck_cores.hpp"

namespace blockplan {
namespace {

using detail::Clock;
using detail::Layer;
using detail::NodeDig;
using detail::NodeState;
using detail::since;

/// `flag` set to `value` while it lives, then as it was.
class FlagScope {
 public:
  FlagScope(bool& flag, bool value) : flag_(flag), was_(flag) { flag_ = value; }
  FlagScope(const FlagScope&) = delete;
  FlagScope& operator=(const FlagScope&) = delete;
  ~FlagScope() { flag_ = was_; }

 private:
  bool& flag_;
  bool was_;
};

/// A set as the planner's messages name it: up to eight parts.
std::string names(const Assembly& a, const std::vector<std::size_t>& parts) { return part_set_text(a, parts, 8); }

/// Whether `parts` stand in pose `gravity`: every piece (strict), or the piece that holds the set's
/// base (the assembled state as the given: pieces held by what the export left out stay put).
bool stands(const Assembly& a, const LiaisonGraph& graph, const std::vector<std::size_t>& parts,
            const Eigen::Vector3d& gravity, double tol, StabilityRule rule) {
  const double floor = floor_height(a, parts, gravity);
  if (rule == StabilityRule::strict) return check_standing(a, graph, parts, gravity, floor, tol).stable;
  const std::size_t base = a.base_part(parts);
  for (const auto& piece : connected_pieces(graph, parts))
    if (std::find(piece.begin(), piece.end(), base) != piece.end())
      return support_on_floor(a, piece, gravity, floor, tol).stable;
  return false;
}

/// The pose a set is put down in after its removal: as it is if it stands so, else the stable
/// resting pose that turns it least.
Eigen::Vector3d rest_pose(const Assembly& a, const LiaisonGraph& graph, const std::vector<std::size_t>& parts,
                          const Eigen::Vector3d& gravity, double tol, StabilityRule rule, PoseMemo& memo) {
  if (stands(a, graph, parts, gravity, tol, rule)) return gravity;
  const std::vector<RestingPose> poses = resting_poses(a, parts, tol, &memo);
  const RestingPose* best = nullptr;
  for (const RestingPose& p : poses)
    if (!best || p.gravity.dot(gravity) > best->gravity.dot(gravity) + 1e-12) best = &p;
  return best ? best->gravity : gravity;
}

/// The options a plan runs with: PlanOptions::paper_strict sets what the paper fixes (every piece
/// standing, nothing held, each level's own DIG and checks) and refuses what it cannot combine with.
PlanOptions effective_options(PlanOptions o) {
  if (o.objective == PlanObjective::makespan) {
    BP_CHECK(!o.paper_strict, usage,
             "--objective makespan chooses among layers the paper does not make; it excludes "
             "--paper-strict");
    BP_CHECK(o.method == PlanMethod::blocking_reduction, usage,
             "--objective makespan takes every method's sets itself; it does not combine with --method "
                 << enum_name(o.method));
    BP_CHECK(o.makespan.robots >= 1, usage, "--robots must be at least 1, not " << o.makespan.robots);
    BP_CHECK(o.makespan.width >= 1, usage, "--width must be at least 1, not " << o.makespan.width);
  } else {
    BP_CHECK(!o.makespan.exhaustive, usage,
             "--exhaustive is a search of the makespan objective (--objective makespan)");
  }
  if (!o.paper_strict) return o;
  o.stuck = StuckRule::fail;
  BP_CHECK(o.method == PlanMethod::blocking_reduction, usage,
           "--paper-strict is the paper's blocking reduction; it does not apply to --method " << enum_name(o.method));
  BP_CHECK(!o.lookahead, usage, "--paper-strict grows sets by the paper's rule alone; it excludes --lookahead");
  o.removal.check_stability = true;
  o.removal.stability = StabilityRule::strict;
  o.removal.hold_lone_part = false;
  o.reuse_digs = o.reuse_verdicts = false;
  return o;
}

/// The tree, node by node in breadth-first order: each node's DIG, its candidate sets by the
/// method, its precedence layer (layer.hpp), recorded as children and steps. What it keeps between
/// nodes is what it builds (the plan) and what it remembers to save work (DIGs, verdicts).
class Planner : private detail::SplitSource {
 public:
  Planner(const Assembly& a, const LiaisonGraph& g, const GeometryEngine& e, const PlanOptions& o, SweepMemo* sweeps)
      : a_(a),
        graph_(g),
        engine_(e),
        o_(effective_options(o)),
        tol_(removal_tolerance(o_.removal, g, a)),
        cache_(
            a, g, e, o_.removal, {o_.reuse_verdicts, o_.objective == PlanObjective::makespan}, freedoms_, poses_,
            [this](std::size_t, int node) { report_check(node); }, sweeps),
        digs_(a, g, e, o_, freedoms_, o_.explain,
              [this](const NodeState& node) -> std::function<void(std::size_t, std::size_t)> {
                if (!o_.progress) return {};
                return [this, where = node_text(node.id)](std::size_t done, std::size_t total) {
                  report(where + ": DIG " + std::to_string(done) + "/" + std::to_string(total) + " rows");
                };
              }) {
    auto set_names = [this](const std::vector<std::size_t>& parts) { return names(a_, parts); };
    detail::SplitSource& source = *this;
    if (o_.objective == PlanObjective::makespan && o_.makespan.exhaustive)
      exhaustive_.emplace(source, o_.makespan.robots, o_.explain, set_names);
    else if (o_.objective == PlanObjective::makespan)
      search_.emplace(source, o_.makespan, a_.parts.size(), o_.explain, set_names);
    // the search weighs many layers per node and keeps one: it checks them with the engine's
    // proposals, and the layers it keeps are checked again through cache_ (decompose)
    if (search_ && engine_.proposing())
      proposals_.emplace(
          a_, graph_, *engine_.proposing(), o_.removal, detail::RemovalMemory{o_.reuse_verdicts, true}, freedoms_,
          poses_, [this](std::size_t, int node) { report_check(node); }, &cache_.sweeps());
  }

  Plan run() {
    const auto start = Clock::now();
    plan_.engine = engine_.kind();
    plan_.method = o_.paper_strict ? std::string(kPaperStrictMethod)
                   : exhaustive_   ? std::string(kMakespanExhaustiveMethod)
                   : search_       ? std::string(kMakespanMethod)
                                   : std::string(enum_name(o_.method));
    plan_.resolution = engine_.resolution();
    TreeNode root;
    for (std::size_t p = 0; p < a_.parts.size(); ++p) root.parts.push_back(p);
    root.gravity = rest_pose(a_, graph_, root.parts, a_.gravity, tol_, o_.removal.stability, poses_);
    plan_.nodes.push_back(root);
    if (o_.removal.check_stability && o_.removal.stability == StabilityRule::given) warn_unsupported(root);
    std::deque<int> queue;
    if (!root.leaf()) queue.push_back(0);  // one part alone is a plan of no steps
    report("");
    while (!queue.empty()) {
      const int id = queue.front();
      queue.pop_front();
      for (int child : decompose(id)) {
        if (!plan_.nodes[static_cast<std::size_t>(child)].leaf()) queue.push_back(child);
        else ++apart_;
      }
      report("");
    }
    if (!stuck_.empty()) throw_stuck();
    plan_.digs_per_level = digs_.take_records();
    plan_.digs = digs_.computed();
    plan_.validations = cache_.checks() + (proposals_ ? proposals_->checks() : 0);
    plan_.validations_reused = cache_.reused() + (proposals_ ? proposals_->reused() : 0);
    plan_.sweeps_remembered = cache_.sweeps_remembered();
    plan_.timings.total = since(start);
    return std::move(plan_);
  }

 private:
  /// The pieces that do not stand as assembled, each named once: the plan takes them as held where
  /// they are (StabilityRule::given).
  void warn_unsupported(const TreeNode& root) {
    const double floor = floor_height(a_, root.parts, root.gravity);
    for (const StandingCheck& f : falling_pieces(a_, graph_, root.parts, root.gravity, floor, tol_)) {
      const Part& first = a_.parts[f.falling.front()];
      std::ostringstream why;
      why << names(a_, f.falling) << " does not stand as assembled ("
          << (std::isfinite(f.support.margin)
                  ? "its centre of mass is " + length_text(-f.support.margin, a_) + " outside its support"
                  : std::string("it does not reach the floor"))
          << "): taken as held there (by fasteners left out of the export, glue or friction) until something is "
             "taken from under it; --stability strict refuses such a state";
      plan_.warnings.push_back(
          {a_.file_of(first), first.name, "unsupported", why.str(), {{"margin", f.support.margin}}});
    }
  }

  bool searching() const { return search_ || exhaustive_; }

  void say(const std::string& line) const {
    if (o_.explain) o_.explain(line);
  }

  /// Progress: parts standing alone (leaves) of all n — which only grows, and ends at n — and where
  /// in the node being split the work is.
  void report(const std::string& detail) const {
    if (o_.progress) o_.progress({"planning", apart_, a_.parts.size(), "parts apart", detail});
  }
  /// Progress before each removal check, counted over both caches (proposals' and plans').
  void report_check(int node) const {
    if (o_.progress)
      report(node_text(node) + ": validation, " +
             std::to_string(cache_.checks() + (proposals_ ? proposals_->checks() : 0)) + " checks so far");
  }
  std::string node_text(int id) const {
    if (id < 0) return "makespan search";  // a subassembly not in the tree (yet)
    return "node " + std::to_string(id) + " (" +
           std::to_string(plan_.nodes[static_cast<std::size_t>(id)].parts.size()) + " parts)";
  }

  /// The method's candidate sets for the node (stage 1 of layer.hpp).
  std::vector<std::vector<std::size_t>> candidate_sets(const NodeState& node, const std::vector<std::size_t>& nuclei,
                                                       const NodeDig* dig,
                                                       const std::function<void(const std::string&)>& explain) const {
    switch (o_.method) {
      case PlanMethod::blocking_reduction: {
        detail::GrowthRequest grow;
        grow.assembly = &a_;
        grow.graph = &graph_;
        grow.parts = node.parts;
        grow.base = node.base;
        grow.nuclei = nuclei;
        grow.dig = dig;
        grow.lookahead = o_.lookahead;
        grow.explain = explain;
        grow.locks = &locks_;
        return detail::grow_sets(grow);
      }
      case PlanMethod::morato:
        return morato_sets(a_, graph_, node.parts, node.base, node.gravity);
      case PlanMethod::belhadj:
        return belhadj_sets(a_, graph_, node.parts, node.base, o_.weights);
    }
    return {};
  }

  /// What the default planner's stages make of a node: its nuclei, DIG and layer (empty when
  /// nothing leaves).
  struct PaperLayer {
    std::vector<std::size_t> nuclei;
    std::optional<NodeDig> dig;
    Layer layer;
  };

  /// The default planner's layer of `node` (layer.hpp's stages), telling `explain` each decision.
  PaperLayer paper_layer(const NodeState& node, const std::function<void(const std::string&)>& explain) {
    PaperLayer out;
    const bool reduction = o_.method == PlanMethod::blocking_reduction;
    out.nuclei = o_.method == PlanMethod::morato ? std::vector<std::size_t>{}
                                                 : find_nuclei(a_, graph_, node.parts, node.base, o_.weights);
    if (explain) {
      std::ostringstream head;
      head << "node " << node.id << " " << names(a_, node.parts) << ": base " << a_.parts[node.base].name;
      if (!out.nuclei.empty()) head << ", nuclei " << names(a_, out.nuclei);
      explain(head.str());
    }

    auto t = Clock::now();
    if (reduction) out.dig = digs_.of(node, searching());
    plan_.timings.dig += since(t);

    t = Clock::now();
    if (o_.progress) report(node_text(node.id) + ": identification");
    const std::vector<std::vector<std::size_t>> sets =
        candidate_sets(node, out.nuclei, out.dig ? &*out.dig : nullptr, explain);
    plan_.timings.identify += since(t);

    t = Clock::now();
    detail::LayerContext ctx = context(out.dig ? &*out.dig : nullptr, explain);
    const Layer layer = detail::candidate_layer(ctx, node, sets, detail::empty_layer(node));
    out.layer = fallbacks_.run(ctx, node, layer);
    plan_.timings.validate += since(t);
    return out;
  }

  /// What the layer stages read at a node with DIG `dig` (none: τ 0): the checks of proposals
  /// while the makespan search weighs layers, else those of plans.
  detail::LayerContext context(const NodeDig* dig, std::function<void(const std::string&)> explain) {
    return detail::LayerContext{a_,
                                graph_,
                                engine_,
                                o_,
                                tol_,
                                proposals_ && !confirming_ ? *proposals_ : cache_,
                                [dig](const std::vector<std::size_t>& S) { return dig ? dig->tau(S) : 0.0; },
                                std::move(explain),
                                &poses_};
  }

  /// Splits node `id` into its precedence layer and remainder; returns the new children.
  std::vector<int> decompose(int id) {
    const TreeNode& tree_node = plan_.nodes[static_cast<std::size_t>(id)];
    NodeState n = node(tree_node.parts, tree_node.gravity);
    n.id = id;
    Layer layer;
    if (exhaustive_ || search_) {
      layer = exhaustive_ ? exhaustive_->layer(n) : searched_layer(n);
      digs_.place(n);
    } else {
      layer = paper_layer(n, o_.explain).layer;
    }
    if (layer.empty()) {
      // the rest of the tree is planned all the same, so that every stuck core is named at once
      note_stuck(n);
      return {};
    }
    return record(n, layer);
  }

  /// The makespan search's layer of `n`, checked again through cache_ when the search checked
  /// proposals or took it from a twin. One that does not hold (a free voxel sweep the exact engine
  /// finds blocked: the proposing engine then sweeps it exactly; a twin's that does not hold here)
  /// is searched for again, and after kProposalRounds tries with the checks of plans throughout.
  Layer searched_layer(const NodeState& n) {
    static constexpr int kProposalRounds = 3;
    for (int round = 1;; ++round) {
      std::optional<Layer> sure;
      {
        const FlagScope exact_search(confirming_, confirming_ || round > kProposalRounds);
        const Layer& proposed = search_->layer(n);
        if ((!proposals_ && !search_->adopted(n)) || proposed.empty()) return proposed;
        const FlagScope exact_checks(confirming_, true);
        const auto t = Clock::now();
        detail::LayerContext ctx = context(nullptr, nullptr);
        sure = detail::confirmed_layer(ctx, n, proposed);
        plan_.timings.validate += since(t);
      }
      if (sure) return std::move(*sure);
      say("node " + std::to_string(n.id) + " " + names(a_, n.parts) +
          ": the layer proposed does not hold when checked again; searching again" +
          (round >= kProposalRounds ? " with exact checks throughout" : ""));
      if (proposals_) proposals_->forget_answers();
      search_->forget(n);
    }
  }

  // detail::SplitSource, for the makespan searches
  NodeState node(std::vector<std::size_t> parts, const Eigen::Vector3d& gravity) const override {
    NodeState n;
    n.parts = std::move(parts);
    n.gravity = gravity;
    n.base = a_.base_part(n.parts);
    return n;
  }

  std::vector<detail::LayerOption> options(const NodeState& n, detail::OptionStage stage) override {
    if (o_.progress)
      report("makespan search: " + std::to_string(n.parts.size()) + " parts, " +
             std::to_string(search_ ? search_->counts().nodes : 0) + " subassemblies solved");
    // a split's checks turn the node over when a set can only leave through the floor, and that
    // needs the node's poses: found meanwhile on the memo's thread (a hull: most of the search's),
    // unless the run was given one thread (--threads 1 keeps to one core)
    if (stage == detail::OptionStage::even && omp_get_max_threads() > 1) poses_.prefetch(n.parts, tol_);
    detail::OptionInputs in;
    in.locks = &locks_;
    std::optional<NodeDig> dig;
    if (stage == detail::OptionStage::methods) {
      PaperLayer paper = paper_layer(n, nullptr);
      dig = std::move(paper.dig);
      in.nuclei = std::move(paper.nuclei);
      in.paper = std::move(paper.layer);
    } else {
      const auto t = Clock::now();
      dig = digs_.of(n, searching());
      plan_.timings.dig += since(t);
    }
    in.dig = dig ? &*dig : nullptr;
    const auto t = Clock::now();
    detail::LayerContext ctx = context(in.dig, nullptr);
    std::vector<detail::LayerOption> out = detail::layer_options(ctx, n, in, stage);
    plan_.timings.validate += since(t);
    return out;
  }

  [[noreturn]] void no_layer(const NodeState& n) override {
    note_stuck(n);
    throw_stuck();
  }

  std::optional<Layer> split(const NodeState& n, const std::vector<std::size_t>& moving) override {
    auto t = Clock::now();
    const NodeDig dig = digs_.of(n, searching());
    plan_.timings.dig += since(t);
    t = Clock::now();
    detail::LayerContext ctx = context(&dig, nullptr);
    Layer layer = detail::lone_set_layer(ctx, n, moving);
    plan_.timings.validate += since(t);
    if (layer.empty()) return std::nullopt;
    return layer;
  }

  std::vector<NodeState> children(const NodeState&, const Layer& layer) const override {
    return posed_children(layer, true);
  }

  std::vector<NodeState> searched_children(const NodeState&, const Layer& layer) const override {
    return posed_children(layer, false);
  }

  /// Each removed set in the pose it is put down in (a single part too if `lone_parts`, else in the
  /// pose it left in), then the remainder.
  std::vector<NodeState> posed_children(const Layer& layer, bool lone_parts) const {
    std::vector<NodeState> out;
    for (const detail::LayerRemoval& removal : layer.removals) {
      std::vector<std::size_t> parts = removal.moving;
      std::sort(parts.begin(), parts.end());
      const Eigen::Vector3d& left_in = removal.removal.gravity;
      const Eigen::Vector3d pose = parts.size() == 1 && !lone_parts
                                       ? left_in
                                       : rest_pose(a_, graph_, parts, left_in, tol_, o_.removal.stability, poses_);
      out.push_back(node(std::move(parts), pose));
    }
    out.push_back(node(layer.rest, layer.gravity));
    return out;
  }

  std::size_t pieces(const std::vector<std::size_t>& parts) const override {
    return connected_pieces(graph_, parts).size();
  }

  /// The pose, then per part its shape (shapes_) and its mesh's first vertex's offset from the first
  /// part's, rounded (to a millionth of a model unit, a billionth of the pose's components): copies
  /// a tiling wrote from the same files differ in their translations' last bits.
  std::vector<std::int64_t> twin_key(const NodeState& n) const override {
    std::vector<std::int64_t> key;
    auto add = [&key](double x, double scale) { key.push_back(std::llround(x * scale)); };
    for (int k = 0; k < 3; ++k) add(n.gravity[k], 1e9);
    const TriMesh& first = a_.parts[n.parts.front()].mesh;
    for (std::size_t p : n.parts) {
      const TriMesh& mesh = a_.parts[p].mesh;
      if (mesh.vertex_count() == 0) return {};
      key.push_back(static_cast<std::int64_t>(shapes_[p]));
      for (int k = 0; k < 3; ++k) add(mesh.vertices(0, k) - first.vertices(0, k), 1e6);
    }
    return key;
  }

  /// The stuck cores of `n`, a node no stage splits: each tested with the stages themselves, alone
  /// in the node's pose (stuck_cores.hpp).
  void note_stuck(const NodeState& n) {
    // the cores as plans' checks see them (a proposal's free sweep may free what does not leave)
    const FlagScope exact_checks(confirming_, true);
    say("node " + std::to_string(n.id) + " " + names(a_, n.parts) + ": nothing leaves it; looking for its stuck cores");
    auto stuck_alone = [&](const std::vector<std::size_t>& parts) {
      return paper_layer(node(parts, n.gravity), nullptr).layer.empty();
    };
    for (std::vector<std::size_t>& unit : detail::stuck_units(n.parts, graph_, stuck_alone)) {
      std::vector<Removal> verdicts;
      for (std::size_t p : unit) {
        detail::RemovalQuery q;
        q.node = n.id;
        q.moving = {p};
        q.reference = without(unit, {p});
        q.gravity = n.gravity;
        // as the layer's last stage asks (a lone part held while the other leaves; not under the
        // strict rule), so that the evidence does not hang on which checks the cache saw first
        q.hold_lone_part = true;
        verdicts.push_back(cache_.check(q));
      }
      StuckCore core;
      core.evidence = detail::stuck_evidence(a_, unit, verdicts, core.why);
      core.parts = std::move(unit);
      say("  stuck core " + detail::stuck_line(a_, core.parts, core.evidence));
      stuck_.push_back(std::move(core));
    }
  }

  /// StuckError with one line per core found (under 200 characters each).
  [[noreturn]] void throw_stuck() const {
    BP_CHECK(!stuck_.empty(), infeasible,
             "no tree the makespan search tries takes the assembly apart: try the makespan objective without "
             "--exhaustive, or the paper's");
    std::ostringstream message;
    for (const StuckCore& core : stuck_)
      message << (o_.paper_strict ? "by the paper's rules (--paper-strict), " : "")
              << detail::stuck_line(a_, core.parts, core.evidence) << "\n";
    message << stuck_.size() << (stuck_.size() == 1 ? " unit does" : " units do")
            << " not come apart by straight-line motion"
            << (o_.paper_strict ? "" : ": --stuck join (the default) plans each as one part, as --rigid would");
    throw StuckError(message.str(), stuck_);
  }

  /// The layer into the plan: a child and a step per removal, in order, then the remainder.
  std::vector<int> record(const NodeState& node, const Layer& layer) {
    const std::vector<NodeState> nodes = this->children(node, layer);  // each set in the pose it is put down in
    std::vector<int> children;
    for (const detail::LayerRemoval& removal : layer.removals) {
      const Removal& r = removal.removal;
      RemovalStep step;
      step.moving = removal.moving;
      step.reference_size = removal.reference_size;
      step.direction = r.direction;
      step.distance = r.distance;
      step.reoriented = r.reoriented || removal.turned;
      step.held = r.held;
      if (r.held) {
        const Part& held = a_.parts[static_cast<std::size_t>(removal.held_part)];
        plan_.warnings.push_back({a_.file_of(held),
                                  held.name,
                                  "held",
                                  "held while " + names(a_, removal.moving) +
                                      " leaves it: alone it does not stand in that pose (--stability strict refuses "
                                      "such a step)",
                                  {}});
      }
      step.gravity_before = removal.gravity_before;
      step.gravity = r.gravity;
      step.parent = node.id;
      TreeNode child;
      child.parts = nodes[children.size()].parts;
      child.parent = node.id;
      child.step = static_cast<int>(plan_.steps.size());
      child.tau = removal.tau;
      child.gravity = nodes[children.size()].gravity;
      plan_.nodes.push_back(child);
      step.node = static_cast<int>(plan_.nodes.size()) - 1;
      plan_.steps.push_back(step);
      children.push_back(step.node);
    }
    TreeNode remainder;
    remainder.parts = layer.rest;
    remainder.parent = node.id;
    remainder.remainder = true;
    remainder.gravity = layer.gravity;
    plan_.nodes.push_back(remainder);
    const int rid = static_cast<int>(plan_.nodes.size()) - 1;
    plan_.nodes[static_cast<std::size_t>(node.id)].children = children;
    plan_.nodes[static_cast<std::size_t>(node.id)].children.push_back(rid);
    children.push_back(rid);
    return children;
  }

  const Assembly& a_;
  const LiaisonGraph& graph_;
  const GeometryEngine& engine_;
  const PlanOptions o_;  ///< effective_options
  double tol_;
  FreedomMemo freedoms_;  ///< cones remembered for the DIGs and the checks
  /// per part the first part whose mesh is its mesh moved, as contact detection finds repeated
  /// pairs: the resting poses' copies, and twin_key's identity of the parts' shapes
  const std::vector<std::size_t> shapes_ = detail::same_shape_as(a_);
  mutable PoseMemo poses_{
      a_, shapes_};                 ///< resting poses remembered for the layers, checks and children (a cache: mutable)
  mutable detail::LockMemo locks_;  ///< the growth loop's lock tests (a cache: mutable)
  detail::RemovalCache cache_;      ///< verdicts remembered across nodes
  /// the makespan search's checks with GeometryEngine::proposing(), when the engine has one
  std::optional<detail::RemovalCache> proposals_;
  bool confirming_ = false;                       ///< the search checks with cache_ too (searched_layer, note_stuck)
  detail::FallbackStages fallbacks_{o_};          ///< the layer's stages after the candidates
  Plan plan_;                                     ///< what the planner builds
  detail::NodeDigs digs_;                         ///< every node's DIG, shared where the rows are the same
  std::optional<detail::MakespanSearch> search_;  ///< PlanObjective::makespan
  std::optional<detail::ExhaustiveSearch> exhaustive_;  ///< MakespanOptions::exhaustive
  std::size_t apart_ = 0;                               ///< parts standing alone so far, for progress
  std::vector<StuckCore> stuck_;                        ///< the cores of the nodes nothing splits
};

}  // namespace

Plan plan_blocking_reduction(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                             const PlanOptions& options, SweepMemo* sweeps) {
  return Planner(assembly, graph, engine, options, sweeps).run();
}

}  // namespace blockplan
