// Reading and writing triangle meshes (STL ASCII/binary, OBJ, PLY) through PCL/VTK.
// PCL stays inside engine/mesh/mesh_io.cpp; callers see only TriMesh.
#pragma once

#include <filesystem>

#include "blockplan/mesh.hpp"

namespace blockplan {

/// True for the extensions read_mesh accepts (.stl, .obj, .ply, any case).
bool is_mesh_file(const std::filesystem::path& path);

/// Reads a mesh as stored (no welding, no repair). Polygons with more than three corners are split
/// into fans. Coordinates pass through VTK's single-precision points, so they carry float precision.
/// Throws Error(input) naming the file for: a missing or unreadable file, an unsupported extension,
/// a truncated binary STL, or a file PCL cannot parse.
TriMesh read_mesh(const std::filesystem::path& path);

/// Writes `mesh` in the format named by the extension (.stl binary, .obj, .ply binary).
/// Throws Error(input) when the file cannot be written.
void write_mesh(const std::filesystem::path& path, const TriMesh& mesh);

}  // namespace blockplan
