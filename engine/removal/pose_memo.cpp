#include "blockplan/pose_memo.hpp"

#include "hull_poses.hpp"

namespace blockplan {

const std::vector<Eigen::Vector3d>& PoseMemo::corners(std::size_t p) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!corners_[p].empty()) return corners_[p];
  }
  // found outside the lock: two threads asking for the same part both find it, and agree
  std::vector<Eigen::Vector3d> points;
  detail::append_vertices(assembly_.parts[p].mesh, points);
  std::vector<Eigen::Vector3d> found = detail::hull_corners(points);
  std::lock_guard<std::mutex> lock(mutex_);
  if (corners_[p].empty()) corners_[p] = std::move(found);
  return corners_[p];  // never changed once found
}

std::vector<RestingPose> PoseMemo::poses(const std::vector<std::size_t>& parts, double tolerance) {
  Key key{parts, tolerance};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++asked_;
    if (const auto it = answers_.find(key); it != answers_.end()) {
      ++answered_;
      return it->second;
    }
  }
  std::vector<Eigen::Vector3d> points;
  for (std::size_t p : parts) {
    const std::vector<Eigen::Vector3d>& c = corners(p);
    points.insert(points.end(), c.begin(), c.end());
  }
  std::vector<RestingPose> poses = detail::resting_poses_of(points, centre_of_mass(assembly_, parts), tolerance);
  std::lock_guard<std::mutex> lock(mutex_);
  if (answers_.size() >= kMaxAnswers) answers_.clear();
  answers_.emplace(std::move(key), poses);
  return poses;
}

std::size_t PoseMemo::asked() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return asked_;
}

std::size_t PoseMemo::answered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return answered_;
}

std::vector<RestingPose> resting_poses(const Assembly& assembly, const std::vector<std::size_t>& parts,
                                       double tolerance, PoseMemo* memo) {
  return memo ? memo->poses(parts, tolerance) : resting_poses(assembly, parts, tolerance);
}

}  // namespace blockplan
