#include "blockplan/removal.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/freedom_memo.hpp"
#include "blockplan/pose_memo.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/text.hpp"

namespace blockplan {
namespace {

/// The boxes of the parts a set's sweeps may meet, as the offsets at which its box would overlap
/// each (grown by a margin), side by side: a removal check tests them all for every direction, and
/// read from the parts themselves they were a fifth of a 10,000-part plan (cache misses, the boxes
/// scattered among the meshes).
struct SweptBoxes {
  std::vector<std::size_t> parts;
  std::vector<std::array<double, 6>> offsets;  ///< per part: lo x, y, z, hi x, y, z

  SweptBoxes(const Assembly& assembly, const Box3& moving, const std::vector<std::size_t>& fixed, double margin) {
    for (std::size_t r : fixed) {
      const Box3& box = assembly.parts[r].mass.bounds;
      std::array<double, 6>& o = offsets.emplace_back();
      for (int a = 0; a < 3; ++a)
        o[a] = box.min()[a] - margin - moving.max()[a], o[3 + a] = box.max()[a] + margin - moving.min()[a];
      parts.push_back(r);
    }
  }
};

/// Whether box `moving`, translated by t·u for some 0 < t ≤ D, overlaps a fixed box grown by a
/// margin, given as the offsets of SweptBoxes.
bool sweep_meets(const std::array<double, 6>& offsets, const Eigen::Vector3d& u, double D) {
  double t0 = 0, t1 = D;
  for (int a = 0; a < 3; ++a) {
    const double lo = offsets[a], hi = offsets[3 + a];
    if (u[a] == 0) {
      if (lo >= 0 || hi <= 0) return false;
      continue;
    }
    double ta = lo / u[a], tb = hi / u[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
  }
  return t1 > t0 && t1 > 0;
}

/// Records a piece that would not stand; true when there is one.
bool falls(Removal& out, RemovalVerdict verdict, StandingCheck check) {
  if (check.stable) return false;
  out.verdict = verdict;
  out.falling = std::move(check.falling);
  out.support_margin = check.support.margin;
  return true;
}

/// A direction within this angle of the slide axis of the moving set's contacts (a bolt in its
/// hole, a shaft in its bore) leaves along the axis itself: the axis is what the walls were fitted
/// to, where the sampled directions carry the facets' noise (a 64-sided hole's flats put a bolt's
/// direction 0.04° off its axis, and its thread crests then dig into the flats as it goes).
constexpr double kSlideSnapDeg = 1.0;

/// The slide axes of the contacts between `S` and `R`, each once.
std::vector<Eigen::Vector3d> slide_axes(const LiaisonGraph& graph, const std::vector<std::size_t>& S,
                                        const std::vector<std::size_t>& R) {
  std::vector<char> in_r(graph.part_count, 0);
  for (std::size_t r : R) in_r[r] = 1;
  std::vector<Eigen::Vector3d> axes;
  for (std::size_t p : S)
    for (std::size_t k : graph.contacts_of[p]) {
      const Contact& c = graph.contacts[k];
      const std::size_t other = c.a == p ? c.b : c.a;
      if (!in_r[other] || c.slide_axis.isZero()) continue;
      if (std::none_of(axes.begin(), axes.end(),
                       [&](const Eigen::Vector3d& a) { return (a - c.slide_axis).norm() < 1e-12; }))
        axes.push_back(c.slide_axis);
    }
  return axes;
}

/// `u` on the slide axis (either sense) it is within kSlideSnapDeg of, where the set's freedom
/// allows the axis; else `u`.
Eigen::Vector3d snapped_to_slide(const Eigen::Vector3d& u, const std::vector<Eigen::Vector3d>& axes,
                                 const Freedom& freedom) {
  const double near = std::cos(kSlideSnapDeg * M_PI / 180);
  for (const Eigen::Vector3d& axis : axes) {
    const double along = u.dot(axis);
    if (std::abs(along) < near) continue;
    const Eigen::Vector3d v = along > 0 ? axis : Eigen::Vector3d(-axis);
    if (freedom.allows(v, 1e-6)) return v;
  }
  return u;
}

struct Candidate {
  explicit Candidate(const Eigen::Vector3d& direction) : u(direction) {}
  Eigen::Vector3d u;
  double distance = 0;
  bool floor_free = true;  ///< in the request's pose
  SweepHit hit;
  bool swept = false;
  bool settled = false;  ///< `hit` is the engine's final answer (GeometryEngine::first_look)
};

std::string support_text(double margin, const char* units) {
  std::ostringstream s;
  s.precision(4);
  if (margin == -std::numeric_limits<double>::infinity()) s << "it does not reach the floor";
  else if (margin < 0) s << "centre of mass " << -margin << " " << units << " outside its support";
  else s << "centre of mass on the edge of its support";
  return s.str();
}

}  // namespace

double clearing_distance(const Box3& moving, const Box3& fixed, const Eigen::Vector3d& u) {
  // clear for good along axis a once past the far side of `fixed`; clear overall once along any axis
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (u[a] > 0) best = std::min(best, (fixed.max()[a] - moving.min()[a]) / u[a]);
    else if (u[a] < 0) best = std::min(best, (moving.max()[a] - fixed.min()[a]) / -u[a]);
    else if (moving.min()[a] >= fixed.max()[a] || moving.max()[a] <= fixed.min()[a]) best = 0;
  }
  return std::max(0.0, best);
}

namespace {

/// The moving and the staying sets name parts of the assembly, each once.
void check_sets(const Assembly& assembly, const RemovalRequest& request) {
  BP_CHECK(!request.moving.empty(), usage, "the moving set is empty");
  std::vector<char> seen(assembly.parts.size(), 0);
  for (std::size_t p : request.moving) {
    BP_CHECK(p < assembly.parts.size(), usage, "part index " << p << " out of range");
    BP_CHECK(!seen[p], usage, "part '" << assembly.parts[p].name << "' is named twice");
    seen[p] = 1;
  }
  for (std::size_t p : request.reference) {
    BP_CHECK(p < assembly.parts.size(), usage, "part index " << p << " out of range");
    BP_CHECK(!seen[p], usage, "part '" << assembly.parts[p].name << "' is both moving and staying");
    seen[p] = 1;
  }
}

/// One removal check, step by step (check_removal): the sets and what they touch, the candidate
/// directions, the sweeps in order, a turn over when only the floor is in the way, the verdict.
class RemovalCheck {
 public:
  RemovalCheck(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
               const RemovalRequest& request, const RemovalOptions& options)
      : assembly_(assembly),
        graph_(graph),
        engine_(engine),
        options_(options),
        S_(request.moving),
        R_(request.reference),
        tol_(removal_tolerance(options, graph, assembly)),
        g_(request.gravity.normalized()),
        strict_(options.stability == StabilityRule::strict),
        lone_part_held_(options.hold_lone_part && !strict_ && R_.size() == 1) {
    W_ = S_;
    W_.insert(W_.end(), R_.begin(), R_.end());
    out_.gravity = g_;
  }

  Removal run(const std::optional<Eigen::Vector3d>& direction) {
    if (connected_pieces(graph_, S_).size() != 1) return verdict(RemovalVerdict::disconnected);
    floor_ = floor_height(assembly_, W_, g_);
    // A set that touches nothing of R (a part floating free of the rest) leaves without disturbing
    // it: whether it stood before is not R's concern, and what R does without it is checked below.
    touched_ = touching(graph_, S_, R_);
    if (options_.check_stability && strict_ && !touched_.empty() &&
        falls(out_, RemovalVerdict::unstable_before, check_standing(assembly_, graph_, W_, g_, floor_, tol_)))
      return out_;
    out_.freedom = local_freedom(constraint_normals(graph_, S_, R_), options_.freedoms);
    if (!(direction ? asked_direction(*direction) : sampled_directions())) return out_;
    // after the removal, in this pose
    if (options_.check_stability && falls(out_, RemovalVerdict::unstable, standing_after(g_, floor_))) return out_;
    prepare_sweeps();
    if (const Candidate* c = first_free([](const Candidate& c) { return c.floor_free; })) return accept(*c, g_, false);
    bool floor_only = false;
    if (const std::optional<Removal> turned = turned_over(floor_only)) return *turned;
    return floor_only ? verdict(RemovalVerdict::floor) : blocked();
  }

 private:
  Removal verdict(RemovalVerdict v) {
    out_.verdict = v;
    return out_;
  }

  /// What taking S out makes fall in pose `gravity` (floor at `floor_at`), by the rule chosen.
  StandingCheck standing_after(const Eigen::Vector3d& gravity, double floor_at) const {
    if (lone_part_held_) return StandingCheck{};
    return strict_ ? check_standing(assembly_, graph_, R_, gravity, floor_at, tol_)
                   : newly_falling(assembly_, graph_, S_, W_, R_, gravity, floor_at, tol_);
  }

  /// The one direction asked for, if the set's freedom allows it (else the verdict is locked, by
  /// the first reference part whose normals it turns into).
  bool asked_direction(const Eigen::Vector3d& asked) {
    const Eigen::Vector3d u = asked.normalized();
    BP_CHECK(u.allFinite(), usage, "the direction has no length");
    if (!out_.freedom.allows(u, 1e-6)) {
      out_.verdict = RemovalVerdict::locked;
      for (std::size_t r : touched_)
        for (const Eigen::Vector3d& n : constraint_normals(graph_, S_, std::vector<std::size_t>{r}))
          if (out_.blocking_part < 0 && n.dot(u) < -1e-6) out_.blocking_part = static_cast<int>(r);
      return false;
    }
    candidates_.emplace_back(u);
    return true;
  }

  /// The freedom's most-free axis (up, for an unconstrained set), then its samples, each snapped to
  /// a slide axis it runs along, each once; false (locked) if the freedom has none.
  bool sampled_directions() {
    if (out_.freedom.type == FreedomType::locked) {
      out_.verdict = RemovalVerdict::locked;
      out_.depends_on = touched_;
      if (!out_.depends_on.empty()) out_.blocking_part = static_cast<int>(out_.depends_on.front());
      return false;
    }
    const bool sphere = out_.freedom.type == FreedomType::cone && out_.freedom.shape == ConeShape::sphere;
    const std::vector<Eigen::Vector3d> axes = slide_axes(graph_, S_, R_);
    std::vector<Eigen::Vector3d> directions{sphere ? Eigen::Vector3d(-g_) : out_.freedom.axis};
    for (const Eigen::Vector3d& u : sample_directions(out_.freedom, options_.directions)) directions.push_back(u);
    for (const Eigen::Vector3d& d : directions) {
      const Eigen::Vector3d u = snapped_to_slide(d, axes, out_.freedom);
      if (std::none_of(candidates_.begin(), candidates_.end(),
                       [&](const Candidate& c) { return (u - c.u).norm() <= 1e-9; }))
        candidates_.emplace_back(u);
    }
    return true;
  }

  /// A set may go down by as much as it stands above the floor.
  bool floor_free(const Eigen::Vector3d& u, double D, const Eigen::Vector3d& gravity, double floor_at,
                  double lowest) const {
    return gravity.dot(u) * D <= lowest - floor_at + tol_;
  }

  /// Each candidate's distance and floor, and what its sweeps may meet: the boxes of R's parts
  /// (less those fastened to S: a fastened joint's parts start inside each other, and leaving along
  /// the fit the layer they share is not a collision; the joint's normals keep every other
  /// direction locked).
  void prepare_sweeps() {
    std::vector<char> fastened_to_moving(assembly_.parts.size(), 0);
    std::vector<std::size_t> sorted_s = S_;
    std::sort(sorted_s.begin(), sorted_s.end());
    for (const Joint& j : assembly_.joints) {
      const bool a_moves = std::binary_search(sorted_s.begin(), sorted_s.end(), j.a);
      const bool b_moves = std::binary_search(sorted_s.begin(), sorted_s.end(), j.b);
      if (a_moves != b_moves) fastened_to_moving[a_moves ? j.b : j.a] = 1;
    }
    const Box3 box_s = bounds_of_parts(assembly_, S_), box_r = bounds_of_parts(assembly_, R_);
    const double lowest_s = floor_height(assembly_, S_, g_);
    for (Candidate& c : candidates_) {
      c.distance = R_.empty() ? 0 : clearing_distance(box_s, box_r, c.u);
      c.floor_free = floor_free(c.u, c.distance, g_, floor_, lowest_s);
    }
    touching_flags_.assign(assembly_.parts.size(), 0);
    for (std::size_t r : touched_) touching_flags_[r] = 1;
    std::vector<std::size_t> unfastened;
    for (std::size_t r : R_)
      if (!fastened_to_moving[r]) unfastened.push_back(r);
    swept_boxes_.emplace(assembly_, box_s, unfastened, tol_);
  }

  SweepRequest request_for(const Candidate& c) const {
    SweepRequest q;
    q.moving = S_;
    q.obstacle.assign(assembly_.parts.size(), 0);
    for (std::size_t k = 0; k < swept_boxes_->parts.size(); ++k)
      if (sweep_meets(swept_boxes_->offsets[k], c.u, c.distance)) q.obstacle[swept_boxes_->parts[k]] = 1;
    q.direction = c.u;
    q.distance = c.distance;
    q.tolerance = tol_;
    q.touching = touching_flags_;
    return q;
  }

  void look(Candidate& c) const {
    if (c.swept) return;
    const GeometryEngine::Look first = engine_.first_look(request_for(c));
    c.hit = first.hit;
    c.settled = first.settled;
    c.swept = true;
  }

  /// The first looks of queue[k, end) that the answer reads, settled together: every unsettled one
  /// up to the first free one. The first free one in [k, stop), or none; `stop` is set.
  Candidate* settle_up_to_free(const std::vector<Candidate*>& queue, std::size_t k, std::size_t end,
                               std::size_t& stop) const {
    std::vector<Candidate*> needed;
    stop = k;
    while (stop < end) {
      Candidate* c = queue[stop++];
      if (!c->settled) needed.push_back(c);
      if (c->hit.free()) break;
    }
// one thread when already in a parallel region (verify checks its steps side by side): LLVM's
// OpenMP nests teams by default, and nested teams oversubscribed the cores (ASan: 2.5x slower)
#pragma omp parallel for schedule(dynamic, 1) if (needed.size() > 1 && !omp_in_parallel())
    for (std::ptrdiff_t m = 0; m < static_cast<std::ptrdiff_t>(needed.size()); ++m) {
      Candidate& c = *needed[static_cast<std::size_t>(m)];
      c.hit = engine_.settle(request_for(c), c.hit);
      c.settled = true;
    }
    for (; k < stop; ++k)
      if (queue[k]->hit.free()) return queue[k];
    return nullptr;
  }

  /// Sweeps the candidates `pick` accepts, in order, a batch at a time across threads; the first
  /// free one in order wins, so the answer does not depend on the thread count. Of a batch's first
  /// looks, only those up to the first free one are settled (the confirmed engine's exact sweeps):
  /// the rest are never read unless it is overturned.
  template <class Pick>
  Candidate* first_free(Pick pick) {
    std::vector<Candidate*> queue;
    for (Candidate& c : candidates_)
      if (pick(c)) queue.push_back(&c);
    const std::size_t batch = 2 * static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
    for (std::size_t begin = 0; begin < queue.size();) {
      const std::size_t end = std::min(queue.size(), begin == 0 ? 1 : begin + batch);  // the axis alone first
      for (std::size_t k = begin; k < end; ++k) out_.directions_tried += queue[k]->swept ? 0 : 1;
        // a team only for a batch (the axis alone is swept on this thread: waking a team for one
        // sweep cost a scheduler slice whenever the machine was busy)
#pragma omp parallel for schedule(dynamic, 1) if (end - begin > 1 && !omp_in_parallel())
      for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(begin); k < static_cast<std::ptrdiff_t>(end); ++k)
        look(*queue[static_cast<std::size_t>(k)]);
      for (std::size_t k = begin, stop = begin; k < end; k = stop)
        if (Candidate* free = settle_up_to_free(queue, k, end, stop)) return free;
      begin = end;
    }
    return nullptr;
  }

  Removal accept(const Candidate& c, const Eigen::Vector3d& gravity, bool reoriented) {
    out_.verdict = RemovalVerdict::removable;
    out_.direction = c.u;
    out_.distance = c.distance;
    out_.reoriented = reoriented;
    out_.gravity = gravity;
    out_.held = options_.check_stability && lone_part_held_ &&
                !check_standing(assembly_, graph_, R_, gravity, floor_height(assembly_, W_, gravity), tol_).stable;
    return out_;
  }

  /// Free of R but into the floor: the subassembly turned onto the stable resting pose that points
  /// the direction most nearly up, where the floor is clear and the pieces left stand. `floor_only`:
  /// some direction was free of R.
  std::optional<Removal> turned_over(bool& floor_only) {
    std::vector<char> turned(candidates_.size(), 0);
    std::vector<RestingPose> poses;
    bool poses_known = false;
    while (Candidate* c =
               first_free([&](const Candidate& c) { return !c.floor_free && !turned[&c - candidates_.data()]; })) {
      floor_only = true;
      turned[c - candidates_.data()] = 1;
      if (!options_.reorient) break;
      // the pose that points u straight up is the first tried; a set resting on a flat face of its
      // own (a wall of bricks) has it without its hull (PoseMemo::pose_on_axis)
      if (!poses_known && options_.poses)
        if (const std::optional<RestingPose> up = options_.poses->pose_on_axis(W_, -c->u, tol_); up && takes(*c, *up))
          return accept(*c, up->gravity, true);
      if (!poses_known) poses = resting_poses(assembly_, W_, tol_, options_.poses), poses_known = true;
      for (const RestingPose* p : most_nearly_up(poses, c->u))
        if (takes(*c, *p)) return accept(*c, p->gravity, true);
    }
    return std::nullopt;
  }

  /// Turned onto pose p, c is clear of the floor and what is left stands.
  bool takes(const Candidate& c, const RestingPose& p) const {
    const double floor_p = floor_height(assembly_, W_, p.gravity);
    if (!floor_free(c.u, c.distance, p.gravity, floor_p, floor_height(assembly_, S_, p.gravity))) return false;
    return !options_.check_stability || standing_after(p.gravity, floor_p).stable;
  }

  /// The poses, the one pointing u most nearly up first, then the smallest turn.
  std::vector<const RestingPose*> most_nearly_up(const std::vector<RestingPose>& poses,
                                                 const Eigen::Vector3d& u) const {
    std::vector<const RestingPose*> order;
    for (const RestingPose& p : poses) order.push_back(&p);
    std::stable_sort(order.begin(), order.end(), [&](const RestingPose* a, const RestingPose* b) {
      const double ua = -a->gravity.dot(u), ub = -b->gravity.dot(u);
      if (std::abs(ua - ub) > 1e-9) return ua > ub;
      return a->gravity.dot(g_) > b->gravity.dot(g_);
    });
    return order;
  }

  /// Nothing worked: what stands in the way, along the first direction tried that met R. The cone,
  /// so the directions, follow from S's contacts with R; each direction stays blocked while the part
  /// it met stays (what S meets first cannot get farther when R loses parts).
  Removal blocked() {
    out_.verdict = RemovalVerdict::blocked;
    for (const Candidate& c : candidates_)
      if (c.swept && !c.hit.free()) {
        out_.direction = c.u;
        out_.blocking_part = c.hit.part;
        out_.blocked_at = c.hit.distance;
        break;
      }
    out_.depends_on = touched_;
    for (const Candidate& c : candidates_)
      if (c.swept && !c.hit.free() && c.hit.part >= 0) out_.depends_on.push_back(static_cast<std::size_t>(c.hit.part));
    std::sort(out_.depends_on.begin(), out_.depends_on.end());
    out_.depends_on.erase(std::unique(out_.depends_on.begin(), out_.depends_on.end()), out_.depends_on.end());
    return out_;
  }

  const Assembly& assembly_;
  const LiaisonGraph& graph_;
  const GeometryEngine& engine_;
  const RemovalOptions& options_;
  const std::vector<std::size_t>& S_;  ///< moving
  const std::vector<std::size_t>& R_;  ///< staying
  std::vector<std::size_t> W_;         ///< both: the subassembly
  const double tol_;
  const Eigen::Vector3d g_;
  const bool strict_, lone_part_held_;
  double floor_ = 0;
  std::vector<std::size_t> touched_;  ///< the parts of R that touch S
  std::vector<Candidate> candidates_;
  std::vector<char> touching_flags_;
  std::optional<SweptBoxes> swept_boxes_;
  Removal out_;
};

}  // namespace

Removal check_removal(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                      const RemovalRequest& request, const RemovalOptions& options) {
  check_sets(assembly, request);
  return RemovalCheck(assembly, graph, engine, request, options).run(request.direction);
}

std::string describe(const Assembly& assembly, const RemovalRequest& request, const Removal& removal) {
  std::ostringstream s;
  s.precision(4);
  const std::string set = part_set_text(assembly, request.moving);
  const char* units = enum_name(assembly.units);
  switch (removal.verdict) {
    case RemovalVerdict::removable:
      s << set << " leaves along " << direction_text(removal.direction);
      if (removal.distance > 0) s << ", " << removal.distance << " " << units << " to clear the rest";
      else s << ", clear of the rest at once";
      if (removal.reoriented)
        s << ", after turning the subassembly to rest with gravity " << direction_text(removal.gravity);
      if (removal.held)
        s << "; " << part_set_text(assembly, request.reference) << " is held meanwhile (alone it does not stand)";
      break;
    case RemovalVerdict::disconnected:
      s << set << " is not one connected piece, so it cannot move as one";
      break;
    case RemovalVerdict::unstable_before:
      s << "the subassembly does not stand stably to begin with: " << part_set_text(assembly, removal.falling)
        << " would tip (" << support_text(removal.support_margin, units) << ")";
      break;
    case RemovalVerdict::locked:
      s << set << " is locked";
      if (removal.blocking_part >= 0)
        s << " by its contact with '" << assembly.parts[removal.blocking_part].name << "'";
      s << (request.direction ? ": that direction pushes into it" : ": its contacts leave no direction free");
      break;
    case RemovalVerdict::blocked:
      s << set << " is blocked";
      if (removal.blocking_part >= 0)
        s << ": along " << direction_text(removal.direction) << " it meets '"
          << assembly.parts[removal.blocking_part].name << "' after " << removal.blocked_at << " " << units;
      s << " (" << removal.directions_tried << " directions tried)";
      break;
    case RemovalVerdict::floor:
      s << set << " is free of the rest only along directions into the floor, and no stable resting pose turns them up";
      break;
    case RemovalVerdict::unstable:
      s << "removing " << set << " leaves " << part_set_text(assembly, removal.falling) << " unable to stand ("
        << support_text(removal.support_margin, units) << ")";
      break;
  }
  return s.str();
}

double removal_tolerance(const RemovalOptions& options, const LiaisonGraph& graph, const Assembly& assembly) {
  if (options.tolerance > 0) return options.tolerance;
  return graph.distance_tolerance > 0 ? graph.distance_tolerance : default_contact_tolerance(assembly);
}

}  // namespace blockplan
