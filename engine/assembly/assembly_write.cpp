#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "blockplan/assembly.hpp"
#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/mesh_io.hpp"
#include "gravity_option.hpp"
#include "rigid_join.hpp"

namespace blockplan {
namespace fs = std::filesystem;

namespace {

/// A file name from a product name: characters outside [A-Za-z0-9_.-] become '_', and a name
/// already taken gets a number.
std::string file_safe(const std::string& name, std::map<std::string, int>& taken) {
  std::string out = file_safe_name(name);
  if (out.empty()) out = "part";
  const int uses = ++taken[out];
  return uses == 1 ? out : out + "_" + std::to_string(uses);
}

void report(const ProgressSink& progress, std::size_t done, std::size_t total) {
  if (progress) progress({"meshes", done, total, "parts"});
}

}  // namespace

fs::path write_assembly(const fs::path& dir, const std::string& name, Units units, const std::vector<PartMesh>& parts,
                        const ProgressSink& progress) {
  std::error_code ec;
  fs::create_directories(dir / "meshes", ec);
  BP_CHECK(!ec, input, "cannot create " << (dir / "meshes").string() << ": " << ec.message());
  nlohmann::ordered_json doc;
  doc["name"] = name;
  doc["units"] = enum_name(units);
  doc["gravity"] = {0, 0, -1};
  doc["parts"] = nlohmann::ordered_json::array();
  for (const PartMesh& p : parts) {
    BP_CHECK(file_safe_name(p.name) == p.name, usage, "part name '" << p.name << "' is not file-safe");
    const fs::path mesh = fs::path("meshes") / (p.name + ".stl");
    write_mesh(dir / mesh, p.mesh);
    doc["parts"].push_back({{"name", p.name},
                            {"mesh", mesh.string()},
                            {"pose", {{"translation", {0, 0, 0}}, {"rotation_xyzw", {0, 0, 0, 1}}}}});
    report(progress, doc["parts"].size(), parts.size());
  }
  const fs::path file = dir / "assembly.json";
  write_file_atomically(file, doc.dump(2) + "\n");
  return file;
}

fs::path write_assembly_from_step(const fs::path& step, const fs::path& dir, const StepReadOptions& options,
                                  const Eigen::Vector3d& gravity, bool overwrite, const ProgressSink& progress,
                                  const std::vector<RigidGroup>& rigid) {
  std::error_code ec;
  const fs::path file = dir / "assembly.json";
  BP_CHECK(overwrite || !fs::exists(file, ec), usage, file.string() << " exists already (--force replaces it)");
  const Eigen::Vector3d g = detail::gravity_direction(gravity);
  StepModel model;
  if (progress) progress({"reading STEP"});
  try {
    model = read_step(step, options);
  } catch (Error& e) {
    throw e.with_file(step.string());
  }
  // groups resolved before anything is written: a mistyped part leaves no half-made directory
  std::vector<std::string> names;
  for (const StepPart& p : model.parts) names.push_back(p.name);
  const nlohmann::ordered_json rigid_list = detail::rigid_groups_json(names, rigid);
  fs::create_directories(dir / "meshes", ec);
  BP_CHECK(!ec, input, "cannot create " << (dir / "meshes").string() << ": " << ec.message());
  std::map<std::string, int> taken;
  std::vector<std::string> shape_files(model.shapes.size());
  nlohmann::ordered_json doc;
  doc["name"] = model.name;
  doc["units"] = "mm";
  doc["gravity"] = {g.x(), g.y(), g.z()};
  doc["_source"] = "STEP file " + step.filename().string() + " (file units " +
                   (model.file_units.empty() ? std::string("not stated") : model.file_units) + ", written in mm)";
  doc["parts"] = nlohmann::ordered_json::array();
  for (const StepPart& p : model.parts) {
    std::string mesh;
    if (p.rigid) {
      if (shape_files[p.shape].empty()) {
        shape_files[p.shape] = (fs::path("meshes") / (file_safe(model.shape_names[p.shape], taken) + ".stl")).string();
        write_mesh(dir / shape_files[p.shape], model.shapes[p.shape]);
      }
      mesh = shape_files[p.shape];
    } else {
      mesh = (fs::path("meshes") / (file_safe(p.name, taken) + ".stl")).string();
      write_mesh(dir / mesh, p.mesh);
    }
    const Eigen::Quaterniond q(p.placement.rotation());
    const Eigen::Vector3d t = p.placement.translation();
    doc["parts"].push_back(
        {{"name", p.name},
         {"mesh", mesh},
         {"pose", {{"translation", {t.x(), t.y(), t.z()}}, {"rotation_xyzw", {q.x(), q.y(), q.z(), q.w()}}}}});
    report(progress, doc["parts"].size(), model.parts.size());
  }
  if (!rigid_list.empty()) doc["rigid"] = rigid_list;
  write_file_atomically(file, doc.dump(2) + "\n");
  return file;
}

Assembly make_assembly(const std::string& name, Units units, const std::vector<PartMesh>& parts,
                       const LoadOptions& options) {
  Assembly a;
  a.name = name;
  a.source = name;
  a.units = units;
  for (const PartMesh& p : parts) {
    Part part;
    part.name = p.name;
    part.mesh = p.mesh;
    a.parts.push_back(std::move(part));
  }
  validate_assembly(a, options);
  return a;
}

}  // namespace blockplan
