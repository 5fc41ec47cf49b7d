// The assembly model: parts as closed meshes in their assembled poses, loaded from assembly.json or
// a directory of meshes, validated, with closed-form mass properties.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "blockplan/finding.hpp"
#include "blockplan/joint.hpp"
#include "blockplan/mesh.hpp"
#include "blockplan/mesh_repair.hpp"
#include "blockplan/name_table.hpp"
#include "blockplan/progress.hpp"
#include "blockplan/rigid_group.hpp"
#include "blockplan/step_read.hpp"

namespace blockplan {

enum class Units { mm, cm, m };
template <>
struct EnumNames<Units> {
  static constexpr NameTable<Units, 3> table{"units", {{{Units::mm, "mm"}, {Units::cm, "cm"}, {Units::m, "m"}}}};
};
double metres_per_unit(Units units);

struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();         ///< model units
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit quaternion
  Eigen::Isometry3d isometry() const;
};

/// Something repaired or suspicious that does not stop the load.
using Warning = Finding;

struct Part {
  std::string name;
  std::filesystem::path mesh_file;  ///< resolved path; empty for parts built in memory
  Pose pose;
  TriMesh mesh;         ///< world frame (pose applied), repaired: closed and outward oriented
  MassProperties mass;  ///< of `mesh`, world frame
  RepairReport repair;
  /// The parts a rigid group (rigid_group.hpp) joined into this one, by name, in assembly order;
  /// empty for a part of its own. A joined part's mesh is theirs side by side, its `mesh_file`
  /// empty and its pose the identity; its members' repairs were reported under their own names.
  std::vector<std::string> members;
};

struct Assembly {
  std::string name;
  std::filesystem::path source;  ///< the assembly.json, directory or STEP file it was loaded from
  Units units = Units::mm;
  Eigen::Vector3d gravity{0, 0, -1};  ///< unit vector
  std::vector<Part> parts;
  std::vector<Warning> warnings;  ///< repairs made, joints found
  /// What refuses the assembly, every part's: filled only with LoadOptions::keep_going (otherwise
  /// the first fault is thrown). An assembly with faults must not be planned.
  std::vector<Finding> faults;
  /// Pairs that interfere by design (threads, press fits), sorted by (a, b).
  std::vector<Joint> joints;
  /// A STEP file's instance tree (StepNode::part indexes `parts`) and the length unit the file
  /// declares; empty for meshes.
  std::vector<StepNode> step_tree;
  std::string step_file_units;
  /// LoadOptions::gravity_auto: how the chosen gravity rests the assembly ("it stands on 4 parts,
  /// 62% of its footprint"), for the report; empty when gravity was given or assumed.
  std::string gravity_chosen;

  Box3 bounds() const;
  /// Index of the part called `name`, or -1.
  int find_part(const std::string& name) const;
  /// The base part (paper §III-D): the largest volume, the first of equals.
  std::size_t base_part() const;
  /// The base of a subassembly: the largest volume among `parts` (non-empty), the first of equals.
  std::size_t base_part(const std::vector<std::size_t>& parts) const;
  /// The joint between parts i and j (either order), or nullptr.
  const Joint* joint_between(std::size_t i, std::size_t j) const;
  /// The file a finding about `part` names: its mesh file, or the assembly's source if it has none.
  std::string file_of(const Part& part) const;
};

/// The box around the parts' meshes (world frame).
Box3 bounds_of_parts(const Assembly& assembly, const std::vector<std::size_t>& parts);

/// What an overlap that has the shape of a fit (interference.hpp) becomes.
enum class InterferencePolicy {
  fastened,  ///< a fastened joint, with a warning
  error,     ///< refused like any other overlap
};
template <>
struct EnumNames<InterferencePolicy> {
  static constexpr NameTable<InterferencePolicy, 2> table{
      "interference policy", {{{InterferencePolicy::fastened, "fastened"}, {InterferencePolicy::error, "error"}}}};
};

struct LoadOptions {
  RepairOptions repair;
  bool check_overlaps = true;
  /// Largest common volume two parts may share, as a fraction of the smaller part's volume, before
  /// the pair must be a fit (a joint) or is refused.
  double overlap_tolerance = 0.01;
  InterferencePolicy interference = InterferencePolicy::fastened;
  InterferenceOptions fits;
  /// Units and gravity of a directory of meshes (which has no manifest to say them); given for an
  /// assembly.json they override it, with a warning where they differ.
  std::optional<Units> units;
  std::optional<Eigen::Vector3d> gravity;
  /// `--gravity auto`: the axis-aligned gravity under which the whole assembly rests most stably
  /// (most_stable_rest, stability.hpp), chosen by the caller once the assembly is loaded (the CLI
  /// does); load_assembly itself keeps the assembly's own gravity.
  bool gravity_auto = false;
  /// Collect every fault of every part into Assembly::faults instead of throwing at the first.
  bool keep_going = false;
  /// Tessellation of a STEP file's solids.
  StepReadOptions step;
  /// Any vertex farther than this from the origin (metres, after the pose) is an error: such
  /// coordinates come from wrong units or corrupt files, not from a product.
  double max_coordinate_m = 1e4;
  /// Groups of parts to plan as one part each, beside those an assembly.json's "rigid" lists.
  std::vector<RigidGroup> rigid;
};

/// Loads `path`: an assembly.json, or a directory holding one, or a directory whose .stl, .obj
/// and .ply files are the parts (named by file stem, identity poses, units mm with a warning unless
/// options.units says them), or a STEP file (read_step: a part per solid of each leaf instance,
/// named by its instance path, in mm whatever the file's unit, gravity −z unless options.gravity). Every mesh is read,
/// repaired and checked (see validate_assembly), and every fault of every part found: without options.keep_going the
/// first is thrown as Error(input) naming the file and part (its message counts the others); with it they are in
/// `faults`.
Assembly load_assembly(const std::filesystem::path& path, const LoadOptions& options = {});

/// Completes an assembly whose parts hold their world-frame meshes: repairs and checks each mesh,
/// computes mass properties, rejects duplicate names, far-out coordinates and overlapping parts
/// (an overlap shaped like a fit becomes a joint, per options.interference). Repairs and joints
/// become warnings in `assembly.warnings`; faults are thrown or collected as load_assembly says.
/// Used by load_assembly and by code that builds assemblies in memory.
void validate_assembly(Assembly& assembly, const LoadOptions& options = {});

/// `assembly` with each of `units` (disjoint sets of two or more part indices) joined into one part
/// called `names[k]`, as a rigid group's parts are joined on loading (rigid_group.hpp): at its first
/// part's place, its meshes side by side; a part that is itself joined brings its members.
Assembly join_parts(const Assembly& assembly, const std::vector<std::vector<std::size_t>>& units,
                    const std::vector<std::string>& names);

/// Throws the first of `assembly.faults` as Error(input), its message counting the others; nothing
/// when there are none.
void throw_first_fault(const Assembly& assembly);

/// Writes the assembly.json that a directory of meshes implies (its parts, named by file stem, with
/// identity poses, `units` and `gravity`) into the directory, with `rigid` as its "rigid" list
/// (patterns resolved to the names they match; refused as loading refuses them). Refuses when one
/// exists, unless `overwrite`. Returns its path.
std::filesystem::path write_manifest_for_directory(const std::filesystem::path& dir, Units units,
                                                   const Eigen::Vector3d& gravity, bool overwrite,
                                                   const std::vector<RigidGroup>& rigid = {});

/// Writes DIR/assembly.json and DIR/meshes/<product>.stl for a STEP file: one mesh per product
/// (and solid) in its own frame, shared by its instances, each part with its instance path as name
/// and its composed placement as pose (a scaled or mirrored instance gets a mesh of its own, placed).
/// Units mm, `gravity`. Refuses an existing assembly.json unless `overwrite`. Returns its path.
/// `progress` hears of the reading ("reading STEP") and of each part written ("meshes"). `rigid`:
/// as write_manifest_for_directory, resolved before anything is written.
std::filesystem::path write_assembly_from_step(const std::filesystem::path& step, const std::filesystem::path& dir,
                                               const StepReadOptions& options, const Eigen::Vector3d& gravity,
                                               bool overwrite, const ProgressSink& progress = {},
                                               const std::vector<RigidGroup>& rigid = {});

}  // namespace blockplan

namespace blockplan {

/// A part as a mesh already in its assembled (world) pose, for building assemblies in code.
struct PartMesh {
  std::string name;
  TriMesh mesh;
};

/// Writes DIR/assembly.json and DIR/meshes/<name>.stl (binary, identity poses). Names must be unique
/// and file-safe ([A-Za-z0-9_.-]). Returns the assembly.json path. `progress` hears of each mesh
/// written ("meshes", k of the parts).
std::filesystem::path write_assembly(const std::filesystem::path& dir, const std::string& name, Units units,
                                     const std::vector<PartMesh>& parts, const ProgressSink& progress = {});

/// An in-memory, validated assembly of `parts` (source is `name`).
Assembly make_assembly(const std::string& name, Units units, const std::vector<PartMesh>& parts,
                       const LoadOptions& options = {});

}  // namespace blockplan
