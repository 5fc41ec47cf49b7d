// The sampled sweep (sampled_sweep.hpp). Everything happens in a frame whose third axis is the
// direction u: a ray along u is then a point (x, y) of the plane across it, a triangle is a 2-D
// triangle with a height over it, and "the ray meets the triangle" is a 2-D inside test. Triangles
// are binned into a grid over the moving set's footprint, the only part of the plane a ray of
// either kind can be in.
#include "blockplan/sampled_sweep.hpp"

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

}  // namespace

SampledSweepResult sampled_sweep(const Assembly& assembly, const SampledSweepRequest& request) {
  detail::check_request(request, "the sampled sweep");
  const double eps = request.tolerance;
  const Frame frame(request.direction);
  const Eigen::Vector3d& u = frame.u;
  SampledSweepResult out;

  std::vector<char> moving(assembly.parts.size(), 0);
  for (std::size_t p : request.moving) moving[p] = 1;
  const Box3 box_s = vertex_bounds(assembly, request.moving);
  double spacing = request.spacing > 0 ? request.spacing : box_s.diagonal().norm() / 48;
  if (request.spacing <= 0) {
    const double rays = sample_count(assembly, request.moving, spacing);
    if (rays > kMaxRays) spacing *= std::sqrt(rays / kMaxRays);
  }

  // S in the frame: its footprint (x, y) and how far back along u it starts
  const detail::Footprint foot =
      detail::footprint_of(assembly, request.moving, frame, eps + 1e-9 * (1 + box_s.diagonal().norm()));
  // a set smaller than the tolerance (a speck) is padded to many times its size: the spacing follows
  // the padded footprint, or the rest's samples over it would number millions
  if (request.spacing <= 0) spacing = std::max(spacing, std::max(foot.x1 - foot.x0, foot.y1 - foot.y0) / 48);
  out.spacing = spacing;
  const double x0 = foot.x0, y0 = foot.y0, x1 = foot.x1, y1 = foot.y1, z0 = foot.z0;
  const std::vector<std::size_t> near =
      detail::obstacles_near(assembly, request.moving, request.reference, frame, foot, eps);

  // Grids: R's triangles facing back against u (a ray of S enters R through them) and S's facing
  // along u (a ray from R going back enters S through them).
  detail::FootprintGrid r_faces(foot, spacing), s_faces(foot, spacing);
  auto bin = [&](std::size_t part, detail::FootprintGrid& grid, double facing) {
    const TriMesh& m = assembly.parts[part].mesh;
    for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
      const double along = outward(assembly, part, t).dot(u);
      if (facing * along > 1e-12) grid.insert({frame, m, t, static_cast<int>(part), along});
    }
  };
  for (std::size_t r : near) bin(r, r_faces, -1);
  for (std::size_t s : request.moving)
    if (!below_tolerance(assembly.parts[s], eps)) bin(s, s_faces, +1);

  // the rays: each sample moved ε inside its own part
  struct Ray {
    Eigen::Vector3d at;  ///< in the frame
    int part;            ///< the part it was sampled on
    bool from_s;
  };
  std::vector<Ray> rays;
  // A triangle of R is sampled only where it lies over the footprint (clipped to it), so that a
  // large part beside a small set costs what the footprint holds, not its whole surface.
  auto add_samples = [&](std::size_t part, bool from_s) {
    const TriMesh& m = assembly.parts[part].mesh;
    // only the edges a kept sample can be near: over the footprint, not wholly behind S
    const detail::FeatureEdgeIndex features(m, eps, spacing, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      const Eigen::Vector3d fa = frame(a), fb = frame(b);
      return std::max(fa.x(), fb.x()) >= x0 - eps && std::min(fa.x(), fb.x()) <= x1 + eps &&
             std::max(fa.y(), fb.y()) >= y0 - eps && std::min(fa.y(), fb.y()) <= y1 + eps &&
             (from_s || std::max(fa.z(), fb.z()) >= z0 - eps);
    });
    for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
      const Eigen::Vector3d n = outward(assembly, part, t);
      if (n.isZero()) continue;
      auto cast = [&](const Eigen::Vector3d& p) {
        if (features.near(p)) return;
        const Eigen::Vector3d f = frame(p - eps * n);
        if (f.x() >= x0 && f.x() <= x1 && f.y() >= y0 && f.y() <= y1)
          rays.push_back({f, static_cast<int>(part), from_s});
      };
      if (from_s) {
        detail::sample_triangle(m.corner(t, 0), m.corner(t, 1), m.corner(t, 2), spacing, cast);
        continue;
      }
      std::vector<Eigen::Vector3d> piece =
          detail::clip_to_footprint(frame, {m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}, foot);
      if (piece.size() < 3) continue;
      double ahead = -kInfinity;
      for (const Eigen::Vector3d& x : piece) ahead = std::max(ahead, u.dot(x));
      if (ahead < z0) continue;  // behind S: S never reaches it
      for (std::size_t k = 1; k + 1 < piece.size(); ++k)
        detail::sample_triangle(piece[0], piece[k], piece[k + 1], spacing, cast);
    }
  };
  if (!near.empty()) {
    for (std::size_t s : request.moving)
      if (!below_tolerance(assembly.parts[s], eps)) add_samples(s, true);
    for (std::size_t r : near) add_samples(r, false);
  }
  out.rays = rays.size();

  // the nearest hit over all rays; reduced per thread, then in a fixed order, so any thread count
  // gives the same answer
  std::pair<double, int> best{kInfinity, -1};
  auto better = [](const std::pair<double, int>& x, const std::pair<double, int>& y) {
    return x.first < y.first || (x.first == y.first && x.second < y.second);
  };
#pragma omp parallel
  {
    std::pair<double, int> mine{kInfinity, -1};
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(rays.size()); ++k) {
      const Ray& ray = rays[static_cast<std::size_t>(k)];
      // S going along +u meets the R face ahead of its sample, or the R sample meets the S face behind it
      std::pair<double, int> hit = ray.from_s ? r_faces.first_ahead(ray.at, +1) : s_faces.first_ahead(ray.at, -1);
      if (!ray.from_s && hit.second >= 0) hit.second = ray.part;  // R's part is the sample's
      if (hit.second >= 0 && better(hit, mine)) mine = hit;
    }
#pragma omp critical
    if (better(mine, best)) best = mine;
  }
  if (best.first < kInfinity) {
    out.free = false;
    out.blocked_at = best.first;
    out.blocking_part = best.second;
    return out;
  }

  // the floor
  const double travel = request.reference.empty() ? 0 : clearing(box_s, vertex_bounds(assembly, request.reference), u);
  if (below_floor(assembly, request.moving, request.reference, request.gravity, u, travel, eps))
    out.free = false, out.floor = true;
  return out;
}

}  // namespace blockplan
