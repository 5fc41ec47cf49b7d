// The one interface through which the blocking and removal stages ask geometry questions, answered
// either by the voxel engine (the labelled scene as a flat grid) or by the exact engine (the
// triangle meshes through Embree). Both answer the same question the same way, so the two differ
// only by voxelisation.
//
// Two questions: which parts a ray passes through (the blocking stage's shells), and what a part set
// runs into when it translates along a straight line (the removal stage's sweeps).
#pragma once

#include <atomic>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/name_table.hpp"

namespace blockplan {

/// A stretch of a ray inside one part: [enter, exit) in distance along the (unit) direction.
struct RaySegment {
  int part;
  double enter, exit;
};

/// A straight-line sweep: the parts `moving` translate by t·direction for 0 ≤ t ≤ distance.
struct SweepRequest {
  std::vector<std::size_t> moving;  ///< part indices
  std::vector<char> obstacle;       ///< one flag per part of the assembly: may this part be hit?
  Eigen::Vector3d direction;        ///< unit
  double distance = 0;              ///< model units
  /// Exact engine: surfaces that overlap by less than this (model units) touch, they do not
  /// collide; 0 picks default_contact_tolerance (contact.hpp), as the contact finder does. The
  /// voxel engine's tolerance is its grid.
  double tolerance = 0;
  /// One flag per part (or empty): the parts in contact with a moving one. A voxel sweep that meets
  /// one of these is not taken on the voxels' word (make_confirmed_engine).
  std::vector<char> touching;
};

/// The first collision of a sweep, if any.
struct SweepHit {
  int part = -1;        ///< the obstacle met first (the lowest index among equals), or −1: free
  double distance = 0;  ///< how far the moving parts had gone when they met it, model units
  /// false: a collision with `part` at `distance`, which blocks the sweep as surely, but not known
  /// to be its first (GeometryEngine::contact_within)
  bool first = true;
  /// Where the moving parts met `part`: a point of theirs, at the start, whose path along the
  /// direction meets it (the voxel engine: the centre of the front voxel whose ray met it; along an
  /// axis only where the hit is at a contact or within two voxels of the start, which is where the
  /// confirmed engine asks for a proof). NaN where not known. What GeometryEngine::collision_near
  /// starts from.
  Eigen::Vector3f where = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  bool free() const { return part < 0; }
};

enum class EngineKind { voxel, exact };
template <>
struct EnumNames<EngineKind> {
  static constexpr NameTable<EngineKind, 2> table{"engine",
                                                  {{{EngineKind::voxel, "voxel"}, {EngineKind::exact, "exact"}}}};
};

class GeometryEngine {
 public:
  virtual ~GeometryEngine() = default;
  virtual EngineKind kind() const = 0;
  /// The parts met by the ray origin + t·direction for 0 ≤ t < t_max (direction unit), as segments
  /// sorted by `enter`. Thread-safe; `out` is cleared first.
  virtual void trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                     std::vector<RaySegment>& out) const = 0;
  /// Sweeps the moving parts and reports the first obstacle they would pass into. Touching at the
  /// start, and sliding along a touching face, is not a collision. Thread-safe.
  virtual SweepHit sweep(const SweepRequest& request) const = 0;
  /// sweep() in two halves, for a caller that sweeps many directions and reads only the first free
  /// one: first_look() answers at once where it can (`settled`) and leaves the rest to settle(),
  /// which gives what sweep() would. An engine that settles some answers by a second, costlier
  /// sweep (the confirmed engine's exact one) then spends it only on the answers read. By default
  /// every first look is sweep()'s, settled.
  struct Look {
    SweepHit hit;
    bool settled = true;
  };
  virtual Look first_look(const SweepRequest& request) const { return {sweep(request), true}; }
  /// sweep(request), given its unsettled first look.
  virtual SweepHit settle(const SweepRequest& request, const SweepHit& first) const {
    (void)request;
    return first;
  }
  /// sweep(request) if its first contact is nearer than `within` (model units), else free: a caller
  /// that knows about where the first contact lies (the confirmed engine, from the voxels) has the
  /// rest skipped. By default the whole sweep, its answer kept only if nearer. Thread-safe.
  virtual SweepHit sweep_within(const SweepRequest& request, double within) const;
  /// A collision of the sweep nearer than `within` if there is one, else free: the first the engine
  /// comes upon (SweepHit::first false), proof that the direction is blocked, though the moving
  /// parts may meet something sooner. What settles a blocked look whose blocker need not be the
  /// first: the search for the first one spends most of its time on the facets of a set sliding
  /// along a big part, which meet nothing. By default sweep_within(). Thread-safe.
  virtual SweepHit contact_within(const SweepRequest& request, double within) const;
  /// A collision of the sweep within its distance, proven along the paths of a few points of the
  /// moving parts near `where` (within `radius`), else free, which proves nothing: where a voxel
  /// sweep met a part at a contact, the solids mostly cross within a voxel of it, and a few rays
  /// show it for a fraction of a sweep's cost. A hit is a collision with that part (SweepHit::first
  /// false), at the distance where a ray shows the two surfaces meeting. By default nothing is
  /// proven. Thread-safe.
  virtual SweepHit collision_near(const SweepRequest& request, const Eigen::Vector3d& where, double radius) const;
  /// Every obstacle the sweep meets within its distance, not only the first: part indices, rising.
  /// The blocking graph asks this for every part and direction. By default: first looks, again
  /// without each part met, until one is free (the engines answer it in one pass). Thread-safe.
  virtual std::vector<std::size_t> obstacles_met(const SweepRequest& request) const;
  /// What sweep(request) will cost, roughly, in the engine's own count of elementary steps (voxels
  /// probed, facets swept), or NaN when the engine has no estimate (the default).
  virtual double sweep_work(const SweepRequest& request) const {
    (void)request;
    return std::numeric_limits<double>::quiet_NaN();
  }
  /// The length scale below which the engine cannot tell things apart (voxel edge; for the exact
  /// engine a small fraction of the model).
  virtual double resolution() const = 0;
  /// An engine for proposals that this one checks again, or null (the default): the confirmed
  /// engine's takes the voxels' free answers on their word, so that a search weighing many
  /// candidate layers sweeps exactly only those of the layers it chooses. Its free answers are never
  /// a plan's: whatever it lets leave is checked again through this engine. Kept alive by this one.
  virtual const GeometryEngine* proposing() const { return nullptr; }
};

class VoxelScene;
struct VoxelOptions;

/// The voxel engine over a voxelised assembly. The caller keeps the scene alive and in place (not
/// moved from): the engine queries its label grid. Rays cross the scene's slender parts on their
/// meshes, and rays from a slender part every part (mesh_rays.hpp): through `exact` if given (kept
/// alive by the caller; the confirmed engine's exact engine), else through a scene built here.
std::unique_ptr<GeometryEngine> make_voxel_engine(const VoxelScene& scene, const Assembly& assembly,
                                                  const GeometryEngine* exact = nullptr);
/// The exact engine over the assembly's meshes (kept alive by the caller).
std::unique_ptr<GeometryEngine> make_exact_engine(const Assembly& assembly);
/// The same, given each part's shape (detail::same_shape_as of the assembly: a moved copy's point
/// queries go to its first copy's scene), which the caller has already found.
std::unique_ptr<GeometryEngine> make_exact_engine(const Assembly& assembly, const std::vector<std::size_t>& same_shape);

/// How a confirmed engine's sweeps were settled. A first look left unsettled (GeometryEngine::
/// first_look) is in none of the counts, nor are the blocking graph's obstacles_met(); one blocked
/// far from the start and any contact is settled as it is looked at (blocked_voxel).
struct SweepCounts {
  std::size_t free_confirmed = 0, free_overturned = 0, blocked_voxel = 0, blocked_confirmed = 0, blocked_overturned = 0;
  std::size_t free_proposed = 0;   ///< GeometryEngine::proposing(): voxels free, taken on their word for a proposal
  std::size_t blocked_proven = 0;  ///< of blocked_confirmed, those proven by rays (collision_near), not swept
  std::size_t exact_at_once = 0;   ///< swept exactly, not by voxels: the exact sweep costs less (box meshes)
};

/// The same counts, as a confirmed engine updates them (thread-safe).
struct SweepTally {
  SweepCounts counts() const {
    return {free_confirmed,     free_overturned, blocked_voxel,  blocked_confirmed,
            blocked_overturned, free_proposed,   blocked_proven, exact_at_once};
  }
  std::atomic<std::size_t> free_confirmed{0};      ///< voxels free, exact free
  std::atomic<std::size_t> free_overturned{0};     ///< voxels free, exact blocked (a graze the voxels missed)
  std::atomic<std::size_t> blocked_voxel{0};       ///< voxels blocked far from the start and from any contact: kept
  std::atomic<std::size_t> blocked_confirmed{0};   ///< voxels blocked near the start or at a contact, exact blocked
  std::atomic<std::size_t> blocked_overturned{0};  ///< the same, but exact free (a fit tighter than a voxel)
  std::atomic<std::size_t> free_proposed{0};       ///< voxels free, not swept exactly (a proposal's)
  std::atomic<std::size_t> blocked_proven{0};      ///< of blocked_confirmed, proven by rays, not swept
  std::atomic<std::size_t> exact_at_once{0};       ///< swept exactly at once, the cheaper way (no voxels)
};

/// `fast` (kept alive by the caller) with every sweep the voxels cannot be sure of swept again by
/// `exact`, whose answer is taken: every free one (a graze shallower than half a voxel is missed),
/// and every blocked one whose hit is within two voxel edges of the start or on a part the moving
/// set touches (a shaft in a bore with less clearance than a voxel meets its bore at once). The
/// voxel engine keeps its speed on the blocked directions that run into something farther away.
/// `tally` (optional, kept alive by the caller) counts which way each sweep was settled.
///
/// Its proposing() engine answers as it does but takes a free voxel sweep on the voxels' word,
/// unless this engine has found that sweep (the same set, direction and tolerance) blocked exactly
/// before: a search for proposals meets such a sweep again and again until it sweeps it exactly.
/// How a confirmed engine shares the sweeps between its two engines.
struct ConfirmOptions {
  /// A sweep the exact engine makes for much less than the voxels would (GeometryEngine::
  /// sweep_work; box meshes, a few facets a part, moving off the axes) is swept exactly at once and
  /// counted as exact_at_once. Off: every sweep is looked at on the voxels first (what the tests
  /// of the confirmation itself need).
  bool exact_where_cheaper = true;
};

std::unique_ptr<GeometryEngine> make_confirmed_engine(const GeometryEngine& fast, const GeometryEngine& exact,
                                                      SweepTally* tally = nullptr, ConfirmOptions options = {});

/// `exact` (kept alive by the caller) sweeping a set that is a moved copy of a set earlier in the
/// assembly as that first copy, and remembering the answer, so that copies side by side (a tiling,
/// a grid of modules) sweep each of their sets once. `same_shape`: for each part, the first part
/// whose mesh is its own translated (detail::same_shape_as, contact detection's). A set and its
/// obstacles within the sweep's reach (an obstacle whose box misses the moving parts' box over the
/// sweep is never met) are a copy where every one of them, moved by one offset, is a part of the
/// same shape (first vertices within 1e-9 of the parts' size); the copy swept is the
/// lowest-numbered such before the set's first part, among its first eight, whatever was swept
/// before, so the answers do not depend on the order sweeps are asked in. The answer is given in
/// the parts asked. Sweeps of fewer than 256 facets (box meshes) are swept as asked: finding their
/// copy costs as much. `copied` (optional, kept alive by the caller) counts the sweeps answered by
/// an earlier one. sweep() and obstacles_met() go to copies; the other questions are the exact
/// engine's as asked.
std::unique_ptr<GeometryEngine> make_copies_engine(const GeometryEngine& exact, const Assembly& assembly,
                                                   std::vector<std::size_t> same_shape,
                                                   std::atomic<std::size_t>* copied = nullptr);

class SweepMemo;  // sweep_memo.hpp

/// `inner` (kept alive by the caller) answering a sweep asked before from `memo` (kept alive by the
/// caller) and keeping what it settles there: the planner checks a set against many references,
/// whose boxes often leave the same obstacles in its way (pump-threaded: 13 of its 48 exact
/// sweeps). Only exact answers are kept (a voxel look costs less than its key).
std::unique_ptr<GeometryEngine> make_remembering_engine(const GeometryEngine& inner, SweepMemo& memo);

}  // namespace blockplan
