// The exact engine: every part's triangles in one Embree scene (geometry id = part index); a ray's
// inside segments come from every crossing of it (embree_trace.hpp).
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/voxel.hpp"  // default_resolution: both engines space shells alike
#include "collision_proof.hpp"
#include "embree_mesh.hpp"
#include "embree_trace.hpp"
#include "exact_sweep.hpp"
#include "repeated_pairs.hpp"

namespace blockplan {
namespace {

/// Each triangle's box, rounded outwards to single precision (SweepScenes::triangle_boxes), into
/// `out` (one a triangle).
void round_triangle_boxes(const TriMesh& mesh, Eigen::AlignedBox3f* out) {
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    Box3 box;
    for (int k = 0; k < 3; ++k) box.extend(mesh.corner(t, k));
    Eigen::AlignedBox3f& rounded = out[t];
    for (int axis = 0; axis < 3; ++axis) {
      rounded.min()[axis] = std::nextafter(static_cast<float>(box.min()[axis]), -INFINITY);
      rounded.max()[axis] = std::nextafter(static_cast<float>(box.max()[axis]), INFINITY);
    }
  }
}

class ExactEngine final : public GeometryEngine {
 public:
  ExactEngine(const Assembly& assembly, const std::vector<std::size_t>& same_shape)
      : assembly_(assembly), scene_(device_.get()), resolution_(default_resolution(assembly)) {
    rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_HIGH);
    // rays go to the whole scene; each sweep's point queries to the parts in its way alone, so that
    // they do not walk the moving set's own triangles
    part_scenes_.first_triangle.push_back(0);
    // facets are flat to a hundredth of the contact tolerance: their prisms' faces lie as near
    // their triangles' as rounding allows. Each part's facets and triangle boxes are found side by
    // side (four fifths of building the engine for the 2.4 million triangles of sixteen threaded
    // pumps), then joined in part order; Embree's calls stay on this thread.
    const double flatness = 0.01 * default_contact_tolerance(assembly);
    const std::size_t parts = assembly.parts.size();
    for (std::size_t p = 0; p < parts; ++p)
      part_scenes_.first_triangle.push_back(part_scenes_.first_triangle.back() +
                                            static_cast<std::size_t>(assembly.parts[p].mesh.triangle_count()));
    part_scenes_.triangle_boxes.resize(part_scenes_.first_triangle.back());
    std::vector<detail::ConvexFacets> facets(parts);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t p = 0; p < static_cast<std::ptrdiff_t>(parts); ++p) {
      const auto part = static_cast<std::size_t>(p);
      const TriMesh& mesh = assembly.parts[part].mesh;
      round_triangle_boxes(mesh, part_scenes_.triangle_boxes.data() + part_scenes_.first_triangle[part]);
      detail::append_convex_facets(mesh, flatness, facets[part]);
    }
    detail::join_facets(facets, part_scenes_.facets);
    share_copies_scenes(assembly, same_shape);
    for (std::size_t p = 0; p < parts; ++p) {
      part_scenes_.first_facet.push_back(part_scenes_.first_facet.back() + facets[p].size());
      RTCGeometry g = detail::embree_triangles(device_.get(), assembly.parts[p].mesh);
      rtcAttachGeometryByID(scene_.get(), g, static_cast<unsigned>(p));
      if (part_scenes_.scene_of[p] == part_scenes_.scenes.size()) {
        detail::EmbreeScene& own = part_scenes_.scenes.emplace_back(device_.get());
        rtcAttachGeometryByID(own.get(), g, 0);
        rtcCommitScene(own.get());
      }
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_.get());
  }

  EngineKind kind() const override { return EngineKind::exact; }
  double resolution() const override { return resolution_; }

  /// A prism per facet of the moving parts, each a query of the obstacles' triangles.
  double sweep_work(const SweepRequest& request) const override {
    double facets = 0;
    for (std::size_t s : request.moving)
      facets += static_cast<double>(part_scenes_.first_facet[s + 1] - part_scenes_.first_facet[s]);
    return facets;
  }

  SweepHit sweep(const SweepRequest& request) const override {
    return detail::exact_sweep(assembly_, part_scenes_, request);
  }
  SweepHit sweep_within(const SweepRequest& request, double within) const override {
    return detail::exact_sweep(assembly_, part_scenes_, request, within);
  }
  SweepHit contact_within(const SweepRequest& request, double within) const override {
    SweepHit hit = detail::exact_sweep(assembly_, part_scenes_, request, within, detail::ContactSought::any);
    hit.first = hit.free();
    return hit;
  }
  SweepHit collision_near(const SweepRequest& request, const Eigen::Vector3d& where, double radius) const override {
    return detail::prove_collision(assembly_, scene_.get(), part_scenes_, request, where, radius);
  }
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    return detail::exact_obstacles_met(assembly_, part_scenes_, request);
  }

  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    out.clear();
    detail::trace_mesh_segments(scene_.get(), assembly_, origin, direction, t_max, out);
    detail::sort_segments(out);
  }

 private:
  /// Which scene each part's point queries go to: a moved copy's (detail::same_shape_as) is the
  /// first copy's, its offset and slack found here; the other parts' scenes are numbered in part
  /// order as they are built. Building a scene per part was most of the engine's set-up on
  /// tilings (a hundred pumps: 0.44 s of 1.0, serial: Embree commits one scene at a time here).
  void share_copies_scenes(const Assembly& assembly, const std::vector<std::size_t>& shape) {
    const std::size_t parts = assembly.parts.size();
    part_scenes_.scene_of.assign(parts, 0);
    part_scenes_.offset.assign(parts, Eigen::Vector3d::Zero());
    part_scenes_.slack.assign(parts, 0);
    std::size_t own = 0;
    for (std::size_t p = 0; p < parts; ++p)
      part_scenes_.scene_of[p] = shape[p] == p ? own++ : part_scenes_.scene_of[shape[p]];
#pragma omp parallel for schedule(dynamic, 16)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(parts); ++i) {
      const auto p = static_cast<std::size_t>(i);
      if (shape[p] == p) continue;
      const Vertices& mine = assembly.parts[p].mesh.vertices;
      const Vertices& first = assembly.parts[shape[p]].mesh.vertices;
      const Eigen::RowVector3d offset = mine.row(0) - first.row(0);
      part_scenes_.offset[p] = offset.transpose();
      double slack = 0;
      for (Eigen::Index v = 0; v < mine.rows(); ++v)
        slack = std::max(slack, (mine.row(v) - first.row(v) - offset).norm());
      part_scenes_.slack[p] = slack;
    }
  }

  const Assembly& assembly_;
  detail::EmbreeDevice device_;  // first: the scenes are released before it
  detail::EmbreeScene scene_;
  detail::SweepScenes part_scenes_;  ///< one scene per shape, the same geometry
  double resolution_;
};

}  // namespace

std::unique_ptr<GeometryEngine> make_exact_engine(const Assembly& assembly) {
  return make_exact_engine(assembly, detail::same_shape_as(assembly));
}

std::unique_ptr<GeometryEngine> make_exact_engine(const Assembly& assembly,
                                                  const std::vector<std::size_t>& same_shape) {
  return std::make_unique<ExactEngine>(assembly, same_shape);
}

}  // namespace blockplan
