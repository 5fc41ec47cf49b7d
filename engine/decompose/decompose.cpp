#include "blockplan/decompose.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <sstream>

#include "blockplan/baselines.hpp"
#include "blockplan/blocking_groups.hpp"
#include "blockplan/error.hpp"
#include "blockplan/part_set.hpp"
#include "blockplan/report.hpp"
#include "blockplan/stability.hpp"
#include "elapsed.hpp"

namespace blockplan {
namespace {

using detail::Clock;
using detail::since;
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
/// Directional blocking graphs cost a sweep per part, direction and blocker, and each set found a
/// validation in each pose: nodes larger than this that nothing else splits are reported infeasible
/// rather than searched, and only the smallest sets are validated.
constexpr std::size_t kBlockingGroupsUpTo = 40;
constexpr std::size_t kBlockingGroupsTried = 24;
/// An infeasible node's message says why this many single parts stay, then counts the rest.
constexpr std::size_t kRefusalsNamed = 4;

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
                          const Eigen::Vector3d& gravity, double tol, StabilityRule rule) {
  if (stands(a, graph, parts, gravity, tol, rule)) return gravity;
  const std::vector<RestingPose> poses = resting_poses(a, parts, tol);
  const RestingPose* best = nullptr;
  for (const RestingPose& p : poses)
    if (!best || p.gravity.dot(gravity) > best->gravity.dot(gravity) + 1e-12) best = &p;
  return best ? best->gravity : gravity;
}

/// A level's DIG, shared by every node with the same base: a part's row depends only on its cone
/// (from contacts with the base) and on the whole scene, so a remainder that keeps its parent's
/// base reads the parent's rows and only ignores the columns of parts gone since.
struct SharedDig {
  std::size_t base = 0;
  Dig dig;
};

/// The DIG as one node sees it: columns of parts not in the node do not count.
class LevelDig {
 public:
  LevelDig(std::shared_ptr<const SharedDig> dig, const std::vector<std::size_t>& parts, std::size_t n)
      : dig_(std::move(dig)), present_(n, 0) {
    for (std::size_t p : parts) present_[p] = 1;
  }
  /// τ_S = Σ_{i∈S} Σ_{j in the node, j∉S} w_ij
  double tau(const std::vector<std::size_t>& S) const { return dig_->dig.tau(S, present_); }
  double tau(std::size_t i) const { return tau(std::vector<std::size_t>{i}); }
  /// How much j blocks the set S.
  double blocks(const std::vector<std::size_t>& S, std::size_t j) const {
    double total = 0;
    for (std::size_t i : S) total += dig_->dig.w(i, j);
    return total;
  }

 private:
  std::shared_ptr<const SharedDig> dig_;
  std::vector<char> present_;
};

class Planner {
 public:
  Planner(const Assembly& a, const LiaisonGraph& g, const GeometryEngine& e, const PlanOptions& o)
      : a_(a), graph_(g), engine_(e), o_(o), tol_(removal_tolerance(o.removal, g, a)) {}

  Plan run() {
    const auto start = Clock::now();
    plan_.engine = engine_.kind();
    plan_.method = method_name(o_.method);
    plan_.resolution = engine_.resolution();
    TreeNode root;
    for (std::size_t p = 0; p < a_.parts.size(); ++p) root.parts.push_back(p);
    root.gravity = rest_pose(a_, graph_, root.parts, a_.gravity, tol_, o_.removal.stability);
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

  void say(const std::string& line) const {
    if (o_.explain) o_.explain(line);
  }

  /// Progress: parts standing alone (leaves) of all n — which only grows, and ends at n — and where
  /// in the node being split the work is.
  void report(const std::string& detail) const {
    if (o_.progress) o_.progress({"planning", apart_, a_.parts.size(), "parts apart", detail});
  }
  std::string node_text(int id) const {
    return "node " + std::to_string(id) + " (" +
           std::to_string(plan_.nodes[static_cast<std::size_t>(id)].parts.size()) + " parts)";
  }

  bool locked(const std::vector<std::size_t>& S, const std::vector<char>& in_w) const {
    // the reference is the rest of the node: W's flags (constraint_normals skips S itself)
    const std::vector<Eigen::Vector3d> normals = constraint_normals(graph_, S, in_w);
    if (normals.empty()) return false;
    return freedom_type(normals) == FreedomType::locked;
  }

  /// The DIG of node `id`: its parent's when the base is the same, else computed afresh.
  LevelDig level_dig(int id, const std::vector<std::size_t>& W, std::size_t base) {
    const int parent = plan_.nodes[static_cast<std::size_t>(id)].parent;
    std::shared_ptr<const SharedDig> shared;
    if (parent >= 0 && digs_[static_cast<std::size_t>(parent)] &&
        digs_[static_cast<std::size_t>(parent)]->base == base) {
      shared = digs_[static_cast<std::size_t>(parent)];
      say("  DIG: the parent's rows (same base)");
    } else {
      DigOptions d;
      d.measure = o_.measure;
      d.directions = o_.directions;
      d.step = engine_.resolution();
      d.base_only = true;
      d.base = base;
      d.parts = W;
      d.memory_budget = o_.memory_budget;
      if (o_.progress)
        d.progress = [this, where = node_text(id)](std::size_t done, std::size_t total) {
          report(where + ": DIG " + std::to_string(done) + "/" + std::to_string(total) + " rows");
        };
      auto computed = std::make_shared<SharedDig>();
      computed->base = base;
      computed->dig = compute_dig(a_, graph_, engine_, d);
      const DigRecords keep = o_.record_digs != DigRecords::automatic ? o_.record_digs
                              : a_.parts.size() <= kDigRecordsUpTo    ? DigRecords::all
                                                                      : DigRecords::none;
      if (keep == DigRecords::all || (keep == DigRecords::root && id == 0)) {
        LevelDigRecord record;
        record.node = id;
        record.base = base;
        for (std::size_t i : W)
          for (const DigEntry& e : computed->dig.rows[i]) record.entries.emplace_back(i, e.part, e.w);
        plan_.digs_per_level.push_back(std::move(record));
      }
      shared = std::move(computed);
      ++plan_.digs;
    }
    if (digs_.size() < plan_.nodes.size()) digs_.resize(plan_.nodes.size());
    digs_[static_cast<std::size_t>(id)] = shared;
    return LevelDig(shared, W, a_.parts.size());
  }

  /// Splits node `id` into its precedence layer and remainder; returns the new children.
  std::vector<int> decompose(int id) {
    const std::vector<std::size_t> W = plan_.nodes[static_cast<std::size_t>(id)].parts;
    Eigen::Vector3d g = plan_.nodes[static_cast<std::size_t>(id)].gravity;
    const std::size_t base = a_.base_part(W);
    in_node_.assign(a_.parts.size(), 0);
    for (std::size_t p : W) in_node_[p] = 1;
    in_rest_ = in_node_;
    const bool reduction = o_.method == PlanMethod::blocking_reduction;
    const std::vector<std::size_t> nuclei =
        o_.method == PlanMethod::morato ? std::vector<std::size_t>{} : find_nuclei(a_, graph_, W, base, o_.weights);
    std::ostringstream head;
    head << "node " << id << " " << names(a_, W) << ": base " << a_.parts[base].name;
    if (!nuclei.empty()) head << ", nuclei " << names(a_, nuclei);
    say(head.str());

    auto t = Clock::now();
    std::optional<LevelDig> dig;
    if (reduction) dig = level_dig(id, W, base);
    plan_.timings.dig += since(t);

    t = Clock::now();
    if (o_.progress) report(node_text(id) + ": identification");
    const std::vector<std::vector<std::size_t>> sets = reduction ? grow_sets(W, base, nuclei, *dig)
                                                       : o_.method == PlanMethod::morato
                                                           ? morato_sets(a_, graph_, W, base, g)
                                                           : belhadj_sets(a_, graph_, W, base, o_.weights);
    plan_.timings.identify += since(t);
    auto tau_of = [&](const std::vector<std::size_t>& S) { return dig ? dig->tau(S) : 0.0; };

    // validate the sets worth trying, in turn, each against what is left of the node
    t = Clock::now();
    std::vector<std::size_t> rest = W;
    std::vector<int> children;
    std::vector<std::string> refusals;  // why each single part failed, for the message if nothing leaves
    for (const auto& S : sets) {
      const double tau = tau_of(S);
      if (reduction && tau > o_.f_accept) {
        std::ostringstream s;
        s << "  skip " << names(a_, S) << ": τ " << tau << " > f_accept " << o_.f_accept;
        say(s.str());
        continue;
      }
      if (const int child = try_remove(id, S, rest, g, tau); child >= 0) children.push_back(child);
    }
    if (children.empty()) {
      // No group leaves: single parts, least blocked first. Every one below the threshold that
      // leaves joins the layer (each against what the earlier ones left), as a group would; when
      // none does, the first of the others that leaves, and the base itself last (a base resting on
      // the others, like a motor on its bracket, comes off them rather than they off it).
      std::vector<std::size_t> singles = without(W, {base});
      std::vector<std::pair<double, std::size_t>> by_tau;
      for (std::size_t p : singles) by_tau.push_back({tau_of({p}), p});
      std::stable_sort(by_tau.begin(), by_tau.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (std::size_t k = 0; k < singles.size(); ++k) singles[k] = by_tau[k].second;
      singles.push_back(base);
      say("  no group leaves: trying single parts");
      for (std::size_t p : singles) {
        if (!children.empty()) {
          // a further single joins the layer only if it could leave the whole node, so that the
          // layer's removals do not depend on each other's order (a precedence layer), and only in the
          // pose the layer began in
          if (p == base || (g - plan_.nodes[static_cast<std::size_t>(id)].gravity).norm() > 1e-12) break;
          if (!removal_of(id, {p}, without(W, {p}), g, in_node_).removable()) continue;
        }
        if (const int child = try_remove(id, {p}, rest, g, tau_of({p})); child >= 0) children.push_back(child);
        else if (children.empty()) refusals.push_back(why_not_);
      }
      // Still nothing: parts locked alone may leave together. The closed sets of the directional
      // blocking graphs (blocking_groups.hpp), smallest first; the first that validates, in this
      // pose and, below, in each turned one.
      std::optional<std::vector<BlockingGroup>> groups;
      auto try_groups = [&](Eigen::Vector3d& pose, std::optional<Eigen::Vector3d> turned_from) {
        if (W.size() > kBlockingGroupsUpTo) {
          if (!groups)
            say("  no single part leaves; " + std::to_string(W.size()) +
                " parts are more than the blocking-graph search takes (" + std::to_string(kBlockingGroupsUpTo) + ")");
          groups.emplace();
          return -1;
        }
        if (!groups) {
          BlockingGroupOptions bgo;
          bgo.tolerance = tol_;
          groups = blocking_groups(a_, graph_, engine_, W, base, bgo);  // the same in every pose
          say("  no single part leaves: " + std::to_string(groups->size()) +
              " sets of the directional blocking graphs");
        }
        for (std::size_t k = 0; k < std::min(groups->size(), kBlockingGroupsTried); ++k) {
          const BlockingGroup& group = (*groups)[k];
          say("  blocking graph along " + direction_text(group.direction) + ": " + names(a_, group.parts));
          if (const int child = try_remove(id, group.parts, rest, pose, tau_of(group.parts), turned_from); child >= 0)
            return child;
        }
        return -1;
      };
      if (children.empty())
        if (const int child = try_groups(g, std::nullopt); child >= 0) children.push_back(child);
      // Still nothing: in this pose every single removal leaves something that cannot stand (a plate
      // held up by the one post left in it). Turn the subassembly onto its other stable resting poses,
      // the smallest turn first, and try the single parts again.
      if (children.empty()) {
        std::vector<RestingPose> poses = resting_poses(a_, W, tol_);
        std::stable_sort(poses.begin(), poses.end(), [&](const RestingPose& x, const RestingPose& y) {
          return x.gravity.dot(g) > y.gravity.dot(g);
        });
        for (const RestingPose& pose : poses) {
          if ((pose.gravity - g).norm() < 1e-9) continue;
          say("  turning the subassembly to rest on gravity " + direction_text(pose.gravity));
          for (std::size_t p : singles) {
            Eigen::Vector3d turned = pose.gravity;
            if (const int child = try_remove(id, {p}, rest, turned, tau_of({p}), g); child >= 0) {
              children.push_back(child);
              g = turned;
              break;
            }
          }
          if (children.empty()) {
            Eigen::Vector3d turned = pose.gravity;
            if (const int child = try_groups(turned, g); child >= 0) children.push_back(child), g = turned;
          }
          if (!children.empty()) break;
        }
      }
    }
    // The last resort, by the given rule: the one part left behind is held while the other leaves
    // (whoever joins the pair holds the first part anyway), in this pose, then in each other one.
    if (children.empty() && o_.removal.check_stability && o_.removal.stability == StabilityRule::given &&
        W.size() == 2) {
      hold_lone_part_ = true;
      std::vector<Eigen::Vector3d> poses{g};
      for (const RestingPose& pose : resting_poses(a_, W, tol_))
        if ((pose.gravity - g).norm() > 1e-9) poses.push_back(pose.gravity);
      for (std::size_t k = 0; k < poses.size() && children.empty(); ++k)
        for (std::size_t p : {W[0] == base ? W[1] : W[0], base}) {
          Eigen::Vector3d pose = poses[k];
          if (const int child = try_remove(id, {p}, rest, pose, tau_of({p}), k == 0 ? std::nullopt : std::optional(g));
              child >= 0) {
            children.push_back(child), g = pose;
            break;
          }
        }
      hold_lone_part_ = false;
    }
    plan_.timings.validate += since(t);
    if (children.empty()) {
      // why each single part stays, in the pose the node was in (what a user can act on)
      std::ostringstream why;
      for (std::size_t k = 0; k < refusals.size() && k < kRefusalsNamed; ++k) why << (k ? "; " : "") << refusals[k];
      if (refusals.size() > kRefusalsNamed) why << "; and " << refusals.size() - kRefusalsNamed << " more";
      BP_FAIL(infeasible, "cannot take apart "
                              << names(a_, W) << ": no part or group leaves it in any pose it rests in"
                              << (W.size() > kBlockingGroupsUpTo ? " (groups were searched up to " +
                                                                       std::to_string(kBlockingGroupsUpTo) + " parts)"
                                                                 : std::string())
                              << ": " << why.str());
    }
    TreeNode remainder;
    remainder.parts = rest;
    remainder.parent = id;
    remainder.remainder = true;
    remainder.gravity = g;
    plan_.nodes.push_back(remainder);
    const int rid = static_cast<int>(plan_.nodes.size()) - 1;
    plan_.nodes[static_cast<std::size_t>(id)].children = children;
    plan_.nodes[static_cast<std::size_t>(id)].children.push_back(rid);
    children.push_back(rid);
    return children;
  }

  /// Grows every nucleus not yet taken into a set (paper §III-D).
  std::vector<std::vector<std::size_t>> grow_sets(const std::vector<std::size_t>& W, std::size_t base,
                                                  const std::vector<std::size_t>& nuclei, const LevelDig& dig) {
    std::vector<char> in_w(a_.parts.size(), 0), assigned(a_.parts.size(), 0);
    for (std::size_t p : W) in_w[p] = 1;
    assigned[base] = 1;
    // the neighbours of p in the node, through p's own contacts
    auto neighbours = [&](std::size_t p) {
      std::vector<std::size_t> out;
      for (std::size_t k : graph_.contacts_of[p]) {
        const Contact& c = graph_.contacts[k];
        const std::size_t other = c.a == p ? c.b : c.a;
        if (in_w[other]) out.push_back(other);
      }
      return out;
    };

    std::vector<std::vector<std::size_t>> sets;
    std::vector<char> evaluated(a_.parts.size(), 0);
    std::vector<std::size_t> touched;
    for (std::size_t nucleus : nuclei) {
      if (assigned[nucleus]) continue;
      std::vector<std::size_t> S{nucleus};
      assigned[nucleus] = 1;
      // evaluated by this nucleus; cleared after it, entry by entry (not n per nucleus)
      for (std::size_t p : touched) evaluated[p] = 0;
      touched.clear();
      auto evaluate = [&](std::size_t p) { evaluated[p] = 1, touched.push_back(p); };
      evaluate(nucleus);
      // most blocking first (how much the candidate blocks the set when enqueued), then by index
      using Entry = std::pair<double, std::size_t>;
      auto later = [](const Entry& x, const Entry& y) {
        return x.first != y.first ? x.first < y.first : x.second > y.second;
      };
      std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
      auto enqueue_neighbours = [&](std::size_t of) {
        for (std::size_t j : neighbours(of))
          if (!assigned[j] && !evaluated[j]) {
            queue.push({dig.blocks(S, j), j});
          }
      };
      enqueue_neighbours(nucleus);
      bool is_locked = locked(S, in_w);
      double tau = dig.tau(S);
      while (!queue.empty()) {
        const std::size_t p = queue.top().second;
        queue.pop();
        if (assigned[p] || evaluated[p]) continue;
        evaluate(p);
        std::vector<std::size_t> grown = S;
        grown.push_back(p);
        const bool grown_locked = locked(grown, in_w);
        double grown_tau = dig.tau(grown);
        bool accept;
        const char* why;
        if (is_locked && !grown_locked) accept = true, why = "frees the locked set";
        else if (!is_locked && grown_locked) accept = false, why = "would lock the set";
        else if (grown_tau <= tau + 1e-12) accept = true, why = "τ does not rise";
        else accept = false, why = "τ rises";
        if (o_.explain) {
          std::ostringstream s;
          s << "  grow " << names(a_, S) << " + " << a_.parts[p].name << ": τ " << tau << " → " << grown_tau
            << (is_locked ? " (locked)" : "") << (grown_locked ? " (locked after)" : "") << ", "
            << (accept ? "accept" : "reject") << ": " << why;
          say(s.str());
        }
        std::size_t partner = kNone;
        if (!accept && o_.lookahead && grown_tau > tau + 1e-12 && !grown_locked) {
          // one step further: p together with one of its own free neighbours, if that pair lowers τ
          double best_tau = tau + 1e-12;
          for (std::size_t q : neighbours(p)) {
            if (assigned[q] || q == p || std::find(S.begin(), S.end(), q) != S.end()) continue;
            std::vector<std::size_t> pair = grown;
            pair.push_back(q);
            const double pair_tau = dig.tau(pair);
            if (pair_tau <= best_tau && !locked(pair, in_w) && (partner == kNone || pair_tau < best_tau))
              best_tau = pair_tau, partner = q;
          }
          if (partner != kNone) {
            grown.push_back(partner);
            grown_tau = dig.tau(grown);
            accept = true;
            if (o_.explain)
              say("    with " + a_.parts[partner].name + " (lookahead): τ " + std::to_string(tau) + " → " +
                  std::to_string(grown_tau) + ", accept both");
          }
        }
        if (!accept) continue;
        S = std::move(grown);
        assigned[p] = 1;
        is_locked = false;
        tau = grown_tau;
        enqueue_neighbours(p);
        if (partner != kNone) assigned[partner] = 1, evaluate(partner), enqueue_neighbours(partner);
        else is_locked = grown_locked;
      }
      std::sort(S.begin(), S.end());
      sets.push_back(std::move(S));
    }
    return sets;
  }

  /// Validates the removal of S from `rest` (the node minus the sets already out) in pose g; on
  /// success records the step and the child and updates rest and g. Returns the child or −1.
  /// `turned_from`: the pose the subassembly was in before it was turned to g, if it was.
  int try_remove(int parent, const std::vector<std::size_t>& S, std::vector<std::size_t>& rest, Eigen::Vector3d& g,
                 double tau, std::optional<Eigen::Vector3d> turned_from = std::nullopt) {
    RemovalRequest q;
    q.moving = S;
    q.reference = without(rest, S);
    q.gravity = g;
    const Removal r = removal_of(parent, S, q.reference, g, in_rest_);
    if (o_.explain) {
      std::ostringstream s;
      s << "  validate (τ " << tau << "): " << describe(a_, q, r);
      say(s.str());
    }
    if (!r.removable()) {
      why_not_ = describe(a_, q, r);
      return -1;
    }
    for (std::size_t p : S) in_rest_[p] = 0;
    RemovalStep step;
    step.moving = S;
    step.reference_size = q.reference.size();
    step.direction = r.direction;
    step.distance = r.distance;
    step.reoriented = r.reoriented || turned_from.has_value();
    step.held = r.held;
    if (r.held) {
      const Part& held = a_.parts[q.reference.front()];
      plan_.warnings.push_back(
          {a_.file_of(held),
           held.name,
           "held",
           "held while " + names(a_, S) +
               " leaves it: alone it does not stand in that pose (--stability strict refuses such a step)",
           {}});
    }
    step.gravity_before = turned_from.value_or(g);
    step.gravity = r.gravity;
    step.parent = parent;
    TreeNode child;
    child.parts = S;
    std::sort(child.parts.begin(), child.parts.end());
    child.parent = parent;
    child.step = static_cast<int>(plan_.steps.size());
    child.tau = tau;
    child.gravity = rest_pose(a_, graph_, child.parts, r.gravity, tol_, o_.removal.stability);
    plan_.nodes.push_back(child);
    step.node = static_cast<int>(plan_.nodes.size()) - 1;
    plan_.steps.push_back(step);
    rest = q.reference;
    g = r.gravity;
    return step.node;
  }

  /// check_removal of S from `reference` in pose g — or the earlier verdict on S, when it was
  /// locked or blocked and every part it rested on is still there (`present`: flags of the
  /// reference's parts, S aside). Parts leaving cannot free a direction whose first obstacle stays,
  /// so the answer is the same and only the sweeps are saved. The pose does not matter unless the
  /// set was free all round (its first direction is then straight up): its contacts give the
  /// directions, the sweeps do not see gravity, and a turned subassembly can only add the floor
  /// and stability to what stops it.
  Removal removal_of(int node, const std::vector<std::size_t>& S, const std::vector<std::size_t>& reference,
                     const Eigen::Vector3d& g, const std::vector<char>& present) {
    std::vector<std::size_t> key = S;
    std::sort(key.begin(), key.end());
    auto same_answer_in = [&](const Removal& r) {
      const bool free_all_round = r.freedom.type == FreedomType::cone && r.freedom.shape == ConeShape::sphere;
      return (r.gravity - g).norm() < 1e-12 || r.verdict == RemovalVerdict::locked || !free_all_round;
    };
    if (const auto it = stuck_.find(key); it != stuck_.end() && same_answer_in(it->second) &&
                                          std::all_of(it->second.depends_on.begin(), it->second.depends_on.end(),
                                                      [&](std::size_t d) { return present[d] != 0; })) {
      ++plan_.validations_reused;
      return it->second;
    }
    RemovalRequest q;
    q.moving = S;
    q.reference = reference;
    q.gravity = g;
    RemovalOptions ro = o_.removal;
    ro.hold_lone_part = hold_lone_part_;
    if (o_.progress) report(node_text(node) + ": validation, " + std::to_string(plan_.validations) + " checks so far");
    Removal r = check_removal(a_, graph_, engine_, q, ro);
    ++plan_.validations;
    if (r.verdict == RemovalVerdict::locked || r.verdict == RemovalVerdict::blocked) stuck_[key] = r;
    else stuck_.erase(key);
    return r;
  }

  const Assembly& a_;
  const LiaisonGraph& graph_;
  const GeometryEngine& engine_;
  const PlanOptions& o_;
  bool hold_lone_part_ = false;  ///< the last resort of a node: RemovalOptions::hold_lone_part
  std::string why_not_;          ///< what the last refused removal ran into (describe)
  double tol_;
  Plan plan_;
  std::vector<std::shared_ptr<const SharedDig>> digs_;  ///< by node: the DIG its children may share
  std::map<std::vector<std::size_t>, Removal> stuck_;   ///< by set: its last verdict, if locked or blocked
  std::vector<char> in_node_, in_rest_;                 ///< flags of the node being split and of what is left of it
  std::size_t apart_ = 0;                               ///< parts standing alone so far, for progress
};

}  // namespace

PlanMethod parse_method(const std::string& name) {
  if (name == "blocking-reduction") return PlanMethod::blocking_reduction;
  if (name == "morato") return PlanMethod::morato;
  if (name == "belhadj") return PlanMethod::belhadj;
  BP_FAIL(usage, "unknown method '" << name << "' (use blocking-reduction, morato or belhadj)");
}

const char* method_name(PlanMethod method) {
  switch (method) {
    case PlanMethod::blocking_reduction:
      return "blocking-reduction";
    case PlanMethod::morato:
      return "morato";
    case PlanMethod::belhadj:
      return "belhadj";
  }
  return "?";
}

Plan plan_blocking_reduction(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                             const PlanOptions& options) {
  return Planner(assembly, graph, engine, options).run();
}

DigRecords parse_dig_records(const std::string& name) {
  if (name == "auto") return DigRecords::automatic;
  if (name == "none") return DigRecords::none;
  if (name == "root") return DigRecords::root;
  if (name == "all") return DigRecords::all;
  BP_FAIL(usage, "unknown DIG record choice '" << name << "' (use auto, none, root or all)");
}

}  // namespace blockplan
