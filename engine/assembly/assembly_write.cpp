#include <fstream>
#include <nlohmann/json.hpp>

#include "blockplan/assembly.hpp"
#include "blockplan/error.hpp"
#include "blockplan/mesh_io.hpp"

namespace blockplan {
namespace fs = std::filesystem;

fs::path write_assembly(const fs::path& dir, const std::string& name, Units units,
                        const std::vector<PartMesh>& parts) {
  std::error_code ec;
  fs::create_directories(dir / "meshes", ec);
  BP_CHECK(!ec, input, "cannot create " << (dir / "meshes").string() << ": " << ec.message());
  nlohmann::ordered_json doc;
  doc["name"] = name;
  doc["units"] = units_name(units);
  doc["gravity"] = {0, 0, -1};
  doc["parts"] = nlohmann::ordered_json::array();
  for (const PartMesh& p : parts) {
    for (char c : p.name)
      BP_CHECK(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.', usage,
               "part name '" << p.name << "' is not file-safe");
    const fs::path mesh = fs::path("meshes") / (p.name + ".stl");
    write_mesh(dir / mesh, p.mesh);
    doc["parts"].push_back({{"name", p.name},
                            {"mesh", mesh.string()},
                            {"pose", {{"translation", {0, 0, 0}}, {"rotation_xyzw", {0, 0, 0, 1}}}}});
  }
  const fs::path file = dir / "assembly.json";
  std::ofstream out(file);
  out << doc.dump(2) << "\n";
  BP_CHECK(out.good(), input, "cannot write " << file.string());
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
