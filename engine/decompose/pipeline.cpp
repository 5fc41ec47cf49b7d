#include "blockplan/pipeline.hpp"

#include "blockplan/contact.hpp"
#include "blockplan/voxel.hpp"
#include "elapsed.hpp"

namespace blockplan {

using detail::Clock;
using detail::since;

EngineSetup::EngineSetup() = default;
EngineSetup::EngineSetup(EngineSetup&&) noexcept = default;
EngineSetup& EngineSetup::operator=(EngineSetup&&) noexcept = default;
EngineSetup::~EngineSetup() = default;

EngineSetup make_engine(const Assembly& assembly, EngineKind kind, const VoxelOptions& options, bool confirm) {
  EngineSetup setup;
  setup.kind = kind;
  if (kind == EngineKind::voxel) {
    VoxelOptions voxel = options;
    voxel.octrees = false;  // the engine reads the label grid alone
    voxel.keep_keys = false;
    setup.scene = std::make_unique<VoxelScene>(voxelize(assembly, voxel));
    if (confirm) {
      // first, so that the voxel engine traces its rays from slender parts through it
      setup.exact = make_exact_engine(assembly);
      setup.voxel = make_voxel_engine(*setup.scene, assembly, setup.exact.get());
      setup.tally = std::make_unique<SweepTally>();
      setup.engine = make_confirmed_engine(*setup.voxel, *setup.exact, setup.tally.get());
    } else {
      setup.engine = make_voxel_engine(*setup.scene, assembly);
    }
  } else {
    setup.engine = make_exact_engine(assembly);
  }
  return setup;
}

Plan plan_assembly(const Assembly& assembly, const PlanOptions& options, const EngineOptions& engine_options) {
  const auto start = Clock::now();
  const auto report = [&options](const ProgressEvent& event) {
    if (options.progress) options.progress(event);
  };
  const std::size_t n = assembly.parts.size();
  ContactOptions contact;
  if (options.progress) {
    report({"contacts"});
    contact.progress = [&report](std::size_t done, std::size_t total) { report({"contacts", done, total, "pairs"}); };
  }
  const LiaisonGraph graph = find_contacts(assembly, contact);
  const double contacts = since(start);
  const auto engine_start = Clock::now();
  VoxelOptions voxel = engine_options.voxel;
  if (options.progress && engine_options.kind == EngineKind::voxel) {
    report({"voxels", 0, n, "parts"});
    voxel.progress = [&report](std::size_t done, std::size_t total) { report({"voxels", done, total, "parts"}); };
  } else {
    report({engine_options.kind == EngineKind::voxel ? "voxels" : "exact engine"});
  }
  const EngineSetup setup = make_engine(assembly, engine_options.kind, voxel, engine_options.confirm_exact);
  const double engine = since(engine_start);
  Plan plan = plan_blocking_reduction(assembly, graph, *setup.engine, options);
  if (setup.scene) {
    for (std::size_t p = 0; p < setup.scene->slender.size(); ++p)
      if (setup.scene->slender[p]) plan.slender.push_back(p);
    // the parts the voxels do not see; volume errors are the approximation's, which confirmation covers
    for (const Finding& w : setup.scene->warnings)
      if (w.kind == "speck" || w.kind == "thin") plan.warnings.push_back(w);
  }
  if (setup.tally) plan.sweeps = setup.tally->counts();
  plan.timings.contacts = contacts;
  plan.timings.engine = engine;
  plan.timings.total = since(start);
  return plan;
}

}  // namespace blockplan
