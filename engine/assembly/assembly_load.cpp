// Parsing assembly.json (or listing a directory of meshes) and reading every part's mesh.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <variant>

#include "blockplan/assembly.hpp"
#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/names.hpp"
#include "blockplan/text.hpp"
#include "gravity_option.hpp"
#include "rigid_join.hpp"
#include "validate_parts.hpp"

namespace blockplan {
namespace fs = std::filesystem;

using nlohmann::json;

namespace {

std::string type_of(const json& value) { return value.type_name(); }

/// Keys beginning with '_' are the user's own (comments, provenance); any other unknown key is an
/// error, since a mistyped "rotation_xyzw" would otherwise silently leave a part unrotated.
void check_keys(const json& object, const std::set<std::string>& known, const std::string& where) {
  for (const auto& item : object.items()) {
    if (known.count(item.key()) || (!item.key().empty() && item.key()[0] == '_')) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    BP_FAIL(input, where << ": unknown key '" << item.key() << "' (known: " << list << ")");
  }
}

std::string get_string(const json& object, const std::string& key, const std::string& where) {
  BP_CHECK(object.contains(key), input, where << ": missing \"" << key << "\"");
  const json& value = object.at(key);
  BP_CHECK(value.is_string(), input, where << "." << key << ": expected a string, got " << type_of(value));
  return value.get<std::string>();
}

template <int N>
Eigen::Matrix<double, N, 1> get_numbers(const json& value, const std::string& where) {
  BP_CHECK(value.is_array() && value.size() == N, input,
           where << ": expected an array of " << N << " numbers, got "
                 << (value.is_array() ? "an array of " + std::to_string(value.size()) : type_of(value)));
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    BP_CHECK(value[static_cast<std::size_t>(i)].is_number(), input,
             where << "[" << i << "]: expected a number, got " << type_of(value[static_cast<std::size_t>(i)]));
    out[i] = value[static_cast<std::size_t>(i)].get<double>();
    BP_CHECK(std::isfinite(out[i]), input, where << "[" << i << "]: not a finite number");
  }
  return out;
}

Units manifest_units(const std::string& text, const std::string& where) {
  try {
    return blockplan::parse_enum<Units>(text);
  } catch (const Error&) {
    BP_FAIL(input, where << ": unknown units '" << text << "' (use \"mm\", \"cm\" or \"m\")");
  }
}

Pose parse_pose(const json& value, const std::string& where) {
  BP_CHECK(value.is_object(), input, where << ": expected an object, got " << type_of(value));
  check_keys(value, {"translation", "rotation_xyzw"}, where);
  Pose pose;
  if (value.contains("translation")) pose.translation = get_numbers<3>(value.at("translation"), where + ".translation");
  if (value.contains("rotation_xyzw")) {
    const Eigen::Vector4d q = get_numbers<4>(value.at("rotation_xyzw"), where + ".rotation_xyzw");
    const double norm = q.norm();
    // Rounded quaternions from CAD exports are common; a norm far from 1 is a wrong field.
    BP_CHECK(std::abs(norm - 1.0) <= 1e-3, input,
             where << ".rotation_xyzw: not a unit quaternion (norm " << norm << ")");
    pose.rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
  }
  return pose;
}

json read_json(const fs::path& file) {
  std::ifstream in(file);
  BP_CHECK(in.good(), input, "cannot open for reading");
  // nlohmann keeps the last of two equal keys without a word; a file saying "units" twice is wrong
  std::vector<std::vector<std::string>> keys;  // per open object
  const json::parser_callback_t no_duplicates = [&keys](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty()) {
      const std::string key = parsed.get<std::string>();
      BP_CHECK(std::find(keys.back().begin(), keys.back().end(), key) == keys.back().end(), input,
               "malformed JSON: the key \"" << key << "\" appears twice in one object");
      keys.back().push_back(key);
    }
    return true;
  };
  try {
    return json::parse(in, no_duplicates);
  } catch (const json::exception& e) {  // parse errors, and numbers beyond a double (out_of_range)
    std::string what = e.what();
    const auto cut = what.find("] ");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    BP_FAIL(input, "malformed JSON: " << what);
  }
}

struct PartEntry {
  std::string name;
  fs::path mesh_file;
  Pose pose;
};

Assembly parse_assembly_json(const fs::path& file, std::vector<PartEntry>& entries, std::vector<RigidGroup>& groups,
                             bool options_units_given, bool& had_units) {
  const json root = read_json(file);
  BP_CHECK(root.is_object(), input, "expected a JSON object at the top, got " << type_of(root));
  if (root.contains("format") && root.at("format").is_string()) {
    // another of blockplan's own files, given where the assembly belongs
    const std::string format = root.at("format").get<std::string>();
    BP_CHECK(format.rfind("blockplan-plan/", 0) != 0, input,
             "this is a plan (\"format\": \"" << format
                                              << "\"), not an assembly: ASSEMBLY is the assembly.json, "
                                                 "directory or STEP file it was planned for");
    BP_CHECK(format.rfind("blockplan-", 0) != 0, input,
             "this is blockplan output (\"format\": \"" << format << "\"), not an assembly.json");
  }
  check_keys(root, {"name", "units", "gravity", "parts", "rigid", "format"}, "assembly");
  Assembly assembly;
  assembly.source = file;
  assembly.name =
      root.contains("name") ? get_string(root, "name", "assembly") : utf8_name(file.parent_path().filename().string());
  had_units = root.contains("units");
  if (root.contains("units")) {
    assembly.units = manifest_units(get_string(root, "units", "assembly"), "assembly.units");
  } else if (!options_units_given) {
    assembly.warnings.push_back({file.string(), "", "units", "no \"units\" given: assuming mm", {}});
  }
  if (root.contains("gravity")) {
    const Eigen::Vector3d g = get_numbers<3>(root.at("gravity"), "assembly.gravity");
    BP_CHECK(g.norm() > 0, input, "assembly.gravity: the zero vector has no direction");
    assembly.gravity = g.normalized();
  }
  BP_CHECK(root.contains("parts"), input, "assembly: missing \"parts\"");
  const json& parts = root.at("parts");
  BP_CHECK(parts.is_array(), input, "assembly.parts: expected an array, got " << type_of(parts));
  BP_CHECK(!parts.empty(), input, "assembly.parts: no parts");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string where = "parts[" + std::to_string(i) + "]";
    const json& p = parts[i];
    BP_CHECK(p.is_object(), input, where << ": expected an object, got " << type_of(p));
    check_keys(p, {"name", "mesh", "pose"}, where);
    PartEntry entry;
    entry.name = get_string(p, "name", where);
    BP_CHECK(!entry.name.empty(), input, where << ".name: empty");
    try {
      const fs::path mesh = get_string(p, "mesh", where);
      entry.mesh_file = mesh.is_absolute() ? mesh : file.parent_path() / mesh;
      if (p.contains("pose")) entry.pose = parse_pose(p.at("pose"), where + ".pose");
    } catch (Error& e) {
      throw e.with_part(entry.name);
    }
    entries.push_back(std::move(entry));
  }
  if (root.contains("rigid")) groups = detail::parse_rigid_groups(root.at("rigid"), file.string(), "assembly.rigid");
  return assembly;
}

Assembly list_mesh_directory(const fs::path& dir, std::vector<PartEntry>& entries) {
  Assembly assembly;
  assembly.source = dir;
  assembly.name = fs::absolute(dir).lexically_normal().filename().string();
  if (assembly.name.empty()) assembly.name = fs::absolute(dir).parent_path().filename().string();
  assembly.name = utf8_name(assembly.name);
  std::vector<fs::path> files;
  for (const auto& item : fs::directory_iterator(dir))
    if (item.is_regular_file() && is_mesh_file(item.path())) files.push_back(item.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    // say what is there instead: a STEP file is an assembly of its own, not a part of this one
    std::vector<std::string> others, steps;
    for (const auto& item : fs::directory_iterator(dir))
      if (item.is_regular_file())
        (is_step_file(item.path()) ? steps : others).push_back(item.path().filename().string());
    std::sort(steps.begin(), steps.end());
    std::sort(others.begin(), others.end());
    BP_CHECK(steps.empty(), input,
             "directory holds no assembly.json and no .stl, .obj or .ply file, but STEP file"
                 << (steps.size() == 1 ? " " : "s (") << steps.front() << (steps.size() == 1 ? "" : ", …)")
                 << ": a STEP file is an assembly of its own; give its path (" << (dir / steps.front()).string()
                 << ")");
    std::string listing;
    for (std::size_t k = 0; k < others.size() && k < 3; ++k) listing += (k ? ", " : "") + others[k];
    if (others.size() > 3) listing += ", … " + std::to_string(others.size() - 3) + " more";
    BP_FAIL(input, "directory holds no assembly.json and no .stl, .obj or .ply file"
                       << (others.empty() ? std::string(" (it holds no files)") : " (it has " + listing + ")"));
  }
  for (const auto& f : files) {
    const std::string stem = f.stem().string(), name = utf8_name(stem);
    if (name != stem)
      assembly.warnings.push_back({f.string(), name, "name", "file name is not UTF-8: read as Latin-1", {}});
    entries.push_back({name, f, Pose{}});
  }
  return assembly;
}

/// An ASCII STL whatever its name says: its first word is "solid".
bool begins_like_ascii_stl(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string word;
  return static_cast<bool>(in >> word) && word == "solid";
}

/// --units and --gravity: the settings of a directory of meshes, or overrides of a manifest's.
void apply_overrides(Assembly& assembly, bool from_manifest, bool manifest_had_units, const LoadOptions& options) {
  const std::string source = assembly.source.string();
  if (options.units) {
    if (from_manifest && manifest_had_units && *options.units != assembly.units)
      assembly.warnings.push_back({source,
                                   "",
                                   "units",
                                   std::string("units ") + enum_name(*options.units) +
                                       " given on the command line override the file's " + enum_name(assembly.units),
                                   {}});
    assembly.units = *options.units;
  } else if (!from_manifest) {
    assembly.warnings.push_back(
        {source, "", "units", "directory of meshes: lengths read as mm (--units cm or --units m if they are not)", {}});
  }
  if (options.gravity) {
    const Eigen::Vector3d g = detail::gravity_direction(*options.gravity);
    if (from_manifest && (g - assembly.gravity).norm() > 1e-12)
      assembly.warnings.push_back({source,
                                   "",
                                   "gravity",
                                   "gravity " + direction_text(g) + " given on the command line overrides the file's " +
                                       direction_text(assembly.gravity),
                                   {}});
    assembly.gravity = g;
  }
}

Assembly load_step_assembly(const fs::path& path, const LoadOptions& options) {
  StepModel model;
  try {
    model = read_step(path, options.step);
  } catch (Error& e) {
    throw e.with_file(path.string());
  }
  Assembly assembly;
  assembly.source = path;
  assembly.name = utf8_name(model.name);
  assembly.units = Units::mm;  // OpenCASCADE converts every length to mm
  assembly.step_file_units = model.file_units;
  const std::string source = path.string();
  if (options.units && *options.units != Units::mm)
    assembly.warnings.push_back(
        {source,
         "",
         "units",
         std::string("--units ") + enum_name(*options.units) + " ignored: a STEP file states its units (read as mm)",
         {}});
  if (options.gravity) {
    assembly.gravity = detail::gravity_direction(*options.gravity);
  }
  std::size_t skipped = 0;
  for (const StepNode& node : model.tree) skipped += node.skipped.empty() ? 0 : 1;
  if (skipped > 0)
    assembly.warnings.push_back({source,
                                 "",
                                 "skipped",
                                 std::to_string(skipped) +
                                     " STEP shape(s) without a solid skipped (wireframes, surfaces, "
                                     "empty compounds; `blockplan info` lists them)",
                                 {}});
  if (model.unreadable_entities > 0)
    assembly.warnings.push_back({source,
                                 "",
                                 "unsupported",
                                 std::to_string(model.unreadable_entities) + " STEP entit" +
                                     (model.unreadable_entities == 1 ? "y" : "ies") +
                                     " OpenCASCADE cannot read, left out (" + model.unreadable + ")",
                                 {}});
  std::size_t non_rigid = 0;
  for (StepPart& p : model.parts) {
    Part part;
    part.name = utf8_name(p.name);
    part.mesh_file = path;
    if (p.rigid) {
      part.pose.translation = p.placement.translation();
      part.pose.rotation = Eigen::Quaterniond(p.placement.rotation());
    } else {
      ++non_rigid;
    }
    part.mesh = std::move(p.mesh);
    assembly.parts.push_back(std::move(part));
  }
  if (non_rigid > 0)
    assembly.warnings.push_back(
        {source,
         "",
         "mirrored",
         std::to_string(non_rigid) + " STEP instance(s) scaled or mirrored: placed as the file says, with no pose",
         {}});
  assembly.step_tree = std::move(model.tree);
  validate_parts(assembly, options, std::vector<char>(assembly.parts.size(), 1), options.rigid);
  return assembly;
}

}  // namespace

namespace detail {

std::vector<RigidGroup> parse_rigid_groups(const json& list, const std::string& origin, const std::string& label) {
  BP_CHECK(list.is_array(), input, label << ": expected an array of groups, got " << type_of(list));
  std::vector<RigidGroup> groups;
  for (std::size_t g = 0; g < list.size(); ++g) {
    const std::string where = "rigid[" + std::to_string(g) + "]";
    const json& item = list[g];
    BP_CHECK(item.is_object(), input, where << ": expected an object {\"name\", \"parts\"}, got " << type_of(item));
    check_keys(item, {"name", "parts"}, where);
    RigidGroup group;
    group.origin = origin;
    group.name = get_string(item, "name", where);
    BP_CHECK(!group.name.empty(), input, where << ".name: empty");
    BP_CHECK(item.contains("parts") && item.at("parts").is_array(), input,
             where << ".parts: expected an array of part names or patterns");
    for (std::size_t k = 0; k < item.at("parts").size(); ++k) {
      const json& member = item.at("parts")[k];
      BP_CHECK(member.is_string() && !member.get<std::string>().empty(), input,
               where << ".parts[" << k << "]: expected a part name or pattern, got " << member.dump());
      group.members.push_back(member.get<std::string>());
    }
    groups.push_back(std::move(group));
  }
  return groups;
}

}  // namespace detail

fs::path write_manifest_for_directory(const fs::path& dir, Units units, const Eigen::Vector3d& gravity, bool overwrite,
                                      const std::vector<RigidGroup>& rigid) {
  std::error_code ec;
  BP_CHECK(fs::is_directory(dir, ec), usage, "not a directory: " << dir.string());
  const fs::path file = dir / "assembly.json";
  BP_CHECK(overwrite || !fs::exists(file, ec), usage, file.string() << " exists already (--force replaces it)");
  const Eigen::Vector3d g = detail::gravity_direction(gravity);
  std::vector<PartEntry> entries;
  const Assembly listed = list_mesh_directory(dir, entries);
  nlohmann::ordered_json doc;
  doc["name"] = listed.name;
  doc["units"] = enum_name(units);
  doc["gravity"] = {g.x(), g.y(), g.z()};
  doc["parts"] = nlohmann::ordered_json::array();
  for (const PartEntry& e : entries)
    doc["parts"].push_back({{"name", e.name},
                            {"mesh", e.mesh_file.filename().string()},
                            {"pose", {{"translation", {0, 0, 0}}, {"rotation_xyzw", {0, 0, 0, 1}}}}});
  if (!rigid.empty()) {
    std::vector<std::string> names;
    for (const PartEntry& e : entries) names.push_back(e.name);
    doc["rigid"] = detail::rigid_groups_json(names, rigid);
  }
  write_file_atomically(file, doc.dump(2) + "\n");
  return file;
}

namespace {

/// The parts of `entries`, their meshes read and placed, into `assembly`; one flag per part, 0
/// where the mesh did not read (a fault of its part).
/// The bits of a rotation, to tell parts turned exactly alike.
std::array<std::uint64_t, 4> rotation_bits(const Eigen::Quaterniond& q) {
  std::array<std::uint64_t, 4> bits{};
  const double values[4] = {q.x(), q.y(), q.z(), q.w()};
  std::memcpy(bits.data(), values, sizeof values);
  return bits;
}

/// Each part's mesh, posed, and whether it could be read. A file many parts name (the copies of a
/// tiling) is read once; `copy_of` (validate_parts) gets, for each part, the first one that names
/// the same file turned the same way, and only those first parts get their meshes here.
std::vector<char> read_part_meshes(const std::vector<PartEntry>& entries, Assembly& assembly,
                                   std::vector<std::size_t>& copy_of) {
  // VTK's readers share global state, so meshes are read one after another; repair runs in parallel.
  // A mesh that cannot be read is a fault of its part; the others are still read and checked.
  std::map<std::pair<fs::path, std::array<std::uint64_t, 4>>, std::size_t> first_turned;
  for (const PartEntry& entry : entries)
    copy_of.push_back(
        first_turned.emplace(std::make_pair(entry.mesh_file, rotation_bits(entry.pose.rotation)), copy_of.size())
            .first->second);
  std::vector<char> loaded;
  std::map<fs::path, std::size_t> uses;  // parts still to read each file
  for (const PartEntry& entry : entries) ++uses[entry.mesh_file];
  std::map<fs::path, std::variant<TriMesh, std::string>> read;  // the mesh, or why it did not read
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const PartEntry& entry = entries[k];
    Part part;
    part.name = entry.name;
    part.mesh_file = entry.mesh_file;
    part.pose = entry.pose;
    auto it = read.find(entry.mesh_file);
    if (it == read.end()) {
      try {
        it = read.emplace(entry.mesh_file, read_mesh(entry.mesh_file)).first;
      } catch (const Error& e) {
        if (e.category() != ErrorCategory::input) throw;
        it = read.emplace(entry.mesh_file, e.message()).first;
      }
    }
    if (const TriMesh* mesh = std::get_if<TriMesh>(&it->second)) {
      // a copy is its first part's repaired mesh, moved (validate_parts): not posed here
      if (copy_of[k] == k) part.mesh = transformed(*mesh, entry.pose.isometry());
      loaded.push_back(1);
    } else {
      assembly.faults.push_back(
          {entry.mesh_file.string(), entry.name, "unreadable", std::get<std::string>(it->second), {}});
      loaded.push_back(0);
    }
    if (--uses[entry.mesh_file] == 0) read.erase(it);  // held only while a part still names it
    assembly.parts.push_back(std::move(part));
  }
  return loaded;
}

}  // namespace

Assembly load_assembly(const fs::path& path, const LoadOptions& options) {
  std::error_code ec;
  BP_CHECK(fs::exists(path, ec), input, "no such file or directory: " << path.string());
  if (fs::is_regular_file(path, ec) && (is_step_file(path) || looks_like_step(path)))
    return load_step_assembly(path, options);
  if (fs::is_regular_file(path, ec) && (is_mesh_file(path) || begins_like_ascii_stl(path)))
    throw Error(ErrorCategory::input,
                "this is a mesh, which is one part, not an assembly: give the directory of the part meshes "
                "(each a part), or an assembly.json that names them",
                path.string());
  std::vector<PartEntry> entries;
  std::vector<RigidGroup> groups;  // the manifest's, then the options'
  Assembly assembly;
  fs::path described_by = path;
  const bool from_manifest = !(fs::is_directory(path, ec) && !fs::exists(path / "assembly.json", ec));
  bool had_units = false;
  if (!from_manifest) {
    try {
      assembly = list_mesh_directory(path, entries);
    } catch (Error& e) {
      throw e.with_file(path.string());
    }
  } else {
    if (fs::is_directory(path, ec)) described_by = path / "assembly.json";
    try {
      assembly = parse_assembly_json(described_by, entries, groups, options.units.has_value(), had_units);
    } catch (Error& e) {
      throw e.with_file(described_by.string());
    }
  }
  apply_overrides(assembly, from_manifest, had_units, options);
  std::vector<std::size_t> copy_of;
  std::vector<char> loaded = read_part_meshes(entries, assembly, copy_of);
  groups.insert(groups.end(), options.rigid.begin(), options.rigid.end());
  validate_parts(assembly, options, std::move(loaded), std::move(groups), copy_of);
  return assembly;
}

}  // namespace blockplan
