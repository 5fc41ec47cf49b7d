// Prisms with holes. CGAL is seen only here: its constrained Delaunay triangulation triangulates
// polygons with holes robustly (exact predicates), which no code of ours should attempt.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cmath>
#include <list>

#include "blockplan/error.hpp"
#include "blockplan/primitives.hpp"

namespace blockplan {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;
  bool inside() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

double signed_area(const Polygon2& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return a / 2;
}

Polygon2 oriented(Polygon2 p, bool counter_clockwise) {
  if ((signed_area(p) > 0) != counter_clockwise) std::reverse(p.begin(), p.end());
  return p;
}

/// Flood the triangulation from the infinite face, counting constraint crossings (CGAL's polygon
/// with holes recipe): odd nesting = inside the region.
void mark_nesting(CDT& cdt) {
  std::list<CDT::Edge> border;
  auto flood = [&](CDT::Face_handle start, int level) {
    if (start->info().nesting != -1) return;
    std::list<CDT::Face_handle> queue{start};
    while (!queue.empty()) {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(CDT::Edge(f, i))) border.push_back(CDT::Edge(f, i));
        else queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
  }
}

/// Triangles (indices into the concatenated polygons, counter-clockwise) covering `polygons[0]`
/// minus the others.
std::vector<std::array<int, 3>> triangulate(const std::vector<const Polygon2*>& polygons,
                                            const std::vector<int>& first_index) {
  CDT cdt;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const Polygon2& poly = *polygons[p];
    std::vector<CDT::Vertex_handle> handles;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      CDT::Vertex_handle h = cdt.insert(K::Point_2(poly[i].x(), poly[i].y()));
      h->info() = first_index[p] + static_cast<int>(i);
      handles.push_back(h);
    }
    for (std::size_t i = 0; i < handles.size(); ++i)
      cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
  }
  BP_CHECK(
      cdt.number_of_vertices() ==
          [&] {
            std::size_t n = 0;
            for (auto* p : polygons) n += p->size();
            return n;
          }(),
      usage, "prism polygons share points or cross each other");
  mark_nesting(cdt);
  std::vector<std::array<int, 3>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info().inside()) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return out;
}

}  // namespace

Polygon2 circle_polygon(const Eigen::Vector2d& centre, double radius, int segments, double phase) {
  BP_CHECK(segments >= 3 && radius > 0, usage, "circle needs segments ≥ 3 and a positive radius");
  Polygon2 p;
  for (int s = 0; s < segments; ++s) {
    const double a = phase + 2 * M_PI * s / segments;
    p.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  return p;
}

Polygon2 rectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
}

TriMesh make_prism(const Polygon2& outer_in, const std::vector<PrismHole>& holes_in, double z0, double z1) {
  BP_CHECK(outer_in.size() >= 3 && z1 > z0, usage, "prism needs a polygon and z1 > z0");
  const Polygon2 outer = oriented(outer_in, true);
  std::vector<PrismHole> holes = holes_in;
  for (auto& h : holes) {
    h.polygon = oriented(h.polygon, false);  // clockwise: the hole's inside is to the right
    BP_CHECK(h.z_from >= z0 && h.z_to <= z1 && h.z_to > h.z_from && (h.z_from == z0 || h.z_to == z1), usage,
             "a prism hole must span part of [z0, z1] and reach the top or the bottom");
  }
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> tris;
  auto ring = [&](const Polygon2& poly, double z) {
    const int first = static_cast<int>(points.size());
    for (const auto& q : poly) points.emplace_back(q.x(), q.y(), z);
    return first;
  };
  // walls: for an edge a→b the outward side is on the right (outer CCW, holes CW)
  auto walls = [&](const Polygon2& poly, int bottom, int top) {
    const int n = static_cast<int>(poly.size());
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      tris.push_back({bottom + i, bottom + j, top + j});
      tris.push_back({bottom + i, top + j, top + i});
    }
  };
  const int outer_bottom = ring(outer, z0), outer_top = ring(outer, z1);
  walls(outer, outer_bottom, outer_top);
  std::vector<int> hole_bottom, hole_top;
  for (const auto& h : holes) {
    hole_bottom.push_back(ring(h.polygon, h.z_from));
    hole_top.push_back(ring(h.polygon, h.z_to));
    walls(h.polygon, hole_bottom.back(), hole_top.back());
  }
  // a cap over `outer` minus the holes open on that side; `up` faces +z
  auto cap = [&](bool top) {
    std::vector<const Polygon2*> polys{&outer};
    std::vector<int> first{top ? outer_top : outer_bottom};
    for (std::size_t h = 0; h < holes.size(); ++h)
      if (top ? holes[h].z_to == z1 : holes[h].z_from == z0) {
        polys.push_back(&holes[h].polygon);
        first.push_back(top ? hole_top[h] : hole_bottom[h]);
      }
    for (auto t : triangulate(polys, first)) tris.push_back(top ? t : std::array<int, 3>{t[0], t[2], t[1]});
  };
  cap(true);
  cap(false);
  for (std::size_t h = 0; h < holes.size(); ++h) {  // floors of blind holes face up, ceilings down
    const bool floor = holes[h].z_from > z0, ceiling = holes[h].z_to < z1;
    if (floor)
      for (auto t : triangulate({&holes[h].polygon}, {hole_bottom[h]})) tris.push_back(t);
    if (ceiling)
      for (auto t : triangulate({&holes[h].polygon}, {hole_top[h]})) tris.push_back({t[0], t[2], t[1]});
  }
  return TriMesh::from_lists(points, tris);
}

}  // namespace blockplan
