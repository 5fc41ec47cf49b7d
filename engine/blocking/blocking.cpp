#include "blockplan/blocking.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "blockplan/error.hpp"

namespace blockplan {

BlockingMeasure parse_blocking(const std::string& name) {
  if (name == "shell") return BlockingMeasure::shell;
  if (name == "swept") return BlockingMeasure::swept;
  BP_FAIL(usage, "unknown blocking measure '" << name << "' (use shell or swept)");
}

const char* blocking_name(BlockingMeasure measure) { return measure == BlockingMeasure::shell ? "shell" : "swept"; }

double Dig::tau(std::size_t i) const { return w.row(static_cast<Eigen::Index>(i)).sum(); }

double Dig::tau(const std::vector<std::size_t>& set) const {
  std::vector<char> in(static_cast<std::size_t>(w.rows()), 0);
  for (std::size_t i : set) in[i] = 1;
  double total = 0;
  for (std::size_t i : set)
    for (Eigen::Index j = 0; j < w.cols(); ++j)
      if (!in[static_cast<std::size_t>(j)]) total += w(static_cast<Eigen::Index>(i), j);
  return total;
}

Eigen::VectorXd blocking_row(const Assembly& assembly, std::size_t i, const Freedom& cone, const GeometryEngine& engine,
                             const DigOptions& options) {
  const std::size_t n = assembly.parts.size();
  Eigen::VectorXd row = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  const std::vector<Eigen::Vector3d> directions = sample_directions(cone, options.directions);
  if (directions.empty()) return row;
  const double step = options.step > 0 ? options.step : engine.resolution();
  const Eigen::Vector3d centre = assembly.parts[i].mass.centroid;
  // out to the far side of the assembly
  const Box3 box = assembly.bounds();
  double reach = 0;
  for (int c = 0; c < 8; ++c) reach = std::max(reach, (box.corner(static_cast<Box3::CornerType>(c)) - centre).norm());
  const int shells = static_cast<int>(std::ceil(reach / step));

  // Directions inside part j at shell k, for the parts met so far: counts[slot[j] · (shells + 1) + k].
  // Kept per thread and reset by slot, so a row allocates nothing once the buffers have grown.
  thread_local std::vector<int> slot, counts, met_parts;
  thread_local std::vector<RaySegment> segments;
  slot.assign(n, -1);
  met_parts.clear();
  counts.clear();
  const std::size_t stride = static_cast<std::size_t>(shells) + 1;
  std::vector<int> swept(n, 0);
  std::vector<char> met(n, 0);
  for (const Eigen::Vector3d& u : directions) {
    engine.trace(centre, u, reach, segments);
    for (const RaySegment& s : segments) {
      if (s.part == static_cast<int>(i)) continue;  // a part does not block itself
      const auto j = static_cast<std::size_t>(s.part);
      if (!met[j]) met[j] = 1, ++swept[j];
      if (options.measure != BlockingMeasure::shell) continue;
      // shells k ≥ 1 with k·step in [enter, exit)
      const int k0 = std::max(1, static_cast<int>(std::ceil(s.enter / step)));
      const int k1 = std::min(shells, static_cast<int>(std::ceil(s.exit / step)) - 1);
      if (k1 < k0) continue;
      if (slot[j] < 0) {
        slot[j] = static_cast<int>(met_parts.size());
        met_parts.push_back(s.part);
        counts.resize(counts.size() + stride, 0);
      }
      int* c = counts.data() + static_cast<std::size_t>(slot[j]) * stride;
      for (int k = k0; k <= k1; ++k) ++c[k];
    }
    for (const RaySegment& s : segments) met[static_cast<std::size_t>(s.part)] = 0;
  }
  const double total = static_cast<double>(directions.size());
  if (options.measure == BlockingMeasure::swept) {
    for (std::size_t j = 0; j < n; ++j) row[static_cast<Eigen::Index>(j)] = swept[j] / total;
  } else {
    for (std::size_t m = 0; m < met_parts.size(); ++m) {
      const int* c = counts.data() + m * stride;
      row[met_parts[m]] = *std::max_element(c, c + stride) / total;
    }
  }
  return row;
}

Dig compute_dig(const Assembly& assembly, const LiaisonGraph& contacts, const GeometryEngine& engine,
                const DigOptions& options) {
  const std::size_t n = assembly.parts.size();
  std::vector<std::size_t> parts = options.parts;
  if (parts.empty())
    for (std::size_t i = 0; i < n; ++i) parts.push_back(i);
  std::vector<char> present(n, 0);
  for (std::size_t p : parts) present[p] = 1;
  const std::size_t base = options.base < n && present[options.base] ? options.base : assembly.base_part(parts);
  Dig dig;
  dig.w = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  dig.freedom.resize(n);
  dig.step = options.step > 0 ? options.step : engine.resolution();
  dig.directions = options.directions;
  dig.measure = options.measure;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(parts.size()); ++k) {
    const std::size_t i = parts[static_cast<std::size_t>(k)];
    const auto ii = static_cast<Eigen::Index>(i);
    std::vector<std::size_t> reference;
    if (options.base_only) {
      if (i != base) reference.push_back(base);
    } else {
      for (std::size_t j : parts)
        if (j != i) reference.push_back(j);
    }
    Freedom cone = local_freedom(constraint_normals(contacts, {i}, reference));
    if (cone.type == FreedomType::locked) {
      for (std::size_t j : reference)
        if (contacts.find(i, j)) dig.w(ii, static_cast<Eigen::Index>(j)) = 1;
    } else {
      Eigen::VectorXd row = blocking_row(assembly, i, cone, engine, options);
      for (std::size_t j = 0; j < n; ++j)
        if (present[j]) dig.w(ii, static_cast<Eigen::Index>(j)) = row[static_cast<Eigen::Index>(j)];
    }
    dig.freedom[i] = std::move(cone);
  }
  return dig;
}

void write_dig_csv(const std::string& file, const Assembly& assembly, const Dig& dig) {
  std::ofstream out(file);
  BP_CHECK(out.good(), input, "cannot write " << file);
  for (const Part& p : assembly.parts) out << "," << p.name;
  out << "\n";
  out.precision(6);
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    out << assembly.parts[i].name;
    for (Eigen::Index j = 0; j < dig.w.cols(); ++j) out << "," << dig.w(static_cast<Eigen::Index>(i), j);
    out << "\n";
  }
  BP_CHECK(out.good(), input, "cannot write " << file);
}

}  // namespace blockplan
