// Internal: a TriMesh as a committed Embree triangle geometry (single-precision vertices), shared by
// the contact finder and the exact engine.
#pragma once

#include <embree3/rtcore.h>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// A new, committed triangle geometry holding `mesh`; the caller attaches and releases it.
inline RTCGeometry embree_triangles(RTCDevice device, const TriMesh& mesh) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), static_cast<std::size_t>(mesh.vertex_count())));
  for (Eigen::Index i = 0; i < mesh.vertex_count(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh.vertices(i, k));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned),
                                                           static_cast<std::size_t>(mesh.triangle_count())));
  for (Eigen::Index i = 0; i < mesh.triangle_count(); ++i)
    for (int k = 0; k < 3; ++k) t[3 * i + k] = static_cast<unsigned>(mesh.triangles(i, k));
  rtcCommitGeometry(g);
  return g;
}

}  // namespace blockplan::detail
