#include "translated_shapes.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "blockplan/word_hash.hpp"

namespace blockplan::detail {
namespace {

/// Vertex v's offset from the first vertex, component k, in millionths of a model unit.
std::int64_t offset_word(const TriMesh& m, Eigen::Index v, int k) {
  return std::llround((m.vertices(v, k) - m.vertices(0, k)) * 1e6);
}

std::size_t shape_hash(const TriMesh& m) {
  WordHash h;
  h.add(static_cast<std::uint64_t>(m.vertex_count()));
  h.add(static_cast<std::uint64_t>(m.triangle_count()));
  for (Eigen::Index v = 0; v < m.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) h.add(static_cast<std::uint64_t>(offset_word(m, v, k)));
  for (Eigen::Index t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) h.add(static_cast<std::uint64_t>(m.triangles(t, k)));
  return h.value();
}

bool same_shape(const TriMesh& x, const TriMesh& y) {
  if (x.vertex_count() != y.vertex_count() || x.triangle_count() != y.triangle_count() || x.triangles != y.triangles)
    return false;
  for (Eigen::Index v = 0; v < x.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k)
      if (offset_word(x, v, k) != offset_word(y, v, k)) return false;
  return true;
}

}  // namespace

TranslatedShapes translated_shapes(const Assembly& a) {
  TranslatedShapes out;
  std::unordered_map<std::size_t, std::vector<std::size_t>> by_hash;  ///< a part of each shape
  int shapes = 0;
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const TriMesh& m = a.parts[p].mesh;
    if (m.vertex_count() == 0) {
      out.shape.push_back(-1);
      out.anchor.push_back(Eigen::Vector3d::Zero());
      continue;
    }
    out.anchor.push_back(m.vertices.row(0).transpose());
    std::vector<std::size_t>& seen = by_hash[shape_hash(m)];
    int id = -1;
    for (std::size_t q : seen)
      if (same_shape(m, a.parts[q].mesh)) id = out.shape[q];
    if (id < 0) id = shapes++, seen.push_back(p);
    out.shape.push_back(id);
  }
  return out;
}

}  // namespace blockplan::detail
