// The invariants every assembly must keep through the whole pipeline (load, contacts, both engines,
// the planner, verify), checked on random assemblies by the property test (test_pipeline.cpp) and the
// pipeline fuzz target (fuzz/fuzz_pipeline.cpp). Plain C++, no doctest, so both can use it.
//
// 1. Nothing but blockplan::Error escapes, and no Error is `internal` or `usage` (a bug, exit 70,
//    or a request the pipeline itself got wrong); planning at the defaults exceeds no limit.
// 2. A refusal of the load is `input` (exit 3) or `limit` (5), names the part, and happens only
//    where the generator made parts overlap.
// 3. Every plan replays under verify, step by step, with the exact engine, and its plan.json reads
//    back as the same steps.
// 4. Where nothing separates some parts, the plan joins them (StuckRule::join) and still verifies
//    on the assembly so joined; no joined unit comes apart: no connected set of it leaves the rest
//    of it by the exact engine, in any pose it rests in. Refused instead (StuckRule::fail), the
//    answer (exit 4) says why: a part is locked, blocked by a named part, or its removal would
//    leave a named piece unsupported.
// 5. The voxel and the exact engine agree on whether the assembly comes apart, and on what they join.
// 6. One thread and two give the same plan, to the last digit.
#pragma once

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/random_assembly.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/report.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/text.hpp"
#include "blockplan/verify.hpp"
#include "blockplan/voxel.hpp"

namespace test {

struct PipelineOutcome {
  std::string load = "ok";   ///< "ok" or the category of the refusal
  std::string voxel, exact;  ///< "planned" or the category of the refusal; empty if not loaded
  std::string message;       ///< the first refusal's message
  std::vector<std::string> violations;
  bool skipped = false;                              ///< loaded, but above the voxel limit asked for: not planned
  std::size_t held_steps = 0, reoriented_steps = 0;  ///< in the plans made, both engines
  /// steps the sampled sweep disputes and the penetration sweep finds free (Verdict::settled), "engine: step …";
  /// reported, not a violation
  std::vector<std::string> second_opinions;
  std::vector<std::string> joined;  ///< "engine: unit name" for each unit a plan joined
  bool ok() const { return violations.empty(); }
};

namespace detail {

/// plan.json without its timings, which differ between runs.
inline std::string plan_text_without_timings(const blockplan::Assembly& a, const blockplan::Plan& plan) {
  std::string text = blockplan::plan_json(a, plan);
  const auto at = text.find("\n  \"timings\": {");
  if (at != std::string::npos) text.erase(at, text.find("\n  }", at) + 4 - at);
  return text;
}

inline bool names_a_part(const blockplan::Assembly& a, const std::string& message) {
  for (const auto& p : a.parts)
    if (message.find(p.name) != std::string::npos) return true;
  return false;
}

/// An infeasible message names a part and why it stays: locked (by which contact), blocked (meeting
/// which part), or what would not stand without it.
inline bool gives_a_cause(const blockplan::Assembly& a, const std::string& m) {
  auto has = [&](const char* words) { return m.find(words) != std::string::npos; };
  if (!names_a_part(a, m)) return false;
  if (has("is blocked along") && !has("tried directions, first by '")) return false;
  return has("is locked") || has("is blocked along") || has("unsupported") || has("into the floor") ||
         has("alone or in a group");
}

/// The steps as `blockplan verify` sees them: plan.json written and read back.
inline std::vector<blockplan::PlanStep> steps_through_file(const blockplan::Assembly& a, const blockplan::Plan& plan) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("blockplan-pipeline-check-" + std::to_string(getpid()) + ".json");
  blockplan::write_plan_json(file, a, plan);
  std::vector<blockplan::PlanStep> steps = blockplan::read_plan_steps(file);
  std::filesystem::remove(file);
  return steps;
}

/// Equal steps; directions as plan.json holds them: it writes components below 1e-12 as 0 (so that
/// equal plans print equal) and reading normalises again, so a direction may move by up to about
/// 1e-12 (fuzz_pipeline found a step along (−0.711, 1.1e-13, 0.703), read back 1.1e-13 away).
/// The same steps, as plan.json writes them: directions to 1e-9 (√3 components rounded by at most
/// 5e-10 each, and the renormalisation), distances to a tenth of the contact tolerance or finer.
inline bool same_steps(const std::vector<blockplan::PlanStep>& x, const std::vector<blockplan::PlanStep>& y,
                       double tolerance) {
  constexpr double kWritten = 1e-9;
  if (x.size() != y.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k].moving != y[k].moving || (x[k].direction - y[k].direction).norm() > kWritten ||
        (x[k].gravity - y[k].gravity).norm() > kWritten || x[k].reoriented != y[k].reoriented ||
        x[k].held != y[k].held || std::abs(x[k].distance - y[k].distance) > tolerance / 20)
      return false;
  return true;
}

}  // namespace detail

/// Runs `random` through the pipeline and checks the invariants above; `threads` the larger thread
/// count compared with one. `max_voxels` (0: any): an assembly whose default voxel grid holds more is
/// only loaded (a fuzzer under the sanitizers cannot afford seconds per input; the property test runs
/// them all). `load`: how the assembly is loaded (rigid groups).
inline PipelineOutcome check_pipeline(const blockplan::RandomAssembly& random, int threads = 2,
                                      std::size_t max_voxels = 0, const blockplan::LoadOptions& load = {}) {
  using namespace blockplan;
  PipelineOutcome out;
  auto violate = [&](const std::string& what) { out.violations.push_back(what); };
  Assembly a;
  try {
    a = assembly_of(random.assembly, load);
  } catch (const Error& e) {
    out.load = category_name(e.category());
    out.message = e.what();
    if (e.category() != ErrorCategory::input && e.category() != ErrorCategory::limit)
      violate(std::string("load: ") + category_name(e.category()) + " error: " + e.what());
    if (e.part().empty()) violate(std::string("load: the refusal names no part: ") + e.what());
    if (!random.overlaps()) violate(std::string("load: refused parts placed apart or touching: ") + e.what());
    return out;
  } catch (const std::exception& e) {
    violate(std::string("load: crashed: ") + e.what());
    return out;
  }

  if (max_voxels > 0 && estimate_voxels(a, default_resolution(a)).voxels > max_voxels) {
    out.skipped = true;
    return out;
  }
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  const int threads_before = omp_get_max_threads();
  for (const EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    std::string& outcome = kind == EngineKind::voxel ? out.voxel : out.exact;
    const std::string engine = enum_name(kind);
    PlanOptions options;
    EngineOptions options_engine;
    options_engine.kind = kind;
    std::string first_text;
    for (const int t : {1, threads}) {
      omp_set_num_threads(t);
      try {
        const Plan plan = plan_assembly(a, options, options_engine);
        const Assembly& planned = planned_assembly(plan, a);
        const std::string text = detail::plan_text_without_timings(planned, plan);
        if (t == 1) {
          outcome = plan.joined.empty() ? "planned" : "planned, joined";
          first_text = text;
          for (const RemovalStep& step : plan.steps)
            out.held_steps += step.held, out.reoriented_steps += step.reoriented;
          const std::vector<PlanStep> steps = plan_steps(planned, plan);
          const LiaisonGraph planned_graph = plan.assembly ? find_contacts(planned) : LiaisonGraph{};
          const auto planned_exact = plan.assembly ? make_exact_engine(planned) : nullptr;
          const Verdict v = plan.assembly ? verify_plan(planned, planned_graph, *planned_exact, steps)
                                          : verify_plan(a, graph, *exact, steps);
          if (!v.valid)
            violate(engine + ": the plan does not verify at step " + std::to_string(v.step) + ": " + v.reason);
          for (const std::string& line : v.settled) out.second_opinions.push_back(engine + ": " + line);
          if (!detail::same_steps(steps, detail::steps_through_file(planned, plan), default_contact_tolerance(planned)))
            violate(engine + ": plan.json read back gives other steps than the plan");
          for (const std::string& wrong : separable_units(a, graph, *exact, plan.joined))
            violate(engine + ": " + wrong);
          if (!plan.joined.empty()) {
            for (const JoinedUnit& u : plan.joined) out.joined.push_back(engine + ": " + u.name);
            // refused instead, the answer says why
            PlanOptions refuse = options;
            refuse.stuck = StuckRule::fail;
            try {
              plan_assembly(a, refuse, options_engine);
              violate(engine + ": joined units, but planned without them with --stuck fail");
            } catch (const StuckError& e) {
              if (!detail::gives_a_cause(a, e.what()))
                violate(engine + ": the stuck answer gives no cause: " + e.what());
            }
          }
        } else if (outcome.rfind("planned", 0) != 0) {
          violate(engine + ": planned on " + std::to_string(t) + " threads, not on one");
        } else if (text != first_text) {
          violate(engine + ": the plan on " + std::to_string(t) + " threads differs from the one on one");
        }
      } catch (const Error& e) {
        const std::string category = category_name(e.category());
        if (t == 1) {
          outcome = category;
          if (out.message.empty()) out.message = e.what();
        } else if (outcome != category) {
          violate(engine + ": " + category + " on " + std::to_string(t) + " threads, " + outcome + " on one");
        }
        // at the defaults a few small parts never exceed a limit (the default edge fits the keys
        // and a voxel count; coarsest_default_resolution)
        if (e.category() != ErrorCategory::infeasible) violate(engine + ": " + category + ": " + e.what());
        if (e.category() == ErrorCategory::infeasible && !detail::gives_a_cause(a, e.what()))
          violate(engine + ": the infeasible answer gives no cause: " + e.what());
      } catch (const std::exception& e) {
        violate(engine + ": crashed: " + e.what());
      }
    }
  }
  omp_set_num_threads(threads_before);
  if (out.voxel != out.exact) violate("the engines disagree: voxel " + out.voxel + ", exact " + out.exact);
  std::vector<std::string> by_voxel, by_exact;
  for (const std::string& j : out.joined)
    (j.rfind("voxel: ", 0) == 0 ? by_voxel : by_exact).push_back(j.substr(j.find(' ') + 1));
  if (by_voxel != by_exact) violate("the engines join different units");
  return out;
}

}  // namespace test
