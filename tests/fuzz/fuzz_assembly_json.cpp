// libFuzzer target: assembly.json parsing and validation. Each input becomes an assembly.json beside
// a meshes/ folder holding two small valid parts, so inputs that name them get past the parser into
// the loader. Any blockplan::Error is a correct answer; anything else (a crash, a sanitizer report,
// another exception, a leak) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "blockplan/assembly.hpp"
#include "blockplan/error.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/primitives.hpp"

namespace fs = std::filesystem;

namespace {
const fs::path& workdir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("blockplan-fuzz-json-" + std::to_string(getpid()));
    fs::create_directories(d / "meshes");
    blockplan::write_mesh(d / "meshes" / "plate.stl", blockplan::make_box({0, 0, 0}, {40, 40, 5}));
    blockplan::write_mesh(d / "meshes" / "block.stl", blockplan::make_box({10, 10, 5}, {30, 30, 15}));
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path file = workdir() / "assembly.json";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    blockplan::LoadOptions options;
    (void)blockplan::load_assembly(file, options);
  } catch (const blockplan::Error&) {
  }
  return 0;
}
