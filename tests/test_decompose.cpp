// The planner end to end: complete plans that the exact replay accepts, from both engines, on the
// fixtures, the paper's products and generated assemblies; infeasibility; the same plan for any
// thread count; the CLI (plan.json byte for byte across runs: test_determinism.cpp).
#include <doctest/doctest.h>
#include <omp.h>

#include <nlohmann/json.hpp>

#include "blockplan/cases.hpp"
#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/report.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/subassembly_splits.hpp"
#include "blockplan/verify.hpp"
#include "plan_check.hpp"
#include "support.hpp"

namespace decompose_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
namespace fs = std::filesystem;

namespace {

/// Plans `c` on `kind` and replays the plan's steps, read back from its JSON, with the exact engine.
Plan plan_and_verify(const Case& c, EngineKind kind, bool lookahead = false) {
  const Assembly a = assembly_of(c);
  PlanOptions o;
  o.lookahead = lookahead;
  const Plan plan = test::plan_on(a, kind, o);
  CAPTURE(c.name);
  CAPTURE(enum_name(kind));
  test::expect_plan_verifies(a, plan, test::scratch("plan_" + c.name + "_" + enum_name(kind)) / "plan.json");
  return plan;
}

bool has_node(const Assembly& a, const Plan& plan, std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  for (const TreeNode& n : plan.nodes) {
    std::vector<std::string> got;
    for (std::size_t p : n.parts) got.push_back(a.parts[p].name);
    std::sort(got.begin(), got.end());
    if (got == names && n.step >= 0) return true;
  }
  return false;
}

std::string without_timings(const std::string& json_text) {
  auto j = nlohmann::json::parse(json_text);
  j.erase("timings");
  return j.dump();
}

}  // namespace

TEST_CASE("every fixture that comes apart gets a complete plan the exact replay accepts, on both engines") {
  for (const Case& c : fixtures::all()) {
    if (c.name == "sealed_box") continue;
    for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) plan_and_verify(c, kind);
  }
}

TEST_CASE("A needs B: the planner takes {A, B} out together") {
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    const Plan plan = plan_and_verify(fixtures::a_needs_b(), kind);
    CHECK(has_node(assembly_of(fixtures::a_needs_b()), plan, {"A", "B"}));
  }
}

TEST_CASE("a sealed part: joined with its box by default; --stuck fail names the two in one short line") {
  // filling the cavity: every face touches, so both parts are locked
  const Assembly filled = assembly_of(fixtures::sealed_box());
  // a smaller block resting on the cavity's floor: free upward by its contacts, but every way out
  // meets the box; and the box cannot leave it, or the block would fall (it stood on the box)
  TriMesh box = make_box({0, 0, 0}, {40, 40, 40});
  TriMesh cavity = make_box({10, 10, 10}, {30, 30, 30});
  cavity.triangles.col(1).swap(cavity.triangles.col(2));
  append(box, cavity);
  const Assembly loose =
      make_assembly("loose", Units::mm, {{"box", box}, {"content", make_box({12, 12, 10}, {28, 28, 20})}});
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    PlanOptions o;
    EngineOptions o_engine;
    o_engine.kind = kind;
    const std::string locked = test::infeasible_reason(filled, o, o_engine);
    CHECK(locked.rfind("{box, content}: 'content' is locked by its contact with 'box': no direction is free\n", 0) ==
          0);
    const std::string m = test::infeasible_reason(loose, o, o_engine);
    CAPTURE(m);
    CHECK(m.rfind("{box, content}: 'content' is blocked along all ", 0) == 0);
    CHECK(m.find("tried directions, first by 'box' after 10 mm\n") != std::string::npos);
    // one line a core, and one that says what to do
    CHECK(std::count(m.begin(), m.end(), '\n') == 1);
    CHECK(m.find("--stuck join (the default) plans each as one part") != std::string::npos);
    // joined: the whole assembly is one part, a plan of no steps
    for (const Assembly* a : {&filled, &loose}) {
      const Plan plan = plan_assembly(*a, o, o_engine);
      CHECK(test::joined_units(plan) == std::vector<std::vector<std::string>>{{"box", "content"}});
      CHECK(plan.steps.empty());
      REQUIRE(plan.assembly);
      REQUIRE(plan.assembly->parts.size() == 1);
      CHECK(plan.assembly->parts[0].name == "box+content");
      CHECK(plan.assembly->parts[0].members == std::vector<std::string>{"box", "content"});
    }
  }
}

TEST_CASE(
    "a cube sealed in a box on a plate, a lid on top: exactly {box, cube} joined; the lid and the plate planned") {
  const Case c = fixtures::sealed_box_on_plate();
  const Assembly a = assembly_of(c);
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    PlanOptions o;
    EngineOptions o_engine;
    o_engine.kind = kind;
    CHECK(test::stuck_cores(a, o, o_engine) == std::vector<std::vector<std::string>>{{"box", "cube"}});
    const Plan plan = plan_and_verify(c, kind);
    CHECK(test::joined_units(plan) == std::vector<std::vector<std::string>>{{"box", "cube"}});
    REQUIRE(plan.joined.size() == 1);
    CHECK(plan.joined[0].name == "box+cube");
    CHECK(plan.joined[0].why == "interlocked");
    CHECK(plan.joined[0].evidence.rfind("'cube' is blocked along all ", 0) == 0);
    const Assembly& joined = planned_assembly(plan, a);
    REQUIRE(joined.parts.size() == 3);
    // the lid lifts off the joined box, which leaves the plate with it first
    REQUIRE(plan.steps.size() == 2);
    CHECK(has_node(joined, plan, {"box+cube", "lid"}));
    CHECK(joined.parts[plan.steps[1].moving.front()].name == "lid");
    // the core is no wrong "stuck": the exact engine finds neither part a way out of the other, in
    // any of the 65 directions it tries or any stable pose
    const LiaisonGraph graph = find_contacts(a);
    const auto exact = make_exact_engine(a);
    const auto box = static_cast<std::size_t>(a.find_part("box")), cube = static_cast<std::size_t>(a.find_part("cube"));
    for (auto [moving, reference] : {std::pair{box, cube}, std::pair{cube, box}}) {
      RemovalRequest q;
      q.moving = {moving};
      q.reference = {reference};
      RemovalOptions ro;
      ro.hold_lone_part = true;
      for (const RestingPose& pose : resting_poses(a, {box, cube}, graph.distance_tolerance)) {
        q.gravity = pose.gravity;
        CHECK_FALSE(check_removal(a, graph, *exact, q, ro).removable());
      }
    }
  }
}

TEST_CASE("a frame of 81 parts, every part locked alone: blocking-graph groups at any size take it apart") {
  // 27 blocks and 54 beams in 2 × 2 × 2 cells: no part leaves alone, and only the closed sets of the
  // whole frame's blocking graphs (81 parts: any node size is searched) take it apart
  const Case c = generate({GeneratedKind::frame, 81, 1});
  REQUIRE(c.parts.size() == 81);
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    const Plan plan = plan_and_verify(c, kind);
    CHECK(plan.joined.empty());
    // the first step: a face of the frame (9 blocks, their 12 beams) slides off the beams that join
    // it to the rest, along an axis
    REQUIRE(!plan.steps.empty());
    CHECK(plan.steps.front().moving.size() == 21);
    CHECK(plan.steps.front().direction.cwiseAbs().maxCoeff() == doctest::Approx(1));
  }
}

TEST_CASE("the paper's products: complete, verified plans from both engines") {
  for (const Case& c : products::all())
    for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
      const Plan plan = plan_and_verify(c, kind);
      if (c.name == "module_box") {
        const Assembly a = assembly_of(c);
        // the tip comes off first, the lid leaves with the mast through it
        CHECK(a.parts[plan.steps.front().moving.front()].name == "antenna_tip");
        CHECK(has_node(a, plan, {"lid", "antenna_mast"}));
      }
    }
}

TEST_CASE("module box: the paper's rule splits the module groups; with lookahead they leave whole, together") {
  const Assembly a = assembly_of(products::module_box());
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    // the paper's rule alone: a verified plan, whatever its grouping (issue 20 and the strict paper
    // mode decide what it should be; a test here would pin today's shortfall)
    plan_and_verify(products::module_box(), kind);
    const Plan ahead = plan_and_verify(products::module_box(), kind, true);
    CHECK(has_node(a, ahead, {"a_base", "a_board", "a_chip"}));
    CHECK(has_node(a, ahead, {"b_base", "b_board", "b_chip"}));
    CHECK(has_node(a, ahead, {"lid", "antenna_mast"}));
    // both groups in one precedence layer: siblings, so two robots can take them out at once
    int a_node = -1, b_node = -1;
    for (std::size_t k = 0; k < ahead.nodes.size(); ++k) {
      std::vector<std::string> got;
      for (std::size_t p : ahead.nodes[k].parts) got.push_back(a.parts[p].name);
      if (got == std::vector<std::string>{"a_base", "a_board", "a_chip"}) a_node = static_cast<int>(k);
      if (got == std::vector<std::string>{"b_base", "b_board", "b_chip"}) b_node = static_cast<int>(k);
    }
    REQUIRE(a_node >= 0);
    REQUIRE(b_node >= 0);
    CHECK(ahead.nodes[static_cast<std::size_t>(a_node)].parent == ahead.nodes[static_cast<std::size_t>(b_node)].parent);
  }
}

TEST_CASE("generated assemblies: complete, verified plans") {
  for (GeneratedKind kind : {GeneratedKind::module_grid, GeneratedKind::tower, GeneratedKind::bricks}) {
    plan_and_verify(generate({kind, 10, 1}), EngineKind::voxel);
    plan_and_verify(generate({kind, 10, 1}), EngineKind::exact);
  }
  plan_and_verify(generate({GeneratedKind::module_grid, 100, 1}), EngineKind::voxel);
  plan_and_verify(generate({GeneratedKind::bricks, 100, 1}), EngineKind::exact);
}

TEST_CASE("the same plan for one and two threads") {
  const Assembly a = assembly_of(products::motor_driver());
  omp_set_num_threads(1);
  const std::string one = plan_json(a, plan_assembly(a));
  omp_set_num_threads(2);
  const std::string two = plan_json(a, plan_assembly(a));
  CHECK(without_timings(one) == without_timings(two));
}

TEST_CASE("plan and verify on the command line; a tampered step is named, a foreign plan refused") {
  const std::string md = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  const auto dir = test::scratch("cli_plan");
  const auto plan = dir / "plan.json", dot = dir / "tree.dot";
  auto r = test::run_cli("plan " + md + " --out " + plan.string() + " --dot " + dot.string(), "plan");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("disassembly tree") != std::string::npos);
  CHECK(r.out.find("assembly sequence") != std::string::npos);
  CHECK(test::read_text(dot).find("digraph \"motor_driver\"") == 0);
  r = test::run_cli("verify " + md + " " + plan.string(), "verify");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("valid: 7 steps") == 0);

  // send the first step's set down instead of up
  auto j = nlohmann::json::parse(test::read_text(plan));
  CHECK(j["format"] == "blockplan-plan/2");
  j["steps"][0]["direction"] = {0, 0, -1};
  const auto tampered = dir / "tampered.json";
  test::write_text(tampered, j.dump(2));
  r = test::run_cli("verify " + md + " " + tampered.string(), "verify_tampered");
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("invalid: step 0") == 0);

  // drop the last step: incomplete
  j = nlohmann::json::parse(test::read_text(plan));
  j["steps"].erase(j["steps"].size() - 1);
  test::write_text(tampered, j.dump(2));
  r = test::run_cli("verify " + md + " " + tampered.string(), "verify_short");
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("incomplete") != std::string::npos);

  // a plan for another assembly
  r = test::run_cli("verify " + std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/module_box " + plan.string(),
                    "verify_foreign");
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("the plan is not for this assembly") != std::string::npos);

  r = test::run_cli("plan " + std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/fixtures/sealed_box -q --stuck fail",
                    "plan_sealed");
  CHECK(r.exit_code == 4);
  CHECK(r.err.find("content") != std::string::npos);
}

TEST_CASE("a brick wall's top row leaves in one layer of independent single parts") {
  const Case c = generate({GeneratedKind::bricks, 100, 1});
  const Plan plan = plan_and_verify(c, EngineKind::voxel);
  const Assembly a = assembly_of(c);
  // the root's layer: every removed set is one part, and there are many (one brick per level before)
  const TreeNode& root = plan.nodes[0];
  REQUIRE(root.children.size() > 10);
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  for (std::size_t k = 0; k + 1 < root.children.size(); ++k) {
    const TreeNode& child = plan.nodes[static_cast<std::size_t>(root.children[k])];
    REQUIRE(child.parts.size() == 1);
    // each could leave the whole wall as it was: the layer's removals do not depend on their order
    RemovalRequest q;
    q.moving = child.parts;
    for (std::size_t p = 0; p < a.parts.size(); ++p)
      if (p != child.parts[0]) q.reference.push_back(p);
    CAPTURE(a.parts[child.parts[0]].name);
    CHECK(check_removal(a, graph, *exact, q).removable());
  }
  // checks answered by earlier verdicts (blocked, blockers still there) rather than swept again,
  // and sweeps of other checks answered as the same sweep was before (the bricks a set meets are
  // the same against many references)
  CHECK(plan.validations_reused > 0);
  CHECK(plan.sweeps_remembered > 0);
  CHECK(plan_json(a, plan).find("\"sweeps_remembered\"") != std::string::npos);
}

TEST_CASE("with every part's rays on its mesh, the voxel plan is the exact plan where copies tie") {
  // The wall's bricks and the grid's modules are translated copies that tie in the exact τ; at the
  // default edge each copy sits differently on the grid, the voxel τ breaks the tie, and the voxel
  // plan's order parts from the exact one (step 3 on this wall, 11 on this grid). With every part
  // slender for the grid (--slender-cells past any part) the DIG's rays cross every part on its
  // mesh while sweeps stay on the voxels (and free ones are confirmed exactly): the same plan.
  for (GeneratedKind kind : {GeneratedKind::bricks, GeneratedKind::module_grid}) {
    const Case c = generate({kind, 100, 1});
    const Assembly a = assembly_of(c);
    CAPTURE(c.name);
    EngineOptions on_meshes;
    on_meshes.voxel.slender_cells = 1e5;
    EngineOptions exact;
    exact.kind = EngineKind::exact;
    const Plan voxel_plan = plan_assembly(a, {}, on_meshes), exact_plan = plan_assembly(a, {}, exact);
    test::expect_plan_verifies(a, voxel_plan, test::scratch("rays_on_meshes_" + c.name) / "plan.json");
    REQUIRE(voxel_plan.steps.size() == exact_plan.steps.size());
    for (std::size_t k = 0; k < voxel_plan.steps.size(); ++k) {
      CAPTURE(k);
      CHECK(voxel_plan.steps[k].moving == exact_plan.steps[k].moving);
      CHECK((voxel_plan.steps[k].direction - exact_plan.steps[k].direction).norm() < 1e-9);
    }
  }
}

TEST_CASE("step_reference is what the step leaves: its subassembly at that moment, less the moving set") {
  const Assembly a = assembly_of(products::module_box());
  PlanOptions o;
  o.lookahead = true;
  const Plan plan = plan_assembly(a, o);
  // replay: every part starts in one subassembly; each step splits its moving set off
  SubassemblySplits subs(a.parts.size());
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    std::vector<std::size_t> moving = plan.steps[k].moving;
    std::sort(moving.begin(), moving.end());
    const std::size_t s = subs.holding(moving.front());
    std::vector<std::size_t> rest;
    std::set_difference(subs.parts(s).begin(), subs.parts(s).end(), moving.begin(), moving.end(),
                        std::back_inserter(rest));
    CAPTURE(k);
    CHECK(step_reference(plan, k) == rest);
    CHECK(plan.steps[k].reference_size == rest.size());
    subs.split(s, moving);
    CHECK(subs.parts(s) == rest);
  }
}

TEST_CASE("voxels too coarse for the lip: confirmed sweeps still give a plan verify accepts") {
  const Case c = fixtures::lip_over_block();
  const Assembly a = assembly_of(c);
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  EngineOptions engine;
  engine.voxel.resolution = 2.0;  // the 0.8 mm overhang is invisible: the block seems free to rise
  engine.confirm_exact = false;
  const Plan raw = plan_assembly(a, {}, engine);
  CHECK_FALSE(verify_plan(a, graph, *exact, plan_steps(a, raw)).valid);
  engine.confirm_exact = true;
  const Plan confirmed = plan_assembly(a, {}, engine);
  const Verdict v = verify_plan(a, graph, *exact, plan_steps(a, confirmed));
  CAPTURE(v.reason);
  CHECK(v.valid);
  CHECK(confirmed.engine == EngineKind::voxel);
}

TEST_CASE("plan.json keeps every DIG of a small assembly, none of a large one unless asked") {
  const Assembly small = assembly_of(products::module_box());
  const auto digs_of = [](const Assembly& a, DigRecords keep) {
    PlanOptions o;
    o.record_digs = keep;
    return nlohmann::json::parse(plan_json(a, plan_assembly(a, o)))["digs"].size();
  };
  CHECK(digs_of(small, DigRecords::automatic) >= 2);
  CHECK(digs_of(small, DigRecords::root) == 1);
  CHECK(digs_of(small, DigRecords::none) == 0);
  const Assembly large = assembly_of(generate({GeneratedKind::tower, 300, 1}));
  CHECK(digs_of(large, DigRecords::automatic) == 0);
  CHECK(digs_of(large, DigRecords::root) == 1);
}

TEST_CASE(
    "degenerate assemblies: one part is a plan of no steps; a part touching nothing leaves first; a speck is planned") {
  // found by hand (issue: a single part crashed plan with a segfault, both engines)
  const Assembly one = make_assembly("one", Units::mm, {{"cube", make_box({0, 0, 0}, {10, 10, 10})}});
  // a cube floating 20 mm above a plate: refused before as "locked or blocked" (the stability check
  // of the state before the removal blamed the floating cube itself)
  const Assembly floating =
      make_assembly("floating", Units::mm,
                    {{"plate", make_box({0, 0, 0}, {100, 100, 5})}, {"cube", make_box({40, 40, 25}, {60, 60, 45})}});
  for (EngineKind kind : {EngineKind::voxel, EngineKind::exact}) {
    CAPTURE(enum_name(kind));
    const Plan single = test::plan_on(one, kind);
    CHECK(single.steps.empty());
    CHECK(single.nodes.size() == 1);
    test::expect_plan_verifies(one, single, test::scratch(std::string("plan_one_") + enum_name(kind)) / "plan.json");

    // a 1 µm cube on a 100 mm plate: exit 5 before (the default voxel edge followed it below the key
    // range); now planned at its neighbours' edge, the speck named
    const Assembly speck = make_assembly(
        "speck", Units::mm,
        {{"plate", make_box({0, 0, 0}, {100, 100, 5})}, {"speck", make_box({50, 50, 5}, {50.001, 50.001, 5.001})}});
    const Plan tiny = test::plan_on(speck, kind);
    CHECK(tiny.steps.size() == 1);
    CHECK(tiny.warnings.size() == (kind == EngineKind::voxel ? 1u : 0u));
    test::expect_plan_verifies(speck, tiny, test::scratch(std::string("plan_speck_") + enum_name(kind)) / "plan.json");

    const Plan apart = test::plan_on(floating, kind);
    REQUIRE(apart.steps.size() == 1);
    REQUIRE(apart.steps[0].moving.size() == 1);
    CHECK(floating.parts[apart.steps[0].moving[0]].name == "cube");
    test::expect_plan_verifies(floating, apart,
                               test::scratch(std::string("plan_floating_") + enum_name(kind)) / "plan.json");
  }
}

TEST_CASE("plan text: the whole tree while it fits on a screen, beyond it a summary whose numbers are the tree's") {
  const Case c = generate({GeneratedKind::module_grid, 100, 1});
  const Assembly a = assembly_of(c);
  const Plan plan = test::plan_on(a, EngineKind::exact);
  const auto lines = [](const std::string& s) {
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
  };
  const std::string full = plan_text(a, plan, {TreeText::full, 50});
  // every node on a line of its own, every join too
  CHECK(lines(full) >= plan.nodes.size() + plan.steps.size());
  CHECK(full.find("assembly sequence") != std::string::npos);
  const std::string automatic = plan_text(a, plan, {TreeText::automatic, 50});
  CHECK(automatic.find("assembly sequence") == std::string::npos);
  CHECK(lines(automatic) < 30);
  CHECK(automatic == plan_text(a, plan, {TreeText::summary, 50}));
  // a screen tall enough for all of it gets all of it
  CHECK(plan_text(a, plan, {TreeText::automatic, 100000}) == full);

  // the summary's figures, counted here from the tree
  std::size_t depth = 0, widest = 0, subassemblies = 0;
  for (const TreeNode& n : plan.nodes) {
    std::size_t d = 0;
    for (int p = n.parent; p >= 0; p = plan.nodes[static_cast<std::size_t>(p)].parent) ++d;
    depth = std::max(depth, d);
    widest = std::max(widest, n.children.size());
    subassemblies += n.parts.size() > 1;
  }
  CAPTURE(automatic);
  CHECK(automatic.find("depth " + std::to_string(depth) + "; " + std::to_string(subassemblies) + " subassemblies and " +
                       std::to_string(a.parts.size()) + " single parts") != std::string::npos);
  CHECK(automatic.find("widest layer: " + std::to_string(widest) + " sets") != std::string::npos);
  // the largest subassembly that leaves as one leads the list
  std::size_t largest = 0, taken_out = 0;
  for (const TreeNode& n : plan.nodes)
    if (n.step >= 0 && n.parts.size() > 1) largest = std::max(largest, n.parts.size()), ++taken_out;
  REQUIRE(taken_out > 0);
  CHECK(automatic.find("largest subassemblies taken out (of " + std::to_string(taken_out) + "):\n    " +
                       std::to_string(largest) + " parts") != std::string::npos);
  // the makespans are the simulator's, in both texts' first line
  const JobTree jobs = job_tree(plan);
  const std::string line = a.name + ": " + std::to_string(a.parts.size()) + " parts, " +
                           std::to_string(plan.steps.size()) + " removals; makespan " +
                           std::to_string(simulate_line(jobs, 1).makespan) + " steps on 1 robot, " +
                           std::to_string(simulate_line(jobs, 2).makespan) + " on 2, " +
                           std::to_string(simulate_line(jobs, 3).makespan) + " on 3\n";
  CHECK(automatic.rfind(line, 0) == 0);
  CHECK(full.rfind(line, 0) == 0);
  // the CLI: --tree full prints every line the summary leaves out
  const auto dir = test::scratch("plan_text_grid");
  write_case(dir, c);
  const std::string out = " --out " + (dir / "plan.json").string();  // not where the test runs
  const auto summary_run = test::run_cli("plan " + dir.string() + " --engine exact" + out, "tree_auto");
  const auto full_run = test::run_cli("plan " + dir.string() + " --engine exact --tree full" + out, "tree_full");
  REQUIRE(summary_run.exit_code == 0);
  REQUIRE(full_run.exit_code == 0);
  CHECK(summary_run.out.find("summary: --tree full prints all of it") != std::string::npos);
  CHECK(lines(full_run.out) > lines(summary_run.out) + plan.steps.size());
}

}  // namespace decompose_tests
