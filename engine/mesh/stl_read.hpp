// Internal: STL files (binary, and ASCII) read by our own parser rather than VTK's. VTK decides
// binary or ASCII by its own heuristic and then trusts the binary header's triangle count: an ASCII
// file with a stray byte made it allocate 16 GB (found by fuzz_mesh). Binary is recognised by its
// exact size (84 + 50 × the header's count), everything else must be ASCII. Vertices are kept as
// stored, three per triangle; repair welds them.
#pragma once

#include <filesystem>

#include "blockplan/mesh.hpp"

namespace blockplan {

/// Throws Error(input) for a truncated binary file or an ASCII file that is not STL.
TriMesh read_stl(const std::filesystem::path& path);

}  // namespace blockplan
