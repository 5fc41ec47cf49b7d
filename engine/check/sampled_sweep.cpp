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

#include "blockplan/error.hpp"

namespace blockplan {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxRays = 200000;
constexpr int kMaxCells = 128;  ///< per side of the grid

/// Coordinates across (x, y) and along (z) the direction.
struct Frame {
  Eigen::Vector3d e1, e2, u;
  explicit Frame(const Eigen::Vector3d& direction) : u(direction.normalized()) {
    const Eigen::Vector3d helper = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    e1 = u.cross(helper).normalized();
    e2 = u.cross(e1);
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return {e1.dot(x), e2.dot(x), u.dot(x)}; }
};

/// A triangle in the frame, with what the inside test needs precomputed.
struct FlatTriangle {
  Eigen::Vector3d a, b, c;  ///< in the frame
  double det;               ///< twice the signed 2-D area
  int part;

  /// The height of the triangle over (x, y), if (x, y) is inside it (edges included).
  bool height_at(double x, double y, double& z) const {
    const double l1 = ((b.x() - x) * (c.y() - y) - (c.x() - x) * (b.y() - y)) / det;
    const double l2 = ((c.x() - x) * (a.y() - y) - (a.x() - x) * (c.y() - y)) / det;
    const double l3 = 1 - l1 - l2;
    if (l1 < 0 || l2 < 0 || l3 < 0) return false;
    z = l1 * a.z() + l2 * b.z() + l3 * c.z();
    return true;
  }
};

/// The footprint grid: triangle indices per cell.
class Grid {
 public:
  Grid(double x0, double y0, double x1, double y1, double spacing) : x0_(x0), y0_(y0) {
    const double extent = std::max(x1 - x0, y1 - y0);
    n_ = std::clamp(static_cast<int>(std::ceil(extent / (2 * spacing))), 1, kMaxCells);
    cell_ = std::max(extent / n_, 1e-300);
    cells_.resize(static_cast<std::size_t>(n_) * n_);
  }
  void insert(const FlatTriangle& t) {
    const int i0 = index(std::min({t.a.x(), t.b.x(), t.c.x()}), x0_),
              i1 = index(std::max({t.a.x(), t.b.x(), t.c.x()}), x0_);
    const int j0 = index(std::min({t.a.y(), t.b.y(), t.c.y()}), y0_),
              j1 = index(std::max({t.a.y(), t.b.y(), t.c.y()}), y0_);
    const auto id = static_cast<std::uint32_t>(triangles_.size());
    triangles_.push_back(t);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) cells_[static_cast<std::size_t>(i) * n_ + j].push_back(id);
  }
  /// The nearest triangle ahead of (x, y, z) along +z (sign +1) or −z (sign −1): distance, part.
  std::pair<double, int> first_ahead(const Eigen::Vector3d& p, double sign) const {
    std::pair<double, int> best{kInfinity, -1};
    const double fx = (p.x() - x0_) / cell_, fy = (p.y() - y0_) / cell_;
    if (fx < 0 || fy < 0 || fx > n_ || fy > n_) return best;
    const int i = std::min(static_cast<int>(fx), n_ - 1), j = std::min(static_cast<int>(fy), n_ - 1);
    for (std::uint32_t id : cells_[static_cast<std::size_t>(i) * n_ + j]) {
      const FlatTriangle& t = triangles_[id];
      double z;
      if (!t.height_at(p.x(), p.y(), z)) continue;
      const double ahead = sign * (z - p.z());
      if (ahead > 0 && (ahead < best.first || (ahead == best.first && t.part < best.second))) best = {ahead, t.part};
    }
    return best;
  }

 private:
  int index(double v, double origin) const {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_)), 0, n_ - 1);
  }
  double x0_, y0_, cell_;
  int n_;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<FlatTriangle> triangles_;
};

/// Points on triangle (a, b, c) no farther than about `spacing` apart: rows from the corner facing
/// the shortest edge, so that a sliver gets a row of points rather than a square grid of them.
template <class Visit>
void sample_triangle(Eigen::Vector3d a, Eigen::Vector3d b, Eigen::Vector3d c, double spacing, Visit&& visit) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  if (ab <= bc && ab <= ca) std::swap(a, c);  // apex c faces ab
  else if (ca <= ab && ca <= bc) std::swap(a, b);
  // now bc is the shortest edge and a the apex facing it
  const int rows = std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm(), (c - a).norm()) / spacing)));
  for (int i = 0; i < rows; ++i) {
    const double s = (i + 0.5) / rows;
    const Eigen::Vector3d p = a + s * (b - a), q = a + s * (c - a);
    const int across = std::max(1, static_cast<int>(std::ceil((q - p).norm() / spacing)));
    for (int k = 0; k < across; ++k) visit(Eigen::Vector3d(p + ((k + 0.5) / across) * (q - p)));
  }
}

/// The part of a triangle (world coordinates) that lies over the rectangle [x0, x1] × [y0, y1] of
/// the frame's plane: a convex polygon on the triangle's plane, empty if they do not meet.
std::vector<Eigen::Vector3d> clip_to_footprint(const Frame& frame, std::vector<Eigen::Vector3d> polygon, double x0,
                                               double y0, double x1, double y1) {
  const std::array<std::pair<Eigen::Vector3d, double>, 4> sides{
      {{-frame.e1, -x0}, {frame.e1, x1}, {-frame.e2, -y0}, {frame.e2, y1}}};  // inside: n·x ≤ d
  for (const auto& [n, d] : sides) {
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector3d& x = polygon[k];
      const Eigen::Vector3d& y = polygon[(k + 1) % polygon.size()];
      const double fx = n.dot(x) - d, fy = n.dot(y) - d;
      if (fx <= 0) kept.push_back(x);
      if ((fx < 0 && fy > 0) || (fx > 0 && fy < 0)) kept.push_back(x + (fx / (fx - fy)) * (y - x));
    }
    polygon = std::move(kept);
    if (polygon.empty()) break;
  }
  return polygon;
}

/// Per triangle of a mesh: bit k (0–2) if its edge from corner k to k+1 is a feature edge (a
/// border, or a fold of more than kFoldDeg between its two triangles), bit 3 + k if corner k lies on
/// one. A sample moved ε inside along its own face's normal is ε deep only away from such edges:
/// within ε of a fold it is as near the other face, and a fit that overlaps the other part there by
/// less than ε (two tessellations of one bore) would count as a collision.
constexpr double kFoldDeg = 10;
std::vector<std::uint8_t> feature_flags(const TriMesh& m) {
  const Eigen::Index tris = m.triangle_count();
  std::vector<std::array<long long, 3>> edges;  // (low vertex, high vertex, triangle · 3 + k)
  edges.reserve(static_cast<std::size_t>(tris) * 3);
  std::vector<Eigen::Vector3d> normals(static_cast<std::size_t>(tris));
  for (Eigen::Index t = 0; t < tris; ++t) {
    const Eigen::Vector3d n = (m.corner(t, 1) - m.corner(t, 0)).cross(m.corner(t, 2) - m.corner(t, 0));
    normals[static_cast<std::size_t>(t)] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int v = m.triangles(t, k), w = m.triangles(t, (k + 1) % 3);
      edges.push_back({std::min(v, w), std::max(v, w), t * 3 + k});
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(tris), 0);
  std::vector<char> feature_vertex(static_cast<std::size_t>(m.vertex_count()), 0);
  const double cos_fold = std::cos(kFoldDeg * M_PI / 180);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
    bool feature = j - i != 2;
    if (!feature)
      feature = normals[static_cast<std::size_t>(edges[i][2] / 3)].dot(
                    normals[static_cast<std::size_t>(edges[i + 1][2] / 3)]) < cos_fold;
    if (feature)
      for (std::size_t k = i; k < j; ++k) {
        flags[static_cast<std::size_t>(edges[k][2] / 3)] |= static_cast<std::uint8_t>(1u << (edges[k][2] % 3));
        feature_vertex[static_cast<std::size_t>(edges[k][0])] = feature_vertex[static_cast<std::size_t>(edges[k][1])] =
            1;
      }
    i = j;
  }
  for (Eigen::Index t = 0; t < tris; ++t)
    for (int k = 0; k < 3; ++k)
      if (feature_vertex[static_cast<std::size_t>(m.triangles(t, k))])
        flags[static_cast<std::size_t>(t)] |= static_cast<std::uint8_t>(8u << k);
  return flags;
}

/// Whether p (on triangle t) lies within ε of one of the triangle's feature edges or corners.
bool near_feature(const TriMesh& m, Eigen::Index t, std::uint8_t flags, const Eigen::Vector3d& p, double eps) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a = m.corner(t, k), b = m.corner(t, (k + 1) % 3);
    if ((flags & (8u << k)) && (p - a).norm() < eps) return true;
    if (flags & (1u << k)) {
      const Eigen::Vector3d ab = b - a;
      const double s = std::clamp(ab.dot(p - a) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      if ((p - (a + s * ab)).norm() < eps) return true;
    }
  }
  return false;
}

double sample_count(const Assembly& a, const std::vector<std::size_t>& parts, double spacing) {
  double area = 0;
  for (std::size_t p : parts) area += a.parts[p].mass.area;
  return area / (spacing * spacing);
}

/// A part that fits in a cube of edge 2ε: every point of it lies within ε of its surface, so nothing
/// can be ε deep inside it, nor it ε deep inside anything; the engines' sweeps may pass through it.
bool below_tolerance(const Part& part, double eps) {
  return (part.mass.bounds.max() - part.mass.bounds.min()).maxCoeff() < 2 * eps;
}

/// Outward unit normal of triangle t of part p (the mesh's winding, turned if the part is inside out).
Eigen::Vector3d outward(const Assembly& a, std::size_t p, Eigen::Index t) {
  const TriMesh& m = a.parts[p].mesh;
  Eigen::Vector3d n = (m.corner(t, 1) - m.corner(t, 0)).cross(m.corner(t, 2) - m.corner(t, 0));
  if (a.parts[p].mass.volume < 0) n = -n;
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

/// How far a box must go along u until it clears `fixed` for good (0 if it already does).
double clearing(const Box3& moving, const Box3& fixed, const Eigen::Vector3d& u) {
  double best = kInfinity;
  for (int k = 0; k < 3; ++k) {
    if (u[k] > 0) best = std::min(best, std::max(0.0, (fixed.max()[k] - moving.min()[k]) / u[k]));
    else if (u[k] < 0) best = std::min(best, std::max(0.0, (fixed.min()[k] - moving.max()[k]) / u[k]));
    if (moving.min()[k] > fixed.max()[k] || moving.max()[k] < fixed.min()[k]) return 0;
  }
  return best;
}

Box3 vertex_bounds(const Assembly& a, const std::vector<std::size_t>& parts) {
  Box3 box;
  for (std::size_t p : parts) {
    const auto& v = a.parts[p].mesh.vertices;
    for (Eigen::Index i = 0; i < v.rows(); ++i) box.extend(Eigen::Vector3d(v.row(i).transpose()));
  }
  return box;
}

}  // namespace

SampledSweepResult sampled_sweep(const Assembly& assembly, const SampledSweepRequest& request) {
  BP_CHECK(request.tolerance > 0, usage, "the sampled sweep needs a positive tolerance");
  BP_CHECK(request.direction.norm() > 0, usage, "the sampled sweep needs a direction");
  BP_CHECK(!request.moving.empty(), usage, "the sampled sweep needs a moving set");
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
  double x0 = kInfinity, y0 = kInfinity, x1 = -kInfinity, y1 = -kInfinity, z0 = kInfinity;
  for (std::size_t p : request.moving) {
    const auto& v = assembly.parts[p].mesh.vertices;
    for (Eigen::Index i = 0; i < v.rows(); ++i) {
      const Eigen::Vector3d f = frame(v.row(i).transpose());
      x0 = std::min(x0, f.x()), x1 = std::max(x1, f.x()), y0 = std::min(y0, f.y()), y1 = std::max(y1, f.y());
      z0 = std::min(z0, f.z());
    }
  }
  const double pad = eps + 1e-9 * (1 + box_s.diagonal().norm());
  x0 -= pad, y0 -= pad, x1 += pad, y1 += pad, z0 -= pad;
  // a set smaller than the tolerance (a speck) is padded to many times its size: the spacing follows
  // the padded footprint, or the rest's samples over it would number millions
  if (request.spacing <= 0) spacing = std::max(spacing, std::max(x1 - x0, y1 - y0) / 48);

  out.spacing = spacing;

  // the parts of R that S can meet: not fastened to S, in the footprint, reaching ahead of S's back
  std::vector<char> fastened_to_s(assembly.parts.size(), 0);
  for (const Joint& j : assembly.joints)
    if (moving[j.a] != moving[j.b]) fastened_to_s[moving[j.a] ? j.b : j.a] = 1;
  std::vector<std::size_t> near;
  for (std::size_t r : request.reference) {
    if (moving[r] || below_tolerance(assembly.parts[r], eps)) continue;
    if (fastened_to_s[r]) continue;
    const Box3& b = assembly.parts[r].mass.bounds;
    double bx0 = kInfinity, by0 = kInfinity, bx1 = -kInfinity, by1 = -kInfinity, bz1 = -kInfinity;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d f = frame(b.corner(static_cast<Box3::CornerType>(k)));
      bx0 = std::min(bx0, f.x()), bx1 = std::max(bx1, f.x()), by0 = std::min(by0, f.y()), by1 = std::max(by1, f.y());
      bz1 = std::max(bz1, f.z());
    }
    if (bx1 < x0 || bx0 > x1 || by1 < y0 || by0 > y1 || bz1 < z0) continue;
    near.push_back(r);
  }

  // Grids: R's triangles facing back against u (a ray of S enters R through them) and S's facing
  // along u (a ray from R going back enters S through them).
  Grid r_faces(x0, y0, x1, y1, spacing), s_faces(x0, y0, x1, y1, spacing);
  auto bin = [&](std::size_t part, Grid& grid, double facing) {
    const TriMesh& m = assembly.parts[part].mesh;
    for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
      if (facing * outward(assembly, part, t).dot(u) <= 1e-12) continue;
      FlatTriangle f{frame(m.corner(t, 0)), frame(m.corner(t, 1)), frame(m.corner(t, 2)), 0, static_cast<int>(part)};
      f.det = (f.b.x() - f.a.x()) * (f.c.y() - f.a.y()) - (f.c.x() - f.a.x()) * (f.b.y() - f.a.y());
      if (f.det == 0) continue;
      if (std::max({f.a.x(), f.b.x(), f.c.x()}) < x0 || std::min({f.a.x(), f.b.x(), f.c.x()}) > x1 ||
          std::max({f.a.y(), f.b.y(), f.c.y()}) < y0 || std::min({f.a.y(), f.b.y(), f.c.y()}) > y1)
        continue;
      grid.insert(f);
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
    const std::vector<std::uint8_t> features = feature_flags(m);
    for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
      const Eigen::Vector3d n = outward(assembly, part, t);
      if (n.isZero()) continue;
      const std::uint8_t flags = features[static_cast<std::size_t>(t)];
      auto cast = [&](const Eigen::Vector3d& p) {
        if (flags && near_feature(m, t, flags, p, eps)) return;
        const Eigen::Vector3d f = frame(p - eps * n);
        if (f.x() >= x0 && f.x() <= x1 && f.y() >= y0 && f.y() <= y1)
          rays.push_back({f, static_cast<int>(part), from_s});
      };
      if (from_s) {
        sample_triangle(m.corner(t, 0), m.corner(t, 1), m.corner(t, 2), spacing, cast);
        continue;
      }
      std::vector<Eigen::Vector3d> piece =
          clip_to_footprint(frame, {m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}, x0, y0, x1, y1);
      if (piece.size() < 3) continue;
      double ahead = -kInfinity;
      for (const Eigen::Vector3d& x : piece) ahead = std::max(ahead, u.dot(x));
      if (ahead < z0) continue;  // behind S: S never reaches it
      for (std::size_t k = 1; k + 1 < piece.size(); ++k)
        sample_triangle(piece[0], piece[k], piece[k + 1], spacing, cast);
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

  // the floor: S may go down by as much as it stands above the lowest point of S ∪ R
  const Eigen::Vector3d g = request.gravity.normalized();
  double lowest_s = -kInfinity, floor = -kInfinity;
  for (std::size_t p : request.moving) lowest_s = std::max(lowest_s, (assembly.parts[p].mesh.vertices * g).maxCoeff());
  floor = lowest_s;
  for (std::size_t r : request.reference) floor = std::max(floor, (assembly.parts[r].mesh.vertices * g).maxCoeff());
  const Box3 box_r = vertex_bounds(assembly, request.reference);
  const double travel = request.reference.empty() ? 0 : clearing(box_s, box_r, u);
  if (lowest_s + travel * g.dot(u) > floor + eps) out.free = false, out.floor = true;
  return out;
}

}  // namespace blockplan
