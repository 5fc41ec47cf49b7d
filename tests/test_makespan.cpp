// The makespan objective (PlanObjective::makespan): trees whose optimal makespans are known by hand
// or by the exhaustive search, the lower bound the line cannot beat, the paper's products and a
// generated module grid; every plan verified, the same plan for any thread count.
#include <doctest/doctest.h>

#include <omp.h>

#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "blockplan/cases.hpp"
#include "blockplan/error.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/report.hpp"
#include "blockplan/schedule.hpp"
#include "blockplan/tiling.hpp"
#include "plan_check.hpp"
#include "support.hpp"

namespace makespan_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;

namespace {

EngineOptions exact_engine() {
  EngineOptions e;
  e.kind = EngineKind::exact;
  return e;
}

PlanOptions makespan_options(int robots, bool exhaustive = false) {
  PlanOptions o;
  o.objective = PlanObjective::makespan;
  o.makespan.robots = robots;
  o.makespan.exhaustive = exhaustive;
  return o;
}

int makespan_of(const Plan& plan, int robots) { return simulate_line(job_tree(plan), robots).makespan; }

/// Plans `a` for `robots` robots, checks the plan verifies, returns its makespan there.
int planned_makespan(const Assembly& a, int robots, bool exhaustive, const std::string& tag) {
  const Plan plan = plan_assembly(a, makespan_options(robots, exhaustive), exact_engine());
  CHECK(plan.method == (exhaustive ? kMakespanExhaustiveMethod : kMakespanMethod));
  test::expect_plan_verifies(a, plan, test::scratch("makespan_" + tag) / "plan.json");
  return makespan_of(plan, robots);
}

/// A 40 × 40 × 5 mm base slab with `cubes` 10 mm cubes stacked on it: each part rests on the one below.
Assembly tower(int cubes) {
  std::vector<PartMesh> parts{{"base", make_box({0, 0, 0}, {40, 40, 5})}};
  for (int k = 0; k < cubes; ++k)
    parts.push_back({"cube" + std::to_string(k), make_box({15, 15, 5.0 + 10 * k}, {25, 25, 15.0 + 10 * k})});
  return make_assembly("tower", Units::mm, parts);
}

/// A base plate with stacks of 10 mm cubes standing apart on it, `heights[k]` cubes in stack k.
Assembly stacks(const std::vector<int>& heights) {
  const double width = 20.0 * static_cast<double>(heights.size()) + 10;
  std::vector<PartMesh> parts{{"base", make_box({0, 0, 0}, {width, 30, 5})}};
  for (std::size_t s = 0; s < heights.size(); ++s)
    for (int k = 0; k < heights[s]; ++k) {
      const double x = 10 + 20.0 * static_cast<double>(s), z = 5.0 + 10 * k;
      parts.push_back({"s" + std::to_string(s) + "c" + std::to_string(k), make_box({x, 10, z}, {x + 10, 20, z + 10})});
    }
  return make_assembly("stacks", Units::mm, parts);
}

/// A random binary in-tree of `leaves` leaves: each node splits its leaves at a random point.
JobTree random_binary_tree(int leaves, std::mt19937& rng) {
  JobTree t;
  std::vector<std::pair<int, int>> todo{{0, leaves}};  // node, its leaves
  t.children.emplace_back();
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const auto [v, n] = todo[k];
    if (n == 1) continue;
    const int left = std::uniform_int_distribution<int>(1, n - 1)(rng);
    for (int part : {left, n - left}) {
      const int id = static_cast<int>(t.children.size());
      t.children.emplace_back();
      t.children[static_cast<std::size_t>(v)].push_back(id);
      todo.push_back({id, part});
    }
  }
  return t;
}

}  // namespace

TEST_CASE("the lower bound: joins per robot, and the last steps that cannot use every robot") {
  CHECK(makespan_lower_bound(1, 3) == 0);
  CHECK(makespan_lower_bound(2, 3) == 1);
  CHECK(makespan_lower_bound(12, 1) == 11);
  CHECK(makespan_lower_bound(12, 2) == 6);   // 1 + 2 + 2 + 2 + 2 + 2 = 11 joins in 6 steps
  CHECK(makespan_lower_bound(12, 3) == 5);   // 1 + 2 + 3 + 3 + 3 = 12 ≥ 11
  CHECK(makespan_lower_bound(8, 3) == 4);    // 1 + 2 + 3 = 6 < 7
  CHECK(makespan_lower_bound(98, 3) == 34);  // ⌈97 / 3⌉ = 33, but the last two steps leave 3 robot-steps idle
  CHECK(makespan_lower_bound(1000, 3) == 334);
  CHECK(makespan_lower_bound(1000, 1000) == 10);  // ⌈log2 1000⌉
  CHECK_THROWS_AS(makespan_lower_bound(5, 0), Error);
  // no tree beats it, and on binary trees the line (deepest first: Hu's rule, optimal for in-trees)
  // finishes when the joins at or below each depth allow: the premise of the exhaustive search
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int leaves = std::uniform_int_distribution<int>(2, 40)(rng);
    const JobTree t = random_binary_tree(leaves, rng);
    std::vector<int> depth(t.children.size(), 0), at_depth;
    for (std::size_t v = 0; v < t.children.size(); ++v)
      for (int c : t.children[v]) depth[static_cast<std::size_t>(c)] = depth[v] + 1;
    for (std::size_t v = 0; v < t.children.size(); ++v)
      if (!t.children[v].empty()) {
        if (at_depth.size() <= static_cast<std::size_t>(depth[v]))
          at_depth.resize(static_cast<std::size_t>(depth[v]) + 1);
        ++at_depth[static_cast<std::size_t>(depth[v])];
      }
    for (int robots : {1, 2, 3, 5}) {
      CAPTURE(trial);
      CAPTURE(robots);
      const int makespan = simulate_line(t, robots).makespan;
      CHECK(makespan >= makespan_lower_bound(static_cast<std::size_t>(leaves), robots));
      CHECK(makespan >= critical_path(t));
      int hu = 0, below = 0;
      for (std::size_t d = at_depth.size(); d-- > 0;) {
        below += at_depth[d];
        hu = std::max(hu, static_cast<int>(d) + (below + robots - 1) / robots);
      }
      CHECK(makespan == hu);
    }
  }
}

TEST_CASE("critical path: the longest chain of joins") {
  JobTree star;  // one node of 5 children: 4 joins in a row
  star.children = {{1, 2, 3, 4, 5}, {}, {}, {}, {}, {}};
  CHECK(critical_path(star) == 4);
  std::mt19937 rng(3);
  CHECK(critical_path(random_binary_tree(1, rng)) == 0);
}

TEST_CASE("a balanced stack: the objective splits the tower in halves and meets the bound") {
  // 8 parts: 7 joins; the tree of halves has 1, 2 and 4 joins at its depths: 4 steps on 2 robots
  // and on 3 (the 4 deepest take two steps), as the bound says
  const Assembly a = tower(7);
  for (int robots : {2, 3}) {
    CAPTURE(robots);
    CHECK(planned_makespan(a, robots, false, "tower_" + std::to_string(robots)) == 4);
    CHECK(planned_makespan(a, robots, true, "tower_x" + std::to_string(robots)) == 4);
    CHECK(makespan_lower_bound(a.parts.size(), robots) == 4);
  }
  // the paper's rule takes the cubes off one or two at a time
  const Plan paper = plan_assembly(a, {}, exact_engine());
  CHECK(makespan_of(paper, 2) > 4);
}

TEST_CASE("a star: six cubes on a plate, taken apart as two halves of a table turned over") {
  // no two cubes touch, so in the plate's pose each cube joins the base in turn (6 steps); turned
  // over, the plate stands on the cubes like a table, and lifting it with three of them leaves three
  // standing: halves built side by side, the bound's 3 steps on 3 robots
  const Assembly a = stacks({1, 1, 1, 1, 1, 1});
  CHECK(makespan_lower_bound(a.parts.size(), 3) == 3);
  CHECK(planned_makespan(a, 3, false, "star_3") == 3);
  CHECK(planned_makespan(a, 3, true, "star_x3") == 3);
  CHECK(planned_makespan(a, 1, false, "star_1") == 6);  // one robot: every join in turn
  const Plan paper = plan_assembly(a, {}, exact_engine());
  CHECK(makespan_of(paper, 3) == 6);
}

TEST_CASE("two stacks on a plate: 4 on 2 robots, 3 on 3, as the bound says") {
  const Assembly a = stacks({3, 3});
  for (int robots : {2, 3}) {
    CAPTURE(robots);
    const int bound = makespan_lower_bound(a.parts.size(), robots);
    CHECK(bound == (robots == 2 ? 4 : 3));
    CHECK(planned_makespan(a, robots, true, "stacks_x" + std::to_string(robots)) == bound);
    CHECK(planned_makespan(a, robots, false, "stacks_" + std::to_string(robots)) == bound);
  }
}

TEST_CASE("the search finds the exhaustive optimum on every fixture") {
  for (const Case& c : fixtures::all()) {
    if (c.name == "sealed_box") continue;  // nothing leaves it
    CAPTURE(c.name);
    const Assembly a = assembly_of(c);
    for (int robots : {2, 3}) {
      CAPTURE(robots);
      const int optimum = planned_makespan(a, robots, true, c.name + "_x" + std::to_string(robots));
      CHECK(planned_makespan(a, robots, false, c.name + "_" + std::to_string(robots)) == optimum);
      // a fixture with a stuck core is planned with it joined: the bound is that of its parts
      const std::size_t parts = a.parts.size() - (c.name == "sealed_box_on_plate" ? 1 : 0);
      CHECK(optimum >= makespan_lower_bound(parts, robots));
    }
  }
}

TEST_CASE("the paper's products: the optimum of our reconstructions, found by the search") {
  // the paper: Module Box 11 / 7 / 6 (blocking reduction), 11 / 7 / 5 (Belhadj); Motor Driver 4 on
  // 2 and 3 robots. Our reconstructions admit the lower bound, and the exhaustive search shows it
  // is the optimum: Module Box 6 on 2 robots, 5 on 3; Motor Driver 4 and 4
  struct Expect {
    Case product;
    int two, three;
  };
  for (const Expect& e : {Expect{products::module_box(), 6, 5}, Expect{products::motor_driver(), 4, 4}}) {
    CAPTURE(e.product.name);
    const Assembly a = assembly_of(e.product);
    CHECK(planned_makespan(a, 2, false, e.product.name + "_2") == e.two);
    CHECK(planned_makespan(a, 3, false, e.product.name + "_3") == e.three);
    CHECK(planned_makespan(a, 2, true, e.product.name + "_x2") == e.two);
    CHECK(planned_makespan(a, 3, true, e.product.name + "_x3") == e.three);
    CHECK(makespan_lower_bound(a.parts.size(), 2) == e.two);
    CHECK(makespan_lower_bound(a.parts.size(), 3) == e.three);
  }
}

TEST_CASE("a 100-part module grid: the bound on 3 robots, below every method of the paper, for any thread count") {
  GenerateRequest request;
  request.parts = 100;
  const Assembly a = assembly_of(generate(request));
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  omp_set_num_threads(2);
  const Plan plan = plan_blocking_reduction(a, graph, *exact, makespan_options(3));
  test::expect_plan_verifies(a, graph, *exact, plan, test::scratch("makespan_grid") / "plan.json");
  const int makespan = makespan_of(plan, 3);
  CHECK(makespan == makespan_lower_bound(a.parts.size(), 3));
  for (PlanMethod method : {PlanMethod::blocking_reduction, PlanMethod::morato, PlanMethod::belhadj}) {
    CAPTURE(enum_name(method));
    PlanOptions o;
    o.method = method;
    CHECK(makespan < makespan_of(plan_blocking_reduction(a, graph, *exact, o), 3));
  }
  // the same plan on one thread as on two
  omp_set_num_threads(1);
  const Plan one = plan_blocking_reduction(a, graph, *exact, makespan_options(3));
  omp_set_num_threads(2);
  REQUIRE(one.steps.size() == plan.steps.size());
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    CAPTURE(k);
    CHECK(one.steps[k].moving == plan.steps[k].moving);
    CHECK((one.steps[k].direction - plan.steps[k].direction).norm() == 0);
  }
}

TEST_CASE("a 600-part module grid is split in halves, not peeled a module at a time") {
  // bridges from lid to lid cross any cut of the grid: half of it leaves only with the bridges
  // lying on it and those its leaving would drop. Closed one part at a time, the halves failed and
  // the search took the grid apart a module per level (a tree 32 deep; at 6,000 parts 313 deep,
  // every level a node of thousands of parts, so the search grew with the square of the parts).
  GenerateRequest request;
  request.parts = 600;
  const Assembly a = assembly_of(generate(request));
  const Plan plan = plan_assembly(a, makespan_options(3), EngineOptions{});
  test::expect_plan_verifies(a, plan, test::scratch("makespan_grid_600") / "plan.json");
  CHECK(makespan_of(plan, 3) == makespan_lower_bound(a.parts.size(), 3));
  const TreeNode& root = plan.nodes[0];
  for (int child : root.children)
    CHECK(3 * plan.nodes[static_cast<std::size_t>(child)].parts.size() <= 2 * a.parts.size());
  std::vector<int> depth(plan.nodes.size(), 0);
  for (std::size_t k = 0; k < plan.nodes.size(); ++k)
    for (int child : plan.nodes[k].children) depth[static_cast<std::size_t>(child)] = depth[k] + 1;
  CHECK(*std::max_element(depth.begin(), depth.end()) <= 20);  // halves: ⌈log2 600⌉ = 10, and a module's own
}

TEST_CASE("a frame of 2 × 2 × 2 cells sharing beams is cut by planes between cells, at the bound") {
  // 27 corner blocks and 54 beams in their sockets: a set leaves its neighbours only sideways, out
  // of the sockets of a beam along its axis, so the cells interlock across any cut but a plane
  // between them. Two-means halves of the 29-part bottom layer cut through cells and are locked;
  // without the slices the search peeled that layer a beam per join (32 steps on 3 robots).
  GenerateRequest request;
  request.kind = GeneratedKind::frame;
  request.parts = 81;
  const Assembly a = assembly_of(generate(request));
  REQUIRE(a.parts.size() == 81);
  PlanOptions options = makespan_options(3);
  int slices = 0;  // nodes whose layer is a slice
  options.explain = [&slices](const std::string& line) {
    if (line.rfind("makespan ", 0) == 0 && line.find("pruned; slice (") != std::string::npos) ++slices;
  };
  const Plan plan = plan_assembly(a, options, EngineOptions{});
  test::expect_plan_verifies(a, plan, test::scratch("makespan_frame_81") / "plan.json");
  CHECK(makespan_of(plan, 3) == makespan_lower_bound(a.parts.size(), 3));
  CHECK(slices > 0);
  options.makespan.robots = 2;
  CHECK(makespan_of(plan_assembly(a, options, EngineOptions{}), 2) == makespan_lower_bound(a.parts.size(), 2));
}

TEST_CASE("the pump's lid comes off with half its screws, the other half left standing: at the bound (real CAD)") {
  // the lid and its eight screws, the screws touching the lid alone: each two-means half of the
  // screws is one-screw pieces, so the halves took the screws one per join (5 steps where
  // ⌈log2 9⌉ = 4) and the pump took 7 on 3 robots. The lid with one half (five screws), leaving the
  // other three standing, takes 4 (the hubs stage); 6 is the bound.
  const Assembly a = load_assembly(test::real_cad("pump"));
  PlanOptions options = makespan_options(3);
  int hubs = 0;  // nodes whose layer is a hub's
  options.explain = [&hubs](const std::string& line) {
    if (line.rfind("makespan ", 0) == 0 && line.find("pruned; hub (") != std::string::npos) ++hubs;
  };
  const Plan plan = plan_assembly(a, options, EngineOptions{});
  test::expect_plan_verifies(a, plan, test::scratch("makespan_pump_hub") / "plan.json");
  CHECK(makespan_of(plan, 3) == makespan_lower_bound(a.parts.size(), 3));
  CHECK(makespan_lower_bound(a.parts.size(), 3) == 6);
  CHECK(hubs > 0);
  options.makespan.robots = 2;
  CHECK(makespan_of(plan_assembly(a, options, EngineOptions{}), 2) == makespan_lower_bound(a.parts.size(), 2));
}

TEST_CASE(
    "copies of a real assembly side by side: built in parallel, at the bound, where the paper's rule chains them") {
  // four pumps on the floor (generate tiled), planned as `blockplan plan` plans them (voxel engine,
  // confirmed): the makespan objective takes the copies apart side by side and meets the lower
  // bound on 3 robots; the paper's rule peels them one after the other. Fails if the search falls
  // back to a serial tree on independent units.
  const std::filesystem::path dir = test::scratch("makespan_tiled_pump");
  TilingRequest request;
  request.unit = test::real_cad("pump");
  request.rows = 2, request.columns = 2;
  write_tiling(dir, request);
  const Assembly a = load_assembly(dir);
  REQUIRE(a.parts.size() == 60);
  PlanOptions options = makespan_options(3);
  std::vector<std::string> copies;  // subassemblies solved as moved copies of one solved before
  options.explain = [&copies](const std::string& line) {
    if (line.rfind("makespan ", 0) == 0 && line.find(": a copy of ") != std::string::npos) copies.push_back(line);
  };
  const Plan plan = plan_assembly(a, options, EngineOptions{});
  test::expect_plan_verifies(a, plan, dir / "plan.json");
  CHECK(makespan_of(plan, 3) == makespan_lower_bound(a.parts.size(), 3));
  CHECK(makespan_of(plan, 2) <= makespan_lower_bound(a.parts.size(), 2) + 1);
  CHECK_FALSE(copies.empty());
  // the pumps are halved whole: a subassembly of parts of several pumps holds each of them whole
  // (two-means put a long screw of one nearer another's centre, the search then solved a pump of
  // 14 parts and one of 16, and twice the nodes)
  auto pump_of = [&a](std::size_t part) { return a.parts[part].name.substr(0, a.parts[part].name.find(' ')); };
  for (const TreeNode& node : plan.nodes) {
    std::map<std::string, std::size_t> held;
    for (std::size_t part : node.parts) ++held[pump_of(part)];
    if (held.size() > 1)
      for (const auto& [pump, parts] : held) CHECK_MESSAGE(parts == 15, pump << " is cut: " << parts << " parts");
  }
  // the same on the exact engine, whose checks the copies' layers are checked with again
  EngineOptions exact;
  exact.kind = EngineKind::exact;
  copies.clear();
  const Plan on_meshes = plan_assembly(a, options, exact);
  test::expect_plan_verifies(a, on_meshes, dir / "exact.plan.json");
  CHECK(makespan_of(on_meshes, 3) == makespan_lower_bound(a.parts.size(), 3));
  CHECK_FALSE(copies.empty());
  const Plan paper = plan_assembly(a, PlanOptions{}, EngineOptions{});
  CHECK(makespan_of(paper, 3) > 2 * makespan_of(plan, 3));
  // and `blockplan plan` with no options is this plan: the default objective is the makespan's
  const auto r = test::run_cli("plan " + dir.string() + " -q --out " + (dir / "cli.plan.json").string(), "tiled_cli");
  REQUIRE(r.exit_code == 0);
  const auto written = nlohmann::json::parse(test::read_text(dir / "cli.plan.json"));
  CHECK(written["method"] == kMakespanMethod);
  CHECK(written["schedule"][2]["robots"] == 3);
  CHECK(written["schedule"][2]["makespan"] == makespan_lower_bound(a.parts.size(), 3));
}

TEST_CASE("copies a generator wrote part by part in place (a brick wall) are solved once and moved") {
  // each brick is a mesh of its own in the world frame, as `generate` writes it: the search knows
  // the copies by their meshes, not by a shared file, and takes their subtrees from one another
  GenerateRequest request;
  request.kind = GeneratedKind::bricks;
  request.parts = 100;
  const Assembly a = assembly_of(generate(request));
  PlanOptions options = makespan_options(3);
  std::size_t copies = 0;
  options.explain = [&copies](const std::string& line) {
    if (line.rfind("makespan ", 0) == 0 && line.find(": a copy of ") != std::string::npos) ++copies;
  };
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  const Plan plan = plan_blocking_reduction(a, graph, *exact, options);
  test::expect_plan_verifies(a, graph, *exact, plan, test::scratch("makespan_wall_copies") / "plan.json");
  CHECK(copies > 0);
  CHECK(makespan_of(plan, 3) == makespan_lower_bound(a.parts.size(), 3));
}

namespace {

/// A voxel engine that finds every sweep free (rays as the exact engine traces them): what the
/// search proposes on its word must still be checked before a plan takes it.
class CredulousEngine final : public GeometryEngine {
 public:
  explicit CredulousEngine(const GeometryEngine& exact) : exact_(exact) {}
  EngineKind kind() const override { return EngineKind::voxel; }
  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    exact_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest&) const override { return {}; }
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    return exact_.obstacles_met(request);
  }
  double resolution() const override { return 1; }

 private:
  const GeometryEngine& exact_;
};

/// `inner` as it is but with no proposing engine: the search checks every layer it weighs.
class UnproposingEngine final : public GeometryEngine {
 public:
  explicit UnproposingEngine(const GeometryEngine& inner) : inner_(inner) {}
  EngineKind kind() const override { return inner_.kind(); }
  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    inner_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest& request) const override { return inner_.sweep(request); }
  Look first_look(const SweepRequest& request) const override { return inner_.first_look(request); }
  SweepHit settle(const SweepRequest& request, const SweepHit& first) const override {
    return inner_.settle(request, first);
  }
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    return inner_.obstacles_met(request);
  }
  double resolution() const override { return inner_.resolution(); }

 private:
  const GeometryEngine& inner_;
};

}  // namespace

TEST_CASE("the search weighs layers on the voxels' free sweeps, and plans only with sweeps checked exactly") {
  const Assembly a = tower(2);
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  const auto cube0 = static_cast<std::size_t>(a.find_part("cube0"));
  CHECK(exact->proposing() == nullptr);
  SUBCASE("a proposal's free sweep, then the same sweep overturned exactly: proposals see it blocked since") {
    const CredulousEngine credulous(*exact);
    SweepTally tally;
    const auto confirmed = make_confirmed_engine(credulous, *exact, &tally);
    const GeometryEngine* proposing = confirmed->proposing();
    REQUIRE(proposing != nullptr);
    SweepRequest down;  // cube0 into the base
    down.moving = {cube0};
    down.obstacle.assign(a.parts.size(), 1);
    down.obstacle[cube0] = 0;
    down.direction = {0, 0, -1};
    down.distance = 20;
    down.tolerance = graph.distance_tolerance;
    const GeometryEngine::Look proposed = proposing->first_look(down);
    CHECK(proposed.settled);
    CHECK(proposed.hit.free());
    CHECK(tally.free_proposed == 1);
    CHECK(tally.free_overturned == 0);
    CHECK_FALSE(confirmed->sweep(down).free());
    CHECK(tally.free_overturned == 1);
    const GeometryEngine::Look again = proposing->first_look(down);
    CHECK_FALSE(again.settled);
    CHECK(proposing->settle(down, again.hit).part == static_cast<int>(a.find_part("base")));
    CHECK_FALSE(proposing->sweep(down).free());
    CHECK(tally.free_proposed == 1);
  }
  SUBCASE("proposals that are all wrong: every layer the search keeps is checked, and the plan is the exact one's") {
    for (const Case& product : {products::module_box(), products::motor_driver()}) {
      CAPTURE(product.name);
      const Assembly p = assembly_of(product);
      const LiaisonGraph g = find_contacts(p);
      const auto exact_p = make_exact_engine(p);
      const CredulousEngine credulous(*exact_p);
      SweepTally tally;
      const auto confirmed = make_confirmed_engine(credulous, *exact_p, &tally);
      const Plan plan = plan_blocking_reduction(p, g, *confirmed, makespan_options(3));
      CHECK(tally.free_proposed > 0);
      CHECK(tally.free_overturned > 0);
      test::expect_plan_verifies(p, g, *exact_p, plan,
                                 test::scratch("makespan_credulous_" + product.name) / "plan.json");
      CHECK(makespan_of(plan, 3) == makespan_of(plan_blocking_reduction(p, g, *exact_p, makespan_options(3)), 3));
    }
  }
  SUBCASE("real voxels: the same plan as checking every layer weighed, with fewer exact sweeps") {
    const Assembly p = assembly_of(products::module_box());
    const LiaisonGraph g = find_contacts(p);
    const auto exact_p = make_exact_engine(p);
    const EngineSetup voxels = make_engine(p, EngineKind::voxel, {});
    SweepTally proposing_tally, checking_tally;
    const auto confirmed = make_confirmed_engine(*voxels.engine, *exact_p, &proposing_tally);
    const auto checked_all = make_confirmed_engine(*voxels.engine, *exact_p, &checking_tally);
    const UnproposingEngine unproposing(*checked_all);
    const Plan plan = plan_blocking_reduction(p, g, *confirmed, makespan_options(3));
    const Plan checked = plan_blocking_reduction(p, g, unproposing, makespan_options(3));
    CHECK(proposing_tally.free_proposed > 0);
    CHECK(checking_tally.free_proposed == 0);
    CHECK(proposing_tally.free_confirmed < checking_tally.free_confirmed);
    REQUIRE(plan.steps.size() == checked.steps.size());
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
      CAPTURE(k);
      CHECK(plan.steps[k].moving == checked.steps[k].moving);
      CHECK((plan.steps[k].direction - checked.steps[k].direction).norm() == 0);
    }
    test::expect_plan_verifies(p, g, *exact_p, plan, test::scratch("makespan_proposing") / "plan.json");
  }
}

TEST_CASE("makespan on the command line: explain names the winner, compare has the family and the bound") {
  const std::string md = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  const auto dir = test::scratch("makespan_cli");
  auto r = test::run_cli(
      "plan " + md + " --engine exact --objective makespan --robots 2 --explain --out " + (dir / "plan.json").string(),
      "makespan_explain");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("makespan {") != std::string::npos);
  CHECK(r.out.find(" finishes in 4 on 2 robots (bound 4)") != std::string::npos);
  CHECK(read_plan_tree(dir / "plan.json").method == kMakespanMethod);
  // progress listening while the search works on subassemblies not in the tree yet (the sanitized
  // run catches a look-up of a node that is not there)
  r = test::run_cli("plan " + md + " -q --engine exact --objective makespan --progress always", "makespan_progress");
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("blockplan plan: done in ") != std::string::npos);
  r = test::run_cli(
      "plan " + md + " --engine exact --objective makespan --exhaustive --explain -o " + (dir / "x.json").string(),
      "makespan_exhaustive");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("exhaustive: ") != std::string::npos);
  r = test::run_cli("compare " + md + " --engine exact --robots 1,2,3 --csv " + (dir / "c.csv").string(),
                    "makespan_compare");
  REQUIRE(r.exit_code == 0);
  const std::string csv = test::read_text(dir / "c.csv");
  for (const char* row :
       {"makespan,1,7,", "makespan,2,4,", "makespan,3,4,", "lower-bound,1,7,", "lower-bound,2,4,", "lower-bound,3,4,"})
    CHECK(csv.find(row) != std::string::npos);
}

TEST_CASE("makespan usage errors") {
  const std::string md = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  for (const char* args :
       {" --objective makespan --paper-strict", " --objective makespan --method morato",
        " --objective paper --exhaustive", " --objective fastest", " --objective makespan --robots 0", " --robots 0",
        " --paper-strict --robots 2", " --method belhadj --width 2", " --objective paper --width 3"}) {
    CAPTURE(args);
    const auto r = test::run_cli("plan " + md + " -q --engine exact" + args, "makespan_usage");
    CHECK(r.exit_code == 2);
  }
  // a makespan option under the paper's objective would change nothing: refused, not ignored
  const auto ignored = test::run_cli("plan " + md + " -q --objective paper --robots 2", "makespan_ignored");
  CHECK(ignored.exit_code == 2);
  CHECK(ignored.err.find("--robots, --width and --exhaustive apply to the makespan objective (the default), not to "
                         "the paper's") != std::string::npos);
  // without an objective they apply to the default's
  const std::filesystem::path out = test::scratch("makespan_default_robots") / "plan.json";
  REQUIRE(test::run_cli("plan " + md + " -q --engine exact --robots 2 --out " + out.string(), "makespan_robots")
              .exit_code == 0);
  CHECK(nlohmann::json::parse(test::read_text(out))["method"] == kMakespanMethod);
  // the exhaustive search stops above kExhaustiveUpTo parts, saying so
  GenerateRequest request;
  request.parts = 20;
  const Assembly a = assembly_of(generate(request));
  REQUIRE(a.parts.size() > kExhaustiveUpTo);
  try {
    plan_assembly(a, makespan_options(2, true), exact_engine());
    FAIL("expected a limit error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::limit);
    CHECK(std::string(e.what()).find("up to 16 parts") != std::string::npos);
  }
}

}  // namespace makespan_tests
