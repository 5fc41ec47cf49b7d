// blockplan: one executable, one subcommand per job (apps/cli/*.cpp).
#include <iostream>
#include <sstream>

#include "blockplan/error.hpp"
#include "cli/command.hpp"
#include "cli/examples.hpp"

int main(int argc, char** argv) {
  using namespace blockplan;
  CLI::App root{"blockplan: assembly planning by subassembly decomposition (Watson & Hermans 2019)"};
  root.require_subcommand(1);
  root.set_version_flag("--version", std::string("blockplan ") + BLOCKPLAN_VERSION);
  cli::Commands commands;
  cli::add_info_command(root, commands);
  cli::add_voxelize_command(root, commands);
  cli::add_generate_command(root, commands);
  cli::add_contacts_command(root, commands);
  cli::add_dig_command(root, commands);
  cli::add_removable_command(root, commands);
  cli::add_plan_command(root, commands);
  cli::add_verify_command(root, commands);
  cli::add_simulate_command(root, commands);
  cli::add_compare_command(root, commands);
  cli::add_study_command(root, commands);
  cli::add_render_commands(root, commands);
  cli::add_animate_commands(root, commands);
  cli::add_init_command(root, commands);
  cli::add_examples(root);
  try {
    try {
      root.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return root.exit(e);  // --help, --version
      // one line, prefixed like every other error
      std::cerr << "blockplan: " << category_name(ErrorCategory::usage) << ": " << e.what()
                << " (blockplan COMMAND --help lists the options)\n";
      return exit_code(ErrorCategory::usage);
    }
    for (const auto& command : commands)
      if (command.app->parsed()) return command.run();
  } catch (const Error& e) {
    // one line per fault (a StuckError names each stuck unit on a line of its own)
    std::istringstream lines(e.what());
    for (std::string line; std::getline(lines, line);)
      std::cerr << "blockplan: " << category_name(e.category()) << ": " << line << "\n";
    return exit_code(e.category());
  } catch (const std::bad_alloc&) {
    std::cerr << "blockplan: " << category_name(ErrorCategory::limit)
              << ": out of memory; try a coarser --resolution or a smaller --memory-budget\n";
    return exit_code(ErrorCategory::limit);
  } catch (const std::exception& e) {
    std::cerr << "blockplan: " << category_name(ErrorCategory::internal) << ": " << e.what() << "\n";
    return exit_code(ErrorCategory::internal);
  }
  return exit_code(ErrorCategory::usage);
}
