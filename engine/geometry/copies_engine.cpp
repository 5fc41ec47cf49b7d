// An engine that sweeps a set that is a moved copy of a set earlier in the assembly as that first
// copy, once for all its copies. Sixteen pumps side by side sweep the same sets along the same
// directions among the same neighbours sixteen times (pump-threaded 4×4: 739 exact sweeps, 271
// different up to a translation, 35 million prism tests where 8 million answer them all).
//
// A sweep's answer is a function of the moving parts' and the obstacles' geometry, the direction,
// the distance and the tolerance. Parts of the same shape (same_shape_as: the same triangles, every
// vertex within 1e-9 of the part's size of the other's, translated) at the same offsets from one
// another (their first vertices, within as much) make the same geometry moved: the sweep of the
// first copy, among the first copy's counterparts of the obstacles, is the same sweep to within
// 1e-9 of the parts' size, a millionth of the tolerance below which surfaces only touch. The copy
// asked of is chosen from the request alone (the lowest-numbered one that has every part), so the
// answer does not depend on which copy was swept first, nor on the thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "blockplan/geometry_engine.hpp"
#include "blockplan/sweep_memo.hpp"
#include "forwarding_engine.hpp"

namespace blockplan {
namespace {

/// Offsets match within this fraction of the larger part's size, as shapes do (same_shape_as).
constexpr double kSameWithin = 1e-9;
/// Copies of the moving set's first part tried, lowest-numbered first: beyond, a set whose
/// neighbours no earlier copy repeats (a sweep across a grid of copies, a brick of a wall) costs
/// more to look for than it saves.
constexpr std::size_t kCopiesTried = 8;
/// Facets swept, below which (box meshes, a few facets a part) an exact sweep costs about what
/// finding its copy does.
constexpr double kLeastFacets = 256;
/// Bytes of answers kept (a word a moving part and per two obstacles, SweepMemo).
constexpr std::size_t kMemoBytes = std::size_t{32} << 20;

double size_of(const Part& part) { return part.mass.bounds.isEmpty() ? 0 : part.mass.bounds.diagonal().norm(); }

/// Where each part is, by shape: its mesh's first vertex, in bins of about a millionth of the
/// assembly's size, so that a part of a given shape near a given point is found in a bin or two.
class CopyIndex {
 public:
  CopyIndex(const Assembly& assembly, std::vector<std::size_t> same_shape) : shape_(std::move(same_shape)) {
    const std::size_t n = assembly.parts.size();
    anchor_.resize(n);
    within_.resize(n);
    bin_ = std::exp2(std::ceil(std::log2(std::max(assembly.bounds().diagonal().norm(), 1e-300) * 1e-6)));
    for (std::size_t p = 0; p < n; ++p) {
      const TriMesh& mesh = assembly.parts[p].mesh;
      anchor_[p] = mesh.vertex_count() ? Eigen::Vector3d(mesh.vertices.row(0).transpose())
                                       : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
      within_[p] = kSameWithin * size_of(assembly.parts[p]);
      if (shape_[p] != p) ++copies_[shape_[p]];
      if (anchor_[p].allFinite()) bins_[bin_key(shape_[p], anchor_[p])].push_back(p);
    }
    for (std::size_t p = 0; p < n; ++p)
      if (shape_[p] != p || copies_.count(p)) members_[shape_[p]].push_back(p);  // rising
  }

  std::size_t shape(std::size_t p) const { return shape_[p]; }
  const Eigen::Vector3d& anchor(std::size_t p) const { return anchor_[p]; }
  /// The parts of p's shape, rising (empty if it has no copy).
  const std::vector<std::size_t>& members(std::size_t p) const {
    static const std::vector<std::size_t> none;
    const auto it = members_.find(shape_[p]);
    return it == members_.end() ? none : it->second;
  }
  /// The part of p's shape whose first vertex is `at` (within both parts' match distance), or npos.
  std::size_t at(std::size_t p, const Eigen::Vector3d& at) const {
    long lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<long>(std::floor((at[a] - within_[p]) / bin_));
      hi[a] = static_cast<long>(std::floor((at[a] + within_[p]) / bin_));
    }
    for (long x = lo[0]; x <= hi[0]; ++x)
      for (long y = lo[1]; y <= hi[1]; ++y)
        for (long z = lo[2]; z <= hi[2]; ++z) {
          const auto it = bins_.find(Key{shape_[p], x, y, z});
          if (it == bins_.end()) continue;
          for (std::size_t q : it->second)
            if ((anchor_[q] - at).cwiseAbs().maxCoeff() <= std::max(within_[p], within_[q])) return q;
        }
    return npos;
  }
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

 private:
  struct Key {
    std::size_t shape;
    long x, y, z;
    bool operator==(const Key& o) const { return shape == o.shape && x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.shape * 0x9E3779B97F4A7C15ULL;
      for (long v : {k.x, k.y, k.z}) h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ULL + (h >> 29);
      return static_cast<std::size_t>(h);
    }
  };
  Key bin_key(std::size_t shape, const Eigen::Vector3d& p) const {
    return {shape, static_cast<long>(std::floor(p.x() / bin_)), static_cast<long>(std::floor(p.y() / bin_)),
            static_cast<long>(std::floor(p.z() / bin_))};
  }

  std::vector<std::size_t> shape_;
  std::vector<Eigen::Vector3d> anchor_;
  std::vector<double> within_;
  double bin_ = 1;
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> bins_;
  std::unordered_map<std::size_t, std::size_t> copies_;  ///< by shape: parts beyond its first
  std::unordered_map<std::size_t, std::vector<std::size_t>> members_;
};

/// A request put on the parts of another copy: the request there, and each of its parts' own.
struct Moved {
  SweepRequest request;
  std::vector<std::pair<std::size_t, std::size_t>> back;  ///< (part there, part asked), rising by the first
  Eigen::Vector3d shift;                                  ///< from the parts asked to theirs
  std::size_t own(std::size_t there) const {
    const auto it = std::lower_bound(back.begin(), back.end(), std::make_pair(there, std::size_t{0}));
    return it != back.end() && it->first == there ? it->second : there;
  }
};

class CopiesEngine final : public detail::ForwardingEngine {
 public:
  CopiesEngine(const GeometryEngine& exact, const Assembly& assembly, std::vector<std::size_t> same_shape,
               std::atomic<std::size_t>* copied)
      : ForwardingEngine(exact), index_(assembly, std::move(same_shape)), memo_(kMemoBytes), copied_(copied) {}

  /// The first copy's sweep, remembered; the answer in the parts asked.
  SweepHit sweep(const SweepRequest& request) const override {
    if (!(inner_.sweep_work(request) >= kLeastFacets)) return inner_.sweep(request);
    const std::optional<Moved> moved = first_copy(request);
    const SweepRequest& asked = moved ? moved->request : request;
    SweepHit hit;
    if (const auto known = memo_.find(asked)) {
      hit = *known;
      if (copied_) copied_->fetch_add(1, std::memory_order_relaxed);
    } else {
      hit = inner_.sweep(asked);
      memo_.keep(asked, hit);
    }
    if (!moved || hit.free()) return hit;
    hit.part = static_cast<int>(moved->own(static_cast<std::size_t>(hit.part)));
    if (hit.where.allFinite()) hit.where -= moved->shift.cast<float>();
    return hit;
  }

 private:
  /// The request on the lowest-numbered copy before it of the moving set's first part whose
  /// parts, moved by the same offset, are all of the same shapes (the moving ones and every
  /// obstacle), among the first kCopiesTried; none if no such copy comes before it.
  std::optional<Moved> first_copy(const SweepRequest& request) const {
    const std::size_t first = request.moving.front();
    const std::vector<std::size_t>& copies = index_.members(first);
    if (copies.empty() || copies.front() >= first) return std::nullopt;
    std::vector<std::size_t> parts = request.moving;
    for (std::size_t j = 0; j < request.obstacle.size(); ++j)
      if (request.obstacle[j]) parts.push_back(j);
    std::size_t tried = 0;
    for (std::size_t copy : copies) {
      if (copy >= first || tried++ == kCopiesTried) break;
      const Eigen::Vector3d shift = index_.anchor(copy) - index_.anchor(first);
      std::optional<Moved> moved = moved_by(request, parts, shift);
      if (moved) return moved;
    }
    return std::nullopt;
  }

  std::optional<Moved> moved_by(const SweepRequest& request, const std::vector<std::size_t>& parts,
                                const Eigen::Vector3d& shift) const {
    Moved moved;
    moved.shift = shift;
    for (std::size_t p : parts) {
      const std::size_t there = index_.at(p, index_.anchor(p) + shift);
      if (there == CopyIndex::npos) return std::nullopt;
      moved.back.emplace_back(there, p);
    }
    SweepRequest& out = moved.request;
    out.direction = request.direction;
    out.distance = request.distance;
    out.tolerance = request.tolerance;
    out.obstacle.assign(request.obstacle.size(), 0);
    for (std::size_t k = 0; k < moved.back.size(); ++k) {
      if (k < request.moving.size()) out.moving.push_back(moved.back[k].first);
      else out.obstacle[moved.back[k].first] = 1;
    }
    std::sort(moved.back.begin(), moved.back.end());
    return moved;
  }

  CopyIndex index_;
  mutable SweepMemo memo_;
  std::atomic<std::size_t>* copied_;
};

}  // namespace

std::unique_ptr<GeometryEngine> make_copies_engine(const GeometryEngine& exact, const Assembly& assembly,
                                                   std::vector<std::size_t> same_shape,
                                                   std::atomic<std::size_t>* copied) {
  return std::make_unique<CopiesEngine>(exact, assembly, std::move(same_shape), copied);
}

}  // namespace blockplan
