// Greedy growth: each triangle not yet taken seeds a facet, which takes the coplanar triangle across
// any of its sides while the polygon stays convex (the triangle's third corner goes between that
// side's ends). Triangle order decides the facets, so the same mesh gives the same facets.
#include "convex_facets.hpp"

#include <algorithm>
#include <cmath>

namespace blockplan::detail {
namespace {

struct Growing {
  std::vector<std::int32_t> corners;
  std::vector<std::int32_t> across;
  std::vector<std::int32_t> members;  ///< its triangles
};

/// Whether turning from a to b to c is a left turn about `normal` (or straight): convex there.
bool convex_turn(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 const Eigen::Vector3d& normal) {
  const Eigen::Vector3d ab = b - a, bc = c - b;
  return ab.cross(bc).dot(normal) >= -1e-12 * ab.norm() * bc.norm();
}

/// The side of triangle t that runs from vertex p to vertex q, or −1.
int side_from(const TriMesh& mesh, Eigen::Index t, std::int32_t p, std::int32_t q) {
  for (int k = 0; k < 3; ++k)
    if (mesh.triangles(t, k) == p && mesh.triangles(t, (k + 1) % 3) == q) return k;
  return -1;
}

/// Takes the triangle across side k of `facet` if it may join; true if it did.
bool take_across(const TriMesh& mesh, const std::array<std::int32_t, 3>* neighbours, std::size_t k,
                 const Eigen::Vector3d& normal, double plane, double flatness, std::vector<char>& taken,
                 Growing& facet) {
  const std::int32_t t = facet.across[k];
  if (t < 0 || taken[static_cast<std::size_t>(t)]) return false;
  const std::size_t n = facet.corners.size();
  const std::int32_t p = facet.corners[k], q = facet.corners[(k + 1) % n];
  const int shared = side_from(mesh, t, q, p);  // a neighbour runs the side the other way
  if (shared < 0) return false;
  const std::int32_t r = mesh.triangles(t, (shared + 2) % 3);
  if (std::find(facet.corners.begin(), facet.corners.end(), r) != facet.corners.end()) return false;
  const Eigen::Vector3d at = mesh.vertices.row(r).transpose();
  if (mesh.unit_normal(t).dot(normal) < 1 - 1e-6 || std::abs(normal.dot(at) - plane) > flatness) return false;
  auto vertex = [&](std::size_t i) -> Eigen::Vector3d { return mesh.vertices.row(facet.corners[i % n]).transpose(); };
  const Eigen::Vector3d before = vertex(k + n - 1), from = vertex(k), to = vertex(k + 1), after = vertex(k + 2);
  if (!convex_turn(before, from, at, normal) || !convex_turn(from, at, to, normal) ||
      !convex_turn(at, to, after, normal))
    return false;
  taken[static_cast<std::size_t>(t)] = 1;
  facet.members.push_back(t);
  const std::int32_t into = neighbours[t][(shared + 1) % 3], out_of = neighbours[t][(shared + 2) % 3];
  facet.corners.insert(facet.corners.begin() + static_cast<std::ptrdiff_t>(k) + 1, r);
  facet.across[k] = into;
  facet.across.insert(facet.across.begin() + static_cast<std::ptrdiff_t>(k) + 1, out_of);
  return true;
}

}  // namespace

std::vector<std::array<std::int32_t, 3>> triangle_neighbours(const TriMesh& mesh) {
  struct Side {
    std::uint64_t key;  ///< the two vertex indices, lower first
    std::int32_t triangle;
    int k;
  };
  std::vector<Side> sides;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto v0 = static_cast<std::uint64_t>(mesh.triangles(t, k));
      const auto v1 = static_cast<std::uint64_t>(mesh.triangles(t, (k + 1) % 3));
      sides.push_back({std::min(v0, v1) << 32 | std::max(v0, v1), static_cast<std::int32_t>(t), k});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.key < y.key; });
  std::vector<std::array<std::int32_t, 3>> out(static_cast<std::size_t>(mesh.triangle_count()), {-1, -1, -1});
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    if (j - i == 2) {
      out[static_cast<std::size_t>(sides[i].triangle)][sides[i].k] = sides[i + 1].triangle;
      out[static_cast<std::size_t>(sides[i + 1].triangle)][sides[i + 1].k] = sides[i].triangle;
    }
    i = j;
  }
  return out;
}

void append_convex_facets(const TriMesh& mesh, double flatness, ConvexFacets& out) {
  const std::vector<std::array<std::int32_t, 3>> around = triangle_neighbours(mesh);
  const std::array<std::int32_t, 3>* neighbours = around.data();
  std::vector<char> taken(static_cast<std::size_t>(mesh.triangle_count()), 0);
  const std::size_t first_triangle = out.facet_of.size();
  out.facet_of.resize(first_triangle + taken.size(), -1);
  Growing facet;
  for (Eigen::Index seed = 0; seed < mesh.triangle_count(); ++seed) {
    if (taken[static_cast<std::size_t>(seed)]) continue;
    taken[static_cast<std::size_t>(seed)] = 1;
    facet.corners.assign({mesh.triangles(seed, 0), mesh.triangles(seed, 1), mesh.triangles(seed, 2)});
    facet.across.assign(neighbours[seed].begin(), neighbours[seed].end());
    facet.members.assign({static_cast<std::int32_t>(seed)});
    const Eigen::Vector3d normal = mesh.unit_normal(seed);
    if (normal.allFinite()) {
      const double plane = normal.dot(mesh.corner(seed, 0));
      for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t k = 0; k < facet.corners.size() && facet.corners.size() < kMaxFacetCorners; ++k)
          grew = take_across(mesh, neighbours, k, normal, plane, flatness, taken, facet) || grew;
      }
    }
    out.corners.insert(out.corners.end(), facet.corners.begin(), facet.corners.end());
    out.across.insert(out.across.end(), facet.across.begin(), facet.across.end());
    out.seed.push_back(static_cast<std::int32_t>(seed));
    const auto index = static_cast<std::int32_t>(out.seed.size() - 1);
    for (std::int32_t t : facet.members) out.facet_of[first_triangle + static_cast<std::size_t>(t)] = index;
    out.first.push_back(static_cast<std::uint32_t>(out.corners.size()));
  }
}

void join_facets(const std::vector<ConvexFacets>& found, ConvexFacets& out) {
  std::size_t facets = out.size(), corners = out.corners.size(), triangles = out.facet_of.size();
  for (const ConvexFacets& more : found)
    facets += more.size(), corners += more.corners.size(), triangles += more.facet_of.size();
  out.first.reserve(facets + 1), out.seed.reserve(facets);
  out.corners.reserve(corners), out.across.reserve(corners), out.facet_of.reserve(triangles);
  for (const ConvexFacets& more : found) {
    const auto facet_offset = static_cast<std::int32_t>(out.size());
    const auto corner_offset = static_cast<std::uint32_t>(out.corners.size());
    out.corners.insert(out.corners.end(), more.corners.begin(), more.corners.end());
    out.across.insert(out.across.end(), more.across.begin(), more.across.end());
    out.seed.insert(out.seed.end(), more.seed.begin(), more.seed.end());
    for (std::size_t f = 1; f < more.first.size(); ++f) out.first.push_back(corner_offset + more.first[f]);
    for (std::int32_t f : more.facet_of) out.facet_of.push_back(f < 0 ? f : f + facet_offset);
  }
}

}  // namespace blockplan::detail
