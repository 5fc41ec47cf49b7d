// The one interface through which the blocking and removal stages ask geometry questions, answered
// either by the voxel engine (the labelled scene as a flat grid) or by the exact engine (the
// triangle meshes through Embree). Both answer the same question the same way, so the two differ
// only by voxelisation.
//
// Two questions: which parts a ray passes through (the blocking stage's shells), and what a part set
// runs into when it translates along a straight line (the removal stage's sweeps).
#pragma once

#include <cstddef>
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

/// A straight-line sweep: the parts `moving` translate by t·direction for 0 ≤ t ≤ distance.
struct SweepRequest {
  std::vector<std::size_t> moving;  ///< part indices
  std::vector<char> obstacle;       ///< one flag per part of the assembly: may this part be hit?
  Eigen::Vector3d direction;        ///< unit
  double distance = 0;              ///< model units
  /// Exact engine: surfaces that overlap by less than this (model units) touch, they do not
  /// collide; 0 picks default_contact_tolerance (contact.hpp), as the contact finder does. The
  /// voxel engine's tolerance is its grid.
  double tolerance = 0;
};

/// The first collision of a sweep, if any.
struct SweepHit {
  int part = -1;        ///< the obstacle met first (the lowest index among equals), or −1: free
  double distance = 0;  ///< how far the moving parts had gone when they met it, model units
  bool free() const { return part < 0; }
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
  /// Sweeps the moving parts and reports the first obstacle they would pass into. Touching at the
  /// start, and sliding along a touching face, is not a collision. Thread-safe.
  virtual SweepHit sweep(const SweepRequest& request) const = 0;
  /// The length scale below which the engine cannot tell things apart (voxel edge; for the exact
  /// engine a small fraction of the model).
  virtual double resolution() const = 0;
};

struct VoxelScene;
struct VoxelOptions;

/// The voxel engine over a voxelised assembly (kept alive by the caller).
std::unique_ptr<GeometryEngine> make_voxel_engine(const VoxelScene& scene, const Assembly& assembly);
/// The exact engine over the assembly's meshes (kept alive by the caller).
std::unique_ptr<GeometryEngine> make_exact_engine(const Assembly& assembly);

/// `fast` (kept alive by the caller) with every free sweep checked again by `exact`: the voxel
/// engine's speed on the many blocked directions, the exact engine's word on the ones taken.
std::unique_ptr<GeometryEngine> make_confirmed_engine(const GeometryEngine& fast, const GeometryEngine& exact);

/// An engine together with what it stands on (the voxel scene, for the voxel engine).
struct EngineSetup {
  EngineSetup();
  EngineSetup(EngineSetup&&) noexcept;
  EngineSetup& operator=(EngineSetup&&) noexcept;
  ~EngineSetup();

  EngineKind kind = EngineKind::voxel;
  std::unique_ptr<VoxelScene> scene;  ///< voxel engine only
  std::unique_ptr<GeometryEngine> engine;
  std::unique_ptr<GeometryEngine> voxel, exact;  ///< what a confirmed engine stands on
};

/// Voxelises the assembly (voxel: at options.resolution, default_resolution when 0) or builds the
/// exact engine's BVH. `confirm` (voxel only): free sweeps are confirmed by the exact engine
/// (make_confirmed_engine) — what planning uses; accuracy studies measure the voxels alone.
EngineSetup make_engine(const Assembly& assembly, EngineKind kind, const VoxelOptions& options, bool confirm = false);

}  // namespace blockplan
