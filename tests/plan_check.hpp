// Shared by the planner tests: a plan is only right if its file, read back, replays step by step
// with the exact engine.
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/verify.hpp"

namespace test {

/// The whole pipeline's plan of `assembly` (plan_assembly) on one engine, with the planner's options.
inline blockplan::Plan plan_on(const blockplan::Assembly& assembly, blockplan::EngineKind kind,
                               const blockplan::PlanOptions& options = {}) {
  blockplan::EngineOptions engine;
  engine.kind = kind;
  return blockplan::plan_assembly(assembly, options, engine);
}

/// Writes `plan` to `file` (plan.json), reads its steps back and replays them on `assembly` with
/// `exact`; CHECKs that the replay accepts every step and that the sampled sweep agrees with each.
/// Returns the verdict for further checks.
inline blockplan::Verdict expect_plan_verifies(const blockplan::Assembly& assembly,
                                               const blockplan::LiaisonGraph& graph,
                                               const blockplan::GeometryEngine& exact, const blockplan::Plan& plan,
                                               const std::filesystem::path& file) {
  blockplan::write_plan_json(file, assembly, plan);
  const blockplan::Verdict v = blockplan::verify_plan(assembly, graph, exact, blockplan::read_plan_steps(file));
  CAPTURE(v.reason);
  CHECK(v.valid);
  for (const std::string& line : v.settled) MESSAGE("settled: " << line);
  CHECK(v.settled.empty());  // the sampled sweep agrees with every step
  return v;
}

/// The same, finding the contacts and building the exact engine first, on the assembly the plan is
/// of (its stuck units joined, where it joined any).
inline blockplan::Verdict expect_plan_verifies(const blockplan::Assembly& given, const blockplan::Plan& plan,
                                               const std::filesystem::path& file) {
  const blockplan::Assembly& assembly = blockplan::planned_assembly(plan, given);
  const blockplan::LiaisonGraph graph = blockplan::find_contacts(assembly);
  const auto exact = blockplan::make_exact_engine(assembly);
  return expect_plan_verifies(assembly, graph, *exact, plan, file);
}

/// Plans `assembly`, which has no disassembly, with stuck cores refused (StuckRule::fail): CHECKs
/// that planning ends in an `infeasible` error and returns its message (FAILs if a plan comes out).
inline std::string infeasible_reason(const blockplan::Assembly& assembly, blockplan::PlanOptions options,
                                     const blockplan::EngineOptions& engine) {
  options.stuck = blockplan::StuckRule::fail;
  try {
    blockplan::plan_assembly(assembly, options, engine);
  } catch (const blockplan::Error& e) {
    CHECK(e.category() == blockplan::ErrorCategory::infeasible);
    return e.what();
  }
  FAIL("planned what cannot be taken apart");
  return {};
}

/// Plans `assembly` with stuck cores refused: CHECKs that it ends in a StuckError and returns each
/// core as its sorted part names (FAILs if a plan comes out).
inline std::vector<std::vector<std::string>> stuck_cores(const blockplan::Assembly& assembly,
                                                         blockplan::PlanOptions options,
                                                         const blockplan::EngineOptions& engine) {
  options.stuck = blockplan::StuckRule::fail;
  try {
    blockplan::plan_assembly(assembly, options, engine);
  } catch (const blockplan::StuckError& e) {
    std::vector<std::vector<std::string>> out;
    for (const blockplan::StuckCore& core : e.cores()) {
      std::vector<std::string> names;
      for (std::size_t p : core.parts) names.push_back(assembly.parts[p].name);
      std::sort(names.begin(), names.end());
      out.push_back(std::move(names));
    }
    return out;
  }
  FAIL("planned what cannot be taken apart");
  return {};
}

/// The units `plan` joined, each as its sorted part names.
inline std::vector<std::vector<std::string>> joined_units(const blockplan::Plan& plan) {
  std::vector<std::vector<std::string>> out;
  for (const blockplan::JoinedUnit& u : plan.joined) {
    std::vector<std::string> names = u.parts;
    std::sort(names.begin(), names.end());
    out.push_back(std::move(names));
  }
  return out;
}

}  // namespace test
