#include "mesh_rays.hpp"

#include <embree3/rtcore.h>

#include <algorithm>

#include "../embree/embree_mesh.hpp"
#include "../embree/embree_trace.hpp"

namespace blockplan::detail {

struct MeshRays::Scenes {
  const Assembly* assembly = nullptr;
  EmbreeDevice device;  // first: the scenes are released before it
  std::vector<char> flags[2];
  std::vector<EmbreeScene> scenes;
  std::vector<Box3> starts;  ///< slender parts' boxes grown by one voxel: rays from here take set 1
};

std::unique_ptr<MeshRays> MeshRays::make(const Assembly& assembly, const std::vector<char>& slender,
                                         double resolution) {
  if (slender.size() != assembly.parts.size() || std::find(slender.begin(), slender.end(), 1) == slender.end())
    return nullptr;
  auto s = std::make_unique<Scenes>();
  s->assembly = &assembly;
  s->flags[0] = slender;
  s->flags[1] = slender;
  const std::size_t n = assembly.parts.size();
  auto grown = [](const Box3& b, double by) { return Box3(b.min().array() - by, b.max().array() + by); };
  for (std::size_t p = 0; p < n; ++p)
    if (slender[p]) s->starts.push_back(grown(assembly.parts[p].mass.bounds, resolution));
  for (std::size_t q = 0; q < n; ++q) {
    const Box3 near = grown(assembly.parts[q].mass.bounds, 2 * resolution);
    for (std::size_t p = 0; p < n && !s->flags[1][q]; ++p)
      if (slender[p] && near.intersects(assembly.parts[p].mass.bounds)) s->flags[1][q] = 1;
  }
  for (const std::vector<char>& flags : s->flags) {
    EmbreeScene& scene = s->scenes.emplace_back(s->device.get());
    // the exact engine's flags, so that these segments are the exact engine's to the bit
    rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
    for (std::size_t p = 0; p < n; ++p) {
      if (!flags[p]) continue;
      RTCGeometry g = embree_triangles(s->device.get(), assembly.parts[p].mesh);
      rtcAttachGeometryByID(scene.get(), g, static_cast<unsigned>(p));
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene.get());
  }
  return std::unique_ptr<MeshRays>(new MeshRays(std::move(s)));
}

MeshRays::MeshRays(std::unique_ptr<Scenes> scenes) : scenes_(std::move(scenes)) {}
MeshRays::~MeshRays() = default;

int MeshRays::set_for(const Eigen::Vector3d& origin) const {
  // a DIG row traces all its rays from one centroid: the answer is kept for the next ray
  thread_local const MeshRays* last_rays = nullptr;
  thread_local Eigen::Vector3d last_origin;
  thread_local int last_set = 0;
  if (last_rays == this && last_origin == origin) return last_set;
  int set = 0;
  for (const Box3& b : scenes_->starts)
    if (b.contains(origin)) {
      set = 1;
      break;
    }
  last_rays = this;
  last_origin = origin;
  last_set = set;
  return set;
}

const std::vector<char>& MeshRays::parts(int set) const { return scenes_->flags[set]; }

std::size_t MeshRays::count(int set) const {
  return static_cast<std::size_t>(std::count(scenes_->flags[set].begin(), scenes_->flags[set].end(), 1));
}

void MeshRays::trace(int set, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                     std::vector<RaySegment>& out) const {
  trace_mesh_segments(scenes_->scenes[static_cast<std::size_t>(set)].get(), *scenes_->assembly, origin, direction,
                      t_max, out);
  sort_segments(out);
}

}  // namespace blockplan::detail
