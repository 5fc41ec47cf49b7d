// libFuzzer target: the whole pipeline on the random small assembly the input's bytes describe
// (random_assembly.hpp: each byte one choice of shape, size, arrangement or pose), checked against
// the invariants of pipeline_check.hpp — a plan that verify rejects, a refusal that names no cause,
// engines or thread counts that disagree, an internal error or any other exception. A violation is
// printed with the assembly's description and aborts, so libFuzzer keeps the input as a crash.
// Assemblies whose default voxel grid exceeds kMaxVoxels are only loaded: under the sanitizers they
// cost seconds each (the voxel sweeps), and the property test plans them natively.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "../pipeline_check.hpp"

constexpr std::size_t kMaxVoxels = std::size_t{1} << 18;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const blockplan::RandomAssembly r = blockplan::random_assembly(data, size);
  const test::PipelineOutcome o = test::check_pipeline(r, 2, kMaxVoxels);
  if (o.ok()) return 0;
  std::fprintf(stderr, "%s\n", r.assembly.description.c_str());
  for (const std::string& v : o.violations) std::fprintf(stderr, "  %s\n", v.c_str());
  std::abort();
}
