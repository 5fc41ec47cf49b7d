// The penetration sweep (penetration_sweep.hpp). A surface point carried along the line is inside a
// part between the crossings of that line with the part's surface: in the frame whose third axis is
// the direction, the crossings are the part's triangles over the point's (x, y), entering where
// they face back against the motion and leaving where they face along it. Inside, its depth is its
// distance to the part's surface, found among the triangles binned near it. Depth changes no faster
// than the point moves, so from a position at depth d the next one that can reach the limit L lies
// L − d further on: the walk steps by that and cannot step over a collision.
#include "blockplan/penetration_sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "closest_on_triangle.hpp"
#include "footprint.hpp"

namespace blockplan {
namespace {

using detail::FlatTriangle;
using detail::Footprint;
using detail::FootprintGrid;
using detail::Frame;
using detail::kInfinity;

constexpr double kDeepestStart = 8;         ///< in ε: deeper starts count as this deep
constexpr double kShortestStep = 1.0 / 64;  ///< in ε
constexpr std::size_t kMaxPoints = 1000000;
constexpr double kEdgeSlack = 1e-9;  ///< barycentric

/// The winding number of a closed mesh about p (1 inside, 0 outside), by the solid angles of its
/// triangles (Van Oosterom and Strackee): unlike a line's crossings, it is not thrown by a crack
/// between two triangles, which real exports carry in float noise.
double winding_number(const TriMesh& m, const Eigen::Vector3d& p, double orientation) {
  double total = 0;
  for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d a = m.corner(t, 0) - p, b = m.corner(t, 1) - p, c = m.corner(t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double div = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2 * std::atan2(det, div);
  }
  return orientation * total / (4 * M_PI);
}

/// One part's triangles that lie in a region, binned in cubes, for distances up to a bound. A query
/// looks only at cubes inside the box of those the triangles reach, and only at cubes nearer than
/// the nearest triangle found so far, the point's own cube first: a walk asks thousands of depths
/// around one point, and measuring every triangle of a screw for each of them (most of them cubes
/// away) was most of `verify` on a grid of pumps.
class TriangleCells {
 public:
  TriangleCells(const TriMesh& mesh, const Box3& region, double cell) : mesh_(mesh), cell_(cell) {
    for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
      Box3 box;
      for (int k = 0; k < 3; ++k) box.extend(mesh.corner(t, k));
      box = box.intersection(region);
      if (box.isEmpty()) continue;
      const Eigen::Array3i lo = cell_of(box.min()), hi = cell_of(box.max());
      lo_ = lo_.min(lo), hi_ = hi_.max(hi);
      for (int i = lo.x(); i <= hi.x(); ++i)
        for (int j = lo.y(); j <= hi.y(); ++j)
          for (int k = lo.z(); k <= hi.z(); ++k) cells_[key(i, j, k)].push_back(static_cast<std::uint32_t>(t));
    }
  }
  /// The distance from p to the part's surface and the triangle that far (the lowest index among
  /// equals), or (`bound`, −1) if nothing is nearer. A triangle is listed in every cube its box
  /// meets, so its point nearest p lies in one of its cubes, no farther from p than that point:
  /// a cube at least as far as the best so far holds nothing nearer.
  std::pair<double, int> nearest_within(const Eigen::Vector3d& p, double bound) const {
    std::pair<double, int> best{bound, -1};
    const Eigen::Array3i lo = cell_of(p.array() - bound).max(lo_), hi = cell_of(p.array() + bound).min(hi_);
    if ((lo > hi).any()) return best;
    auto visit = [&](int i, int j, int k) {
      const auto it = cells_.find(key(i, j, k));
      if (it == cells_.end()) return;
      for (std::uint32_t t : it->second) {
        const double d = distance_to(p, static_cast<int>(t));
        if (d < best.first || (d == best.first && static_cast<int>(t) < best.second)) best = {d, static_cast<int>(t)};
      }
    };
    const Eigen::Array3i own = cell_of(p).max(lo).min(hi);
    visit(own.x(), own.y(), own.z());
    for (int i = lo.x(); i <= hi.x(); ++i)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int k = lo.z(); k <= hi.z(); ++k)
          if ((Eigen::Array3i(i, j, k) != own).any() && cube_distance(p, i, j, k) <= best.first) visit(i, j, k);
    return best;
  }
  double distance_to(const Eigen::Vector3d& p, int t) const {
    return detail::triangle_distance(p, mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2));
  }

 private:
  Eigen::Array3i cell_of(const Eigen::Vector3d& x) const { return (x.array() / cell_).floor().cast<int>(); }
  /// From p to cube (i, j, k), a little short (rounding must not pass over a triangle).
  double cube_distance(const Eigen::Vector3d& p, int i, int j, int k) const {
    const Eigen::Array3d low = Eigen::Array3d(i, j, k) * cell_, high = low + cell_;
    const Eigen::Array3d gap = (low - p.array()).max(p.array() - high).max(0.0);
    return gap.matrix().norm() * (1 - 1e-9) - 1e-12 * (1 + p.cwiseAbs().maxCoeff());
  }
  static std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
    constexpr std::int64_t span = 1 << 20;
    return ((i & (span - 1)) * span + (j & (span - 1))) * span + (k & (span - 1));
  }
  const TriMesh& mesh_;
  double cell_;
  /// the cubes the triangles reach (empty: lo_ above hi_)
  Eigen::Array3i lo_ = Eigen::Array3i::Constant(std::numeric_limits<int>::max()),
                 hi_ = Eigen::Array3i::Constant(std::numeric_limits<int>::min());
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
};

struct SurfacePoint {
  Eigen::Vector3d at;
  int part;
};

/// A part's surface as points no farther than about `spacing` apart: its vertices, points along
/// each edge (once), and points over each triangle's face, or over the pieces of them given.
class SurfacePoints {
 public:
  SurfacePoints(const TriMesh& mesh, int part) : mesh_(mesh), part_(part), edges_(edges_of(mesh)) {}
  /// The triangles' pieces the face points are taken from, instead of the whole triangles.
  void keep_pieces(std::vector<std::vector<Eigen::Vector3d>> pieces) { pieces_ = std::move(pieces), clipped_ = true; }
  double area() const;
  double edge_length() const;
  template <class Keep>
  void sample(double spacing, Keep&& keep, std::vector<SurfacePoint>& out) const;

 private:
  static std::vector<std::pair<int, int>> edges_of(const TriMesh& mesh);
  const TriMesh& mesh_;
  int part_;
  std::vector<std::pair<int, int>> edges_;  ///< each once, as vertex pairs
  bool clipped_ = false;
  std::vector<std::vector<Eigen::Vector3d>> pieces_;
};

std::vector<std::pair<int, int>> SurfacePoints::edges_of(const TriMesh& mesh) {
  std::vector<std::pair<int, int>> out;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(t, k), w = mesh.triangles(t, (k + 1) % 3);
      out.emplace_back(std::min(v, w), std::max(v, w));
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double SurfacePoints::area() const {
  double total = 0;
  if (!clipped_) {
    for (Eigen::Index t = 0; t < mesh_.triangle_count(); ++t)
      total += 0.5 * (mesh_.corner(t, 1) - mesh_.corner(t, 0)).cross(mesh_.corner(t, 2) - mesh_.corner(t, 0)).norm();
    return total;
  }
  for (const auto& piece : pieces_)
    for (std::size_t k = 1; k + 1 < piece.size(); ++k)
      total += 0.5 * (piece[k] - piece[0]).cross(piece[k + 1] - piece[0]).norm();
  return total;
}

double SurfacePoints::edge_length() const {
  double total = 0;
  for (const auto& [v, w] : edges_) total += (mesh_.vertices.row(v) - mesh_.vertices.row(w)).norm();
  return total;
}

template <class Keep>
void SurfacePoints::sample(double spacing, Keep&& keep, std::vector<SurfacePoint>& out) const {
  auto add = [&](const Eigen::Vector3d& x) {
    if (keep(x)) out.push_back({x, part_});
  };
  for (Eigen::Index v = 0; v < mesh_.vertex_count(); ++v) add(mesh_.vertices.row(v).transpose());
  for (const auto& [v, w] : edges_) {
    const Eigen::Vector3d a = mesh_.vertices.row(v).transpose(), b = mesh_.vertices.row(w).transpose();
    const int pieces = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int k = 1; k < pieces; ++k) add(a + (static_cast<double>(k) / pieces) * (b - a));
  }
  if (!clipped_) {
    for (Eigen::Index t = 0; t < mesh_.triangle_count(); ++t)
      detail::sample_triangle(mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2), spacing, add);
    return;
  }
  for (const auto& piece : pieces_)
    for (std::size_t k = 1; k + 1 < piece.size(); ++k)
      detail::sample_triangle(piece[0], piece[k], piece[k + 1], spacing, add);
}

/// A collision found: how far the set had gone, with which part.
struct Hit {
  double at = kInfinity;
  int part = -1;
  bool before(const Hit& o) const { return at < o.at || (at == o.at && part < o.part); }
};

/// One side of the test: points carried a distance `travel` along `sign`·u against the parts whose
/// triangles are in `crossings` and `cells`.
struct Side {
  const Assembly& assembly;
  const Frame& frame;
  const FootprintGrid& crossings;
  const std::unordered_map<int, TriangleCells>& cells;
  /// S's (the same as `crossings` and `cells` on the side carried into S)
  const FootprintGrid& s_crossings;
  const std::unordered_map<int, TriangleCells>& s_cells;
  double sign, travel, eps;

  /// Where the point goes deeper than ε beyond its start, if anywhere; `deepest` gets the most it
  /// went deeper by.
  Hit carry(const Eigen::Vector3d& p, double& deepest) const {
    const Eigen::Vector3d f = frame(p);
    std::vector<std::pair<int, std::pair<double, double>>> met;  // (part, (z, facing))
    // a crossing missed on an edge would turn the line inside out; one counted twice does no harm
    crossings.over(
        f.x(), f.y(),
        [&](const FlatTriangle& t, double z) {
          met.push_back({t.part, {z, t.facing}});
        },
        kEdgeSlack);
    std::sort(met.begin(), met.end());
    Hit first;
    std::optional<double> r_clear;  // clearance(), once found for R's point
    for (std::size_t i = 0; i < met.size();) {
      std::size_t j = i;
      while (j < met.size() && met[j].first == met[i].first) ++j;
      const Hit h = carry_into(p, f.z(), met, i, j, deepest, r_clear);
      if (h.before(first)) first = h;
      i = j;
    }
    return first;
  }

  Eigen::Vector3d at(const Eigen::Vector3d& p, double t) const { return p + sign * t * frame.u; }

  /// How far x lies outside S's start pose (negative: inside), up to `bound` either way. The
  /// overlap a motion makes lies outside it: a point within ε of it is no collision, however deep
  /// it lies inside the other side, since there the pair overlapped at the start.
  double outside_start(const Eigen::Vector3d& x, double bound) const {
    const Eigen::Vector3d f = frame(x);
    std::map<int, std::pair<double, double>> above;  // per part of S: its lowest crossing above x, and its facing
    s_crossings.over(
        f.x(), f.y(),
        [&](const FlatTriangle& t, double z) {
          if (z <= f.z()) return;
          const auto [it, fresh] = above.try_emplace(t.part, z, t.facing);
          if (!fresh && z < it->second.first) it->second = {z, t.facing};
        },
        kEdgeSlack);
    double nearest = bound;
    for (const auto& [part, near] : s_cells) nearest = std::min(nearest, near.nearest_within(x, nearest).first);
    // inside a part when the crossing above leaves it, and the winding agrees (a crack can fake a crossing)
    for (const auto& [part, crossing] : above)
      if (crossing.second > 0 && winding_number(mesh(part), x, orientation(part)) > 0.5) return -nearest;
    return nearest;
  }
  const TriMesh& mesh(int part) const { return assembly.parts[static_cast<std::size_t>(part)].mesh; }
  double orientation(int part) const { return assembly.parts[static_cast<std::size_t>(part)].mass.volume < 0 ? -1 : 1; }

  /// How far the point carried by t lies outside S's start, up to 8ε; R's points do not move
  /// against S's start, so theirs is found once, in `fixed`.
  double clearance(const Eigen::Vector3d& p, double t, std::optional<double>& fixed) const {
    if (sign > 0) return outside_start(at(p, t), kDeepestStart * eps);
    if (!fixed) fixed = outside_start(p, kDeepestStart * eps);
    return *fixed;
  }

  /// How far past t the point stays nearer than `limit` to one triangle (no farther than `to`):
  /// its depth stays under the limit as long, since depth is at most the distance to any of the
  /// part's triangles. Distance to a triangle along a line is convex, so the stretch is one
  /// interval, found by doubling and halving. What makes a point sliding along a face cost a few
  /// steps per triangle it passes rather than one per ε.
  double staying_near(const TriangleCells& near, int triangle, const Eigen::Vector3d& p, double t, double to,
                      double limit) const {
    auto inside = [&](double s) { return near.distance_to(at(p, s), triangle) < limit; };
    double lo = t, step = limit - near.distance_to(at(p, t), triangle);
    if (step <= 0) return t;
    double hi = t + step;
    while (hi < to && inside(hi)) lo = hi, step *= 2, hi = t + step;
    if (hi >= to && inside(to)) return to + kShortestStep * eps;  // past the end
    for (int k = 0; k < 40 && hi - lo > kShortestStep * eps; ++k) (inside(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    return lo;
  }

  /// The same, against the one part whose crossings are met[i, j), sorted by height.
  Hit carry_into(const Eigen::Vector3d& p, double z, const std::vector<std::pair<int, std::pair<double, double>>>& met,
                 std::size_t i, std::size_t j, double& deepest, std::optional<double>& r_clear) const {
    const int part = met[i].first;
    const TriangleCells& near = cells.at(part);
    for (std::size_t k = i; k < j; ++k) {
      // the line is inside the part from the crossing before k (or from afar) up to k, if k leaves it
      if (met[k].second.second <= 0) continue;
      const double below = k > i ? met[k - 1].second.first : -kInfinity, above = met[k].second.first;
      double from = sign * (below - z), to = sign * (above - z);  // as travel
      if (from > to) std::swap(from, to);
      from = std::max(from, 0.0), to = std::min(to, travel);
      if (from > to) continue;
      bool from_start = from == 0;
      double start = from_start ? near.nearest_within(p, kDeepestStart * eps).first : 0;
      double limit = start + eps;
      for (double t = from; t <= to;) {
        const auto [d, triangle] = near.nearest_within(at(p, t), limit);
        // how far outside S's start (asked only of a point deeper than at the start)
        const double clear = d > start ? clearance(p, t, r_clear) : kInfinity;
        deepest = std::max(deepest, std::min(d - start, clear));
        if (d >= limit) {
          // deep inside by the line's crossings; a crack in the mesh can fake that, the winding cannot
          if (winding_number(mesh(part), at(p, t), orientation(part)) <= 0.5) break;  // the stretch is false
          // and the point may have been inside from the start, by a crack the line missed
          if (!from_start && winding_number(mesh(part), p, orientation(part)) > 0.5) {
            from_start = true, start = near.nearest_within(p, kDeepestStart * eps).first, limit = start + eps;
            continue;
          }
          if (clear >= eps) return {t, part};
          // deep, but within what the pair overlapped at the start: S's point carried on until it
          // leaves S's start by ε; R's point, fixed, never leaves it
          if (sign < 0) return {};
          t += std::max(eps - clear, kShortestStep * eps);
          continue;
        }
        t = std::max(t + std::max(limit - d, kShortestStep * eps), staying_near(near, triangle, p, t, to, limit));
      }
    }
    return {};
  }
};

/// The surfaces whose points are carried: S's whole (less parts below the tolerance), R's where
/// they lie over the footprint.
struct Surfaces {
  std::vector<std::size_t> moving;  ///< S's parts that count
  std::vector<SurfacePoints> s, r;
};

Surfaces surfaces_of(const Assembly& assembly, const PenetrationRequest& request, const Frame& frame,
                     const Footprint& foot, const std::vector<std::size_t>& near) {
  Surfaces out;
  for (std::size_t s : request.moving)
    if (!detail::below_tolerance(assembly.parts[s], request.tolerance)) out.moving.push_back(s);
  for (std::size_t p : out.moving) out.s.emplace_back(assembly.parts[p].mesh, static_cast<int>(p));
  for (std::size_t p : near) {
    SurfacePoints& surface = out.r.emplace_back(assembly.parts[p].mesh, static_cast<int>(p));
    const TriMesh& m = assembly.parts[p].mesh;
    std::vector<std::vector<Eigen::Vector3d>> pieces;
    for (Eigen::Index t = 0; t < m.triangle_count(); ++t)
      if (auto piece = detail::clip_to_footprint(frame, {m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}, foot);
          piece.size() >= 3)
        pieces.push_back(std::move(piece));
    surface.keep_pieces(std::move(pieces));
  }
  return out;
}

/// The request's spacing, else ε/2 widened until the points number at most kMaxPoints.
double point_spacing(const PenetrationRequest& request, const Surfaces& surfaces) {
  double spacing = request.spacing > 0 ? request.spacing : request.tolerance / 2;
  if (request.spacing > 0) return spacing;
  double area = 0, length = 0;
  for (const auto* side : {&surfaces.s, &surfaces.r})
    for (const SurfacePoints& surface : *side) area += surface.area(), length += surface.edge_length();
  while (area / (spacing * spacing) + length / spacing > kMaxPoints) spacing *= 1.25;
  return spacing;
}

/// Each side's obstacles, binned: crossings over the footprint (every triangle not parallel to
/// u), and triangle cells over the region the points' paths can reach.
struct Obstacles {
  FootprintGrid crossings;
  std::unordered_map<int, TriangleCells> cells;

  Obstacles(const Assembly& assembly, const Frame& frame, const Footprint& foot, double across,
            const std::vector<std::size_t>& parts, const Box3& region, double eps)
      : crossings(foot, across) {
    const double cell = std::max(2 * eps, region.diagonal().maxCoeff() / 64);
    for (std::size_t part : parts) {
      const TriMesh& m = assembly.parts[part].mesh;
      for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
        const double along = detail::outward(assembly, part, t).dot(frame.u);
        if (std::abs(along) > 1e-12) crossings.insert({frame, m, t, static_cast<int>(part), along});
      }
      cells.emplace(static_cast<int>(part), TriangleCells(m, region, cell));
    }
  }
};

/// The first collision over all points (S's carried into R, R's back into S), and the deepest any
/// went; reduced in a fixed order, so any thread count gives the same answer.
Hit first_collision(const Side& s_into_r, const Side& r_into_s, const std::vector<SurfacePoint>& s_points,
                    const std::vector<SurfacePoint>& r_points, double& deepest) {
  Hit best;
  const std::size_t total = s_points.size() + r_points.size();
// (one thread inside another parallel region: verify checks steps side by side)
#pragma omp parallel if (!omp_in_parallel())
  {
    Hit mine;
    double my_deepest = 0;
#pragma omp for schedule(dynamic, 256) nowait
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(total); ++k) {
      const auto i = static_cast<std::size_t>(k);
      Hit h;
      if (i < s_points.size()) {
        h = s_into_r.carry(s_points[i].at, my_deepest);
      } else {
        const SurfacePoint& r = r_points[i - s_points.size()];
        h = r_into_s.carry(r.at, my_deepest);
        if (h.part >= 0) h.part = r.part;  // the part of R is the point's
      }
      if (h.before(mine)) mine = h;
    }
#pragma omp critical
    {
      if (mine.before(best)) best = mine;
      deepest = std::max(deepest, my_deepest);
    }
  }
  return best;
}

}  // namespace

PenetrationResult penetration_sweep(const Assembly& assembly, const PenetrationRequest& request) {
  detail::check_request(request, "the penetration sweep");
  const double eps = request.tolerance;
  const Frame frame(request.direction);
  const Eigen::Vector3d& u = frame.u;
  PenetrationResult out;

  const Box3 box_s = detail::vertex_bounds(assembly, request.moving);
  const double travel =
      request.reference.empty() ? 0 : detail::clearing(box_s, detail::vertex_bounds(assembly, request.reference), u);
  const Footprint foot =
      detail::footprint_of(assembly, request.moving, frame, eps + 1e-9 * (1 + box_s.diagonal().norm()));
  const std::vector<std::size_t> near =
      detail::obstacles_near(assembly, request.moving, request.reference, frame, foot, eps);

  // the points: S's all, R's those over the footprint and ahead of S's back
  const Surfaces surfaces = surfaces_of(assembly, request, frame, foot, near);
  const double spacing = point_spacing(request, surfaces);
  std::vector<SurfacePoint> s_points, r_points;
  for (const SurfacePoints& surface : surfaces.s)
    surface.sample(
        spacing, [](const Eigen::Vector3d&) { return true; }, s_points);
  for (const SurfacePoints& surface : surfaces.r)
    surface.sample(
        spacing,
        [&](const Eigen::Vector3d& x) {
          const Eigen::Vector3d f = frame(x);
          return foot.over(f.x(), f.y()) && f.z() >= foot.z0;
        },
        r_points);
  out.points = s_points.size() + r_points.size();

  // each side's obstacles, over the region its points' paths reach
  const double reach = (kDeepestStart + 1) * eps;
  Box3 swept = box_s;
  swept.extend(Box3(box_s.min() + travel * u, box_s.max() + travel * u));
  const Box3 r_region(swept.min().array() - reach, swept.max().array() + reach);
  const Box3 s_region(box_s.min().array() - reach, box_s.max().array() + reach);
  const double across = std::max(spacing, std::max(foot.x1 - foot.x0, foot.y1 - foot.y0) / 256);
  const Obstacles r_side(assembly, frame, foot, across, near, r_region, eps);
  const Obstacles s_side(assembly, frame, foot, across, surfaces.moving, s_region, eps);
  const Side s_into_r{assembly, frame, r_side.crossings, r_side.cells, s_side.crossings, s_side.cells, +1, travel, eps};
  const Side r_into_s{assembly, frame, s_side.crossings, s_side.cells, s_side.crossings, s_side.cells, -1, travel, eps};

  const Hit best = first_collision(s_into_r, r_into_s, s_points, r_points, out.deepest);
  if (best.part >= 0) {
    out.free = false;
    out.blocked_at = best.at;
    out.blocking_part = best.part;
    return out;
  }
  if (detail::below_floor(assembly, request.moving, request.reference, request.gravity, u, travel, eps))
    out.free = false, out.floor = true;
  return out;
}

}  // namespace blockplan
