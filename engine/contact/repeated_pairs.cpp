#include "repeated_pairs.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace blockplan::detail {
namespace {

/// Matches are within this fraction of a part's size (far above rounding, far below any feature).
constexpr double kSameWithin = 1e-9;

double size_of(const Part& part) { return part.mass.bounds.isEmpty() ? 0 : part.mass.bounds.diagonal().norm(); }

/// A power of two near a millionth of `size`: the bins values are hashed in. Values within
/// kSameWithin of each other share a bin unless they straddle an edge, which only costs a match.
double bin_for(double size) { return std::exp2(std::ceil(std::log2(std::max(size, 1e-300) * 1e-6))); }

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 0x100000001b3ULL + (h >> 29); }

std::uint64_t binned(double value, double bin) {
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(value / bin)));
}

std::uint64_t shape_hash(const TriMesh& mesh, double bin) {
  std::uint64_t h = mix(mix(1469598103934665603ULL, static_cast<std::uint64_t>(mesh.vertex_count())),
                        static_cast<std::uint64_t>(mesh.triangle_count()));
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) h = mix(h, static_cast<std::uint64_t>(mesh.triangles(t, k)));
  if (mesh.vertex_count() == 0) return h;
  const Eigen::RowVector3d first = mesh.vertices.row(0);
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) h = mix(h, binned(mesh.vertices(v, k) - first(k), bin));
  return h;
}

bool same_shape(const Part& p, const Part& q) {
  const TriMesh &m = p.mesh, &n = q.mesh;
  if (m.vertex_count() != n.vertex_count() || m.triangle_count() != n.triangle_count() || m.vertex_count() == 0)
    return false;
  if ((m.triangles.array() != n.triangles.array()).any()) return false;
  const double within = kSameWithin * std::max(size_of(p), size_of(q));
  const Eigen::RowVector3d pf = m.vertices.row(0), qf = n.vertices.row(0);
  for (Eigen::Index v = 0; v < m.vertex_count(); ++v)
    if (((m.vertices.row(v) - pf) - (n.vertices.row(v) - qf)).cwiseAbs().maxCoeff() > within) return false;
  return true;
}

Eigen::Vector3d offset_of(const Assembly& assembly, std::size_t a, std::size_t b) {
  return (assembly.parts[b].mesh.vertices.row(0) - assembly.parts[a].mesh.vertices.row(0)).transpose();
}

}  // namespace

std::vector<std::size_t> same_shape_as(const Assembly& assembly) {
  const std::size_t n = assembly.parts.size();
  std::vector<std::size_t> shape(n);
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> firsts;  // by hash: parts no earlier one matched
  for (std::size_t i = 0; i < n; ++i) {
    shape[i] = i;
    const Part& part = assembly.parts[i];
    std::vector<std::size_t>& bucket = firsts[shape_hash(part.mesh, bin_for(size_of(part)))];
    for (std::size_t j : bucket)
      if (same_shape(assembly.parts[j], part)) {
        shape[i] = j;
        break;
      }
    if (shape[i] == i) bucket.push_back(i);
  }
  return shape;
}

std::vector<std::size_t> repeated_pairs(const Assembly& assembly,
                                        const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                        const std::vector<char>& eligible) {
  const std::vector<std::size_t> shape = same_shape_as(assembly);
  std::vector<std::size_t> first(pairs.size());
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> firsts;  // by hash: pairs no earlier one matched
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    first[k] = k;
    if (!eligible[k]) continue;
    const auto [a, b] = pairs[k];
    const double size = std::max(size_of(assembly.parts[a]), size_of(assembly.parts[b]));
    const Eigen::Vector3d d = offset_of(assembly, a, b);
    const double bin = bin_for(size);
    const std::uint64_t h =
        mix(mix(mix(mix(mix(7, shape[a]), shape[b]), binned(d.x(), bin)), binned(d.y(), bin)), binned(d.z(), bin));
    std::vector<std::size_t>& bucket = firsts[h];
    for (std::size_t j : bucket) {
      const auto [ja, jb] = pairs[j];
      if (shape[ja] == shape[a] && shape[jb] == shape[b] &&
          (offset_of(assembly, ja, jb) - d).cwiseAbs().maxCoeff() <= kSameWithin * size) {
        first[k] = j;
        break;
      }
    }
    if (first[k] == k) bucket.push_back(k);
  }
  return first;
}

}  // namespace blockplan::detail
