// Reading a STEP assembly (AP203, AP214, AP242) into parts: each solid of each leaf instance of the
// instance tree, tessellated once per product and placed by the composed instance locations.
// OpenCASCADE stays inside engine/assembly/step_read.cpp; callers see only TriMesh and poses.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan {

struct StepReadOptions {
  /// Linear deflection of the tessellation (largest distance from a triangle to the true surface),
  /// millimetres; 0: relative_deflection × the product's bounding-box diagonal.
  double deflection = 0;
  double relative_deflection = 1e-3;
  /// Largest angle between the normals of neighbouring triangles on a curved face, radians
  /// (OpenCASCADE's default, 0.5: a full circle in at least 13 segments, finer where the linear
  /// deflection asks for more).
  double angular_deflection = 0.5;
  /// Read in a child process, so that OpenCASCADE failing on a damaged file (it dereferences what a
  /// corrupt entity left null) ends in Error(input), never in a crash of blockplan; the child gets
  /// `time_limit_s` seconds and `memory_limit` bytes of address space (0: half the RAM; none in
  /// sanitizer builds, whose shadow memory needs the whole space). Off: read in this process.
  bool isolate = true;
  double time_limit_s = 900;
  std::size_t memory_limit = 0;
};

/// One node of the STEP instance tree as read: an instance of a sub-assembly, of a part, or a solid
/// of a multi-solid part. Nodes are listed parents first (a depth-first walk in file order).
struct StepNode {
  std::string name;     ///< this node's component of the part names ("BOLT_2")
  std::string product;  ///< the product it instantiates
  int parent = -1;      ///< index in the tree, -1 for a root
  int part = -1;        ///< index in StepModel::parts when this node is a solid that became a part
  std::string skipped;  ///< why a leaf gave no part ("a COMPOUND with no solid"); empty otherwise
  /// A shape inside a part rather than an instance of a product (a solid beside construction
  /// geometry, one solid of several): named by its type ("solid_2"), and left out of the part's
  /// name when it is its part's only solid.
  bool representation_item = false;
};

/// A solid placed in the assembly.
struct StepPart {
  /// The instance path below the root, '/'-separated ("L_BRACKET_ASSEMBLY_ASM_1/BOLT_2"): each
  /// instance named by its product and its ordinal among its parent's instances of that product.
  std::string name;
  std::size_t shape = 0;  ///< index in StepModel::shapes: instances of one product share it
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  ///< shape frame → assembly frame, mm
  /// False when the composed location scales or mirrors: `placement` is then identity and `mesh`
  /// holds the transformed shape (a pose, being rigid, cannot say it).
  bool rigid = true;
  TriMesh mesh;  ///< assembly frame, mm, as tessellated (not yet welded or repaired)
};

struct StepModel {
  std::string name;        ///< the root product's name (the file stem when it has none)
  std::string file_units;  ///< the length unit the file declares ("MM", "INCH"); lengths here are mm
  std::vector<StepNode> tree;
  std::vector<StepPart> parts;
  std::vector<TriMesh> shapes;           ///< one tessellation per (product, solid), in its own frame, mm
  std::vector<std::string> shape_names;  ///< the product (and solid) each shape is, for file names
  /// Entities OpenCASCADE could not read (an unknown type, or a reference to one), left out of the
  /// transfer, and the first few with its complaint ("#18: Entity has illegal type; …").
  std::size_t unreadable_entities = 0;
  std::string unreadable;
};

/// True for a .step or .stp file (any case).
bool is_step_file(const std::filesystem::path& path);

/// True when the file's first bytes are a STEP Part 21 header ("ISO-10303-21;").
bool looks_like_step(const std::filesystem::path& path);

/// Reads and tessellates `path`. Throws Error(input) naming the file for: a file that cannot be
/// read or is not STEP, a file whose instance tree cannot be transferred or has a cycle, a file
/// with no solid (naming the unsupported entity types when there are any), and a file on which
/// OpenCASCADE crashed, ran out of time or of memory (StepReadOptions::isolate). Leaves without a
/// solid are kept in `tree` with the reason they were skipped.
StepModel read_step(const std::filesystem::path& path, const StepReadOptions& options = {});

}  // namespace blockplan
