// The plan as glTF, read back with tinygltf as any viewer would: one node per part and per
// subassembly, every part's vertices where the assembly has them (in metres, gravity along −y),
// shapes shared, a material per part in the pictures' colours, and one animation whose keyframes
// carry each step's set along its direction by its distance, in the pose the step is taken in.
// The motion it is written from (plan_motion) refuses plans that do not fit; the CLI writes both
// the .glb and the viewer page.
#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "blockplan/cases.hpp"
#include "blockplan/error.hpp"
#include "blockplan/gltf_export.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/plan_pictures.hpp"
#include "blockplan/primitives.hpp"
#include "blockplan/voxel.hpp"
#include "support.hpp"
#include "tinygltf.hpp"

namespace gltf_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
namespace fs = std::filesystem;

namespace {

struct Exported {
  Assembly assembly;
  std::vector<PlanStep> steps;
  PlanTree tree;
  PlanMotion motion;
  GltfExport gltf;
  tinygltf::Model model;
};

/// Plans `a` (exact engine), writes and reads plan.json back as the CLI does, exports, loads.
Exported export_planned(Assembly a, const std::string& tag) {
  Exported e;
  EngineOptions engine;
  engine.kind = EngineKind::exact;
  const Plan plan = plan_assembly(a, {}, engine);
  const fs::path file = test::scratch("gltf-" + tag) / "plan.json";
  write_plan_json(file, a, plan);
  e.steps = read_plan_steps(file);
  e.tree = read_plan_tree(file);
  e.motion = plan_motion(a, e.steps, e.tree);
  e.gltf = export_gltf(a, e.motion);
  std::string err, warn;
  tinygltf::TinyGLTF loader;
  REQUIRE_MESSAGE(
      loader.LoadBinaryFromMemory(&e.model, &err, &warn, reinterpret_cast<const unsigned char*>(e.gltf.glb.data()),
                                  static_cast<unsigned>(e.gltf.glb.size())),
      err);
  CHECK_MESSAGE(warn.empty(), warn);
  e.assembly = std::move(a);
  return e;
}

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[accessor];
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  const int components = tinygltf::GetNumComponentsInType(a.type);
  REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
  std::vector<float> out(a.count * components);
  std::memcpy(out.data(), m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(float));
  return out;
}

Eigen::Isometry3d node_transform(const tinygltf::Node& n) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (n.translation.size() == 3) t.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) t.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  return t;
}

/// The animated channels of node `node` at `time`, the node's own TRS where none is animated.
Eigen::Isometry3d animated_transform(const tinygltf::Model& m, int node, double time) {
  const tinygltf::Node& n = m.nodes[node];
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (n.translation.size() == 3) x = Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]);
  if (n.rotation.size() == 4) q = Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
  for (const tinygltf::Animation& animation : m.animations)
    for (const tinygltf::AnimationChannel& c : animation.channels) {
      if (c.target_node != node) continue;
      const tinygltf::AnimationSampler& s = animation.samplers[c.sampler];
      const std::vector<float> times = floats(m, s.input), values = floats(m, s.output);
      std::size_t k = 0;
      while (k + 1 < times.size() && times[k + 1] <= time) ++k;
      const double f = k + 1 < times.size() ? std::clamp((time - times[k]) / (times[k + 1] - times[k]), 0.0, 1.0) : 0;
      const std::size_t k1 = std::min(k + 1, times.size() - 1);
      if (c.target_path == "translation") {
        const Eigen::Vector3d a(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
        const Eigen::Vector3d b(values[3 * k1], values[3 * k1 + 1], values[3 * k1 + 2]);
        x = a + f * (b - a);
      } else if (c.target_path == "rotation") {
        const Eigen::Quaterniond a(values[4 * k + 3], values[4 * k], values[4 * k + 1], values[4 * k + 2]);
        const Eigen::Quaterniond b(values[4 * k1 + 3], values[4 * k1], values[4 * k1 + 1], values[4 * k1 + 2]);
        q = a.slerp(f, b);
      }
    }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(x).rotate(q.normalized());
  return t;
}

/// Node `node`'s transform into the assembly's frame (under the scene root, metres) at `time`.
Eigen::Isometry3d in_assembly_frame(const tinygltf::Model& m, const std::vector<int>& parent, int node, double time) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int n = node; n > 0; n = parent[n]) t = animated_transform(m, n, time) * t;
  return t;
}

std::vector<int> parents(const tinygltf::Model& m) {
  std::vector<int> parent(m.nodes.size(), -1);
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children) parent[c] = static_cast<int>(i);
  return parent;
}

/// The vertices of the part that node `node` draws, in the assembly frame at `time` (metres).
std::vector<Eigen::Vector3d> vertices_at(const Exported& e, const std::vector<int>& parent, int node, double time) {
  const tinygltf::Model& m = e.model;
  const std::vector<float> p = floats(m, m.meshes[m.nodes[node].mesh].primitives[0].attributes.at("POSITION"));
  const Eigen::Isometry3d t = in_assembly_frame(m, parent, node, time);
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < p.size(); i += 3) out.push_back(t * Eigen::Vector3d(p[i], p[i + 1], p[i + 2]));
  return out;
}

/// The glTF nodes drawing parts under glTF node `node`.
void part_nodes(const tinygltf::Model& m, int node, std::vector<int>& out) {
  if (m.nodes[node].mesh >= 0) out.push_back(node);
  for (int c : m.nodes[node].children) part_nodes(m, c, out);
}

void check_export(const Exported& e) {
  const Assembly& a = e.assembly;
  const tinygltf::Model& m = e.model;
  const double metres = metres_per_unit(a.units);
  const double size = a.bounds().diagonal().norm() * metres;
  const std::vector<int> parent = parents(m);

  // nodes: the root, every tree node, every part once, named as the plan names them
  REQUIRE(m.nodes.size() == 1 + e.motion.nodes.size());
  CHECK(e.gltf.nodes == m.nodes.size());
  CHECK(m.nodes[0].name == a.name);
  CHECK(m.scenes.size() == 1);
  std::size_t groups = 0;
  for (std::size_t id = 0; id < e.tree.parts.size(); ++id) groups += !e.tree.jobs.children[id].empty();
  std::vector<int> drawn;
  part_nodes(m, 0, drawn);
  REQUIRE(drawn.size() == a.parts.size());
  std::size_t subassemblies = 0;
  for (const tinygltf::Node& n : m.nodes) subassemblies += n.name.rfind("subassembly ", 0) == 0;
  CHECK(subassemblies >= groups);
  CHECK(m.materials.size() == a.parts.size());

  // geometry: every part's vertices where the assembly has them, in metres; its colour
  for (int node : drawn) {
    const int p = a.find_part(m.nodes[node].name);
    REQUIRE_MESSAGE(p >= 0, m.nodes[node].name);
    const Part& part = a.parts[p];
    const std::vector<Eigen::Vector3d> v = vertices_at(e, parent, node, 0);
    REQUIRE(static_cast<Eigen::Index>(v.size()) == part.mesh.vertex_count());
    Box3 box;
    for (const Eigen::Vector3d& x : v) box.extend(x);
    CAPTURE(part.name);
    CHECK((box.min() - part.mass.bounds.min() * metres).norm() < 1e-6 * size);
    CHECK((box.max() - part.mass.bounds.max() * metres).norm() < 1e-6 * size);
    const tinygltf::Material& material = m.materials[m.meshes[m.nodes[node].mesh].primitives[0].material];
    CHECK(material.name == part.name);
    // glTF's colours are linear; the pictures' are sRGB
    const auto rgb = part_colour(static_cast<std::size_t>(p));
    for (int k = 0; k < 3; ++k) {
      const double srgb = rgb[k] / 255.0;
      const double linear = srgb <= 0.04045 ? srgb / 12.92 : std::pow((srgb + 0.055) / 1.055, 2.4);
      CHECK(material.pbrMetallicRoughness.baseColorFactor[k] == doctest::Approx(linear));
    }
  }
  // gravity down glTF's −y
  const Eigen::Isometry3d root = node_transform(m.nodes[0]);
  CHECK((root.rotation() * a.gravity - Eigen::Vector3d(0, -1, 0)).norm() < 1e-9);

  // the animation: each step's set moves by its shift, in the pose of its step (its gravity down)
  REQUIRE(m.animations.size() == 1);
  const tinygltf::Animation& animation = m.animations[0];
  CHECK(animation.name == "disassembly");
  CHECK(e.gltf.channels == animation.channels.size());
  REQUIRE(e.motion.steps.size() == e.steps.size());
  for (std::size_t k = 0; k < e.steps.size(); ++k) {
    const MotionStep& s = e.motion.steps[k];
    const int node = s.node + 1;
    CAPTURE(k);
    bool translated = false;
    for (const tinygltf::AnimationChannel& c : animation.channels)
      translated = translated || (c.target_node == node && c.target_path == "translation");
    CHECK(translated);
    const Eigen::Vector3d shift = removal_shift(a, e.steps[k]) * metres;
    CHECK((s.shift * metres - shift).norm() < 1e-9 * size);
    CHECK(shift.norm() >= e.steps[k].distance * metres * (1 - 1e-12));
    std::vector<int> moving;
    part_nodes(m, node, moving);
    REQUIRE(moving.size() == e.steps[k].moving.size());
    for (int part : moving) {
      const std::vector<Eigen::Vector3d> before = vertices_at(e, parent, part, s.move);
      const std::vector<Eigen::Vector3d> after = vertices_at(e, parent, part, s.end);
      const Eigen::Vector3d moved = after.front() - before.front();
      for (std::size_t i = 0; i < before.size(); ++i) REQUIRE((after[i] - before[i] - moved).norm() < 1e-5 * size);
      CHECK(moved.norm() == doctest::Approx(shift.norm()).epsilon(1e-5));
      // the set leaves at the angle to gravity its step says, with the step's gravity pointing down
      CHECK(moved.normalized().dot(a.gravity) ==
            doctest::Approx(e.steps[k].direction.dot(e.steps[k].gravity)).epsilon(1e-4));
    }
    // and nothing else moves during the move
    std::vector<int> all;
    part_nodes(m, 0, all);
    for (int other : all) {
      if (std::find(moving.begin(), moving.end(), other) != moving.end()) continue;
      const Eigen::Vector3d x0 = vertices_at(e, parent, other, s.move).front();
      const Eigen::Vector3d x1 = vertices_at(e, parent, other, s.end).front();
      REQUIRE((x1 - x0).norm() < 1e-6 * size);
    }
  }
}

}  // namespace

TEST_CASE("the motor driver and the module box as glTF: nodes, vertices, colours, every step's move") {
  for (const Case& c : {products::motor_driver(), products::module_box()}) {
    CAPTURE(c.name);
    const Exported e = export_planned(assembly_of(c), c.name);
    check_export(e);
    for (const MotionStep& s : e.motion.steps) CHECK_FALSE(s.turned);  // both come apart in their pose
    CHECK(e.motion.duration == doctest::Approx(e.steps.size()));
  }
}

TEST_CASE("a plan that turns subassemblies over (real CAD: the cube frame): rotations keep each pose") {
  const Assembly a = load_assembly(fs::path(BLOCKPLAN_SOURCE_ROOT) / "data/real-cad/cube-frame");
  const Exported e = export_planned(a, "cube-frame");
  check_export(e);
  std::size_t turns = 0, rotation_channels = 0;
  for (const MotionStep& s : e.motion.steps) turns += s.turned;
  for (const tinygltf::AnimationChannel& c : e.model.animations[0].channels)
    rotation_channels += c.target_path == "rotation";
  CHECK(turns >= 1);
  CHECK(rotation_channels >= turns);
  CHECK(e.motion.duration == doctest::Approx(e.steps.size() + turns));
  // the parts that turn together stay rigid: distances between them are kept mid-turn
  const std::vector<int> parent = parents(e.model);
  for (const MotionStep& s : e.motion.steps) {
    if (!s.turned) continue;
    std::vector<int> inside;
    part_nodes(e.model, s.subassembly + 1, inside);
    const double mid = (s.start + s.move) / 2;
    const Eigen::Vector3d a0 = vertices_at(e, parent, inside.front(), s.start).front();
    const Eigen::Vector3d b0 = vertices_at(e, parent, inside.back(), s.start).front();
    const Eigen::Vector3d a1 = vertices_at(e, parent, inside.front(), mid).front();
    const Eigen::Vector3d b1 = vertices_at(e, parent, inside.back(), mid).front();
    CHECK((a1 - b1).norm() == doctest::Approx((a0 - b0).norm()).epsilon(1e-4));
  }
  // the frame's 20 parts are a dozen bars and corners of few shapes
  CHECK(e.gltf.geometries < a.parts.size());
}

TEST_CASE("parts of one shape share one geometry, whatever their place") {
  std::vector<PartMesh> parts;
  parts.push_back({"plate", make_box({0, 0, 0}, {100, 40, 5})});
  parts.push_back({"cube_1", make_box({10, 10, 5}, {20, 20, 15})});
  parts.push_back({"cube_2", make_box({50, 10, 5}, {60, 20, 15})});
  parts.push_back({"tall", make_box({70, 10, 5}, {80, 20, 35})});
  const Exported e = export_planned(make_assembly("shared", Units::mm, parts), "shared");
  check_export(e);
  CHECK(e.gltf.geometries == 3);  // plate, the two cubes, the tall block
  const tinygltf::Model& m = e.model;
  int cube_1 = -1, cube_2 = -1;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes[i].name == "cube_1") cube_1 = static_cast<int>(i);
    if (m.nodes[i].name == "cube_2") cube_2 = static_cast<int>(i);
  }
  REQUIRE((cube_1 >= 0 && cube_2 >= 0));
  const auto& p1 = m.meshes[m.nodes[cube_1].mesh].primitives[0];
  const auto& p2 = m.meshes[m.nodes[cube_2].mesh].primitives[0];
  CHECK(p1.attributes.at("POSITION") == p2.attributes.at("POSITION"));
  CHECK(p1.indices == p2.indices);
  CHECK(p1.material != p2.material);
}

TEST_CASE("plans that do not fit the assembly or themselves are refused, naming what is wrong") {
  const Assembly a = assembly_of(products::module_box());
  EngineOptions engine;
  engine.kind = EngineKind::exact;
  const Plan plan = plan_assembly(a, {}, engine);
  const fs::path file = test::scratch("gltf-bad") / "plan.json";
  write_plan_json(file, a, plan);
  const std::vector<PlanStep> steps = read_plan_steps(file);
  const PlanTree tree = read_plan_tree(file);
  auto refused = [&](const std::vector<PlanStep>& s, const PlanTree& t) {
    try {
      plan_motion(a, s, t);
    } catch (const Error& error) {
      CHECK(error.category() == ErrorCategory::input);
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  CHECK(refused(steps, tree) == "accepted");
  std::vector<PlanStep> unknown = steps;
  unknown[0].moving = {"no_such_part"};
  CHECK(refused(unknown, tree).find("'no_such_part', which assembly 'module_box' does not have") != std::string::npos);
  std::vector<PlanStep> not_a_node = steps;
  not_a_node[0].moving.push_back(steps[1].moving.front());
  CHECK(refused(not_a_node, tree).find("no subassembly of the plan's tree") != std::string::npos);
  std::vector<PlanStep> twice = steps;
  twice.push_back(steps.front());
  CHECK(refused(twice, tree).find("a second time") != std::string::npos);

  // a part the tree leaves out (its leaf gone), one it has twice, one whose node and children disagree
  const std::string lost = steps.front().moving.front();
  PlanTree missing = tree;
  for (std::size_t id = 0; id < missing.parts.size(); ++id) {
    auto& parts = missing.parts[id];
    parts.erase(std::remove(parts.begin(), parts.end(), lost), parts.end());
    if (!parts.empty()) continue;
    for (auto& children : missing.jobs.children)
      children.erase(std::remove(children.begin(), children.end(), static_cast<int>(id)), children.end());
  }
  CHECK(refused(steps, missing).find("'" + lost + "' is in no leaf") != std::string::npos);
  PlanTree doubled = tree;
  for (std::size_t id = 0; id < doubled.parts.size(); ++id)
    if (doubled.jobs.children[id].empty() && doubled.parts[id].front() != lost) {
      doubled.parts[id].push_back(lost);
      break;
    }
  CHECK(refused(steps, doubled).find("'" + lost + "' is in more than one leaf") != std::string::npos);
  PlanTree disagree = tree;
  disagree.parts[0].pop_back();
  CHECK(refused(steps, disagree).find("tree node 0 holds") != std::string::npos);

  // a removed set taken apart before it has left
  const PlanMotion fine = plan_motion(a, steps, tree);
  bool found = false;
  for (std::size_t k = 0; k < steps.size() && !found; ++k)
    for (std::size_t j = k + 1; j < steps.size() && !found; ++j)
      if (fine.steps[j].subassembly == fine.steps[k].node) {
        std::vector<PlanStep> early = steps;
        std::swap(early[k], early[j]);
        CHECK(refused(early, tree).find("before that subassembly leaves") != std::string::npos);
        found = true;
      }
  CHECK(found);  // the module box's {lid, antenna_mast} leaves, then comes apart
}

TEST_CASE("blockplan export and view, as a user runs them") {
  const fs::path dir = test::scratch("gltf-cli");
  const std::string assembly = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/module_box";
  const std::string plan = (dir / "plan.json").string(), glb = (dir / "plan.glb").string();
  REQUIRE(test::run_cli("plan " + assembly + " -o " + plan + " -q", "gltf-plan").exit_code == 0);
  const test::RunResult exported = test::run_cli("export " + assembly + " " + plan + " --gltf " + glb, "gltf-export");
  CHECK(exported.exit_code == 0);
  CHECK(exported.out.find("12 parts") != std::string::npos);
  const std::string bytes = test::read_text(glb);
  REQUIRE(bytes.size() > 12);
  CHECK(bytes.substr(0, 4) == "glTF");

  const std::string html = (dir / "plan.html").string();
  const test::RunResult viewed = test::run_cli("view " + assembly + " " + plan + " --out " + html, "gltf-view");
  CHECK(viewed.exit_code == 0);
  const std::string page = test::read_text(html);
  CHECK(page.find("@BLOCKPLAN_") == std::string::npos);  // every placeholder filled
  CHECK(page.find("<title>module_box · blockplan</title>") != std::string::npos);
  CHECK(page.find("\"antenna_tip\"") != std::string::npos);
  // nothing to fetch: it opens offline
  CHECK(page.find("src=\"http") == std::string::npos);
  CHECK(page.find("<link") == std::string::npos);
  CHECK(page.find("import(") == std::string::npos);

  // the plan of another assembly: one line naming the plan, exit 3 (input)
  const std::string other = std::string(BLOCKPLAN_SOURCE_ROOT) + "/data/motor_driver";
  const test::RunResult wrong = test::run_cli("export " + other + " " + plan + " --gltf " + glb, "gltf-wrong");
  CHECK(wrong.exit_code == 3);
  CHECK(wrong.err.find(plan) != std::string::npos);
  CHECK(wrong.err.find("module_box") != std::string::npos);
  const test::RunResult missing =
      test::run_cli("view " + assembly + " " + dir.string() + "/none.json --out " + html, "gltf-none");
  CHECK(missing.exit_code == 3);
  CHECK(missing.err.find("none.json") != std::string::npos);
  const test::RunResult usage = test::run_cli("export " + assembly + " " + plan, "gltf-usage");
  CHECK(usage.exit_code == 2);
}

}  // namespace gltf_tests
