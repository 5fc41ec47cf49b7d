// Test assemblies built in code: the analytic fixtures (closed-form answers), the paper's two
// products, and the generator of large assemblies. These functions are the one source of truth; the
// copies under data/ are written from them by `blockplan-cases`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

struct Case {
  std::string name;
  std::string description;
  Units units = Units::mm;
  std::vector<PartMesh> parts;  ///< world frame; parts[0..] in a stable order
  /// The contacts the design intends, as unordered pairs of part names: what contact detection
  /// must find, no more and no less.
  std::vector<std::pair<std::string, std::string>> liaisons;
};

/// Writes DIR/assembly.json and DIR/meshes/*.stl.
std::filesystem::path write_case(const std::filesystem::path& dir, const Case& c, const ProgressSink& progress = {});

/// The case as a validated in-memory assembly.
Assembly assembly_of(const Case& c, const LoadOptions& options = {});

namespace fixtures {

/// Paper Fig. 1: a 20 mm cube in the corner notch of a 40 × 40 × 30 mm plate; three contact normals
/// (+x, +y, +z into the cube): removal cone = the positive octant, π/2 sr.
Case cube_notch();
/// A peg (r 5, 25 long) in a blind hole 15 deep: 1 DOF, the +z ray.
Case peg_blind_hole();
/// A pin (r 5) through a 10 mm plate, flush with its underside: 1 DOF, the ±z line.
Case pin_through_hole();
/// A block in a straight slot open at both ends: 2 DOF, the half-plane fan u_y = 0, u_z ≥ 0.
Case block_in_slot();
/// A block filling the sealed cavity of a box: 0 DOF, no disassembly exists.
Case sealed_box();
/// A hollow box (40 mm, a 20 mm cavity) on a plate, a 12 mm cube loose in its sealed cavity, a lid
/// on the box: the lid lifts off, the box with the cube leaves the plate, and nothing separates the
/// box and the cube (the one stuck core).
Case sealed_box_on_plate();
/// Paper Fig. 7: part A enclosed by cup B on a base. A alone is locked; {A, B} leaves upward.
Case a_needs_b();
/// A 10 mm cube on a plate, a wide slab of thickness t whose underside is h above the cube's
/// centroid, on four legs. Paper-definition blocking fraction of the cube by the slab: t/(h+t).
Case slab_over_part(double t = 4, double h = 16);
/// A table top on three legs: removing a leg leaves the rest on two legs, unstable.
Case table();
/// A block on a base under a lip (on a post) that overhangs it by 0.8 mm, 5 mm above it: straight up
/// is blocked, tilted away from the lip is free. Voxel centres on a 2 mm grid (odd millimetres)
/// miss the overhang [29.2, 30], so a grid that coarse decides wrongly that the block rises freely.
Case lip_over_block();

/// Every fixture, in a stable order (slab_over_part with its defaults).
std::vector<Case> all();

}  // namespace fixtures

namespace products {

/// After Wang, Liu & Zhong 2005 as the paper describes it (§IV-A, Fig. 10): 8 parts.
Case motor_driver();
/// The paper's Module Box (§IV-A, Fig. 9): 12 parts.
Case module_box();

std::vector<Case> all();

}  // namespace products

}  // namespace blockplan
