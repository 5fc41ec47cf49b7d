#include "blockplan/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/interference.hpp"
#include "blockplan/overlap.hpp"
#include "blockplan/text.hpp"
#include "rigid_join.hpp"
#include "validate_parts.hpp"

namespace blockplan {

double metres_per_unit(Units units) {
  switch (units) {
    case Units::mm:
      return 1e-3;
    case Units::cm:
      return 1e-2;
    case Units::m:
      return 1.0;
  }
  return 1.0;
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

std::string Assembly::file_of(const Part& part) const {
  return part.mesh_file.empty() ? source.string() : part.mesh_file.string();
}

Box3 bounds_of_parts(const Assembly& assembly, const std::vector<std::size_t>& parts) {
  Box3 box;
  for (std::size_t p : parts) box.extend(assembly.parts[p].mass.bounds);
  return box;
}

const Joint* Assembly::joint_between(std::size_t i, std::size_t j) const {
  const std::size_t a = std::min(i, j), b = std::max(i, j);
  const auto it = std::lower_bound(
      joints.begin(), joints.end(), std::make_pair(a, b),
      [](const Joint& k, const std::pair<std::size_t, std::size_t>& key) { return std::make_pair(k.a, k.b) < key; });
  return it != joints.end() && it->a == a && it->b == b ? &*it : nullptr;
}

void throw_first_fault(const Assembly& assembly) {
  if (assembly.faults.empty()) return;
  const Finding& f = assembly.faults.front();
  std::string message = f.message;
  if (assembly.faults.size() > 1)
    message += " (and " + std::to_string(assembly.faults.size() - 1) + " more fault" +
               (assembly.faults.size() > 2 ? "s" : "") + "; `blockplan info` lists them all)";
  throw Error(ErrorCategory::input, message, f.file, f.part);
}

namespace {

/// The kind of a refusal from its message, for the JSON records (messages start with their class).
std::string fault_kind(const std::string& message) {
  static const std::pair<const char*, const char*> kinds[] = {
      {"open (non-watertight)", "open-mesh"}, {"non-manifold", "non-manifold"}, {"non-orientable", "non-orientable"},
      {"non-finite", "non-finite"},           {"empty mesh", "empty-mesh"},     {"coordinate ", "far-coordinate"},
      {"encloses no volume", "no-volume"},    {"triangle ", "bad-index"}};
  for (const auto& [prefix, kind] : kinds)
    if (message.rfind(prefix, 0) == 0) return kind;
  return "unreadable";
}

/// What a repaired mesh must be: within the coordinate limit, enclosing a volume (its mass found).
void check_repaired(Part& part, Units units, const LoadOptions& options) {
  part.mass = mass_properties(part.mesh);
  const double limit = options.max_coordinate_m / metres_per_unit(units);
  const double far = part.mesh.vertices.cwiseAbs().maxCoeff();
  BP_CHECK(far <= limit, input,
           "coordinate " << far << " " << enum_name(units) << " is beyond ±" << limit << " " << enum_name(units) << " ("
                         << options.max_coordinate_m << " m): wrong units or a corrupt file");
  BP_CHECK(part.mass.volume > 0, input, "encloses no volume");
}

void check_part(Part& part, Units units, const LoadOptions& options, double weld_max) {
  RepairOptions repair = options.repair;
  repair.unit_name = enum_name(units);
  if (weld_max > 0 && (repair.weld_max <= 0 || weld_max < repair.weld_max)) repair.weld_max = weld_max;
  part.repair = repair_mesh(part.mesh, repair);
  check_repaired(part, units, options);
}

/// Part `copy`, read from the same file as `first` and turned the same way, as `first` repaired,
/// moved by the difference of their poses' translations: the repair of a mesh moved is the repair
/// moved (welds, T-junctions, holes and orientation are decided by distances and topology, which
/// a translation keeps, to rounding). Sixteen copies of the threaded pump were repaired sixteen
/// times, three fifths of loading them.
void check_copy(Part& copy, const Part& first, Units units, const LoadOptions& options) {
  copy.mesh = first.mesh;
  copy.mesh.vertices.rowwise() += (copy.pose.translation - first.pose.translation).transpose();
  copy.repair = first.repair;
  check_repaired(copy, units, options);
}

std::string volume_text(double v, Units units) {
  std::ostringstream s;
  s.precision(4);
  s << v << " " << enum_name(units) << "^3";
  return s.str();
}

/// A part's copy (validate_parts' `copy_of`): the part it copies and how far it is moved from it.
std::pair<std::size_t, Eigen::Vector3d> copied_from(const Assembly& assembly, const std::vector<std::size_t>& copy_of,
                                                    std::size_t part) {
  const std::size_t first = copy_of.empty() ? part : copy_of[part];
  return {first, assembly.parts[part].pose.translation - assembly.parts[first].pose.translation};
}

/// The bounding-box diagonal of every part's raw mesh, for the weld bound (the contact tolerance
/// of contact.hpp, 5e-4 of it, before any part is repaired).
double raw_diagonal(const Assembly& assembly, const std::vector<std::size_t>& copy_of) {
  std::vector<Box3> own(assembly.parts.size());  // of the parts with a mesh of their own
  for (std::size_t i = 0; i < own.size(); ++i) {
    const TriMesh& mesh = assembly.parts[i].mesh;
    if (mesh.vertex_count() && mesh.vertices.allFinite()) own[i] = bounds_of(mesh);
  }
  Box3 box;
  for (std::size_t i = 0; i < own.size(); ++i) {
    const auto [first, moved] = copied_from(assembly, copy_of, i);  // a copy's is its first part's, moved
    if (!own[first].isEmpty()) box.extend(Box3(own[first].min() + moved, own[first].max() + moved));
  }
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

/// The overlaps of the loaded parts (find_overlaps), a pair of copies moved alike taking its first
/// pair's volume; `index_of` gets the part of each mesh list position.
std::vector<Overlap> overlaps_of(const Assembly& assembly, const std::vector<char>& loaded,
                                 const std::vector<std::size_t>& copy_of, std::vector<std::size_t>& index_of) {
  std::vector<const TriMesh*> meshes;
  std::vector<std::size_t> position(assembly.parts.size(), 0);
  for (std::size_t i = 0; i < assembly.parts.size(); ++i)
    if (loaded[i]) position[i] = meshes.size(), meshes.push_back(&assembly.parts[i].mesh), index_of.push_back(i);
  OverlapOptions options;
  for (std::size_t i : index_of) {
    const auto [first, moved] = copied_from(assembly, copy_of, i);
    options.copy_of.push_back(loaded[first] ? position[first] : position[i]);
    options.moved_by.push_back(moved);
  }
  return find_overlaps(meshes, options);
}

/// The fit of overlap k (of `overlaps`, between parts ia and ib): where it is a moved copy of an
/// earlier one already classified (Overlap::copy_of), that one's, its point moved; else classified
/// here, and kept in `fits` (one per overlap).
InterferenceShape fit_of(const Assembly& assembly, const std::vector<Overlap>& overlaps,
                         const std::vector<std::size_t>& index_of, std::size_t k, const LoadOptions& options,
                         std::vector<std::optional<InterferenceShape>>& fits) {
  const Overlap& o = overlaps[k];
  const Part &a = assembly.parts[index_of[o.a]], &b = assembly.parts[index_of[o.b]];
  if (const auto& first = fits[o.copy_of]; o.copy_of != k && first) {
    InterferenceShape shape = *first;
    shape.joint.point += a.pose.translation - assembly.parts[index_of[overlaps[o.copy_of].a]].pose.translation;
    return shape;
  }
  fits[k] = classify_interference(a.mesh, b.mesh, o.volume, options.fits, enum_name(assembly.units));
  return *fits[k];
}

void check_overlaps(Assembly& assembly, const std::vector<char>& loaded, const LoadOptions& options,
                    const std::vector<int>& group_of, const std::vector<std::size_t>& copy_of) {
  const std::string source = assembly.source.string();
  const std::string beyond =
      "parts overlap in volume beyond " + std::to_string(100.0 * options.overlap_tolerance).substr(0, 4) + "%: ";
  std::vector<std::size_t> index_of;  // mesh list position → part
  const std::vector<Overlap> overlaps = overlaps_of(assembly, loaded, copy_of, index_of);
  std::vector<std::optional<InterferenceShape>> fits(overlaps.size());
  for (std::size_t k = 0; k < overlaps.size(); ++k) {
    const Overlap& o = overlaps[k];
    const std::size_t ia = index_of[o.a], ib = index_of[o.b];
    if (group_of[ia] >= 0 && group_of[ia] == group_of[ib]) continue;  // one part once joined
    const Part &a = assembly.parts[ia], &b = assembly.parts[ib];
    const double fraction = o.volume / std::min(a.mass.volume, b.mass.volume);
    std::ostringstream pair;
    pair.precision(3);
    pair << "'" << a.name << "' and '" << b.name << "' share " << volume_text(o.volume, assembly.units) << " ("
         << 100.0 * fraction << "% of the smaller)";
    const std::map<std::string, double> numbers = {{"volume", o.volume}, {"fraction", fraction}};
    // Round parts in round holes overlap by rounding noise (~1e-14 of their volume): not worth a word.
    if (fraction <= 1e-9) continue;
    if (fraction <= options.overlap_tolerance) {
      assembly.warnings.push_back({source, a.name, "overlap", "slight overlap: " + pair.str(), numbers});
      continue;
    }
    const InterferenceShape shape = fit_of(assembly, overlaps, index_of, k, options, fits);
    if (shape.fit) {
      Joint joint = shape.joint;
      joint.a = ia;
      joint.b = ib;
      std::ostringstream what;
      what.precision(3);
      what << pair.str() << " as a " << enum_name(joint.kind)
           << (joint.kind == JointKind::planar ? " across the plane with normal " : " around the axis ")
           << direction_text(joint.axis) << " through " << point_text(joint.point) << ", " << joint.depth << " "
           << enum_name(assembly.units) << " deep";
      std::map<std::string, double> record = numbers;
      record["depth"] = joint.depth;
      record["area"] = joint.area;
      if (options.interference == InterferencePolicy::fastened) {
        assembly.warnings.push_back({source, a.name, "joint", "fastened joint: " + what.str(), record});
        assembly.joints.push_back(joint);
      } else {
        assembly.faults.push_back(
            {source, a.name, "overlap", beyond + what.str() + " (--interference error refuses fits)", record});
      }
    } else {
      assembly.faults.push_back(
          {source, a.name, "overlap", beyond + pair.str() + ", not a fit: " + shape.reason, numbers});
    }
  }
}

}  // namespace

void validate_assembly(Assembly& assembly, const LoadOptions& options) {
  validate_parts(assembly, options, std::vector<char>(assembly.parts.size(), 1), options.rigid);
}

void validate_parts(Assembly& assembly, const LoadOptions& options, std::vector<char> loaded,
                    std::vector<RigidGroup> groups, const std::vector<std::size_t>& copy_of) {
  const std::string source = assembly.source.string();
  BP_CHECK(!assembly.parts.empty(), input, "assembly has no parts");
  std::map<std::string, std::size_t> first_index;
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    const auto [it, fresh] = first_index.emplace(assembly.parts[i].name, i);
    if (!fresh)
      assembly.faults.push_back(
          {source,
           assembly.parts[i].name,
           "duplicate-name",
           "duplicate part name (parts " + std::to_string(it->second) + " and " + std::to_string(i) + ")",
           {}});
  }
  std::vector<std::string> names;
  for (const Part& p : assembly.parts) names.push_back(p.name);
  const std::vector<int> group_of = detail::resolve_rigid_groups(names, groups);

  const double weld_max = 5e-4 * raw_diagonal(assembly, copy_of);
  const auto n = static_cast<std::ptrdiff_t>(assembly.parts.size());
  std::vector<std::optional<Finding>> failure(assembly.parts.size());
  auto first_of = [&](std::size_t i) { return copy_of.empty() ? i : copy_of[i]; };
  // the parts of their own and the first of each file's copies, then the other copies (their meshes
  // not read: read_part_meshes), each as its first repaired, or refused as it was
  for (const bool copies : {false, true}) {
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const std::size_t first = first_of(k);
      if (!loaded[k] || (first != k) != copies) continue;
      Part& part = assembly.parts[k];
      try {
        if (!copies) check_part(part, assembly.units, options, weld_max);
        else if (!failure[first]) check_copy(part, assembly.parts[first], assembly.units, options);
        else failure[k] = Finding{assembly.file_of(part), part.name, failure[first]->kind, failure[first]->message, {}};
      } catch (const Error& e) {
        failure[k] = Finding{assembly.file_of(part), part.name, fault_kind(e.message()), e.message(), {}};
      } catch (const std::exception& e) {
        throw Error(ErrorCategory::internal, e.what(), assembly.file_of(part), part.name);
      }
    }
  }
  for (std::size_t i = 0; i < failure.size(); ++i) {
    if (!failure[i]) continue;
    assembly.faults.push_back(*failure[i]);
    loaded[i] = 0;
  }
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    if (!loaded[i]) continue;
    for (Finding f : assembly.parts[i].repair.findings(enum_name(assembly.units))) {
      f.file = assembly.file_of(assembly.parts[i]);
      f.part = assembly.parts[i].name;
      assembly.warnings.push_back(std::move(f));
    }
  }
  if (options.check_overlaps) check_overlaps(assembly, loaded, options, group_of, copy_of);
  // part by part, in part order (the assembly's own faults, with no part, first)
  auto order = [&](const Finding& f) {
    const auto it = first_index.find(f.part);
    return f.part.empty() || it == first_index.end() ? -1 : static_cast<std::ptrdiff_t>(it->second);
  };
  std::stable_sort(assembly.faults.begin(), assembly.faults.end(),
                   [&](const Finding& x, const Finding& y) { return order(x) < order(y); });
  if (!options.keep_going) throw_first_fault(assembly);
  // joined once every part has passed: an assembly with faults is not planned, and `info` lists
  // the faults by the parts' own names
  if (assembly.faults.empty()) detail::join_rigid_groups(assembly, groups, group_of);
}

}  // namespace blockplan
