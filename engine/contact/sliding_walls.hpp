// Walls that run along an axis: a bolt in its hole, a shaft in a bearing, a peg in a pocket, a part
// in a slot or a cradle. Translating along the axis of a bore keeps every point at its distance from
// the axis, and along a slot keeps the cross-section, so such walls let the part slide whatever the
// tilt of their facets; the tilts real exports carry (a thread's crests slanted by its lead, drafts,
// float noise of a few 1e-3) would otherwise read as a lock in the local freedom test. Whether the
// slide really clears is the sweep's question, and the sweep is exact.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "blockplan/contact.hpp"

namespace blockplan::detail {

struct SlideAxis {
  Eigen::Vector3d axis;  ///< unit; sign: largest component positive
  double band_deg;       ///< the walls are the normals within this angle of perpendicular to it
  bool surrounds;        ///< the walls surround the axis (a bore) rather than flank it (a slot)
};

/// The axis the walls in `normals` (unit directions with areas, one contact) run along, or nothing.
/// Walls are the normals within `bore_band_deg` of perpendicular to an axis if they surround it
/// (their projections across it leave no gap of 150° or more: a bore, a pocket), or within
/// `flank_band_deg` if they only flank it (a slot, a cradle, a V-block); either way they must span
/// the plane across the axis (parallel walls alone do not say which way it runs). Of the candidate
/// axes (the normals' scatter eigenvectors; every large flat face, and what is left around it), one
/// the walls surround before one they flank, then the one whose walls carry the most area; refitted
/// to the straightest of its walls.
std::optional<SlideAxis> slide_axis(const std::vector<ContactNormal>& normals, double bore_band_deg,
                                    double flank_band_deg);

/// Projects the normals within `band_deg` of perpendicular to `axis` onto the plane across it (unit
/// again); the others (a bolt head's seat, a pocket's floor) are left as they are.
void straighten_walls(std::vector<ContactNormal>& normals, const Eigen::Vector3d& axis, double band_deg);

/// Walls of one part that share an axis up to `max_angle_deg` (a bolt through a lid into a tapped
/// hole; each fit tilted by its own ~1e-3) are one: every group of contacts linked through shared
/// parts and nearly parallel axes gets their area-weighted mean axis and is straightened about it
/// (within `band_deg[k]` for contact k), unless the group spreads wider than `max_angle_deg`.
void unify_slide_axes(std::vector<Contact>& contacts, const std::vector<double>& band_deg, std::size_t part_count,
                      double max_angle_deg = 1);

}  // namespace blockplan::detail
