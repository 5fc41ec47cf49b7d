// Examples at the end of each command's --help (examples.cpp).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace blockplan::cli {

struct CommandExamples {
  std::string command;
  std::vector<std::string> examples;  ///< command lines, each maybe followed by a note in parentheses
};

const std::vector<CommandExamples>& command_examples();
/// Sets every command's --help footer from command_examples().
void add_examples(CLI::App& root);

}  // namespace blockplan::cli
