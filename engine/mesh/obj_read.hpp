// Internal: Wavefront OBJ files read by our own parser rather than VTK's, whose reader dereferences
// null on malformed face lines (found by fuzz_mesh). Only geometry is read: `v x y z` and `f` lines
// (corners `i`, `i/t`, `i//n`, `i/t/n`, negative indices counting back), polygons fanned into
// triangles; other lines (normals, texture coordinates, groups, materials) are skipped.
#pragma once

#include <filesystem>

#include "blockplan/mesh.hpp"

namespace blockplan {

/// Throws Error(input) naming the line of the first malformed vertex or face.
TriMesh read_obj(const std::filesystem::path& path);

}  // namespace blockplan
