// Internal to the checks (sampled_sweep.cpp, penetration_sweep.cpp): the frame whose third axis is
// the direction of travel, in which a line along the direction is a point (x, y) of the plane across
// it and a triangle a 2-D triangle with a height over it; the moving set's footprint in that plane;
// and a grid of triangles over the footprint. Neither check shares code with the engines' sweeps.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/line_check.hpp"

namespace blockplan::detail {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Throws Error(usage) unless the request has a positive tolerance, a direction and a moving set;
/// `check` names the check in the message ("the sampled sweep").
void check_request(const LineCheckRequest& request, const char* check);

/// Coordinates across (x, y) and along (z) the direction.
struct Frame {
  Eigen::Vector3d e1, e2, u;
  explicit Frame(const Eigen::Vector3d& direction);
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return {e1.dot(x), e2.dot(x), u.dot(x)}; }
};

/// A triangle in the frame, with what the inside test needs precomputed.
struct FlatTriangle {
  Eigen::Vector3d a, b, c;  ///< in the frame
  double det;               ///< twice the signed 2-D area; 0 for a triangle seen edge on
  int part;
  double facing;  ///< its outward normal · u

  FlatTriangle(const Frame& frame, const TriMesh& mesh, Eigen::Index t, int part, double facing);
  /// The height of the triangle over (x, y), if (x, y) is inside it (edges included, and as far
  /// beyond them as `slack`, in barycentric units: a point on an edge shared by two triangles is
  /// then over both, never over neither by rounding).
  bool height_at(double x, double y, double& z, double slack = 0) const;
};

/// The moving set in the frame: the rectangle across u that holds it, padded, and how far back
/// along u it starts.
struct Footprint {
  double x0 = kInfinity, y0 = kInfinity, x1 = -kInfinity, y1 = -kInfinity, z0 = kInfinity;
  bool over(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  /// Whether a box (in the frame, from its corners' extremes) lies over the footprint.
  bool meets(double bx0, double by0, double bx1, double by1) const {
    return bx1 >= x0 && bx0 <= x1 && by1 >= y0 && by0 <= y1;
  }
};
Footprint footprint_of(const Assembly& assembly, const std::vector<std::size_t>& moving, const Frame& frame,
                       double pad);

/// Points on triangle (a, b, c) no farther than about `spacing` apart: rows from the corner facing
/// the shortest edge, so that a sliver gets a row of points rather than a square grid of them.
template <class Visit>
void sample_triangle(Eigen::Vector3d a, Eigen::Vector3d b, Eigen::Vector3d c, double spacing, Visit&& visit) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  if (ab <= bc && ab <= ca) std::swap(a, c);  // apex c faces ab
  else if (ca <= ab && ca <= bc) std::swap(a, b);
  // now bc is the shortest edge and a the apex facing it
  const int rows = std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm(), (c - a).norm()) / spacing)));
  for (int i = 0; i < rows; ++i) {
    const double s = (i + 0.5) / rows;
    const Eigen::Vector3d p = a + s * (b - a), q = a + s * (c - a);
    const int across = std::max(1, static_cast<int>(std::ceil((q - p).norm() / spacing)));
    for (int k = 0; k < across; ++k) visit(Eigen::Vector3d(p + ((k + 0.5) / across) * (q - p)));
  }
}

/// The part of a triangle (world coordinates) that lies over the footprint's rectangle: a convex
/// polygon on the triangle's plane, empty if they do not meet.
std::vector<Eigen::Vector3d> clip_to_footprint(const Frame& frame, std::vector<Eigen::Vector3d> polygon,
                                               const Footprint& footprint);

/// Triangle indices per cell of a grid over the footprint.
class FootprintGrid {
 public:
  FootprintGrid(const Footprint& footprint, double spacing);
  /// Keeps the triangle if it lies over the footprint and is not seen edge on.
  void insert(const FlatTriangle& t);
  /// The nearest triangle ahead of p along +z (sign +1) or −z (sign −1): distance, part.
  std::pair<double, int> first_ahead(const Eigen::Vector3d& p, double sign) const;
  /// Every triangle over (x, y), with its height there (FlatTriangle::height_at's slack).
  template <class Visit>
  void over(double x, double y, Visit&& visit, double slack = 0) const {
    const std::vector<std::uint32_t>* cell = cell_at(x, y);
    if (!cell) return;
    double z;
    for (std::uint32_t id : *cell)
      if (triangles_[id].height_at(x, y, z, slack)) visit(triangles_[id], z);
  }

 private:
  const std::vector<std::uint32_t>* cell_at(double x, double y) const;
  int index(double v, double origin) const;
  Footprint footprint_;
  double cell_;
  int n_;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<FlatTriangle> triangles_;
};

/// A part that fits in a cube of edge 2ε: every point of it lies within ε of its surface, so nothing
/// can be ε deep inside it, nor it ε deep inside anything; the engines' sweeps may pass through it.
bool below_tolerance(const Part& part, double eps);
/// Outward unit normal of triangle t of part p (the mesh's winding, turned if the part is inside out).
Eigen::Vector3d outward(const Assembly& a, std::size_t p, Eigen::Index t);
/// How far a box must go along u until it clears `fixed` for good (0 if it already does).
double clearing(const Box3& moving, const Box3& fixed, const Eigen::Vector3d& u);
Box3 vertex_bounds(const Assembly& a, const std::vector<std::size_t>& parts);
/// The parts of the reference the moving set can meet: not fastened to it (assembly.joints), not
/// below the tolerance, over the footprint, reaching ahead of the set's back.
std::vector<std::size_t> obstacles_near(const Assembly& a, const std::vector<std::size_t>& moving,
                                        const std::vector<std::size_t>& reference, const Frame& frame,
                                        const Footprint& footprint, double eps);
/// Whether the set, going a distance `travel` along u, ends deeper than ε below the floor (the
/// lowest point of it and the reference along gravity).
bool below_floor(const Assembly& a, const std::vector<std::size_t>& moving, const std::vector<std::size_t>& reference,
                 const Eigen::Vector3d& gravity, const Eigen::Vector3d& u, double travel, double eps);

}  // namespace blockplan::detail
