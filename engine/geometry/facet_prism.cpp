// A facet's prism: its own planes first (facet_planes), then the silhouette of its neighbourhood
// (add_near_silhouette), then the clipping (first_contact).
#include "facet_prism.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace blockplan::detail {
namespace {

using Give = FacetPrism::Plane::Give;

/// The neighbourhood search gives up beyond this many facets (a mesh far finer than ε), and the
/// prism then keeps the older, safe rule: shared sides give way as the seam.
constexpr int kMaxNearFacets = 64;

/// A facet of the part, its corners gathered.
struct Corners {
  std::array<Eigen::Vector3d, kMaxFacetCorners> at;
  int n = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< of the corners
};

Corners corners_of(const PartFacets& part, std::size_t g) {
  Corners c;
  const ConvexFacets& facets = *part.facets;
  c.n = static_cast<int>(facets.corner_count(g));
  for (int k = 0; k < c.n; ++k) {
    c.at[k] = part.mesh->vertices.row(facets.corners[facets.first[g] + k]).transpose();
    c.centre += c.at[k] / c.n;
  }
  return c;
}

Eigen::Vector3d facet_normal(const PartFacets& part, std::size_t g) {
  return part.mesh->unit_normal(part.facets->seed[g]);
}

/// What lies across side k of facet g (global index): −1 the outside (silhouette), −2 the solid
/// (a concave edge to a face that does not sweep), or the sweeping facet that continues there.
std::int64_t across_side(const PartFacets& part, std::size_t g, int k, const Eigen::Vector3d& dir, double D,
                         double eps) {
  const ConvexFacets& facets = *part.facets;
  const TriMesh& mesh = *part.mesh;
  const std::int32_t t = facets.across[facets.first[g] + k];
  if (t < 0) return -1;
  if (sweeps(mesh.unit_normal(t), dir, D, eps))
    return facets.facet_of[part.first_triangle + static_cast<std::size_t>(t)];
  const std::size_t n = facets.corner_count(g);
  const std::int32_t p = facets.corners[facets.first[g] + k], q = facets.corners[facets.first[g] + (k + 1) % n];
  for (int c = 0; c < 3; ++c) {
    const std::int32_t v = mesh.triangles(t, c);
    if (v == p || v == q) continue;
    // concave: the neighbour's far corner stands in front of the facet's plane
    const double rise = facet_normal(part, g).dot(mesh.vertices.row(v) - mesh.vertices.row(p));
    return rise > 1e-6 * (mesh.vertices.row(q) - mesh.vertices.row(p)).norm() ? -2 : -1;
  }
  return -1;
}

/// The plane of side k of a facet swept along u, facing away from the facet, or none for a side
/// of no length.
std::optional<FacetPrism::Plane> side_plane(const Corners& c, int k, const Eigen::Vector3d& u, Give give) {
  const Eigen::Vector3d& p = c.at[k];
  Eigen::Vector3d m = (c.at[(k + 1) % c.n] - p).cross(u);
  const double length = m.norm();
  if (!(length > 0)) return std::nullopt;
  m /= length;
  if (m.dot(c.centre - p) > 0) m = -m;
  return FacetPrism::Plane{m, m.dot(p), give};
}

/// The facet's own planes: its start and end, and its sides. Fills `continuing` with the facets
/// across its shared sides.
void facet_planes(FacetPrism& prism, const PartFacets& part, std::size_t g, const Corners& c, double D, double eps,
                  std::vector<std::size_t>& continuing) {
  const Eigen::Vector3d& u = prism.u;
  prism.planes[0] = {-prism.normal, -prism.normal.dot(prism.a), Give::eps};
  prism.planes[1] = {prism.normal, prism.normal.dot(prism.a + D * u), Give::eps};
  prism.plane_count = 2;
  for (int k = 0; k < c.n; ++k) {
    const std::int64_t across = across_side(part, g, k, u, D, eps);
    if (across >= 0) continuing.push_back(static_cast<std::size_t>(across));
    const Give give = across == -1 ? Give::eps : across == -2 ? Give::none : Give::shared;
    if (const auto plane = side_plane(c, k, u, give)) prism.planes[prism.plane_count++] = *plane;
  }
}

/// Projected onto the plane across u: the facet's centre and the radius about it.
std::pair<Eigen::Vector3d, double> shadow_circle(const Corners& c, const Eigen::Vector3d& u) {
  auto across = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d { return x - x.dot(u) * u; };
  const Eigen::Vector3d centre = across(c.centre);
  double radius = 0;
  for (int k = 0; k < c.n; ++k) radius = std::max(radius, (across(c.at[k]) - centre).norm());
  return {centre, radius};
}

/// The silhouette sides of the sweeping facets within ε of facet g (in the shadow along u, reached
/// across shared sides), as planes that give way by ε, where they come within ε of the facet; false
/// if the neighbourhood is too large or not convex there (a silhouette side's line crossing the
/// facet: the union is not its sides' intersection, and the planes would cut into it).
bool add_near_silhouette(FacetPrism& prism, const PartFacets& part, std::size_t g, const Corners& own, double D,
                         double eps, std::vector<std::size_t>& queue) {
  const Eigen::Vector3d& u = prism.u;
  const auto [centre, radius] = shadow_circle(own, u);
  std::vector<std::size_t> seen{g};
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const std::size_t h = queue[next];
    if (std::find(seen.begin(), seen.end(), h) != seen.end()) continue;
    seen.push_back(h);
    if (seen.size() > kMaxNearFacets) return false;
    const Corners c = corners_of(part, h);
    const auto [other, reach] = shadow_circle(c, u);
    if ((other - centre).norm() > radius + reach + eps) continue;  // farther than ε: not near
    for (int k = 0; k < c.n; ++k) {
      const std::int64_t across = across_side(part, h, k, u, D, eps);
      if (across >= 0) queue.push_back(static_cast<std::size_t>(across));
      if (across != -1) continue;
      const auto plane = side_plane(c, k, u, Give::eps);
      if (!plane) continue;
      double highest = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < own.n; ++i) highest = std::max(highest, plane->n.dot(own.at[i]) - plane->d);
      if (highest > 0.05 * eps) return false;  // the side's line crosses the facet
      if (highest <= -eps) continue;           // it does not come within ε of the facet
      if (prism.plane_count == FacetPrism::kMaxPlanes) return false;
      prism.planes[prism.plane_count++] = *plane;
    }
  }
  return true;
}

}  // namespace

FacetPrism facet_prism(const PartFacets& part, std::size_t f, const Eigen::Vector3d& dir, double D, double eps) {
  const std::size_t g = part.first_facet + f;
  const Eigen::Vector3d normal = facet_normal(part, g);
  const Corners c = corners_of(part, g);
  FacetPrism prism;
  prism.a = c.at[0];
  prism.normal = normal;
  prism.u = dir;
  prism.rate = normal.dot(dir);
  double perimeter = 0, twice_area = 0;
  for (int k = 0; k < c.n; ++k) {
    perimeter += (c.at[(k + 1) % c.n] - c.at[k]).norm();
    twice_area += c.at[k].cross(c.at[(k + 1) % c.n]).dot(normal);
  }
  prism.quarter_inradius = perimeter > 0 ? 0.25 * std::abs(twice_area) / perimeter : 0;
  thread_local std::vector<std::size_t> queue;
  queue.clear();
  facet_planes(prism, part, g, c, D, eps, queue);
  const int own_planes = prism.plane_count;
  if (!queue.empty() && !add_near_silhouette(prism, part, g, c, D, eps, queue)) {
    // the older rule: shared sides give way as the seam, and no neighbour's silhouette is used
    prism.plane_count = own_planes;
    for (int i = 2; i < own_planes; ++i)
      if (prism.planes[i].give == Give::shared) prism.planes[i].give = Give::seam;
  }
  return prism;
}

double FacetPrism::first_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                                 double eps) const {
  // A triangle that faces the motion head-on (within 8°) is met face to face, not slid along: for
  // it a seam gives way by at most a quarter of the prism's inradius.
  const Eigen::Vector3d facing = (q - p).cross(r - p);
  const double seam = facing.dot(u) <= -0.99 * facing.norm() ? std::min(eps, quarter_inradius) : eps;
  std::array<double, kMaxPlanes> limit;
  for (int i = 0; i < plane_count; ++i) {
    const Give give = planes[i].give;
    limit[i] = planes[i].d - (give == Give::eps ? eps : give == Give::seam ? seam : 0);  // shared, none: 0
  }
  // Most triangles a query finds lie wholly outside one plane (nothing to clip) or wholly inside
  // all of them (nothing clipped): decided from the signs alone.
  bool inside = true;
  for (int i = 0; i < plane_count; ++i) {
    const Eigen::Vector3d& n = planes[i].n;
    const double fp = n.dot(p) - limit[i], fq = n.dot(q) - limit[i], fr = n.dot(r) - limit[i];
    if (fp > 0 && fq > 0 && fr > 0) return std::numeric_limits<double>::infinity();
    inside = inside && fp <= 0 && fq <= 0 && fr <= 0;
  }
  if (inside) return std::max(0.0, std::min({normal.dot(p - a), normal.dot(q - a), normal.dot(r - a)}) / rate);
  // Sutherland–Hodgman: each plane adds at most one corner
  std::array<Eigen::Vector3d, 3 + kMaxPlanes> buffer[2];
  int count = 3;
  buffer[0][0] = p, buffer[0][1] = q, buffer[0][2] = r;
  int from = 0;
  for (int i = 0; i < plane_count; ++i) {
    const auto& in = buffer[from];
    auto& out = buffer[1 - from];
    int kept = 0;
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector3d& x = in[k];
      const Eigen::Vector3d& y = in[(k + 1) % count];
      const double fx = planes[i].n.dot(x) - limit[i], fy = planes[i].n.dot(y) - limit[i];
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

}  // namespace blockplan::detail
