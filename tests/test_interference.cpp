// Interference fits: which overlaps are fits (thread, press fit, planar) and which are modelling
// errors, and what a fastened joint does downstream — its contact normals, its freedom, its removal.
#include <doctest/doctest.h>

#include <cmath>

#include "blockplan/assembly.hpp"
#include "blockplan/contact.hpp"
#include "blockplan/error.hpp"
#include "blockplan/freedom.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/interference.hpp"
#include "blockplan/mesh_io.hpp"
#include "blockplan/overlap.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/voxel.hpp"
#include "support.hpp"

namespace interference_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
using Eigen::Vector3d;

namespace {

constexpr int kSegments = 48;

/// A bolt standing on its head at the origin's (20, 20): head r = 7, z ∈ [0, 5]; shank z ∈ [5, 25]
/// with ring-shaped thread ridges between r = 3.4 and 4.0, pitch 1 (flanks slanted like a thread's).
TriMesh threaded_bolt() {
  Polygon2 profile = {{0, 0}, {7, 0}, {7, 5}, {3.4, 5}};
  for (double z = 5; z < 25 - 1e-9; z += 1) profile.push_back({4.0, z + 0.5}), profile.push_back({3.4, z + 1});
  profile.push_back({0, 25});
  return make_lathe({20, 20, 0}, profile, kSegments);
}

/// A nut z ∈ [10, 18] whose plain bore (r = 3.5) is below the bolt's crests: threads at nominal size.
TriMesh nut() { return make_lathe({20, 20, 0}, {{3.5, 10}, {9, 10}, {9, 18}, {3.5, 18}}, kSegments); }

/// A 40 × 40 plate z ∈ [5, 10] on the bolt's head, with a clearance hole r = 4.5 for the shank.
TriMesh plate() {
  return make_prism(rectangle({0, 0}, {40, 40}), {{circle_polygon({20, 20}, 4.5, kSegments), 5, 10}}, 5, 10);
}

Assembly bolted(const LoadOptions& options = {}) {
  return make_assembly("bolted", Units::mm, {{"plate", plate()}, {"bolt", threaded_bolt()}, {"nut", nut()}}, options);
}

double overlap_volume(const TriMesh& a, const TriMesh& b) {
  const auto o = find_overlaps({&a, &b});
  return o.empty() ? 0 : o.front().volume;
}

}  // namespace

TEST_CASE("a bolt threaded into a nut at nominal size is a thread around the bolt's axis") {
  const TriMesh bolt = threaded_bolt(), n = nut();
  const double v = overlap_volume(bolt, n);
  REQUIRE(v > 0);
  const InterferenceShape s = classify_interference(bolt, n, v);
  REQUIRE_MESSAGE(s.fit, s.reason);
  CHECK(s.joint.kind == JointKind::thread);
  CHECK(std::abs(s.joint.axis.z()) > 1 - 1e-6);
  CHECK((s.joint.point.head<2>() - Eigen::Vector2d(20, 20)).norm() < 1e-3);
  // the layer is the ridges' part beyond r = 3.5: at most 0.5 deep
  CHECK(s.joint.depth > 0.05);
  CHECK(s.joint.depth < 0.5);
  CHECK(s.volume_fraction < 0.25);
}

TEST_CASE("a pin pressed into an undersized hole is a press fit; a part pressed onto a face is planar") {
  const TriMesh block =
      make_prism(rectangle({0, 0}, {30, 30}), {{circle_polygon({15, 15}, 4.0, kSegments), 0, 10}}, 0, 10);
  const TriMesh pin = make_cylinder({15, 15, -5}, 4.05, 20, kSegments);
  const InterferenceShape press = classify_interference(block, pin, overlap_volume(block, pin));
  REQUIRE_MESSAGE(press.fit, press.reason);
  CHECK(press.joint.kind == JointKind::press_fit);
  CHECK(press.joint.axis.z() > 1 - 1e-6);
  // the ring between the two 48-gons, 10 long, is 0.05 thick
  CHECK(press.joint.depth == doctest::Approx(0.05 * std::cos(M_PI / kSegments)).epsilon(0.05));

  const TriMesh base = make_box({0, 0, 0}, {40, 40, 10});
  const TriMesh cap = make_box({10, 10, 9.9}, {30, 30, 19.9});  // 0.1 into the base
  const InterferenceShape planar = classify_interference(base, cap, overlap_volume(base, cap));
  REQUIRE_MESSAGE(planar.fit, planar.reason);
  CHECK(planar.joint.kind == JointKind::planar);
  CHECK((planar.joint.axis - Vector3d(0, 0, 1)).norm() < 1e-9);  // from the base into the cap
  CHECK(planar.joint.volume == doctest::Approx(40).epsilon(1e-6));
}

TEST_CASE("modelling errors are not fits: a part inside another, a thick overlap") {
  const TriMesh big = make_box({0, 0, 0}, {40, 40, 40}), small = make_box({10, 10, 10}, {20, 20, 20});
  const InterferenceShape inside = classify_interference(big, small, overlap_volume(big, small));
  CHECK_FALSE(inside.fit);
  CHECK(inside.reason.find("one part lies inside the other") != std::string::npos);
  CHECK(inside.volume_fraction == doctest::Approx(1));

  const TriMesh sunk = make_box({10, 10, 37}, {30, 30, 49});  // 3 mm into the big box's top
  const InterferenceShape thick = classify_interference(big, sunk, overlap_volume(big, sunk));
  CHECK_FALSE(thick.fit);
  CHECK(thick.reason.find("thick") != std::string::npos);
}

TEST_CASE("copies of a bolted pair side by side share its overlaps and its fits, moved") {
  // the plate, bolt and nut written once and named by a second set of parts moved a non-integer way
  const auto dir = test::scratch("interference_copies");
  write_mesh(dir / "plate.stl", plate());
  write_mesh(dir / "bolt.stl", threaded_bolt());
  write_mesh(dir / "nut.stl", nut());
  test::write_text(dir / "assembly.json", R"({
    "name": "two bolted", "units": "mm",
    "parts": [
      {"name": "plate", "mesh": "plate.stl"}, {"name": "bolt", "mesh": "bolt.stl"}, {"name": "nut", "mesh": "nut.stl"},
      {"name": "plate 2", "mesh": "plate.stl", "pose": {"translation": [50.123456789, 1.0, 0]}},
      {"name": "bolt 2", "mesh": "bolt.stl", "pose": {"translation": [50.123456789, 1.0, 0]}},
      {"name": "nut 2", "mesh": "nut.stl", "pose": {"translation": [50.123456789, 1.0, 0]}}
    ]})");
  const Assembly a = load_assembly(dir);
  const Vector3d shift(50.123456789, 1.0, 0);
  REQUIRE(a.joints.size() == 2);
  const Joint &first = a.joints[0], &copy = a.joints[1];
  CHECK(first.a == 1);
  CHECK(first.b == 2);
  CHECK(copy.a == 4);
  CHECK(copy.b == 5);
  CHECK(copy.kind == first.kind);
  CHECK(copy.axis == first.axis);  // to the bit
  CHECK(copy.point == first.point + shift);
  CHECK(copy.volume == first.volume);
  CHECK(copy.depth == first.depth);
  // the copy's own classification, to the sampling's accuracy
  const InterferenceShape own = classify_interference(a.parts[4].mesh, a.parts[5].mesh, copy.volume);
  REQUIRE(own.fit);
  CHECK(own.joint.kind == copy.kind);
  CHECK(std::abs(own.joint.axis.dot(copy.axis)) > 1 - 1e-9);
  CHECK((own.joint.point - copy.point).norm() < 1e-3);

  // find_overlaps: a pair of copies moved alike takes its first pair's volume; moved apart, its own
  const TriMesh bolt = threaded_bolt(), n = nut();
  TriMesh bolt2 = bolt, nut2 = n, nut3 = n;
  bolt2.vertices.rowwise() += shift.transpose();
  nut2.vertices.rowwise() += shift.transpose();
  nut3.vertices.rowwise() += (shift + Vector3d(0, 0, 0.5)).transpose();
  OverlapOptions alike;
  alike.copy_of = {0, 1, 0, 1};
  alike.moved_by = {Vector3d::Zero(), Vector3d::Zero(), shift, shift};
  const std::vector<Overlap> shared = find_overlaps({&bolt, &n, &bolt2, &nut2}, alike);
  REQUIRE(shared.size() == 2);
  CHECK(shared[1].volume == shared[0].volume);
  CHECK(shared[0].copy_of == 0);
  CHECK(shared[1].copy_of == 0);
  OverlapOptions apart = alike;
  apart.moved_by[3] = shift + Vector3d(0, 0, 0.5);
  const std::vector<Overlap> own_volumes = find_overlaps({&bolt, &n, &bolt2, &nut3}, apart);
  REQUIRE(own_volumes.size() == 2);
  CHECK(own_volumes[1].volume == overlap_volume(bolt2, nut3));
  CHECK(own_volumes[1].volume != own_volumes[0].volume);
  CHECK(own_volumes[1].copy_of == 1);
}

TEST_CASE("a fastened joint: loaded with a warning, its contact leaves the axis free, the nut unscrews upward") {
  const Assembly a = bolted();
  REQUIRE(a.joints.size() == 1);
  const Joint& j = a.joints[0];
  CHECK(a.parts[j.a].name == "bolt");
  CHECK(a.parts[j.b].name == "nut");
  CHECK(a.joint_between(2, 1) == &j);
  CHECK(a.joint_between(0, 1) == nullptr);
  bool warned = false;
  for (const Finding& w : a.warnings)
    warned |= w.kind == "joint" && w.message.find("as a thread around the axis") != std::string::npos;
  CHECK(warned);

  const LiaisonGraph graph = find_contacts(a);
  const Contact* c = graph.find(1, 2);
  REQUIRE(c != nullptr);
  CHECK(c->normals.size() == 16);
  for (const ContactNormal& n : c->normals) CHECK(std::abs(n.direction.dot(j.axis)) < 1e-12);
  // against the bolt alone the nut slides along the axis both ways; the plate below leaves only up
  CHECK(local_freedom(constraint_normals(graph, std::vector<std::size_t>{2}, std::vector<std::size_t>{1})).type ==
        FreedomType::line);
  const Freedom nut_free =
      local_freedom(constraint_normals(graph, std::vector<std::size_t>{2}, std::vector<std::size_t>{0, 1}));
  CHECK(nut_free.type == FreedomType::ray);
  CHECK(nut_free.axis.z() > 1 - 1e-9);

  for (const EngineKind kind : {EngineKind::exact, EngineKind::voxel}) {
    CAPTURE(enum_name(kind));
    const EngineSetup setup = make_engine(a, kind, VoxelOptions{}, kind == EngineKind::voxel);
    RemovalRequest request;
    request.moving = {2};
    request.reference = {0, 1};
    const Removal r = check_removal(a, graph, *setup.engine, request);
    CHECK(r.removable());
    CHECK(r.direction.z() > 1 - 1e-9);
    CHECK(r.distance >= 7 - 1e-9);  // from z = 18 past the bolt's end at 25
  }
}

TEST_CASE("--interference error refuses the fit; every fault of every part is reported in one run") {
  LoadOptions strict;
  strict.interference = InterferencePolicy::error;
  CHECK_THROWS_WITH_AS(bolted(strict), doctest::Contains("as a thread around the axis"), Error);

  // three faults in three parts: an open mesh, a NaN, a part inside another
  TriMesh open = make_box({50, 0, 0}, {60, 10, 10});
  open.triangles.conservativeResize(10, 3);
  TriMesh nan = make_box({70, 0, 0}, {80, 10, 10});
  nan.vertices(3, 2) = std::nan("");
  const std::vector<PartMesh> parts = {{"base", make_box({0, 0, 0}, {40, 40, 40})},
                                       {"open", open},
                                       {"nan", nan},
                                       {"inside", make_box({10, 10, 10}, {20, 20, 20})}};
  LoadOptions keep_going;
  keep_going.keep_going = true;
  const Assembly a = make_assembly("faulty", Units::mm, parts, keep_going);
  REQUIRE(a.faults.size() == 3);
  CHECK(a.faults[0].part == "base");
  CHECK(a.faults[0].kind == "overlap");
  CHECK(a.faults[1].part == "open");
  CHECK(a.faults[1].kind == "open-mesh");
  CHECK(a.faults[2].part == "nan");
  CHECK(a.faults[2].kind == "non-finite");
  CHECK_THROWS_WITH_AS(make_assembly("faulty", Units::mm, parts), doctest::Contains("(and 2 more faults"), Error);
}

}  // namespace interference_tests
