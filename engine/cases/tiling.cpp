#include "blockplan/tiling.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/mesh_io.hpp"

namespace blockplan {
namespace fs = std::filesystem;

namespace {

/// Two unit axes across `gravity`: the world axes when it lies along one, else a basis of its plane.
std::pair<Eigen::Vector3d, Eigen::Vector3d> floor_axes(const Eigen::Vector3d& gravity) {
  const Eigen::Vector3d g = gravity.normalized();
  Eigen::Index down = 0;
  g.cwiseAbs().maxCoeff(&down);
  if (std::abs(std::abs(g[down]) - 1) < 1e-12)
    return {Eigen::Vector3d::Unit((down + 1) % 3), Eigen::Vector3d::Unit((down + 2) % 3)};
  const Eigen::Vector3d u = g.unitOrthogonal();
  return {u, g.cross(u).normalized()};
}

/// The unit's extent along `axis`.
double extent_along(const Assembly& unit, const Eigen::Vector3d& axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Part& p : unit.parts)
    for (Eigen::Index v = 0; v < p.mesh.vertex_count(); ++v) {
      const double x = p.mesh.vertices.row(v).dot(axis);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
  return hi > lo ? hi - lo : 0;
}

/// Each part's mesh written once, under a file-safe name: the paths relative to `dir`.
std::vector<fs::path> write_unit_meshes(const fs::path& dir, const Assembly& unit) {
  std::error_code ec;
  fs::create_directories(dir / "meshes", ec);
  BP_CHECK(!ec, input, "cannot create " << (dir / "meshes").string() << ": " << ec.message());
  std::vector<fs::path> files;
  for (std::size_t k = 0; k < unit.parts.size(); ++k) {
    // the index first: distinct, and never a leading dot
    files.push_back(fs::path("meshes") / (std::to_string(k) + "_" + file_safe_name(unit.parts[k].name) + ".stl"));
    write_mesh(dir / files.back(), unit.parts[k].mesh);
  }
  return files;
}

}  // namespace

fs::path write_tiling(const fs::path& dir, const TilingRequest& request, const ProgressSink& progress) {
  BP_CHECK(request.rows >= 1 && request.columns >= 1 && request.rows <= 1000 && request.columns <= 1000, usage,
           "a tiling needs 1..1000 rows and columns (got " << request.rows << "x" << request.columns << ")");
  if (progress) progress({"loading the unit"});
  const Assembly unit = load_assembly(request.unit, request.load);
  BP_CHECK(!unit.parts.empty(), input, request.unit.string() << ": the unit has no parts");
  const auto [u, v] = floor_axes(unit.gravity);
  const double along_u = extent_along(unit, u), along_v = extent_along(unit, v);
  BP_CHECK(request.gap < 0 || std::isfinite(request.gap), usage, "--gap must be a length, got " << request.gap);
  const double gap = request.gap >= 0 ? request.gap : 0.1 * std::max(along_u, along_v);
  const std::vector<fs::path> meshes = write_unit_meshes(dir, unit);
  nlohmann::ordered_json doc;
  doc["name"] = unit.name + "-" + std::to_string(request.rows) + "x" + std::to_string(request.columns);
  doc["units"] = enum_name(unit.units);
  doc["gravity"] = {unit.gravity.x(), unit.gravity.y(), unit.gravity.z()};
  doc["parts"] = nlohmann::ordered_json::array();
  for (int i = 0; i < request.rows; ++i)
    for (int j = 0; j < request.columns; ++j) {
      const Eigen::Vector3d offset = i * (along_u + gap) * u + j * (along_v + gap) * v;
      const std::string copy = "r" + std::to_string(i) + "c" + std::to_string(j) + " ";
      for (std::size_t k = 0; k < unit.parts.size(); ++k)
        doc["parts"].push_back(
            {{"name", copy + unit.parts[k].name},
             {"mesh", meshes[k].string()},
             {"pose", {{"translation", {offset.x(), offset.y(), offset.z()}}, {"rotation_xyzw", {0, 0, 0, 1}}}}});
      if (progress)
        progress({"copies", static_cast<std::size_t>(i * request.columns + j + 1),
                  static_cast<std::size_t>(request.rows * request.columns), "placed"});
    }
  const fs::path file = dir / "assembly.json";
  write_file_atomically(file, doc.dump(2) + "\n");
  return file;
}

}  // namespace blockplan
