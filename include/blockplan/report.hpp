// What a plan looks like outside the program: plan.json (versioned, "format": "blockplan-plan/2"),
// tree.dot for Graphviz, a text summary; and reading the steps back for `verify`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "blockplan/name_table.hpp"
#include "blockplan/plan.hpp"
#include "blockplan/rigid_group.hpp"
#include "blockplan/schedule.hpp"
#include "blockplan/text.hpp"

namespace blockplan {

/// The plan as JSON text (format: docs/plan.schema.json, docs/guide.md "plan.json"). Timings are the only part that
/// differs between runs.
std::string plan_json(const Assembly& assembly, const Plan& plan);
void write_plan_json(const std::filesystem::path& file, const Assembly& assembly, const Plan& plan);

/// The disassembly tree for Graphviz, drawn like the paper's figures: each subassembly a box listing
/// its parts, an arrow from each removed set to the remainder it leaves (labelled with the
/// direction), the remainder beneath its parent.
void write_tree_dot(const std::filesystem::path& file, const Assembly& assembly, const Plan& plan);

/// How much of the tree a plan's text shows.
enum class TreeText {
  automatic,  ///< the whole tree and sequence when they fit in `screen_lines`, else the summary
  full,       ///< the whole tree and sequence, however long
  summary,    ///< depth, widest layer, the largest subassemblies, no sequence
};
template <>
struct EnumNames<TreeText> {
  static constexpr NameTable<TreeText, 3> table{
      "tree text", {{{TreeText::automatic, "auto"}, {TreeText::full, "full"}, {TreeText::summary, "summary"}}}};
};

struct PlanTextOptions {
  TreeText tree = TreeText::automatic;
  std::size_t screen_lines = 50;  ///< lines of tree and sequence that still count as a screenful
  bool verbose = false;           ///< the timings and how the sweeps were settled, at the end
};

/// The units the plan joined (Plan::joined), as the report's first lines: how many, then for each
/// its parts and why, and the `--rigid` option that joins it on loading. Empty when none.
std::string joined_text(const Assembly& assembly, const Plan& plan);

/// A readable account: one summary line (parts, removals, the assembly line's makespans on 1–3
/// robots), the joined units (joined_text), the engine, then the tree with each removal and the
/// assembly sequence (or, beyond a screenful, a summary of the tree), part names without the prefix
/// they all share; the timings when `verbose`.
std::string plan_text(const Assembly& assembly, const Plan& plan, const PlanTextOptions& options = {});

/// One step as read from a plan.json: part names and the motion, nothing else.
struct PlanStep {
  std::vector<std::string> moving;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< the pose the removal happens in
  bool reoriented = false;
  bool held = false;    ///< the one part left behind is held meanwhile (absent: false)
  double distance = 0;  ///< how far it went (model units; pictures only, verify finds its own)
};

/// The plan's tree as jobs for the assembly line.
JobTree job_tree(const Plan& plan);

/// A plan.json's tree as the simulator needs it, with each node's part names (for the Gantt chart).
struct PlanTree {
  std::string assembly, method;
  JobTree jobs;
  std::vector<std::vector<std::string>> parts;
};
/// Reads the tree of `file`; Error(input) naming the file when it is malformed.
PlanTree read_plan_tree(const std::filesystem::path& file);

/// The plan's steps as verify reads them (what read_plan_steps gives back from plan.json).
std::vector<PlanStep> plan_steps(const Assembly& assembly, const Plan& plan);

/// The rigid groups the plan in `file` was made with (plan.json "rigid"; none in plans without it),
/// to load its assembly as the planner did. Error(input) naming the file when malformed.
std::vector<RigidGroup> read_plan_rigid_groups(const std::filesystem::path& file);
/// The units the plan in `file` joined because nothing separated them (plan.json "joined"; none in
/// plans without it). Error(input) naming the file when malformed.
std::vector<JoinedUnit> read_plan_joined(const std::filesystem::path& file);

/// Reads the steps of `file`. Throws Error(input) naming the file for malformed JSON, a wrong
/// format version or missing fields.
std::vector<PlanStep> read_plan_steps(const std::filesystem::path& file);

}  // namespace blockplan
