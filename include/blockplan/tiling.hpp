// Large assemblies built from real ones: copies of an assembly side by side on the floor, for
// measuring the planner at scale on real meshes (`blockplan generate tiled`).
#pragma once

#include <filesystem>
#include <string>

#include "blockplan/assembly.hpp"
#include "blockplan/progress.hpp"

namespace blockplan {

struct TilingRequest {
  std::filesystem::path unit;  ///< anything load_assembly reads: assembly.json, a directory, a STEP file
  LoadOptions load;            ///< how to read it (units, gravity, rigid groups)
  int rows = 2, columns = 2;   ///< copies along the floor's first and second axis, each 1..1000
  /// space between neighbouring copies, model units; negative: a tenth of the unit's larger extent
  /// on the floor
  double gap = -1;
};

/// Writes DIR/assembly.json with rows × columns copies of the unit (as loaded: repaired, rigid
/// groups joined) standing side by side on the plane across its gravity, and DIR/meshes/ with each
/// part's mesh once, in the unit's frame (binary STL: single precision, as exports mostly are): every copy of a part
/// names the same file, with its copy's offset as its pose (load_assembly reads a file named by many parts once). Parts
/// are named "r<i>c<j> <unit part>"; units and gravity are the unit's. Throws Error(input) when the unit does not load,
/// Error(usage) for a grid out of range or a negative gap given. Returns the file.
std::filesystem::path write_tiling(const std::filesystem::path& dir, const TilingRequest& request,
                                   const ProgressSink& progress = {});

}  // namespace blockplan
