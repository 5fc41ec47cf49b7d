// Internal: which parts are copies of which, moved — the same shape (same_shape_as) at another
// place — so that a question about a set of parts that is a moved copy of an earlier set can be
// asked of that set instead: its sweeps (make_copies_engine), its resting poses (PoseMemo).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan::detail {

/// Each part's shape (same_shape_as) and place (its mesh's first vertex), binned by place at about
/// a millionth of the assembly's size, so that the part of a shape at a point is found in a bin or
/// two. Places match within 1e-9 of the larger part's size, as shapes do.
class CopyIndex {
 public:
  CopyIndex(const Assembly& assembly, std::vector<std::size_t> same_shape);

  /// A set moved onto other parts: those parts, in the same order, and the shift from the set's
  /// places to theirs.
  struct Moved {
    std::vector<std::size_t> parts;
    Eigen::Vector3d shift;
  };
  /// `parts` moved by the shift that takes parts[0] onto one of its copies numbered before it,
  /// the lowest-numbered first, among the first `tries` of them, the first under which every part
  /// of the set lands on a part of its own shape; none if there is none. A function of the set
  /// alone (not of what was asked before).
  std::optional<Moved> first_copy(const std::vector<std::size_t>& parts, std::size_t tries = 8) const;

 private:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  /// The part of p's shape whose place is `at`, or npos.
  std::size_t at(std::size_t p, const Eigen::Vector3d& at) const;
  struct Key {
    std::size_t shape;
    long x, y, z;
    bool operator==(const Key& o) const { return shape == o.shape && x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  Key bin_key(std::size_t shape, const Eigen::Vector3d& p) const;

  std::vector<std::size_t> shape_;
  std::vector<Eigen::Vector3d> anchor_;  ///< each part's mesh's first vertex
  std::vector<double> within_;           ///< each part's match distance
  double bin_ = 1;
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> bins_;
  std::unordered_map<std::size_t, std::vector<std::size_t>> members_;  ///< by shape with copies: its parts, rising
};

}  // namespace blockplan::detail
