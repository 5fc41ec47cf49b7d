// A plan as binary glTF 2.0 (.glb): the assembly's parts in their colours, the plan's tree as
// nested nodes, and the disassembly as one animation (plan_motion.hpp), which Blender, three.js and
// most viewers play; reversed, it is the assembly sequence.
#pragma once

#include <cstddef>
#include <string>

#include "blockplan/assembly.hpp"
#include "blockplan/plan_motion.hpp"

namespace blockplan {

/// What export_gltf wrote.
struct GltfExport {
  std::string glb;             ///< the file's bytes
  std::size_t nodes = 0;       ///< the scene root, a node per tree node and a node per part
  std::size_t geometries = 0;  ///< distinct vertex/index buffers: parts of one shape share one
  std::size_t channels = 0;    ///< animation channels (translation and rotation)
};

/// Node 0 is the scene root, named after the assembly, turned so that the assembly's gravity
/// points along glTF's −y (glTF is y-up); under it node i + 1 is motion.nodes[i]: a part node
/// (named as the part, with a mesh) or a group ("subassembly N" for tree node N). Coordinates in
/// metres. Parts whose meshes are the same shape up to their pose and a translation share one
/// geometry (a glTF mesh per part references it, since a glTF mesh carries its material); each
/// part has a material of its own, coloured as in the pictures (part_colour). One animation,
/// "disassembly", with a translation channel per node that moves and a rotation channel per node
/// that turns; times in seconds as `motion` has them.
GltfExport export_gltf(const Assembly& assembly, const PlanMotion& motion);

}  // namespace blockplan
