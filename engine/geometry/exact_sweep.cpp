// The exact engine's sweep. The region a translating solid passes through is its start pose plus
// the prisms its front-facing facets (n·u > 0) sweep out; the start pose holds no other part
// (validation rejects overlaps), so an obstacle collides exactly when one of its triangles reaches
// deeper than the tolerance ε into that union (facet_prism.hpp: where the prisms give way by ε).
//
// The same test runs the other way too: each obstacle facet facing against the motion sweeps a
// prism back along −u, and a moving triangle deeper than ε inside it collides. A prism narrower
// than 2ε along the swept region's outside is empty, so a moving part whose facets are all that
// narrow (a pin a few ε across, a thin shield going edge first) sweeps nothing of its own; the
// obstacle's prisms still meet it. The sampled sweep of `verify` found such pins going through
// blocks in random assemblies.
#include "exact_sweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "blockplan/contact.hpp"
#include "convex_facets.hpp"
#include "facet_prism.hpp"

namespace blockplan::detail {
namespace {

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

/// A sweeping facet's prism, built when the first candidate triangle reaches its queries: most
/// prisms meet none, and building one searches the facet's neighbourhood (facet_prism.hpp).
struct LazyPrism {
  PartFacets part;
  std::size_t facet;
  Eigen::Vector3d dir;
  double D, eps;
  std::optional<FacetPrism> built;
  const FacetPrism& get() {
    if (!built) built.emplace(facet_prism(part, facet, dir, D, eps));
    return *built;
  }
};

struct QueryState {
  const Assembly* assembly;
  std::size_t part;  ///< the part whose scene is queried
  int obstacle;      ///< the obstacle a contact is charged to (the queried part, or the prism's own)
  LazyPrism* prism;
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
  const double at = s->prism->get().first_contact(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), s->eps);
  if (s->met) {
    if (at < std::numeric_limits<double>::infinity()) (*s->met)[static_cast<std::size_t>(s->obstacle)] = 1;
    return false;
  }
  SweepHit& best = *s->best;
  if (at < best.distance || (at == best.distance && s->obstacle < best.part)) best = {s->obstacle, at};
  return false;
}

/// The stretches of [0, D], rising and apart, over which the box `face` advanced by t·dir meets one
/// of the `near` boxes grown by `margin`: no obstacle triangle lies outside them.
std::vector<std::pair<double, double>> meeting_stretches(const Box3& face, const Eigen::Vector3d& dir, double D,
                                                         double margin,
                                                         const std::vector<const std::pair<std::size_t, Box3>*>& near) {
  std::vector<std::pair<double, double>> spans;
  for (const auto* part : near) {
    double t0 = 0, t1 = D;
    for (int a = 0; a < 3 && t0 <= t1; ++a) {
      const double lo = part->second.min()[a] - margin - face.max()[a],
                   hi = part->second.max()[a] + margin - face.min()[a];
      if (std::abs(dir[a]) < 1e-300) {
        if (lo > 0 || hi < 0) t1 = -1;
        continue;
      }
      const double x = lo / dir[a], y = hi / dir[a];
      t0 = std::max(t0, std::min(x, y)), t1 = std::min(t1, std::max(x, y));
    }
    if (t0 <= t1) spans.push_back({t0, t1});
  }
  std::sort(spans.begin(), spans.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& span : spans)
    if (!merged.empty() && span.first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, span.second);
    else merged.push_back(span);
  return merged;
}

/// Sphere queries along the prism of a facet (its `n` corners) swept along `dir` over [0, D], in
/// order, each no wider than it must be, into the scenes of the `near` parts, only over the
/// stretches where the facet's box meets one of theirs (a sweep across a grid of copies passes
/// most of its way through empty space, where balls a 64th of the whole way long found triangles
/// far from the prism); a contact found in one is exact for the whole prism, so once one is known
/// the farther ones cannot beat it (unless every obstacle met is wanted: `met`, QueryState).
/// `obstacle`: the part a contact is charged to, or −1 for the part whose triangle it is.
void query_prism(const Assembly& assembly, const SweepScenes& scenes, LazyPrism& prism, const Eigen::Vector3d* corner,
                 int n, const Eigen::Vector3d& dir, double D, double eps,
                 const std::vector<const std::pair<std::size_t, Box3>*>& near, int obstacle, SweepHit& best,
                 std::vector<char>* met, bool any) {
  Box3 face;
  for (int k = 0; k < n; ++k) face.extend(corner[k]);
  const Eigen::Vector3d centre = face.center();
  double radius = 0;
  for (int k = 0; k < n; ++k) radius = std::max(radius, (corner[k] - centre).norm());
  const double scale = 1 + face.min().cwiseAbs().cwiseMax(face.max().cwiseAbs()).maxCoeff() + D;
  const std::vector<std::pair<double, double>> spans = meeting_stretches(face, dir, D, eps + 1e-9 * scale, near);
  double along = 0;
  for (const auto& span : spans) along += span.second - span.first;
  const double chunk = std::max(2 * radius, along / 64);
  thread_local Tested tested;
  tested.next(scenes.first_triangle.back());
  QueryState state{&assembly, 0, obstacle, &prism, eps, &best, &tested, &scenes.triangle_boxes, Box3(), 0, met};
  // ContactSought::any: the sweep ends with the query that finds a contact, the nearest of that
  // query's (the order Embree visits a query's triangles in does not decide the answer)
  auto found = [&] { return any && !best.free(); };
  for (const auto& [s0, s1] : spans) {
    const int chunks = std::max(1, static_cast<int>(std::ceil((s1 - s0) / chunk)));
    for (int k = 0; k < chunks && s0 + k * chunk <= best.distance && !found(); ++k) {
      // the face advanced over [a, b] (the last piece ends at the stretch's end), grown by ε and by
      // what rounding the prism's planes might cost
      const double a = s0 + k * chunk, b = std::min(s0 + (k + 1) * chunk, s1);
      const Eigen::Vector3d at = centre + 0.5 * (a + b) * dir;
      const double reach = radius + 0.5 * (b - a) + eps;
      const Eigen::Vector3d from = a * dir, to = b * dir;
      const double margin = eps + 1e-9 * (1 + at.cwiseAbs().maxCoeff() + reach);
      state.reach = Box3(face.min() + from.cwiseMin(to), face.max() + from.cwiseMax(to));
      state.reach = Box3(state.reach.min().array() - margin, state.reach.max().array() + margin);
      const Box3& ball = state.reach;
      const double radius_queried = reach * (1 + 1e-5) + 1e-5 * (1 + at.cwiseAbs().maxCoeff());
      for (const auto* part : near) {
        if (found()) break;
        if (!part->second.intersects(ball)) continue;
        if (met && (*met)[obstacle < 0 ? part->first : static_cast<std::size_t>(obstacle)]) continue;
        state.part = part->first;
        state.first_triangle = scenes.first_triangle[part->first];
        if (obstacle < 0) state.obstacle = static_cast<int>(part->first);
        query_part(scenes, part->first, at, radius_queried, visit, &state);
      }
    }
  }
}

/// The first contact of the sweep nearer than `within` (ContactSought::any: the nearest of the first
/// query that finds one), or with `met` (one flag per part) every obstacle it meets.
SweepHit sweep_prisms(const Assembly& assembly, const SweepScenes& scenes, const SweepRequest& request, double within,
                      ContactSought sought, std::vector<char>* met) {
  const bool any = sought == ContactSought::any;
  SweepHit best;
  best.distance = within;
  auto found = [&] { return any && !best.free(); };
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
  if (D <= 0 || obstacles.isEmpty()) return {};
  obstacles = Box3(obstacles.min().array() - eps, obstacles.max().array() + eps);
  // A contact at distance t lies within ε of the face advanced by at most t: once the best so far
  // is nearer than D, only the stretch up to it can beat it (or tie it, with a lower part), and
  // the prisms whose start is farther from every obstacle than that are passed by.
  const double slack = 1e-9 * (1 + D + obstacles.min().cwiseAbs().cwiseMax(obstacles.max().cwiseAbs()).maxCoeff());
  auto stretch = [&] { return std::min(D, best.distance + slack); };

  // Sweeps facet f of `part` along `dir` (its prism's box grown by the stretch so far), into the
  // `targets` its box meets; `obstacle` as query_prism's.
  std::vector<const std::pair<std::size_t, Box3>*> near;  // per prism: the targets its box meets
  std::array<Eigen::Vector3d, kMaxFacetCorners> corner;
  auto sweep_facet = [&](std::size_t part, std::size_t f, const Eigen::Vector3d& dir, const Box3& all_targets,
                         const std::vector<std::pair<std::size_t, Box3>>& targets, int obstacle) {
    if (found()) return;
    const PartFacets facets{&assembly.parts[part].mesh, &scenes.facets, scenes.first_facet[part],
                            scenes.first_triangle[part]};
    const std::size_t at = facets.first_facet + f;
    if (!sweeps(facets.mesh->unit_normal(scenes.facets.seed[at]), dir, D, eps)) return;
    const int n = static_cast<int>(scenes.facets.corner_count(at));
    const double t = stretch();
    Box3 swept;
    for (int k = 0; k < n; ++k) {
      corner[k] = facets.mesh->vertices.row(scenes.facets.corners[scenes.facets.first[at] + k]).transpose();
      swept.extend(corner[k]), swept.extend(Eigen::Vector3d(corner[k] + t * dir));
    }
    swept = Box3(swept.min().array() - slack, swept.max().array() + slack);
    if (!swept.intersects(all_targets)) return;
    // the targets this prism's box meets, one by one (their union's box says little)
    near.clear();
    for (const auto& target : targets)
      if (swept.intersects(target.second)) near.push_back(&target);
    if (near.empty()) return;
    LazyPrism prism{facets, f, dir, D, eps, std::nullopt};
    query_prism(assembly, scenes, prism, corner.data(), n, dir, D, eps, near, obstacle, best, met, any);
  };
  auto facet_count = [&](std::size_t part) { return scenes.first_facet[part + 1] - scenes.first_facet[part]; };

  for (std::size_t s : request.moving)
    for (std::size_t f = 0; f < facet_count(s); ++f) sweep_facet(s, f, u, obstacles, obstacle_boxes, -1);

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
    if (found()) break;
    const double t_part = stretch() + slack;
    Box3 reach(grown.min() - t_part * u, grown.max() - t_part * u);
    reach.extend(grown);
    if (!reach.intersects(moving_box)) continue;
    for (std::size_t f = 0; f < facet_count(j) && !(met && (*met)[j]); ++f)
      sweep_facet(j, f, -u, moving_box, moving_boxes, static_cast<int>(j));
  }
  if (best.part < 0) return {};
  return best;
}

}  // namespace

void query_part(const SweepScenes& scenes, std::size_t part, const Eigen::Vector3d& centre, double radius,
                RTCPointQueryFunction visit, void* state) {
  Eigen::Vector3d at = centre;
  if (!scenes.offset[part].isZero() || scenes.slack[part] > 0) {  // a copy's scene
    at = centre - scenes.offset[part];
    // the scene's single-precision corners stand where part j's own would, but for the copies'
    // difference and the rounding of coordinates in the other frame
    radius += scenes.slack[part] + 1e-5 * (1 + at.cwiseAbs().maxCoeff());
  }
  RTCPointQuery query = embree_point_query(at, radius);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scenes.scenes[scenes.scene_of[part]].get(), &query, &context, visit, state);
}

SweepHit exact_sweep(const Assembly& assembly, const SweepScenes& scenes, const SweepRequest& request, double within,
                     ContactSought sought) {
  return sweep_prisms(assembly, scenes, request, within, sought, nullptr);
}

std::vector<std::size_t> exact_obstacles_met(const Assembly& assembly, const SweepScenes& scenes,
                                             const SweepRequest& request) {
  std::vector<char> met(assembly.parts.size(), 0);
  sweep_prisms(assembly, scenes, request, std::numeric_limits<double>::infinity(), ContactSought::first, &met);
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < met.size(); ++j)
    if (met[j]) out.push_back(j);
  return out;
}

}  // namespace blockplan::detail
