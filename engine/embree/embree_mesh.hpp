// Internal: Embree as the contact finder and the exact engine use it — a device and scenes that
// release themselves, and a TriMesh as a committed triangle geometry (single-precision vertices).
#pragma once

#include <embree3/rtcore.h>

#include <utility>

#include "blockplan/error.hpp"
#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// An Embree device, released with the object.
class EmbreeDevice {
 public:
  EmbreeDevice() : device_(rtcNewDevice(nullptr)) {
    BP_CHECK(device_, internal, "Embree device could not be created (error " << rtcGetDeviceError(nullptr) << ")");
  }
  ~EmbreeDevice() { rtcReleaseDevice(device_); }
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;
  RTCDevice get() const { return device_; }

 private:
  RTCDevice device_;
};

/// An Embree scene of `device` (which must outlive it), released with the object; movable, so that
/// a vector can hold one per part.
class EmbreeScene {
 public:
  explicit EmbreeScene(RTCDevice device) : scene_(rtcNewScene(device)) {
    BP_CHECK(scene_, internal, "Embree scene could not be created (error " << rtcGetDeviceError(device) << ")");
  }
  ~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
  }
  EmbreeScene(EmbreeScene&& other) noexcept : scene_(std::exchange(other.scene_, nullptr)) {}
  EmbreeScene& operator=(EmbreeScene&& other) noexcept {
    std::swap(scene_, other.scene_);
    return *this;
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  RTCScene get() const { return scene_; }

 private:
  RTCScene scene_;
};

/// A new, committed triangle geometry holding `mesh`; the caller attaches and releases it.
inline RTCGeometry embree_triangles(RTCDevice device, const TriMesh& mesh) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v =
      static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                  static_cast<std::size_t>(mesh.vertex_count())));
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

/// A ray from `origin` along `direction` over [0, t_far], with no hit yet.
inline RTCRayHit embree_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, float t_far) {
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(direction.x());
  rh.ray.dir_y = static_cast<float>(direction.y());
  rh.ray.dir_z = static_cast<float>(direction.z());
  rh.ray.tnear = 0;
  rh.ray.tfar = t_far;
  rh.ray.mask = 0xFFFFFFFF;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

/// A point query about `centre` reaching `radius` (the caller widens it for the float BVH).
inline RTCPointQuery embree_point_query(const Eigen::Vector3d& centre, double radius) {
  RTCPointQuery q;
  q.x = static_cast<float>(centre.x());
  q.y = static_cast<float>(centre.y());
  q.z = static_cast<float>(centre.z());
  q.time = 0;
  q.radius = static_cast<float>(radius);
  return q;
}

}  // namespace blockplan::detail
