// Support polygons and resting poses, with CGAL's convex hulls (seen only here).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_3.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3_to_face_graph.h>
#include <CGAL/spatial_sort.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "blockplan/stability.hpp"
#include "hull_poses.hpp"

namespace blockplan {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;
using HullMesh = CGAL::Surface_mesh<Point3>;

/// Two directions spanning the plane perpendicular to `normal` (unit): a right-handed frame seen
/// from the side `normal` points away from.
struct PlaneFrame {
  Eigen::Vector3d e1, e2;
  explicit PlaneFrame(const Eigen::Vector3d& normal) : e1(normal.unitOrthogonal()), e2(normal.cross(e1)) {}
  Point2 project(const Eigen::Vector3d& p) const { return {p.dot(e1), p.dot(e2)}; }
};

/// Signed distance from `c` to the boundary of the convex hull of `points` (positive inside), and
/// the hull's corners in order. A hull of one or two corners has no inside: minus the distance.
double hull_margin(std::vector<Point2>& points, const Point2& c, std::vector<Point2>& hull) {
  hull.clear();
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));  // counter-clockwise
  if (hull.empty()) return -std::numeric_limits<double>::infinity();
  if (hull.size() == 1) return -std::sqrt(CGAL::squared_distance(c, hull[0]));
  if (hull.size() == 2) return -std::sqrt(CGAL::squared_distance(c, Kernel::Segment_2(hull[0], hull[1])));
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Point2& a = hull[k];
    const Point2& b = hull[(k + 1) % hull.size()];
    const double ex = b.x() - a.x(), ey = b.y() - a.y();
    const double left = (ex * (c.y() - a.y()) - ey * (c.x() - a.x())) / std::hypot(ex, ey);
    margin = std::min(margin, left);
  }
  return margin;
}

/// The height of a box's lowest corner against gravity: a lower bound for anything inside it.
double lowest_height(const Box3& box, const Eigen::Vector3d& gravity) {
  double low = 0;
  for (int a = 0; a < 3; ++a) low += -gravity[a] * (gravity[a] > 0 ? box.max()[a] : box.min()[a]);
  return low;
}

}  // namespace

double floor_height(const Assembly& assembly, const std::vector<std::size_t>& parts, const Eigen::Vector3d& gravity) {
  // Each part's bounding box bounds its lowest vertex from below (exactly, when gravity runs along an
  // axis): scan vertices only of parts whose box reaches below the lowest vertex found so far, the
  // lowest box first. Not sorted: at 10,000 parts the sort, once per removal check, was 8 % of a plan.
  thread_local std::vector<double> bound;
  bound.clear();
  std::size_t first = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    bound.push_back(lowest_height(assembly.parts[parts[k]].mass.bounds, gravity));
    if (bound[k] < bound[first]) first = k;
  }
  auto lowest_vertex = [&](std::size_t k) { return (-assembly.parts[parts[k]].mesh.vertices * gravity).minCoeff(); };
  double lowest = std::numeric_limits<double>::infinity();
  if (parts.empty()) return lowest;
  lowest = lowest_vertex(first);
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (bound[k] < lowest) lowest = std::min(lowest, lowest_vertex(k));
  return lowest;
}

Eigen::Vector3d centre_of_mass(const Assembly& assembly, const std::vector<std::size_t>& parts) {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0;
  for (std::size_t p : parts) {
    moment += assembly.parts[p].mass.volume * assembly.parts[p].mass.centroid;
    mass += assembly.parts[p].mass.volume;
  }
  return moment / mass;
}

Support support_on_floor(const Assembly& assembly, const std::vector<std::size_t>& parts,
                         const Eigen::Vector3d& gravity, double floor, double tolerance) {
  Support s;
  s.centre_of_mass = centre_of_mass(assembly, parts);
  const PlaneFrame frame(-gravity);
  std::vector<Point2> touching;
  for (std::size_t p : parts) {
    // a part whose box stands clear of the floor has no vertex on it
    if (lowest_height(assembly.parts[p].mass.bounds, gravity) > floor + tolerance) continue;
    const Vertices& v = assembly.parts[p].mesh.vertices;
    for (Eigen::Index i = 0; i < v.rows(); ++i) {
      const Eigen::Vector3d x = v.row(i).transpose();
      if (-gravity.dot(x) <= floor + tolerance) touching.push_back(frame.project(x));
    }
  }
  std::vector<Point2> hull;
  s.margin = hull_margin(touching, frame.project(s.centre_of_mass), hull);
  for (const Point2& q : hull) s.polygon.push_back(q.x() * frame.e1 + q.y() * frame.e2 - floor * gravity);
  s.stable = hull.size() >= 3 && s.margin > tolerance;
  return s;
}

std::vector<StandingCheck> falling_pieces(const Assembly& assembly, const LiaisonGraph& graph,
                                          const std::vector<std::size_t>& parts, const Eigen::Vector3d& gravity,
                                          double floor, double tolerance) {
  std::vector<StandingCheck> out;
  for (auto& piece : connected_pieces(graph, parts)) {
    Support s = support_on_floor(assembly, piece, gravity, floor, tolerance);
    if (!s.stable) out.push_back({false, std::move(piece), std::move(s)});
  }
  return out;
}

StandingCheck check_standing(const Assembly& assembly, const LiaisonGraph& graph, const std::vector<std::size_t>& parts,
                             const Eigen::Vector3d& gravity, double floor, double tolerance) {
  for (auto& piece : connected_pieces(graph, parts)) {
    Support s = support_on_floor(assembly, piece, gravity, floor, tolerance);
    if (!s.stable) return {false, std::move(piece), std::move(s)};
  }
  return {};
}

StandingCheck newly_falling(const Assembly& assembly, const LiaisonGraph& graph, const std::vector<std::size_t>& moving,
                            const std::vector<std::size_t>& before, const std::vector<std::size_t>& after,
                            const Eigen::Vector3d& gravity, double floor, double tolerance) {
  // A piece of `after` that touches no moving part was the same piece before, on the same floor: if
  // it does not stand now it did not then, and nothing moving held it. Only the others can count
  // (a grid of a hundred pumps, none standing as assembled, built a hundred support polygons for
  // every set checked).
  std::vector<char> touches_moving(assembly.parts.size(), 0);
  for (std::size_t p : touching(graph, moving, after)) touches_moving[p] = 1;
  std::vector<StandingCheck> falling;
  for (auto& piece : connected_pieces(graph, after)) {
    if (std::none_of(piece.begin(), piece.end(), [&](std::size_t p) { return touches_moving[p]; })) continue;
    Support s = support_on_floor(assembly, piece, gravity, floor, tolerance);
    if (!s.stable) falling.push_back({false, std::move(piece), std::move(s)});
  }
  if (falling.empty()) return {};
  std::vector<int> piece_of(assembly.parts.size(), -1);
  const std::vector<std::vector<std::size_t>> pieces_before = connected_pieces(graph, before);
  for (std::size_t k = 0; k < pieces_before.size(); ++k)
    for (std::size_t p : pieces_before[k]) piece_of[p] = static_cast<int>(k);
  std::vector<char> is_moving(assembly.parts.size(), 0);
  for (std::size_t p : moving) is_moving[p] = 1;
  const double kHoldsUp = std::sin(6 * M_PI / 180);
  for (StandingCheck& f : falling) {
    const std::vector<std::size_t>& was = pieces_before[static_cast<std::size_t>(piece_of[f.falling.front()])];
    if (support_on_floor(assembly, was, gravity, floor, tolerance).stable) return std::move(f);
    // held up by `moving`: a normal from a moving part into a part of the piece that stays
    std::vector<std::size_t> staying;
    for (std::size_t p : was)
      if (!is_moving[p]) staying.push_back(p);
    for (const Eigen::Vector3d& n : constraint_normals(graph, staying, moving))
      if (n.dot(-gravity) > kHoldsUp) return std::move(f);
  }
  return {};
}

namespace {

Eigen::Vector3d to_eigen(const Point3& p) { return {p.x(), p.y(), p.z()}; }

/// The unit normal of a face of the hull made of coplanar facets, from its boundary alone: the sum
/// of (p − c) × (q − c) over its boundary edges p → q (c its smallest corner), taken in sorted order.
/// The facets' own area vectors sum to the same up to rounding, but CGAL triangulates a planar face
/// differently from run to run (its containers follow where nodes were allocated, which depends on
/// the threads): a quad's two diagonals gave gravities differing in the last bit, and plans with them.
/// Zero for a face whose corners are collinear to within rounding (see resting_poses).
Eigen::Vector3d boundary_normal(const HullMesh& hull, const std::vector<HullMesh::Face_index>& group) {
  std::vector<char> in_group(hull.number_of_faces(), 0);
  for (auto f : group) in_group[f.idx()] = 1;
  using Corner = std::array<double, 3>;
  auto corner = [&](HullMesh::Vertex_index v) {
    return Corner{hull.point(v).x(), hull.point(v).y(), hull.point(v).z()};
  };
  std::vector<std::pair<Corner, Corner>> edges;
  for (auto f : group)
    for (auto h : hull.halfedges_around_face(hull.halfedge(f))) {
      const auto across = hull.face(hull.opposite(h));
      if (across != HullMesh::null_face() && in_group[across.idx()]) continue;
      edges.emplace_back(corner(hull.source(h)), corner(hull.target(h)));
    }
  std::sort(edges.begin(), edges.end());
  const Eigen::Vector3d c(edges.front().first.data());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& [p, q] : edges) sum += (Eigen::Vector3d(p.data()) - c).cross(Eigen::Vector3d(q.data()) - c);
  return sum.normalized();
}

/// The convex hull of `points` as a closed mesh, outward facing; false when they span no solid.
/// Taken from a triangulation of the points rather than from `convex_hull_3`: its quickhull is
/// quadratic on rings of points, which is what a finely divided turned part is (a 20,000-sided
/// shaft: 120 s, its triangulation 0.15 s). Points on a hull face that are not corners of it stay
/// on the mesh; resting_poses merges the faces by normal anyway.
bool triangulated_hull(std::vector<Point3> points, HullMesh& hull) {
  if (points.size() < 4) return false;
  // Inserted in input order, the shaft took 32 s: each point of its second ring sees a fan of
  // facets back to the first. Along a space-filling curve (a fixed-seed shuffle: deterministic),
  // each new point sees a few.
  CGAL::spatial_sort(points.begin(), points.end());
  const CGAL::Triangulation_3<Kernel> triangulation(points.begin(), points.end());
  if (triangulation.dimension() < 3) return false;
  CGAL::convex_hull_3_to_face_graph(triangulation, hull);
  return true;
}

/// `points` less those inside or on the hull of their extremes along the 26 directions of a cube's
/// faces, edges and corners (Akl and Toussaint's throw-away) other than its corners: none of them is
/// a corner of the whole hull. A triangulation has to insert every point it is given, and keeps
/// those on a hull face as corners of facets: over the rc-car's plan this keeps 351,000 of 2.4
/// million points; a wall of bricks, whose faces hold every brick's corners, keeps the wall's.
std::vector<Point3> drop_inner_points(const std::vector<Point3>& points) {
  // the 26 directions, and for each the first point reaching farthest along it, in one pass
  std::array<std::array<int, 3>, 26> directions;
  std::size_t d = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (dx != 0 || dy != 0 || dz != 0) directions[d++] = {dx, dy, dz};
  std::array<std::size_t, 26> best{};
  std::array<double, 26> reach;
  reach.fill(-std::numeric_limits<double>::infinity());
  double scale = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point3& p = points[i];
    scale = std::max({scale, std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const auto& [dx, dy, dz] = directions[k];
      if (const double r = dx * p.x() + dy * p.y() + dz * p.z(); r > reach[k]) reach[k] = r, best[k] = i;
    }
  }
  std::vector<Point3> extremes;
  for (std::size_t i : best) extremes.push_back(points[i]);
  HullMesh inner;
  if (!triangulated_hull(extremes, inner)) return points;
  struct Facet {
    Eigen::Vector3d normal;  // outward, unit
    double offset;
    std::array<Point3, 3> corners;
  };
  std::vector<Facet> facets;
  for (auto f : inner.faces()) {
    std::array<Point3, 3> c;
    std::size_t k = 0;
    for (auto v : inner.vertices_around_face(inner.halfedge(f)))
      if (k < 3) c[k++] = inner.point(v);
    const Eigen::Vector3d u = to_eigen(c[1]) - to_eigen(c[0]), w = to_eigen(c[2]) - to_eigen(c[0]), area = u.cross(w);
    // A sliver's normal is rounding, and a wrong plane would drop a corner: keep every point. Else
    // the normal is good to 1e-10 rad, and 1e-9 of the coordinates' size is beyond its rounding.
    if (!(area.norm() >= 1e-6 * u.norm() * w.norm())) return points;
    const Eigen::Vector3d n = area.normalized();
    facets.push_back({n, n.dot(to_eigen(c[0])), c});
  }
  std::sort(extremes.begin(), extremes.end());
  const double margin = 1e-9 * scale;
  std::vector<Point3> kept;
  std::vector<const Facet*> near;  // the facets whose plane a point is within rounding of
  for (const Point3& p : points) {
    const Eigen::Vector3d x = to_eigen(p);
    bool outside = false;
    near.clear();
    for (const Facet& q : facets) {
      const double height = q.normal.dot(x) - q.offset;
      if (height > margin) {
        outside = true;
        break;
      }
      if (height >= -margin) near.push_back(&q);
    }
    // within rounding of a facet's plane, the exact predicate decides (beyond it the height does,
    // as above: only the near facets can put the point outside); a corner of the extremes' hull
    // stays (it may be a corner of the whole). A wall of bricks has most of its corners on the
    // planes of its faces, each exactly: the exact predicate on every facet was a third of its poses.
    if (!outside && !near.empty())
      outside = std::binary_search(extremes.begin(), extremes.end(), p) ||
                std::any_of(near.begin(), near.end(), [&](const Facet* q) {
                  return CGAL::orientation(q->corners[0], q->corners[1], q->corners[2], p) == CGAL::POSITIVE;
                });
    if (outside) kept.push_back(p);
  }
  return kept;
}

/// The convex hull of `points` (see triangulated_hull), from the points that can be its corners.
bool solid_hull(const std::vector<Point3>& points, HullMesh& hull) {
  return triangulated_hull(drop_inner_points(points), hull);
}

/// The corner a facet's cycle starts at is where CGAL put its halfedge, which differs between runs;
/// the cross product of the same triangle from another corner differs in the last bit. So the cycle
/// starts at its smallest corner (same orientation), and the normal is the same in every run.
Eigen::Vector3d face_normal(const HullMesh& hull, HullMesh::Face_index f) {
  std::vector<Eigen::Vector3d> c;
  for (auto v : hull.vertices_around_face(hull.halfedge(f))) c.push_back(to_eigen(hull.point(v)));
  const auto smallest = std::min_element(c.begin(), c.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  std::rotate(c.begin(), smallest, c.end());
  return Eigen::Vector3d((c[1] - c[0]).cross(c[2] - c[0]));  // CGAL orients hull facets outward
}

/// The facet's three corners, sorted: ties between equal normals.
using FacetCorners = std::array<std::array<double, 3>, 3>;
FacetCorners corner_key(const HullMesh& hull, HullMesh::Face_index f) {
  FacetCorners c{};
  std::size_t k = 0;
  for (auto v : hull.vertices_around_face(hull.halfedge(f)))
    if (k < 3) c[k++] = {hull.point(v).x(), hull.point(v).y(), hull.point(v).z()};
  std::sort(c.begin(), c.end());
  return c;
}

/// The hull's facets merged into its faces: a flood across edges while the normal stays within
/// 1e-4 rad of the seed's (coplanar facets of one face differ only by rounding). CGAL's facet order
/// follows where its nodes were allocated, so it differs between runs of one process: seeds go in
/// the order of their normals (computed once: a flat face of a triangulated hull is many facets of
/// one normal, and the sort compares them often), then of their corners.
class HullFaces {
 public:
  explicit HullFaces(const HullMesh& hull)
      : hull_(hull), normal_of_(hull.number_of_faces()), corners_of_(hull.number_of_faces()) {
    by_normal_.assign(hull.faces().begin(), hull.faces().end());
    for (auto f : by_normal_) normal_of_[f.idx()] = face_normal(hull, f), corners_of_[f.idx()] = corner_key(hull, f);
    std::sort(by_normal_.begin(), by_normal_.end(), [&](HullMesh::Face_index x, HullMesh::Face_index y) {
      const Eigen::Vector3d& a = normal_of_[x.idx()];
      const Eigen::Vector3d& b = normal_of_[y.idx()];
      if (a != b) return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
      return corners_of_[x.idx()] < corners_of_[y.idx()];
    });
  }

  /// Each face's facets, in seed order.
  std::vector<std::vector<HullMesh::Face_index>> faces() const {
    std::vector<std::vector<HullMesh::Face_index>> out;
    std::vector<char> seen(hull_.number_of_faces(), 0);
    for (auto seed : by_normal_)
      if (!seen[seed.idx()]) out.push_back(flood(seed, seen));
    return out;
  }

 private:
  std::vector<HullMesh::Face_index> flood(HullMesh::Face_index seed, std::vector<char>& seen) const {
    const Eigen::Vector3d n0 = normal_of_[seed.idx()].normalized();
    std::vector<HullMesh::Face_index> stack{seed}, group;
    seen[seed.idx()] = 1;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      group.push_back(f);
      for (auto h : hull_.halfedges_around_face(hull_.halfedge(f))) {
        const auto g = hull_.face(hull_.opposite(h));
        if (g == HullMesh::null_face() || seen[g.idx()]) continue;
        if (normal_of_[g.idx()].normalized().dot(n0) < std::cos(1e-4) && !coplanar_across(h)) continue;
        seen[g.idx()] = 1;
        stack.push_back(g);
      }
    }
    return group;
  }

  /// Exactly coplanar neighbours belong together whatever their rounded normals say: a point exactly
  /// on a hull face or edge stays on the triangulated hull (triangulated_hull) and can make slivers
  /// whose cross products are all rounding (the pipeline property test found one of 1e-24 m² in
  /// coordinates of 1e-3 m), which the normals alone would cut out of their face.
  bool coplanar_across(HullMesh::Halfedge_index h) const {
    const auto across = hull_.opposite(h);
    return CGAL::coplanar(hull_.point(hull_.source(h)), hull_.point(hull_.target(h)),
                          hull_.point(hull_.target(hull_.next(h))), hull_.point(hull_.target(hull_.next(across))));
  }

  const HullMesh& hull_;
  std::vector<HullMesh::Face_index> by_normal_;
  std::vector<Eigen::Vector3d> normal_of_;
  std::vector<FacetCorners> corners_of_;
};

/// The pose resting on a face of outward normal `n` at height `offset` along it, whose corners
/// (and maybe other points on it) are `corners` in `frame`, if the centre of mass lies more than
/// the tolerance inside their hull.
std::optional<RestingPose> pose_resting_on(std::vector<Point2>& corners, const PlaneFrame& frame,
                                           const Eigen::Vector3d& n, double offset, const Eigen::Vector3d& com,
                                           double tolerance) {
  std::vector<Point2> polygon;
  const double margin = hull_margin(corners, frame.project(com), polygon);
  if (polygon.size() < 3 || margin <= tolerance) return std::nullopt;
  RestingPose pose;
  pose.gravity = n;
  pose.support.stable = true;
  pose.support.margin = margin;
  pose.support.centre_of_mass = com;
  for (const Point2& q : polygon) pose.support.polygon.push_back(q.x() * frame.e1 + q.y() * frame.e2 + offset * n);
  return pose;
}

/// The pose resting on a face of the hull (its normal from its boundary, boundary_normal, so that
/// it is the same in every run), if the centre of mass lies more than the tolerance inside it.
std::optional<RestingPose> pose_on(const HullMesh& hull, const std::vector<HullMesh::Face_index>& face,
                                   const Eigen::Vector3d& com, double tolerance) {
  const Eigen::Vector3d n = boundary_normal(hull, face);
  // a face whose corners are collinear to within rounding has no area to stand on, and no
  // direction to give a frame
  if (n.isZero(0)) return std::nullopt;
  const PlaneFrame frame(-n);
  std::vector<Point2> corners;
  double offset = -std::numeric_limits<double>::infinity();
  for (auto f : face)
    for (auto v : hull.vertices_around_face(hull.halfedge(f))) {
      corners.push_back(frame.project(to_eigen(hull.point(v))));
      offset = std::max(offset, n.dot(to_eigen(hull.point(v))));
    }
  return pose_resting_on(corners, frame, n, offset, com, tolerance);
}

/// `points` as CGAL's.
std::vector<Point3> cgal_points(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Point3> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

}  // namespace

void detail::append_vertices(const TriMesh& mesh, std::vector<Eigen::Vector3d>& points) {
  const Vertices& v = mesh.vertices;
  points.reserve(points.size() + static_cast<std::size_t>(v.rows()));
  for (Eigen::Index i = 0; i < v.rows(); ++i) points.emplace_back(v(i, 0), v(i, 1), v(i, 2));
}

std::vector<Eigen::Vector3d> detail::hull_corners(const std::vector<Eigen::Vector3d>& points) {
  HullMesh hull;
  if (!solid_hull(cgal_points(points), hull)) return points;  // flat: every point may count in a union's hull
  std::vector<Eigen::Vector3d> out;
  for (auto v : hull.vertices()) out.push_back(to_eigen(hull.point(v)));
  // in a fixed order, whatever order CGAL's containers hold them in
  std::sort(out.begin(), out.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return out;
}

std::vector<RestingPose> detail::resting_poses_of(const std::vector<Eigen::Vector3d>& points,
                                                  const Eigen::Vector3d& centre_of_mass, double tolerance) {
  std::vector<RestingPose> poses;
  HullMesh hull;
  if (!solid_hull(cgal_points(points), hull)) return poses;  // flat: no solid to rest
  for (const auto& face : HullFaces(hull).faces())
    if (std::optional<RestingPose> pose = pose_on(hull, face, centre_of_mass, tolerance))
      poses.push_back(std::move(*pose));
  std::sort(poses.begin(), poses.end(), [](const RestingPose& a, const RestingPose& b) {
    return std::lexicographical_compare(a.gravity.data(), a.gravity.data() + 3, b.gravity.data(), b.gravity.data() + 3);
  });
  return poses;
}

std::optional<RestingPose> detail::pose_facing_axis(const std::vector<Eigen::Vector3d>& points,
                                                    const Eigen::Vector3d& centre_of_mass,
                                                    const Eigen::Vector3d& normal, double tolerance) {
  int axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  const double sense = normal[axis];
  if (std::abs(sense) != 1 || normal[(axis + 1) % 3] != 0 || normal[(axis + 2) % 3] != 0 || points.size() < 3)
    return std::nullopt;
  Box3 box;
  double top = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : points) {
    box.extend(p);
    top = std::max(top, sense * p[axis]);
  }
  const double gap = 1e-3 * box.diagonal().norm();
  std::vector<Point2> corners;
  // boundary_normal gives such a face exactly this normal, its other components +0
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = sense;
  const PlaneFrame frame(-n);
  for (const Eigen::Vector3d& p : points) {
    const double height = sense * p[axis];
    if (height == top) corners.push_back(frame.project(p));
    else if (height > top - gap) return std::nullopt;  // a facet nearly on the plane: the hull decides
  }
  return pose_resting_on(corners, frame, n, top, centre_of_mass, tolerance);
}

std::vector<RestingPose> resting_poses(const Assembly& assembly, const std::vector<std::size_t>& parts,
                                       double tolerance) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t p : parts) detail::append_vertices(assembly.parts[p].mesh, points);
  return detail::resting_poses_of(points, centre_of_mass(assembly, parts), tolerance);
}

}  // namespace blockplan
