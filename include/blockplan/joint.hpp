// Interference fits: two parts whose solids share a thin layer by design (a thread modelled at its
// nominal diameter, a pin pressed into an undersized hole, a snap). Such a pair is a fastened joint:
// a contact whose normals are the fit's own (around the axis, or across the plane), and a pair that
// a removal sweep does not count as colliding.
#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>
#include "blockplan/name_table.hpp"

namespace blockplan {

enum class JointKind {
  thread,     ///< around an axis, the surfaces inside each other slanted (thread flanks)
  press_fit,  ///< around an axis, the surfaces inside each other parallel to it (a pin, a bushing)
  planar,     ///< across a plane (a snap, a part pressed onto a face)
};
template <>
struct EnumNames<JointKind> {
  static constexpr NameTable<JointKind, 3> table{
      "joint kind",
      {{{JointKind::thread, "thread"}, {JointKind::press_fit, "press-fit"}, {JointKind::planar, "planar"}}}};
};

struct Joint {
  std::size_t a = 0, b = 0;  ///< part indices, a < b
  JointKind kind = JointKind::thread;
  /// Unit. Around an axis: its direction (sign: largest component positive). Planar: the plane's
  /// normal, from part a into part b.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< on the axis or plane: the layer's centroid
  double volume = 0;                                ///< common volume, model units³
  double area = 0;                                  ///< surface of each part inside the other, summed, model units²
  double depth = 0;  ///< mean thickness of the shared layer: 2 · volume / area, model units
};

/// Thresholds of the classification (docs/guide.md, "Real CAD exports").
struct InterferenceOptions {
  /// A fit shares at most this fraction of the smaller part's volume.
  double max_volume_fraction = 0.25;
  /// A fit's layer is at most this thick, as a fraction of the smaller part's bounding-box diagonal.
  double max_depth_relative = 0.03;
  /// Normals this concentrated on one direction (largest eigenvalue of their scatter) make a plane.
  double plane_min = 0.9;
  /// Around an axis: the relative residual of the axis fit (interference.cpp, fit_axis) at most this.
  double axis_residual_max = 0.05;
  /// Mean (n · axis)² above this: the surfaces are slanted (flanks), a thread; else a press fit.
  double thread_min = 0.05;
};

}  // namespace blockplan
