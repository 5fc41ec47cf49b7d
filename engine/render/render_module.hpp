// Internal: what the render module (libblockplan-render.so, render_vtk.cpp) offers; loaded by
// render_picture on first use (engine/module/module.hpp), so that PCL's visualizer and VTK's 113
// shared objects are mapped only by a process that draws.
#pragma once

#include <filesystem>
#include <vector>

#include "blockplan/render.hpp"
#include "module.hpp"

namespace blockplan {

using Colours = std::vector<Rgb>;  ///< by part index: part_rgb of each

namespace detail {

struct RenderModule {
  /// render_picture's drawing, once its arguments are checked and `png` can be written.
  ModuleFault (*draw)(const Assembly& assembly, const Picture& picture, const Colours& colours,
                      const std::filesystem::path& png, const RenderOptions& options);
};

}  // namespace detail
}  // namespace blockplan
