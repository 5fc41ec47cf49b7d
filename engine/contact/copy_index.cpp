#include "copy_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace blockplan::detail {
namespace {

/// Places match within this fraction of the larger part's size, as shapes do (same_shape_as).
constexpr double kSameWithin = 1e-9;

double size_of(const Part& part) { return part.mass.bounds.isEmpty() ? 0 : part.mass.bounds.diagonal().norm(); }

}  // namespace

CopyIndex::CopyIndex(const Assembly& assembly, std::vector<std::size_t> same_shape) : shape_(std::move(same_shape)) {
  const std::size_t n = assembly.parts.size();
  anchor_.resize(n);
  within_.resize(n);
  bin_ = std::exp2(std::ceil(std::log2(std::max(assembly.bounds().diagonal().norm(), 1e-300) * 1e-6)));
  std::vector<char> copied(n, 0);  // by shape: a part after its first has it
  for (std::size_t p = 0; p < n; ++p) {
    const TriMesh& mesh = assembly.parts[p].mesh;
    anchor_[p] = mesh.vertex_count() ? Eigen::Vector3d(mesh.vertices.row(0).transpose())
                                     : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    within_[p] = kSameWithin * size_of(assembly.parts[p]);
    if (shape_[p] != p) copied[shape_[p]] = 1;
    if (anchor_[p].allFinite()) bins_[bin_key(shape_[p], anchor_[p])].push_back(p);
  }
  for (std::size_t p = 0; p < n; ++p)
    if (copied[shape_[p]]) members_[shape_[p]].push_back(p);
}

std::optional<CopyIndex::Moved> CopyIndex::first_copy(const std::vector<std::size_t>& parts, std::size_t tries) const {
  if (parts.empty()) return std::nullopt;
  const std::size_t first = parts.front();
  const auto copies = members_.find(shape_[first]);
  if (copies == members_.end()) return std::nullopt;
  std::size_t tried = 0;
  for (std::size_t copy : copies->second) {
    if (copy >= first || tried++ == tries) break;
    Moved moved{{}, anchor_[copy] - anchor_[first]};
    for (std::size_t p : parts) {
      const std::size_t there = at(p, anchor_[p] + moved.shift);
      if (there == npos) break;
      moved.parts.push_back(there);
    }
    if (moved.parts.size() == parts.size()) return moved;
  }
  return std::nullopt;
}

std::size_t CopyIndex::at(std::size_t p, const Eigen::Vector3d& at) const {
  long lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<long>(std::floor((at[a] - within_[p]) / bin_));
    hi[a] = static_cast<long>(std::floor((at[a] + within_[p]) / bin_));
  }
  for (long x = lo[0]; x <= hi[0]; ++x)
    for (long y = lo[1]; y <= hi[1]; ++y)
      for (long z = lo[2]; z <= hi[2]; ++z) {
        const auto it = bins_.find(Key{shape_[p], x, y, z});
        if (it == bins_.end()) continue;
        for (std::size_t q : it->second)
          if ((anchor_[q] - at).cwiseAbs().maxCoeff() <= std::max(within_[p], within_[q])) return q;
      }
  return npos;
}

std::size_t CopyIndex::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = k.shape * 0x9E3779B97F4A7C15ULL;
  for (long v : {k.x, k.y, k.z}) h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ULL + (h >> 29);
  return static_cast<std::size_t>(h);
}

CopyIndex::Key CopyIndex::bin_key(std::size_t shape, const Eigen::Vector3d& p) const {
  return {shape, static_cast<long>(std::floor(p.x() / bin_)), static_cast<long>(std::floor(p.y() / bin_)),
          static_cast<long>(std::floor(p.z() / bin_))};
}

}  // namespace blockplan::detail
