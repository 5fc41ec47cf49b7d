// The one interface through which the blocking and removal stages ask geometry questions, answered
// either by the voxel engine (the labelled scene as a flat grid) or by the exact engine (the
// triangle meshes through Embree). Both answer the same question the same way, so the two differ
// only by voxelisation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

/// A stretch of a ray inside one part: [enter, exit) in distance along the (unit) direction.
struct RaySegment {
  int part;
  double enter, exit;
};

enum class EngineKind { voxel, exact };
EngineKind parse_engine(const std::string& name);  ///< "voxel" | "exact"
const char* engine_name(EngineKind kind);

class GeometryEngine {
 public:
  virtual ~GeometryEngine() = default;
  virtual EngineKind kind() const = 0;
  /// The parts met by the ray origin + t·direction for 0 ≤ t < t_max (direction unit), as segments
  /// sorted by `enter`. Thread-safe; `out` is cleared first.
  virtual void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                     std::vector<RaySegment>& out) const = 0;
  /// The length scale below which the engine cannot tell things apart (voxel edge; for the exact
  /// engine a small fraction of the model).
  virtual double resolution() const = 0;
};

struct VoxelScene;

/// The voxel engine over a voxelised assembly (kept alive by the caller).
std::unique_ptr<GeometryEngine> make_voxel_engine(const VoxelScene& scene, const Assembly& assembly);
/// The exact engine over the assembly's meshes (kept alive by the caller).
std::unique_ptr<GeometryEngine> make_exact_engine(const Assembly& assembly);

}  // namespace blockplan
