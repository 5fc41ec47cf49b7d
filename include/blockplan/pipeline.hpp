// The pipeline as `blockplan plan` runs it: contacts, the engine (voxels, or the exact BVH), the
// planner. Its parts are the stages' own headers; this one only puts them together.
#pragma once

#include <memory>

#include "blockplan/decompose.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/voxel_options.hpp"

namespace blockplan {

class VoxelScene;

/// An engine together with what it stands on (the voxel scene, for the voxel engine).
struct EngineSetup {
  EngineSetup();
  EngineSetup(EngineSetup&&) noexcept;
  EngineSetup& operator=(EngineSetup&&) noexcept;
  ~EngineSetup();

  EngineKind kind = EngineKind::voxel;
  std::unique_ptr<VoxelScene> scene;  ///< voxel engine only
  std::unique_ptr<GeometryEngine> engine;
  std::unique_ptr<GeometryEngine> exact, voxel;  ///< what a confirmed engine stands on (the voxels on exact)
  std::unique_ptr<SweepTally> tally;             ///< a confirmed engine's counts
  /// the exact engine answering copies by their first (make_copies_engine), and its count
  std::unique_ptr<GeometryEngine> copies;
  std::unique_ptr<std::atomic<std::size_t>> copied;
  // what building it found (voxel engine only; empty for the exact one)
  std::vector<std::size_t> slender;  ///< parts the voxel engine traces rays through on their meshes
  std::vector<Warning> unseen;       ///< parts the voxels do not see (VoxelScene::unseen)
  std::vector<Warning> warnings;     ///< everything voxelising found, to show the user
};

/// Voxelises the assembly (voxel: at options.resolution, default_resolution when 0) or builds the
/// exact engine's BVH. `confirm` (voxel only): free sweeps are confirmed by the exact engine
/// (make_confirmed_engine) — what planning uses; accuracy studies measure the voxels alone.
EngineSetup make_engine(const Assembly& assembly, EngineKind kind, const VoxelOptions& options, bool confirm = false,
                        ConfirmOptions confirm_options = {});

/// How plan_assembly builds the engine it plans on (plan_blocking_reduction is handed one).
struct EngineOptions {
  EngineKind kind = EngineKind::voxel;
  VoxelOptions voxel;  ///< resolution (0: default_resolution) and memory budget, voxel engine
  /// Voxel engine: a removal direction the voxels find free is swept again exactly before it is
  /// taken, so that a graze finer than the voxels cannot make a step verify rejects
  /// (make_confirmed_engine). Off: the voxels alone decide (what accuracy studies measure).
  bool confirm_exact = true;
  ConfirmOptions confirm;  ///< with confirm_exact: how the confirmed engine shares its sweeps
};

/// Finds the contacts, builds the engine and plans; the timings include both. Where a subassembly
/// does not come apart (StuckError), PlanOptions::stuck says what follows: StuckRule::join joins
/// its stuck cores into one part each and plans the assembly so joined again, from its contacts
/// on, so that the plan is the one `--rigid` would give (Plan::joined, Plan::assembly); up to
/// kJoinRoundsUpTo rounds, each joining at least two parts. StuckRule::fail throws the StuckError.
Plan plan_assembly(const Assembly& assembly, const PlanOptions& options = {}, const EngineOptions& engine = {});
constexpr std::size_t kJoinRoundsUpTo = 16;

/// `assembly` with `cores` (a StuckError's, from planning `assembly`) joined into one part each,
/// named as plan_assembly names them: for callers that plan one assembly several ways (`compare`).
Assembly join_stuck_cores(const Assembly& assembly, const std::vector<StuckCore>& cores);

}  // namespace blockplan
