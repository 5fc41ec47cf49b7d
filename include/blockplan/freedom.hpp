// Local translational freedom (the NDBG removal space): the polyhedral cone of directions u with
// u·n ≥ 0 for every contact normal n pointing from the reference parts into the moving ones.
// Paper §III-A/B: 0 DOF (locked), 1 DOF (a ray, or a line for a through hole), 2 DOF (a planar
// fan), 3 DOF (a solid cone up to the whole sphere).
#pragma once

#include <vector>

#include <Eigen/Core>
#include "blockplan/name_table.hpp"

namespace blockplan {

enum class FreedomType {
  locked,  ///< 0 DOF: no direction
  ray,     ///< 1 DOF: one direction
  line,    ///< 1 DOF: a direction and its opposite
  fan,     ///< 2 DOF: an arc of directions in a plane (up to the full circle)
  cone,    ///< 3 DOF: a solid cone (up to the whole sphere)
};
template <>
struct EnumNames<FreedomType> {
  static constexpr NameTable<FreedomType, 5> table{"freedom type",
                                                   {{{FreedomType::locked, "locked"},
                                                     {FreedomType::ray, "ray"},
                                                     {FreedomType::line, "line"},
                                                     {FreedomType::fan, "fan"},
                                                     {FreedomType::cone, "cone"}}}};
};

/// The shape of a 3-DOF cone, which decides its solid angle and how it is sampled.
enum class ConeShape {
  sphere,      ///< no constraint: every direction
  half_space,  ///< all normals alike: a hemisphere
  wedge,       ///< normals in one plane: a lune between two half-planes through `edge`
  pointed,     ///< normals spanning space: a spherical polygon with corners `rays`
};

struct Freedom {
  FreedomType type = FreedomType::locked;
  /// The most-free direction: maximises the smallest u·n (3 DOF), the middle of the arc (2 DOF),
  /// the ray (1 DOF; for a line, the direction with the larger z, then y, then x). Zero when locked.
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  /// Smallest u·n at `axis`: the half-angle's cosine-complement of the largest circular cone about
  /// `axis` inside the cone (3 DOF); 0 otherwise.
  double clearance = 0;
  double solid_angle = 0;  ///< steradians (3 DOF only; 4π for the whole sphere)

  ConeShape shape = ConeShape::sphere;  ///< for cones
  /// ray: {d}; line: {d, −d}; pointed cone: its corner rays in counter-clockwise order about axis.
  std::vector<Eigen::Vector3d> rays;
  /// fan: the plane's normal; wedge cone: the lune's edge direction.
  Eigen::Vector3d plane_normal = Eigen::Vector3d::Zero();
  /// fan and wedge: the arc starts at arc_start and turns by arc_angle (radians, ≤ 2π) about plane_normal.
  Eigen::Vector3d arc_start = Eigen::Vector3d::Zero();
  double arc_angle = 0;

  std::vector<Eigen::Vector3d> normals;  ///< the constraints it was computed from

  int dof() const;
  /// Whether u (unit) is in the cone: for a 3-DOF cone, u·n ≥ −tolerance for every normal; for a
  /// ray, line or fan, u lies along the ray or line or in the fan's plane (within 1e-3) and satisfies
  /// within `tolerance` the normals that are not balanced there.
  bool allows(const Eigen::Vector3d& u, double tolerance = 1e-9) const;
};

class FreedomMemo;  // freedom_memo.hpp: a run's remembered answers

struct FreedomOptions {
  /// Normals may carry this much noise (and near-balanced constraints count as balanced).
  double tolerance = 1e-5;
};

/// Classifies the cone of `normals` (unit vectors; any count, any order, repeats allowed) in floating
/// point, up to `tolerance`: the point of the normals' convex hull nearest the origin (GJK) is the
/// most-free axis scaled by its clearance; if it lies within `tolerance` of the origin the cone has
/// no interior, and the normals that hold the origin between them are equalities, the cone living in
/// their orthogonal space. Linear in the number of normals per GJK step (a few tens of steps), plus
/// a sort; 10,000 normals take well under a millisecond (docs/benchmarks.md, "The lock test"). Remembers
/// nothing: a run that asks the same sets again keeps their answers in a FreedomMemo.
Freedom local_freedom(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options = {});

/// Only the class of the cone (locked, ray, line, fan, cone), as local_freedom finds it, without its
/// shape and without sorting the normals: the lock test the planner's growth loop asks thousands of
/// times. The same normals in the same order give the same
/// answer; a different order may differ only where the answer is within `tolerance` of changing.
FreedomType freedom_type(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options = {});

/// The same classification with CGAL's exact LP/QP solver: the shortest u with n·u ≥ 1 for all n
/// gives the axis (none: no interior), then each normal along which the cone cannot reach is an
/// equality. One exact program per normal: the reference for tests, and local_freedom's fallback
/// when GJK does not converge.
Freedom local_freedom_exact(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options = {});

/// `count` deterministic directions over the cone: area-uniform on the sphere for 3 DOF, uniform in
/// angle over the arc for 2 DOF, the ray or both line directions for 1 DOF, none when locked.
std::vector<Eigen::Vector3d> sample_directions(const Freedom& freedom, int count);

}  // namespace blockplan
