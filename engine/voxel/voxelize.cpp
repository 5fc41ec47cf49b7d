#include <fcntl.h>
#include <octomap/ColorOcTree.h>
#include <unistd.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/text.hpp"
#include "blockplan/voxel.hpp"
#include "column_raster.hpp"
#include "octomap_keys.hpp"
#include "octree_build.hpp"
#include "voxel_scene_data.hpp"

namespace blockplan {
namespace fs = std::filesystem;
namespace {

using detail::kKeyMax;
using detail::kKeyOffset;

// Bytes at peak of the scene the planner holds, which follows the parts' surfaces: per voxel of
// surface (area / edge²: the column runs, the label grid's bricks that hold more than one label,
// the engine's surface rows and axis runs) and per voxel of volume (the bricks one part fills, held
// without labels). Measured on the cube frame (real CAD, 20 beams and corners, 866 mm across) at
// 0.85 and 0.5 mm: 7–12 bytes a surface voxel and 0.16 a voxel; taken at 32 and 0.25.
constexpr double kBytesPerSurfaceVoxel = 32, kBytesPerVolumeVoxel = 0.25;
// Bytes per voxel at peak where keys and trees are kept (`voxelize`, export): the key (6), the part's tree before
// pruning (leaf 16 + a share of the inner nodes and their 64-byte child arrays ≈ 12), the labelled scene (≈ 28), a span
// share (≈ 2). Calibrated against memoryUsage() on solid boxes; pruning then frees most of it.
constexpr double kBytesPerKeptVoxel = 64;

// The default edge stops where the parts fill this many voxels (coarsest_default_resolution): a
// 10,000-part module grid takes 56 million at its 1 mm, and no real export tried needs more than a
// million; a thin foil would otherwise take the edge, and the memory, down with it.
constexpr double kDefaultVoxelsLeast = 1 << 22;
constexpr double kDefaultVoxelsPerPart = 1 << 16;

double key_centre(int key, double resolution) {
  return (static_cast<double>(key - kKeyOffset) + 0.5) * resolution;  // as OcTree::keyToCoord
}

/// Smallest resolution at which every coordinate fits the key range, a little rounded up.
double resolution_for_key_range(double far) {
  const double r = far / (kKeyOffset - 16);
  const double scale = std::pow(10.0, std::floor(std::log10(r)) - 1);
  return std::ceil(r / scale) * scale;
}

/// How far the assembly reaches from `origin`, the largest coordinate.
double reach_from(const Assembly& assembly, const Eigen::Vector3d& origin) {
  const Box3 box = assembly.bounds();
  return std::max((box.min() - origin).cwiseAbs().maxCoeff(), (box.max() - origin).cwiseAbs().maxCoeff());
}

/// Largest coordinate the keys take at `resolution`, a voxel of margin kept on either side.
double key_reach(double resolution) { return (kKeyOffset - 2) * resolution; }

/// VoxelScene::origin: the grid moved by under a quarter voxel so that the assembly's bounds centre
/// falls on a voxel boundary or a voxel centre, so that the grid is its own mirror image about the
/// assembly's three mid-planes. CAD products are mostly symmetric about those planes, and a left part
/// and its mirrored right part then get mirrored voxels: the same blocking fractions, where a grid
/// laid about the model's origin gave them τ a direction apart and the voxel plan took them in the
/// other order than the exact one (cube-frame, pump-threaded). An assembly beyond the key range from
/// there is moved a further whole number of voxels, to about its centre.
Eigen::Vector3d voxel_origin(const Assembly& assembly, double resolution) {
  const Eigen::Vector3d centre = assembly.bounds().center();
  const double half = resolution / 2;
  const Eigen::Vector3d nudge = centre - (centre / half).array().round().matrix() * half;
  if (reach_from(assembly, nudge) < key_reach(resolution)) return nudge;
  return nudge + (centre / resolution).array().round().matrix() * resolution;
}

/// The finest resolution at or above `from` (rounded to two significant digits) that fits the
/// memory budget: what a message suggests must pass every check.
double fitting_resolution(const Assembly& assembly, double from, std::size_t budget, bool keys_or_trees) {
  double r = from;
  auto bytes = [&](double edge) { return static_cast<double>(estimate_voxels(assembly, edge, keys_or_trees).bytes); };
  for (int k = 0; k < 200 && bytes(r) > static_cast<double>(budget); ++k)
    r *= std::max(1.01, std::cbrt(bytes(r) / static_cast<double>(budget)) * 1.01);
  const double scale = std::pow(10.0, std::floor(std::log10(r)) - 1);
  return std::ceil(r / scale) * scale;
}

void check_key_range(const Assembly& assembly, double resolution, const Eigen::Vector3d& origin, std::size_t budget,
                     bool keys_or_trees) {
  const double far = reach_from(assembly, origin);
  BP_CHECK(far < key_reach(resolution), limit,
           "at resolution " << length_text(resolution, assembly) << " OctoMap's 16-bit keys reach ±"
                            << length_text(kKeyOffset * resolution, assembly) << ", but the assembly reaches "
                            << length_text(far, assembly)
                            << (origin.cwiseAbs().maxCoeff() < resolution ? " from the origin" : " from its centre")
                            << "; use --resolution "
                            << length_text(
                                   fitting_resolution(assembly, resolution_for_key_range(far), budget, keys_or_trees),
                                   assembly)
                            << " or coarser");
}

void check_memory(const Assembly& assembly, double resolution, std::size_t budget, bool keys_or_trees) {
  const VoxelEstimate estimate = estimate_voxels(assembly, resolution, keys_or_trees);
  if (static_cast<double>(estimate.bytes) <= static_cast<double>(budget)) return;
  BP_FAIL(limit, "voxelising at resolution "
                     << length_text(resolution, assembly) << " needs about " << bytes_text(estimate.bytes) << " ("
                     << estimate.voxels << " voxels), beyond the memory budget of " << bytes_text(budget)
                     << "; use --resolution "
                     << length_text(fitting_resolution(assembly, resolution, budget, keys_or_trees), assembly)
                     << " or coarser, or raise --memory-budget");
}

// Columns cut at once: the cutter's scratch is about 100 bytes a column (crossings held twice while
// sorted, the spans, the column index), and a 2.2 m base plate at 1 mm is 4 million columns, whose
// 400 MB of scratch was half the 10,000-part module grid's peak. Cut in bands of rows instead, a
// 26 MB scratch at most; a band passes over every triangle, which costs nothing next to the cutting
// on parts this wide.
constexpr std::size_t kColumnsPerBand = std::size_t{1} << 18;

/// The part's voxels as runs along z, column by column (y, then x, then z upward).
/// `origin`: VoxelScene::origin.
std::vector<ColumnRun> part_runs(const TriMesh& mesh, const Box3& box, double resolution,
                                 const Eigen::Vector3d& origin) {
  const double inv = 1.0 / resolution;
  auto key_of = [&](double c) { return static_cast<int>(std::floor(c * inv)) + kKeyOffset; };
  const int kx0 = key_of(box.min().x() - origin.x()), kx1 = key_of(box.max().x() - origin.x());
  const int ky0 = key_of(box.min().y() - origin.y()), ky1 = key_of(box.max().y() - origin.y());
  // First key whose centre is ≥ z (model units): a span [enter, exit) holds the keys [lo, hi).
  auto first_key_at_or_above = [&](double z) {
    const double c = z - origin.z();
    int k = static_cast<int>(std::ceil(c * inv - 0.5)) + kKeyOffset;
    while (key_centre(k, resolution) < c) ++k;
    while (key_centre(k - 1, resolution) >= c) --k;
    return std::clamp(k, 0, kKeyMax);  // check_key_range keeps every part two keys inside
  };
  detail::ColumnLattice band;
  for (int k = kx0; k <= kx1; ++k) band.xs.push_back(key_centre(k, resolution) + origin.x());
  const int rows_per_band = static_cast<int>(std::max<std::size_t>(1, kColumnsPerBand / band.xs.size()));
  std::vector<ColumnRun> runs;
  detail::ColumnSpans spans;
  for (int band_y0 = ky0; band_y0 <= ky1; band_y0 += rows_per_band) {
    const int band_y1 = std::min(ky1, band_y0 + rows_per_band - 1);
    band.ys.clear();
    for (int k = band_y0; k <= band_y1; ++k) band.ys.push_back(key_centre(k, resolution) + origin.y());
    detail::cut_columns(mesh, band, spans);
    for (std::size_t j = 0; j < band.ys.size(); ++j)
      for (std::size_t i = 0; i < band.xs.size(); ++i) {
        const std::size_t c = band.index(i, j);
        for (std::size_t s = spans.begin(c); s < spans.end(c); ++s) {
          const int lo = first_key_at_or_above(spans.spans[s].enter), hi = first_key_at_or_above(spans.spans[s].exit);
          if (lo < hi)
            runs.push_back({static_cast<std::uint16_t>(kx0 + static_cast<int>(i)),
                            static_cast<std::uint16_t>(band_y0 + static_cast<int>(j)), static_cast<std::uint16_t>(lo),
                            static_cast<std::uint16_t>(hi)});
        }
      }
  }
  runs.shrink_to_fit();  // held until the grid is built, beside every other part's
  return runs;
}

std::size_t voxel_count_of(const std::vector<ColumnRun>& runs) {
  std::size_t n = 0;
  for (const ColumnRun& r : runs) n += static_cast<std::size_t>(r.z_end - r.z_begin);
  return n;
}

/// Every voxel's key, in the runs' order.
std::vector<octomap::OcTreeKey> keys_of(const std::vector<ColumnRun>& runs) {
  std::vector<octomap::OcTreeKey> keys;
  keys.reserve(voxel_count_of(runs));
  for (const ColumnRun& r : runs)
    for (int z = r.z_begin; z < r.z_end; ++z) keys.emplace_back(r.x, r.y, static_cast<octomap::key_type>(z));
  return keys;
}

/// f(Morton code) of every voxel of the runs.
template <class F>
void for_each_code(const std::vector<ColumnRun>& runs, F&& f) {
  for (const ColumnRun& r : runs)
    for (int z = r.z_begin; z < r.z_end; ++z)
      f(detail::morton_code(octomap::OcTreeKey(r.x, r.y, static_cast<octomap::key_type>(z))));
}

/// An OcTree that can be built in one go from sorted voxels (octree_build.hpp). Without ray buffers:
/// OctoMap gives every tree a 100,000-key KeyRay per OpenMP thread (600 kB each) for insertRay and
/// insertPointCloud, which a part's tree never uses: 12 GB reserved at 10,000 parts on two threads.
class PartOcTree : public octomap::OcTree {
 public:
  explicit PartOcTree(double resolution) : OcTree(resolution) { clearKeyRays(); }

  void build(const std::vector<std::uint64_t>& sorted_codes) {
    clear();
    if (sorted_codes.empty()) return;
    root = new octomap::OcTreeNode();
    tree_size = 1;
    size_changed = true;
    const float occupied = getClampingThresMaxLog();
    detail::build_octant(
        root, detail::kTreeDepth, sorted_codes.data(), sorted_codes.data() + sorted_codes.size(), 0,
        [](std::uint64_t, std::uint64_t) { return true; },
        [occupied](octomap::OcTreeNode* n, std::uint64_t) { n->setLogOdds(occupied); },
        [this](octomap::OcTreeNode* n, unsigned i) { return createNodeChild(n, i); });  // counts nodes
  }
};

std::unique_ptr<octomap::OcTree> tree_of(std::vector<std::uint64_t> codes, double resolution) {
  detail::radix_sort_codes(codes, 0);
  auto tree = std::make_unique<PartOcTree>(resolution);
  tree->build(codes);
  return tree;
}

/// The labelled scene octree: every voxel tagged with its part, sorted stably by position, so that
/// of two parts claiming a voxel the lower-numbered one comes first and keeps it.
std::unique_ptr<LabelOcTree> labelled_tree(const VoxelScene& scene, const std::vector<std::vector<ColumnRun>>& runs) {
  std::vector<std::uint64_t> entries;
  entries.reserve(scene.voxel_count());
  for (std::size_t i = 0; i < runs.size(); ++i)
    for_each_code(runs[i], [&](std::uint64_t code) { entries.push_back(code << 16 | (i + 1)); });
  detail::radix_sort_codes(entries, 16);
  std::size_t kept = 0;
  for (std::size_t e = 0; e < entries.size(); ++e)
    if (!kept || (entries[kept - 1] >> 16) != (entries[e] >> 16)) entries[kept++] = entries[e];
  entries.resize(kept);
  auto tree = std::make_unique<LabelOcTree>(scene.resolution);
  tree->build(entries);
  return tree;
}

/// Debian's liboctomap was built with its debug output on, so its writers print " done." on stderr.
/// Silence file descriptor 2 while they run; the CLI's own diagnostics stay untouched.
class QuietStderr {
 public:
  QuietStderr() : saved_(dup(STDERR_FILENO)) {
    std::fflush(stderr);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, STDERR_FILENO), close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) dup2(saved_, STDERR_FILENO), close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

std::string file_safe(const std::string& name) {
  std::string out = file_safe_name(name);
  if (out.empty() || out[0] == '.') out = "_" + out;
  return out;
}

}  // namespace

VoxelScene::VoxelScene() : data_(std::make_unique<VoxelSceneData>()) {}
VoxelScene::~VoxelScene() = default;
VoxelScene::VoxelScene(VoxelScene&&) noexcept = default;
VoxelScene& VoxelScene::operator=(VoxelScene&&) noexcept = default;

std::size_t VoxelScene::voxel_count() const {
  std::size_t n = 0;
  for (const auto& p : parts) n += p.voxel_count;
  return n;
}

std::size_t VoxelScene::conflicts() const { return data_->grid.conflicts(); }

std::size_t VoxelScene::memory_bytes() const {
  std::size_t bytes = data_->grid.memory_bytes() + (data_->labels ? data_->labels->memoryUsage() : 0);
  for (const auto& p : data_->parts)
    bytes += (p.tree ? p.tree->memoryUsage() : 0) + p.keys.capacity() * sizeof(octomap::OcTreeKey);
  return bytes;
}

VoxelGridStats VoxelScene::grid_stats() const {
  const LabelGrid& grid = data_->grid;
  return {LabelGrid::kBrick, grid.allocated_bricks(), grid.uniform_bricks(), grid.packed_bricks(), grid.memory_bytes()};
}

int VoxelScene::part_at(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d p = (point - origin) * (1.0 / resolution);  // as OcTree::coordToKeyChecked
  octomap::OcTreeKey key;
  for (int a = 0; a < 3; ++a) {
    const double k = std::floor(p[a]) + kKeyOffset;
    if (!(k >= 0 && k <= kKeyMax)) return -1;
    key[a] = static_cast<octomap::key_type>(k);
  }
  return data_->part_at(key);
}

bool is_speck(const Assembly& assembly, const Part& part) {
  return part.mass.bounds.sizes().minCoeff() < assembly.bounds().diagonal().norm() / 256.0 / 64.0;
}

namespace {

/// The most voxels the default edge lets the parts fill.
double default_voxel_cap(const Assembly& assembly) {
  return std::max(kDefaultVoxelsLeast, kDefaultVoxelsPerPart * static_cast<double>(assembly.parts.size()));
}

/// The finest edge at which the assembly fits the keys about its centre (voxel_origin), with a
/// voxel of rounding to spare.
double finest_about_centre(const Assembly& assembly) {
  return (assembly.bounds().sizes().maxCoeff() / 2) / (kKeyOffset - 16);
}

/// Why the default edge stops where it does, for the `thin` warning.
std::string default_stop_text(const Assembly& assembly) {
  if (finest_about_centre(assembly) >= coarsest_default_resolution(assembly))
    return "finer, the assembly would not fit OctoMap's 16-bit keys";
  std::ostringstream s;
  s << "finer, its parts would fill more than " << static_cast<std::size_t>(default_voxel_cap(assembly)) << " voxels";
  return s.str();
}

}  // namespace

double coarsest_default_resolution(const Assembly& assembly) {
  double volume = 0;
  for (const Part& p : assembly.parts) volume += p.mass.volume;
  return std::max(std::cbrt(volume / default_voxel_cap(assembly)), finest_about_centre(assembly));
}

double default_resolution(const Assembly& assembly) {
  const double assembly_edge = assembly.bounds().diagonal().norm() / 256.0;
  double resolution = assembly_edge;
  // no part thinner than two voxels, so that none vanishes (a 2 mm chip on a 1 m board); specks
  // (is_speck: thinner than 1/64 of the assembly's edge) do not set it
  for (const Part& p : assembly.parts) {
    const double thinnest = p.mass.bounds.sizes().minCoeff();
    if (thinnest >= assembly_edge / 64.0) resolution = std::min(resolution, thinnest / 2);
  }
  return std::max(resolution, coarsest_default_resolution(assembly));
}

VoxelEstimate estimate_voxels(const Assembly& assembly, double resolution, bool keys_or_trees) {
  VoxelEstimate e;
  double voxels = 0, surface = 0;
  for (const Part& p : assembly.parts) {
    voxels += std::max(1.0, p.mass.volume / std::pow(resolution, 3));
    surface += std::max(1.0, p.mass.area / (resolution * resolution));
  }
  const double bytes =
      keys_or_trees ? voxels * kBytesPerKeptVoxel : surface * kBytesPerSurfaceVoxel + voxels * kBytesPerVolumeVoxel;
  e.voxels = static_cast<std::size_t>(std::min(voxels, 1e18));
  e.bytes = static_cast<std::size_t>(std::min(bytes, 1e18));
  return e;
}

std::string bytes_text(double bytes) {
  std::ostringstream s;
  s.precision(3);
  if (bytes >= 1 << 30) s << bytes / (1 << 30) << " GiB";
  else if (bytes >= 1 << 20) s << bytes / (1 << 20) << " MiB";
  else if (bytes >= 1024) s << bytes / 1024 << " KiB";
  else s << bytes << " B";
  return s.str();
}

std::size_t default_memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::size_t{4} << 30;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) / 2;
}

std::vector<char> slender_parts(const Assembly& assembly, double resolution, double cells) {
  std::vector<char> slender(assembly.parts.size(), 0);
  const double least = cells * resolution;
  for (std::size_t p = 0; p < assembly.parts.size(); ++p) {
    const MassProperties& m = assembly.parts[p].mass;
    const double longest = m.bounds.isEmpty() ? 0 : m.bounds.sizes().maxCoeff();
    slender[p] = longest > 0 && std::abs(m.volume) < least * least * longest;
  }
  return slender;
}

std::size_t VoxelScene::slender_count() const {
  return static_cast<std::size_t>(std::count(slender.begin(), slender.end(), 1));
}

namespace {

/// Every part's column runs (OpenMP across parts), and its voxel count, keys and octree as asked.
std::vector<std::vector<ColumnRun>> voxelise_parts(const Assembly& assembly, const VoxelOptions& options,
                                                   VoxelScene& scene) {
  const std::size_t n = assembly.parts.size();
  scene.parts.resize(n);
  scene.data().parts.resize(n);
  std::vector<std::vector<ColumnRun>> runs(n);  // until the grid is built from them
  std::size_t done = 0;
  std::mutex progress_mutex;
#pragma omp parallel
  {
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
      const Part& part = assembly.parts[static_cast<std::size_t>(i)];
      PartVoxels& out = scene.parts[static_cast<std::size_t>(i)];
      runs[static_cast<std::size_t>(i)] = part_runs(part.mesh, part.mass.bounds, scene.resolution, scene.origin);
      const auto& own = runs[static_cast<std::size_t>(i)];
      PartOccupancy& occupancy = scene.data().parts[static_cast<std::size_t>(i)];
      if (options.keep_keys) occupancy.keys = keys_of(own);
      out.voxel_count = voxel_count_of(own);
      if (options.octrees) {
        std::vector<std::uint64_t> codes;
        codes.reserve(out.voxel_count);
        for_each_code(own, [&](std::uint64_t code) { codes.push_back(code); });
        occupancy.tree = tree_of(std::move(codes), scene.resolution);
      }
      out.mesh_volume = part.mass.volume;
      out.voxel_volume = static_cast<double>(out.voxel_count) * std::pow(scene.resolution, 3);
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(++done, n);
      }
    }
    detail::release_cut_scratch();  // not held on through planning
  }

  return runs;
}

/// What voxelising lost, part by part: a speck, a part thinner than two voxels at the default
/// edge or one that gets no voxel at it (named, planned on its mesh), a part with no voxel at an
/// edge asked for (an error), a volume error beyond the warning's fraction.
void check_parts_seen(const Assembly& assembly, const VoxelOptions& options, VoxelScene& scene) {
  const std::size_t n = assembly.parts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Part& part = assembly.parts[i];
    const PartVoxels& pv = scene.parts[i];
    const std::string file = assembly.file_of(part);
    const double thinnest = part.mass.bounds.sizes().minCoeff();
    // named in a warning and planned on its mesh: every free voxel sweep is swept again exactly
    auto unseen = [&](const char* kind, const std::string& message) {
      scene.unseen.push_back({file, part.name, kind, message, {{"extent", thinnest}}});
      scene.warnings.push_back(scene.unseen.back());
    };
    const bool default_edge = options.resolution <= 0;
    if (pv.voxel_count == 0 && default_edge && is_speck(assembly, part)) {
      unseen("speck", "far below the assembly's scale (its smallest extent is " + length_text(thinnest, assembly) +
                          ", the assembly " + length_text(assembly.bounds().diagonal().norm(), assembly) +
                          " across): no voxel at the " + length_text(scene.resolution, assembly) +
                          " its neighbours need; planning sweeps it exactly");
      continue;
    }
    if (default_edge && thinnest < 2 * scene.resolution * (1 - 1e-9)) {
      // the default stopped at coarsest_default_resolution above what this part needs
      std::ostringstream s;
      s << "thinner (" << length_text(thinnest, assembly) << ") than two voxels at the default edge "
        << length_text(scene.resolution, assembly) << " (" << default_stop_text(assembly) << "): " << pv.voxel_count
        << " voxels hold it, and planning sweeps it exactly; --resolution " << length_text(thinnest / 2, assembly)
        << " voxelises it whole";
      unseen("thin", s.str());
      continue;
    }
    if (pv.voxel_count == 0 && default_edge) {
      // thicker by its bounds than two default edges, and still no voxel centre in it: a needle
      // or a sheet lying across the axes is thinner than its box shows (found by the pipeline fuzz
      // target: a cylinder 0.063 mm across its box at a 0.024 mm edge)
      unseen("thin", "no voxel centre lies inside it at the default edge " + length_text(scene.resolution, assembly) +
                         " (its bounds are " + length_text(thinnest, assembly) +
                         " across at their thinnest, but it lies across the axes thinner than that): planning "
                         "sweeps it exactly; a finer --resolution voxelises it");
      continue;
    }
    if (pv.voxel_count == 0)
      throw Error(ErrorCategory::input,
                  "vanishes at resolution " + length_text(scene.resolution, assembly) +
                      ": no voxel centre lies inside it (its smallest extent is " + length_text(thinnest, assembly) +
                      "); use --resolution " + length_text(thinnest / 2, assembly) + " or finer",
                  file, part.name);
    if (std::abs(pv.relative_error()) > options.volume_warning) {
      std::ostringstream s;
      s.precision(3);
      s << "voxel volume differs from the mesh volume by " << 100 * pv.relative_error() << "% at resolution "
        << length_text(scene.resolution, assembly);
      scene.warnings.push_back({file, part.name, "voxel-volume", s.str(), {{"relative_error", pv.relative_error()}}});
    }
  }
}

}  // namespace

VoxelScene voxelize(const Assembly& assembly, const VoxelOptions& options) {
  VoxelScene scene;
  scene.resolution = options.resolution > 0 ? options.resolution : default_resolution(assembly);
  BP_CHECK(std::isfinite(scene.resolution) && scene.resolution > 0, usage,
           "resolution must be a positive number, got " << scene.resolution);
  BP_CHECK(assembly.parts.size() <= kMaxLabelledParts, limit,
           "the labelled scene holds at most " << kMaxLabelledParts << " parts; this assembly has "
                                               << assembly.parts.size());
  scene.origin = voxel_origin(assembly, scene.resolution);
  const std::size_t budget = options.memory_budget ? options.memory_budget : default_memory_budget();
  const bool keys_or_trees = options.keep_keys || options.octrees;
  check_key_range(assembly, scene.resolution, scene.origin, budget, keys_or_trees);
  check_memory(assembly, scene.resolution, budget, keys_or_trees);

  const std::vector<std::vector<ColumnRun>> runs = voxelise_parts(assembly, options, scene);
  check_parts_seen(assembly, options, scene);

  // Of two parts claiming a voxel (a tolerated overlap) the lower-numbered one keeps it, in the grid
  // and in the octree alike, whatever the thread count.
  std::vector<const std::vector<ColumnRun>*> runs_by_part;
  for (const auto& part_runs : runs) runs_by_part.push_back(&part_runs);
  scene.data().grid = LabelGrid(runs_by_part);
  scene.slender = slender_parts(assembly, scene.resolution, options.slender_cells);
  if (options.octrees) scene.data().labels = labelled_tree(scene, runs);
  if (scene.conflicts())
    scene.warnings.push_back({assembly.source.string(),
                              "",
                              "voxel-conflict",
                              std::to_string(scene.conflicts()) +
                                  " voxels lie inside two parts (tolerated overlaps); each stays with "
                                  "the first of them",
                              {{"voxels", double(scene.conflicts())}}});
  return scene;
}

std::array<std::uint8_t, 3> part_colour(std::size_t index) {
  const double hue = std::fmod(index * 137.50776405, 360.0) / 60.0;  // golden angle
  const double s = 0.65, v = 0.92;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(hue, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  auto byte = [&](double u) { return static_cast<std::uint8_t>(std::lround(255 * (u + m))); };
  return {byte(r), byte(g), byte(b)};
}

std::vector<fs::path> write_octrees(const VoxelScene& scene, const Assembly& assembly, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  BP_CHECK(!ec && fs::is_directory(dir), input, "cannot create output directory " << dir.string());
  std::vector<fs::path> written;
  std::set<std::string> used;
  octomap::ColorOcTree coloured(scene.resolution);
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    std::string stem = file_safe(assembly.parts[i].name);
    if (stem == "scene" || !used.insert(stem).second) stem += "_" + std::to_string(i);
    used.insert(stem);
    const fs::path file = dir / (stem + ".bt");
    const PartOccupancy& occupancy = scene.data().parts[i];
    BP_CHECK(occupancy.keys.size() == scene.parts[i].voxel_count, internal,
             "write_octrees needs the parts' keys; this scene was voxelised without VoxelOptions::keep_keys");
    std::unique_ptr<octomap::OcTree> built;
    const octomap::OcTree* tree = occupancy.tree.get();
    if (!tree) {
      std::vector<std::uint64_t> codes;
      codes.reserve(occupancy.keys.size());
      for (const auto& key : occupancy.keys) codes.push_back(detail::morton_code(key));
      built = tree_of(std::move(codes), scene.resolution), tree = built.get();
    }
    bool ok = false;
    {
      QuietStderr quiet;
      ok = tree->writeBinaryConst(file.string());
    }
    BP_CHECK(ok, input, "cannot write " << file.string());
    written.push_back(file);
    const auto colour = part_colour(i);
    for (const auto& key : occupancy.keys) {
      coloured.setNodeValue(key, coloured.getClampingThresMaxLog(), true);
      coloured.setNodeColor(key, colour[0], colour[1], colour[2]);
    }
  }
  coloured.updateInnerOccupancy();
  coloured.prune();
  const fs::path scene_file = dir / "scene.ot";
  bool ok = false;
  {
    QuietStderr quiet;
    ok = coloured.write(scene_file.string());
  }
  BP_CHECK(ok, input, "cannot write " << scene_file.string());
  written.push_back(scene_file);
  return written;
}

}  // namespace blockplan
