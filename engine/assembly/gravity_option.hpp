// --gravity as given on the command line (or to init), checked once for every way an assembly is
// read or written.
#pragma once

#include <Eigen/Core>

#include "blockplan/error.hpp"

namespace blockplan::detail {

/// The unit vector along `gravity`; Error(usage) when it has no direction.
inline Eigen::Vector3d gravity_direction(const Eigen::Vector3d& gravity) {
  BP_CHECK(gravity.allFinite() && gravity.norm() > 0, usage, "--gravity: the zero vector has no direction");
  return gravity.normalized();
}

}  // namespace blockplan::detail
