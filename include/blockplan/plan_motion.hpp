// How a plan's disassembly moves when it is played: the plan's tree as nested frames, each step a
// timed rigid motion of the tree nodes it moves. The glTF export (gltf_export.hpp) writes it as an
// animation and the viewer page plays that animation, so both show the same motion.
//
// Frames: every node's local transform maps its children's coordinates, which are the assembly's
// model coordinates at rest, into its parent's. A removed set moves along its step's direction
// within its subassembly; a subassembly turned over before a step (the step's gravity differs from
// where gravity points for it now) turns the parts still in it, about their centre, until the
// step's gravity points down the scene, so that reversing the animation is the assembly sequence.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/report.hpp"

namespace blockplan {

struct MotionOptions {
  double seconds_per_move = 1.0;  ///< one step's removal
  double seconds_per_turn = 1.0;  ///< a turn-over before a step
  /// Keyframes across a turn-over: translation is interpolated linearly between them, so more keep
  /// the pivot stiller (8: the centre drifts by under 2 % of the subassembly's size on a half turn).
  int turn_samples = 8;
};

/// A node's local transform at `time` (seconds), model units, in its parent's frame.
struct MotionKey {
  double time = 0;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d isometry() const;
};

struct MotionNode {
  std::string name;    ///< the part's name; "subassembly N" for tree node N
  int tree_node = -1;  ///< the plan tree's node id; -1 for a part of a set the tree does not split further
  int part = -1;       ///< the assembly's part index for a part (a mesh), -1 for a group
  int parent = -1;     ///< index into PlanMotion::nodes; -1 for the root
  std::vector<int> children;
  /// Strictly increasing times, the first at 0; between keys the transform is interpolated
  /// (translation linearly, rotation by slerp), after the last it stays. Empty: it never moves
  /// (identity).
  std::vector<MotionKey> keys;
};

struct MotionStep {
  int node = -1;         ///< the set that leaves (index into PlanMotion::nodes)
  int subassembly = -1;  ///< the node it leaves
  double start = 0;      ///< the turn-over starts (or the move, when there is none), seconds
  double move = 0;       ///< the move starts
  double end = 0;
  bool turned = false;
  /// Where the set goes, model units, assembly frame: the direction times the distance, and at
  /// least the set's size (removal_shift), so that a set already clear is still seen to leave.
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
};

struct PlanMotion {
  std::vector<MotionNode> nodes;  ///< nodes[0]: the tree's root; a parent comes before its children
  std::vector<MotionStep> steps;  ///< the plan's steps, in order
  double duration = 0;            ///< seconds
};

/// The motion of `steps` over `tree` (both as read from one plan.json) for `assembly`. Throws
/// Error(input) when the plan does not fit the assembly or itself: a part the assembly lacks or
/// the tree repeats or leaves out, a node whose parts are not its leaves', a step whose moving set
/// is no node of the tree, moves twice, or leaves a subassembly that has not left yet. Steps are
/// named by their plan.json index (from 0), as verify names them.
PlanMotion plan_motion(const Assembly& assembly, const std::vector<PlanStep>& steps, const PlanTree& tree,
                       const MotionOptions& options = {});

/// Node `node`'s local transform at `time`, interpolated as a glTF player does.
Eigen::Isometry3d motion_transform(const MotionNode& node, double time);

}  // namespace blockplan
