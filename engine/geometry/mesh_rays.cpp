#include "mesh_rays.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstdint>
#include <optional>

#include "box_index.hpp"
#include "embree_mesh.hpp"
#include "embree_trace.hpp"

namespace blockplan::detail {

struct MeshRays::Scenes {
  const Assembly* assembly = nullptr;
  std::vector<char> slender;
  EmbreeDevice device;  // first: the scenes are released before it
  std::optional<EmbreeScene> slender_parts, every_part;
  const GeometryEngine* exact = nullptr;  ///< traces the rays from slender parts, if given
  BoxIndex starts;                        ///< slender parts' boxes grown by one voxel
};

namespace {

/// A committed scene of the flagged parts (geometry id = part index), with the exact engine's flags
/// so that its segments are the exact engine's to the bit.
EmbreeScene scene_of(RTCDevice device, const Assembly& assembly, const std::vector<char>& flagged) {
  EmbreeScene scene(device);
  rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
  for (std::size_t p = 0; p < assembly.parts.size(); ++p) {
    if (!flagged[p]) continue;
    RTCGeometry g = embree_triangles(device, assembly.parts[p].mesh);
    rtcAttachGeometryByID(scene.get(), g, static_cast<unsigned>(p));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene.get());
  return scene;
}

}  // namespace

std::unique_ptr<MeshRays> MeshRays::make(const Assembly& assembly, const std::vector<char>& slender, double resolution,
                                         const GeometryEngine* exact) {
  if (slender.size() != assembly.parts.size() || std::find(slender.begin(), slender.end(), 1) == slender.end())
    return nullptr;
  auto s = std::make_unique<Scenes>();
  s->assembly = &assembly;
  s->slender = slender;
  s->exact = exact;
  std::vector<Box3> starts;
  for (std::size_t p = 0; p < slender.size(); ++p)
    if (slender[p]) {
      const Box3& b = assembly.parts[p].mass.bounds;
      starts.emplace_back(b.min().array() - resolution, b.max().array() + resolution);
    }
  s->starts = BoxIndex(std::move(starts));
  s->slender_parts.emplace(scene_of(s->device.get(), assembly, slender));
  if (!exact) s->every_part.emplace(scene_of(s->device.get(), assembly, std::vector<char>(slender.size(), 1)));
  return std::unique_ptr<MeshRays>(new MeshRays(std::move(s)));
}

MeshRays::MeshRays(std::unique_ptr<Scenes> scenes) : scenes_(std::move(scenes)) {}
MeshRays::~MeshRays() = default;

const std::vector<char>& MeshRays::slender() const { return scenes_->slender; }

bool MeshRays::starts_at_slender(const Eigen::Vector3d& origin) const { return scenes_->starts.contains(origin); }

void MeshRays::trace_all(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                         std::vector<RaySegment>& out) const {
  if (scenes_->exact) {
    scenes_->exact->trace(origin, direction, t_max, out);
    return;
  }
  out.clear();
  trace_mesh_segments(scenes_->every_part->get(), *scenes_->assembly, origin, direction, t_max, out);
  sort_segments(out);
}

void MeshRays::add_slender(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                           std::vector<RaySegment>& out) const {
  trace_mesh_segments(scenes_->slender_parts->get(), *scenes_->assembly, origin, direction, t_max, out);
  sort_segments(out);
}

}  // namespace blockplan::detail
