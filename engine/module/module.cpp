#include "module.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

namespace blockplan::detail {
namespace fs = std::filesystem;
namespace {

/// Where modules are looked for, in order (see module_table): the build tree's folder only for an
/// executable the build tree holds, so that an installed blockplan never loads the modules of a
/// newer build (their tables may differ); both where the executable's path is unknown.
std::vector<fs::path> module_dirs() {
  std::vector<fs::path> dirs;
  if (const char* dir = std::getenv("BLOCKPLAN_MODULE_DIR"); dir && *dir) dirs.emplace_back(dir);
  std::error_code ec;
  const std::string exe = fs::read_symlink("/proc/self/exe", ec).string();
  const bool built_here = exe.rfind(std::string(BLOCKPLAN_BUILD_ROOT) + "/", 0) == 0;
  if (ec || built_here) dirs.emplace_back(BLOCKPLAN_BUILD_MODULE_DIR);
  if (ec || !built_here) dirs.emplace_back(BLOCKPLAN_INSTALL_MODULE_DIR);
  return dirs;
}

/// The entry point's name: blockplan_<name>_module, dashes as underscores.
std::string entry_point(const std::string& name) {
  std::string symbol = "blockplan_" + name + "_module";
  std::replace(symbol.begin(), symbol.end(), '-', '_');
  return symbol;
}

const void* load(const std::string& name) {
  const std::string file = "libblockplan-" + name + ".so";
  std::string looked;
  for (const fs::path& dir : module_dirs()) {
    const fs::path path = dir / file;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      looked += (looked.empty() ? "" : ", ") + dir.string();
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    BP_CHECK(handle, internal, "cannot load blockplan's module " << path.string() << ": " << dlerror());
    using Entry = const void* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, entry_point(name).c_str()));
    BP_CHECK(entry, internal, "blockplan's module " << path.string() << " has no " << entry_point(name));
    return entry();
  }
  BP_FAIL(internal, "blockplan's module "
                        << file << " is missing (looked in " << looked
                        << "): the installation is incomplete; set BLOCKPLAN_MODULE_DIR to its folder");
}

}  // namespace

void rethrow(const ModuleFault& fault) {
  switch (fault.kind) {
    case ModuleFault::Kind::none:
      return;
    case ModuleFault::Kind::error:
      throw Error(fault.category, fault.message, fault.file, fault.part);
    case ModuleFault::Kind::out_of_memory:
      throw std::bad_alloc();
    case ModuleFault::Kind::other:
      break;
  }
  throw Error(ErrorCategory::internal, fault.message);
}

const void* module_table(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, const void*> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto it = tables.find(name);
  if (it != tables.end()) return it->second;
  const void* table = load(name);
  tables.emplace(name, table);
  return table;
}

}  // namespace blockplan::detail
