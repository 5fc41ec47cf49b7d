// Shared by the planner tests: a plan is only right if its file, read back, replays step by step
// with the exact engine.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>

#include <string>

#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/verify.hpp"

namespace test {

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
  for (const std::string& line : v.disagreements) MESSAGE("second opinion: " << line);
  CHECK(v.disagreements.empty());  // the sampled sweep agrees with every step
  return v;
}

/// The same, finding the contacts and building the exact engine first.
inline blockplan::Verdict expect_plan_verifies(const blockplan::Assembly& assembly, const blockplan::Plan& plan,
                                               const std::filesystem::path& file) {
  const blockplan::LiaisonGraph graph = blockplan::find_contacts(assembly);
  const auto exact = blockplan::make_exact_engine(assembly);
  return expect_plan_verifies(assembly, graph, *exact, plan, file);
}

/// Plans `assembly`, which has no disassembly: CHECKs that planning ends in an `infeasible` error
/// and returns its message (FAILs if a plan comes out).
inline std::string infeasible_reason(const blockplan::Assembly& assembly, const blockplan::PlanOptions& options,
                                     const blockplan::EngineOptions& engine) {
  try {
    blockplan::plan_assembly(assembly, options, engine);
  } catch (const blockplan::Error& e) {
    CHECK(e.category() == blockplan::ErrorCategory::infeasible);
    return e.what();
  }
  FAIL("planned what cannot be taken apart");
  return {};
}

}  // namespace test
