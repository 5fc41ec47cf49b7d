// Accuracy against resolution: one run voxelises the assembly at a resolution and measures the
// voxel engine against the exact engine on the same directions and radii (DIG entries, the removal
// decisions the planner makes, the plan itself). A study is a list of such runs, independent of
// each other, so it can be split across processes and machines (--shard i/n) and merged.
#pragma once

#include <string>
#include <vector>

#include "blockplan/decompose.hpp"

namespace blockplan {

struct StudyRow {
  int run = 0;  ///< index in the study's list of runs
  std::string assembly;
  double resolution = 0;  ///< model units
  /// What the run came to: "ok"; "vanished: PART" (a part got no voxel: nothing measured);
  /// "over budget: 12.1 GiB" or "limit: …" (voxelising refused: nothing measured); "infeasible:
  /// {parts}" (the voxel-only plan met parts it could not separate: the DIG error and the sweep
  /// agreement up to there are measured, the plan columns false). A study goes on past each.
  std::string outcome = "ok";
  std::size_t voxels = 0, memory_bytes = 0;
  double voxelize_s = 0, dig_s = 0, plan_s = 0;
  double mean_abs_dw = 0, max_abs_dw = 0;  ///< voxel DIG against the exact DIG at the same shells
  /// The fraction of the voxel planner's sweeps (part set × direction) the exact engine decides
  /// the same way (free or blocked).
  double removal_agreement = 0;
  std::size_t sweeps = 0;
  /// Parts slender at this edge (slender_parts), whose rays the voxel engine crossed on their meshes.
  std::size_t slender = 0;
  bool plan_equal = false;  ///< the voxel plan's steps are the exact-engine plan's steps
  /// The voxel plan's tree is the exact plan's with each node's children taken as a set: the same
  /// subassemblies split into the same layers, whatever the order of removals within a layer (which
  /// the voxel τ decides where parts tie exactly, translated copies).
  bool tree_equal = false;
  bool plan_valid = false;  ///< verify (exact replay) accepts the voxel plan
  /// Every sweep the exact engine's plan makes, answered by the voxel engine alone: how many, how
  /// many the voxels call blocked where the exact engine finds the way free (a fit tighter than a
  /// voxel) and free where it is blocked (a graze shallower than a voxel), and of each kind the one
  /// nearest the start, named ("{part} along (x, y, z): …"; empty: none).
  std::size_t exact_sweeps = 0, false_blocked = 0, false_free = 0;
  std::string worst_false_blocked, worst_false_free;
  /// The confirmed engine's plan (what `plan` runs at this edge): how many of its sweeps it settled
  /// exactly, and how many of those the exact engine decided the other way.
  std::size_t settled_exactly = 0, overturned = 0;
};

/// The CSV header, and one row (the column order of the header).
std::string study_csv_header();
std::string study_csv_line(const StudyRow& row);

/// One JSON object per line, for sharded runs; and back.
std::string study_json_line(const StudyRow& row);
StudyRow study_row_from_json(const std::string& line);

/// Runs one resolution. `options` are the planner's (engine is set per plan); the voxel DIG and
/// the exact DIG use base-only cones and `options.directions` samples, shells every `resolution`.
StudyRow run_study(const Assembly& assembly, const LiaisonGraph& graph, double resolution, const PlanOptions& options,
                   int run_index = 0);

}  // namespace blockplan
