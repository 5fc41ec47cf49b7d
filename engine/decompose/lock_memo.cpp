#include "lock_memo.hpp"

#include <cstring>

#include "blockplan/freedom.hpp"

namespace blockplan::detail {

bool LockMemo::locked(const std::vector<Eigen::Vector3d>& normals) {
  std::vector<std::uint64_t> key(3 * normals.size());
  for (std::size_t k = 0; k < normals.size(); ++k) std::memcpy(&key[3 * k], normals[k].data(), 3 * sizeof(double));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++asked_;
    if (const auto it = answers_.find(key); it != answers_.end()) {
      ++answered_;
      return it->second;
    }
  }
  const bool answer = freedom_type(normals) == FreedomType::locked;
  std::lock_guard<std::mutex> lock(mutex_);
  if (answers_.size() >= kMaxAnswers) answers_.clear();
  answers_.emplace(std::move(key), answer);
  return answer;
}

std::size_t LockMemo::asked() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return asked_;
}

std::size_t LockMemo::answered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return answered_;
}

bool locked_normals(const std::vector<Eigen::Vector3d>& normals, LockMemo* memo) {
  return memo ? memo->locked(normals) : freedom_type(normals) == FreedomType::locked;
}

}  // namespace blockplan::detail
