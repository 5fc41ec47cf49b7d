#include "blockplan/gltf_export.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "blockplan/error.hpp"
#include "blockplan/voxel.hpp"
#include "tinygltf.hpp"

namespace blockplan {
namespace {

/// A part's mesh in a frame of its own: rest maps it to its place in the assembly (model units).
struct LocalMesh {
  Vertices vertices;
  Eigen::Isometry3d rest = Eigen::Isometry3d::Identity();
};

/// The part's world mesh brought back through its pose, then moved so that its box starts at 0:
/// instances of one file, and parts that are copies of each other moved, come out equal.
LocalMesh local_mesh(const Part& part) {
  const Eigen::Isometry3d pose = part.pose.isometry();
  LocalMesh out;
  out.vertices =
      (part.mesh.vertices * pose.linear()).rowwise() - (pose.linear().transpose() * pose.translation()).transpose();
  const Eigen::RowVector3d corner = out.vertices.colwise().minCoeff();
  out.vertices.rowwise() -= corner;
  out.rest = pose * Eigen::Translation3d(corner.transpose());
  return out;
}

double srgb_to_linear(std::uint8_t c) {
  const double s = c / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

class GltfWriter {
 public:
  explicit GltfWriter(double metres) : metres_(metres) {
    model_.asset.version = "2.0";
    model_.asset.generator = "blockplan";
    model_.buffers.emplace_back();
  }

  /// Appends `bytes` as a buffer view (4-byte aligned) and an accessor over it.
  int add_accessor(const void* bytes, std::size_t size, int component, int type, std::size_t count, int target,
                   std::vector<double> min = {}, std::vector<double> max = {}) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    data.insert(data.end(), static_cast<const unsigned char*>(bytes), static_cast<const unsigned char*>(bytes) + size);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    accessor.componentType = component;
    accessor.type = type;
    accessor.count = count;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int add_floats(const std::vector<float>& values, int type, int components, int target, bool bounds) {
    std::vector<double> min, max;
    if (bounds) {
      min.assign(components, INFINITY);
      max.assign(components, -INFINITY);
      for (std::size_t i = 0; i < values.size(); ++i) {
        min[i % components] = std::min<double>(min[i % components], values[i]);
        max[i % components] = std::max<double>(max[i % components], values[i]);
      }
    }
    return add_accessor(values.data(), values.size() * sizeof(float), TINYGLTF_COMPONENT_TYPE_FLOAT, type,
                        values.size() / components, target, min, max);
  }

  /// Positions and indices of one shape; returns (positions, indices) accessors.
  std::pair<int, int> add_geometry(const Vertices& vertices, const Triangles& triangles) {
    std::vector<float> positions(vertices.size());
    for (Eigen::Index v = 0; v < vertices.rows(); ++v)
      for (int k = 0; k < 3; ++k) positions[3 * v + k] = static_cast<float>(vertices(v, k) * metres_);
    std::vector<std::uint32_t> indices(triangles.size());
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
      for (int k = 0; k < 3; ++k) indices[3 * t + k] = static_cast<std::uint32_t>(triangles(t, k));
    const int p = add_floats(positions, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    const int i =
        add_accessor(indices.data(), indices.size() * sizeof(std::uint32_t), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                     TINYGLTF_TYPE_SCALAR, indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return {p, i};
  }

  /// A rigid transform in model units as a node's translation (metres) and rotation.
  void set_transform(tinygltf::Node& node, const Eigen::Isometry3d& t) const {
    const Eigen::Vector3d x = t.translation() * metres_;
    const Eigen::Quaterniond q(t.rotation());
    if (x.squaredNorm() > 0) node.translation = {x.x(), x.y(), x.z()};
    if (std::abs(q.w()) < 1) node.rotation = {q.x(), q.y(), q.z(), q.w()};
  }

  double metres() const { return metres_; }
  tinygltf::Model& model() { return model_; }

 private:
  double metres_;
  tinygltf::Model model_;
};

/// Shape identity up to float noise: vertex and triangle counts, triangles, and coordinates
/// rounded to `quantum` (a part whose coordinates straddle a rounding boundary only misses sharing).
using ShapeKey = std::tuple<Eigen::Index, Eigen::Index, std::size_t>;
ShapeKey shape_key(const LocalMesh& m, const Triangles& triangles, double quantum) {
  std::size_t h = 1469598103934665603ull;
  auto mix = [&h](long long v) { h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull; };
  for (Eigen::Index i = 0; i < m.vertices.size(); ++i) mix(std::llround(m.vertices.data()[i] / quantum));
  for (Eigen::Index i = 0; i < triangles.size(); ++i) mix(triangles.data()[i]);
  return {m.vertices.rows(), triangles.rows(), h};
}

/// A shape, shared by the parts that have it: whose local mesh it is, and its accessors.
struct Shape {
  std::size_t part;
  int positions, indices;
};

/// Each part's shape (`shape_of`), one geometry per distinct shape: the same triangles, and
/// vertices within `quantum` of each other in the part's own frame.
std::vector<Shape> shared_shapes(const Assembly& a, const std::vector<LocalMesh>& locals, GltfWriter& w,
                                 std::vector<int>& shape_of) {
  const double quantum = std::max(1e-12, 1e-7 * a.bounds().diagonal().norm());
  std::vector<Shape> shapes;
  std::map<ShapeKey, std::vector<std::size_t>> shapes_by_key;
  shape_of.assign(a.parts.size(), -1);
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const Triangles& triangles = a.parts[p].mesh.triangles;
    std::vector<std::size_t>& same_key = shapes_by_key[shape_key(locals[p], triangles, quantum)];
    for (std::size_t s : same_key) {
      const std::size_t q = shapes[s].part;
      if (triangles == a.parts[q].mesh.triangles &&
          (locals[p].vertices - locals[q].vertices).cwiseAbs().maxCoeff() <= quantum) {
        shape_of[p] = static_cast<int>(s);
        break;
      }
    }
    if (shape_of[p] >= 0) continue;
    const auto [positions, indices] = w.add_geometry(locals[p].vertices, triangles);
    shapes.push_back({p, positions, indices});
    shape_of[p] = static_cast<int>(shapes.size()) - 1;
    same_key.push_back(shapes.size() - 1);
  }
  return shapes;
}

/// A material and a mesh per part, in part order (mesh p is part p's).
void add_part_meshes(const Assembly& a, const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                     tinygltf::Model& model) {
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    tinygltf::Material material;
    material.name = a.parts[p].name;
    const auto rgb = part_colour(p);
    material.pbrMetallicRoughness.baseColorFactor = {srgb_to_linear(rgb[0]), srgb_to_linear(rgb[1]),
                                                     srgb_to_linear(rgb[2]), 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.6;
    model.materials.push_back(material);
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = shapes[shape_of[p]].positions;
    primitive.indices = shapes[shape_of[p]].indices;
    primitive.material = static_cast<int>(p);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = a.parts[p].name;
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);
  }
}

/// Where a motion node's part rests in its own frame (identity for a subassembly's node).
Eigen::Isometry3d rest_of(const MotionNode& n, const std::vector<LocalMesh>& locals) {
  return n.part >= 0 ? locals[n.part].rest : Eigen::Isometry3d::Identity();
}

/// The scene root (gravity turned to glTF's −y), then the motion's nodes in its order (node i + 1
/// is motion.nodes[i]), each at its first key.
void add_nodes(const Assembly& a, const PlanMotion& motion, const std::vector<LocalMesh>& locals, GltfWriter& w) {
  tinygltf::Model& model = w.model();
  tinygltf::Node root;
  root.name = a.name;
  const Eigen::Quaterniond up = Eigen::Quaterniond::FromTwoVectors(a.gravity.normalized(), Eigen::Vector3d(0, -1, 0));
  if (std::abs(up.w()) < 1) root.rotation = {up.x(), up.y(), up.z(), up.w()};
  root.children = {1};
  model.nodes.push_back(root);
  for (const MotionNode& n : motion.nodes) {
    tinygltf::Node node;
    node.name = n.name;
    for (int c : n.children) node.children.push_back(c + 1);
    if (n.part >= 0) node.mesh = n.part;  // add_part_meshes: mesh p is part p's
    w.set_transform(node, motion_transform(n, 0) * rest_of(n, locals));
    model.nodes.push_back(node);
  }
}

/// Motion node i's keys as channels of `animation`: its translation, and its rotation where it turns.
void add_channels(const MotionNode& n, std::size_t i, const std::vector<LocalMesh>& locals, GltfWriter& w,
                  tinygltf::Animation& animation) {
  std::vector<float> times, translations, rotations;
  bool turns = false;
  const Eigen::Isometry3d rest = rest_of(n, locals);
  const Eigen::Quaterniond first = n.keys.front().rotation;
  for (const MotionKey& k : n.keys) {
    const Eigen::Isometry3d t = k.isometry() * rest;
    times.push_back(static_cast<float>(k.time));
    const Eigen::Vector3d x = t.translation() * w.metres();
    translations.insert(translations.end(), {float(x.x()), float(x.y()), float(x.z())});
    const Eigen::Quaterniond q(t.rotation());
    rotations.insert(rotations.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
    turns = turns || k.rotation.angularDistance(first) > 1e-9;
  }
  const int input = w.add_floats(times, TINYGLTF_TYPE_SCALAR, 1, 0, true);
  auto add_channel = [&](const std::vector<float>& values, int type, int components, const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = w.add_floats(values, type, components, 0, false);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = static_cast<int>(i) + 1;
    channel.target_path = path;
    animation.channels.push_back(channel);
  };
  add_channel(translations, TINYGLTF_TYPE_VEC3, 3, "translation");
  if (turns) add_channel(rotations, TINYGLTF_TYPE_VEC4, 4, "rotation");
}

}  // namespace

GltfExport export_gltf(const Assembly& a, const PlanMotion& motion) {
  BP_CHECK(!motion.nodes.empty(), usage, "no motion to export");
  GltfWriter w(metres_per_unit(a.units));
  tinygltf::Model& model = w.model();
  GltfExport out;
  std::vector<LocalMesh> locals(a.parts.size());
  for (std::size_t p = 0; p < a.parts.size(); ++p) locals[p] = local_mesh(a.parts[p]);
  std::vector<int> shape_of;
  const std::vector<Shape> shapes = shared_shapes(a, locals, w, shape_of);
  out.geometries = shapes.size();
  add_part_meshes(a, shapes, shape_of, model);
  add_nodes(a, motion, locals, w);
  // the animation: a channel per moving node for translation, another where it turns
  tinygltf::Animation animation;
  animation.name = "disassembly";
  for (std::size_t i = 0; i < motion.nodes.size(); ++i)
    if (motion.nodes[i].keys.size() >= 2) add_channels(motion.nodes[i], i, locals, w, animation);
  out.channels = animation.channels.size();
  if (!animation.channels.empty()) model.animations.push_back(animation);
  tinygltf::Scene scene;
  scene.name = a.name;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  out.nodes = model.nodes.size();
  std::ostringstream bytes;
  tinygltf::TinyGLTF gltf;
  BP_CHECK(gltf.WriteGltfSceneToStream(&model, bytes, false, true), internal, "tinygltf could not write the glTF");
  out.glb = bytes.str();
  return out;
}

}  // namespace blockplan
