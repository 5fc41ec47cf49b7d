#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/stability.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace blockplan::cli {

void add_assembly_argument(CLI::App& app, std::string& path) {
  app.add_option("ASSEMBLY", path,
                 "assembly.json, a directory holding one, a directory of meshes, or a STEP file (.step, .stp)")
      ->required();
}

void add_engine_option(CLI::App& app, std::string& engine) {
  app.add_option("--engine", engine, "voxel (octree approximation, default) or exact (meshes)")
      ->check(CLI::IsMember(enum_names<EngineKind>()));
}

void add_stability_option(CLI::App& app, RemovalOptions& options) {
  app.add_option_function<std::string>(
         "--stability", [&options](const std::string& s) { options.stability = parse_enum<StabilityRule>(s); },
         "given (default): the assembled state stands as it is, a removal may not make fall what stood before it "
         "or take away what held it up; strict: every piece must stand before and after each removal")
      ->check(CLI::IsMember(enum_names<StabilityRule>()));
}

void add_thread_options(CLI::App& app, ThreadOptions& options) {
  app.add_option("--threads", options.threads, "OpenMP threads (0: all cores)")->check(CLI::NonNegativeNumber);
}

void apply_threads(const ThreadOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
}

Eigen::Vector3d parse_vector(const std::string& text, const char* option) {
  Eigen::Vector3d v;
  char comma1 = 0, comma2 = 0, rest = 0;
  std::istringstream in(text);
  BP_CHECK((in >> v.x() >> comma1 >> v.y() >> comma2 >> v.z()) && comma1 == ',' && comma2 == ',' && !(in >> rest) &&
               v.allFinite(),
           usage, option << " takes three numbers x,y,z, not '" << text << "'");
  return v;
}

std::optional<std::pair<int, int>> read_dimensions(const std::string& text) {
  int first = 0, second = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &first, &x, &second, &rest) == 3 && (x == 'x' || x == 'X'))
    return std::make_pair(first, second);
  return std::nullopt;
}

std::pair<int, int> parse_grid(const std::string& text) {
  const auto grid = read_dimensions(text);
  BP_CHECK(grid && grid->first >= 1 && grid->second >= 1 && grid->first <= 1000 && grid->second <= 1000, usage,
           "--grid must be ROWSxCOLUMNS, each 1..1000 (got '" << text << "')");
  return *grid;
}

void add_rigid_option(CLI::App& app, std::vector<RigidGroup>& groups, const std::string& what) {
  app.add_option_function<std::vector<std::string>>(
         "--rigid",
         [&groups](const std::vector<std::string>& texts) {
           for (const std::string& text : texts) groups.push_back(parse_rigid_group(text));
         },
         what + ": NAME=PART,PART,... where a part may be a pattern (*, ?, [...]); repeat for more groups")
      ->type_name("NAME=PARTS");
}

void add_load_options(CLI::App& app, LoadOptions& options) {
  app.add_option(
         "--overlap-tolerance", options.overlap_tolerance,
         "largest common volume two parts may share, as a fraction of the smaller part, before the pair must be a fit")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag_callback(
      "--no-overlap-check", [&options] { options.check_overlaps = false; }, "skip the overlap check");
  app.add_option_function<std::string>(
         "--interference",
         [&options](const std::string& s) { options.interference = parse_enum<InterferencePolicy>(s); },
         "what an overlap shaped like a fit (thread, press fit) is: fastened (a joint, default) or error")
      ->check(CLI::IsMember(enum_names<InterferencePolicy>()));
  app.add_option_function<std::string>(
         "--units", [&options](const std::string& s) { options.units = parse_enum<Units>(s); },
         "units of a directory of meshes (mm, cm, m; default mm); overrides an assembly.json's")
      ->check(CLI::IsMember(enum_names<Units>()));
  app.add_option_function<std::string>(
         "--gravity",
         [&options](const std::string& s) {
           options.gravity_auto = s == "auto";
           if (!options.gravity_auto) options.gravity = parse_vector(s, "--gravity");
         },
         "gravity of a directory of meshes, x,y,z (default 0,0,-1; Y-up CAD exports: 0,-1,0), or auto: the axis "
         "under which the whole assembly rests most stably; overrides an assembly.json's")
      ->type_name("X,Y,Z|auto");
  add_rigid_option(app, options.rigid,
                   "parts to plan as one, never taken apart (a weldment, a bought-in unit, parts that only come "
                   "apart by bending)");
  app.add_option("--deflection", options.step.deflection,
                 "STEP files: largest distance from a triangle to the true surface, mm (default: 0.1 % of each "
                 "product's bounding-box diagonal)")
      ->check(positive("length in mm"));
}

std::size_t parse_size(const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    BP_FAIL(usage, "not a size: '" << text << "' (e.g. 512M, 4G)");
  }
  std::string unit = text.substr(used);
  for (auto& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();
  if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();
  double scale = 1;
  if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1024.0 * 1024;
  else if (unit == "G") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T") scale = 1024.0 * 1024 * 1024 * 1024;
  else BP_CHECK(unit.empty() || unit == "B", usage, "unknown size unit in '" << text << "' (use K, M, G, T)");
  BP_CHECK(std::isfinite(value) && value > 0, usage, "size must be positive: '" << text << "'");
  return static_cast<std::size_t>(value * scale);
}

CLI::Validator positive(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || value <= 0)
          return "must be a positive " + what + " (got '" + text + "')";
        return "";
      },
      "> 0");
}

void add_voxel_options(CLI::App& app, VoxelOptions& options) {
  app.add_option("--resolution,-r", options.resolution,
                 "voxel edge in model units (default: bounding-box diagonal / 256, finer if a part is thinner than 2 "
                 "voxels, unless it is a speck far below the assembly's scale)")
      ->check(positive("length in model units"));
  app.add_option_function<std::string>(
         "--memory-budget", [&options](const std::string& s) { options.memory_budget = parse_size(s); },
         "refuse to voxelise beyond this much memory (default: half the RAM), e.g. 2G")
      ->type_name("SIZE");
  app.add_option("--slender-cells", options.slender_cells,
                 "rays cross parts whose mean cross-section is under N x N voxels (screws, pins) on their meshes, "
                 "not on the voxels (default 3; 0: every ray on the voxels)")
      ->check(CLI::NonNegativeNumber);
}

namespace {

void print_finding(const char* label, const Finding& f) {
  ProgressPrinter::make_room();
  std::cerr << "blockplan: " << label << ": ";
  if (!f.file.empty()) std::cerr << f.file << ": ";
  if (!f.part.empty()) std::cerr << "part '" << f.part << "': ";
  std::cerr << f.message << "\n";
}

WarningDisplay warning_display = WarningDisplay::summary;

/// "17 warnings while loading (overlap 15, name 1, units 1)": kinds by count, most first.
void print_warning_summary(const std::vector<Warning>& warnings, const char* during) {
  std::map<std::string, std::size_t> counts;
  for (const Warning& w : warnings) ++counts[w.kind.empty() ? "other" : w.kind];
  std::vector<std::pair<std::string, std::size_t>> kinds(counts.begin(), counts.end());
  std::stable_sort(kinds.begin(), kinds.end(), [](const auto& p, const auto& q) { return p.second > q.second; });
  ProgressPrinter::make_room();
  std::cerr << "blockplan: " << warnings.size() << (warnings.size() == 1 ? " warning" : " warnings") << " while "
            << during << " (";
  for (std::size_t k = 0; k < kinds.size(); ++k)
    std::cerr << (k ? ", " : "") << kinds[k].first << " " << kinds[k].second;
  std::cerr << "): --verbose prints " << (warnings.size() == 1 ? "it" : "them");
  // what loading found, info lists too
  if (std::string(during) == "loading") std::cerr << ", `blockplan info ASSEMBLY` lists them";
  std::cerr << "\n";
}

/// Every warning, the first few of a long list.
void print_every_warning(const std::vector<Warning>& warnings) {
  // a large assembly can repeat one warning for thousands of parts: show the first few
  constexpr std::size_t kShown = 10;
  for (std::size_t k = 0; k < warnings.size() && k < kShown; ++k) print_finding("warning", warnings[k]);
  if (warnings.size() > kShown)
    std::cerr << "blockplan: warning: " << warnings.size() - kShown
              << " more warnings not shown (`blockplan info --json` lists every validation warning)\n";
}

}  // namespace

void set_warning_display(WarningDisplay display) { warning_display = display; }

void print_warnings(const std::vector<Warning>& warnings, const char* during) {
  if (warning_display == WarningDisplay::none || warnings.empty()) return;
  if (warning_display == WarningDisplay::full) return print_every_warning(warnings);
  // a gravity hint asks the user to act: in full; the rest counted
  std::vector<Warning> rest;
  for (const Warning& w : warnings)
    if (w.kind == "gravity") print_finding("warning", w);
    else rest.push_back(w);
  if (!rest.empty()) print_warning_summary(rest, during);
}

namespace {

/// --gravity auto (the assembly's own gravity unless it rests poorly there, else most_stable_rest),
/// or, where no --gravity was given, a warning when the own gravity gives it a poor base and another
/// axis a broad one (a Y-up export read as Z-up).
void settle_gravity(Assembly& assembly, const LoadOptions& options) {
  // a gravity given on the command line is the user's word: nothing to guess, nothing to warn of
  if (!assembly.faults.empty() || assembly.parts.empty() || options.gravity) return;
  const double tolerance = default_contact_tolerance(assembly);
  const std::vector<AxisRest> rests = axis_rests(assembly, tolerance);
  if (options.gravity_auto) {
    // the assembly's own gravity where it stands on a broad enough base, else the best axis
    const AxisRest own = own_rest(assembly, tolerance);
    const AxisRest& best = poor_rest(own) ? most_stable_rest(rests) : own;
    assembly.gravity = best.gravity;
    assembly.gravity_chosen = rest_text(best);
    return;
  }
  const std::string hint = gravity_hint(assembly, rests, tolerance);
  // first: a repaired export can carry a hundred repair warnings, of which only the first are shown
  if (!hint.empty())
    assembly.warnings.insert(assembly.warnings.begin(), {assembly.source.string(), "", "gravity", hint, {}});
}

}  // namespace

Assembly load_with_faults(const std::string& path, LoadOptions options) {
  options.keep_going = true;
  Assembly assembly = load_assembly(path, options);
  settle_gravity(assembly, options);
  print_warnings(assembly.warnings);
  return assembly;
}

void refuse_faults(const Assembly& assembly) {
  if (assembly.faults.empty()) return;
  // every fault on a line of its own; the last one leaves through main's error line and exit code
  for (std::size_t k = 0; k + 1 < assembly.faults.size(); ++k)
    print_finding(category_name(ErrorCategory::input), assembly.faults[k]);
  const Finding& last = assembly.faults.back();
  throw Error(ErrorCategory::input, last.message, last.file, last.part);
}

PlanTree read_plan_tree_of(const std::string& plan, const Assembly& assembly) {
  PlanTree tree = read_plan_tree(plan);
  BP_CHECK(tree.assembly.empty() || tree.assembly == assembly.name, input,
           plan << ": the plan is for assembly '" << tree.assembly << "', not '" << assembly.name << "'");
  return tree;
}

Assembly load_for_cli(const std::string& path, const LoadOptions& options) {
  Assembly assembly = load_with_faults(path, options);
  refuse_faults(assembly);
  return assembly;
}

Assembly load_for_cli(const std::string& path, const LoadOptions& options, ProgressPrinter& progress) {
  progress.report({"loading"});
  return load_for_cli(path, options);
}

std::string joined_note(const std::string& plan) {
  const std::vector<JoinedUnit> units = read_plan_joined(plan);
  if (units.empty()) return {};
  std::string names;
  for (std::size_t k = 0; k < units.size() && k < 3; ++k)
    names += (k ? ", '" : "'") + units[k].name + "' (" + std::to_string(units[k].parts.size()) + " parts)";
  if (units.size() > 3) names += ", … " + std::to_string(units.size() - 3) + " more";
  return std::to_string(units.size()) + (units.size() == 1 ? " unit" : " units") +
         " the planner joined (nothing separates its parts) " + (units.size() == 1 ? "is" : "are") +
         " one part here: " + names;
}

Assembly load_for_plan(const std::string& path, const std::string& plan, LoadOptions options,
                       ProgressPrinter& progress) {
  progress.report({"loading"});
  const std::vector<RigidGroup> groups = read_plan_rigid_groups(plan);
  options.rigid.insert(options.rigid.end(), groups.begin(), groups.end());
  Assembly assembly = load_for_cli(path, options);
  if (const std::string note = joined_note(plan); !note.empty() && warning_display != WarningDisplay::none) {
    ProgressPrinter::make_room();
    std::cerr << "blockplan: note: " << note << "\n";
  }
  return assembly;
}

}  // namespace blockplan::cli
