#include <omp.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <iostream>

#include "blockplan/error.hpp"
#include "command.hpp"

namespace blockplan::cli {

void add_assembly_argument(CLI::App& app, std::string& path) {
  app.add_option("ASSEMBLY", path, "assembly.json, a directory holding one, or a directory of meshes")->required();
}

void add_engine_option(CLI::App& app, std::string& engine) {
  app.add_option("--engine", engine, "voxel (octree approximation, default) or exact (meshes)")
      ->check(CLI::IsMember({"voxel", "exact"}));
}

void add_thread_options(CLI::App& app, ThreadOptions& options) {
  app.add_option("--threads", options.threads, "OpenMP threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
}

void apply_threads(const ThreadOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
}

void add_load_options(CLI::App& app, LoadOptions& options) {
  app.add_option("--overlap-tolerance", options.overlap_tolerance,
                 "largest common volume two parts may share, as a fraction of the smaller part")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag_callback("--no-overlap-check", [&options] { options.check_overlaps = false; },
                        "skip the overlap check");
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

void add_voxel_options(CLI::App& app, VoxelOptions& options) {
  app.add_option("--resolution,-r", options.resolution,
                 "voxel edge in model units (default: bounding-box diagonal / 256, finer if a part is thinner than 2 voxels)")
      ->check(CLI::PositiveNumber);
  app.add_option_function<std::string>(
         "--memory-budget", [&options](const std::string& s) { options.memory_budget = parse_size(s); },
         "refuse to voxelise beyond this much memory (default: half the RAM), e.g. 2G")
      ->type_name("SIZE");
}

void print_warnings(const std::vector<Warning>& warnings) {
  // a large assembly can repeat one warning for thousands of parts: show the first few
  constexpr std::size_t kShown = 10;
  for (std::size_t k = 0; k < warnings.size() && k < kShown; ++k) {
    const Warning& w = warnings[k];
    std::cerr << "blockplan: warning: ";
    if (!w.file.empty()) std::cerr << w.file << ": ";
    if (!w.part.empty()) std::cerr << "part '" << w.part << "': ";
    std::cerr << w.message << "\n";
  }
  if (warnings.size() > kShown)
    std::cerr << "blockplan: warning: " << warnings.size() - kShown
              << " more warnings not shown (`blockplan info --json` lists every validation warning)\n";
}

Assembly load_for_cli(const std::string& path, const LoadOptions& options) {
  Assembly assembly = load_assembly(path, options);
  print_warnings(assembly.warnings);
  return assembly;
}

std::function<void(std::size_t, std::size_t)> progress_line(const std::string& label) {
  if (!isatty(STDERR_FILENO)) return {};
  return [label](std::size_t done, std::size_t total) {
    std::cerr << "\r" << label << " " << done << "/" << total << (done == total ? "\n" : "") << std::flush;
  };
}

}  // namespace blockplan::cli
