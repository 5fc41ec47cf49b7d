#include <algorithm>
#include <cmath>
#include <sstream>

#include "blockplan/part_set.hpp"
#include "blockplan/stability.hpp"
#include "blockplan/text.hpp"

namespace blockplan {
namespace {

/// Stands on at least a third of its footprint.
bool broad(const AxisRest& r) { return r.support.stable && r.footprint_fraction >= 1.0 / 3; }

/// The area of a convex polygon on a plane with unit normal `normal`.
double polygon_area(const std::vector<Eigen::Vector3d>& polygon, const Eigen::Vector3d& normal) {
  double twice = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k)
    twice += polygon[k].cross(polygon[(k + 1) % polygon.size()]).dot(normal);
  return std::abs(twice) / 2;
}

AxisRest rest_under(const Assembly& assembly, const std::vector<std::size_t>& all, const Eigen::Vector3d& gravity,
                    double tolerance) {
  AxisRest r;
  r.gravity = gravity;
  const double floor = floor_height(assembly, all, gravity);
  r.support = support_on_floor(assembly, all, gravity, floor, tolerance);
  const Eigen::Vector3d extent = assembly.bounds().sizes();
  int axis = 0;
  gravity.cwiseAbs().maxCoeff(&axis);
  const double footprint = extent[(axis + 1) % 3] * extent[(axis + 2) % 3];
  r.footprint_fraction = footprint > 0 ? polygon_area(r.support.polygon, gravity) / footprint : 0;
  for (std::size_t p = 0; p < assembly.parts.size(); ++p) {
    const Box3& b = assembly.parts[p].mass.bounds;
    const double lowest = std::min(-gravity.dot(b.min()), -gravity.dot(b.max()));
    if (lowest > floor + tolerance) continue;
    const Vertices& v = assembly.parts[p].mesh.vertices;
    for (Eigen::Index i = 0; i < v.rows(); ++i)
      if (-gravity.dot(Eigen::Vector3d(v.row(i).transpose())) <= floor + tolerance) {
        ++r.parts_on_floor;
        break;
      }
  }
  r.centre_height = -gravity.dot(r.support.centre_of_mass) - floor;
  return r;
}

}  // namespace

std::vector<AxisRest> axis_rests(const Assembly& assembly, double tolerance) {
  const std::vector<std::size_t> all = all_parts(assembly.parts.size());
  std::vector<AxisRest> out;
  // the ways CAD systems export first (Z-up, Y-up), then the rest
  for (double sense : {-1.0, 1.0})
    for (int axis : {2, 1, 0}) out.push_back(rest_under(assembly, all, sense * Eigen::Vector3d::Unit(axis), tolerance));
  return out;
}

const AxisRest& most_stable_rest(const std::vector<AxisRest>& rests) {
  for (const AxisRest& r : rests)
    if (broad(r)) return r;
  const AxisRest* best = &rests.front();
  for (const AxisRest& r : rests) {
    if (r.support.stable != best->support.stable) {
      if (r.support.stable) best = &r;
      continue;
    }
    if (r.footprint_fraction > best->footprint_fraction + 0.01 ||
        (std::abs(r.footprint_fraction - best->footprint_fraction) <= 0.01 && r.centre_height < best->centre_height))
      best = &r;
  }
  return *best;
}

std::string rest_text(const AxisRest& rest) {
  std::ostringstream s;
  if (!rest.support.stable) {
    s << "it does not stand (" << rest.parts_on_floor << (rest.parts_on_floor == 1 ? " part" : " parts")
      << " on the floor)";
    return s.str();
  }
  s << "it stands on " << rest.parts_on_floor << (rest.parts_on_floor == 1 ? " part" : " parts") << ", "
    << static_cast<int>(std::lround(100 * rest.footprint_fraction)) << "% of its footprint";
  return s.str();
}

AxisRest own_rest(const Assembly& assembly, double tolerance) {
  return rest_under(assembly, all_parts(assembly.parts.size()), assembly.gravity, tolerance);
}

bool poor_rest(const AxisRest& rest) { return !rest.support.stable || rest.footprint_fraction < 0.1; }

std::string gravity_hint(const Assembly& assembly, const std::vector<AxisRest>& rests, double tolerance) {
  const AxisRest own = own_rest(assembly, tolerance);
  const AxisRest& best = most_stable_rest(rests);
  const bool poor = poor_rest(own);
  const bool better = broad(best) && best.footprint_fraction >= 3 * (own.support.stable ? own.footprint_fraction : 0);
  if (!poor || !better || (best.gravity - assembly.gravity).norm() < 1e-9) return {};
  std::ostringstream s;
  auto axis_text = [](const Eigen::Vector3d& g) {  // an axis: whole numbers, no −0
    std::ostringstream t;
    t << std::lround(g.x()) + 0 << "," << std::lround(g.y()) + 0 << "," << std::lround(g.z()) + 0;
    return t.str();
  };
  s << "under gravity " << direction_text(assembly.gravity) << " " << rest_text(own) << "; under "
    << direction_text(best.gravity) << " " << rest_text(best) << ": "
    << (std::abs(best.gravity.y()) > 0.5 ? "a Y-up export? " : "") << "pass --gravity " << axis_text(best.gravity)
    << " (or --gravity auto)";
  return s.str();
}

}  // namespace blockplan
