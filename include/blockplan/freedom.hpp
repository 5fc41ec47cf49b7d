// Local translational freedom (the NDBG removal space): the polyhedral cone of directions u with
// u·n ≥ 0 for every contact normal n pointing from the reference parts into the moving ones.
// Paper §III-A/B: 0 DOF (locked), 1 DOF (a ray, or a line for a through hole), 2 DOF (a planar
// fan), 3 DOF (a solid cone up to the whole sphere).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace blockplan {

enum class FreedomType {
  locked,  ///< 0 DOF: no direction
  ray,     ///< 1 DOF: one direction
  line,    ///< 1 DOF: a direction and its opposite
  fan,     ///< 2 DOF: an arc of directions in a plane (up to the full circle)
  cone,    ///< 3 DOF: a solid cone (up to the whole sphere)
};
const char* freedom_type_name(FreedomType type);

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
  /// Whether u (unit) satisfies every constraint within `tolerance`.
  bool allows(const Eigen::Vector3d& u, double tolerance = 1e-9) const;
};

struct FreedomOptions {
  /// Normals may carry this much noise (and near-balanced constraints count as balanced).
  double tolerance = 1e-5;
};

/// Classifies the cone of `normals` (unit vectors) exactly up to `tolerance`, with CGAL's exact
/// QP/LP solver over three variables: the shortest u with n·u ≥ 1 for all n gives the most-free
/// axis and its clearance (none: no interior); then each normal along which the cone cannot reach
/// is balanced by the others and constrains to equality.
Freedom local_freedom(const std::vector<Eigen::Vector3d>& normals, const FreedomOptions& options = {});

/// local_freedom remembers its answer per set of normals (process-wide, thread-safe, bounded);
/// this forgets them all, for benchmarks that want cold timings.
void forget_freedom_answers();

/// `count` deterministic directions over the cone: area-uniform on the sphere for 3 DOF, uniform in
/// angle over the arc for 2 DOF, the ray or both line directions for 1 DOF, none when locked.
std::vector<Eigen::Vector3d> sample_directions(const Freedom& freedom, int count);

}  // namespace blockplan
