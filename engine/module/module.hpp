// Internal: the modules that hold the heavy libraries, loaded when first used: OpenCASCADE (the
// STEP reader), PCL's mesh writers and PCL's visualizer with VTK (pictures). Linked into every
// executable, those libraries (157 shared objects) made each start of blockplan cost 145 ms of
// dynamic linking, `--version` included; a command that needs none of them now starts in a tenth of
// that.
//
// A module is a shared object, libblockplan-<name>.so, with one C entry point,
// blockplan_<name>_module(), that returns a table of function pointers (the struct is declared in
// the stage's header beside the code that calls it). Its functions take and return our types by
// reference (a module is built from this tree, with the same compiler and flags) and let no
// exception out: an Error comes back as a ModuleFault and is thrown again on this side.
#pragma once

#include <new>
#include <string>

#include "blockplan/error.hpp"

namespace blockplan::detail {

/// What a module's function hands back instead of throwing.
struct ModuleFault {
  enum class Kind { none, error, out_of_memory, other };
  Kind kind = Kind::none;
  ErrorCategory category = ErrorCategory::internal;
  std::string message, file, part;
};

/// f(), its exception (if any) as a fault: the body of every function a module exports.
template <class F>
ModuleFault guarded(F&& f) noexcept {
  try {
    f();
    return {};
  } catch (const Error& e) {
    return {ModuleFault::Kind::error, e.category(), e.message(), e.file(), e.part()};
  } catch (const std::bad_alloc&) {
    return {ModuleFault::Kind::out_of_memory, ErrorCategory::limit, {}, {}, {}};
  } catch (const std::exception& e) {
    return {ModuleFault::Kind::other, ErrorCategory::internal, e.what(), {}, {}};
  } catch (...) {
    return {ModuleFault::Kind::other, ErrorCategory::internal, "an exception of unknown type", {}, {}};
  }
}

/// Throws again what a module's function caught, if it caught anything.
void rethrow(const ModuleFault& fault);

/// The function table of module `name` ("step", "mesh-writer", "render"), loading the module on
/// first use: from $BLOCKPLAN_MODULE_DIR when set, else the build tree's for an executable in the
/// build tree, else the installed library folder (<libdir>/blockplan). Throws Error(internal)
/// naming where it looked when the module is missing or does not load. Loaded modules stay
/// loaded: a process's libraries are the process's, like the ones linked at start.
const void* module_table(const std::string& name);

/// module_table(name) as the stage's table type.
template <class Table>
const Table& module(const std::string& name) {
  return *static_cast<const Table*>(module_table(name));
}

}  // namespace blockplan::detail

/// Defines the entry point of module NAME (an identifier: step, mesh_writer, render) returning
/// TABLE, a static table of its functions. Only this symbol is exported from a module.
#define BLOCKPLAN_MODULE(NAME, TABLE) \
  extern "C" __attribute__((visibility("default"))) const void* blockplan_##NAME##_module() { return &(TABLE); }
