// libFuzzer target: STEP files through OpenCASCADE, read the way blockplan reads them (in a child
// process, StepReadOptions::isolate), then tessellated parts checked as the loader checks them. Any
// blockplan::Error is a correct answer; anything else (a crash of this process, a sanitizer report
// here, another exception, a leak) is a finding. OpenCASCADE's own crashes on damaged entities end
// the child, which is the point: they must come back as Error(input).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "blockplan/error.hpp"
#include "blockplan/step_read.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path file = [] {
    const fs::path d = fs::temp_directory_path() / ("blockplan-fuzz-step-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d / "model.stp";
  }();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    blockplan::StepReadOptions options;
    options.time_limit_s = 20;  // a damaged file may send OpenCASCADE round a loop
    const blockplan::StepModel model = blockplan::read_step(file, options);
    // what came back through the pipe is whole: every triangle indexes its own part's vertices
    for (const blockplan::StepPart& part : model.parts)
      if (part.mesh.triangles.size() > 0 &&
          (part.mesh.triangles.maxCoeff() >= part.mesh.vertices.rows() || part.mesh.triangles.minCoeff() < 0))
        __builtin_trap();
  } catch (const blockplan::Error&) {
  }
  return 0;
}
