#include "blockplan/blocking.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/freedom_memo.hpp"
#include "blockplan/voxel.hpp"

namespace blockplan {

double Dig::w(std::size_t i, std::size_t j) const { return detail::w_in_row(rows[i], j); }

std::size_t Dig::entries() const {
  std::size_t total = 0;
  for (const auto& row : rows) total += row.size();
  return total;
}

Eigen::MatrixXd Dig::dense() const {
  const auto n = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (const DigEntry& e : rows[i]) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(e.part)) = e.w;
  return m;
}

double Dig::tau(std::size_t i) const {
  double total = 0;
  for (const DigEntry& e : rows[i]) total += e.w;
  return total;
}

double Dig::tau(const std::vector<std::size_t>& set) const {
  return detail::tau_sum([this](std::size_t i) -> const std::vector<DigEntry>& { return rows[i]; }, set,
                         [](std::size_t) { return true; });
}

double Dig::tau(const std::vector<std::size_t>& set, const std::vector<char>& counted) const {
  return detail::tau_sum([this](std::size_t i) -> const std::vector<DigEntry>& { return rows[i]; }, set,
                         [&counted](std::size_t j) { return counted[j] != 0; });
}

std::vector<DigEntry> blocking_row(const Assembly& assembly, std::size_t i, const Freedom& cone,
                                   const GeometryEngine& engine, const DigOptions& options) {
  const std::size_t n = assembly.parts.size();
  std::vector<DigEntry> row;
  const std::vector<Eigen::Vector3d> directions = sample_directions(cone, options.directions);
  if (directions.empty()) return row;
  const double step = options.step > 0 ? options.step : engine.resolution();
  const Eigen::Vector3d centre = assembly.parts[i].mass.centroid;
  // out to the far side of the assembly
  const Box3 box = assembly.bounds();
  double reach = 0;
  for (int c = 0; c < 8; ++c) reach = std::max(reach, (box.corner(static_cast<Box3::CornerType>(c)) - centre).norm());
  const int shells = static_cast<int>(std::ceil(reach / step));

  // Directions inside part j at shell k, for the parts met so far, as differences: a segment over
  // shells k0..k1 adds one at counts[slot[j] · (shells + 2) + k0] and takes one away after k1, so
  // it costs two additions however many shells it spans (a part's interior spans hundreds); the
  // counts are their running sums. Kept per thread and reset by slot, so a row allocates nothing
  // once the buffers have grown.
  // swept[j]: directions that meet j; met: j already met along this direction. Both per thread,
  // grown once and cleared entry by entry, so a row costs what it meets, not n.
  thread_local std::vector<int> slot, counts, met_parts, swept;
  thread_local std::vector<char> met;
  thread_local std::vector<RaySegment> segments;
  slot.assign(n, -1);
  swept.assign(n, 0);
  met.assign(n, 0);
  met_parts.clear();
  counts.clear();
  std::vector<std::size_t> swept_parts;
  const std::size_t stride = static_cast<std::size_t>(shells) + 2;
  for (const Eigen::Vector3d& u : directions) {
    engine.trace(centre, u, reach, segments);
    for (const RaySegment& s : segments) {
      if (s.part == static_cast<int>(i)) continue;  // a part does not block itself
      const auto j = static_cast<std::size_t>(s.part);
      if (!met[j]) {
        met[j] = 1;
        if (swept[j]++ == 0) swept_parts.push_back(j);
      }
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
      ++c[k0];
      --c[k1 + 1];
    }
    for (const RaySegment& s : segments) met[static_cast<std::size_t>(s.part)] = 0;
  }
  const double total = static_cast<double>(directions.size());
  if (options.measure == BlockingMeasure::swept) {
    for (std::size_t j : swept_parts) row.push_back({j, swept[j] / total});
  } else {
    for (std::size_t m = 0; m < met_parts.size(); ++m) {
      const int* c = counts.data() + m * stride;
      int inside = 0, most = 0;
      for (std::size_t k = 0; k < stride; ++k) most = std::max(most, inside += c[k]);
      if (most > 0) row.push_back({static_cast<std::size_t>(met_parts[m]), most / total});
    }
  }
  std::sort(row.begin(), row.end(), [](const DigEntry& x, const DigEntry& y) { return x.part < y.part; });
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
  dig.rows.resize(n);
  if (options.keep_cones) dig.freedom.resize(n);
  dig.step = options.step > 0 ? options.step : engine.resolution();
  dig.directions = options.directions;
  dig.measure = options.measure;

  auto compute_row = [&](std::size_t i) {
    // the cone from contacts with the base alone, or with every other part of the subassembly
    // (i's own flag does not count: a part has no contact with itself)
    std::vector<std::size_t> base_only;
    if (i != base) base_only.push_back(base);
    Freedom cone = local_freedom(
        options.base_only ? constraint_normals(contacts, {i}, base_only) : constraint_normals(contacts, {i}, present),
        options.freedoms);
    std::vector<DigEntry>& row = dig.rows[i];
    if (cone.type == FreedomType::locked) {
      // the parts it touches within the subassembly (and, with base-only freedom, the base alone)
      for (std::size_t j : contacts.neighbours(i))
        if (present[j] && j != i && (!options.base_only || j == base)) row.push_back({j, 1.0});
      std::sort(row.begin(), row.end(), [](const DigEntry& x, const DigEntry& y) { return x.part < y.part; });
    } else {
      for (const DigEntry& e : blocking_row(assembly, i, cone, engine, options))
        if (present[e.part]) row.push_back(e);
    }
    if (options.keep_cones) dig.freedom[i] = std::move(cone);
  };

  // Blocks of rows in part order, each across threads; after each block the rows so far are
  // projected onto all of them and checked against the budget.
  const std::size_t budget = options.memory_budget ? options.memory_budget : default_memory_budget();
  const std::vector<std::size_t>& rows = options.rows.empty() ? parts : options.rows;
  for (std::size_t i : rows)
    BP_CHECK(i < n && present[i], usage, "DIG row " << i << " asked for outside its subassembly");
  const std::size_t block = std::max<std::size_t>(64, rows.size() / 20);
  std::size_t entries = 0;
  for (std::size_t begin = 0; begin < rows.size(); begin += block) {
    const std::size_t end = std::min(rows.size(), begin + block);
#pragma omp parallel for schedule(dynamic, 1) if (end - begin > 1)
    for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(begin); k < static_cast<std::ptrdiff_t>(end); ++k)
      compute_row(rows[static_cast<std::size_t>(k)]);
    for (std::size_t k = begin; k < end; ++k) entries += dig.rows[rows[k]].size();
    if (options.progress) options.progress(end, rows.size());
    const double per_row =
        static_cast<double>(entries * sizeof(DigEntry)) / static_cast<double>(end) +
        static_cast<double>(sizeof(std::vector<DigEntry>) + (options.keep_cones ? sizeof(Freedom) : 0));
    const double projected = per_row * static_cast<double>(rows.size());
    BP_CHECK(projected <= static_cast<double>(budget), limit,
             "the DIG of " << rows.size() << " parts would need about " << bytes_text(projected) << " (" << entries
                           << " entries in its first " << end << " rows), beyond the memory budget of "
                           << bytes_text(static_cast<double>(budget)) << "; about "
                           << static_cast<std::size_t>(static_cast<double>(budget) / per_row)
                           << " parts would fit: take fewer --directions or raise --memory-budget");
  }
  return dig;
}

void write_dig_csv(const std::string& file, const Assembly& assembly, const Dig& dig) {
  std::ostringstream out;
  for (const Part& p : assembly.parts) out << "," << csv_field(p.name);
  out << "\n";
  out.precision(6);
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    out << csv_field(assembly.parts[i].name);
    std::size_t j = 0;
    for (const DigEntry& e : dig.rows[i]) {
      for (; j < e.part; ++j) out << ",0";
      out << "," << e.w;
      ++j;
    }
    for (; j < assembly.parts.size(); ++j) out << ",0";
    out << "\n";
  }
  write_file_atomically(file, out.str());
}

}  // namespace blockplan
