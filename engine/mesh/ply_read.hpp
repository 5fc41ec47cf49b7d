// Internal: PLY files (ASCII and binary, either byte order) read by our own parser rather than
// VTK's. VTK's PLY reader trusts its input: a face line with fewer numbers than announced, or a
// face list under another name, makes it dereference null (both found by fuzz_mesh). Every element
// instance is walked and checked; the vertex element's x, y, z and the face element's
// vertex_indices (or vertex_index) list are kept, polygons fanned into triangles.
#pragma once

#include <filesystem>

#include "blockplan/mesh.hpp"

namespace blockplan {

/// Throws Error(input) naming the line (ASCII) or element (binary) of the first thing out of place.
TriMesh read_ply(const std::filesystem::path& path);

}  // namespace blockplan
