// What a plan's pictures show (render.hpp draws them): the assembly, each disassembly step, the
// exploded view, and one part's removal cone with its shells (the paper's Figs. 1–3).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/progress.hpp"
#include "blockplan/render.hpp"
#include "blockplan/report.hpp"

namespace blockplan {

/// The whole assembly, every part in its colour, with the legend.
Picture assembly_picture(const Assembly& assembly);

/// The subassembly each step acts on (moving set and reference, sorted), replayed from the steps
/// as verify does. Throws Error(input) when a step names a part the assembly does not have.
std::vector<std::vector<std::size_t>> step_subassemblies(const Assembly& assembly, const std::vector<PlanStep>& steps);

/// Step k (0-based): the moving set in its colours, the rest of its subassembly dimmed, everything
/// else hidden, an arrow along the removal direction, notes saying what moves and whether the
/// subassembly was turned over first; seen with gravity pointing down the picture.
Picture step_picture(const Assembly& assembly, const std::vector<PlanStep>& steps,
                     const std::vector<std::vector<std::size_t>>& subassemblies, std::size_t k);

/// How far a step's set is shown to move, model units: its direction times its distance, and at
/// least the set's own size (half the largest part diagonal among it), so that a set already clear
/// of the rest (distance 0) is still seen to leave. Error(input) for a part the assembly lacks.
Eigen::Vector3d removal_shift(const Assembly& assembly, const PlanStep& step);

/// Every part shifted along the removal paths of the steps that moved it (removal_shift of each
/// step that moved it, added up).
Picture exploded_picture(const Assembly& assembly, const std::vector<PlanStep>& steps);

struct ConePictureOptions {
  int rays = 48;           ///< cone directions drawn as lines
  int shell_points = 600;  ///< directions sampled on each shell
  int shells = 4;          ///< shells from the part's size out to three times it
};

/// Part `part` with its removal cone against every other part (rays from the centroid) and shells
/// over the cone: a shell point blue where it is free, red where it lies inside another part; the
/// other parts dimmed. `engine` answers the shells (the exact engine for the paper's figures).
Picture cone_picture(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                     std::size_t part, const ConePictureOptions& options = {});

/// Writes assembly.png, step-NN.png (NN from 01) and exploded.png into `dir` (created); returns the
/// files written, in that order. `progress` hears of each picture ("pictures", k of steps + 2).
std::vector<std::filesystem::path> render_plan(const Assembly& assembly, const std::vector<PlanStep>& steps,
                                               const std::filesystem::path& dir, const RenderOptions& options = {},
                                               const ProgressSink& progress = {});

}  // namespace blockplan
