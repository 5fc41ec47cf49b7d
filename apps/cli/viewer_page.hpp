// The page `blockplan view` writes: the viewer (apps/viewer: three.js and our script, bundled and
// inlined at build time) with the plan's glTF and steps inlined, so that it opens from disk offline.
#pragma once

#include <string>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/gltf_export.hpp"
#include "blockplan/plan_motion.hpp"
#include "blockplan/report.hpp"

namespace blockplan::cli {

/// The HTML. `gltf` is export_gltf(assembly, motion); `tree` and `steps` are the plan's.
std::string viewer_page(const Assembly& assembly, const PlanTree& tree, const std::vector<PlanStep>& steps,
                        const PlanMotion& motion, const GltfExport& gltf);

}  // namespace blockplan::cli
