// Internal: stratified, area-weighted samples on a mesh's surface, shared by the contact finder and
// the interference classification.
#pragma once

#include <algorithm>
#include <cmath>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// Stratified samples on the triangles of `mesh` that meet `box` and that keep(t, samples) accepts
/// (asked once per triangle, with how many samples it would get, before any is made). The area-preserving map
/// (λ, v) = (√u, v) ↦ a + λ(1 − v)(b − a) + λv(c − a) from the unit square onto a triangle, with a
/// the corner opposite the longest edge, is cut into n_u × n_v equal-area cells (n_u from the
/// triangle's height, n_v from its longest edge, each about h across, at most 256), so thin facets
/// are not oversampled and the weights over a triangle add up to its area exactly.
template <class Keep, class Visit>
void sample_surface_in_box(const TriMesh& mesh, const Box3& box, double h, const Keep& keep, const Visit& visit) {
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    Eigen::Vector3d corner[3] = {mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)};
    Box3 tri_box;
    tri_box.extend(corner[0]).extend(corner[1]).extend(corner[2]);
    if (!tri_box.intersects(box)) continue;
    int apex = 0;  // opposite the longest edge
    double longest = 0;
    for (int k = 0; k < 3; ++k) {
      const double e = (corner[(k + 2) % 3] - corner[(k + 1) % 3]).norm();
      if (e > longest) longest = e, apex = k;
    }
    const Eigen::Vector3d a = corner[apex], b = corner[(apex + 1) % 3], c = corner[(apex + 2) % 3];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (area == 0) continue;
    const int n_u = std::clamp(static_cast<int>(std::ceil(2 * area / longest / h)), 1, 256);
    const int n_v = std::clamp(static_cast<int>(std::ceil(longest / h)), 1, 256);
    if (!keep(t, n_u * n_v)) continue;
    const double weight = area / (static_cast<double>(n_u) * n_v);
    // cull rows and columns with the box's shadow in the triangle's coordinates (s, t),
    // p = a + s(b − a) + t(c − a): here s = λ(1 − v), t = λv
    Eigen::Matrix<double, 3, 2> frame;
    frame << b - a, c - a;
    const Eigen::Matrix<double, 2, 3> to_st = (frame.transpose() * frame).inverse() * frame.transpose();
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d st = to_st * (box.corner(static_cast<Box3::CornerType>(k)) - a);
      lo = lo.cwiseMin(st);
      hi = hi.cwiseMax(st);
    }
    for (int i = 0; i < n_u; ++i) {
      const double lambda = std::sqrt((i + 0.5) / n_u);
      const double band = 1.0 / n_u;  // margin: a cell spans about this much in λ
      if (lambda + band < lo.x() + lo.y() || lambda - band > hi.x() + hi.y()) continue;
      const double v_lo = std::max({0.0, lo.y() / lambda, 1 - hi.x() / lambda}) - 1.0 / n_v;
      const double v_hi = std::min({1.0, hi.y() / lambda, 1 - lo.x() / lambda}) + 1.0 / n_v;
      const int j0 = std::max(0, static_cast<int>(std::floor(v_lo * n_v)));
      const int j1 = std::min(n_v - 1, static_cast<int>(std::ceil(v_hi * n_v)));
      for (int j = j0; j <= j1; ++j) {
        const double v = (j + 0.5) / n_v;
        const Eigen::Vector3d p = a + lambda * (1 - v) * (b - a) + lambda * v * (c - a);
        if (box.contains(p)) visit(t, p, weight);
      }
    }
  }
}

template <class Visit>
void sample_surface_in_box(const TriMesh& mesh, const Box3& box, double h, const Visit& visit) {
  sample_surface_in_box(
      mesh, box, h, [](Eigen::Index, int) { return true; }, visit);
}

}  // namespace blockplan::detail
