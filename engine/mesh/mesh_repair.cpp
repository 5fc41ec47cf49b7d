#include "blockplan/mesh_repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "blockplan/error.hpp"
#include "boundary_repair.hpp"

namespace blockplan {
namespace {

struct CoordKey {
  std::uint64_t bits[3];
  bool operator==(const CoordKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};
struct CoordHash {
  std::size_t operator()(const CoordKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t b : k.bits) h = (h ^ b) * 1099511628211ull + (h >> 29);
    return static_cast<std::size_t>(h);
  }
};

CoordKey key_of(const Eigen::Vector3d& p) {
  CoordKey k;
  for (int i = 0; i < 3; ++i) {
    const double v = p[i] == 0.0 ? 0.0 : p[i];  // -0 and +0 are the same point
    std::memcpy(&k.bits[i], &v, sizeof v);
  }
  return k;
}

std::string exact_point_text(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

void check_finite(const TriMesh& mesh) {
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v)
    BP_CHECK(mesh.vertices.row(v).allFinite(), input, "non-finite coordinate (NaN or infinity) at vertex " << v);
}

std::size_t weld(TriMesh& mesh) {
  std::unordered_map<CoordKey, int, CoordHash> index_of;
  index_of.reserve(static_cast<std::size_t>(mesh.vertex_count()));
  std::vector<int> remap(static_cast<std::size_t>(mesh.vertex_count()));
  Vertices kept(mesh.vertex_count(), 3);
  int next = 0;
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v) {
    auto [it, inserted] = index_of.emplace(key_of(mesh.vertices.row(v).transpose()), next);
    if (inserted) kept.row(next++) = mesh.vertices.row(v);
    remap[static_cast<std::size_t>(v)] = it->second;
  }
  return detail::keep_vertices(mesh, kept, next, remap);
}

std::size_t drop_degenerate(TriMesh& mesh, double min_twice_area) {
  Eigen::Index out = 0;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    const int a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    if (a == b || b == c || a == c) continue;
    const Eigen::Vector3d pa = mesh.corner(t, 0);
    if ((mesh.corner(t, 1) - pa).cross(mesh.corner(t, 2) - pa).norm() <= min_twice_area) continue;
    mesh.triangles.row(out++) = mesh.triangles.row(t);
  }
  const std::size_t dropped = static_cast<std::size_t>(mesh.triangle_count() - out);
  mesh.triangles.conservativeResize(out, 3);
  return dropped;
}

struct EdgeUse {
  int lo, hi;  // vertex indices, lo < hi
  int triangle;
  bool forward;  // the triangle traverses lo→hi
  bool operator<(const EdgeUse& o) const {
    return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : triangle < o.triangle;
  }
};

struct Neighbour {
  int triangle;
  bool same_direction;  // both triangles traverse the shared edge the same way: orientations disagree
};

/// Adjacency across every edge; throws for open or non-manifold surfaces.
std::vector<std::vector<Neighbour>> adjacency(const TriMesh& mesh, std::size_t dropped) {
  std::vector<EdgeUse> uses;
  uses.reserve(static_cast<std::size_t>(mesh.triangle_count()) * 3);
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(t, k), b = mesh.triangles(t, (k + 1) % 3);
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<int>(t), a < b});
    }
  std::sort(uses.begin(), uses.end());
  std::vector<std::vector<Neighbour>> next(static_cast<std::size_t>(mesh.triangle_count()));
  std::size_t open_edges = 0, nonmanifold_edges = 0;
  const EdgeUse* first_open = nullptr;
  const EdgeUse* first_nonmanifold = nullptr;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    if (j - i == 1) {
      if (!open_edges++) first_open = &uses[i];
    } else if (j - i > 2) {
      if (!nonmanifold_edges++) first_nonmanifold = &uses[i];
    } else {
      const EdgeUse &u = uses[i], &v = uses[i + 1];
      const bool same = u.forward == v.forward;
      next[static_cast<std::size_t>(u.triangle)].push_back({v.triangle, same});
      next[static_cast<std::size_t>(v.triangle)].push_back({u.triangle, same});
    }
    i = j;
  }
  auto midpoint = [&](const EdgeUse* e) {
    return exact_point_text(0.5 * (mesh.vertices.row(e->lo) + mesh.vertices.row(e->hi)).transpose());
  };
  const std::string after = dropped ? " (after dropping " + std::to_string(dropped) + " degenerate triangles)" : "";
  BP_CHECK(nonmanifold_edges == 0, input,
           "non-manifold mesh: " << nonmanifold_edges << " edges shared by three or more triangles, "
                                 << "first at " << midpoint(first_nonmanifold) << after);
  BP_CHECK(
      open_edges == 0, input,
      "open (non-watertight) mesh: " << open_edges << " boundary edges, first at " << midpoint(first_open) << after);
  return next;
}

void flip(TriMesh& mesh, Eigen::Index t) { std::swap(mesh.triangles(t, 1), mesh.triangles(t, 2)); }

/// Generalised winding number of `mesh`'s triangles `tris` around p (±1 inside, 0 outside).
double winding_number(const TriMesh& mesh, const std::vector<int>& tris, const Eigen::Vector3d& p) {
  double total = 0;
  for (int t : tris) {
    const Eigen::Vector3d a = mesh.corner(t, 0) - p, b = mesh.corner(t, 1) - p, c = mesh.corner(t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(num, den);  // Van Oosterom & Strackee
  }
  return total / (4.0 * M_PI);
}

}  // namespace

std::vector<Finding> RepairReport::findings(const std::string& unit_name) const {
  std::vector<Finding> out;
  auto add = [&](const char* kind, std::string message, std::map<std::string, double> numbers) {
    out.push_back({"", "", kind, std::move(message), std::move(numbers)});
  };
  if (near_welded_vertices) {
    std::ostringstream s;
    s.precision(3);
    s << "welded " << near_welded_vertices << " vertices that were within " << weld_distance << " " << unit_name
      << " of another";
    add("weld", s.str(), {{"vertices", double(near_welded_vertices)}, {"distance", weld_distance}});
  }
  if (tjunctions_split)
    add("t-junction", "split " + std::to_string(tjunctions_split) + " edges at vertices lying on them (T-junctions)",
        {{"splits", double(tjunctions_split)}});
  if (holes_filled) {
    std::ostringstream s;
    s.precision(3);
    s << "closed " << holes_filled << " small hole" << (holes_filled == 1 ? "" : "s") << ", adding " << hole_area_added
      << " " << unit_name << "^2 of area";
    add("hole-filled", s.str(), {{"holes", double(holes_filled)}, {"area", hole_area_added}});
  }
  if (degenerate_dropped)
    add("degenerate", "dropped " + std::to_string(degenerate_dropped) + " degenerate triangles",
        {{"triangles", double(degenerate_dropped)}});
  if (flipped_triangles)
    add("reoriented",
        "reoriented " + std::to_string(flipped_triangles) + " triangles that disagreed with their neighbours",
        {{"triangles", double(flipped_triangles)}});
  if (inverted) add("inverted", "inverted orientation (normals pointing inward) repaired", {});
  return out;
}

namespace {

std::string area_text(double area, const RepairOptions& options) {
  std::ostringstream s;
  s.precision(3);
  s << area << " " << (options.unit_name.empty() ? "units" : options.unit_name) << "^2";
  return s.str();
}

double surface_area(const TriMesh& mesh) {
  double area = 0;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    area += 0.5 * (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0)).norm();
  return area;
}

/// Closes what the export left open (T-junctions, small holes) or refuses the mesh, saying how
/// large its largest opening is.
void close_boundary(TriMesh& mesh, double weld_distance, const RepairOptions& options, RepairReport& report) {
  report.tjunctions_split = detail::split_tjunctions(mesh, weld_distance);
  const double area = surface_area(mesh);
  const detail::HoleFilling holes = detail::fill_small_holes(mesh, options.hole_area_fraction * area);
  if (!holes.boundary_edges) return;
  BP_CHECK(holes.loops_closed, input,
           "open (non-watertight) mesh: " << holes.boundary_edges << " boundary edges that do not form closed loops");
  std::ostringstream fraction;
  fraction.precision(3);
  fraction << 100.0 * holes.largest_area / area << "% of the surface";
  BP_CHECK(holes.filled == holes.loops, input,
           "open (non-watertight) mesh: " << holes.boundary_edges << " boundary edges in " << holes.loops
                                          << (holes.loops == 1 ? " opening" : " openings") << "; the largest needs "
                                          << area_text(holes.largest_area, options) << " to close (" << fraction.str()
                                          << ", over the " << 100.0 * options.hole_area_fraction
                                          << "% a hole may have), at " << exact_point_text(holes.largest_at));
  report.holes_filled = holes.filled;
  report.hole_area_added = holes.area_added;
}

/// Each shell (edge-connected triangles) oriented consistently with its first triangle, breadth
/// first, deterministic; the triangles that had to flip marked in `flipped`.
std::vector<std::vector<int>> orient_shells(const TriMesh& mesh, const std::vector<std::vector<Neighbour>>& next,
                                            std::vector<char>& flipped) {
  const std::size_t n = next.size();
  std::vector<int> shell_of(n, -1);
  flipped.assign(n, 0);
  std::vector<std::vector<int>> shells;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (shell_of[seed] >= 0) continue;
    const int id = static_cast<int>(shells.size());
    std::vector<int>& members = shells.emplace_back();
    shell_of[seed] = id;
    members.push_back(static_cast<int>(seed));
    for (std::size_t head = 0; head < members.size(); ++head) {
      const int t = members[head];
      for (const Neighbour& nb : next[static_cast<std::size_t>(t)]) {
        const char want = static_cast<char>(flipped[static_cast<std::size_t>(t)] ^ nb.same_direction);
        auto& other = shell_of[static_cast<std::size_t>(nb.triangle)];
        if (other < 0) {
          other = id;
          flipped[static_cast<std::size_t>(nb.triangle)] = want;
          members.push_back(nb.triangle);
        } else {
          BP_CHECK(
              flipped[static_cast<std::size_t>(nb.triangle)] == want, input,
              "non-orientable surface (like a Moebius strip) near " << exact_point_text(mesh.corner(nb.triangle, 0)));
        }
      }
    }
  }
  return shells;
}

/// Keeps the majority orientation of each shell, so that the count names the few odd triangles.
std::size_t flip_minorities(TriMesh& mesh, const std::vector<std::vector<int>>& shells,
                            const std::vector<char>& flipped) {
  std::size_t count = 0;
  for (const auto& members : shells) {
    std::size_t odd = 0;
    for (int t : members) odd += flipped[static_cast<std::size_t>(t)];
    const bool invert_choice = odd * 2 > members.size();
    for (int t : members)
      if (flipped[static_cast<std::size_t>(t)] != invert_choice) flip(mesh, t), ++count;
  }
  return count;
}

/// Outward orientation: a shell nested in an odd number of others bounds a cavity and faces
/// inward. True if some shell was turned inside out.
bool face_shells_outward(TriMesh& mesh, const std::vector<std::vector<int>>& shells) {
  std::vector<Box3> shell_box(shells.size());
  std::vector<double> shell_volume(shells.size(), 0.0);
  for (std::size_t s = 0; s < shells.size(); ++s) {
    for (int t : shells[s])
      for (int k = 0; k < 3; ++k) shell_box[s].extend(mesh.corner(t, k));
    // about a point of the shell: about the origin, a 4 µm box 2 cm out sums terms of 10⁻¹⁵ to its
    // 10⁻¹⁶ volume, and its sign is noise (found by the pipeline property test)
    const Eigen::Vector3d r = shell_box[s].center();
    for (int t : shells[s])
      shell_volume[s] += (mesh.corner(t, 0) - r).dot((mesh.corner(t, 1) - r).cross(mesh.corner(t, 2) - r)) / 6.0;
  }
  bool reversed = false;
  for (std::size_t s = 0; s < shells.size(); ++s) {
    const Eigen::Vector3d probe = mesh.corner(shells[s].front(), 0);
    int depth = 0;
    for (std::size_t o = 0; o < shells.size(); ++o)
      if (o != s && shell_box[o].contains(probe) && std::abs(winding_number(mesh, shells[o], probe)) > 0.5) ++depth;
    const bool want_positive = depth % 2 == 0;
    if ((shell_volume[s] > 0) != want_positive) {
      for (int t : shells[s]) flip(mesh, t);
      reversed = true;
    }
  }
  return reversed;
}

}  // namespace

RepairReport repair_mesh(TriMesh& mesh, const RepairOptions& options) {
  RepairReport report;
  BP_CHECK(mesh.triangle_count() > 0, input, "empty mesh: no triangles");
  check_finite(mesh);
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k)
      BP_CHECK(mesh.triangles(t, k) >= 0 && mesh.triangles(t, k) < mesh.vertex_count(), input,
               "triangle " << t << " refers to vertex " << mesh.triangles(t, k) << " of " << mesh.vertex_count());
  report.welded_vertices = weld(mesh);
  const double diagonal = bounds_of(mesh).diagonal().norm();
  double weld_distance = options.weld_relative * diagonal;
  if (options.weld_max > 0) weld_distance = std::min(weld_distance, options.weld_max);
  report.weld_distance = weld_distance;
  report.near_welded_vertices = detail::weld_within(mesh, weld_distance);
  const double min_twice_area = 2.0 * std::pow(options.degenerate_relative * diagonal, 2);
  report.degenerate_dropped = drop_degenerate(mesh, min_twice_area);
  BP_CHECK(mesh.triangle_count() > 0, input, "empty mesh: every triangle is degenerate");
  close_boundary(mesh, weld_distance, options, report);

  std::vector<char> flipped;
  const std::vector<std::vector<int>> shells = orient_shells(mesh, adjacency(mesh, report.degenerate_dropped), flipped);
  report.flipped_triangles = flip_minorities(mesh, shells, flipped);
  report.shells = shells.size();
  report.inverted = face_shells_outward(mesh, shells);
  return report;
}

}  // namespace blockplan
