// The sampled sweep (sampled_sweep.hpp). Everything happens in a frame whose third axis is the
// direction u: a ray along u is then a point (x, y) of the plane across it, a triangle is a 2-D
// triangle with a height over it, and "the ray meets the triangle" is a 2-D inside test. Triangles
// are binned into a grid over the moving set's footprint, the only part of the plane a ray of
// either kind can be in.
#include "blockplan/sampled_sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "feature_edges.hpp"
#include "footprint.hpp"

namespace blockplan {
namespace {

using detail::below_floor;
using detail::below_tolerance;
using detail::clearing;
using detail::Frame;
using detail::kInfinity;
using detail::outward;
using detail::vertex_bounds;

constexpr std::size_t kMaxRays = 200000;

double sample_count(const Assembly& a, const std::vector<std::size_t>& parts, double spacing) {
  double area = 0;
  for (std::size_t p : parts) area += a.parts[p].mass.area;
  return area / (spacing * spacing);
}

/// A sample moved ε inside its own part, in the frame, cast along u (from S) or back (from R).
struct Ray {
  Eigen::Vector3d at;  ///< in the frame
  int part;            ///< the part it was sampled on
  bool from_s;
};

/// What every step of one sweep shares: the frame along u, S's footprint in it, the spacing of
/// the samples and the tolerance.
struct Setting {
  const Assembly& assembly;
  Frame frame;
  detail::Footprint foot;
  double spacing, eps;
};

/// S's footprint, and the spacing: the request's, else 1/48 of S's diagonal (fewer samples than
/// kMaxRays), and for a set smaller than the tolerance (a speck, padded to many times its size) at
/// least 1/48 of the padded footprint, or the rest's samples over it would number millions.
Setting setting_of(const Assembly& assembly, const SampledSweepRequest& request, const Box3& box_s) {
  const double eps = request.tolerance;
  const Frame frame(request.direction);
  double spacing = request.spacing > 0 ? request.spacing : box_s.diagonal().norm() / 48;
  if (request.spacing <= 0) {
    const double rays = sample_count(assembly, request.moving, spacing);
    if (rays > kMaxRays) spacing *= std::sqrt(rays / kMaxRays);
  }
  // S in the frame: its footprint (x, y) and how far back along u it starts
  const detail::Footprint foot =
      detail::footprint_of(assembly, request.moving, frame, eps + 1e-9 * (1 + box_s.diagonal().norm()));
  if (request.spacing <= 0) spacing = std::max(spacing, std::max(foot.x1 - foot.x0, foot.y1 - foot.y0) / 48);
  return {assembly, frame, foot, spacing, eps};
}

/// The triangles of `part` facing along u (facing +1) or back against it (−1), binned.
void bin_faces(const Setting& at, std::size_t part, double facing, detail::FootprintGrid& grid) {
  const TriMesh& m = at.assembly.parts[part].mesh;
  for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
    const double along = outward(at.assembly, part, t).dot(at.frame.u);
    if (facing * along > 1e-12) grid.insert({at.frame, m, t, static_cast<int>(part), along});
  }
}

/// The rays from `part`'s surface over the footprint, off its feature edges. A triangle of R is
/// sampled only where it lies over the footprint (clipped to it) and not wholly behind S, so that
/// a large part beside a small set costs what the footprint holds, not its whole surface.
void add_rays(const Setting& at, std::size_t part, bool from_s, std::vector<Ray>& rays) {
  const TriMesh& m = at.assembly.parts[part].mesh;
  const detail::Footprint& f = at.foot;
  const double eps = at.eps;
  // only the edges a kept sample can be near: over the footprint, not wholly behind S
  const detail::FeatureEdgeIndex features(m, eps, at.spacing, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d fa = at.frame(a), fb = at.frame(b);
    return std::max(fa.x(), fb.x()) >= f.x0 - eps && std::min(fa.x(), fb.x()) <= f.x1 + eps &&
           std::max(fa.y(), fb.y()) >= f.y0 - eps && std::min(fa.y(), fb.y()) <= f.y1 + eps &&
           (from_s || std::max(fa.z(), fb.z()) >= f.z0 - eps);
  });
  for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Vector3d n = outward(at.assembly, part, t);
    if (n.isZero()) continue;
    auto cast = [&](const Eigen::Vector3d& p) {
      if (features.near(p)) return;
      const Eigen::Vector3d x = at.frame(p - eps * n);
      if (x.x() >= f.x0 && x.x() <= f.x1 && x.y() >= f.y0 && x.y() <= f.y1)
        rays.push_back({x, static_cast<int>(part), from_s});
    };
    if (from_s) {
      detail::sample_triangle(m.corner(t, 0), m.corner(t, 1), m.corner(t, 2), at.spacing, cast);
      continue;
    }
    std::vector<Eigen::Vector3d> piece =
        detail::clip_to_footprint(at.frame, {m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}, f);
    if (piece.size() < 3) continue;
    double ahead = -kInfinity;
    for (const Eigen::Vector3d& x : piece) ahead = std::max(ahead, at.frame.u.dot(x));
    if (ahead < f.z0) continue;  // behind S: S never reaches it
    for (std::size_t k = 1; k + 1 < piece.size(); ++k)
      detail::sample_triangle(piece[0], piece[k], piece[k + 1], at.spacing, cast);
  }
}

/// The nearest hit over all rays (distance, part), or (∞, −1): S going along +u meets the R face
/// ahead of its sample, or the R sample meets the S face behind it. Reduced per thread, then in a
/// fixed order, so any thread count gives the same answer.
std::pair<double, int> nearest_hit(const std::vector<Ray>& rays, const detail::FootprintGrid& r_faces,
                                   const detail::FootprintGrid& s_faces) {
  std::pair<double, int> best{kInfinity, -1};
  auto better = [](const std::pair<double, int>& x, const std::pair<double, int>& y) {
    return x.first < y.first || (x.first == y.first && x.second < y.second);
  };
// (one thread inside another parallel region: verify checks steps side by side)
#pragma omp parallel if (!omp_in_parallel())
  {
    std::pair<double, int> mine{kInfinity, -1};
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(rays.size()); ++k) {
      const Ray& ray = rays[static_cast<std::size_t>(k)];
      std::pair<double, int> hit = ray.from_s ? r_faces.first_ahead(ray.at, +1) : s_faces.first_ahead(ray.at, -1);
      if (!ray.from_s && hit.second >= 0) hit.second = ray.part;  // R's part is the sample's
      if (hit.second >= 0 && better(hit, mine)) mine = hit;
    }
#pragma omp critical
    if (better(mine, best)) best = mine;
  }
  return best;
}

}  // namespace

SampledSweepResult sampled_sweep(const Assembly& assembly, const SampledSweepRequest& request) {
  detail::check_request(request, "the sampled sweep");
  const double eps = request.tolerance;
  const Box3 box_s = vertex_bounds(assembly, request.moving);
  const Setting at = setting_of(assembly, request, box_s);
  SampledSweepResult out;
  out.spacing = at.spacing;
  const std::vector<std::size_t> near =
      detail::obstacles_near(assembly, request.moving, request.reference, at.frame, at.foot, eps);

  // Grids: R's triangles facing back against u (a ray of S enters R through them) and S's facing
  // along u (a ray from R going back enters S through them).
  detail::FootprintGrid r_faces(at.foot, at.spacing), s_faces(at.foot, at.spacing);
  for (std::size_t r : near) bin_faces(at, r, -1, r_faces);
  for (std::size_t s : request.moving)
    if (!below_tolerance(assembly.parts[s], eps)) bin_faces(at, s, +1, s_faces);
  std::vector<Ray> rays;
  if (!near.empty()) {
    for (std::size_t s : request.moving)
      if (!below_tolerance(assembly.parts[s], eps)) add_rays(at, s, true, rays);
    for (std::size_t r : near) add_rays(at, r, false, rays);
  }
  out.rays = rays.size();
  if (const auto [distance, part] = nearest_hit(rays, r_faces, s_faces); part >= 0) {
    out.free = false;
    out.blocked_at = distance;
    out.blocking_part = part;
    return out;
  }
  // the floor
  const Eigen::Vector3d& u = at.frame.u;
  const double travel = request.reference.empty() ? 0 : clearing(box_s, vertex_bounds(assembly, request.reference), u);
  if (below_floor(assembly, request.moving, request.reference, request.gravity, u, travel, eps))
    out.free = false, out.floor = true;
  return out;
}

}  // namespace blockplan
