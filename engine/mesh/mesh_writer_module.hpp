// Internal: what the mesh writer module (libblockplan-mesh-writer.so, mesh_write_pcl.cpp) offers;
// loaded by write_mesh on first use (engine/module/module.hpp), so that PCL's and VTK's input and
// output libraries are mapped only by a process that writes meshes.
#pragma once

#include <filesystem>

#include "blockplan/mesh.hpp"
#include "module.hpp"

namespace blockplan::detail {

/// How PCL writes a mesh file: OBJ by its own writer, STL and PLY through VTK's (by the extension).
enum class MeshWriter { obj, vtk };

struct MeshWriterModule {
  /// `mesh` written into `path`, whose extension write_mesh checked names a mesh format.
  ModuleFault (*write)(const std::filesystem::path& path, const TriMesh& mesh, MeshWriter writer);
};

}  // namespace blockplan::detail
