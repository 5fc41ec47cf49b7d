// Pictures: an assembly's parts drawn shaded into a PNG, offscreen, through PCL's visualizer (VTK).
//
// One concept: a Picture says how each part is drawn (shown, dimmed, shifted) and what goes over it
// (arrows, lines, points, notes, the legend); render_picture draws it. What a plan's pictures show
// is composed from it by plan_pictures.hpp. VTK needs an X display; `blockplan render` starts Xvfb
// itself when none is set.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

/// The colour of part `index` in every picture: voxel.hpp's part_colour, as in the .ot octrees.
Rgb part_rgb(std::size_t index);
/// What the background of every picture is (white).
constexpr Rgb kBackground{255, 255, 255};

struct PartStyle {
  bool shown = true;
  bool dimmed = false;                               ///< pale and translucent: context, not the subject
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< translation, model units (exploded views)
};

struct Arrow {
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();  ///< model units
  Rgb colour{200, 0, 0};
};

struct Segment {
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  Rgb colour{0, 0, 0};
};

struct Marker {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  Rgb colour{0, 0, 0};
};

struct Picture {
  std::vector<PartStyle> parts;  ///< by part index; empty: every part shown as it is
  std::vector<Arrow> arrows;
  std::vector<Segment> lines;
  std::vector<Marker> markers;
  double marker_size = 6;          ///< pixels
  std::vector<std::string> notes;  ///< text lines at the top left
  bool legend = true;              ///< part names in their colours (the shown parts, up to 40)
  /// Where the camera looks from, relative to the scene's centre (any length), and which way is
  /// up in the picture; the distance is chosen to fit everything shown.
  Eigen::Vector3d view{1.0, -1.4, 0.9};
  Eigen::Vector3d up{0, 0, 1};
};

struct RenderOptions {
  int width = 1024, height = 768;  ///< pixels
};

/// Draws `picture` of `assembly` into `png` (written, replaced). Throws Error(internal) when there
/// is no display to render with, Error(input) when the file cannot be written.
void render_picture(const Assembly& assembly, const Picture& picture, const std::filesystem::path& png,
                    const RenderOptions& options = {});

}  // namespace blockplan
