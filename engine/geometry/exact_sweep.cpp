// The exact engine's sweep. The region a translating solid passes through is its start pose plus
// the prisms its front-facing triangles (n·u > 0) sweep out; the start pose holds no other part
// (validation rejects overlaps), so an obstacle collides exactly when one of its triangles reaches
// into one of those prisms. "Reaches into" means deeper than the tolerance ε: each prism is shrunk
// by ε on every face before the obstacle triangle is clipped against it, so faces that touch at the
// start, or slide along each other, or overlap by less than ε, do not collide.
//
// The same test runs the other way too: each obstacle triangle facing against the motion sweeps a
// prism back along −u, and a moving triangle deeper than ε inside it collides. A prism narrower
// than 2ε is empty once shrunk, so a moving part whose triangles are all that narrow (a pin a few ε
// across, a thin shield going edge first) sweeps nothing of its own; the obstacle's prisms still
// meet it. The sampled sweep of `verify` found such pins going through blocks in random assemblies.
#include "exact_sweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "blockplan/contact.hpp"

namespace blockplan::detail {
namespace {

struct Plane {
  Eigen::Vector3d n;  ///< unit, outward
  double d;           ///< inside: n·x ≤ d
};

/// The prism a triangle (a, b, c) sweeps along u over [0, D], as five planes.
struct Prism {
  std::array<Plane, 5> planes;
  Eigen::Vector3d a, normal;  ///< a corner and the unit face normal
  Eigen::Vector3d u;          ///< the direction it is swept in
  double rate;                ///< normal·u > 0: how fast the face advances
  double quarter_inradius;    ///< of the triangle, model units
  /// side k (from corner k to k + 1) is shared with another triangle of the face being swept, not
  /// the swept region's silhouette
  std::array<bool, 3> inner{false, false, false};

  Prism(const Eigen::Vector3d& a_, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& normal_,
        const Eigen::Vector3d& u_, double D)
      : a(a_), normal(normal_), u(u_), rate(normal_.dot(u_)) {
    const double perimeter = (b - a).norm() + (c - b).norm() + (a - c).norm();
    quarter_inradius = perimeter > 0 ? 0.25 * (b - a).cross(c - a).norm() / perimeter : 0;
    planes[0] = {-normal, -normal.dot(a)};
    planes[1] = {normal, normal.dot(a + D * u)};
    const Eigen::Vector3d corner[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = corner[k];
      const Eigen::Vector3d& q = corner[(k + 1) % 3];
      Eigen::Vector3d m = (q - p).cross(u).normalized();
      if (m.dot(corner[(k + 2) % 3] - p) > 0) m = -m;
      planes[2 + k] = {m, m.dot(p)};
    }
  }

  /// How far the face had advanced when the triangle (p, q, r) first reached deeper than ε into the
  /// prism, or +∞ if it never does: the triangle clipped to the shrunk prism, then the smallest
  /// advance over the clipped polygon's corners (a linear function is least at a corner).
  ///
  /// The sides give way by ε to surfaces that run along the motion (a wall slid along, the corners
  /// of a shaft's polygon poking past its bore's at the seams between the bore face's triangles).
  /// A triangle that faces the motion head-on (within 8°) is met face to face, not slid along: for
  /// it the sides shared with the next triangle of the swept face give way by at most a quarter of
  /// the prism's inradius (the silhouette's still by ε), since a face tessellated into slivers
  /// narrower than 2ε (a spacer's annulus) kept no prism at all, and a spacer slid up its axle
  /// through the next one (the rc-car, found by verify's sampled sweep).
  double first_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r, double eps) const {
    const Eigen::Vector3d facing = (q - p).cross(r - p);
    const double seam = facing.dot(u) <= -0.99 * facing.norm() ? std::min(eps, quarter_inradius) : eps;
    const double shrink[5] = {eps, eps, inner[0] ? seam : eps, inner[1] ? seam : eps, inner[2] ? seam : eps};
    // Most triangles a query finds lie wholly outside one plane (nothing to clip) or wholly inside
    // all five (nothing clipped): decided from the fifteen signs alone.
    bool inside = true;
    for (int i = 0; i < 5; ++i) {
      const Plane& plane = planes[i];
      const double limit = plane.d - shrink[i];
      const double fp = plane.n.dot(p) - limit, fq = plane.n.dot(q) - limit, fr = plane.n.dot(r) - limit;
      if (fp > 0 && fq > 0 && fr > 0) return std::numeric_limits<double>::infinity();
      inside = inside && fp <= 0 && fq <= 0 && fr <= 0;
    }
    if (inside) return std::max(0.0, std::min({normal.dot(p - a), normal.dot(q - a), normal.dot(r - a)}) / rate);
    // Sutherland–Hodgman: a triangle clipped by five planes has at most eight corners
    std::array<Eigen::Vector3d, 8> buffer[2];
    int count = 3;
    buffer[0][0] = p, buffer[0][1] = q, buffer[0][2] = r;
    int from = 0;
    for (int i = 0; i < 5; ++i) {
      const Plane& plane = planes[i];
      const auto& in = buffer[from];
      auto& out = buffer[1 - from];
      int kept = 0;
      const double limit = plane.d - shrink[i];
      for (int k = 0; k < count; ++k) {
        const Eigen::Vector3d& x = in[k];
        const Eigen::Vector3d& y = in[(k + 1) % count];
        const double fx = plane.n.dot(x) - limit, fy = plane.n.dot(y) - limit;
        if (fx <= 0) out[kept++] = x;
        if ((fx < 0 && fy > 0) || (fx > 0 && fy < 0)) out[kept++] = x + (fx / (fx - fy)) * (y - x);
      }
      count = kept;
      from = 1 - from;
      if (count == 0) return std::numeric_limits<double>::infinity();
    }
    double t = std::numeric_limits<double>::infinity();
    for (int k = 0; k < count; ++k) t = std::min(t, normal.dot(buffer[from][k] - a) / rate);
    return std::max(0.0, t);
  }
};

/// Which triangles a prism has been tested against: the balls along it overlap, and half of what
/// they found on the threaded pump had been tested already. A stamp per triangle of the assembly
/// (numbered part after part) and per thread, 4 bytes a triangle; a prism's stamp is new, so no
/// clearing between prisms.
struct Tested {
  std::vector<std::uint32_t> stamps;
  std::uint32_t current = 0;
  /// A new prism over `triangles` triangles in all.
  void next(std::size_t triangles) {
    if (stamps.size() < triangles) stamps.resize(triangles, 0);
    if (++current == 0) std::fill(stamps.begin(), stamps.end(), 0), current = 1;
  }
  /// True the first time triangle `t` is seen for this prism.
  bool first_time(std::size_t t) { return stamps[t] != current ? (stamps[t] = current, true) : false; }
};

struct QueryState {
  const Assembly* assembly;
  std::size_t part;  ///< the part whose scene is queried
  int obstacle;      ///< the obstacle a contact is charged to (the queried part, or the prism's own)
  const Prism* prism;
  double eps;
  SweepHit* best;
  Tested* tested;
  const std::vector<Eigen::AlignedBox3f>* triangle_boxes;  ///< SweepScenes'
  Box3 reach;                                              ///< the box of the stretch of prism the current query covers
  std::size_t first_triangle;                              ///< the part's first in Tested's numbering
  /// obstacles_met(): a flag per part, set on the first contact with it; its other triangles are
  /// then skipped. Null: the sweep's first contact, in `best`.
  std::vector<char>* met;
};

bool visit(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<QueryState*>(args->userPtr);
  if (s->met && (*s->met)[static_cast<std::size_t>(s->obstacle)]) return false;
  // A ball holds the stretch of prism it queries loosely (a tenth of its volume for a triangle
  // about as long as wide): a triangle whose box misses the stretch's box cannot reach into it
  // there. It is not stamped, so the query of the stretch it does reach into tests it.
  const Eigen::AlignedBox3f& box = (*s->triangle_boxes)[s->first_triangle + args->primID];
  for (int axis = 0; axis < 3; ++axis)
    if (box.min()[axis] > s->reach.max()[axis] || box.max()[axis] < s->reach.min()[axis]) return false;
  if (!s->tested->first_time(s->first_triangle + args->primID)) return false;
  const TriMesh& mesh = s->assembly->parts[s->part].mesh;
  const auto t = static_cast<Eigen::Index>(args->primID);
  const double at = s->prism->first_contact(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), s->eps);
  if (s->met) {
    if (at < std::numeric_limits<double>::infinity()) (*s->met)[static_cast<std::size_t>(s->obstacle)] = 1;
    return false;
  }
  SweepHit& best = *s->best;
  if (at < best.distance || (at == best.distance && s->obstacle < best.part)) best = {s->obstacle, at};
  return false;
}

/// Sphere queries along the prism of triangle (a, b, c) swept along `dir` over [0, D], in order,
/// each no wider than it must be, into the scenes of the `near` parts; a contact found in one is
/// exact for the whole prism, so once one is known the farther ones cannot beat it (unless every
/// obstacle met is wanted: `met`, QueryState). `obstacle`: the part a contact is charged to, or −1
/// for the part whose triangle it is.
void query_prism(const Assembly& assembly, const SweepScenes& scenes, const Prism& prism, const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& dir, double D, double eps,
                 const std::vector<const std::pair<std::size_t, Box3>*>& near, int obstacle, SweepHit& best,
                 std::vector<char>* met) {
  const Eigen::Vector3d centre = (a + b + c) / 3;
  const double radius = std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()});
  const double chunk = std::max(2 * radius, D / 64);
  const int chunks = static_cast<int>(std::ceil(D / chunk));
  thread_local Tested tested;
  tested.next(scenes.first_triangle.back());
  QueryState state{&assembly, 0, obstacle, &prism, eps, &best, &tested, &scenes.triangle_boxes, Box3(), 0, met};
  Box3 face;
  for (const Eigen::Vector3d& x : {a, b, c}) face.extend(x);
  for (int k = 0; k < chunks && k * chunk <= best.distance; ++k) {
    const Eigen::Vector3d at = centre + (k + 0.5) * chunk * dir;
    const double reach = radius + chunk / 2 + eps;
    // the face advanced over [k, k + 1] chunks (the last one ends at D), grown by ε and by what
    // rounding the prism's planes might cost
    const Eigen::Vector3d from = k * chunk * dir, to = std::min((k + 1) * chunk, D) * dir;
    const double margin = eps + 1e-9 * (1 + at.cwiseAbs().maxCoeff() + reach);
    state.reach = Box3(face.min() + from.cwiseMin(to), face.max() + from.cwiseMax(to));
    state.reach = Box3(state.reach.min().array() - margin, state.reach.max().array() + margin);
    const Box3& ball = state.reach;
    RTCPointQuery query;
    query.x = static_cast<float>(at.x());
    query.y = static_cast<float>(at.y());
    query.z = static_cast<float>(at.z());
    query.time = 0;
    query.radius = static_cast<float>(reach * (1 + 1e-5) + 1e-5 * (1 + at.cwiseAbs().maxCoeff()));
    for (const auto* part : near) {
      if (!part->second.intersects(ball)) continue;
      if (met && (*met)[obstacle < 0 ? part->first : static_cast<std::size_t>(obstacle)]) continue;
      state.part = part->first;
      state.first_triangle = scenes.first_triangle[part->first];
      if (obstacle < 0) state.obstacle = static_cast<int>(part->first);
      RTCPointQueryContext context;
      rtcInitPointQueryContext(&context);
      rtcPointQuery(scenes.parts[part->first].get(), &query, &context, visit, &state);
    }
  }
}

/// The first contact of the sweep nearer than `within`, or with `met` (one flag per part) every
/// obstacle it meets.
SweepHit sweep_prisms(const Assembly& assembly, const SweepScenes& scenes, const SweepRequest& request, double within,
                      std::vector<char>* met) {
  const double D = request.distance;
  const Eigen::Vector3d& u = request.direction;
  const double eps = request.tolerance > 0 ? request.tolerance : default_contact_tolerance(assembly);
  Box3 obstacles;
  std::vector<std::pair<std::size_t, Box3>> obstacle_boxes;  // each grown by the tolerance
  for (std::size_t j = 0; j < assembly.parts.size(); ++j)
    if (request.obstacle[j]) {
      const Box3& box = assembly.parts[j].mass.bounds;
      obstacles.extend(box);
      obstacle_boxes.emplace_back(j, Box3(box.min().array() - eps, box.max().array() + eps));
    }
  SweepHit best;
  best.distance = within;
  if (D <= 0 || obstacles.isEmpty()) return {};
  obstacles = Box3(obstacles.min().array() - eps, obstacles.max().array() + eps);
  // A contact at distance t lies within ε of the face advanced by at most t: once the best so far
  // is nearer than D, only the stretch up to it can beat it (or tie it, with a lower part), and
  // the prisms whose start is farther from every obstacle than that are passed by.
  const double slack = 1e-9 * (1 + D + obstacles.min().cwiseAbs().cwiseMax(obstacles.max().cwiseAbs()).maxCoeff());
  auto stretch = [&] { return std::min(D, best.distance + slack); };

  // triangle t's unit normal if it sweeps a prism along `dir`: back faces sweep through the
  // solid's own start, and a prism thinner than 2ε is empty once shrunk
  auto sweeping_normal = [&](const TriMesh& mesh, Eigen::Index t,
                             const Eigen::Vector3d& dir) -> std::optional<Eigen::Vector3d> {
    const Eigen::Vector3d a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    if (length == 0) return std::nullopt;
    const Eigen::Vector3d normal = n / length;
    if (normal.dot(dir) * D <= 2 * eps) return std::nullopt;
    return normal;
  };
  auto prism_of = [&](std::size_t part, Eigen::Index f, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c, const Eigen::Vector3d& normal, const Eigen::Vector3d& dir) {
    Prism prism(a, b, c, normal, dir, D);
    const TriMesh& mesh = assembly.parts[part].mesh;
    const auto& around = scenes.neighbours[scenes.first_triangle[part] + static_cast<std::size_t>(f)];
    for (int k = 0; k < 3; ++k) prism.inner[k] = around[k] >= 0 && sweeping_normal(mesh, around[k], dir);
    return prism;
  };

  std::vector<const std::pair<std::size_t, Box3>*> near;  // per prism: the obstacles its box meets
  for (std::size_t s : request.moving) {
    const TriMesh& mesh = assembly.parts[s].mesh;
    for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f) {
      const std::optional<Eigen::Vector3d> normal = sweeping_normal(mesh, f, u);
      if (!normal) continue;
      const Eigen::Vector3d a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
      const double t = stretch();
      Box3 swept;
      for (const Eigen::Vector3d& x : {a, b, c}) swept.extend(x), swept.extend(Eigen::Vector3d(x + t * u));
      swept = Box3(swept.min().array() - slack, swept.max().array() + slack);
      if (!swept.intersects(obstacles)) continue;
      // the obstacles this prism's box meets, one by one (their union's box says little)
      near.clear();
      for (const auto& obstacle : obstacle_boxes)
        if (swept.intersects(obstacle.second)) near.push_back(&obstacle);
      if (near.empty()) continue;

      query_prism(assembly, scenes, prism_of(s, f, a, b, c, *normal, u), a, b, c, u, D, eps, near, -1, best, met);
    }
  }

  // the other way: the obstacles' faces turned against the motion, swept back onto the moving set
  Box3 moving_box;
  std::vector<std::pair<std::size_t, Box3>> moving_boxes;  // each grown by the tolerance
  for (std::size_t s : request.moving) {
    const Box3& box = assembly.parts[s].mass.bounds;
    moving_box.extend(box);
    moving_boxes.emplace_back(s, Box3(box.min().array() - eps, box.max().array() + eps));
  }
  moving_box = Box3(moving_box.min().array() - eps, moving_box.max().array() + eps);
  for (const auto& [j, grown] : obstacle_boxes) {
    if (met && (*met)[j]) continue;
    const double t_part = stretch() + slack;
    Box3 reach(grown.min() - t_part * u, grown.max() - t_part * u);
    reach.extend(grown);
    if (!reach.intersects(moving_box)) continue;
    const TriMesh& mesh = assembly.parts[j].mesh;
    for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f) {
      const Eigen::Vector3d a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
      const double t = stretch();
      Box3 swept;
      for (const Eigen::Vector3d& x : {a, b, c}) swept.extend(x), swept.extend(Eigen::Vector3d(x - t * u));
      swept = Box3(swept.min().array() - slack, swept.max().array() + slack);
      if (!swept.intersects(moving_box)) continue;
      const std::optional<Eigen::Vector3d> normal = sweeping_normal(mesh, f, -u);
      if (!normal) continue;
      near.clear();
      for (const auto& part : moving_boxes)
        if (swept.intersects(part.second)) near.push_back(&part);
      if (near.empty()) continue;
      query_prism(assembly, scenes, prism_of(j, f, a, b, c, *normal, -u), a, b, c, -u, D, eps, near,
                  static_cast<int>(j), best, met);
      if (met && (*met)[j]) break;
    }
  }
  if (best.part < 0) return {};
  return best;
}

}  // namespace

SweepHit exact_sweep(const Assembly& assembly, const SweepScenes& scenes, const SweepRequest& request, double within) {
  return sweep_prisms(assembly, scenes, request, within, nullptr);
}

std::vector<std::size_t> exact_obstacles_met(const Assembly& assembly, const SweepScenes& scenes,
                                             const SweepRequest& request) {
  std::vector<char> met(assembly.parts.size(), 0);
  sweep_prisms(assembly, scenes, request, std::numeric_limits<double>::infinity(), &met);
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < met.size(); ++j)
    if (met[j]) out.push_back(j);
  return out;
}

}  // namespace blockplan::detail
