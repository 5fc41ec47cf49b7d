// The checks' frame, footprint and footprint grid (footprint.hpp).
#include "footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "blockplan/error.hpp"

namespace blockplan::detail {
namespace {

constexpr int kMaxCells = 128;  ///< per side of the grid

}  // namespace

void check_request(const LineCheckRequest& request, const char* check) {
  BP_CHECK(request.tolerance > 0, usage, check << " needs a positive tolerance");
  BP_CHECK(request.direction.norm() > 0, usage, check << " needs a direction");
  BP_CHECK(!request.moving.empty(), usage, check << " needs a moving set");
}

Frame::Frame(const Eigen::Vector3d& direction) : u(direction.normalized()) {
  const Eigen::Vector3d helper = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = u.cross(helper).normalized();
  e2 = u.cross(e1);
}

FlatTriangle::FlatTriangle(const Frame& frame, const TriMesh& m, Eigen::Index t, int part_, double facing_)
    : a(frame(m.corner(t, 0))), b(frame(m.corner(t, 1))), c(frame(m.corner(t, 2))), part(part_), facing(facing_) {
  det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
}

bool FlatTriangle::height_at(double x, double y, double& z, double slack) const {
  const double l1 = ((b.x() - x) * (c.y() - y) - (c.x() - x) * (b.y() - y)) / det;
  const double l2 = ((c.x() - x) * (a.y() - y) - (a.x() - x) * (c.y() - y)) / det;
  const double l3 = 1 - l1 - l2;
  if (l1 < -slack || l2 < -slack || l3 < -slack) return false;
  z = l1 * a.z() + l2 * b.z() + l3 * c.z();
  return true;
}

Footprint footprint_of(const Assembly& assembly, const std::vector<std::size_t>& moving, const Frame& frame,
                       double pad) {
  Footprint f;
  for (std::size_t p : moving) {
    const auto& v = assembly.parts[p].mesh.vertices;
    for (Eigen::Index i = 0; i < v.rows(); ++i) {
      const Eigen::Vector3d x = frame(v.row(i).transpose());
      f.x0 = std::min(f.x0, x.x()), f.x1 = std::max(f.x1, x.x()), f.y0 = std::min(f.y0, x.y());
      f.y1 = std::max(f.y1, x.y()), f.z0 = std::min(f.z0, x.z());
    }
  }
  f.x0 -= pad, f.y0 -= pad, f.x1 += pad, f.y1 += pad, f.z0 -= pad;
  return f;
}

FootprintGrid::FootprintGrid(const Footprint& footprint, double spacing) : footprint_(footprint) {
  const double extent = std::max(footprint.x1 - footprint.x0, footprint.y1 - footprint.y0);
  n_ = std::clamp(static_cast<int>(std::ceil(extent / (2 * spacing))), 1, kMaxCells);
  cell_ = std::max(extent / n_, 1e-300);
  cells_.resize(static_cast<std::size_t>(n_) * n_);
}

int FootprintGrid::index(double v, double origin) const {
  return std::clamp(static_cast<int>(std::floor((v - origin) / cell_)), 0, n_ - 1);
}

void FootprintGrid::insert(const FlatTriangle& t) {
  if (t.det == 0) return;
  const double tx0 = std::min({t.a.x(), t.b.x(), t.c.x()}), tx1 = std::max({t.a.x(), t.b.x(), t.c.x()});
  const double ty0 = std::min({t.a.y(), t.b.y(), t.c.y()}), ty1 = std::max({t.a.y(), t.b.y(), t.c.y()});
  if (!footprint_.meets(tx0, ty0, tx1, ty1)) return;
  const int i0 = index(tx0, footprint_.x0), i1 = index(tx1, footprint_.x0);
  const int j0 = index(ty0, footprint_.y0), j1 = index(ty1, footprint_.y0);
  const auto id = static_cast<std::uint32_t>(triangles_.size());
  triangles_.push_back(t);
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j) cells_[static_cast<std::size_t>(i) * n_ + j].push_back(id);
}

const std::vector<std::uint32_t>* FootprintGrid::cell_at(double x, double y) const {
  const double fx = (x - footprint_.x0) / cell_, fy = (y - footprint_.y0) / cell_;
  if (fx < 0 || fy < 0 || fx > n_ || fy > n_) return nullptr;
  const int i = std::min(static_cast<int>(fx), n_ - 1), j = std::min(static_cast<int>(fy), n_ - 1);
  return &cells_[static_cast<std::size_t>(i) * n_ + j];
}

std::pair<double, int> FootprintGrid::first_ahead(const Eigen::Vector3d& p, double sign) const {
  std::pair<double, int> best{kInfinity, -1};
  over(p.x(), p.y(), [&](const FlatTriangle& t, double z) {
    const double ahead = sign * (z - p.z());
    if (ahead > 0 && (ahead < best.first || (ahead == best.first && t.part < best.second))) best = {ahead, t.part};
  });
  return best;
}

std::vector<Eigen::Vector3d> clip_to_footprint(const Frame& frame, std::vector<Eigen::Vector3d> polygon,
                                               const Footprint& f) {
  const std::array<std::pair<Eigen::Vector3d, double>, 4> sides{
      {{-frame.e1, -f.x0}, {frame.e1, f.x1}, {-frame.e2, -f.y0}, {frame.e2, f.y1}}};  // inside: n·x ≤ d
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

bool below_tolerance(const Part& part, double eps) {
  return (part.mass.bounds.max() - part.mass.bounds.min()).maxCoeff() < 2 * eps;
}

Eigen::Vector3d outward(const Assembly& a, std::size_t p, Eigen::Index t) {
  const TriMesh& m = a.parts[p].mesh;
  Eigen::Vector3d n = (m.corner(t, 1) - m.corner(t, 0)).cross(m.corner(t, 2) - m.corner(t, 0));
  if (a.parts[p].mass.volume < 0) n = -n;
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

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
  // the parts' bounds as found at load (verify asks this of the whole rest at every step: a pass
  // over every vertex made a 10,000-part replay quadratic); the vertices where they were not found
  Box3 box;
  for (std::size_t p : parts) {
    const Part& part = a.parts[p];
    if (!part.mass.bounds.isEmpty() || part.mesh.vertex_count() == 0) {
      box.extend(part.mass.bounds);
      continue;
    }
    const auto& v = part.mesh.vertices;
    for (Eigen::Index i = 0; i < v.rows(); ++i) box.extend(Eigen::Vector3d(v.row(i).transpose()));
  }
  return box;
}

namespace {

/// How far along g the part's lowest point lies: at most as far as its bounds' corner that way, so
/// the vertices are asked only when that could beat `beat`.
double lowest_along(const Part& part, const Eigen::Vector3d& g, double beat) {
  const Box3& box = part.mass.bounds;
  if (!box.isEmpty() && box.center().dot(g) + 0.5 * box.sizes().dot(g.cwiseAbs()) <= beat) return beat;
  return part.mesh.vertex_count() ? std::max(beat, (part.mesh.vertices * g).maxCoeff()) : beat;
}

}  // namespace

std::vector<std::size_t> obstacles_near(const Assembly& a, const std::vector<std::size_t>& moving,
                                        const std::vector<std::size_t>& reference, const Frame& frame,
                                        const Footprint& footprint, double eps) {
  std::vector<char> in_s(a.parts.size(), 0), fastened_to_s(a.parts.size(), 0);
  for (std::size_t p : moving) in_s[p] = 1;
  for (const Joint& j : a.joints)
    if (in_s[j.a] != in_s[j.b]) fastened_to_s[in_s[j.a] ? j.b : j.a] = 1;
  std::vector<std::size_t> near;
  for (std::size_t r : reference) {
    if (in_s[r] || fastened_to_s[r] || below_tolerance(a.parts[r], eps)) continue;
    const Box3& b = a.parts[r].mass.bounds;
    double bx0 = kInfinity, by0 = kInfinity, bx1 = -kInfinity, by1 = -kInfinity, bz1 = -kInfinity;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d f = frame(b.corner(static_cast<Box3::CornerType>(k)));
      bx0 = std::min(bx0, f.x()), bx1 = std::max(bx1, f.x()), by0 = std::min(by0, f.y()), by1 = std::max(by1, f.y());
      bz1 = std::max(bz1, f.z());
    }
    if (footprint.meets(bx0, by0, bx1, by1) && bz1 >= footprint.z0) near.push_back(r);
  }
  return near;
}

bool below_floor(const Assembly& a, const std::vector<std::size_t>& moving, const std::vector<std::size_t>& reference,
                 const Eigen::Vector3d& gravity, const Eigen::Vector3d& u, double travel, double eps) {
  // S may go down by as much as it stands above the lowest point of S ∪ R
  const Eigen::Vector3d g = gravity.normalized();
  double lowest_s = -kInfinity;
  for (std::size_t p : moving) lowest_s = lowest_along(a.parts[p], g, lowest_s);
  double floor = lowest_s;
  for (std::size_t r : reference) floor = lowest_along(a.parts[r], g, floor);
  return lowest_s + travel * g.dot(u) > floor + eps;
}

}  // namespace blockplan::detail
