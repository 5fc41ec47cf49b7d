#include "blockplan/freedom_memo.hpp"

#include "cone_shape.hpp"

namespace blockplan {

Freedom FreedomMemo::freedom(const std::vector<Eigen::Vector3d>& normals_in, const FreedomOptions& options) {
  std::vector<Eigen::Vector3d> normals = detail::unique_unit_normals(normals_in);
  Key key{{}, options.tolerance};
  key.first.reserve(3 * normals.size());
  for (const auto& n : normals) key.first.insert(key.first.end(), {n.x(), n.y(), n.z()});
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++asked_;
    if (const auto it = answers_.find(key); it != answers_.end()) {
      ++answered_;
      return it->second;
    }
  }
  // classified outside the lock: two threads asking the same new set both classify it, and agree
  Freedom f = detail::local_freedom_of_unique(std::move(normals), options);
  std::lock_guard<std::mutex> lock(mutex_);
  if (answers_.size() >= kMaxAnswers) answers_.clear();
  answers_.emplace(std::move(key), f);
  return f;
}

std::size_t FreedomMemo::asked() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return asked_;
}

std::size_t FreedomMemo::answered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return answered_;
}

Freedom local_freedom(const std::vector<Eigen::Vector3d>& normals, FreedomMemo* memo, const FreedomOptions& options) {
  return memo ? memo->freedom(normals, options) : local_freedom(normals, options);
}

}  // namespace blockplan
