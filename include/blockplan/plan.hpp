// A plan as the planner leaves it: the disassembly tree (nodes, each split into its precedence
// layer and remainder), the removal steps in the order they are carried out, the DIGs kept, the
// timings and counts. Written out by report.hpp, replayed by verify.hpp, scheduled by schedule.hpp.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "blockplan/finding.hpp"
#include "blockplan/geometry_engine.hpp"

namespace blockplan {

/// One straight-line removal: `moving` leaves the rest of the subassembly `parent` (its parts less
/// the sets its earlier steps took out: step_reference()). The reference is not stored: over a
/// deep tree the references add up to n² part indices.
struct RemovalStep {
  std::vector<std::size_t> moving;
  std::size_t reference_size = 0;                       ///< parts the moving set leaves behind
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< unit
  double distance = 0;                                  ///< model units, to clear the reference's bounds
  bool reoriented = false;                              ///< the subassembly was turned over first
  bool held = false;                                    ///< the one part left behind is held meanwhile (Removal::held)
  Eigen::Vector3d gravity_before = Eigen::Vector3d::Zero();  ///< its pose before the step
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();         ///< the pose the removal happens in
  int node = -1;                                             ///< the tree node of the moving set
  int parent = -1;                                           ///< the tree node it leaves
};

struct TreeNode {
  std::vector<std::size_t> parts;  ///< sorted
  int parent = -1;
  /// The precedence layer (removed sets, in the order of their steps), then the remainder.
  std::vector<int> children;
  int step = -1;           ///< the step that removed this set; −1 for the root and remainders
  bool remainder = false;  ///< what stayed with the base at its parent
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< the pose it is taken apart in
  double tau = 0;                                     ///< τ_S within its parent when accepted (removed sets)
  /// A leaf: one part.
  bool leaf() const { return parts.size() == 1; }
};

/// A DIG the plan computed: at `node`, with freedom from contacts with `base`; its non-zero
/// entries (blocked part, blocking part, w). Nodes that kept their parent's base reuse its DIG.
struct LevelDigRecord {
  int node = -1;
  std::size_t base = 0;
  std::vector<std::tuple<std::size_t, std::size_t, double>> entries;
};

/// Parts the planner joined into one because nothing it tries separates them (PlanOptions::stuck):
/// planned, swept and drawn as one part, exactly as `--rigid` joins a group.
struct JoinedUnit {
  std::string name;                ///< the joined part's name in the plan
  std::vector<std::string> parts;  ///< its parts as loaded (a rigid group's members in its place)
  /// "interlocked": every part of it runs into the rest of it along every tried direction, or has
  /// none; "unsupported": what would leave it makes the rest fall; "floor": free only into the floor
  std::string why;
  std::string evidence;  ///< a few words: which part meets which, how soon
};

struct PlanTimings {
  double contacts = 0, engine = 0, dig = 0, identify = 0, validate = 0, total = 0;  ///< seconds
};

struct Plan {
  std::string method = "blocking-reduction";
  EngineKind engine = EngineKind::voxel;
  double resolution = 0;           ///< voxel edge (voxel engine) or shell spacing (exact), model units
  std::vector<TreeNode> nodes;     ///< nodes[0] is the whole assembly
  std::vector<RemovalStep> steps;  ///< in the order they are carried out
  std::vector<LevelDigRecord> digs_per_level;
  PlanTimings timings;
  /// Parts whose rays the voxel engine traced on their meshes (VoxelScene::slender), by index.
  std::vector<std::size_t> slender;
  /// Parts the voxel engine does not see (specks, voxel.hpp), for the user to hear of.
  std::vector<Finding> warnings;
  std::size_t digs = 0, validations = 0;  ///< how many DIGs and removal checks the plan took
  /// removal checks answered by an earlier one: the same set, pose and everything it was stuck on
  std::size_t validations_reused = 0;
  /// plan_assembly with a confirmed voxel engine: how its sweeps were settled (voxels or exact).
  SweepCounts sweeps;
  /// sweeps of the removal checks answered as the same sweep was before (make_remembering_engine);
  /// like `sweeps`, it depends on the thread count (a batch of directions may sweep past the first
  /// free one)
  std::size_t sweeps_remembered = 0;
  /// exact sweeps answered by the same sweep of an earlier copy of the set (make_copies_engine)
  std::size_t sweeps_of_copies = 0;
  /// The units joined because nothing separates them (PlanOptions::stuck), and the assembly with
  /// them joined, which the plan's part indices refer to; empty and null when none was.
  std::vector<JoinedUnit> joined;
  std::shared_ptr<const Assembly> assembly;
};

/// The assembly `plan` is a plan of: Plan::assembly when it joined units, else `given`.
inline const Assembly& planned_assembly(const Plan& plan, const Assembly& given) {
  return plan.assembly ? *plan.assembly : given;
}

/// What step `k` of the plan leaves behind: its parent's parts less the sets of the parent's
/// earlier steps and its own, sorted.
std::vector<std::size_t> step_reference(const Plan& plan, std::size_t k);

/// Where a step's set joins in the assembly sequence: what step_reference() leaves, named by its
/// base (the end of its chain of remainders: the parts it is built on) and counted.
struct JoinTarget {
  int base_node = -1;     ///< the node whose parts are the base
  std::size_t parts = 0;  ///< parts the set joins (step_reference's size)
};
/// Every step's join target, in step order; linear in the tree (step_reference for every step
/// would be quadratic).
std::vector<JoinTarget> join_targets(const Plan& plan);

/// The assembly sequence: the steps reversed, each a join of its moving set onto its reference
/// (leaf-first: a subassembly is complete before it is joined).
std::vector<const RemovalStep*> assembly_sequence(const Plan& plan);

}  // namespace blockplan
