#include "boundary_repair.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace blockplan::detail {
namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

/// An edge used by exactly one triangle, as that triangle traverses it.
struct BoundaryEdge {
  int from, to;
  int triangle;
  int slot;  ///< the triangle's corner where the edge starts
};

std::vector<BoundaryEdge> boundary_edges(const TriMesh& mesh) {
  struct Use {
    int lo, hi, triangle, slot;
    bool operator<(const Use& o) const {
      return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : triangle < o.triangle;
    }
  };
  std::vector<Use> uses;
  uses.reserve(static_cast<std::size_t>(mesh.triangle_count()) * 3);
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(t, k), b = mesh.triangles(t, (k + 1) % 3);
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<int>(t), k});
    }
  std::sort(uses.begin(), uses.end());
  std::vector<BoundaryEdge> out;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    if (j - i == 1) {
      const Use& u = uses[i];
      out.push_back(
          {mesh.triangles(u.triangle, u.slot), mesh.triangles(u.triangle, (u.slot + 1) % 3), u.triangle, u.slot});
    }
    i = j;
  }
  return out;
}

Eigen::Vector3d vertex(const TriMesh& mesh, int v) { return mesh.vertices.row(v).transpose(); }

}  // namespace

std::size_t weld_within(TriMesh& mesh, double distance) {
  if (!(distance > 0) || mesh.vertex_count() == 0) return 0;
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> cells;
  std::vector<int> remap(static_cast<std::size_t>(mesh.vertex_count()));
  Vertices kept(mesh.vertex_count(), 3);
  int next = 0;
  // cells counted from the mesh's own corner: counted from the origin, a 10⁻⁹ m speck 1 km out has
  // cell indices beyond any integer (found by fuzz_pipeline: UBSan's float-cast-overflow). A cell
  // count beyond 2⁶² along an axis is capped; vertices there land in shared cells, still compared by distance.
  const Eigen::Vector3d corner = bounds_of(mesh).min();
  auto index = [&](double offset) {
    return static_cast<std::int64_t>(std::min(std::floor(offset / distance), 0x1p62));
  };
  auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - corner;
    return std::array<std::int64_t, 3>{index(d.x()), index(d.y()), index(d.z())};
  };
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.row(v).transpose();
    const auto c = cell_of(p);
    int found = -1;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (int r : it->second)
            if ((found < 0 || r < found) && (kept.row(r).transpose() - p).norm() <= distance) found = r;
        }
    if (found < 0) {
      found = next;
      kept.row(next++) = mesh.vertices.row(v);
      cells[c].push_back(found);
    }
    remap[static_cast<std::size_t>(v)] = found;
  }
  return keep_vertices(mesh, kept, next, remap);
}

std::size_t keep_vertices(TriMesh& mesh, Vertices& kept, int count, const std::vector<int>& remap) {
  const auto merged = static_cast<std::size_t>(mesh.vertex_count() - count);
  kept.conservativeResize(count, 3);
  mesh.vertices = std::move(kept);
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) mesh.triangles(t, k) = remap[static_cast<std::size_t>(mesh.triangles(t, k))];
  return merged;
}

std::size_t split_tjunctions(TriMesh& mesh, double distance) {
  std::size_t splits = 0;
  // A triangle is split along one edge per pass; its other edges survive whole in the new
  // triangles and are split in a later pass. Three passes reach every edge of a triangle.
  for (int pass = 0; pass < 4; ++pass) {
    const auto boundary = boundary_edges(mesh);
    if (boundary.empty()) break;
    std::vector<int> on_boundary;
    for (const BoundaryEdge& e : boundary) on_boundary.push_back(e.from), on_boundary.push_back(e.to);
    std::sort(on_boundary.begin(), on_boundary.end());
    on_boundary.erase(std::unique(on_boundary.begin(), on_boundary.end()), on_boundary.end());
    std::sort(on_boundary.begin(), on_boundary.end(), [&](int a, int b) {
      return mesh.vertices(a, 0) != mesh.vertices(b, 0) ? mesh.vertices(a, 0) < mesh.vertices(b, 0) : a < b;
    });
    std::vector<double> xs;
    for (int v : on_boundary) xs.push_back(mesh.vertices(v, 0));

    std::vector<char> taken(static_cast<std::size_t>(mesh.triangle_count()), 0);
    std::vector<Eigen::Vector3i> added;
    std::vector<char> drop(static_cast<std::size_t>(mesh.triangle_count()), 0);
    for (const BoundaryEdge& e : boundary) {
      if (taken[static_cast<std::size_t>(e.triangle)]) continue;
      const Eigen::Vector3d p = vertex(mesh, e.from), q = vertex(mesh, e.to), d = q - p;
      const double length2 = d.squaredNorm();
      if (!(length2 > 0)) continue;
      const double lo = std::min(p.x(), q.x()) - distance, hi = std::max(p.x(), q.x()) + distance;
      std::vector<std::pair<double, int>> inner;  // (parameter along p→q, vertex)
      for (auto it = std::lower_bound(xs.begin(), xs.end(), lo); it != xs.end() && *it <= hi; ++it) {
        const int v = on_boundary[static_cast<std::size_t>(it - xs.begin())];
        if (v == e.from || v == e.to) continue;
        const Eigen::Vector3d x = vertex(mesh, v);
        const double s = (x - p).dot(d) / length2;
        const double along = std::sqrt(length2);
        if (s * along <= distance || (1 - s) * along <= distance) continue;  // at an end: welding's job
        if ((p + s * d - x).norm() <= distance) inner.emplace_back(s, v);
      }
      if (inner.empty()) continue;
      std::sort(inner.begin(), inner.end());
      taken[static_cast<std::size_t>(e.triangle)] = 1;
      drop[static_cast<std::size_t>(e.triangle)] = 1;
      const int r = mesh.triangles(e.triangle, (e.slot + 2) % 3);
      int from = e.from;
      for (const auto& [s, v] : inner) {
        added.emplace_back(from, v, r);
        from = v;
        ++splits;
      }
      added.emplace_back(from, e.to, r);
    }
    if (added.empty()) break;
    Triangles next(mesh.triangle_count() - static_cast<Eigen::Index>(std::count(drop.begin(), drop.end(), 1)) +
                       static_cast<Eigen::Index>(added.size()),
                   3);
    Eigen::Index out = 0;
    for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
      if (!drop[static_cast<std::size_t>(t)]) next.row(out++) = mesh.triangles.row(t);
    for (const Eigen::Vector3i& t : added) next.row(out++) = t.transpose();
    mesh.triangles = std::move(next);
  }
  return splits;
}

namespace {

/// The boundary's loops, as edge indices in walking order, over the undirected boundary graph (each
/// vertex of a loop has even degree); `closed` false if some vertex has odd degree or a walk ends.
std::vector<std::vector<int>> boundary_loops(const std::vector<BoundaryEdge>& boundary, bool& closed) {
  std::unordered_map<int, std::vector<int>> edges_at;  // vertex → boundary edges, ascending
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    edges_at[boundary[k].from].push_back(static_cast<int>(k));
    edges_at[boundary[k].to].push_back(static_cast<int>(k));
  }
  for (const auto& [v, list] : edges_at)
    if (list.size() % 2) closed = false;
  std::vector<std::vector<int>> loops;
  std::vector<char> used(boundary.size(), 0);
  for (std::size_t first = 0; first < boundary.size() && closed; ++first) {
    if (used[first]) continue;
    std::vector<int> loop{static_cast<int>(first)};
    used[first] = 1;
    const int start = boundary[first].from;
    int at = boundary[first].to;
    while (at != start) {
      int next = -1;
      for (int k : edges_at[at])
        if (!used[static_cast<std::size_t>(k)]) {
          next = k;
          break;
        }
      if (next < 0) {
        closed = false;
        break;
      }
      used[static_cast<std::size_t>(next)] = 1;
      loop.push_back(next);
      const BoundaryEdge& e = boundary[static_cast<std::size_t>(next)];
      at = e.from == at ? e.to : e.from;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// What closes a loop: one triangle for three edges, else a fan around the centroid.
struct Closing {
  std::vector<Eigen::Vector3i> triangles;  ///< vertex −1: the centroid
  Eigen::Vector3d centroid;
  double area = 0;
};

Closing closing_of(const TriMesh& mesh, const std::vector<BoundaryEdge>& boundary, const std::vector<int>& loop) {
  Closing c;
  c.centroid.setZero();
  for (int k : loop)
    c.centroid += vertex(mesh, boundary[static_cast<std::size_t>(k)].from) +
                  vertex(mesh, boundary[static_cast<std::size_t>(k)].to);
  c.centroid /= 2.0 * static_cast<double>(loop.size());
  if (loop.size() == 3) {
    // the one triangle that closes it, facing against the majority of the edges' owners
    const BoundaryEdge& e = boundary[static_cast<std::size_t>(loop[0])];
    int third = -1;
    for (int k : {loop[1], loop[2]})
      for (int v : {boundary[static_cast<std::size_t>(k)].from, boundary[static_cast<std::size_t>(k)].to})
        if (v != e.from && v != e.to) third = v;
    if (third >= 0) {
      c.triangles.emplace_back(e.to, e.from, third);
      c.area = 0.5 * (vertex(mesh, e.from) - vertex(mesh, e.to)).cross(vertex(mesh, third) - vertex(mesh, e.to)).norm();
    }
  }
  if (c.triangles.empty())
    for (int k : loop) {
      const BoundaryEdge& e = boundary[static_cast<std::size_t>(k)];
      c.triangles.emplace_back(e.to, e.from, -1);
      c.area += 0.5 * (vertex(mesh, e.from) - c.centroid).cross(vertex(mesh, e.to) - c.centroid).norm();
    }
  return c;
}

/// The closing's triangles added to the mesh (its centroid a new vertex where a fan needs it).
void add_closing(TriMesh& mesh, const Closing& c) {
  int centre = -1;
  for (const Eigen::Vector3i& t : c.triangles)
    if ((t.array() < 0).any()) centre = 0;
  if (centre == 0) {
    centre = static_cast<int>(mesh.vertex_count());
    mesh.vertices.conservativeResize(mesh.vertex_count() + 1, 3);
    mesh.vertices.row(centre) = c.centroid.transpose();
  }
  const Eigen::Index first = mesh.triangle_count();
  mesh.triangles.conservativeResize(first + static_cast<Eigen::Index>(c.triangles.size()), 3);
  for (std::size_t k = 0; k < c.triangles.size(); ++k) {
    Eigen::Vector3i t = c.triangles[k];
    for (int i = 0; i < 3; ++i)
      if (t[i] < 0) t[i] = centre;
    mesh.triangles.row(first + static_cast<Eigen::Index>(k)) = t.transpose();
  }
}

}  // namespace

HoleFilling fill_small_holes(TriMesh& mesh, double max_area) {
  HoleFilling result;
  const auto boundary = boundary_edges(mesh);
  result.boundary_edges = boundary.size();
  if (boundary.empty()) return result;
  const std::vector<std::vector<int>> loops = boundary_loops(boundary, result.loops_closed);
  result.loops = loops.size();
  if (!result.loops_closed) return result;
  std::vector<Closing> closings;
  for (const auto& loop : loops) {
    const Closing& c = closings.emplace_back(closing_of(mesh, boundary, loop));
    if (c.area >= result.largest_area) {
      if (c.area > result.largest_area || result.largest_area == 0)
        result.largest_at = vertex(mesh, boundary[static_cast<std::size_t>(loop[0])].from);
      result.largest_area = c.area;
    }
  }
  if (result.largest_area > max_area) return result;
  for (const Closing& c : closings) {
    add_closing(mesh, c);
    result.area_added += c.area;
    ++result.filled;
  }
  return result;
}

}  // namespace blockplan::detail
