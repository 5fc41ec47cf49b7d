#include "blockplan/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "box_sweep.hpp"
#include "column_raster.hpp"

namespace blockplan {
namespace {

/// Length of the intersection of two sorted, disjoint span lists.
double common_length(const detail::ColumnSpans& a, const detail::ColumnSpans& b, std::size_t column) {
  double total = 0;
  std::size_t i = a.begin(column), j = b.begin(column);
  while (i < a.end(column) && j < b.end(column)) {
    const auto &s = a.spans[i], &t = b.spans[j];
    total += std::max(0.0, std::min(s.exit, t.exit) - std::max(s.enter, t.enter));
    (s.exit < t.exit) ? ++i : ++j;
  }
  return total;
}

double common_volume(const TriMesh& a, const TriMesh& b, const Box3& common, const OverlapOptions& options) {
  // Columns run along the box's thinnest axis, where the estimate is exact: parts pushed into each
  // other overlap in a layer that is thin along the push.
  const Eigen::Vector3d size = common.sizes();
  detail::ColumnLattice lattice;
  size.minCoeff(&lattice.axis);
  const int u = (lattice.axis + 1) % 3, v = (lattice.axis + 2) % 3;
  const double spacing = std::max(size[u], size[v]) / options.columns_across;
  if (!(spacing > 0)) return 0;
  // cell-centred columns, each standing for du·dv of area
  const int nu = std::max(1, static_cast<int>(std::ceil(size[u] / spacing)));
  const int nv = std::max(1, static_cast<int>(std::ceil(size[v] / spacing)));
  const double du = size[u] / nu, dv = size[v] / nv;
  for (int i = 0; i < nu; ++i) lattice.xs.push_back(common.min()[u] + (i + 0.5) * du);
  for (int j = 0; j < nv; ++j) lattice.ys.push_back(common.min()[v] + (j + 0.5) * dv);
  thread_local detail::ColumnSpans spans_a, spans_b;
  detail::cut_columns(a, lattice, spans_a);
  detail::cut_columns(b, lattice, spans_b);
  double length = 0;
  for (std::size_t c = 0; c < lattice.column_count(); ++c) length += common_length(spans_a, spans_b, c);
  return length * du * dv;
}

/// For each pair, the earlier pair it is a moved copy of (OverlapOptions::copy_of), else itself.
std::vector<std::size_t> repeated(const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                  const std::vector<Box3>& boxes, const OverlapOptions& options) {
  std::vector<std::size_t> out(pairs.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) out[p] = p;
  if (options.copy_of.size() != boxes.size() || options.moved_by.size() != boxes.size()) return out;
  Box3 all;
  for (const Box3& box : boxes) all.extend(box);
  const double within = 1e-9 * (all.isEmpty() ? 0.0 : all.diagonal().norm());
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> index;
  for (std::size_t p = 0; p < pairs.size(); ++p) index.emplace(pairs[p], p);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto [a, b] = pairs[p];
    const std::size_t ca = options.copy_of[a], cb = options.copy_of[b];
    if ((ca == a && cb == b) || ca >= cb) continue;
    if ((options.moved_by[a] - options.moved_by[b]).cwiseAbs().maxCoeff() > within) continue;
    const auto first = index.find({ca, cb});
    if (first != index.end() && first->second < p) out[p] = first->second;  // pairs are sorted: always
  }
  return out;
}

}  // namespace

std::vector<Overlap> find_overlaps(const std::vector<const TriMesh*>& meshes, const OverlapOptions& options) {
  const std::size_t n = meshes.size();
  std::vector<Box3> boxes(n);
  for (std::size_t i = 0; i < n; ++i) boxes[i] = bounds_of(*meshes[i]);
  // Candidate pairs: boxes that overlap with positive volume (faces that only touch share none).
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [a, b] : detail::intersecting_box_pairs(boxes))
    if ((boxes[a].intersection(boxes[b]).sizes().array() > 0).all()) pairs.emplace_back(a, b);
  const std::vector<std::size_t> repeats = repeated(pairs, boxes, options);
  std::vector<double> volume(pairs.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t p = 0; p < static_cast<std::ptrdiff_t>(pairs.size()); ++p) {
    const auto [a, b] = pairs[static_cast<std::size_t>(p)];
    if (repeats[static_cast<std::size_t>(p)] == static_cast<std::size_t>(p))
      volume[static_cast<std::size_t>(p)] =
          common_volume(*meshes[a], *meshes[b], boxes[a].intersection(boxes[b]), options);
  }
  std::vector<Overlap> out;
  std::vector<std::size_t> listed(pairs.size());  // by pair: its place in `out`
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const std::size_t first = repeats[p];  // before p, so already listed if it shares volume
    if (volume[first] <= 0) continue;
    listed[p] = out.size();
    out.push_back({pairs[p].first, pairs[p].second, volume[first], first == p ? out.size() : listed[first]});
  }
  return out;
}

}  // namespace blockplan
