// The CLI's shared pieces: how a subcommand registers, the option groups several subcommands share,
// and how diagnostics reach the terminal.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/report.hpp"
#include "blockplan/voxel_options.hpp"

namespace blockplan::cli {

class ProgressPrinter;  // progress.hpp

/// A subcommand: its CLI11 parser and what runs when it was chosen (returns the exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};
using Commands = std::vector<Command>;

void add_info_command(CLI::App& root, Commands& commands);
void add_voxelize_command(CLI::App& root, Commands& commands);
void add_generate_command(CLI::App& root, Commands& commands);
void add_contacts_command(CLI::App& root, Commands& commands);
void add_dig_command(CLI::App& root, Commands& commands);
void add_removable_command(CLI::App& root, Commands& commands);
void add_plan_command(CLI::App& root, Commands& commands);
void add_verify_command(CLI::App& root, Commands& commands);
void add_simulate_command(CLI::App& root, Commands& commands);
void add_compare_command(CLI::App& root, Commands& commands);
void add_study_command(CLI::App& root, Commands& commands);
void add_render_commands(CLI::App& root, Commands& commands);   // render, render-cone
void add_animate_commands(CLI::App& root, Commands& commands);  // export (glTF), view (HTML)
void add_init_command(CLI::App& root, Commands& commands);

/// The ASSEMBLY positional every subcommand that reads an assembly takes.
void add_assembly_argument(CLI::App& app, std::string& path);

/// --engine voxel|exact (voxel by default).
void add_engine_option(CLI::App& app, std::string& engine);
/// --stability given|strict (RemovalOptions::stability).
void add_stability_option(CLI::App& app, RemovalOptions& options);

/// --threads N (0: OpenMP's default). Applied by apply_threads() before the work starts.
struct ThreadOptions {
  int threads = 0;
};
void add_thread_options(CLI::App& app, ThreadOptions& options);
void apply_threads(const ThreadOptions& options);

/// --rigid NAME=PART,PART,... (repeatable) into `groups`; `what` says what the groups are for.
void add_rigid_option(CLI::App& app, std::vector<RigidGroup>& groups, const std::string& what);

/// --overlap-tolerance F, --no-overlap-check, --interference fastened|error, --units U, --gravity X,Y,Z,
/// --rigid NAME=PARTS (repeatable), --deflection D.
void add_load_options(CLI::App& app, LoadOptions& options);

/// --resolution R, --memory-budget SIZE (e.g. 512M, 4G).
void add_voxel_options(CLI::App& app, VoxelOptions& options);

/// What every command that loads an assembly ends with: the loading, thread and report options
/// (progress.hpp's add_report_options), and the command registered to run `run(*options)` when it
/// is chosen. `Options` has members load, threads and report.
template <class Options, class Run>
void finish_command(CLI::App& app, Commands& commands, const std::shared_ptr<Options>& options, Run run) {
  add_load_options(app, options->load);
  add_thread_options(app, options->threads);
  add_report_options(app, options->report);
  commands.push_back({&app, [options, run] { return run(*options); }});
}

/// Parses a byte count with an optional K/M/G/T suffix (powers of 1024; "B"/"iB" accepted).
std::size_t parse_size(const std::string& text);

/// A check for an option that takes a positive number: "must be a positive WHAT (got '-1')", in
/// place of CLI11's range message (which prints the largest double in 309 digits).
CLI::Validator positive(const std::string& what);

/// Loads the assembly and prints its warnings on stderr; every fault of every part is printed, one
/// line each, and the command fails with exit 3 (input).
Assembly load_for_cli(const std::string& path, const LoadOptions& options);
/// The same, reporting the stage on `progress`.
Assembly load_for_cli(const std::string& path, const LoadOptions& options, ProgressPrinter& progress);
/// The same for an assembly a plan was made for: the plan's rigid groups are joined too, so that a
/// plan made with --rigid is replayed without repeating it.
Assembly load_for_plan(const std::string& path, const std::string& plan, LoadOptions options,
                       ProgressPrinter& progress);
/// What the plan.json `plan` joined ("1 unit the planner joined … is one part here: 'box+cube' (2
/// parts)"), empty when it joined nothing. load_for_plan prints it on stderr, as a note.
std::string joined_note(const std::string& plan);
/// The same, but the faults are left in Assembly::faults for the caller to show (info) before
/// refuse_faults() ends the command.
Assembly load_with_faults(const std::string& path, LoadOptions options);
void refuse_faults(const Assembly& assembly);
/// The tree of plan.json `plan`, which must be a plan of `assembly` (Error(input) naming the plan
/// otherwise; a plan that names no assembly is taken).
PlanTree read_plan_tree_of(const std::string& plan, const Assembly& assembly);
/// "x,y,z" as a vector; Error(usage) naming `option` otherwise.
Eigen::Vector3d parse_vector(const std::string& text, const char* option);
/// "NxM" (or "NXM") as its two integers; nothing for any other text. Each option says its own
/// ranges and message (--size, --grid).
std::optional<std::pair<int, int>> read_dimensions(const std::string& text);
/// --grid ROWSxCOLUMNS, each 1..1000; Error(usage) otherwise.
std::pair<int, int> parse_grid(const std::string& text);
/// How print_warnings shows a run's warnings: one summary line with their count by kind (the
/// default; a gravity hint, which asks the user to act, in full beside it), every one (--verbose,
/// and `info`, whose job they are), or none (--quiet). One run, one reader: process-wide, like a
/// log level.
enum class WarningDisplay { summary, full, none };
void set_warning_display(WarningDisplay display);
/// `during` says when they arose ("loading", "planning") in the summary line.
void print_warnings(const std::vector<Warning>& warnings, const char* during = "loading");

}  // namespace blockplan::cli
