// The voxel engine: the labelled scene flattened into a blocked label grid (8³ bricks, allocated
// only where some part is), traversed by 3D DDA (Amanatides & Woo). A lookup is an index
// computation instead of a 16-level tree descent; the grid holds exactly the scene's labels (tested).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "blockplan/error.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/voxel.hpp"

namespace blockplan {
namespace {

constexpr int kBrick = 8;  // voxels per brick edge
constexpr int kKeyOffset = 32768;

class VoxelEngine final : public GeometryEngine {
 public:
  VoxelEngine(const VoxelScene& scene, const Assembly&) : resolution_(scene.resolution) {
    int lo[3] = {kKeyOffset * 2, kKeyOffset * 2, kKeyOffset * 2}, hi[3] = {-1, -1, -1};
    for (const auto& part : scene.parts)
      for (const auto& key : part.keys)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], int(key[a])), hi[a] = std::max(hi[a], int(key[a]));
    for (int a = 0; a < 3; ++a) {
      origin_key_[a] = lo[a];
      bricks_[a] = hi[a] >= lo[a] ? (hi[a] - lo[a]) / kBrick + 1 : 0;
    }
    index_.assign(static_cast<std::size_t>(bricks_[0]) * bricks_[1] * bricks_[2], -1);
    // fill in part order: a voxel claimed twice keeps the first part, as the labelled scene does
    for (std::size_t p = scene.parts.size(); p-- > 0;)
      for (const auto& key : scene.parts[p].keys) writable_cell(key[0] - lo[0], key[1] - lo[1], key[2] - lo[2]) =
                                                     static_cast<PartLabel>(p + 1);
  }

  EngineKind kind() const override { return EngineKind::voxel; }
  double resolution() const override { return resolution_; }

  PartLabel label(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0) return kNoPart;
    const int bx = x / kBrick, by = y / kBrick, bz = z / kBrick;
    if (bx >= bricks_[0] || by >= bricks_[1] || bz >= bricks_[2]) return kNoPart;
    const std::int32_t b = index_[(static_cast<std::size_t>(bz) * bricks_[1] + by) * bricks_[0] + bx];
    if (b < 0) return kNoPart;
    return cells_[static_cast<std::size_t>(b) * kBrick * kBrick * kBrick +
                  ((z % kBrick) * kBrick + (y % kBrick)) * kBrick + (x % kBrick)];
  }

  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    out.clear();
    if (index_.empty()) return;
    // grid coordinates: voxel (x, y, z) spans [x, x + 1) in g = p / resolution + 32768 − origin_key
    Eigen::Vector3d g, d = direction / resolution_;
    int v[3], step[3];
    double t_next[3], t_delta[3];
    for (int a = 0; a < 3; ++a) {
      g[a] = origin[a] / resolution_ + kKeyOffset - origin_key_[a];
      v[a] = static_cast<int>(std::floor(g[a]));
      step[a] = d[a] > 0 ? 1 : -1;
      t_delta[a] = d[a] != 0 ? std::abs(1.0 / d[a]) : std::numeric_limits<double>::infinity();
      t_next[a] = d[a] > 0 ? (v[a] + 1 - g[a]) / d[a] : d[a] < 0 ? (g[a] - v[a]) / -d[a]
                                                              : std::numeric_limits<double>::infinity();
    }
    // Rays start inside or near the grid; march until t_max or until the ray has left the grid
    double t = 0;
    int current = -1;
    double enter = 0;
    while (t < t_max) {
      const int axis = t_next[0] < t_next[1] ? (t_next[0] < t_next[2] ? 0 : 2) : (t_next[1] < t_next[2] ? 1 : 2);
      const double t_exit = std::min(t_next[axis], t_max);
      const PartLabel l = label(v[0], v[1], v[2]);
      const int part = l == kNoPart ? -1 : static_cast<int>(l) - 1;
      if (part != current) {
        if (current >= 0) out.push_back({current, enter, t});
        current = part;
        enter = t;
      }
      t = t_exit;
      v[axis] += step[axis];
      t_next[axis] += t_delta[axis];
      if (outside_for_good(v, step)) break;
    }
    if (current >= 0) out.push_back({current, enter, std::min(t, t_max)});
  }

 private:
  PartLabel& writable_cell(int x, int y, int z) {
    const int bx = x / kBrick, by = y / kBrick, bz = z / kBrick;
    std::int32_t& b = index_[(static_cast<std::size_t>(bz) * bricks_[1] + by) * bricks_[0] + bx];
    if (b < 0) {
      b = static_cast<std::int32_t>(cells_.size() / (kBrick * kBrick * kBrick));
      cells_.resize(cells_.size() + kBrick * kBrick * kBrick, kNoPart);
    }
    return cells_[static_cast<std::size_t>(b) * kBrick * kBrick * kBrick + ((z % kBrick) * kBrick + (y % kBrick)) * kBrick +
                  (x % kBrick)];
  }

  /// Past the grid and moving away from it on some axis: nothing more to meet.
  bool outside_for_good(const int v[3], const int step[3]) const {
    for (int a = 0; a < 3; ++a) {
      const int n = bricks_[a] * kBrick;
      if ((v[a] < 0 && step[a] < 0) || (v[a] >= n && step[a] > 0)) return true;
    }
    return false;
  }

  double resolution_;
  int origin_key_[3] = {0, 0, 0};
  int bricks_[3] = {0, 0, 0};
  std::vector<std::int32_t> index_;
  std::vector<PartLabel> cells_;
};

}  // namespace

EngineKind parse_engine(const std::string& name) {
  if (name == "voxel") return EngineKind::voxel;
  if (name == "exact") return EngineKind::exact;
  BP_FAIL(usage, "unknown engine '" << name << "' (use voxel or exact)");
}

const char* engine_name(EngineKind kind) { return kind == EngineKind::voxel ? "voxel" : "exact"; }

std::unique_ptr<GeometryEngine> make_voxel_engine(const VoxelScene& scene, const Assembly& assembly) {
  return std::make_unique<VoxelEngine>(scene, assembly);
}

}  // namespace blockplan
