#include "blockplan/removal.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/text.hpp"

namespace blockplan {
namespace {

Box3 bounds_of_parts(const Assembly& assembly, const std::vector<std::size_t>& parts) {
  Box3 box;
  for (std::size_t p : parts) box.extend(assembly.parts[p].mass.bounds);
  return box;
}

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

/// The parts of R that touch S, in index order.
std::vector<std::size_t> touching(const LiaisonGraph& graph, const std::vector<std::size_t>& S,
                                  const std::vector<std::size_t>& R) {
  std::vector<char> in_s(graph.part_count, 0), in_r(graph.part_count, 0);
  for (std::size_t p : S) in_s[p] = 1;
  for (std::size_t p : R) in_r[p] = 1;
  std::vector<std::size_t> out;
  auto take = [&](const Contact& c) {
    if (in_s[c.a] && in_r[c.b]) out.push_back(c.b);
    if (in_s[c.b] && in_r[c.a]) out.push_back(c.a);
  };
  if (graph.contacts_of.size() == graph.part_count) {
    for (std::size_t p : S)
      for (std::size_t k : graph.contacts_of[p]) take(graph.contacts[k]);
  } else {
    for (const Contact& c : graph.contacts) take(c);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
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

StabilityRule parse_stability_rule(const std::string& name) {
  if (name == "given") return StabilityRule::given;
  if (name == "strict") return StabilityRule::strict;
  BP_FAIL(usage, "unknown stability rule '" << name << "' (use given or strict)");
}

const char* verdict_name(RemovalVerdict verdict) {
  switch (verdict) {
    case RemovalVerdict::removable:
      return "removable";
    case RemovalVerdict::disconnected:
      return "disconnected";
    case RemovalVerdict::unstable_before:
      return "unstable-before";
    case RemovalVerdict::locked:
      return "locked";
    case RemovalVerdict::blocked:
      return "blocked";
    case RemovalVerdict::floor:
      return "floor";
    case RemovalVerdict::unstable:
      return "unstable";
  }
  return "?";
}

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

Removal check_removal(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                      const RemovalRequest& request, const RemovalOptions& options) {
  const std::vector<std::size_t>& S = request.moving;
  const std::vector<std::size_t>& R = request.reference;
  BP_CHECK(!S.empty(), usage, "the moving set is empty");
  {
    std::vector<char> seen(assembly.parts.size(), 0);
    for (std::size_t p : S) {
      BP_CHECK(p < assembly.parts.size(), usage, "part index " << p << " out of range");
      BP_CHECK(!seen[p], usage, "part '" << assembly.parts[p].name << "' is named twice");
      seen[p] = 1;
    }
    for (std::size_t p : R) {
      BP_CHECK(p < assembly.parts.size(), usage, "part index " << p << " out of range");
      BP_CHECK(!seen[p], usage, "part '" << assembly.parts[p].name << "' is both moving and staying");
      seen[p] = 1;
    }
  }
  const double tol = removal_tolerance(options, graph, assembly);
  const Eigen::Vector3d g = request.gravity.normalized();
  Removal out;
  out.gravity = g;

  if (connected_pieces(graph, S).size() != 1) {
    out.verdict = RemovalVerdict::disconnected;
    return out;
  }
  std::vector<std::size_t> W = S;
  W.insert(W.end(), R.begin(), R.end());
  const double floor = floor_height(assembly, W, g);
  // A set that touches nothing of R (a part floating free of the rest) leaves without disturbing it:
  // whether it stood before is not R's concern, and what R does without it is checked below.
  const std::vector<std::size_t> touched = touching(graph, S, R);
  const bool strict = options.stability == StabilityRule::strict;
  if (options.check_stability && strict && !touched.empty() &&
      falls(out, RemovalVerdict::unstable_before, check_standing(assembly, graph, W, g, floor, tol)))
    return out;
  // what taking S out makes fall in pose `gravity` (floor at `floor_at`), by the rule chosen
  const bool lone_part_held = options.hold_lone_part && !strict && R.size() == 1;
  auto standing_after = [&](const Eigen::Vector3d& gravity, double floor_at) {
    if (lone_part_held) return StandingCheck{};
    return strict ? check_standing(assembly, graph, R, gravity, floor_at, tol)
                  : newly_falling(assembly, graph, S, W, R, gravity, floor_at, tol);
  };

  out.freedom = local_freedom(constraint_normals(graph, S, R));
  std::vector<Candidate> candidates;
  if (request.direction) {
    const Eigen::Vector3d u = request.direction->normalized();
    BP_CHECK(u.allFinite(), usage, "the direction has no length");
    if (!out.freedom.allows(u, 1e-6)) {
      // name the contact that forbids it: the first reference part whose normals u turns into
      out.verdict = RemovalVerdict::locked;
      for (std::size_t r : touched)
        for (const Eigen::Vector3d& n : constraint_normals(graph, S, std::vector<std::size_t>{r}))
          if (out.blocking_part < 0 && n.dot(u) < -1e-6) out.blocking_part = static_cast<int>(r);
      return out;
    }
    candidates.emplace_back(u);
  } else {
    if (out.freedom.type == FreedomType::locked) {
      out.verdict = RemovalVerdict::locked;
      out.depends_on = touched;
      if (!out.depends_on.empty()) out.blocking_part = static_cast<int>(out.depends_on.front());
      return out;
    }
    // an unconstrained set goes up first
    const bool sphere = out.freedom.type == FreedomType::cone && out.freedom.shape == ConeShape::sphere;
    const std::vector<Eigen::Vector3d> axes = slide_axes(graph, S, R);
    std::vector<Eigen::Vector3d> directions{sphere ? Eigen::Vector3d(-g) : out.freedom.axis};
    for (const Eigen::Vector3d& u : sample_directions(out.freedom, options.directions)) directions.push_back(u);
    for (const Eigen::Vector3d& d : directions) {
      const Eigen::Vector3d u = snapped_to_slide(d, axes, out.freedom);
      if (std::none_of(candidates.begin(), candidates.end(),
                       [&](const Candidate& c) { return (u - c.u).norm() <= 1e-9; }))
        candidates.emplace_back(u);
    }
  }

  // after the removal, in this pose
  if (options.check_stability && falls(out, RemovalVerdict::unstable, standing_after(g, floor))) return out;

  // A fastened joint's parts start inside each other: leaving along the fit, the layer they share is
  // not a collision (the joint's contact normals keep every other direction locked).
  std::vector<char> fastened_to_moving(assembly.parts.size(), 0);
  std::vector<std::size_t> sorted_s = S;
  std::sort(sorted_s.begin(), sorted_s.end());
  for (const Joint& j : assembly.joints) {
    const bool a_moves = std::binary_search(sorted_s.begin(), sorted_s.end(), j.a);
    const bool b_moves = std::binary_search(sorted_s.begin(), sorted_s.end(), j.b);
    if (a_moves != b_moves) fastened_to_moving[a_moves ? j.b : j.a] = 1;
  }
  const Box3 box_s = bounds_of_parts(assembly, S), box_r = bounds_of_parts(assembly, R);
  const double lowest_s = floor_height(assembly, S, g);
  // a set may go down by as much as it stands above the floor
  auto floor_free = [&](const Eigen::Vector3d& u, double D, const Eigen::Vector3d& gravity, double floor_at,
                        double lowest) { return gravity.dot(u) * D <= lowest - floor_at + tol; };
  for (Candidate& c : candidates) {
    c.distance = R.empty() ? 0 : clearing_distance(box_s, box_r, c.u);
    c.floor_free = floor_free(c.u, c.distance, g, floor, lowest_s);
  }
  std::vector<char> touching_flags(assembly.parts.size(), 0);
  for (std::size_t r : touched) touching_flags[r] = 1;
  std::vector<std::size_t> unfastened;
  for (std::size_t r : R)
    if (!fastened_to_moving[r]) unfastened.push_back(r);
  const SweptBoxes swept_boxes(assembly, box_s, unfastened, tol);
  auto request_for = [&](const Candidate& c) {
    SweepRequest q;
    q.moving = S;
    q.obstacle.assign(assembly.parts.size(), 0);
    for (std::size_t k = 0; k < swept_boxes.parts.size(); ++k)
      if (sweep_meets(swept_boxes.offsets[k], c.u, c.distance)) q.obstacle[swept_boxes.parts[k]] = 1;
    q.direction = c.u;
    q.distance = c.distance;
    q.tolerance = tol;
    q.touching = touching_flags;
    return q;
  };
  auto look = [&](Candidate& c) {
    if (c.swept) return;
    const GeometryEngine::Look first = engine.first_look(request_for(c));
    c.hit = first.hit;
    c.settled = first.settled;
    c.swept = true;
  };
  auto settle = [&](Candidate& c) {
    c.hit = engine.settle(request_for(c), c.hit);
    c.settled = true;
  };
  // Sweep the candidates `pick` accepts, in order, a batch at a time across threads; the first
  // free one in order wins, so the answer does not depend on the thread count. Of a batch's first
  // looks, only those up to the first free one are settled (the confirmed engine's exact sweeps):
  // the rest are never read unless it is overturned.
  auto first_free = [&](auto pick) -> Candidate* {
    std::vector<Candidate*> queue;
    for (Candidate& c : candidates)
      if (pick(c)) queue.push_back(&c);
    const std::size_t batch = 2 * static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
    for (std::size_t begin = 0; begin < queue.size();) {
      const std::size_t end = std::min(queue.size(), begin == 0 ? 1 : begin + batch);  // the axis alone first
      for (std::size_t k = begin; k < end; ++k) out.directions_tried += queue[k]->swept ? 0 : 1;
        // a team only for a batch (the axis alone is swept on this thread: waking a team for one
        // sweep cost a scheduler slice whenever the machine was busy)
#pragma omp parallel for schedule(dynamic, 1) if (end - begin > 1)
      for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(begin); k < static_cast<std::ptrdiff_t>(end); ++k)
        look(*queue[static_cast<std::size_t>(k)]);
      for (std::size_t k = begin; k < end;) {
        // what the answer reads: every unsettled look up to the first free one, settled together
        std::vector<Candidate*> needed;
        std::size_t stop = k;
        while (stop < end) {
          Candidate* c = queue[stop++];
          if (!c->settled) needed.push_back(c);
          if (c->hit.free()) break;
        }
#pragma omp parallel for schedule(dynamic, 1) if (needed.size() > 1)
        for (std::ptrdiff_t m = 0; m < static_cast<std::ptrdiff_t>(needed.size()); ++m)
          settle(*needed[static_cast<std::size_t>(m)]);
        for (; k < stop; ++k)
          if (queue[k]->hit.free()) return queue[k];
      }
      begin = end;
    }
    return nullptr;
  };
  auto accept = [&](const Candidate& c, const Eigen::Vector3d& gravity, bool reoriented) {
    out.verdict = RemovalVerdict::removable;
    out.direction = c.u;
    out.distance = c.distance;
    out.reoriented = reoriented;
    out.gravity = gravity;
    out.held = options.check_stability && lone_part_held &&
               !check_standing(assembly, graph, R, gravity, floor_height(assembly, W, gravity), tol).stable;
    return out;
  };

  if (const Candidate* c = first_free([](const Candidate& c) { return c.floor_free; })) return accept(*c, g, false);

  // Free of R but into the floor: turn the subassembly onto the stable resting pose that points
  // the direction most nearly up, then check the floor and the pieces left in that pose.
  bool floor_only = false;
  std::vector<char> turned(candidates.size(), 0);
  std::vector<RestingPose> poses;
  bool poses_known = false;
  while (Candidate* c =
             first_free([&](const Candidate& c) { return !c.floor_free && !turned[&c - candidates.data()]; })) {
    floor_only = true;
    turned[c - candidates.data()] = 1;
    if (!options.reorient) break;
    if (!poses_known) poses = resting_poses(assembly, W, tol), poses_known = true;
    std::vector<const RestingPose*> order;
    for (const RestingPose& p : poses) order.push_back(&p);
    std::stable_sort(order.begin(), order.end(), [&](const RestingPose* a, const RestingPose* b) {
      const double ua = -a->gravity.dot(c->u), ub = -b->gravity.dot(c->u);
      if (std::abs(ua - ub) > 1e-9) return ua > ub;
      return a->gravity.dot(g) > b->gravity.dot(g);  // then the smallest turn
    });
    for (const RestingPose* p : order) {
      const double floor_p = floor_height(assembly, W, p->gravity);
      if (!floor_free(c->u, c->distance, p->gravity, floor_p, floor_height(assembly, S, p->gravity))) continue;
      if (options.check_stability && !standing_after(p->gravity, floor_p).stable) continue;
      return accept(*c, p->gravity, true);
    }
  }

  // Nothing worked: report what stands in the way, along the first direction tried that met R.
  if (floor_only) {
    out.verdict = RemovalVerdict::floor;
    return out;
  }
  out.verdict = RemovalVerdict::blocked;
  for (const Candidate& c : candidates)
    if (c.swept && !c.hit.free()) {
      out.direction = c.u;
      out.blocking_part = c.hit.part;
      out.blocked_at = c.hit.distance;
      break;
    }
  // The cone, so the directions, follow from S's contacts with R; each direction stays blocked
  // while the part it met stays (what S meets first cannot get farther when R loses parts).
  out.depends_on = touched;
  for (const Candidate& c : candidates)
    if (c.swept && !c.hit.free() && c.hit.part >= 0) out.depends_on.push_back(static_cast<std::size_t>(c.hit.part));
  std::sort(out.depends_on.begin(), out.depends_on.end());
  out.depends_on.erase(std::unique(out.depends_on.begin(), out.depends_on.end()), out.depends_on.end());
  return out;
}

std::string describe(const Assembly& assembly, const RemovalRequest& request, const Removal& removal) {
  std::ostringstream s;
  s.precision(4);
  const std::string set = part_set_text(assembly, request.moving);
  const char* units = units_name(assembly.units);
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
