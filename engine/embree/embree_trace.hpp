// Internal: a ray's inside segments from an Embree scene whose geometry ids are part indices, as
// the exact engine traces its whole scene and the voxel engine its slender parts. Every crossing is
// recorded by a context filter that rejects it, so the traversal goes on to the next; crossings
// are then paired per part into inside segments by winding.
#pragma once

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/geometry_engine.hpp"
#include "embree_mesh.hpp"

namespace blockplan::detail {

struct RayCrossing {
  float t;
  int part;
  int entering;  // +1 entering the part, −1 leaving
};

struct CrossingContext {
  RTCIntersectContext context;         // first member: Embree passes this pointer back to the filter
  const Assembly* assembly = nullptr;  ///< geometry id = part index
  const TriMesh* mesh = nullptr;       ///< or one mesh, geometry id 0
  Eigen::Vector3d direction;
  std::vector<RayCrossing>* hits;
};

/// The context filter that records every crossing and rejects it, so that the traversal goes on.
inline void record_crossing(const RTCFilterFunctionNArguments* args) {
  auto* c = reinterpret_cast<const CrossingContext*>(args->context);
  const unsigned part = RTCHitN_geomID(args->hit, args->N, 0);
  const unsigned prim = RTCHitN_primID(args->hit, args->N, 0);
  const TriMesh& mesh = c->mesh ? *c->mesh : c->assembly->parts[part].mesh;
  const Eigen::Vector3d n =
      (mesh.corner(prim, 1) - mesh.corner(prim, 0)).cross(mesh.corner(prim, 2) - mesh.corner(prim, 0));
  const double facing = n.dot(c->direction);
  if (facing != 0)
    c->hits->push_back({RTCRayN_tfar(args->ray, args->N, 0), static_cast<int>(part), facing < 0 ? +1 : -1});
  args->valid[0] = 0;  // reject: keep traversing
}

/// Appends to `out` the ray's inside segments of every part in `scene` (built with the context
/// filter flag; geometry id = part index of `assembly`) over [0, t_max], part by part. A part the
/// ray starts inside is inside from t = 0; one it is still inside at t_max, up to t_max.
inline void trace_mesh_segments(RTCScene scene, const Assembly& assembly, const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& direction, double t_max, std::vector<RaySegment>& out) {
  thread_local std::vector<RayCrossing> hits;
  hits.clear();
  CrossingContext c;
  rtcInitIntersectContext(&c.context);
  c.context.filter = record_crossing;
  c.assembly = &assembly;
  c.direction = direction;
  c.hits = &hits;
  RTCRayHit rh = embree_ray(origin, direction, static_cast<float>(t_max));
  rtcIntersect1(scene, &c.context, &rh);
  std::sort(hits.begin(), hits.end(), [](const RayCrossing& a, const RayCrossing& b) {
    return a.part != b.part ? a.part < b.part : a.t != b.t ? a.t < b.t : a.entering < b.entering;
  });
  for (std::size_t k = 0; k < hits.size();) {
    const int part = hits[k].part;
    // a ray whose first crossing of a part leaves it started inside: inside from t = 0
    int depth = hits[k].entering < 0 ? 1 : 0;
    double enter = 0;
    const std::size_t first = k;
    for (; k < hits.size() && hits[k].part == part; ++k) {
      // an edge or vertex hit twice reports the same crossing twice: count it once
      if (k > first && hits[k - 1].entering == hits[k].entering &&
          std::abs(hits[k - 1].t - hits[k].t) <= 1e-5f * (1 + std::abs(hits[k].t)))
        continue;
      const int before = depth;
      depth += hits[k].entering;
      if (before <= 0 && depth > 0) enter = hits[k].t;
      if (before > 0 && depth <= 0 && hits[k].t > enter) out.push_back({part, enter, hits[k].t});
    }
    if (depth > 0 && t_max > enter) out.push_back({part, enter, t_max});  // still inside at t_max
  }
}

/// Segments in the order the ray meets them (ties by part).
inline void sort_segments(std::vector<RaySegment>& segments) {
  std::sort(segments.begin(), segments.end(), [](const RaySegment& a, const RaySegment& b) {
    return a.enter != b.enter ? a.enter < b.enter : a.part < b.part;
  });
}

}  // namespace blockplan::detail
