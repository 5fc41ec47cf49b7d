// The assembly model: parts as closed meshes in their assembled poses, loaded from assembly.json or
// a directory of meshes, validated, with closed-form mass properties.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "blockplan/mesh.hpp"
#include "blockplan/mesh_repair.hpp"

namespace blockplan {

enum class Units { mm, cm, m };
double metres_per_unit(Units units);
const char* units_name(Units units);

struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();          ///< model units
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();   ///< unit quaternion
  Eigen::Isometry3d isometry() const;
};

/// Something repaired or suspicious that does not stop the load.
struct Warning {
  std::string file, part, message;
};

struct Part {
  std::string name;
  std::filesystem::path mesh_file;  ///< resolved path; empty for parts built in memory
  Pose pose;
  TriMesh mesh;         ///< world frame (pose applied), repaired: closed and outward oriented
  MassProperties mass;  ///< of `mesh`, world frame
  RepairReport repair;
};

struct Assembly {
  std::string name;
  std::filesystem::path source;  ///< the assembly.json or directory it was loaded from
  Units units = Units::mm;
  Eigen::Vector3d gravity{0, 0, -1};  ///< unit vector
  std::vector<Part> parts;
  std::vector<Warning> warnings;

  Box3 bounds() const;
  /// Index of the part called `name`, or -1.
  int find_part(const std::string& name) const;
  /// The base part (paper §III-D): the largest volume, the first of equals.
  std::size_t base_part() const;
  /// The base of a subassembly: the largest volume among `parts` (non-empty), the first of equals.
  std::size_t base_part(const std::vector<std::size_t>& parts) const;
};

struct LoadOptions {
  RepairOptions repair;
  bool check_overlaps = true;
  /// Largest common volume two parts may share, as a fraction of the smaller part's volume.
  double overlap_tolerance = 0.01;
  /// Any vertex farther than this from the origin (metres, after the pose) is an error: such
  /// coordinates come from wrong units or corrupt files, not from a product.
  double max_coordinate_m = 1e4;
};

/// Loads `path`: an assembly.json, or a directory holding one, or else a directory whose .stl, .obj
/// and .ply files are the parts (named by file stem, identity poses, units mm with a warning).
/// Every mesh is read, repaired and checked (see validate_assembly). Throws Error(input) naming the
/// file and part for anything that cannot be loaded or fails validation.
Assembly load_assembly(const std::filesystem::path& path, const LoadOptions& options = {});

/// Completes an assembly whose parts hold their world-frame meshes: repairs and checks each mesh,
/// computes mass properties, rejects duplicate names, far-out coordinates and overlapping parts.
/// Repairs become warnings in `assembly.warnings`. Used by load_assembly and by code that builds
/// assemblies in memory.
void validate_assembly(Assembly& assembly, const LoadOptions& options = {});

/// The names of `parts` for messages: the first `shown`, then "… N more".
std::string part_names(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown = 6,
                       const char* separator = ", ");

}  // namespace blockplan

namespace blockplan {

/// A part as a mesh already in its assembled (world) pose, for building assemblies in code.
struct PartMesh {
  std::string name;
  TriMesh mesh;
};

/// Writes DIR/assembly.json and DIR/meshes/<name>.stl (binary, identity poses). Names must be unique
/// and file-safe ([A-Za-z0-9_.-]). Returns the assembly.json path.
std::filesystem::path write_assembly(const std::filesystem::path& dir, const std::string& name, Units units,
                                     const std::vector<PartMesh>& parts);

/// An in-memory, validated assembly of `parts` (source is `name`).
Assembly make_assembly(const std::string& name, Units units, const std::vector<PartMesh>& parts,
                       const LoadOptions& options = {});

}  // namespace blockplan
