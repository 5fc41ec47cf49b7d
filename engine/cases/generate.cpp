#include "blockplan/generate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "blockplan/error.hpp"
#include "blockplan/primitives.hpp"

namespace blockplan {
namespace {

/// std::mt19937_64's sequence is fixed by the standard; the standard distributions are not, so the
/// mapping to numbers is ours: the same seed gives the same assembly with any standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return uniform(0, 1) < p; }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  /// A multiple of `step` in [lo, hi], so generated coordinates stay short decimals.
  double grid(double lo, double hi, double step) { return lo + step * below(static_cast<int>((hi - lo) / step) + 1); }

 private:
  std::mt19937_64 engine_;
};

struct Builder {
  Case c;
  void add(const std::string& name, TriMesh mesh) { c.parts.push_back({name, std::move(mesh)}); }
  void touch(const std::string& a, const std::string& b) { c.liaisons.emplace_back(a, b); }
  int count() const { return static_cast<int>(c.parts.size()); }
};

PrismHole round_hole(double x, double y, double r, double z_from, double z_to, int segments = 16) {
  return {circle_polygon({x, y}, r, segments), z_from, z_to};
}

// ---------------------------------------------------------------------------------------------
// module-grid: modules of 40 × 40 mm on a 50 mm pitch, on a 5 mm base plate.
// Per module: tray (floor 5..8, walls to 25), board 8..10 filling the tray, one or two chips, lid
// 25..28; an antenna mast on some lids; bridges 28..31 from lid to neighbouring lid.

Case module_grid(int wanted, Rng& rng) {
  Builder b;
  const double pitch = 50, size = 40, margin = 10;
  const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(wanted / 5.5))));
  int count = 1;  // the base, added in front once the grid is known
  int m = 0;
  for (;; ++m) {
    if (count >= wanted || (count + 4 > wanted && count >= 0.9 * wanted)) break;
    const int col = m % side, row = m / side;
    const double x0 = margin + col * pitch, y0 = margin + row * pitch;
    const std::string id = std::to_string(m);
    b.add("tray" + id, make_cell_solid({x0, x0 + 3, x0 + size - 3, x0 + size}, {y0, y0 + 3, y0 + size - 3, y0 + size},
                                       {5, 8, 25}, [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 1); }));
    b.add("board" + id, make_box({x0 + 3, y0 + 3, 8}, {x0 + size - 3, y0 + size - 3, 10}));
    b.touch("base", "tray" + id);
    b.touch("tray" + id, "board" + id);
    auto chip = [&](const std::string& name, double x_lo, double x_hi) {
      const double w = rng.grid(6, 12, 1), d = rng.grid(6, 20, 1), h = rng.grid(2, 6, 1);
      const double x = rng.grid(x_lo, x_hi - w, 0.5), y = rng.grid(y0 + 5, y0 + size - 5 - d, 0.5);
      b.add(name, make_box({x, y, 10}, {x + w, y + d, 10 + h}));
      b.touch("board" + id, name);
    };
    chip("chip" + id + "a", x0 + 4, x0 + 19);
    b.add("lid" + id, make_box({x0, y0, 25}, {x0 + size, y0 + size, 28}));
    b.touch("tray" + id, "lid" + id);
    count += 4;
    if (count < wanted && rng.chance(0.5)) {
      chip("chip" + id + "b", x0 + 21, x0 + 36);
      ++count;
    }
    if (count < wanted && rng.chance(0.3)) {
      b.add("antenna" + id, make_cylinder({x0 + 20, y0 + 20, 28}, 2, 20, 16));
      b.touch("lid" + id, "antenna" + id);
      ++count;
    }
    if (count < wanted && col > 0 && rng.chance(0.6)) {  // to the module on the left, clear of its twin
      b.add("bridge" + id + "w", make_box({x0 - pitch + 22, y0 + 30, 28}, {x0 + 18, y0 + 36, 31}));
      b.touch("lid" + std::to_string(m - 1), "bridge" + id + "w");
      b.touch("lid" + id, "bridge" + id + "w");
      ++count;
    }
    if (count < wanted && row > 0 && rng.chance(0.6)) {  // to the module below, clear of its bridges
      b.add("bridge" + id + "s", make_box({x0 + 30, y0 - pitch + 37, 28}, {x0 + 36, y0 + 29, 31}));
      b.touch("lid" + std::to_string(m - side), "bridge" + id + "s");
      b.touch("lid" + id, "bridge" + id + "s");
      ++count;
    }
  }
  const int rows = (m + side - 1) / side, cols = std::min(m, side);
  b.c.parts.insert(b.c.parts.begin(),
                   PartMesh{"base", make_box({0, 0, 0}, {2 * margin + cols * pitch - (pitch - size),
                                                         2 * margin + rows * pitch - (pitch - size), 5})});
  return b.c;
}

// ---------------------------------------------------------------------------------------------
// tower: 30 × 30 × 4 mm plates on four posts (r 2.5, 16 visible), each post end 2 mm deep in a
// blind hole, so a post is locked until the plate above it is gone. Posts of successive levels
// alternate between 5 and 10 mm insets, so holes from above and below never meet.

Case tower(int wanted, Rng& rng) {
  Builder b;
  const double plate = 30, pitch = 40, margin = 10, t = 4, gap = 16, base_t = 6, post_r = 2.5;
  const int rest = wanted - 1;
  const int height = std::clamp(static_cast<int>(std::lround(1.2 * std::sqrt(rest / 5.0))), 1, 24);
  const int towers = std::max(1, rest / (5 * height));
  const int levels_total = rest / 5, pins = rest % 5;
  std::vector<int> levels(static_cast<std::size_t>(towers), levels_total / towers);
  std::vector<int> order(static_cast<std::size_t>(towers));
  for (int k = 0; k < towers; ++k) order[static_cast<std::size_t>(k)] = k;
  for (int k = towers - 1; k > 0; --k)
    std::swap(order[static_cast<std::size_t>(k)], order[static_cast<std::size_t>(rng.below(k + 1))]);
  for (int k = 0; k < levels_total % towers; ++k)
    ++levels[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
  const int side = static_cast<int>(std::ceil(std::sqrt(towers)));

  auto bottom = [&](int level) { return base_t + gap * (level + 1) + t * level; };
  auto corners = [&](double x0, double y0, int level) {
    const double inset = level % 2 ? 10 : 5;
    return std::vector<Eigen::Vector2d>{{x0 + inset, y0 + inset},
                                        {x0 + plate - inset, y0 + inset},
                                        {x0 + plate - inset, y0 + plate - inset},
                                        {x0 + inset, y0 + plate - inset}};
  };
  std::vector<PrismHole> base_holes;
  std::vector<PartMesh> parts;
  for (int k = 0; k < towers; ++k) {
    const double x0 = margin + (k % side) * pitch, y0 = margin + (k / side) * pitch;
    const int n = levels[static_cast<std::size_t>(k)];
    const int tower_pins = k == order[0] ? pins : 0;
    for (const auto& p : corners(x0, y0, 0)) base_holes.push_back(round_hole(p.x(), p.y(), post_r, base_t - 2, base_t));
    for (int level = 0; level < n; ++level) {
      const std::string tag = std::to_string(k) + "_" + std::to_string(level);
      const double z = bottom(level);
      std::vector<PrismHole> holes;
      for (const auto& p : corners(x0, y0, level)) holes.push_back(round_hole(p.x(), p.y(), post_r, z, z + 2));
      if (level + 1 < n)
        for (const auto& p : corners(x0, y0, level + 1))
          holes.push_back(round_hole(p.x(), p.y(), post_r, z + t - 2, z + t));
      else
        for (int q = 0; q < tower_pins; ++q) {
          const auto p = corners(x0, y0, level + 1)[static_cast<std::size_t>(q)];
          holes.push_back(round_hole(p.x(), p.y(), post_r, z + t - 2, z + t));
        }
      parts.push_back({"plate" + tag, make_prism(rectangle({x0, y0}, {x0 + plate, y0 + plate}), holes, z, z + t)});
      const double post_from = level == 0 ? base_t - 2 : bottom(level - 1) + t - 2;
      const auto below =
          level == 0 ? std::string("base") : "plate" + std::to_string(k) + "_" + std::to_string(level - 1);
      int q = 0;
      for (const auto& p : corners(x0, y0, level)) {
        const std::string post = "post" + tag + "_" + std::to_string(q++);
        parts.push_back({post, make_cylinder({p.x(), p.y(), post_from}, post_r, z + 2 - post_from, 16)});
        b.touch(below, post);
        b.touch("plate" + tag, post);
      }
      if (level + 1 == n)
        for (int q2 = 0; q2 < tower_pins; ++q2) {
          const auto p = corners(x0, y0, level + 1)[static_cast<std::size_t>(q2)];
          const std::string pin = "pin" + std::to_string(k) + "_" + std::to_string(q2);
          parts.push_back({pin, make_cylinder({p.x(), p.y(), z + t - 2}, post_r, 8, 16)});
          b.touch("plate" + tag, pin);
        }
    }
  }
  const int rows = (towers + side - 1) / side, cols = std::min(towers, side);
  b.add("base", make_prism(rectangle({0, 0}, {2 * margin + cols * pitch - (pitch - plate),
                                              2 * margin + rows * pitch - (pitch - plate)}),
                           base_holes, 0, base_t));
  for (auto& p : parts) b.c.parts.push_back(std::move(p));
  return b.c;
}

// ---------------------------------------------------------------------------------------------
// bricks: 16 × 8 × 6 mm bricks with two 4 × 4 × 2 mm square studs on top and two matching recesses
// underneath, in running bond (odd rows one stud over, one brick shorter), on a studded base plate.

TriMesh brick(double x, double y, double z) {
  return make_cell_solid({x, x + 2, x + 6, x + 8, x + 10, x + 14, x + 16}, {y, y + 2, y + 6, y + 8},
                         {z, z + 2, z + 6, z + 8}, [](int i, int j, int k) {
                           const bool stud_cell = j == 1 && (i == 1 || i == 4);
                           return k == 1 || (k == 0 && !stud_cell) || (k == 2 && stud_cell);
                         });
}

Case bricks(int wanted, Rng& rng) {
  Builder b;
  const double unit = 8, margin = 8, wall_pitch = 16, base_t = 6, course = 6;
  const int rest = wanted - 1;
  const int rows = std::clamp(static_cast<int>(std::lround(std::cbrt(rest))), 1, 12);
  const int nominal = std::clamp(static_cast<int>(std::lround(std::sqrt(rest / static_cast<double>(rows)))), 2, 64);
  struct Wall {
    int length;
  };
  std::vector<Wall> walls;
  std::vector<PartMesh> parts;
  int placed = 0;
  for (int w = 0; placed < rest; ++w) {
    const int length = std::max(2, nominal + rng.below(3) - 1);  // bricks in an even row
    walls.push_back({length});
    const double y = margin + w * wall_pitch;
    for (int r = 0; r < rows && placed < rest; ++r) {
      const bool odd = r % 2;
      const int in_row = odd ? length - 1 : length;
      for (int k = 0; k < in_row && placed < rest; ++k, ++placed) {
        const double x = margin + (odd ? unit : 0) + 2 * unit * k;
        const std::string name = "brick" + std::to_string(w) + "_" + std::to_string(r) + "_" + std::to_string(k);
        parts.push_back({name, brick(x, y, base_t + course * r)});
        auto id = [&](int row, int kk) {
          return "brick" + std::to_string(w) + "_" + std::to_string(row) + "_" + std::to_string(kk);
        };
        if (k > 0) b.touch(id(r, k - 1), name);
        if (r == 0) b.touch("base", name);
        else if (odd) b.touch(id(r - 1, k), name), b.touch(id(r - 1, k + 1), name);
        else {  // an even row over a shorter odd row: the ends rest on one brick only
          if (k > 0) b.touch(id(r - 1, k - 1), name);
          if (k < length - 1) b.touch(id(r - 1, k), name);
        }
      }
    }
  }
  // base: a plate with a stud under every stud cell of every first-row brick
  int longest = 0;
  for (const Wall& w : walls) longest = std::max(longest, w.length);
  std::vector<double> xs{0}, ys{0};
  for (int u = 0; u < 2 * longest; ++u) xs.insert(xs.end(), {margin + unit * u + 2, margin + unit * u + 6});
  xs.push_back(2 * margin + 2 * unit * longest);
  for (std::size_t w = 0; w < walls.size(); ++w)
    ys.insert(ys.end(), {margin + wall_pitch * w + 2, margin + wall_pitch * w + 6});
  ys.push_back(2 * margin + wall_pitch * walls.size() - (wall_pitch - unit));
  b.add("base", make_cell_solid(xs, ys, {0, base_t, base_t + 2}, [&](int i, int j, int k) {
          if (k == 0) return true;
          if (i % 2 == 0 || j % 2 == 0) return false;  // odd indices are the stud cells
          const int u = i / 2, w = j / 2;
          return u < 2 * walls[static_cast<std::size_t>(w)].length;
        }));
  for (auto& p : parts) b.c.parts.push_back(std::move(p));
  return b.c;
}

// ---------------------------------------------------------------------------------------------
// frame: a lattice of cubic cells on a 100 mm pitch, as the real-CAD cube frame is built. A 24 mm
// corner block sits at every lattice node; a 10 × 10 mm beam runs along every cell edge, its ends
// 4 mm deep in square sockets of the two blocks it joins, so neighbouring cells share their beams.
// Every part is locked alone (a beam by its sockets, a block by the beams in its sockets), and only
// sets lift off: the top layer of blocks with its beams slides up off the posts below it.

/// Part count of a frame of nx × ny × nz cells: its blocks and its beams along x, y and z.
int frame_parts(int nx, int ny, int nz) {
  return (nx + 1) * (ny + 1) * (nz + 1) + nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) +
         (nx + 1) * (ny + 1) * nz;
}

/// The cells nearest `wanted` parts, as cubic as they come (a lattice's counts are far apart at
/// the small end: 20, 32, 44, 51, 56, …).
std::array<int, 3> frame_cells(int wanted) {
  std::array<int, 3> best{1, 1, 1};
  auto worse = [&](const std::array<int, 3>& x, const std::array<int, 3>& y) {
    const int dx = std::abs(frame_parts(x[0], x[1], x[2]) - wanted),
              dy = std::abs(frame_parts(y[0], y[1], y[2]) - wanted);
    return dx != dy ? dx > dy : x[0] - x[2] > y[0] - y[2];
  };
  for (int nz = 1; nz <= 14; ++nz)
    for (int ny = nz; ny <= 14; ++ny)
      for (int nx = ny; nx <= 14; ++nx)
        if (worse(best, {nx, ny, nz})) best = {nx, ny, nz};
  return best;
}

/// A corner block at `node` with a socket on each face that a beam enters (faces by axis and sense).
TriMesh corner_block(const Eigen::Vector3d& node, const std::array<std::array<bool, 2>, 3>& socket) {
  std::array<std::vector<double>, 3> splits;
  for (int k = 0; k < 3; ++k)
    for (double at : {-12.0, -8.0, -5.0, 5.0, 8.0, 12.0}) splits[static_cast<std::size_t>(k)].push_back(node[k] + at);
  return make_cell_solid(splits[0], splits[1], splits[2], [&](int i, int j, int k) {
    const std::array<int, 3> cell{i, j, k};
    for (int axis = 0; axis < 3; ++axis) {
      const int a = cell[static_cast<std::size_t>(axis)];
      const bool end = a == 0 || a == 4;
      const bool centred =
          cell[static_cast<std::size_t>((axis + 1) % 3)] == 2 && cell[static_cast<std::size_t>((axis + 2) % 3)] == 2;
      if (end && centred && socket[static_cast<std::size_t>(axis)][a == 4]) return false;
    }
    return true;
  });
}

Case frame(int wanted) {
  Builder b;
  const double pitch = 100, depth = 4;
  const std::array<int, 3> cells = frame_cells(wanted);
  auto node_name = [](int i, int j, int k) {
    return "block" + std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(k);
  };
  auto centre = [&](int i, int j, int k) { return Eigen::Vector3d(12 + pitch * i, 12 + pitch * j, 12 + pitch * k); };
  // blocks first, the bottom corner at the origin first: the frame's corners have the fewest sockets,
  // so it is the largest part and the base
  for (int k = 0; k <= cells[2]; ++k)
    for (int j = 0; j <= cells[1]; ++j)
      for (int i = 0; i <= cells[0]; ++i) {
        const std::array<int, 3> at{i, j, k};
        std::array<std::array<bool, 2>, 3> socket{};
        for (int axis = 0; axis < 3; ++axis)
          socket[static_cast<std::size_t>(axis)] = {
              at[static_cast<std::size_t>(axis)] > 0,
              at[static_cast<std::size_t>(axis)] < cells[static_cast<std::size_t>(axis)]};
        b.add(node_name(i, j, k), corner_block(centre(i, j, k), socket));
      }
  const char* axes = "xyz";
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k <= cells[2] - (axis == 2); ++k)
      for (int j = 0; j <= cells[1] - (axis == 1); ++j)
        for (int i = 0; i <= cells[0] - (axis == 0); ++i) {
          const Eigen::Vector3d from = centre(i, j, k);
          Eigen::Vector3d lo = from - Eigen::Vector3d::Constant(5), hi = from + Eigen::Vector3d::Constant(5);
          lo[axis] = from[axis] + 12 - depth;
          hi[axis] = from[axis] + pitch - 12 + depth;
          const std::string name =
              std::string("beam_") + axes[axis] + std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(k);
          b.add(name, make_box(lo, hi));
          std::array<int, 3> to{i, j, k};
          ++to[static_cast<std::size_t>(axis)];
          b.touch(node_name(i, j, k), name);
          b.touch(node_name(to[0], to[1], to[2]), name);
        }
  return b.c;
}

}  // namespace

Case generate(const GenerateRequest& request) {
  BP_CHECK(request.parts >= 10 && request.parts <= 10000, usage,
           "--parts must be between 10 and 10000, got " << request.parts);
  Rng rng(request.seed);
  Case c;
  switch (request.kind) {
    case GeneratedKind::module_grid:
      c = module_grid(request.parts, rng);
      break;
    case GeneratedKind::tower:
      c = tower(request.parts, rng);
      break;
    case GeneratedKind::bricks:
      c = bricks(request.parts, rng);
      break;
    case GeneratedKind::frame:
      c = frame(request.parts);  // a lattice: the seed has nothing to choose
      break;
  }
  c.name =
      std::string(enum_name(request.kind)) + "-" + std::to_string(request.parts) + "-s" + std::to_string(request.seed);
  c.description = std::string("generated ") + enum_name(request.kind) + ", " + std::to_string(c.parts.size()) +
                  " parts, seed " + std::to_string(request.seed);
  return c;
}

}  // namespace blockplan
