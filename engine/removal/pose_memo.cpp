#include "blockplan/pose_memo.hpp"

#include <algorithm>
#include <utility>

#include "copy_index.hpp"
#include "hull_poses.hpp"
#include "repeated_pairs.hpp"

namespace blockplan {

PoseMemo::PoseMemo(const Assembly& assembly) : PoseMemo(assembly, detail::same_shape_as(assembly)) {}

PoseMemo::PoseMemo(const Assembly& assembly, std::vector<std::size_t> same_shape)
    : assembly_(assembly),
      copies_(std::make_unique<const detail::CopyIndex>(assembly, std::move(same_shape))),
      corners_(assembly.parts.size()) {}

PoseMemo::~PoseMemo() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

// by set: a removal check asks for its moving parts then the staying ones, and every split of a
// node asks for the node (pump-threaded: 148 questions, 95 sets). Found from the sorted set too, so
// that the answer cannot depend on which order of it was asked first (the threads decide that).
PoseMemo::Key PoseMemo::key_of(const std::vector<std::size_t>& parts, double tolerance) {
  Key key{parts, tolerance};
  std::sort(key.first.begin(), key.first.end());
  return key;
}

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

std::vector<Eigen::Vector3d> PoseMemo::corners(const std::vector<std::size_t>& parts) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t p : parts) {
    const std::vector<Eigen::Vector3d>& c = corners(p);
    points.insert(points.end(), c.begin(), c.end());
  }
  return points;
}

std::vector<RestingPose> PoseMemo::find(const Key& key) {
  return detail::resting_poses_of(corners(key.first), centre_of_mass(assembly_, key.first), key.second);
}

void PoseMemo::keep(Key key, const std::vector<RestingPose>& poses) {
  if (answers_.size() >= kMaxAnswers) answers_.clear();
  answers_.emplace(std::move(key), poses);
}

std::optional<RestingPose> PoseMemo::pose_on_axis(const std::vector<std::size_t>& parts, const Eigen::Vector3d& gravity,
                                                  double tolerance) {
  const Key key = key_of(parts, tolerance);
  return detail::pose_facing_axis(corners(key.first), centre_of_mass(assembly_, key.first), gravity, tolerance);
}

std::pair<PoseMemo::Key, Eigen::Vector3d> PoseMemo::asked_of(const Key& key) const {
  if (const auto moved = copies_->first_copy(key.first)) return {key_of(moved->parts, key.second), moved->shift};
  return {key, Eigen::Vector3d::Zero()};
}

std::vector<RestingPose> PoseMemo::poses(const std::vector<std::size_t>& parts, double tolerance) {
  auto [key, shift] = asked_of(key_of(parts, tolerance));
  std::vector<RestingPose> poses = own_poses(std::move(key));
  if (shift.isZero()) return poses;
  for (RestingPose& pose : poses) {  // back from the copy asked of
    pose.support.centre_of_mass -= shift;
    for (Eigen::Vector3d& corner : pose.support.polygon) corner -= shift;
  }
  return poses;
}

std::vector<RestingPose> PoseMemo::own_poses(Key key) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    ++asked_;
    // a prefetch of this set under way is waited for (the memory may have started again meanwhile)
    changed_.wait(lock, [&] { return finding_ != key; });
    if (const auto it = answers_.find(key); it != answers_.end()) {
      ++answered_;
      return it->second;
    }
    waiting_.erase(std::remove(waiting_.begin(), waiting_.end(), key), waiting_.end());
  }
  std::vector<RestingPose> poses = find(key);
  std::lock_guard<std::mutex> lock(mutex_);
  keep(std::move(key), poses);
  return poses;
}

void PoseMemo::prefetch(const std::vector<std::size_t>& parts, double tolerance) {
  Key key = asked_of(key_of(parts, tolerance)).first;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (answers_.count(key) || finding_ == key || std::find(waiting_.begin(), waiting_.end(), key) != waiting_.end())
      return;
    if (waiting_.size() == kMaxWaiting) waiting_.pop_front();
    waiting_.push_back(std::move(key));
    if (!thread_.joinable()) thread_ = std::thread(&PoseMemo::prefetching, this);
  }
  changed_.notify_all();
}

void PoseMemo::prefetching() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !waiting_.empty(); });
    if (stopping_) return;
    finding_ = std::move(waiting_.front());
    waiting_.pop_front();
    lock.unlock();
    std::optional<std::vector<RestingPose>> poses;
    try {
      poses = find(*finding_);
    } catch (...) {
      // not kept: whoever asks finds it on its own thread, where the error reaches the planner
    }
    lock.lock();
    if (poses) keep(*finding_, *poses);
    finding_.reset();
    changed_.notify_all();
  }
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
