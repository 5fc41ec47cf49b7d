#include "blockplan/assembly.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/overlap.hpp"

namespace blockplan {

double metres_per_unit(Units units) {
  switch (units) {
    case Units::mm: return 1e-3;
    case Units::cm: return 1e-2;
    case Units::m: return 1.0;
  }
  return 1.0;
}

const char* units_name(Units units) {
  switch (units) {
    case Units::mm: return "mm";
    case Units::cm: return "cm";
    case Units::m: return "m";
  }
  return "?";
}

Eigen::Isometry3d Pose::isometry() const {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation.toRotationMatrix();
  out.translation() = translation;
  return out;
}

Box3 Assembly::bounds() const {
  Box3 box;
  for (const Part& p : parts) box.extend(p.mass.bounds);
  return box;
}

std::string part_names(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown,
                       const char* separator) {
  std::string s;
  for (std::size_t k = 0; k < parts.size() && k < shown; ++k) s += (k ? separator : "") + assembly.parts[parts[k]].name;
  if (parts.size() > shown) s += separator + std::string("… ") + std::to_string(parts.size() - shown) + " more";
  return s;
}

std::size_t Assembly::base_part() const {
  std::size_t base = 0;
  for (std::size_t i = 1; i < parts.size(); ++i)
    if (parts[i].mass.volume > parts[base].mass.volume) base = i;
  return base;
}

std::size_t Assembly::base_part(const std::vector<std::size_t>& among) const {
  std::size_t base = among.front();
  for (std::size_t i : among)
    if (parts[i].mass.volume > parts[base].mass.volume || (parts[i].mass.volume == parts[base].mass.volume && i < base))
      base = i;
  return base;
}

int Assembly::find_part(const std::string& name) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::string file_of(const Assembly& assembly, const Part& part) {
  return part.mesh_file.empty() ? assembly.source.string() : part.mesh_file.string();
}

void check_part(Part& part, Units units, const LoadOptions& options) {
  part.repair = repair_mesh(part.mesh, options.repair);
  part.mass = mass_properties(part.mesh);
  const double limit = options.max_coordinate_m / metres_per_unit(units);
  const double far = part.mesh.vertices.cwiseAbs().maxCoeff();
  BP_CHECK(far <= limit, input,
           "coordinate " << far << " " << units_name(units) << " is beyond ±" << limit << " "
                         << units_name(units) << " (" << options.max_coordinate_m
                         << " m): wrong units or a corrupt file");
  BP_CHECK(part.mass.volume > 0, input, "encloses no volume");
}

std::string volume_text(double v, Units units) {
  std::ostringstream s;
  s.precision(4);
  s << v << " " << units_name(units) << "^3";
  return s.str();
}

}  // namespace

void validate_assembly(Assembly& assembly, const LoadOptions& options) {
  const std::string source = assembly.source.string();
  BP_CHECK(!assembly.parts.empty(), input, "assembly has no parts");
  std::map<std::string, std::size_t> first_index;
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    const auto [it, fresh] = first_index.emplace(assembly.parts[i].name, i);
    if (!fresh)
      throw Error(ErrorCategory::input,
                  "duplicate part name (parts " + std::to_string(it->second) + " and " +
                      std::to_string(i) + ")",
                  source, assembly.parts[i].name);
  }

  const auto n = static_cast<std::ptrdiff_t>(assembly.parts.size());
  std::vector<std::optional<Error>> failure(assembly.parts.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    Part& part = assembly.parts[static_cast<std::size_t>(i)];
    try {
      check_part(part, assembly.units, options);
    } catch (Error& e) {
      e.with_part(part.name).with_file(file_of(assembly, part));
      failure[static_cast<std::size_t>(i)] = e;
    } catch (const std::exception& e) {
      failure[static_cast<std::size_t>(i)] =
          Error(ErrorCategory::internal, e.what(), file_of(assembly, part), part.name);
    }
  }
  for (auto& f : failure)
    if (f) throw *f;  // the first failing part, whatever the thread count
  for (const Part& part : assembly.parts)
    for (const std::string& w : part.repair.warnings())
      assembly.warnings.push_back({file_of(assembly, part), part.name, w});

  if (!options.check_overlaps) return;
  std::vector<const TriMesh*> meshes;
  for (const Part& p : assembly.parts) meshes.push_back(&p.mesh);
  std::ostringstream refused;
  std::size_t refused_count = 0;
  const Part* first_refused = nullptr;
  for (const Overlap& o : find_overlaps(meshes)) {
    const Part &a = assembly.parts[o.a], &b = assembly.parts[o.b];
    const double fraction = o.volume / std::min(a.mass.volume, b.mass.volume);
    std::ostringstream pair;
    pair.precision(3);
    pair << "'" << a.name << "' and '" << b.name << "' share " << volume_text(o.volume, assembly.units)
         << " (" << 100.0 * fraction << "% of the smaller)";
    // Round parts in round holes overlap by rounding noise (~1e-14 of their volume): not worth a word.
    if (fraction <= 1e-9) continue;
    if (fraction > options.overlap_tolerance) {
      refused << (refused_count++ ? "; " : "") << pair.str();
      if (!first_refused) first_refused = &a;
    } else {
      assembly.warnings.push_back({source, a.name, "slight overlap: " + pair.str()});
    }
  }
  if (refused_count)
    throw Error(ErrorCategory::input,
                "parts overlap in volume beyond " + std::to_string(100.0 * options.overlap_tolerance).substr(0, 4) +
                    "%: " + refused.str(),
                source, first_refused->name);
}

}  // namespace blockplan
