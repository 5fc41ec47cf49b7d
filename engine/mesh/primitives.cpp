#include "blockplan/primitives.hpp"

#include <cmath>
#include <map>

#include "blockplan/error.hpp"

namespace blockplan {

TriMesh make_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return make_cell_solid({lo.x(), hi.x()}, {lo.y(), hi.y()}, {lo.z(), hi.z()}, [](int, int, int) { return true; });
}

TriMesh make_cylinder(const Eigen::Vector3d& base, double radius, double height, int segments) {
  BP_CHECK(segments >= 3 && radius > 0 && height > 0, usage,
           "cylinder needs segments ≥ 3 and positive radius and height");
  TriMesh m;
  m.vertices.resize(2 * segments + 2, 3);
  const Polygon2 ring = circle_polygon(base.head<2>(), radius, segments);  // the points round holes use
  for (int s = 0; s < segments; ++s) {
    m.vertices.row(s) << ring[static_cast<std::size_t>(s)].x(), ring[static_cast<std::size_t>(s)].y(), base.z();
    m.vertices.row(segments + s) << ring[static_cast<std::size_t>(s)].x(), ring[static_cast<std::size_t>(s)].y(),
        base.z() + height;
  }
  const int bottom = 2 * segments, top = 2 * segments + 1;
  m.vertices.row(bottom) = base.transpose();
  m.vertices.row(top) << base.x(), base.y(), base.z() + height;
  m.triangles.resize(4 * segments, 3);
  for (int s = 0; s < segments; ++s) {
    const int n = (s + 1) % segments;
    m.triangles.row(4 * s + 0) << bottom, n, s;
    m.triangles.row(4 * s + 1) << top, segments + s, segments + n;
    m.triangles.row(4 * s + 2) << s, n, segments + n;
    m.triangles.row(4 * s + 3) << s, segments + n, segments + s;
  }
  return m;
}

TriMesh make_tetrahedron(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                         const Eigen::Vector3d& d) {
  TriMesh m;
  m.vertices.resize(4, 3);
  m.vertices << a.transpose(), b.transpose(), c.transpose(), d.transpose();
  const bool positive = (b - a).cross(c - a).dot(d - a) > 0;
  m.triangles.resize(4, 3);
  if (positive) m.triangles << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  else m.triangles << 0, 1, 2, 0, 3, 1, 1, 3, 2, 0, 2, 3;
  return m;
}

TriMesh make_cell_solid(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& zs,
                        const std::function<bool(int, int, int)>& filled) {
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1,
            nz = static_cast<int>(zs.size()) - 1;
  BP_CHECK(nx >= 1 && ny >= 1 && nz >= 1, usage, "cell solid needs at least two planes per axis");
  auto cell = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k);
  };
  std::map<std::array<int, 3>, int> index;
  std::vector<Eigen::Vector3d> points;
  auto vertex = [&](int i, int j, int k) {
    auto [it, fresh] = index.emplace(std::array<int, 3>{i, j, k}, static_cast<int>(points.size()));
    if (fresh)
      points.emplace_back(xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)],
                          zs[static_cast<std::size_t>(k)]);
    return it->second;
  };
  std::vector<std::array<int, 3>> tris;
  // A face between a filled and an empty cell; corners counter-clockwise seen from the empty side.
  auto quad = [&](int a, int b, int c, int d) {
    tris.push_back({a, b, c});
    tris.push_back({a, c, d});
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        if (!cell(i, j, k)) continue;
        if (!cell(i - 1, j, k))
          quad(vertex(i, j, k), vertex(i, j, k + 1), vertex(i, j + 1, k + 1), vertex(i, j + 1, k));
        if (!cell(i + 1, j, k))
          quad(vertex(i + 1, j, k), vertex(i + 1, j + 1, k), vertex(i + 1, j + 1, k + 1), vertex(i + 1, j, k + 1));
        if (!cell(i, j - 1, k))
          quad(vertex(i, j, k), vertex(i + 1, j, k), vertex(i + 1, j, k + 1), vertex(i, j, k + 1));
        if (!cell(i, j + 1, k))
          quad(vertex(i, j + 1, k), vertex(i, j + 1, k + 1), vertex(i + 1, j + 1, k + 1), vertex(i + 1, j + 1, k));
        if (!cell(i, j, k - 1))
          quad(vertex(i, j, k), vertex(i, j + 1, k), vertex(i + 1, j + 1, k), vertex(i + 1, j, k));
        if (!cell(i, j, k + 1))
          quad(vertex(i, j, k + 1), vertex(i + 1, j, k + 1), vertex(i + 1, j + 1, k + 1), vertex(i, j + 1, k + 1));
      }
  return TriMesh::from_lists(points, tris);
}

TriMesh make_lathe(const Eigen::Vector3d& base, const Polygon2& profile, int segments) {
  BP_CHECK(segments >= 3 && profile.size() >= 3, usage, "lathe needs segments ≥ 3 and a profile of 3 points or more");
  std::vector<int> first(profile.size());  // the profile point's first vertex
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const double r = profile[i].x(), z = base.z() + profile[i].y();
    BP_CHECK(r >= 0, usage, "lathe profile point " << i << " has a negative radius");
    first[i] = static_cast<int>(points.size());
    if (r == 0) {
      points.emplace_back(base.x(), base.y(), z);
      continue;
    }
    for (int k = 0; k < segments; ++k) {
      const double angle = 2 * M_PI * k / segments;
      points.emplace_back(base.x() + r * std::cos(angle), base.y() + r * std::sin(angle), z);
    }
  }
  auto at = [&](std::size_t i, int k) { return profile[i].x() == 0 ? first[i] : first[i] + k % segments; };
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const std::size_t j = (i + 1) % profile.size();
    if (profile[i].x() == 0 && profile[j].x() == 0) continue;  // along the axis
    for (int k = 0; k < segments; ++k) {
      if (profile[i].x() != 0) triangles.push_back({at(i, k), at(j, k), at(i, k + 1)});
      if (profile[j].x() != 0) triangles.push_back({at(j, k), at(j, k + 1), at(i, k + 1)});
    }
  }
  TriMesh m = TriMesh::from_lists(points, triangles);
  if (mass_properties(m).volume < 0)
    for (Eigen::Index t = 0; t < m.triangle_count(); ++t) std::swap(m.triangles(t, 1), m.triangles(t, 2));
  return m;
}

}  // namespace blockplan
