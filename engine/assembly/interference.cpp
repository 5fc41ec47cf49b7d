// The inside test is Embree's: a ray from the sample in a fixed skew direction, every crossing of the
// other mesh collected (a context filter rejects each hit so that traversal goes on) and counted
// with its sign.
#include "blockplan/interference.hpp"

#include <embree3/rtcore.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "blockplan/error.hpp"
#include "embree_mesh.hpp"
#include "embree_trace.hpp"
#include "surface_samples.hpp"

namespace blockplan {
namespace {

/// Inside or outside one closed mesh, by the winding of a ray's crossings.
class InsideTest {
 public:
  explicit InsideTest(const TriMesh& mesh) : mesh_(mesh), device_(rtcNewDevice(nullptr)) {
    BP_CHECK(device_, internal, "Embree device could not be created");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = detail::embree_triangles(device_, mesh);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
  }
  ~InsideTest() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  InsideTest(const InsideTest&) = delete;
  InsideTest& operator=(const InsideTest&) = delete;

  bool inside(const Eigen::Vector3d& p) const {
    // skew, so that rays from a lattice of samples do not run along edges
    static const Eigen::Vector3d u = Eigen::Vector3d(0.5773, 0.5801, 0.5749).normalized();
    std::vector<detail::RayCrossing> crossings;
    detail::CrossingContext c;
    rtcInitIntersectContext(&c.context);
    c.context.filter = detail::record_crossing;
    c.mesh = &mesh_;
    c.direction = u;
    c.hits = &crossings;
    RTCRayHit rh = detail::embree_ray(p, u, std::numeric_limits<float>::infinity());
    rtcIntersect1(scene_, &c.context, &rh);
    std::sort(crossings.begin(), crossings.end(), [](const detail::RayCrossing& x, const detail::RayCrossing& y) {
      return x.t != y.t ? x.t < y.t : x.entering > y.entering;  // entering first, as the winding reads them
    });
    int winding = 0;
    for (std::size_t k = 0; k < crossings.size(); ++k) {
      // an edge hit twice reports one crossing twice
      if (k > 0 && crossings[k].entering == crossings[k - 1].entering &&
          std::abs(crossings[k].t - crossings[k - 1].t) <= 1e-6f * (1 + crossings[k].t))
        continue;
      winding -= crossings[k].entering;
    }
    return winding > 0;  // more leaving than entering on the way out: started inside
  }

 private:
  const TriMesh& mesh_;
  RTCDevice device_;
  RTCScene scene_ = nullptr;
};

std::string text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

struct SurfaceSample {
  Eigen::Vector3d point, normal;  // normal from part a into part b
  double weight;
};

/// The axis of the rotation or screw motion that leaves the sampled surfaces in place, by least
/// squares over their normals (Pottmann & Wallner, line geometry): a surface invariant under the
/// velocity field v(p) = c + a × p has n · v(p) = 0 at each point, i.e. n · c + (p × n) · a = 0,
/// linear in (a, c). With |a| = 1, c eliminated through the normals' scatter, a is the smallest
/// eigenvector of a 3×3 Schur complement; the axis passes through a × c (c ⊥ a part). Threads (screw
/// motions) and surfaces of revolution both fit exactly, unlike the normals' scatter alone, which
/// helical flanks tilt.
/// Returns the fit's relative residual: 0 for an exact surface of revolution or screw surface,
/// of order 1 for normals that no axis explains.
double fit_axis(const std::vector<SurfaceSample>& samples, const Eigen::Vector3d& centre, Eigen::Vector3d& axis,
                Eigen::Vector3d& point) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero(), C = Eigen::Matrix3d::Zero();
  for (const SurfaceSample& s : samples) {
    const Eigen::Vector3d m = (s.point - centre).cross(s.normal);
    A += s.weight * m * m.transpose();
    B += s.weight * m * s.normal.transpose();
    C += s.weight * s.normal * s.normal.transpose();
  }
  // C is singular along the axis of a cylinder (every normal is perpendicular to it): pseudo-inverse
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ce(C);
  Eigen::Matrix3d C_plus = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (ce.eigenvalues()[k] > 1e-9 * ce.eigenvalues().sum())
      C_plus += ce.eigenvectors().col(k) * ce.eigenvectors().col(k).transpose() / ce.eigenvalues()[k];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> se(A - B * C_plus * B.transpose());
  const Eigen::Vector3d a = se.eigenvectors().col(0);
  const Eigen::Vector3d c = -C_plus * B.transpose() * a;
  axis = a;
  point = centre + a.cross(c);
  const double scale = A.trace() / 3;
  return scale > 0 ? std::max(0.0, se.eigenvalues()[0]) / scale : 1.0;
}

/// The surface of each part inside the other, sampled over their boxes' overlap, with normals from
/// a into b, and the moments the classification reads.
struct SharedSurface {
  std::vector<SurfaceSample> inside;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
  double area = 0;
};

/// The samples of `surface` (side 0: a, 1: b) inside `other`. Each is tested a little inside its
/// own part, so that a face touching the other part's face (a bolt head under a nut) does not count
/// as inside it; a face truly inside stays inside.
void add_inside(const TriMesh& surface, const TriMesh& other_mesh, int side, const Box3& common, SharedSurface& out) {
  const InsideTest other(other_mesh);
  std::vector<std::pair<Eigen::Index, Eigen::Vector3d>> points;
  std::vector<double> weights;
  detail::sample_surface_in_box(surface, common, common.sizes().maxCoeff() / 96,
                                [&](Eigen::Index t, const Eigen::Vector3d& p, double w) {
                                  points.emplace_back(t, p);
                                  weights.push_back(w);
                                });
  const double inset = 1e-4 * common.sizes().maxCoeff();
  std::vector<char> in(points.size(), 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(points.size()); ++k) {
    const auto& [t, p] = points[static_cast<std::size_t>(k)];
    in[static_cast<std::size_t>(k)] = other.inside(p - inset * surface.unit_normal(t));
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!in[k]) continue;
    const Eigen::Vector3d n = (side == 0 ? 1.0 : -1.0) * surface.unit_normal(points[k].first);
    out.inside.push_back({points[k].second, n, weights[k]});
    out.scatter += weights[k] * n * n.transpose();
    out.normal_sum += weights[k] * n;
    out.centroid += weights[k] * points[k].second;
    out.area += weights[k];
  }
}

/// The joint's kind and axis from the shared surface: planar where the normals agree, else
/// around the axis they fit (a thread where the flanks slant, a press fit where the faces run along
/// it); false (with the reason) where no axis explains them.
bool classify_shape(const SharedSurface& shared, const InterferenceOptions& options, InterferenceShape& out) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(shared.scatter / shared.area);
  if (eigen.eigenvalues()[2] >= options.plane_min) {
    out.joint.kind = JointKind::planar;
    out.joint.axis = eigen.eigenvectors().col(2);
    if (out.joint.axis.dot(shared.normal_sum) < 0) out.joint.axis = -out.joint.axis;
    return true;
  }
  Eigen::Vector3d axis;
  const double residual = fit_axis(shared.inside, out.joint.point, axis, out.joint.point);
  if (residual > options.axis_residual_max) {
    out.reason =
        "the surfaces inside each other face neither around one axis nor across one plane (axis fit residual " +
        text(residual) + ")";
    return false;
  }
  Eigen::Index big;
  axis.cwiseAbs().maxCoeff(&big);
  if (axis[big] < 0) axis = -axis;
  out.joint.axis = axis;
  // slanted flanks (n · axis away from 0) make a thread; faces parallel to the axis a press fit
  out.joint.kind =
      axis.dot(shared.scatter * axis) / shared.area >= options.thread_min ? JointKind::thread : JointKind::press_fit;
  return true;
}

}  // namespace

InterferenceShape classify_interference(const TriMesh& a, const TriMesh& b, double volume,
                                        const InterferenceOptions& options, const std::string& unit_name) {
  InterferenceShape out;
  const MassProperties ma = mass_properties(a), mb = mass_properties(b);
  const double smaller = std::min(ma.volume, mb.volume);
  const double smaller_diagonal = (ma.volume <= mb.volume ? ma : mb).bounds.diagonal().norm();
  out.volume_fraction = volume / smaller;
  out.joint.volume = volume;
  if (out.volume_fraction > options.max_volume_fraction) {
    out.reason = out.volume_fraction > 0.9 ? "one part lies inside the other (placed twice, or misplaced)"
                                           : "they share " + text(100 * out.volume_fraction) +
                                                 "% of the smaller part: more than a fit (at most " +
                                                 text(100 * options.max_volume_fraction) + "%)";
    return out;
  }

  const Box3 common = ma.bounds.intersection(mb.bounds);
  SharedSurface shared;
  add_inside(a, b, 0, common, shared);
  add_inside(b, a, 1, common, shared);
  if (!(shared.area > 0)) {
    out.reason = "no surface of either lies inside the other";
    return out;
  }
  out.joint.area = shared.area;
  out.joint.depth = 2 * volume / shared.area;
  out.joint.point = shared.centroid / shared.area;
  if (out.joint.depth > options.max_depth_relative * smaller_diagonal) {
    out.reason = "the layer they share is " + text(out.joint.depth) + " " + unit_name + " thick, " +
                 text(100 * out.joint.depth / smaller_diagonal) + "% of the smaller part's size (a fit is at most " +
                 text(100 * options.max_depth_relative) + "%)";
    return out;
  }
  if (!classify_shape(shared, options, out)) return out;
  out.fit = true;
  return out;
}

}  // namespace blockplan
