// Internal: what the STEP module (libblockplan-step.so, step_translate.cpp) offers; loaded by
// read_step on first use (engine/module/module.hpp), so that OpenCASCADE's 66 shared objects are
// mapped only by a process that reads STEP.
#pragma once

#include <filesystem>

#include "blockplan/step_read.hpp"
#include "module.hpp"

namespace blockplan::detail {

struct StepModule {
  /// The file's instance tree and solids as OpenCASCADE reads and tessellates them: read_step less
  /// its checks of the file and the options, its isolation and the parts' names.
  ModuleFault (*translate)(const std::filesystem::path& path, const StepReadOptions& options, StepModel& model);
};

}  // namespace blockplan::detail
