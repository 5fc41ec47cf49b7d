#include "blockplan/pipeline.hpp"

#include <algorithm>

#include "blockplan/contact.hpp"
#include "blockplan/contact_memo.hpp"
#include "blockplan/sweep_memo.hpp"
#include "blockplan/voxel.hpp"
#include "elapsed.hpp"
#include "removal_cache.hpp"
#include "repeated_pairs.hpp"
#include "stuck_cores.hpp"

namespace blockplan {

using detail::Clock;
using detail::since;

EngineSetup::EngineSetup() = default;
EngineSetup::EngineSetup(EngineSetup&&) noexcept = default;
EngineSetup& EngineSetup::operator=(EngineSetup&&) noexcept = default;
EngineSetup::~EngineSetup() = default;

namespace {

/// setup.exact and setup.copies over it (counting into setup.copied), with the parts' shapes found
/// once for both.
void exact_and_copies(const Assembly& assembly, EngineSetup& setup) {
  std::vector<std::size_t> shape = detail::same_shape_as(assembly);
  setup.exact = make_exact_engine(assembly, shape);
  setup.copied = std::make_unique<std::atomic<std::size_t>>(0);
  setup.copies = make_copies_engine(*setup.exact, assembly, std::move(shape), setup.copied.get());
}

}  // namespace

EngineSetup make_engine(const Assembly& assembly, EngineKind kind, const VoxelOptions& options, bool confirm,
                        ConfirmOptions confirm_options) {
  EngineSetup setup;
  setup.kind = kind;
  if (kind == EngineKind::voxel) {
    VoxelOptions voxel = options;
    voxel.octrees = false;  // the engine reads the label grid alone
    voxel.keep_keys = false;
    setup.scene = std::make_unique<VoxelScene>(voxelize(assembly, voxel));
    for (std::size_t p = 0; p < setup.scene->slender.size(); ++p)
      if (setup.scene->slender[p]) setup.slender.push_back(p);
    setup.unseen = setup.scene->unseen;
    setup.warnings = setup.scene->warnings;
    if (confirm) {
      // first, so that the voxel engine traces its rays from slender parts through it
      exact_and_copies(assembly, setup);
      setup.voxel = make_voxel_engine(*setup.scene, assembly, setup.exact.get());
      setup.tally = std::make_unique<SweepTally>();
      setup.engine = make_confirmed_engine(*setup.voxel, *setup.copies, setup.tally.get(), confirm_options);
    } else {
      setup.engine = make_voxel_engine(*setup.scene, assembly);
    }
  } else {
    exact_and_copies(assembly, setup);
    setup.engine = std::move(setup.copies);
  }
  return setup;
}

namespace {

/// Contacts, engine, planner: one plan of `assembly` as it is; the pairs `sampled` holds are not
/// sampled again, nor the sweeps `swept` answers, and what is found is added to them.
Plan plan_once(const Assembly& assembly, const PlanOptions& options, const EngineOptions& engine_options,
               ContactMemo& sampled, SweepMemo& swept) {
  const auto start = Clock::now();
  const auto report = [&options](const ProgressEvent& event) {
    if (options.progress) options.progress(event);
  };
  const std::size_t n = assembly.parts.size();
  ContactOptions contact;
  contact.memo = &sampled;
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
  const EngineSetup setup =
      make_engine(assembly, engine_options.kind, voxel, engine_options.confirm_exact, engine_options.confirm);
  const double engine = since(engine_start);
  Plan plan = plan_blocking_reduction(assembly, graph, *setup.engine, options, &swept);
  plan.slender = setup.slender;
  // the parts the voxels do not see; volume errors are the approximation's, which confirmation covers
  plan.warnings.insert(plan.warnings.end(), setup.unseen.begin(), setup.unseen.end());
  if (setup.tally) plan.sweeps = setup.tally->counts();
  if (setup.copied) plan.sweeps_of_copies = setup.copied->load();
  plan.timings.contacts = contacts;
  plan.timings.engine = engine;
  plan.timings.total = since(start);
  return plan;
}

/// The units joined so far, as parts of the given assembly, with what was found on each.
struct Joins {
  std::vector<std::vector<std::size_t>> units;  ///< sorted part indices of the given assembly
  std::vector<StuckCore> found;                 ///< why and evidence of each unit
  std::vector<std::string> names;

  /// Adds the cores of a plan of `joined` (this far joined from `given`): a core holding a unit
  /// found before takes it in.
  void add(const Assembly& given, const Assembly& joined, const std::vector<StuckCore>& cores) {
    // each part of the joined assembly as parts of the given one
    std::vector<std::vector<std::size_t>> given_parts(joined.parts.size());
    for (std::size_t p = 0; p < joined.parts.size(); ++p) {
      const auto unit = std::find(names.begin(), names.end(), joined.parts[p].name);
      if (unit != names.end()) given_parts[p] = units[static_cast<std::size_t>(unit - names.begin())];
      else given_parts[p] = {static_cast<std::size_t>(given.find_part(joined.parts[p].name))};
    }
    for (const StuckCore& core : cores) {
      std::vector<std::size_t> unit;
      for (std::size_t p : core.parts) {
        unit.insert(unit.end(), given_parts[p].begin(), given_parts[p].end());
        const auto before = std::find(names.begin(), names.end(), joined.parts[p].name);
        if (before == names.end()) continue;
        const std::size_t k = static_cast<std::size_t>(before - names.begin());
        units.erase(units.begin() + static_cast<std::ptrdiff_t>(k));
        found.erase(found.begin() + static_cast<std::ptrdiff_t>(k));
        names.erase(names.begin() + static_cast<std::ptrdiff_t>(k));
      }
      std::sort(unit.begin(), unit.end());
      names.push_back(detail::unit_name(given, unit, names));
      units.push_back(std::move(unit));
      found.push_back(core);
    }
  }

  std::vector<JoinedUnit> records(const Assembly& given) const {
    std::vector<JoinedUnit> out;
    for (std::size_t k = 0; k < units.size(); ++k)
      out.push_back({names[k], detail::loaded_names(given, units[k]), found[k].why, found[k].evidence});
    return out;
  }
};

/// For each part of `before`, its index in `after` if it is there as it was (the same name, the same
/// members: a part not joined, or a unit no later core took in), else −1.
std::vector<std::ptrdiff_t> kept_parts(const Assembly& before, const Assembly& after) {
  std::vector<std::ptrdiff_t> out(before.parts.size(), -1);
  for (std::size_t p = 0; p < before.parts.size(); ++p) {
    const int q = after.find_part(before.parts[p].name);
    if (q >= 0 && after.parts[static_cast<std::size_t>(q)].members == before.parts[p].members) out[p] = q;
  }
  return out;
}

}  // namespace

Plan plan_assembly(const Assembly& assembly, const PlanOptions& options, const EngineOptions& engine_options) {
  const auto start = Clock::now();
  Joins joins;
  std::shared_ptr<const Assembly> joined;
  // a round after a join samples again only the pairs with a joined unit, and sweeps again only
  // what meets one: the rest are as they were
  ContactMemo contacts;
  auto sweeps = std::make_unique<SweepMemo>(detail::kRememberedSweepBytes);
  for (std::size_t round = 0;; ++round) {
    const Assembly& planned = joined ? *joined : assembly;
    try {
      Plan plan = plan_once(planned, options, engine_options, contacts, *sweeps);
      plan.joined = joins.records(assembly);
      plan.assembly = joined;
      plan.timings.total = since(start);
      return plan;
    } catch (const StuckError& e) {
      // each round joins at least two parts into one, so the rounds end
      if (options.stuck == StuckRule::fail || options.paper_strict || round >= kJoinRoundsUpTo) throw;
      joins.add(assembly, planned, e.cores());
      auto next = std::make_shared<const Assembly>(join_parts(assembly, joins.units, joins.names));
      const std::vector<std::ptrdiff_t> kept = kept_parts(planned, *next);
      contacts = contacts.renumbered(kept);
      sweeps = sweeps->renumbered(kept);
      joined = std::move(next);
      if (options.progress)
        options.progress(
            {"planning", 0, 0, "", std::to_string(joins.units.size()) + " stuck units joined, planning again"});
    }
  }
}

Assembly join_stuck_cores(const Assembly& assembly, const std::vector<StuckCore>& cores) {
  std::vector<std::vector<std::size_t>> units;
  std::vector<std::string> names;
  for (const StuckCore& core : cores) {
    names.push_back(detail::unit_name(assembly, core.parts, names));
    units.push_back(core.parts);
  }
  return join_parts(assembly, units, names);
}

}  // namespace blockplan
