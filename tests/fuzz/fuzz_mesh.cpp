// libFuzzer target: mesh loading and repair (binary and ASCII STL, OBJ, PLY), and the overlap check
// and interference classification of the mesh against a shifted copy of itself. The first byte picks
// the file extension (byte % 3) and the shift (byte / 3), the rest is the file. Any blockplan::Error is a correct
// answer; anything else (a crash, a sanitizer report, another exception, a leak) is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "blockplan/assembly.hpp"
#include "blockplan/error.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/primitives.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kinds[] = {".stl", ".obj", ".ply"};
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("blockplan-fuzz-mesh-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  const fs::path file = dir / (std::string("part") + kinds[data[0] % 3]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    // loading, then what the loader does with every part: repair and validate
    blockplan::Part part;
    part.name = "part";
    part.mesh_file = file;
    part.mesh = blockplan::read_mesh(file);
    blockplan::Assembly a;
    a.name = "fuzz";
    // A second part, the same mesh shifted along x by a fraction of its size (from the first byte), so
    // that the overlap check and the interference classification see every degree of overlap.
    blockplan::Part shifted = part;
    shifted.name = "shifted";
    if (shifted.mesh.vertex_count() > 0 && shifted.mesh.vertices.allFinite()) {
      const double width = shifted.mesh.vertices.col(0).maxCoeff() - shifted.mesh.vertices.col(0).minCoeff();
      shifted.mesh.vertices.col(0).array() += width * (data[0] / 3) / 85.0;
    }
    a.parts.push_back(std::move(part));
    a.parts.push_back(std::move(shifted));
    blockplan::LoadOptions options;
    options.keep_going = true;  // every fault collected, the classification reached past them
    blockplan::validate_assembly(a, options);
  } catch (const blockplan::Error&) {
  }
  return 0;
}
