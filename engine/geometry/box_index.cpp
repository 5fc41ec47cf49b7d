#include "box_index.hpp"

#include <algorithm>
#include <cmath>

namespace blockplan::detail {

BoxIndex::BoxIndex(std::vector<Box3> boxes) : boxes_(std::move(boxes)) {
  for (const Box3& b : boxes_) bounds_.extend(b);
  if (boxes_.empty()) return;
  // about two boxes' worth of cells per box along each axis, at most 64³ cells
  n_ = std::clamp(static_cast<int>(std::ceil(2 * std::cbrt(static_cast<double>(boxes_.size())))), 1, 64);
  cell_ = (bounds_.sizes() / n_).cwiseMax(1e-12);
  cells_.resize(static_cast<std::size_t>(n_) * n_ * n_);
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    const Box3& b = boxes_[k];
    const int x0 = coordinate(b.min().x(), 0), y0 = coordinate(b.min().y(), 1), z0 = coordinate(b.min().z(), 2);
    const int x1 = coordinate(b.max().x(), 0), y1 = coordinate(b.max().y(), 1), z1 = coordinate(b.max().z(), 2);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) cells_[cell_of(x, y, z)].push_back(k);
  }
}

int BoxIndex::coordinate(double p, int axis) const {
  return std::clamp(static_cast<int>(std::floor((p - bounds_.min()[axis]) / cell_[axis])), 0, n_ - 1);
}

bool BoxIndex::contains(const Eigen::Vector3d& point) const {
  if (boxes_.empty() || !bounds_.contains(point)) return false;
  const std::vector<std::size_t>& here =
      cells_[cell_of(coordinate(point.x(), 0), coordinate(point.y(), 1), coordinate(point.z(), 2))];
  return std::any_of(here.begin(), here.end(), [&](std::size_t k) { return boxes_[k].contains(point); });
}

}  // namespace blockplan::detail
