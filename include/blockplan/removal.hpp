// Straight-line removal of a part set from the rest of a (sub)assembly standing on the floor (paper
// §III-F, §IV-D).
//
// A set S leaves the rest R along a unit direction u when translating S along u, from where it is
// until its bounds clear R's bounds, meets nothing of R and takes no point of S below the floor;
// touching at the start is allowed, penetration is not. Gravity: S ∪ R stands stably before, every
// connected piece of R stands stably after, and S is one connected piece (stability.hpp). Directions
// come from S's local freedom against R: the most-free axis first, then the cone's samples; the
// first free one wins. When only the floor is in the way, the subassembly may be turned onto another
// stable resting pose, the one that brings the direction closest to straight up.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/freedom.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/name_table.hpp"

namespace blockplan {
class PoseMemo;  // pose_memo.hpp: a run's remembered resting poses
}

namespace blockplan {

/// What a removal may do to the pieces left behind.
enum class StabilityRule {
  /// The assembled state is the given: a removal is refused only if it makes a piece fall that
  /// stood before it, or takes away what held a piece up (newly_falling, stability.hpp); a
  /// subassembly need not stand to begin with. With RemovalOptions::hold_lone_part, a single part
  /// left behind may be held while the last set leaves it (Removal::held).
  given,
  /// Every piece must stand before and after each removal (the paper's assumption 5 read strictly).
  strict,
};
template <>
struct EnumNames<StabilityRule> {
  static constexpr NameTable<StabilityRule, 2> table{
      "stability rule", {{{StabilityRule::given, "given"}, {StabilityRule::strict, "strict"}}}};
};

struct RemovalOptions {
  int directions = 64;   ///< directions sampled from the set's freedom after its most-free axis
  bool reorient = true;  ///< turn the subassembly over when only the floor blocks
  bool check_stability = true;
  StabilityRule stability = StabilityRule::given;
  /// StabilityRule::given: a single part left behind that does not stand alone is held while S
  /// leaves, rather than refusing the removal. A lone part has nothing to fall apart, and whoever
  /// joins S onto it holds it anyway; the planner allows it only when nothing else takes the
  /// subassembly apart, `verify` wherever a plan does it.
  bool hold_lone_part = false;
  /// Distance within which surfaces touch (sweeps, floor contact, stability margin), model units;
  /// 0: the liaison graph's.
  double tolerance = 0;
  /// The run's remembered cones (shared with its DIGs); none: each check classifies its own.
  FreedomMemo* freedoms = nullptr;
  /// The run's remembered resting poses; none: each turn finds its own.
  PoseMemo* poses = nullptr;
};

struct RemovalRequest {
  std::vector<std::size_t> moving;     ///< S
  std::vector<std::size_t> reference;  ///< R: the rest of the subassembly on the floor
  /// The subassembly's pose, as the direction of gravity in the assembly's frame (unit).
  Eigen::Vector3d gravity{0, 0, -1};
  std::optional<Eigen::Vector3d> direction;  ///< try this direction only (need not be unit)
};

enum class RemovalVerdict {
  removable,
  disconnected,     ///< S is not one connected piece
  unstable_before,  ///< S ∪ R does not stand stably to begin with
  locked,           ///< S's contacts with R leave it no direction (or not the one asked for)
  blocked,          ///< every direction tried runs into R
  floor,            ///< free of R only into the floor, and no resting pose turns that upward
  unstable,         ///< without S, a piece of R would not stand
};
template <>
struct EnumNames<RemovalVerdict> {
  static constexpr NameTable<RemovalVerdict, 7> table{"verdict",
                                                      {{{RemovalVerdict::removable, "removable"},
                                                        {RemovalVerdict::disconnected, "disconnected"},
                                                        {RemovalVerdict::unstable_before, "unstable-before"},
                                                        {RemovalVerdict::locked, "locked"},
                                                        {RemovalVerdict::blocked, "blocked"},
                                                        {RemovalVerdict::floor, "floor"},
                                                        {RemovalVerdict::unstable, "unstable"}}}};
};

struct Removal {
  RemovalVerdict verdict = RemovalVerdict::blocked;
  /// removable: the direction (unit); blocked: the first direction whose sweep met R
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double distance = 0;      ///< removable: how far until S's bounds clear R's
  bool reoriented = false;  ///< removable: the subassembly was turned first
  /// removable, StabilityRule::given: R is one part that does not stand alone in the pose; it is
  /// held while S leaves
  bool held = false;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< the pose the removal happens in
  /// locked: a part of R whose contact forbids the motion; blocked: a part of R met along the first
  /// direction tried, after `blocked_at` model units (the first met, unless a confirmed voxel
  /// engine's exact sweep stopped at another: GeometryEngine::contact_within).
  int blocking_part = -1;
  double blocked_at = 0;
  std::vector<std::size_t> falling;  ///< unstable, unstable_before: the piece that would not stand
  double support_margin = 0;         ///< unstable, unstable_before: its margin (model units; < 0: outside)
  Freedom freedom;                   ///< S against R
  /// locked, blocked: the parts of R the verdict rests on — S's contacts with R and every part met
  /// along the directions tried. While all of them stay and the pose is the same, S still cannot
  /// leave, whatever else of R goes (the planner skips such sets without sweeping again).
  std::vector<std::size_t> depends_on;
  int directions_tried = 0;  ///< sweeps run

  bool removable() const { return verdict == RemovalVerdict::removable; }
};

/// Decides whether `request.moving` can leave `request.reference`. Sweeps go to `engine`; contacts,
/// freedom, the floor and stability are exact whatever the engine. OpenMP across directions; the
/// answer is the same for any thread count.
Removal check_removal(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                      const RemovalRequest& request, const RemovalOptions& options = {});

/// How far a box `moving` must translate along u (unit) until it no longer overlaps `fixed` and
/// never will again (0 when it is clear already).
double clearing_distance(const Box3& moving, const Box3& fixed, const Eigen::Vector3d& u);

/// One line saying what check_removal found, naming parts and directions.
std::string describe(const Assembly& assembly, const RemovalRequest& request, const Removal& removal);

/// The touching distance a removal check uses: RemovalOptions::tolerance if set, else the liaison
/// graph's, else default_contact_tolerance (a graph built by hand may carry none).
double removal_tolerance(const RemovalOptions& options, const LiaisonGraph& graph, const Assembly& assembly);

}  // namespace blockplan
