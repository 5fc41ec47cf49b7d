// The planner's removal checks, with the verdicts worth remembering: a set that was locked or
// blocked stays so while every part its verdict rests on stays (Removal::depends_on), so asking
// again costs a lookup instead of the sweeps.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "blockplan/freedom_memo.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/pose_memo.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/sweep_memo.hpp"
#include "blockplan/word_hash.hpp"

namespace blockplan::detail {

struct RemovalQuery {
  int node = -1;                       ///< the tree node asking (progress only)
  std::vector<std::size_t> moving;     ///< S
  std::vector<std::size_t> reference;  ///< R, sorted
  Eigen::Vector3d gravity{0, 0, -1};
  bool hold_lone_part = false;  ///< RemovalOptions::hold_lone_part for this check
  /// ≥ 0: a probe with this many directions after the most-free axis instead of
  /// RemovalOptions::directions (its verdict is not remembered: a blocked probe is not a verdict)
  int directions = -1;
};

/// A run's sweeps' answers are kept in at most 16 MB (the 10,000-part module grid's exact plan,
/// whose sweeps list hundreds of obstacles, fills it; a real export's plan takes well under 1 MB).
constexpr std::size_t kRememberedSweepBytes = std::size_t{16} << 20;

/// What a RemovalCache remembers, fixed for its life.
struct RemovalMemory {
  /// answer from remembered locked or blocked verdicts (PlanOptions::reuse_verdicts)
  bool verdicts = true;
  /// also answer a query asked before (the same set, reference, pose and hold rule) with its
  /// answer, whatever it was: the makespan search validates a set in the same place from several
  /// options
  bool answers = false;
};

/// Whether locked or blocked verdict `r` holds for the same set and reference in every pose: a set
/// held by its contacts, or blocked along directions its contacts give (the sweeps do not see
/// gravity, and a turn can only add the floor and stability to what stops it). Not one that was
/// free all round, whose first direction is straight up in its pose.
bool stuck_in_every_pose(const Removal& r);

class RemovalCache {
 public:
  /// `freedoms`, `poses`: the run's remembered cones and resting poses; `before_check`: called with
  /// the checks run so far and the asking node before each new one (progress); `sweeps`: another
  /// cache's remembered sweeps to share (null: its own). The memo holds only settled sweeps, the
  /// exact ones, so a cache checking proposals (GeometryEngine::proposing) and one checking plans
  /// may share it.
  RemovalCache(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
               const RemovalOptions& options, RemovalMemory memory, FreedomMemo& freedoms, PoseMemo& poses,
               std::function<void(std::size_t, int)> before_check = {}, SweepMemo* sweeps = nullptr)
      : assembly_(assembly),
        graph_(graph),
        own_sweeps_(sweeps ? nullptr : std::make_unique<SweepMemo>(kRememberedSweepBytes)),
        sweeps_(sweeps ? *sweeps : *own_sweeps_),
        engine_(make_remembering_engine(engine, sweeps_)),
        options_(options),
        freedoms_(freedoms),
        poses_(poses),
        memory_(memory),
        before_check_(std::move(before_check)) {}

  /// check_removal, or the remembered verdict on the same set when it was locked or blocked and
  /// every part it rested on is still in the reference. Parts leaving cannot free a direction whose
  /// first obstacle stays, so the answer is the same. The pose does not matter unless the set was
  /// free all round (its first direction is then straight up): its contacts give the directions,
  /// the sweeps do not see gravity, and a turned subassembly can only add the floor and stability
  /// to what stops it.
  Removal check(const RemovalQuery& query);

  std::size_t checks() const { return checks_; }  ///< check_removal calls
  std::size_t reused() const { return reused_; }  ///< answers remembered
  /// sweeps of those checks answered as asked before (make_remembering_engine), with any cache's
  /// sharing them
  std::size_t sweeps_remembered() const { return sweeps_.given_again(); }
  SweepMemo& sweeps() { return sweeps_; }
  /// The engine its checks sweep with: the one given, answering from the remembered sweeps.
  const GeometryEngine& engine() const { return *engine_; }
  /// Forgets the answers of RemovalMemory::answers, keeping the locked and blocked verdicts: a
  /// proposals' cache whose engine has since learnt better of a free sweep.
  void forget_answers() { answers_.clear(); }

 private:
  Removal check_uncached(const RemovalQuery& query);
  Removal run(const RemovalQuery& query);  ///< check_removal, counted

  const Assembly& assembly_;
  const LiaisonGraph& graph_;
  std::unique_ptr<SweepMemo> own_sweeps_;  ///< when not shared
  SweepMemo& sweeps_;                      ///< before engine_, which consults it
  std::unique_ptr<GeometryEngine> engine_;
  const RemovalOptions& options_;
  FreedomMemo& freedoms_;
  PoseMemo& poses_;
  const RemovalMemory memory_;
  std::function<void(std::size_t, int)> before_check_;
  /// Hashed, not ordered: nothing walks them, and the makespan search looks up a million answers on
  /// a wall of 10,000 bricks, where comparing keys of long sets and references down a tree was a
  /// twentieth of the plan.
  std::unordered_map<std::vector<std::size_t>, Removal, WordsHash>
      stuck_;  ///< by set: its last verdict, if locked or blocked
  /// RemovalMemory::answers: by set (as given), reference (one bit per part), pose and hold rule
  using AnswerKey = std::tuple<std::vector<std::size_t>, std::vector<std::uint64_t>, std::array<double, 3>, bool>;
  struct AnswerKeyHash {
    std::size_t operator()(const AnswerKey& key) const;
  };
  std::unordered_map<AnswerKey, Removal, AnswerKeyHash> answers_;
  std::size_t checks_ = 0, reused_ = 0;
};

}  // namespace blockplan::detail
