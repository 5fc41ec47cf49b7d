// The mesh writer module (libblockplan-mesh-writer.so, engine/module/module.hpp): STL, PLY and OBJ
// files written by PCL (and through it VTK).
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/obj_io.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/point_types.h>
#include <vtkObject.h>

#include <mutex>

#include "blockplan/error.hpp"
#include "mesh_writer_module.hpp"
#include "module.hpp"

namespace blockplan {
namespace fs = std::filesystem;
namespace {

void quiet_vtk() {
  // VTK reports parse failures on stderr in several lines; we report one line of our own instead.
  static std::once_flag once;
  std::call_once(once, [] { vtkObject::GlobalWarningDisplayOff(); });
}

/// `mesh` into `path` (a mesh file name, write_mesh checked), replaced.
void write(const fs::path& path, const TriMesh& mesh, detail::MeshWriter writer) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.resize(static_cast<std::size_t>(mesh.vertex_count()));
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v)
    cloud[static_cast<std::size_t>(v)] =
        pcl::PointXYZ(static_cast<float>(mesh.vertices(v, 0)), static_cast<float>(mesh.vertices(v, 1)),
                      static_cast<float>(mesh.vertices(v, 2)));
  pcl::PolygonMesh polygon_mesh;
  pcl::toPCLPointCloud2(cloud, polygon_mesh.cloud);
  polygon_mesh.polygons.resize(static_cast<std::size_t>(mesh.triangle_count()));
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k)
      polygon_mesh.polygons[static_cast<std::size_t>(t)].vertices.push_back(
          static_cast<pcl::index_t>(mesh.triangles(t, k)));
  quiet_vtk();
  // savePolygonFile has no OBJ writer; PCL's own does
  const bool ok = writer == detail::MeshWriter::obj ? pcl::io::saveOBJFile(path.string(), polygon_mesh) == 0
                                                    : pcl::io::savePolygonFile(path.string(), polygon_mesh, true);
  BP_CHECK(ok, input, "cannot write mesh file " << path.string());
}

const detail::MeshWriterModule table{[](const fs::path& path, const TriMesh& mesh, detail::MeshWriter writer) {
  return detail::guarded([&] { write(path, mesh, writer); });
}};

}  // namespace
}  // namespace blockplan

BLOCKPLAN_MODULE(mesh_writer, blockplan::table)
