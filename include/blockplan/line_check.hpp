// What verify's checks of one straight-line removal are asked (sampled_sweep.hpp, the second
// opinion; penetration_sweep.hpp, the third): one request serves both.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace blockplan {

struct LineCheckRequest {
  std::vector<std::size_t> moving;     ///< S
  std::vector<std::size_t> reference;  ///< R: the rest of the subassembly
  Eigen::Vector3d direction{0, 0, 1};  ///< need not be unit
  Eigen::Vector3d gravity{0, 0, -1};   ///< the subassembly's pose (unit), for the floor
  /// ε, model units: surfaces that overlap by less than this touch; must be > 0.
  double tolerance = 0;
  /// How far apart the check's points are, model units; 0: the check's own default.
  double spacing = 0;
};

}  // namespace blockplan
