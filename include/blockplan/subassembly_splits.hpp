// Replaying a plan's steps as splits: every part starts in one subassembly; each step takes its
// moving set out of the subassembly that holds it, which keeps the rest. verify, the step pictures
// and the tests all follow a plan this way.
#pragma once

#include <cstddef>
#include <vector>

namespace blockplan {

class SubassemblySplits {
 public:
  /// One subassembly holding parts 0 … parts−1.
  explicit SubassemblySplits(std::size_t parts);

  /// Which subassembly holds `part` now (an index into the subassemblies made so far).
  std::size_t holding(std::size_t part) const { return holder_[part]; }
  /// The parts of subassembly `sub`, ascending.
  const std::vector<std::size_t>& parts(std::size_t sub) const { return subs_[sub]; }
  std::size_t count() const { return subs_.size(); }

  /// Splits `moving` (ascending, every part held by `sub`) off `sub`, which keeps the rest; returns
  /// the index of the new subassembly of the moving parts.
  std::size_t split(std::size_t sub, const std::vector<std::size_t>& moving);

 private:
  std::vector<std::vector<std::size_t>> subs_;
  std::vector<std::size_t> holder_;
};

}  // namespace blockplan
