// Internal: reading STEP in a child process (StepReadOptions::isolate). OpenCASCADE's readers trust
// the file: a damaged entity can leave a handle null that the translator then dereferences, and no
// exception handler catches a segmentation fault. A child that crashes, hangs or runs out of
// memory takes only itself down; the parent reports it as the file's error.
#pragma once

#include <filesystem>
#include <string>

#include "blockplan/step_read.hpp"

namespace blockplan::detail {

/// read_step with `isolate` off, run in a child process: its model, or its Error, passed back
/// through a pipe; Error(input) naming what happened when the child dies (signal, time, memory).
StepModel read_step_isolated(const std::filesystem::path& path, StepReadOptions options);

/// The model as bytes and back (the pipe's format; any platform's own, never stored).
std::string serialize(const StepModel& model);
StepModel deserialize(const std::string& bytes);

}  // namespace blockplan::detail
