// The sampled sweep, verify's second opinion, and the penetration sweep that settles where it and
// the exact engine disagree: analytic distances, what each kind of ray catches, agreement with the
// exact engine's sweeps on every fixture and product, and verify refusing a step an engine let through.
#include <doctest/doctest.h>
#include <omp.h>

#include <cmath>

#include "blockplan/cases.hpp"
#include "blockplan/generate.hpp"
#include "blockplan/mesh.hpp"
#include "blockplan/penetration_sweep.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/report.hpp"
#include "blockplan/sampled_sweep.hpp"
#include "blockplan/verify.hpp"
#include "support.hpp"

namespace check_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

SampledSweepResult sweep(const Assembly& a, const std::vector<std::size_t>& moving, const Vector3d& direction,
                         double tolerance, double spacing = 0) {
  SampledSweepRequest q;
  q.moving = moving;
  for (std::size_t p = 0; p < a.parts.size(); ++p)
    if (std::find(moving.begin(), moving.end(), p) == moving.end()) q.reference.push_back(p);
  q.direction = direction;
  q.gravity = a.gravity;
  q.tolerance = tolerance;
  q.spacing = spacing;
  return sampled_sweep(a, q);
}

/// An engine that sees nothing in the way: every sweep free (what a broken engine would answer).
class BlindEngine : public GeometryEngine {
 public:
  explicit BlindEngine(const GeometryEngine& inner) : inner_(inner) {}
  EngineKind kind() const override { return inner_.kind(); }
  void trace(const Vector3d& origin, const Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    inner_.trace(origin, direction, t_max, out);
  }
  SweepHit sweep(const SweepRequest&) const override { return {}; }
  double resolution() const override { return inner_.resolution(); }

 private:
  const GeometryEngine& inner_;
};

/// A 10 mm cube on a plate, under a block 20 mm above it.
Assembly cube_under_block() {
  return make_assembly("gap", Units::mm,
                       {{"plate", make_box({-20, -20, -5}, {40, 40, 0})},
                        {"cube", make_box({0, 0, 0}, {10, 10, 10})},
                        {"block", make_box({-5, -5, 30}, {15, 15, 40})}});
}

}  // namespace

TEST_CASE("a gap of g: blocked after g + ε, by either kind of ray; sideways and upward free") {
  const Assembly a = cube_under_block();
  const double eps = 0.05;
  const SampledSweepResult up = sweep(a, {1}, {0, 0, 1}, eps);
  CHECK_FALSE(up.free);
  CHECK(up.blocking_part == 2);
  CHECK(up.blocked_at == doctest::Approx(20 + eps).epsilon(1e-12));
  CHECK(up.rays > 100);
  // sliding along the plate it touches
  const SampledSweepResult side = sweep(a, {1}, {1, 0, 0}, eps);
  CHECK(side.free);
  CHECK_FALSE(side.floor);
  // down: into the plate at once (ε deep)
  const SampledSweepResult down = sweep(a, {1}, {0, 0, -1}, eps);
  CHECK_FALSE(down.free);
  CHECK(down.blocking_part == 0);
  CHECK(down.blocked_at == doctest::Approx(eps).epsilon(1e-9));
  // the block leaves upward; the cube with the block on top of it too
  CHECK(sweep(a, {2}, {0, 0, 1}, eps).free);
  CHECK(sweep(a, {1, 2}, {0, 0, 1}, eps).free);
  // the same answer on one thread
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const SampledSweepResult one = sweep(a, {1}, {0, 0, 1}, eps);
  omp_set_num_threads(threads);
  CHECK(one.blocked_at == up.blocked_at);
  CHECK(one.blocking_part == up.blocking_part);
  CHECK(one.rays == up.rays);
}

TEST_CASE("a pin thinner than the sample spacing in a plate's way: the pin's own samples find it") {
  // the plate's samples are 4 mm apart; the pin is 0.5 mm across, standing in the plate's path
  const Assembly a = make_assembly("pin", Units::mm,
                                   {{"floor", make_box({-50, -50, -5}, {150, 50, 0})},
                                    {"plate", make_box({0, -20, 0}, {40, 20, 10})},
                                    {"pin", make_box({80.1, 1.3, 0}, {80.6, 1.8, 30})}});
  const SampledSweepResult r = sweep(a, {1}, {1, 0, 0}, 0.01, 4);
  CHECK_FALSE(r.free);
  CHECK(r.blocking_part == 2);
  CHECK(r.blocked_at == doctest::Approx(40.1 + 0.01).epsilon(1e-9));
  // and the pin, moving, meets the plate
  const SampledSweepResult back = sweep(a, {2}, {-1, 0, 0}, 0.01, 4);
  CHECK_FALSE(back.free);
  CHECK(back.blocking_part == 1);
}

TEST_CASE("the floor: free of the rest but below the lowest point; a fastened pair does not collide") {
  // a cube on the floor under an arch (one part of three blocks), leaving along the arch's opening
  TriMesh arch = make_box({0, 0, 0}, {5, 10, 19.99});
  append(arch, make_box({25, 0, 0}, {30, 10, 19.99}));
  append(arch, make_box({0, 0, 20}, {30, 10, 25}));
  const Assembly a = make_assembly("floor", Units::mm, {{"arch", arch}, {"cube", make_box({10, 0, 0}, {20, 10, 10})}});
  const SampledSweepResult down_out = sweep(a, {1}, Vector3d(0, 1, -0.2), 0.01);
  CHECK_FALSE(down_out.free);
  CHECK(down_out.floor);
  CHECK(down_out.blocking_part == -1);
  CHECK(sweep(a, {1}, Vector3d(0, 1, 0.2), 0.01).free);
  CHECK(sweep(a, {1}, Vector3d(0, 1, 0), 0.01).free);
  CHECK(sweep(a, {1}, Vector3d(0, 0, 1), 0.01).blocking_part == 0);  // up into the arch's top

  // a pin pressed 0.2 mm deep into a block's face, then pushed sideways: blocked, unless the pair is a joint
  Assembly pressed =
      make_assembly("pressed", Units::mm,
                    {{"block", make_box({0, 0, 0}, {20, 20, 10})}, {"pin", make_box({8, 8, 9.8}, {12, 12, 30})}});
  Joint fit;  // the loader takes a layer this thin for a slight overlap, not a fit: the joint by hand
  fit.a = 0, fit.b = 1, fit.kind = JointKind::planar, fit.axis = {0, 0, 1};
  pressed.joints = {fit};
  CHECK(sweep(pressed, {1}, {1, 0, 0}, 0.01).free);
  CHECK(sweep(pressed, {1}, {0, 0, 1}, 0.01).free);
  pressed.joints.clear();
  const SampledSweepResult sideways = sweep(pressed, {1}, {1, 0, 0}, 0.01);
  CHECK_FALSE(sideways.free);
  CHECK(sideways.blocking_part == 0);
  CHECK(sweep(pressed, {1}, {0, 0, 1}, 0.01).free);  // along the fit: it only leaves the block
}

TEST_CASE("the sampled sweep agrees with the exact engine on every fixture and product, every part, 26 directions" *
          test::native_only) {
  std::vector<Case> cases = fixtures::all();
  cases.push_back(products::motor_driver());
  cases.push_back(products::module_box());
  std::size_t compared = 0, disagreements = 0;
  for (const Case& c : cases) {
    const Assembly a = assembly_of(c);
    const LiaisonGraph graph = find_contacts(a);
    const auto exact = make_exact_engine(a);
    const double tol = graph.distance_tolerance;
    for (std::size_t p = 0; p < a.parts.size(); ++p)
      for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
          for (int z = -1; z <= 1; ++z) {
            if (!x && !y && !z) continue;
            const Vector3d u = Vector3d(x, y, z).normalized();
            SweepRequest q;
            q.moving = {p};
            q.obstacle.assign(a.parts.size(), 1);
            q.obstacle[p] = 0;
            q.direction = u;
            q.tolerance = tol;
            Box3 rest;
            for (std::size_t r = 0; r < a.parts.size(); ++r)
              if (r != p) rest.extend(a.parts[r].mass.bounds);
            q.distance = clearing_distance(a.parts[p].mass.bounds, rest, u);
            const SweepHit hit = exact->sweep(q);
            const SampledSweepResult s = sweep(a, {p}, u, tol);
            const bool sampled_blocked = !s.free && !s.floor;
            ++compared;
            if (sampled_blocked != !hit.free()) {
              ++disagreements;
              MESSAGE(c.name << ": " << a.parts[p].name << " along (" << x << ", " << y << ", " << z << "): exact "
                             << (hit.free() ? "free" : "blocked by " + a.parts[hit.part].name) << ", sampled "
                             << (sampled_blocked ? "blocked by " + a.parts[s.blocking_part].name : "free"));
            }
          }
  }
  MESSAGE(compared << " sweeps compared");
  CHECK(compared > 1000);
  CHECK(disagreements == 0);
}

TEST_CASE(
    "verify reports a step an engine let through: the sampled sweep sees the block, the penetration sweep measures "
    "it") {
  const Assembly a = cube_under_block();
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  const BlindEngine blind(*exact);
  // the cube first, upward, through the block; then the block, then the plate is alone
  std::vector<PlanStep> steps(2);
  steps[0].moving = {"cube"};
  steps[0].direction = {0, 0, 1};
  steps[0].gravity = a.gravity;
  steps[1].moving = {"block"};
  steps[1].direction = {0, 0, 1};
  steps[1].gravity = a.gravity;
  // the penetration sweep settles it: the plan is invalid at step 0
  const Verdict fooled = verify_plan(a, graph, blind, steps);
  CHECK(fooled.settled.empty());
  CHECK_FALSE(fooled.valid);
  CHECK(fooled.step == 0);
  CHECK(fooled.reason.find("step 0: {cube}") != std::string::npos);
  CHECK(fooled.reason.find("meets 'block' after 20.0") != std::string::npos);  // 20 mm + ε
  CHECK(fooled.reason.find("penetration sweep") != std::string::npos);
  // the honest engine refuses it itself
  const Verdict honest = verify_plan(a, graph, *exact, steps);
  CHECK_FALSE(honest.valid);
  CHECK(honest.step == 0);
  CHECK(honest.reason.find("penetration sweep") == std::string::npos);
  // the other order verifies under both
  std::swap(steps[0], steps[1]);
  for (const GeometryEngine* engine : std::vector<const GeometryEngine*>{&blind, exact.get()}) {
    const Verdict v = verify_plan(a, graph, *engine, steps);
    CHECK(v.valid);
    CHECK(v.settled.empty());
  }
}

namespace {

/// A plate thinner than 2ε on a block, sliding off it over a second block 0.3ε lower: nothing
/// touches on the way. The sampled sweep's samples on the plate's top, moved ε inside, come out
/// under its bottom, inside the first block, and meet the second block's side: a false "blocked".
Assembly thin_plate(double eps) {
  return make_assembly("thin plate", Units::mm,
                       {{"high block", make_box({0, 0, -10}, {20, 20, 0})},
                        {"low block", make_box({20, 0, -10}, {60, 20, -0.3 * eps})},
                        {"plate", make_box({2, 2, 0}, {8, 8, 0.5 * eps})}});
}

}  // namespace

TEST_CASE("a wall thinner than 2ε fools the sampled sweep; the penetration sweep settles it free" * test::native_only) {
  const double eps = 0.1;
  const Assembly a = thin_plate(eps);
  const SampledSweepResult fooled = sweep(a, {2}, {1, 0, 0}, eps);
  REQUIRE_FALSE(fooled.free);
  CHECK(fooled.blocking_part == 1);
  CHECK(fooled.blocked_at >= 12 + eps);  // the low block's side, ε on, from the sample nearest the front
  CHECK(fooled.blocked_at <= 12 + eps + fooled.spacing);
  PenetrationRequest q;
  q.moving = {2};
  q.reference = {0, 1};
  q.direction = {1, 0, 0};
  q.gravity = a.gravity;
  q.tolerance = eps;
  const PenetrationResult settled = penetration_sweep(a, q);
  CHECK(settled.free);
  CHECK(settled.deepest < 1e-9);  // it only slides on the high block's top
  CHECK(settled.points > 100);
  // pressed 2ε into the low block's level it collides, with the low block, where it reaches it
  q.direction = Vector3d(1, 0, -0.05).normalized();
  const PenetrationResult dipped = penetration_sweep(a, q);
  CHECK_FALSE(dipped.free);
  CHECK(dipped.blocking_part == 0);  // into the high block first: the plate's bottom goes down at once
  q.direction = {0, 0, -1};
  const PenetrationResult down = penetration_sweep(a, q);
  CHECK_FALSE(down.free);
  CHECK(down.blocking_part == 0);
  CHECK(down.blocked_at == doctest::Approx(eps).epsilon(1e-6));
  // verify, given the exact engine's plan of it, prints the settled verdict
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  std::vector<PlanStep> steps(2);
  steps[0].moving = {"plate"};
  steps[0].direction = {1, 0, 0};
  steps[0].gravity = a.gravity;
  steps[1].moving = {"low block"};
  steps[1].direction = {1, 0, 0};
  steps[1].gravity = a.gravity;
  RemovalOptions options;
  options.tolerance = eps;
  const Verdict v = verify_plan(a, graph, *exact, steps, options);
  CHECK(v.valid);
  REQUIRE(v.settled.size() == 1);
  CHECK(v.settled[0].find("step 0: {plate}") != std::string::npos);
  CHECK(v.settled[0].find("free by the penetration sweep") != std::string::npos);
}

TEST_CASE("the penetration sweep: a gap of g is blocked after g + ε, a fit deepened by less than ε is free") {
  const Assembly a = cube_under_block();
  const double eps = 0.05;
  PenetrationRequest q;
  q.moving = {1};
  q.reference = {0, 2};
  q.spacing = 0.2;
  q.direction = {0, 0, 1};
  q.gravity = a.gravity;
  q.tolerance = eps;
  const PenetrationResult up = penetration_sweep(a, q);
  CHECK_FALSE(up.free);
  CHECK(up.blocking_part == 2);
  CHECK(up.blocked_at == doctest::Approx(20 + eps).epsilon(1e-6));
  CHECK(up.deepest >= eps);
  q.direction = {1, 0, 0};
  CHECK(penetration_sweep(a, q).free);
  // the same answer on one thread
  q.direction = {0, 0, 1};
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const PenetrationResult one = penetration_sweep(a, q);
  omp_set_num_threads(threads);
  CHECK(one.blocked_at == up.blocked_at);
  CHECK(one.points == up.points);

  // a pin 0.2 mm deep in a block (a modelling overlap), leaving along a line that deepens it by
  // less than ε (free) and by more (blocked)
  const Assembly pressed =
      make_assembly("pressed", Units::mm,
                    {{"block", make_box({0, 0, 0}, {20, 20, 10})}, {"pin", make_box({8, 8, 9.8}, {12, 12, 30})}});
  PenetrationRequest p;
  p.moving = {1};
  p.reference = {0};
  p.tolerance = 0.05;
  p.spacing = 0.1;
  p.direction = Vector3d(0, 0, 1);
  const PenetrationResult out = penetration_sweep(pressed, p);
  CHECK(out.free);
  CHECK(out.deepest < 1e-9);
  p.direction = Vector3d(1, 0, 0);  // sideways: the pin's buried end ploughs through the block
  const PenetrationResult plough = penetration_sweep(pressed, p);
  CHECK_FALSE(plough.free);
  CHECK(plough.blocking_part == 0);
  // The new overlap is the buried end's slab, as wide as the pin has gone: no point lies ε inside
  // it (ε inside the pin, ε clear of the pin's start) before 2ε. The block's top, ahead of the pin,
  // has a sample between ε and ε + spacing ahead, inside the pin by ε once the pin has gone 2ε +
  // spacing at most.
  CHECK(plough.blocked_at >= 2 * p.tolerance - 1e-9);
  CHECK(plough.blocked_at <= 2 * p.tolerance + p.spacing + 1e-9);
}

TEST_CASE("a tab modelled into a block's side: free while drawing it out shrinks the overlap, blocked once it grows") {
  // The tab's end lies 2 mm inside the block's side and overlaps the block's bottom 1.5 mm (a
  // thousand times ε, 0.8 % of the tab: a modelling overlap validation lets through). Drawn
  // out and down, what they share only shrinks, though the block's bottom sinks deeper inside the
  // tab (a point 0.5 mm in at the start, 1 mm at half a millimetre down): no collision. Drawn out
  // and up, the tab's top digs into the block.
  const Assembly a =
      make_assembly("tab", Units::mm,
                    {{"block", make_box({0, 0, 5}, {20, 20, 10})}, {"tab", make_box({18, 8, 4.5}, {200, 12, 6.5})}});
  const double eps = 0.05;
  PenetrationRequest q;
  q.moving = {1};
  q.reference = {0};
  q.spacing = 0.1;
  q.gravity = a.gravity;
  q.tolerance = eps;
  q.direction = Vector3d(1, 0, -1).normalized();
  q.gravity = -q.direction;  // the floor is not what is tested
  const PenetrationResult down = penetration_sweep(a, q);
  CHECK(down.free);
  CHECK(down.deepest < 1e-9);
  q.direction = Vector3d(1, 0, 1).normalized();
  q.gravity = -q.direction;
  const PenetrationResult up = penetration_sweep(a, q);
  CHECK_FALSE(up.free);
  CHECK(up.blocking_part == 0);
  // The new overlap is a slab on the tab's top as thick as the tab has risen. The top's points at
  // the buried end lie 1.5 mm deep in the block from the start and leave the tab's start pose as
  // it rises: ε clear of it after it rose ε (found to within the walk's shortest step, ε/64).
  CHECK(up.blocked_at / std::sqrt(2.0) >= eps - 1e-9);
  CHECK(up.blocked_at / std::sqrt(2.0) <= eps * (1 + 1.0 / 32));
  // the exact engine decides both the same way
  const auto exact = make_exact_engine(a);
  SweepRequest s;
  s.moving = {1};
  s.obstacle = {1, 0};
  s.tolerance = eps;
  s.distance = 40;
  s.direction = Vector3d(1, 0, -1).normalized();
  CHECK(exact->sweep(s).free());
  s.direction = Vector3d(1, 0, 1).normalized();
  const SweepHit hit = exact->sweep(s);
  CHECK(hit.part == 0);
  CHECK(hit.distance <= up.blocked_at);
}

TEST_CASE("the rc-car's shock-absorber support drawn out of the battery box it is modelled into: free (real CAD)" *
          test::native_only) {
  // The support's end lies 1 mm inside the box's wall (62.7 mm³ shared); both are shells curved
  // round the same axis. Drawn out along the rc-car plan's step (0, −1, −1)/√2, the box's surface
  // sinks deeper inside the support while what they share shrinks: the penetration sweep used to
  // call it a collision after 0.18 mm that the exact engine had not seen.
  const Assembly a = load_assembly(test::real_cad("tab-in-box"));
  const int support = a.find_part("TXT-1 - Chassis-1 Demi chassis-2 G2 support amortisseur-1"),
            box = a.find_part("TXT-1 - C2 boitier batterie-1");
  REQUIRE(support >= 0);
  REQUIRE(box >= 0);
  const LiaisonGraph graph = find_contacts(a);
  const double eps = graph.distance_tolerance;
  const Vector3d u = Vector3d(0, -1, -1).normalized();
  PenetrationRequest q;
  q.moving = {static_cast<std::size_t>(support)};
  q.reference = {static_cast<std::size_t>(box)};
  q.direction = u;
  q.gravity = -u;  // drawn upwards: the floor is not what is tested
  q.tolerance = eps;
  const PenetrationResult out = penetration_sweep(a, q);
  CHECK(out.free);
  CHECK(out.deepest < eps);
  const auto exact = make_exact_engine(a);
  SweepRequest s;
  s.moving = q.moving;
  s.obstacle.assign(a.parts.size(), 0);
  s.obstacle[static_cast<std::size_t>(box)] = 1;
  s.tolerance = eps;
  s.direction = u;
  s.distance = 200;
  CHECK(exact->sweep(s).free());
  // and verify, replaying it, finds no collision
  std::vector<PlanStep> steps(1);
  steps[0].moving = {a.parts[static_cast<std::size_t>(support)].name};
  steps[0].direction = u;
  steps[0].gravity = -u;
  steps[0].held = true;  // the box alone does not stand that way up
  RemovalOptions options;
  const Verdict v = verify_plan(a, graph, *exact, steps, options);
  CAPTURE(v.reason);
  CHECK(v.valid);
  for (const std::string& line : v.settled) CHECK(line.find("free by the penetration sweep") != std::string::npos);
}

TEST_CASE("a threaded bolt leaving its plain hole along the axis: no collision by any check (real CAD)" *
          test::native_only) {
  // pump-threaded's Bolt10 and Ext-Shaft: the thread crests poke 0.009 mm through the 64-sided
  // hole's flats from the start. The sampled sweep used to find a collision after 16.26 mm: a
  // sample on a sliver of the shaft's face, a hair from the hole's rim of a neighbouring
  // triangle, taken for ε deep.
  const Assembly a = load_assembly(test::real_cad("bolt-in-shaft"));
  const LiaisonGraph graph = find_contacts(a);
  const int bolt = a.find_part("PumpWithRealBoltsAndNuts - Bolt10"),
            shaft = a.find_part("PumpWithRealBoltsAndNuts - Ext-Shaft");
  REQUIRE(bolt >= 0);
  REQUIRE(shaft >= 0);
  const auto exact = make_exact_engine(a);
  RemovalRequest r;
  r.moving = {static_cast<std::size_t>(bolt)};
  r.reference = {static_cast<std::size_t>(shaft)};
  r.gravity = a.gravity;
  RemovalOptions options;
  options.check_stability = false;  // the shaft alone does not stand; the sweep is what is tested
  const Removal removal = check_removal(a, graph, *exact, r, options);
  CAPTURE(enum_name(removal.verdict));
  REQUIRE(removal.removable());
  const double eps = graph.distance_tolerance;
  SampledSweepRequest s;
  s.moving = r.moving;
  s.reference = r.reference;
  s.direction = removal.direction;
  s.gravity = removal.gravity;
  s.tolerance = eps;
  CHECK(sampled_sweep(a, s).free);
  PenetrationRequest p;
  p.moving = r.moving;
  p.reference = r.reference;
  p.direction = removal.direction;
  p.gravity = removal.gravity;
  p.tolerance = eps;
  const PenetrationResult settled = penetration_sweep(a, p);
  CHECK(settled.free);
  // the deepest points, where a crest of the thread crosses a flat of the hole, well under ε
  CHECK(settled.deepest > 0.005);
  CHECK(settled.deepest < 0.05);
  CHECK(settled.deepest < eps);
}

TEST_CASE(
    "a part whose triangles are all narrower than 2ε still sweeps: the exact engine meets what the samples meet") {
  // a 0.2 mm pin of 32 facets on a plate, a block 5 mm above it; ε is 0.055 mm here (5e-4 of the
  // diagonal), wider than any of the pin's triangles. The exact sweep shrank every prism by ε on
  // all sides and so swept nothing; the sampled sweep saw the block (found on a random assembly).
  // The pin under the block's centre, where the block's bottom triangles meet (its triangles are
  // clipped by those triangles' prisms), and 5 mm off it, inside one of them (decided unclipped).
  for (const Vector3d& at : {Vector3d(0, 0, 0), Vector3d(5, 0, 0)}) {
    CAPTURE(at.x());
    const Assembly a = make_assembly("pin", Units::mm,
                                     {{"plate", make_box({-50, -50, -5}, {50, 50, 0})},
                                      {"pin", make_cylinder(at, 0.1, 0.2, 32)},
                                      {"block", make_box({-10, -10, 5.2}, {10, 10, 15})}});
    const LiaisonGraph graph = find_contacts(a);
    const double eps = graph.distance_tolerance;
    REQUIRE(eps > 2 * 0.1 * std::sin(M_PI / 32));  // every side facet and cap sector narrower than 2ε
    const auto exact = make_exact_engine(a);
    SweepRequest q;
    q.moving = {1};
    q.obstacle = {0, 0, 1};
    q.direction = {0, 0, 1};
    q.distance = 20;
    q.tolerance = eps;
    const SweepHit hit = exact->sweep(q);
    CHECK(hit.part == 2);
    CHECK(hit.distance == doctest::Approx(5).epsilon(1e-6));  // where the faces meet; the samples, ε deeper
    const SampledSweepResult s = sweep(a, {1}, {0, 0, 1}, eps);
    CHECK(s.blocking_part == 2);
    CHECK(s.blocked_at == doctest::Approx(5 + eps).epsilon(1e-6));
    // sideways along the plate it slides: free on both
    q.direction = {1, 0, 0};
    q.distance = 60;
    CHECK(exact->sweep(q).free());
    CHECK(sweep(a, {1}, {1, 0, 0}, eps).free);
  }
}

TEST_CASE("a block coming down onto such a pin meets it, whatever else its prism's queries find first") {
  // the pin is an obstacle now: its prisms back along the motion are empty once shrunk, so only
  // the prism of the block's bottom (one triangle) meets it. Its queries find a decoy pin first (a
  // lower index, the same triangles in the same order), inside the triangle's box but not under
  // it; each triangle is tested once per prism, and the pin's must not pass for the decoy's.
  // Missed, the block would land on the plate, 0.2 mm lower.
  const TriMesh block = make_prism({{-10, -10}, {10, -10}, {10, 10}}, {}, 5.2, 15);
  const Assembly a = make_assembly("pins", Units::mm,
                                   {{"plate", make_box({-50, -50, -5}, {50, 50, 0})},
                                    {"decoy", make_cylinder({-5, 5, 0}, 0.1, 0.2, 32)},
                                    {"pin", make_cylinder({5, -5, 0}, 0.1, 0.2, 32)},
                                    {"block", block}});
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  SweepRequest q;
  q.moving = {3};
  q.obstacle = {1, 1, 1, 0};
  q.direction = {0, 0, -1};
  q.distance = 20;
  q.tolerance = graph.distance_tolerance;
  const SweepHit hit = exact->sweep(q);
  CHECK(hit.part == 2);
  CHECK(hit.distance == doctest::Approx(5).epsilon(1e-6));
}

TEST_CASE("verify checks steps side by side and still reports the first invalid one, for any thread count") {
  const Assembly a = assembly_of(generate({GeneratedKind::tower, 40, 2}));
  const LiaisonGraph graph = find_contacts(a);
  const auto exact = make_exact_engine(a);
  const Plan plan = plan_assembly(a, PlanOptions{});
  const std::vector<PlanStep> steps = plan_steps(a, plan);
  REQUIRE(steps.size() >= 30);  // several blocks of steps on two threads
  std::vector<PlanStep> reversed = steps, unknown = steps, both = steps;
  reversed[21].direction = -reversed[21].direction;  // into what it rested on
  unknown[23].moving = {"nobody"};
  both[21] = reversed[21];
  both[23] = unknown[23];
  const int before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    omp_set_num_threads(threads);
    const Verdict v = verify_plan(a, graph, *exact, steps);
    CHECK(v.valid);
    CHECK(v.steps_checked == static_cast<int>(steps.size()));
    const Verdict r = verify_plan(a, graph, *exact, reversed);
    CHECK_FALSE(r.valid);
    CHECK(r.step == 21);
    CHECK(r.reason.rfind("step 21: ", 0) == 0);
    // a later step naming a part the assembly lacks is not reached
    const Verdict b = verify_plan(a, graph, *exact, both);
    CHECK(b.step == 21);
    CHECK(b.reason == r.reason);
    CHECK_THROWS_WITH_AS(verify_plan(a, graph, *exact, unknown), doctest::Contains("step 23 moves part 'nobody'"),
                         Error);
  }
  omp_set_num_threads(before);
}

}  // namespace check_tests
