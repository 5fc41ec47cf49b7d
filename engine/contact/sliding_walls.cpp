#include "sliding_walls.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace blockplan::detail {
namespace {

constexpr double kDegree = M_PI / 180;

bool in_band(const ContactNormal& n, const Eigen::Vector3d& axis, double sin_band) {
  return std::abs(n.direction.dot(axis)) <= sin_band;
}

/// The area-weighted scatter of the normals `keep` accepts.
template <class Keep>
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scatter_of(const std::vector<ContactNormal>& normals, Keep keep) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const ContactNormal& n : normals)
    if (keep(n)) scatter += n.area * n.direction * n.direction.transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter);
}

/// The direction the walls about `axis` are most nearly perpendicular to, twice over (each time on
/// the band about the last answer); `axis` itself where fewer than three normals are in the band.
Eigen::Vector3d settle(const std::vector<ContactNormal>& normals, Eigen::Vector3d axis, double sin_band) {
  for (int round = 0; round < 2; ++round) {
    const auto count = std::count_if(normals.begin(), normals.end(),
                                     [&](const ContactNormal& n) { return in_band(n, axis, sin_band); });
    if (count < 3) break;
    axis =
        scatter_of(normals, [&](const ContactNormal& n) { return in_band(n, axis, sin_band); }).eigenvectors().col(0);
  }
  return axis;
}

struct Walls {
  double area = 0;
  bool spans = false;      ///< the walls' directions span the plane across the axis
  bool surrounds = false;  ///< and leave no gap of 150° or more around it
};

Walls walls_about(const std::vector<ContactNormal>& normals, const Eigen::Vector3d& axis, double sin_band) {
  Walls w;
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  std::vector<double> azimuth;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const ContactNormal& n : normals)
    if (in_band(n, axis, sin_band)) {
      const Eigen::Vector2d p = Eigen::Vector2d(n.direction.dot(u), n.direction.dot(v)).normalized();
      azimuth.push_back(std::atan2(p.y(), p.x()));
      scatter += n.area * p * p.transpose();
      w.area += n.area;
    }
  if (azimuth.size() < 2 || w.area <= 0) return w;
  // both directions across the axis carry wall: the smaller eigenvalue of the 2-D scatter is not
  // negligible (parallel walls alone give zero)
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> across(scatter);
  w.spans = across.eigenvalues()(0) >= 0.02 * w.area;
  if (!w.spans || azimuth.size() < 3) return w;
  std::sort(azimuth.begin(), azimuth.end());
  double gap = azimuth.front() + 2 * M_PI - azimuth.back();
  for (std::size_t k = 1; k < azimuth.size(); ++k) gap = std::max(gap, azimuth[k] - azimuth[k - 1]);
  w.surrounds = gap < 150 * kDegree;
  return w;
}

}  // namespace

std::optional<SlideAxis> slide_axis(const std::vector<ContactNormal>& normals, double bore_band_deg,
                                    double flank_band_deg) {
  if (normals.size() < 2 || (bore_band_deg <= 0 && flank_band_deg <= 0)) return std::nullopt;
  double total = 0;
  for (const ContactNormal& n : normals) total += n.area;

  // Candidates: the scatter's eigenvectors; and, since a bolt head's seat can outweigh the whole
  // bore in the scatter, every large flat face and the least-scatter direction of what is left
  // once that face (and its opposite) is set aside.
  std::vector<Eigen::Vector3d> candidates;
  {
    const auto all = scatter_of(normals, [](const ContactNormal&) { return true; });
    for (int k = 0; k < 3; ++k) candidates.push_back(all.eigenvectors().col(k));
  }
  constexpr int kLargeFaces = 6;
  const double cos_aside = std::cos(30 * kDegree);
  int faces = 0;
  for (const ContactNormal& face : normals) {  // largest area first
    if (face.area < 0.05 * total || faces++ == kLargeFaces) break;
    candidates.push_back(face.direction);
    candidates.push_back(
        scatter_of(normals,
                   [&](const ContactNormal& n) { return std::abs(n.direction.dot(face.direction)) < cos_aside; })
            .eigenvectors()
            .col(0));
  }

  std::optional<SlideAxis> best;
  double best_area = 0;
  auto consider = [&](const Eigen::Vector3d& candidate, double band_deg, bool bore) {
    if (band_deg <= 0) return;
    const double sin_band = std::sin(band_deg * kDegree);
    const Eigen::Vector3d axis = settle(normals, candidate, sin_band);
    const Walls w = walls_about(normals, axis, sin_band);
    if (!w.spans || (bore && !w.surrounds)) return;
    // a bore says more than a slot: surrounding walls win, then the most wall area
    const bool better =
        !best || (w.surrounds && !best->surrounds) || (w.surrounds == best->surrounds && w.area > best_area);
    if (better) best_area = w.area, best = SlideAxis{axis, band_deg, w.surrounds};
  };
  for (const Eigen::Vector3d& candidate : candidates) {
    consider(candidate, bore_band_deg, true);
    consider(candidate, flank_band_deg, false);
  }
  if (!best) return best;
  // A wide band lets in a thread's slanted crests, which pull the fit off by ~1e-3; the straightest
  // walls, as long as they still hold the axis as firmly, say where it is.
  for (const double narrow_deg : {3.0, 1.0}) {
    if (narrow_deg >= best->band_deg) continue;
    const double sin_narrow = std::sin(narrow_deg * kDegree);
    const Eigen::Vector3d axis = settle(normals, best->axis, sin_narrow);
    const Walls w = walls_about(normals, axis, sin_narrow);
    if (!w.spans || w.surrounds != best->surrounds) break;
    best->axis = axis;
  }
  Eigen::Index largest;
  best->axis.cwiseAbs().maxCoeff(&largest);
  if (best->axis[largest] < 0) best->axis = -best->axis;
  return best;
}

void straighten_walls(std::vector<ContactNormal>& normals, const Eigen::Vector3d& axis, double band_deg) {
  const double sin_band = std::sin(band_deg * kDegree);
  for (ContactNormal& n : normals) {
    const double along = n.direction.dot(axis);
    if (std::abs(along) <= sin_band) n.direction = (n.direction - along * axis).normalized();
  }
}

void unify_slide_axes(std::vector<Contact>& contacts, const std::vector<double>& band_deg, std::size_t part_count,
                      double max_angle_deg) {
  const double cos_max = std::cos(max_angle_deg * kDegree);
  std::vector<std::vector<std::size_t>> walls_of(part_count);
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (!contacts[k].slide_axis.isZero()) walls_of[contacts[k].a].push_back(k), walls_of[contacts[k].b].push_back(k);
  std::vector<std::size_t> parent(contacts.size());
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
  auto root = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  for (const auto& walls : walls_of)
    for (std::size_t i = 0; i < walls.size(); ++i)
      for (std::size_t j = i + 1; j < walls.size(); ++j)
        if (std::abs(contacts[walls[i]].slide_axis.dot(contacts[walls[j]].slide_axis)) >= cos_max) {
          const std::size_t ri = root(walls[i]), rj = root(walls[j]);
          if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
        }
  std::vector<std::vector<std::size_t>> groups(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (!contacts[k].slide_axis.isZero()) groups[root(k)].push_back(k);
  for (const auto& group : groups) {
    if (group.size() < 2) continue;
    const Eigen::Vector3d& first = contacts[group.front()].slide_axis;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k : group) {
      const Eigen::Vector3d& axis = contacts[k].slide_axis;
      sum += contacts[k].area * (axis.dot(first) < 0 ? Eigen::Vector3d(-axis) : axis);
    }
    Eigen::Vector3d mean = sum.normalized();
    if (std::any_of(group.begin(), group.end(),
                    [&](std::size_t k) { return std::abs(contacts[k].slide_axis.dot(mean)) < cos_max; }))
      continue;  // a chain of small turns, not one axis
    Eigen::Index largest;
    mean.cwiseAbs().maxCoeff(&largest);
    if (mean[largest] < 0) mean = -mean;
    for (std::size_t k : group) {
      straighten_walls(contacts[k].normals, mean, band_deg[k]);
      contacts[k].slide_axis = mean;
    }
  }
}

}  // namespace blockplan::detail
