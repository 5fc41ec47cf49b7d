// Telling an interference fit from a modelling error: the shape of the layer two parts share.
#pragma once

#include <string>

#include "blockplan/joint.hpp"
#include "blockplan/mesh.hpp"

namespace blockplan {

struct InterferenceShape {
  bool fit = false;            ///< the layer is a fit: `joint` holds its kind, axis, volume, area, depth
  Joint joint;                 ///< a and b left for the caller
  std::string reason;          ///< when not a fit: why, for the refusal message
  double volume_fraction = 0;  ///< common volume / the smaller part's volume
};

/// Classifies the overlap of closed, outward meshes `a` and `b` that share `volume` (model units³;
/// overlap.hpp measures it). Samples each surface where it lies inside the other (exact
/// inside/outside by ray crossings), and from those samples' area and normals judges:
/// - a fit when the shared volume is at most options.max_volume_fraction of the smaller part and
///   the layer (2 · volume / area inside) at most options.max_depth_relative of its diagonal thick,
///   with normals that are all around one axis (thread or press fit) or across one plane;
/// - otherwise not a fit, with the reason (one part inside the other, a thick overlap, no axis or
///   plane).
InterferenceShape classify_interference(const TriMesh& a, const TriMesh& b, double volume,
                                        const InterferenceOptions& options = {},
                                        const std::string& unit_name = "units");

}  // namespace blockplan
