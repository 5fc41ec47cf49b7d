// Contacts between parts and the liaison graph, on the exact meshes.
//
// Two parts are in contact where their surfaces face each other within a distance tolerance. Each
// contact carries its area and its normals: the reference part's outward normals over the patch,
// i.e. directions from the reference part into the other, clustered within an angle tolerance. A
// planar contact has one normal; a pin in a faceted hole has one per facet.
#pragma once

#include <functional>

#include <cstddef>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

/// 5e-4 × the assembly's bounding-box diagonal: surfaces this close touch (0.1 mm on a 200 mm
/// product: covers float rounding and modelled fits). Contacts, sweeps and the floor all use it.
double default_contact_tolerance(const Assembly& assembly);

class ContactMemo;  // contact_memo.hpp

struct ContactOptions {
  /// Largest surface distance that counts as touching, model units; 0: default_contact_tolerance.
  double distance_tolerance = 0;
  /// Facing surfaces: normals within this angle (degrees) of opposite.
  double facing_angle_deg = 10;
  /// Normals within this angle (degrees) of a cluster's mean join it.
  double cluster_angle_deg = 3;
  /// Sampling density: sub-triangles no longer than the smaller part's extent / this.
  double samples_across = 128;
  /// Patches smaller than this fraction of the smaller part's surface area are ignored (edge and
  /// point touches carry no area, and so no normal).
  double min_area_fraction = 1e-4;
  /// Walls that run along an axis let a part slide along it (a bore, a slot; sliding_walls.hpp in
  /// the engine says why): their normals are straightened to perpendicular to it. Walls within this
  /// angle (degrees) of parallel to an axis they surround (a thread's crests slant by its lead, up
  /// to ~8°), and within the next one of an axis they only flank (drafts, float noise); 0: never.
  double bore_band_deg = 10;
  double flank_band_deg = 3;
  /// A pair that repeats an earlier one (the same two shapes, in the same order, at the same offset:
  /// a tiling's copies, a wall's bricks, identical fasteners in identical fittings) gets its
  /// contact, translated, instead of being sampled again; off: every pair is sampled.
  bool share_repeated_pairs = true;
  /// Pairs sampled before over the same parts (contact_memo.hpp) are taken from it, and the pairs
  /// sampled now are added to it; null: every pair is sampled.
  ContactMemo* memo = nullptr;
  /// Candidate pairs (boxes within the tolerance) examined of all of them, now and then (about a
  /// hundred times in all) and at the end; called under a lock.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct ContactNormal {
  Eigen::Vector3d direction;  ///< unit, from the contact's part a into part b
  double area = 0;            ///< model units²
};

struct Contact {
  std::size_t a = 0, b = 0;            ///< part indices, a < b
  double area = 0;                     ///< total contact area, model units² (measured on the smaller part)
  std::vector<ContactNormal> normals;  ///< clusters, largest area first
  /// Unit: the axis the contact's walls run along (a bore, a pocket, a slot; a thread or press fit's
  /// axis), their normals straightened to perpendicular to it; zero when they run along none.
  Eigen::Vector3d slide_axis = Eigen::Vector3d::Zero();
};

/// Parts as vertices, contacts as edges.
struct LiaisonGraph {
  std::size_t part_count = 0;
  double distance_tolerance = 0;  ///< as used
  std::vector<Contact> contacts;  ///< sorted by (a, b)
  /// For each part, the indices into `contacts` of its contacts, ascending (find_contacts fills it;
  /// a graph built by hand gets it from index_contacts()).
  std::vector<std::vector<std::size_t>> contacts_of;

  /// The contact between parts i and j (either order), or nullptr.
  const Contact* find(std::size_t i, std::size_t j) const;
  /// The parts that touch part i, ascending.
  std::vector<std::size_t> neighbours(std::size_t i) const;
};

/// The contact normals of a fastened joint (from part a into part b): a ring of 16 perpendicular to
/// the axis of a thread or press fit (the fit lets the parts slide along the axis only), or the
/// plane's normal. Their areas add up to half the joint's area (one side of the layer).
std::vector<ContactNormal> joint_normals(const Joint& joint);

/// Fills graph.contacts_of from graph.contacts.
void index_contacts(LiaisonGraph& graph);

/// Finds every contact; a pair joined by a fastened joint (assembly.joints) gets the joint's normals
/// (joint_normals) instead of those of its surfaces. A sweep over bounding boxes inflated by the tolerance prunes the
/// pairs; each candidate pair is sampled on one side and each sample's closest point found on the other side through an
/// Embree BVH, so the cost follows the number of touching pairs, not n². Deterministic for any thread count.
LiaisonGraph find_contacts(const Assembly& assembly, const ContactOptions& options = {});

/// The parts of R that touch S, in index order.
std::vector<std::size_t> touching(const LiaisonGraph& graph, const std::vector<std::size_t>& S,
                                  const std::vector<std::size_t>& R);

/// The connected pieces of `parts` (the contacts among them as edges): each piece sorted, pieces
/// ordered by their first part.
std::vector<std::vector<std::size_t>> connected_pieces(const LiaisonGraph& graph,
                                                       const std::vector<std::size_t>& parts);

/// Contact normals constraining the parts of `moving` against the parts of `reference`: for every
/// contact between a part of each, its normals oriented from the reference part into the moving
/// one. Parts in neither set are ignored.
std::vector<Eigen::Vector3d> constraint_normals(const LiaisonGraph& graph, const std::vector<std::size_t>& moving,
                                                const std::vector<std::size_t>& reference);
/// The same with the reference given as one flag per part, for callers that ask about many sets
/// within one subassembly: the cost follows the moving parts' contacts.
std::vector<Eigen::Vector3d> constraint_normals(const LiaisonGraph& graph, const std::vector<std::size_t>& moving,
                                                const std::vector<char>& is_reference);

}  // namespace blockplan
