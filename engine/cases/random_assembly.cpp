#include "blockplan/random_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "blockplan/primitives.hpp"

namespace blockplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The choices the builder makes, read from a seeded generator or from the bytes of an input. Each
/// choice takes one byte (two for a number), so a fuzzer's mutation of one byte changes one choice.
class Choices {
 public:
  explicit Choices(std::uint64_t seed) : seeded_(true), state_(seed) {}
  Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() {
    if (!seeded_) return position_ < size_ ? data_[position_++] : 0;
    if (buffered_ == 0) word_ = splitmix64(), buffered_ = 8;
    const auto b = static_cast<std::uint8_t>(word_ & 0xff);
    word_ >>= 8, --buffered_;
    return b;
  }
  int below(int n) { return byte() % n; }                                              ///< n ≤ 256
  double unit() { return ((static_cast<unsigned>(byte()) << 8) | byte()) / 65536.0; }  ///< [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, unit()); }
  bool chance(int in_256) { return byte() < in_256; }

 private:
  std::uint64_t splitmix64() {  // Steele, Lea & Flood 2014: fixed, portable, good enough to pick shapes
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  bool seeded_ = false;
  std::uint64_t state_ = 0, word_ = 0;
  int buffered_ = 0;
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0, position_ = 0;
};

/// A part as built, in the frame before the assembly's random pose, with the hole it offers.
struct Solid {
  std::string shape;
  TriMesh mesh;
  Box3 box;
  bool has_hole = false;  ///< a round hole open at the top
  Eigen::Vector2d hole_centre = Eigen::Vector2d::Zero();
  double hole_radius = 0, hole_floor = 0;
  int hole_segments = 0;
};

Solid finish(std::string shape, TriMesh mesh) {
  Solid s;
  s.shape = std::move(shape);
  s.box = bounds_of(mesh);
  s.mesh = std::move(mesh);
  return s;
}

/// A box, cylinder or prism with a round hole whose bounds start at (lo.x, lo.y, z0), about `size`
/// across.
Solid random_solid(Choices& c, Eigen::Vector2d lo, double z0, const Eigen::Vector3d& d) {
  switch (c.below(3)) {
    case 0:
      return finish("box", make_box({lo.x(), lo.y(), z0}, {lo.x() + d.x(), lo.y() + d.y(), z0 + d.z()}));
    case 1: {
      const double r = std::min(d.x(), d.y()) / 2;
      return finish("cylinder", make_cylinder({lo.x() + r, lo.y() + r, z0}, r, d.z(), 6 + c.below(27)));
    }
    default: {
      const Eigen::Vector2d centre = lo + d.head<2>() / 2;
      const double radius = std::min(d.x(), d.y()) * c.uniform(0.15, 0.4);
      const int segments = 8 + c.below(17);
      const double floor = c.chance(128) ? z0 : z0 + d.z() * c.uniform(0.2, 0.8);  // through or blind
      const PrismHole hole{circle_polygon(centre, radius, segments), floor, z0 + d.z()};
      Solid s = finish("holed", make_prism(rectangle(lo, lo + d.head<2>()), {hole}, z0, z0 + d.z()));
      s.has_hole = true;
      s.hole_centre = centre, s.hole_radius = radius, s.hole_segments = segments, s.hole_floor = floor;
      return s;
    }
  }
}

/// A part's extents about `size`: mostly chunky, now and then a plate or a foil (which take the
/// default voxel edge, and the time, down with them).
Eigen::Vector3d extents(Choices& c, double size) {
  const double height = c.chance(32) ? c.log_uniform(0.005, 0.3) : c.uniform(0.3, 1);
  return {size * c.uniform(0.3, 1), size * c.uniform(0.3, 1), size * height};
}

/// Whether two boxes share volume (touching faces do not).
bool boxes_overlap(const Box3& a, const Box3& b) {
  const double eps = 1e-9 * std::max(a.sizes().maxCoeff(), b.sizes().maxCoeff());
  for (int k = 0; k < 3; ++k)
    if (std::min(a.max()[k], b.max()[k]) - std::max(a.min()[k], b.min()[k]) <= eps) return false;
  return true;
}

struct RandomAssemblyBuilder {
  Choices& c;
  std::vector<Solid> solids;
  std::vector<RandomPart> layout;

  /// Adds `s` unless its bounds run into a part other than the one it was placed against (into any
  /// part, when `clear_of_all`); true if added.
  bool add(Solid s, RandomPart how, bool clear_of_all = false) {
    for (int k = 0; k < static_cast<int>(solids.size()); ++k)
      if ((clear_of_all || k != how.relative_to) && boxes_overlap(s.box, solids[k].box)) return false;
    solids.push_back(std::move(s));
    layout.push_back(how);
    return true;
  }

  /// A part that touches nothing, one time in four turned about its centre by any angle about any
  /// axis, then raised or lowered so that its lowest point is where its bottom was (on the floor, or
  /// still floating), and kept clear of every part.
  void add_free(Solid s, RandomPart how) {
    if (c.chance(64)) {
      const Eigen::Vector3d axis(c.uniform(-1, 1), c.uniform(-1, 1), c.uniform(-1, 1));
      if (axis.norm() > 1e-3) {
        const Eigen::Vector3d centre = s.box.center();
        const double floor = s.box.min().z();
        Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
        turn.translate(centre).rotate(Eigen::AngleAxisd(c.uniform(0, 2 * kPi), axis.normalized())).translate(-centre);
        s.mesh = transformed(s.mesh, turn);
        s.mesh.vertices.col(2).array() += floor - bounds_of(s.mesh).min().z();
        s.box = bounds_of(s.mesh);
        s.has_hole = false;  // no longer open at the top
        s.shape = "tilted-" + s.shape;
      }
    }
    add(std::move(s), how, true);
  }

  /// xy of a footprint `d` placed over box `b`: anywhere from overhanging it by most of `d` to within it.
  Eigen::Vector2d over(const Box3& b, const Eigen::Vector3d& d) {
    const double u = c.unit(), v = c.unit(), s = c.unit(), t = c.unit();
    return {b.min().x() + u * b.sizes().x() - s * d.x(), b.min().y() + v * b.sizes().y() - t * d.y()};
  }

  /// A pin in j's hole: face to face (the hole's own polygon) or with clearance, inside the circle
  /// the hole's polygon is drawn around (its edges lie in by cos(π/n)); standing on the hole's
  /// floor. On top of j where j has no hole.
  void place_nested(int j, double size, const RandomPart& rp) {
    const Solid& host = solids[static_cast<std::size_t>(j)];
    if (!host.has_hole) return place(Arrangement::on_top, j, size);
    const Box3 b = host.box;
    const bool fit = c.chance(128);
    const double inner = host.hole_radius * std::cos(kPi / host.hole_segments);
    const double r = fit ? host.hole_radius : inner * c.uniform(0.4, 0.95);
    const int segments = fit ? host.hole_segments : 6 + c.below(27);
    const double depth = b.max().z() - host.hole_floor;
    const double height = depth * c.uniform(0.3, 2.0);
    const Eigen::Vector2d centre =
        fit ? host.hole_centre : host.hole_centre + (inner - r) * c.uniform(0, 1) * Eigen::Vector2d(1, 0);
    add(finish("pin", make_cylinder({centre.x(), centre.y(), host.hole_floor}, r, height, segments)), rp);
  }

  /// A shell apart from j (box b), and its content: filling the cavity, or resting on its floor.
  void place_sealed(const Box3& b, const Eigen::Vector3d& d, int j, double size) {
    const double wall = size * c.uniform(0.05, 0.3);
    const Eigen::Vector3d lo(b.max().x() + size * c.log_uniform(0.01, 1), b.min().y(), 0);
    const Eigen::Vector3d hi = lo + d + Eigen::Vector3d::Constant(2 * wall);
    TriMesh shell = make_box(lo, hi);
    TriMesh cavity = make_box(lo + Eigen::Vector3d::Constant(wall), hi - Eigen::Vector3d::Constant(wall));
    cavity.triangles.col(1).swap(cavity.triangles.col(2));  // a cavity's faces point into it
    append(shell, cavity);
    if (!add(finish("shell", shell), {Arrangement::apart, j})) return;
    const int host = static_cast<int>(solids.size()) - 1;
    const Eigen::Vector3d inner_lo = lo + Eigen::Vector3d::Constant(wall);
    const Eigen::Vector3d inner = c.chance(128) ? d
                                                : Eigen::Vector3d(d.cwiseProduct(Eigen::Vector3d(
                                                      c.uniform(0.3, 0.9), c.uniform(0.3, 0.9), c.uniform(0.3, 0.9))));
    add(finish("content", make_box(inner_lo, inner_lo + inner)), {Arrangement::sealed, host});
  }

  /// A copy of j in place, or moved by a hair (up to 1% of its size).
  void place_copy(int j, const RandomPart& rp) {
    Solid copy = solids[static_cast<std::size_t>(j)];
    if (c.chance(128)) {
      const Eigen::Vector3d shift = copy.box.sizes().maxCoeff() * c.log_uniform(1e-7, 1e-2) *
                                    Eigen::Vector3d(c.uniform(-1, 1), c.uniform(-1, 1), c.uniform(-1, 1));
      copy.mesh.vertices.rowwise() += shift.transpose();
      copy.box = bounds_of(copy.mesh);
    }
    copy.shape = "copy";
    copy.has_hole = false;
    add(std::move(copy), rp);
  }

  void place(Arrangement how, int j, double size) {
    const Box3 b = solids[static_cast<std::size_t>(j)].box;
    const Eigen::Vector3d d = extents(c, size);
    const double floor = 0;
    const RandomPart rp{how, j};
    switch (how) {
      case Arrangement::on_top:
        add(random_solid(c, over(b, d), b.max().z(), d), rp);
        break;
      case Arrangement::floating:
        add_free(random_solid(c, over(b, d), b.max().z() + size * c.log_uniform(0.01, 1), d), rp);
        break;
      case Arrangement::interpenetrating:
        add(random_solid(c, over(b, d), b.max().z() - std::min(d.z(), b.sizes().z()) * c.uniform(0.05, 0.9), d), rp);
        break;
      case Arrangement::beside: {
        const int side = c.below(4);
        Eigen::Vector2d lo = over(b, d);
        if (side == 0) lo.x() = b.max().x();
        if (side == 1) lo.x() = b.min().x() - d.x();
        if (side == 2) lo.y() = b.max().y();
        if (side == 3) lo.y() = b.min().y() - d.y();
        add(random_solid(c, lo, b.min().z(), d), rp);
        break;
      }
      case Arrangement::apart: {
        const double gap = size * c.log_uniform(0.01, 1);
        add_free(random_solid(c, {b.max().x() + gap, b.min().y() + c.unit() * b.sizes().y()}, floor, d), rp);
        break;
      }
      case Arrangement::nested:
        place_nested(j, size, rp);
        break;
      case Arrangement::sealed:
        place_sealed(b, d, j, size);
        break;
      case Arrangement::coincident:
        place_copy(j, rp);
        break;
      case Arrangement::first:
        break;
    }
  }
};

Arrangement pick_arrangement(Choices& c) {
  // weights out of 256: mostly what a product is made of, sometimes what a bad export gives
  const int x = c.byte();
  if (x < 80) return Arrangement::on_top;
  if (x < 118) return Arrangement::beside;
  if (x < 145) return Arrangement::apart;
  if (x < 168) return Arrangement::floating;
  if (x < 224) return Arrangement::nested;
  if (x < 236) return Arrangement::sealed;
  if (x < 248) return Arrangement::interpenetrating;
  return Arrangement::coincident;
}

RandomAssembly build(Choices& c, const std::string& origin) {
  const Units units = static_cast<Units>(c.below(3));
  const double mm = 1.0 / (metres_per_unit(units) * 1000);  // model units per millimetre
  const double scale = c.log_uniform(0.1, 1000) * mm;       // the first part: 0.1 mm to 1 m across
  const int wanted = 1 + c.below(8);

  RandomAssemblyBuilder b{c, {}, {}};
  const Eigen::Vector3d d0 = extents(c, scale);
  b.add(random_solid(c, {0, 0}, 0, d0), {Arrangement::first, -1});
  for (int attempt = 0; attempt < 2 * wanted && static_cast<int>(b.solids.size()) < wanted; ++attempt) {
    const Arrangement how = pick_arrangement(c);
    const int j = c.below(static_cast<int>(b.solids.size()));
    const double host = b.solids[static_cast<std::size_t>(j)].box.sizes().maxCoeff();
    // mostly of a size with the part it meets; now and then a speck 10⁻⁴–10⁻² of it
    // ... but never below 10⁻⁵ of the first part: specks on specks reached 10⁻¹⁵ cm, a few ulps of
    // their coordinates, where no solid is representable (found by fuzz_pipeline)
    const double size =
        std::max(scale * 1e-5, host * (c.chance(24) ? c.log_uniform(1e-4, 1e-2) : c.log_uniform(0.05, 2)));
    b.place(how, j, size);
  }

  // the whole turned about the vertical, sometimes tipped over, and moved away from the origin
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (c.chance(128)) pose.rotate(Eigen::AngleAxisd(c.uniform(0, 2 * kPi), Eigen::Vector3d::UnitZ()));
  if (c.chance(32)) {
    const Eigen::Vector3d axis(c.uniform(-1, 1), c.uniform(-1, 1), c.uniform(-1, 1));
    if (axis.norm() > 1e-3) pose.rotate(Eigen::AngleAxisd(c.uniform(0, 2 * kPi), axis.normalized()));
  }
  if (c.chance(128))
    pose.pretranslate(scale * c.log_uniform(0.01, 1000) *
                      Eigen::Vector3d(c.uniform(-1, 1), c.uniform(-1, 1), c.uniform(-1, 1)));

  RandomAssembly out;
  out.assembly.name = "random";
  out.assembly.units = units;
  std::ostringstream description;
  description << "random assembly (" << origin << "): " << b.solids.size() << " parts in " << enum_name(units);
  for (std::size_t k = 0; k < b.solids.size(); ++k) {
    const std::string name = b.solids[k].shape + std::to_string(k);
    out.assembly.parts.push_back({name, transformed(b.solids[k].mesh, pose)});
    description << (k == 0 ? ": " : "; ") << name;
    if (b.layout[k].relative_to >= 0)
      description << " " << enum_name(b.layout[k].arrangement) << " "
                  << out.assembly.parts[static_cast<std::size_t>(b.layout[k].relative_to)].name;
  }
  out.assembly.description = description.str();
  out.layout = std::move(b.layout);
  return out;
}

}  // namespace

bool RandomAssembly::overlaps() const {
  return std::any_of(layout.begin(), layout.end(), [](const RandomPart& p) {
    return p.arrangement == Arrangement::interpenetrating || p.arrangement == Arrangement::coincident;
  });
}

RandomAssembly random_assembly(std::uint64_t seed) {
  Choices c(seed);
  return build(c, "seed " + std::to_string(seed));
}

RandomAssembly random_assembly(const std::uint8_t* data, std::size_t size) {
  Choices c(data, size);
  return build(c, std::to_string(size) + " bytes");
}

}  // namespace blockplan
