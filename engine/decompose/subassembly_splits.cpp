#include "blockplan/subassembly_splits.hpp"

#include <algorithm>
#include <iterator>

#include "blockplan/error.hpp"

namespace blockplan {

SubassemblySplits::SubassemblySplits(std::size_t parts) : subs_(1), holder_(parts, 0) {
  subs_[0].reserve(parts);
  for (std::size_t p = 0; p < parts; ++p) subs_[0].push_back(p);
}

std::size_t SubassemblySplits::split(std::size_t sub, const std::vector<std::size_t>& moving) {
  BP_CHECK(std::is_sorted(moving.begin(), moving.end()), internal, "a split's moving parts must be ascending");
  for (std::size_t p : moving) BP_CHECK(holder_[p] == sub, internal, "part " << p << " is not in subassembly " << sub);
  std::vector<std::size_t> rest;
  rest.reserve(subs_[sub].size() - std::min(subs_[sub].size(), moving.size()));
  std::set_difference(subs_[sub].begin(), subs_[sub].end(), moving.begin(), moving.end(), std::back_inserter(rest));
  subs_[sub] = std::move(rest);
  subs_.push_back(moving);
  for (std::size_t p : moving) holder_[p] = subs_.size() - 1;
  return subs_.size() - 1;
}

}  // namespace blockplan
