// The voxel engine: rays and sweeps traversed by 3D DDA (Amanatides & Woo) through the scene's label
// grid (label_grid.hpp), which holds exactly the labelled octree's labels (tested). Empty 8³ bricks,
// and bricks one part fills alone, are crossed in one step; sweeps along an axis step from run to run
// of the grid's columns (axis_runs.hpp) instead of from voxel to voxel. Rays cross the parts too
// slender for the grid (VoxelScene::slender) on their meshes instead, and a ray from a slender part
// every part (mesh_rays.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "axis_runs.hpp"
#include "blockplan/error.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/voxel.hpp"
#include "mesh_rays.hpp"
#include "octomap_keys.hpp"
#include "voxel_scene_data.hpp"

namespace blockplan {
namespace {

using detail::kKeyOffset;

/// One ray's walk through the grid, voxel by voxel (Amanatides & Woo): from grid point g along d =
/// direction / resolution, so that t is the distance travelled in model units.
struct Walk {
  int v[3], step[3];
  double t_next[3], t_delta[3];
  double t = 0;  ///< where the current voxel was entered

  Walk(const Eigen::Vector3d& g, const Eigen::Vector3d& d) {
    for (int a = 0; a < 3; ++a) {
      v[a] = static_cast<int>(std::floor(g[a]));
      step[a] = d[a] > 0 ? 1 : -1;
      t_delta[a] = d[a] != 0 ? std::abs(1.0 / d[a]) : std::numeric_limits<double>::infinity();
      t_next[a] = d[a] > 0   ? (v[a] + 1 - g[a]) / d[a]
                  : d[a] < 0 ? (g[a] - v[a]) / -d[a]
                             : std::numeric_limits<double>::infinity();
    }
  }
  /// Into the next voxel (t stops at t_max).
  void advance(double t_max) {
    const int axis = t_next[0] < t_next[1] ? (t_next[0] < t_next[2] ? 0 : 2) : (t_next[1] < t_next[2] ? 1 : 2);
    t = std::min(t_next[axis], t_max);
    v[axis] += step[axis];
    t_next[axis] += t_delta[axis];
  }

  /// Into the first voxel past the current one's brick (an aligned block of `brick` voxels a side),
  /// in one step instead of one per voxel: the voxels skipped are the ones advance() would visit.
  /// Each axis takes the crossings that come before the brick is left; the leaving axis crosses on
  /// into the next brick (t stops at t_max).
  void skip_brick(int brick, double t_max) {
    double leave[3];  // when the ray crosses the brick's far face along each axis
    int inside[3];    // crossings of each axis left within the brick
    for (int a = 0; a < 3; ++a) {
      if (t_delta[a] == std::numeric_limits<double>::infinity()) {
        leave[a] = t_delta[a];
        continue;
      }
      const int first = floor_div(v[a], brick) * brick;  // the brick's first voxel on this axis
      inside[a] = step[a] > 0 ? first + brick - 1 - v[a] : v[a] - first;
      leave[a] = t_next[a] + inside[a] * t_delta[a];
    }
    const int out = leave[0] < leave[1] ? (leave[0] < leave[2] ? 0 : 2) : (leave[1] < leave[2] ? 1 : 2);
    const double t_out = leave[out];
    for (int a = 0; a < 3; ++a) {
      if (t_delta[a] == std::numeric_limits<double>::infinity()) continue;
      // crossings of this axis before t_out (the leaving axis: up to and including it)
      int k = 0;
      if (a == out) {
        k = inside[a] + 1;
      } else if (t_next[a] < t_out) {
        k = static_cast<int>(std::ceil((t_out - t_next[a]) / t_delta[a]));
        while (k > 0 && t_next[a] + (k - 1) * t_delta[a] >= t_out) --k;
        while (t_next[a] + k * t_delta[a] < t_out) ++k;
      }
      v[a] += k * step[a];
      t_next[a] += k * t_delta[a];
    }
    t = std::min(t_out, t_max);
  }

 private:
  static int floor_div(int x, int d) { return x >= 0 ? x / d : -((-x + d - 1) / d); }
};

class VoxelEngine final : public GeometryEngine {
 public:
  VoxelEngine(const VoxelScene& scene, const Assembly& assembly, const GeometryEngine* exact)
      : assembly_(assembly), grid_(scene.data().grid), resolution_(scene.resolution), origin_(scene.origin) {
    for (int a = 0; a < 3; ++a) origin_key_[a] = grid_.origin_key(a), extent_[a] = grid_.bricks(a) * LabelGrid::kBrick;
    mesh_rays_ = detail::MeshRays::make(assembly, scene.slender, resolution_, exact);
    // Each part's surface: its voxels with a face neighbour of another label. A sweep's front voxels
    // (a neighbour along the motion outside the moving set) are all among them, so the sweep tests
    // those only, not the interior (which was 90% of a sweep's time on parts of a million voxels).
    // Read off the grid, so that the scene need not keep the parts' keys (VoxelOptions::keep_keys).
    surface_.resize(scene.parts.size());
    surface_voxels_.assign(scene.parts.size(), 0);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t p = 0; p < static_cast<std::ptrdiff_t>(scene.parts.size()); ++p) {
      const auto part = static_cast<std::size_t>(p);
      surface_[part] = surface_of(assembly.parts[part].mass.bounds, static_cast<PartLabel>(p + 1));
      for (const SurfaceRow& row : surface_[part]) surface_voxels_[part] += row.x_end - row.x_begin;
    }
    // Runs along each axis, for sweeps along it. Built here, not on the first sweep along each
    // axis: planning sweeps along all three.
    for (int a = 0; a < 3; ++a) runs_[a] = detail::AxisRuns(grid_, a, scene.parts.size());
  }

  EngineKind kind() const override { return EngineKind::voxel; }
  double resolution() const override { return resolution_; }

  PartLabel label(int x, int y, int z) const { return grid_.label(x, y, z); }

  void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
             std::vector<RaySegment>& out) const override {
    if (mesh_rays_ && mesh_rays_->starts_at_slender(origin))
      return mesh_rays_->trace_all(origin, direction, t_max, out);
    out.clear();
    if (grid_.empty()) return;
    const std::vector<char>* on_meshes = mesh_rays_ ? &mesh_rays_->slender() : nullptr;
    Walk w(grid_point(origin), direction / resolution_);
    // Rays start inside or near the grid; march until t_max or until the ray has left the grid
    int current = -1;
    double enter = 0;
    while (w.t < t_max) {
      const int probed = grid_.walk_probe(w.v[0], w.v[1], w.v[2]);
      const bool whole_brick = probed == LabelGrid::kEmptyBrick || (probed & LabelGrid::kWholeBrick);
      const int l = probed == LabelGrid::kEmptyBrick ? kNoPart : probed & ~LabelGrid::kWholeBrick;
      const int part = l == kNoPart || (on_meshes && (*on_meshes)[l - 1]) ? -1 : l - 1;
      if (part != current) {
        if (current >= 0) out.push_back({current, enter, w.t});
        current = part;
        enter = w.t;
      }
      if (whole_brick) w.skip_brick(LabelGrid::kBrick, t_max);
      else w.advance(t_max);
      if (outside_for_good(w.v, w.step)) break;
    }
    if (current >= 0) out.push_back({current, enter, std::min(w.t, t_max)});
    if (mesh_rays_) mesh_rays_->add_slender(origin, direction, t_max, out);
  }

  /// A ray from the centre of every front voxel of the moving parts, marched through the grid; the
  /// nearest obstacle voxel met wins. A front voxel has a face the motion advances (a neighbour one
  /// step along some axis the direction has a component on) outside the moving parts: the voxel
  /// form of a front-facing triangle, which the leading axis alone would miss on tilted motions. Rays stop at the
  /// obstacles' bounds and at the best hit so far. Along an axis, the same rays run on the axis's runs
  /// (axis_sweep).
  SweepHit sweep(const SweepRequest& request) const override { return march(request, nullptr); }

  /// Along an axis with runs, a step per surface row (a run each, about); else a probe per surface
  /// voxel and voxel of the path, the path no longer than the grid is across.
  double sweep_work(const SweepRequest& request) const override {
    double work = 0;
    if (on_runs(request.direction) >= 0) {
      for (std::size_t s : request.moving) work += static_cast<double>(surface_[s].size());
      return work;
    }
    const double across = static_cast<double>(std::max({extent_[0], extent_[1], extent_[2]}));
    const double path = std::min(across, request.distance / resolution_ + 1);
    for (std::size_t s : request.moving) work += surface_voxels_[s] * path;
    return work;
  }

  /// The same rays, each marched on past every obstacle it meets to the sweep's reach.
  std::vector<std::size_t> obstacles_met(const SweepRequest& request) const override {
    thread_local std::vector<char> met;
    met.assign(assembly_.parts.size(), 0);
    march(request, &met);
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < met.size(); ++j)
      if (met[j]) out.push_back(j);
    return out;
  }

 private:
  /// sweep(), or with `met` (a flag per part) every obstacle met.
  SweepHit march(const SweepRequest& request, std::vector<char>* met) const {
    const Eigen::Vector3d& u = request.direction;
    if (request.distance <= 0 || grid_.empty()) return {};
    thread_local std::vector<char> moving;
    moving.assign(assembly_.parts.size() + 1, 0);
    for (std::size_t s : request.moving) moving[s + 1] = 1;  // by label

    // the axes the motion advances along, with their step
    int axes[3], steps[3], moving_axes = 0;
    for (int a = 0; a < 3; ++a)
      if (std::abs(u[a]) > 1e-12) axes[moving_axes] = a, steps[moving_axes++] = u[a] > 0 ? 1 : -1;
    const double reach = request.distance + resolution_;  // Walk's t is a distance, model units
    if (const int a = on_runs(u); a >= 0) return axis_sweep(request, moving, a, steps[0], reach, met);
    thread_local std::vector<Box3> boxes;
    boxes_in_reach(request, reach, boxes);
    if (boxes.empty()) return {};
    return tilted_sweep(request, moving, axes, steps, moving_axes, boxes, reach, met);
  }

  /// The axis a sweep along `u` steps along on that axis's runs (u lies along it, and it has runs),
  /// else −1: the sweep probes voxel by voxel.
  int on_runs(const Eigen::Vector3d& u) const {
    int along = -1;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(u[a]) <= 1e-12) continue;
      if (along >= 0) return -1;
      along = a;
    }
    return along >= 0 && !runs_[along].empty() ? along : -1;
  }

  /// Boxes past which a ray of the sweep meets no obstacle voxel: the obstacles' boxes (grown by a
  /// voxel, as their voxels may reach) that the moving parts' box, grown by two (every ray starts
  /// at a voxel centre in it) and swept along the direction as far as `reach`, meets. Beyond
  /// kMostBoxes of them, their union instead: each ray clips itself to every box.
  void boxes_in_reach(const SweepRequest& request, double reach, std::vector<Box3>& out) const {
    constexpr std::size_t kMostBoxes = 48;
    out.clear();
    const Box3 moving = bounds_of_parts(assembly_, request.moving);
    const Eigen::Vector3d half = 0.5 * moving.sizes() + Eigen::Vector3d::Constant(2 * resolution_);
    const Eigen::Vector3d from = moving.center(), along = reach * request.direction;
    Box3 all;
    for (std::size_t j = 0; j < assembly_.parts.size(); ++j) {
      if (!request.obstacle[j]) continue;
      const Box3& b = assembly_.parts[j].mass.bounds;
      const Box3 grown(b.min().array() - resolution_, b.max().array() + resolution_);
      double s0 = 0, s1 = 1;  // the moving box's centre from `from` to `from + along`
      if (!clip_to_box(from, along, Box3(grown.min() - half, grown.max() + half), s0, s1)) continue;
      all.extend(grown);
      if (out.size() <= kMostBoxes) out.push_back(grown);
    }
    if (out.size() > kMostBoxes) out.assign(1, all);
  }

  /// [t0, t1] narrowed to where from + t·along lies in `box` (closed, slab by slab); false when
  /// nothing is left.
  static bool clip_to_box(const Eigen::Vector3d& from, const Eigen::Vector3d& along, const Box3& box, double& t0,
                          double& t1) {
    for (int a = 0; a < 3; ++a) {
      if (along[a] == 0) {
        if (from[a] < box.min()[a] || from[a] > box.max()[a]) return false;
        continue;
      }
      double lo = (box.min()[a] - from[a]) / along[a], hi = (box.max()[a] - from[a]) / along[a];
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo), t1 = std::min(t1, hi);
      if (t0 > t1) return false;
    }
    return true;
  }

  /// The stretches of the ray start + t·u, t in [0, t_max], inside any of `boxes`, merged, in order.
  static void ray_stretches(const Eigen::Vector3d& start, const Eigen::Vector3d& u, double t_max,
                            const std::vector<Box3>& boxes, std::vector<std::pair<double, double>>& out) {
    out.clear();
    for (const Box3& box : boxes) {
      double t0 = 0, t1 = t_max;
      if (clip_to_box(start, u, box, t0, t1)) out.push_back({t0, t1});
    }
    std::sort(out.begin(), out.end());
    std::size_t kept = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (kept > 0 && out[k].first <= out[kept - 1].second)
        out[kept - 1].second = std::max(out[kept - 1].second, out[k].second);
      else out[kept++] = out[k];
    }
    out.resize(kept);
  }

  /// Past the grid and moving away from it on some axis: nothing more to meet.
  bool outside_for_good(const int v[3], const int step[3]) const {
    for (int a = 0; a < 3; ++a) {
      if ((v[a] < 0 && step[a] < 0) || (v[a] >= extent_[a] && step[a] > 0)) return true;
    }
    return false;
  }

  /// grid coordinates: voxel (x, y, z) spans [x, x + 1) in g = (p − scene origin) / resolution + 32768 − origin_key
  Eigen::Vector3d grid_point(const Eigen::Vector3d& p) const {
    Eigen::Vector3d g;
    for (int a = 0; a < 3; ++a) g[a] = (p[a] - origin_[a]) / resolution_ + kKeyOffset - origin_key_[a];
    return g;
  }
  Eigen::Vector3d world_point(const Eigen::Vector3d& g) const {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = (g[a] - kKeyOffset + origin_key_[a]) * resolution_ + origin_[a];
    return p;
  }

  /// Surface voxels [x_begin, x_end) of the row (y, z), grid coordinates (key − origin_key, 16 bits
  /// as keys are): 8 bytes a row, where a voxel each took 6. At 10,000 parts the module grid's
  /// thin parts are nearly all surface, and their 33 million surface voxels took 200 MB.
  struct SurfaceRow {
    std::uint16_t x_begin, x_end, y, z;
  };

  /// sweep() along a direction off the axes: a ray from the centre of each front voxel. Every ray
  /// starts at a voxel centre, so every ray crosses the same voxels relative to its start at the
  /// same distances: the walk (Amanatides & Woo) is made once per sweep, and each ray looks up the
  /// grid at its start plus each step. On the 1,000-part module grid a ray went 14 voxels on
  /// average, most of them through air inside occupied bricks, where the walk's own arithmetic
  /// was a third of the time.
  SweepHit tilted_sweep(const SweepRequest& request, const std::vector<char>& moving, const int axes[3],
                        const int steps[3], int moving_axes, const std::vector<Box3>& boxes, double reach,
                        std::vector<char>* met) const {
    const Eigen::Vector3d& u = request.direction;
    struct Step {
      int offset[3];  ///< the voxel entered, from the ray's first
      double t;       ///< where it is entered, model units
    };
    thread_local std::vector<Step> path;
    path.clear();
    Walk walk(Eigen::Vector3d(0.5, 0.5, 0.5), u / resolution_);
    path.push_back({{0, 0, 0}, 0.0});
    auto step_of = [&](std::size_t k) -> const Step& {
      while (path.size() <= k) {
        walk.advance(std::numeric_limits<double>::infinity());
        path.push_back({{walk.v[0], walk.v[1], walk.v[2]}, walk.t});
      }
      return path[k];
    };
    double best = std::numeric_limits<double>::infinity();
    int best_part = -1;
    Eigen::Vector3d best_start;  // the winning ray's
    thread_local std::vector<std::pair<double, double>> stretches;
    // the ray from voxel v through its stretches, each from the voxel that holds its start on to its
    // end or the best hit so far, inclusive: of obstacles met at the same distance the lowest index
    // wins, whichever ray meets it (with `met`, on past every obstacle)
    auto walk_ray = [&](const int v[3], const Eigen::Vector3d& start) {
      std::size_t k = 0;
      for (const auto& [t0, t1] : stretches) {
        while (step_of(k + 1).t <= t0) ++k;
        for (;; ++k) {
          const Step& at = step_of(k);
          if (at.t >= t1 && at.t != best) break;
          const int l = grid_.probe(v[0] + at.offset[0], v[1] + at.offset[1], v[2] + at.offset[2]);
          if (l <= 0 || !request.obstacle[static_cast<std::size_t>(l - 1)]) continue;
          if (met) {
            (*met)[static_cast<std::size_t>(l - 1)] = 1;
            continue;
          }
          if (at.t < best || (at.t == best && l - 1 < best_part)) best = at.t, best_part = l - 1, best_start = start;
          return;
        }
      }
    };
    for (std::size_t s : request.moving)
      for (const SurfaceRow& row : surface_[s])
        for (int x = row.x_begin; x < row.x_end; ++x) {
          int v[3] = {x, row.y, row.z};
          bool front = false;
          for (int k = 0; k < moving_axes && !front; ++k) {
            v[axes[k]] += steps[k];
            front = !moving[label(v[0], v[1], v[2])];
            v[axes[k]] -= steps[k];
          }
          if (!front) continue;
          const Eigen::Vector3d from = world_point(Eigen::Vector3d(v[0] + 0.5, v[1] + 0.5, v[2] + 0.5));
          ray_stretches(from, u, std::min(reach, best), boxes, stretches);
          walk_ray(v, from);
        }
    if (best_part < 0) return {};
    // a voxel entered at half an edge is face to face with the front: 0, not the walk's rounding
    // of it (8.7e-14 mm along an axis tilted by 3e-7)
    const double distance = best - 0.5 * resolution_;
    SweepHit hit{best_part, distance > 1e-9 * resolution_ ? distance : 0.0};
    hit.where = best_start.cast<float>();
    return hit;
  }

  /// sweep() along an axis, on its runs: the same rays (one from each front voxel, entering the
  /// voxels ahead of it at (m − ½) voxel edges for m = 1, 2, ...), but each steps from run to run of
  /// its column. `moving` flags labels; `reach` as in sweep().
  SweepHit axis_sweep(const SweepRequest& request, const std::vector<char>& moving, int a, int step, double reach,
                      std::vector<char>* met) const {
    const detail::AxisRuns& axis = runs_[a];
    const auto& runs = axis.runs();
    // nearest hit in voxels ahead (ties to the lower part), only those entered before `reach`
    // (an unbounded reach, or one beyond the key range, bounds nothing)
    const double voxels_ahead = std::ceil(reach / resolution_ + 0.5);
    const std::int64_t most =
        voxels_ahead < 1e9 ? static_cast<std::int64_t>(voxels_ahead) : std::numeric_limits<std::int64_t>::max();
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    int best_part = -1;
    std::size_t best_moving = 0;  // the moving part whose front met it, and that front's place along the axis
    int best_front = 0;
    using Run = detail::AxisRuns::Run;
    // the end of its column along the motion: nothing lies beyond run k
    auto column_end = [&](std::size_t k) { return step > 0 ? axis.column_last(k) : axis.column_first(k); };
    auto next = [step](std::size_t k) { return step > 0 ? k + 1 : k - 1; };  // k is not its column's end
    for (std::size_t s : request.moving)
      axis.for_each_run_of(s, [&](std::uint32_t own) {
        if (column_end(own)) return;
        const Run& run = runs[own];
        const int front = step > 0 ? run.last : run.begin;  // its last voxel along the motion
        std::size_t k = next(own);
        if (moving[runs[k].label] && (step > 0 ? runs[k].begin == run.last + 1 : runs[k].last + 1 == run.begin))
          return;  // the voxel ahead moves too: not a front voxel
        for (;; k = next(k)) {
          const Run& ahead = runs[k];
          if (request.obstacle[ahead.label - 1]) {
            const std::int64_t m = step > 0 ? ahead.begin - front : front - ahead.last;
            const int part = ahead.label - 1;
            if (met) {
              if (m >= most) break;
              (*met)[static_cast<std::size_t>(part)] = 1;
              if (column_end(k)) break;
              continue;
            }
            if (m < most && (m < best || (m == best && part < best_part)))
              best = m, best_part = part, best_moving = s, best_front = front;
            break;
          }
          if (column_end(k)) break;
        }
      });
    if (best_part < 0) return {};
    SweepHit hit{best_part, std::max(0.0, static_cast<double>(best - 1) * resolution_)};
    // where the confirmed engine will ask for a proof (at a contact, or near the start)
    const bool at_contact = !request.touching.empty() && request.touching[static_cast<std::size_t>(best_part)];
    if (at_contact || hit.distance <= 2 * resolution_)
      hit.where = axis_witness(best_moving, a, step, best_front, best, best_part).cast<float>();
    return hit;
  }

  /// A front voxel of `moving` at `front` along axis `a` whose column meets `part` `ahead` voxels
  /// on (axis_sweep's hit), as a point: its centre, the first such in the part's surface rows. NaN
  /// if none (the hit's front voxel is then inside, not on the surface: never, a front voxel has a
  /// neighbour of another label).
  Eigen::Vector3d axis_witness(std::size_t moving, int a, int step, int front, std::int64_t ahead, int part) const {
    for (const SurfaceRow& row : surface_[moving]) {
      int v[3] = {row.x_begin, row.y, row.z};
      int x0 = row.x_begin, x1 = row.x_end;
      if (a == 0) {
        if (front < x0 || front >= x1) continue;
        x0 = front, x1 = front + 1;
      } else if (v[a] != front) {
        continue;
      }
      for (int x = x0; x < x1; ++x) {
        v[0] = x;
        int w[3] = {v[0], v[1], v[2]};
        w[a] += static_cast<int>(step * ahead);
        if (label(w[0], w[1], w[2]) == part + 1) return world_point(Eigen::Vector3d(x + 0.5, v[1] + 0.5, v[2] + 0.5));
      }
    }
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  }

  /// The voxels labelled `own` with a face neighbour of another label, row by row within `bounds`
  /// (the part's, model units; its voxel centres lie inside it, a voxel of margin kept), each row of
  /// bricks decoded once.
  std::vector<SurfaceRow> surface_of(const Box3& bounds, PartLabel own) const {
    constexpr int B = LabelGrid::kBrick;
    int lo[3], hi[3];
    const Eigen::Vector3d g0 = grid_point(bounds.min()), g1 = grid_point(bounds.max());
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<int>(std::max(0.0, std::floor(g0[a]) - 1));
      hi[a] = static_cast<int>(std::min(extent_[a] - 1.0, std::floor(g1[a]) + 1));
      if (lo[a] > hi[a]) return {};
    }
    const int bx0 = lo[0] / B, bx1 = hi[0] / B;
    thread_local std::vector<PartLabel> scratch;  // the decoded packed bricks of one row of bricks
    thread_local std::vector<const PartLabel*> row_bricks;
    scratch.resize(static_cast<std::size_t>(bx1 - bx0 + 1) * LabelGrid::kBrickCells);
    row_bricks.resize(static_cast<std::size_t>(bx1 - bx0 + 1));
    std::vector<SurfaceRow> surface;
    for (int bz = lo[2] / B; bz <= hi[2] / B; ++bz)
      for (int by = lo[1] / B; by <= hi[1] / B; ++by) {
        bool any = false;
        for (int bx = bx0; bx <= bx1; ++bx) {
          const auto k = static_cast<std::size_t>(bx - bx0);
          row_bricks[k] = grid_.brick_may_hold(bx, by, bz, own)
                              ? grid_.brick_labels(bx, by, bz, scratch.data() + k * LabelGrid::kBrickCells)
                              : nullptr;
          any = any || row_bricks[k];
        }
        if (!any) continue;
        // a neighbour inside the voxel's brick is read from the decoded brick, one outside it from
        // the grid (a lookup five times dearer); grid coordinates are not negative, so a voxel's
        // place in its brick is x − bx·B, and bricks without the part are stepped over whole
        auto on_surface = [&](const PartLabel* cells, int x, int y, int z, int ix, int iy, int iz) {
          const int c = (iz * B + iy) * B + ix;
          if (cells[c] != own) return false;
          auto other = [&](bool inside, int step, int nx, int ny, int nz) {
            return inside ? cells[c + step] != own : label(nx, ny, nz) != own;
          };
          return other(ix > 0, -1, x - 1, y, z) || other(ix < B - 1, 1, x + 1, y, z) ||
                 other(iy > 0, -B, x, y - 1, z) || other(iy < B - 1, B, x, y + 1, z) ||
                 other(iz > 0, -B * B, x, y, z - 1) || other(iz < B - 1, B * B, x, y, z + 1);
        };
        for (int z = std::max(lo[2], bz * B); z <= std::min(hi[2], bz * B + B - 1); ++z)
          for (int y = std::max(lo[1], by * B); y <= std::min(hi[1], by * B + B - 1); ++y) {
            int run_end = -1;  // one past the row's latest surface run, which the next voxel may extend
            for (int bx = bx0; bx <= bx1; ++bx) {
              const PartLabel* cells = row_bricks[static_cast<std::size_t>(bx - bx0)];
              if (!cells) continue;
              for (int x = std::max(lo[0], bx * B); x <= std::min(hi[0], bx * B + B - 1); ++x) {
                if (!on_surface(cells, x, y, z, x - bx * B, y - by * B, z - bz * B)) continue;
                if (x == run_end) {
                  surface.back().x_end = static_cast<std::uint16_t>(++run_end);
                  continue;
                }
                surface.push_back({static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(x + 1),
                                   static_cast<std::uint16_t>(y), static_cast<std::uint16_t>(z)});
                run_end = x + 1;
              }
            }
          }
      }
    surface.shrink_to_fit();  // held through planning
    return surface;
  }

  const Assembly& assembly_;
  const LabelGrid& grid_;
  double resolution_;
  Eigen::Vector3d origin_;  ///< VoxelScene::origin
  int origin_key_[3] = {0, 0, 0};
  int extent_[3] = {0, 0, 0};  ///< the grid's size in voxels
  std::vector<std::vector<SurfaceRow>> surface_;
  std::vector<double> surface_voxels_;           ///< by part: its surface voxels, sweep_work's count
  detail::AxisRuns runs_[3];                     ///< per axis
  std::unique_ptr<detail::MeshRays> mesh_rays_;  ///< null when no part is slender
};

}  // namespace

std::unique_ptr<GeometryEngine> make_voxel_engine(const VoxelScene& scene, const Assembly& assembly,
                                                  const GeometryEngine* exact) {
  return std::make_unique<VoxelEngine>(scene, assembly, exact);
}

}  // namespace blockplan
