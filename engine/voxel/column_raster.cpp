#include "column_raster.hpp"

#include <algorithm>
#include <cmath>

namespace blockplan::detail {
namespace {

struct Crossing {  // 16 bytes: a 1 m plate at 1 mm is 1.6 million of them, held twice while sorted
  double z;
  std::uint32_t column;
  int sign;  // +1 entering the solid going up (downward-facing triangle), -1 leaving
  bool operator<(const Crossing& o) const {
    return column != o.column ? column < o.column : z != o.z ? z < o.z : sign < o.sign;
  }
};

struct P2 {
  double x, y;
};

bool lex_less(const P2& a, const P2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; }

/// Edge function of p against a→b, evaluated on the canonically ordered endpoints so that the two
/// triangles sharing an edge compute exactly opposite values.
double edge_function(const P2& a, const P2& b, const P2& p) {
  if (lex_less(a, b)) return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  return -((a.x - b.x) * (p.y - b.y) - (a.y - b.y) * (p.x - b.x));
}

/// Indices [first, last) of the ascending `lines` within [lo, hi].
std::pair<std::size_t, std::size_t> index_range(const std::vector<double>& lines, double lo, double hi) {
  const auto first = std::lower_bound(lines.begin(), lines.end(), lo);
  const auto last = std::upper_bound(first, lines.end(), hi);
  return {static_cast<std::size_t>(first - lines.begin()), static_cast<std::size_t>(last - lines.begin())};
}

/// Tie rule for a point exactly on the counter-clockwise edge a→b: exactly one of the two
/// traversal directions of an edge owns it.
bool owns_edge(const P2& a, const P2& b) {
  const double dy = b.y - a.y, dx = b.x - a.x;
  return dy > 0 || (dy == 0 && dx < 0);
}

// Scratch kept per thread: callers cut many small lattices, and fresh large vectors each time
// cost more in page faults than the cutting itself. As large as the largest lattice cut, so a batch
// gives it back when done (release_cut_scratch).
struct Scratch {
  std::vector<Crossing> crossings, sorted;
  std::vector<std::uint32_t> start, next;
};
thread_local Scratch scratch;

}  // namespace

ColumnSpans cut_columns(const TriMesh& mesh, const ColumnLattice& lattice) {
  ColumnSpans out;
  cut_columns(mesh, lattice, out);
  return out;
}

void release_cut_scratch() { scratch = Scratch(); }

void cut_columns(const TriMesh& mesh, const ColumnLattice& lattice, ColumnSpans& out) {
  auto& [crossings, sorted, start, next] = scratch;
  crossings.clear();
  // a closed surface crosses each column it covers at least twice: grow once for that (a 1 m
  // base plate at 1 mm is 1.6 million crossings, and doubling up to them copied them all)
  crossings.reserve(2 * lattice.column_count());
  const int u = (lattice.axis + 1) % 3, w = (lattice.axis + 2) % 3, h = lattice.axis;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = mesh.corner(t, k);
      v[k] = Eigen::Vector3d(p[u], p[w], p[h]);  // (u, v, w) of the header: the column runs along z here
    }
    const double area2 = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[1].y() - v[0].y()) * (v[2].x() - v[0].x());
    if (area2 == 0) continue;  // vertical in projection: no line crosses its interior
    const int sign = area2 < 0 ? +1 : -1;
    if (area2 < 0) std::swap(v[1], v[2]);  // counter-clockwise in projection for the tests below
    const P2 p[3] = {{v[0].x(), v[0].y()}, {v[1].x(), v[1].y()}, {v[2].x(), v[2].y()}};
    const double min_x = std::min({p[0].x, p[1].x, p[2].x}), max_x = std::max({p[0].x, p[1].x, p[2].x});
    const double min_y = std::min({p[0].y, p[1].y, p[2].y}), max_y = std::max({p[0].y, p[1].y, p[2].y});
    const auto [i0, i1] = index_range(lattice.xs, min_x, max_x);
    const auto [j0, j1] = index_range(lattice.ys, min_y, max_y);
    const bool horizontal = v[0].z() == v[1].z() && v[1].z() == v[2].z();
    const bool owns[3] = {owns_edge(p[1], p[2]), owns_edge(p[2], p[0]), owns_edge(p[0], p[1])};
    for (std::size_t j = j0; j < j1; ++j) {
      for (std::size_t i = i0; i < i1; ++i) {
        const P2 q{lattice.xs[i], lattice.ys[j]};
        // w[k] is the edge opposite corner k: its barycentric weight, scaled by the area.
        const double w[3] = {edge_function(p[1], p[2], q), edge_function(p[2], p[0], q), edge_function(p[0], p[1], q)};
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) inside = w[k] > 0 || (w[k] == 0 && owns[k]);
        if (!inside) continue;
        const double sum = w[0] + w[1] + w[2];
        // A horizontal face keeps its exact height, so faces shared by two parts cut alike.
        const double z = horizontal ? v[0].z() : (w[0] * v[0].z() + w[1] * v[1].z() + w[2] * v[2].z()) / sum;
        crossings.push_back({z, static_cast<std::uint32_t>(lattice.index(i, j)), sign});
      }
    }
  }
  // Bucket by column (counting sort, linear), then order each column's few crossings by height.
  const std::size_t columns = lattice.column_count();
  start.assign(columns + 1, 0);
  for (const Crossing& x : crossings) ++start[x.column + 1];
  for (std::size_t k = 0; k < columns; ++k) start[k + 1] += start[k];
  sorted.resize(crossings.size());
  next.assign(start.begin(), start.end() - 1);
  for (const Crossing& x : crossings) sorted[next[x.column]++] = x;

  out.spans.clear();
  out.first.assign(columns + 1, 0);
  for (std::size_t column = 0; column < columns; ++column) {
    out.first[column] = static_cast<std::uint32_t>(out.spans.size());
    Crossing* first = sorted.data() + start[column];
    Crossing* last = sorted.data() + start[column + 1];
    if (first == last) continue;
    std::sort(first, last);
    int winding = 0;
    double enter = 0;
    for (const Crossing* x = first; x < last; ++x) {
      const int before = winding;
      winding += x->sign;
      if (before <= 0 && winding > 0) {
        enter = x->z;
      } else if (before > 0 && winding <= 0) {
        const double exit = x->z;
        if (out.first[column] < out.spans.size() && out.spans.back().exit == enter)
          out.spans.back().exit = exit;  // touching shells of one part: one span
        else if (exit > enter) out.spans.push_back({enter, exit});
      }
    }
  }
  out.first[columns] = static_cast<std::uint32_t>(out.spans.size());
}

}  // namespace blockplan::detail
