// Small analytic assemblies with closed-form answers, built in code: the one source of truth for
// the tests and for the copies shipped under data/fixtures/ (written by blockplan-cases).
#pragma once

#include <string>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan::fixtures {

struct Fixture {
  std::string name;
  std::string description;
  Units units = Units::mm;
  std::vector<PartMesh> parts;
};

/// Paper Fig. 1: a 20 mm cube in the corner notch of a 40 × 40 × 30 mm plate. The cube touches the
/// plate on three faces (normals −x, −y, −z into the cube), so it may leave along any direction of
/// the positive octant: a removal cone of π/2 sr.
Fixture cube_notch();

/// Every fixture, in a stable order.
std::vector<Fixture> all();

}  // namespace blockplan::fixtures
