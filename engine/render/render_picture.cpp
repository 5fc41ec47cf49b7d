// render_picture: its checks here, its drawing in the render module (render_vtk.cpp).
#include <cstdlib>
#include <fstream>

#include "blockplan/error.hpp"
#include "blockplan/render.hpp"
#include "blockplan/voxel.hpp"
#include "module.hpp"
#include "render_module.hpp"

namespace blockplan {

Rgb part_rgb(std::size_t index) {
  const auto c = part_colour(index);
  return {c[0], c[1], c[2]};
}

void render_picture(const Assembly& a, const Picture& picture, const std::filesystem::path& png,
                    const RenderOptions& options) {
  BP_CHECK(options.width >= 16 && options.height >= 16 && options.width <= 8192 && options.height <= 8192, usage,
           "picture size " << options.width << "x" << options.height << " is out of range (16..8192)");
  BP_CHECK(picture.parts.empty() || picture.parts.size() == a.parts.size(), usage,
           "a picture styles " << picture.parts.size() << " parts of " << a.parts.size());
  const char* display = std::getenv("DISPLAY");
  BP_CHECK(display && *display, internal,
           "no X display to render with (set DISPLAY, or run under xvfb-run; blockplan render starts Xvfb itself)");
  {
    std::ofstream probe(png);
    BP_CHECK(probe.good(), input, "cannot write " << png.string());
  }

  Colours colours(a.parts.size());
  for (std::size_t p = 0; p < colours.size(); ++p) colours[p] = part_rgb(p);
  detail::rethrow(detail::module<detail::RenderModule>("render").draw(a, picture, colours, png, options));
  BP_CHECK(std::filesystem::exists(png) && std::filesystem::file_size(png) > 0, internal,
           "VTK wrote no picture to " << png.string());
}

}  // namespace blockplan
