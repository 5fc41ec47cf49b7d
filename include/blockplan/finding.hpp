// What validation found about an input: a repair it made (a warning) or a fault that refuses it.
// One record serves the text messages and `info --json`.
#pragma once

#include <map>
#include <string>

namespace blockplan {

struct Finding {
  std::string file;     ///< the file it concerns; empty when none
  std::string part;     ///< the part it concerns; empty for the whole assembly
  std::string kind;     ///< a stable identifier, e.g. "weld", "hole-filled", "open-mesh", "overlap", "joint"
  std::string message;  ///< one line for a person
  std::map<std::string, double> numbers;  ///< the figures behind the message, by name (model units)
};

}  // namespace blockplan
