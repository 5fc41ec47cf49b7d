#include "collision_proof.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "blockplan/contact.hpp"
#include "closest_on_triangle.hpp"
#include "embree_mesh.hpp"
#include "embree_trace.hpp"

namespace blockplan::detail {
namespace {

/// Points tried per proof: the contact a voxel sweep met is mostly within a voxel of its ray, and
/// a proof that fails costs a fraction of the exact sweep that follows it.
constexpr std::size_t kMostTries = 16;
/// A triangle tried faces the motion at least this much (cos 75°): the ray from behind it leaves
/// the part within a few ε.
constexpr double kLeastFacing = 0.25;

/// A triangle of one part, by how far it lies from `where`.
struct NearTriangle {
  double distance;
  std::size_t part;
  Eigen::Index triangle;
};

struct GatherState {
  const TriMesh* mesh;
  std::size_t part;
  Eigen::Vector3d where, direction;
  double radius;
  std::vector<NearTriangle>* out;
};

bool gather_front(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<GatherState*>(args->userPtr);
  const auto t = static_cast<Eigen::Index>(args->primID);
  if (s->mesh->unit_normal(t).dot(s->direction) < kLeastFacing) return false;
  const double d = triangle_distance(s->where, s->mesh->corner(t, 0), s->mesh->corner(t, 1), s->mesh->corner(t, 2));
  if (d <= s->radius) s->out->push_back({d, s->part, t});
  return false;
}

/// The moving parts' front-facing triangles within `radius` of `where`, nearest first (ties by
/// part, then triangle): the order does not depend on Embree's.
std::vector<NearTriangle> front_triangles_near(const Assembly& assembly, const SweepScenes& scenes,
                                               const SweepRequest& request, const Eigen::Vector3d& where,
                                               double radius) {
  std::vector<NearTriangle> out;
  for (std::size_t s : request.moving) {
    const Box3& box = assembly.parts[s].mass.bounds;
    if (box.exteriorDistance(where) > radius) continue;
    GatherState state{&assembly.parts[s].mesh, s, where, request.direction, radius, &out};
    query_part(scenes, s, where, radius * (1 + 1e-5) + 1e-5 * (1 + where.cwiseAbs().maxCoeff()), gather_front, &state);
  }
  std::sort(out.begin(), out.end(), [](const NearTriangle& a, const NearTriangle& b) {
    return std::tie(a.distance, a.part, a.triangle) < std::tie(b.distance, b.part, b.triangle);
  });
  if (out.size() > kMostTries) out.resize(kMostTries);
  return out;
}

struct ClearState {
  const TriMesh* mesh;
  Eigen::Vector3d point;
  double clearance;
  bool clear = true;
};

bool check_clear(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<ClearState*>(args->userPtr);
  const auto t = static_cast<Eigen::Index>(args->primID);
  if (triangle_distance(s->point, s->mesh->corner(t, 0), s->mesh->corner(t, 1), s->mesh->corner(t, 2)) >= s->clearance)
    return false;
  s->clear = false;
  args->query->radius = 0;  // nothing more to learn: the traversal stops
  return true;
}

/// No triangle of `mesh`, part `part`'s (in its scene), nearer to `point` than `clearance`.
bool clear_of(const SweepScenes& scenes, const TriMesh& mesh, std::size_t part, const Eigen::Vector3d& point,
              double clearance) {
  ClearState state{&mesh, point, clearance};
  query_part(scenes, part, point, clearance * (1 + 1e-5) + 1e-5 * (1 + point.cwiseAbs().maxCoeff()), check_clear,
             &state);
  return state.clear;
}

/// Whether the first of the ray's segments of `part` among `segments` starts at the ray's origin
/// (the first crossing of the part's surface leaves it).
bool starts_inside(const std::vector<RaySegment>& segments, std::size_t part) {
  for (const RaySegment& s : segments)
    if (s.part == static_cast<int>(part)) return s.enter == 0;
  return false;
}

/// Whether the ray at t is inside `part` by more than `band` along it: a crossing on the part's own
/// surface, within the band, is a touching contact (a pin in a bore of its own radius), not an
/// overlap of the start.
bool inside_at(const std::vector<RaySegment>& segments, std::size_t part, double t, double band) {
  for (const RaySegment& s : segments)
    if (s.part == static_cast<int>(part) && s.enter + band < t && t < s.exit - band) return true;
  return false;
}

/// The proof from the point c of moving part s (collision_proof.hpp), or free.
SweepHit prove_from(const Assembly& assembly, RTCScene whole, const SweepRequest& request, std::size_t s,
                    const Eigen::Vector3d& c, double reach, double eps) {
  const Eigen::Vector3d& u = request.direction;
  thread_local std::vector<RaySegment> ahead, behind;
  ahead.clear();
  trace_mesh_segments(whole, assembly, c, u, reach, ahead);
  if (!starts_inside(ahead, s)) return {};
  SweepHit hit;
  // where the ray crosses an obstacle's surface, into it or out of it (CAD parts often overlap a
  // little as they stand: the crossing out of one, past s's own surface, proves as well)
  auto take = [&](int part, double t) {
    if (inside_at(ahead, s, t, eps / 16)) return;
    if (hit.free() || t < hit.distance || (t == hit.distance && part < hit.part)) hit = {part, t};
  };
  for (const RaySegment& seg : ahead) {
    if (seg.part == static_cast<int>(s) || !request.obstacle[static_cast<std::size_t>(seg.part)]) continue;
    if (seg.enter > 0) take(seg.part, seg.enter);
    if (seg.exit < reach) take(seg.part, seg.exit);
  }
  if (hit.free()) return {};
  behind.clear();
  trace_mesh_segments(whole, assembly, c, -u, assembly.parts[s].mass.bounds.diagonal().norm(), behind);
  if (!starts_inside(behind, s)) return {};
  // reported where s's surface, the last crossing of it before x, reaches x: where the two meet
  // along this ray (the overlap passes ε within c's clearance beyond, inside the sweep's distance)
  double surface = 0;
  for (const RaySegment& seg : ahead)
    if (seg.part == static_cast<int>(s) && seg.exit <= hit.distance + eps / 16) surface = std::max(surface, seg.exit);
  hit.distance = std::max(0.0, hit.distance - surface);
  hit.first = false;
  return hit;
}

}  // namespace

SweepHit prove_collision(const Assembly& assembly, RTCScene whole, const SweepScenes& scenes,
                         const SweepRequest& request, const Eigen::Vector3d& where, double radius) {
  const double eps = request.tolerance > 0 ? request.tolerance : default_contact_tolerance(assembly);
  const double reach = request.distance;
  if (reach <= 0) return {};
  for (const NearTriangle& near : front_triangles_near(assembly, scenes, request, where, radius)) {
    const TriMesh& mesh = assembly.parts[near.part].mesh;
    const Eigen::Vector3d centre =
        (mesh.corner(near.triangle, 0) + mesh.corner(near.triangle, 1) + mesh.corner(near.triangle, 2)) / 3;
    const Eigen::Vector3d c = centre - 2 * eps * mesh.unit_normal(near.triangle);
    // clear by ε and a sixteenth, and by what single precision may cost the rays
    const double clearance = eps * (1 + 1.0 / 16) + 1e-6 * (1 + c.cwiseAbs().maxCoeff() + reach);
    if (!clear_of(scenes, mesh, near.part, c, clearance)) continue;
    const SweepHit hit = prove_from(assembly, whole, request, near.part, c, reach, eps);
    if (!hit.free()) return hit;
  }
  return {};
}

}  // namespace blockplan::detail
