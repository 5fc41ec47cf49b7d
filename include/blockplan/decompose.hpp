// The blocking-reduction planner (paper §III-D Alg. 2, §III-E): subassembly identification by
// blocking reduction, recursion, the disassembly tree.
//
// At each node (a subassembly standing on the floor): the base is its largest part; nuclei are the
// other parts whose fitness (Belhadj: volume, contact area, liaison count, each normalised by its
// largest value) lies above the largest gap of the sorted scores; the DIG of the node is computed
// with each part's freedom from its contacts with the base only. Each nucleus grows through a queue
// of its neighbours, those blocking the nucleus most first (a part evaluated for one nucleus is not
// evaluated for another): an addition that frees a locked set is accepted, one that
// locks it rejected, any other accepted iff τ_S does not rise. Sets with τ_S ≤ f_accept are
// validated in turn, the freest (lowest τ_S) first (removal.hpp); those that leave form the node's precedence layer,
// the rest and the parts left over stay with the base as the remainder. Every removed set (re-rested on the floor) and
// the remainder are decomposed again. Only when no group leaves does a single part go.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "blockplan/blocking.hpp"
#include "blockplan/error.hpp"
#include "blockplan/name_table.hpp"
#include "blockplan/nuclei.hpp"
#include "blockplan/plan.hpp"
#include "blockplan/progress.hpp"
#include "blockplan/removal.hpp"

namespace blockplan {

class SweepMemo;  // sweep_memo.hpp

/// How candidate sets are found at each node; validation, recursion and the tree are shared.
enum class PlanMethod {
  blocking_reduction,  ///< the paper's (this header)
  morato,              ///< k-means on centroids, clusters split into connected pieces (baselines.hpp)
  belhadj,             ///< fitness nuclei grown by contact area (baselines.hpp)
};
template <>
struct EnumNames<PlanMethod> {
  static constexpr NameTable<PlanMethod, 3> table{"method",
                                                  {{{PlanMethod::blocking_reduction, "blocking-reduction"},
                                                    {PlanMethod::morato, "morato"},
                                                    {PlanMethod::belhadj, "belhadj"}}}};
};
/// Plan::method of a PlanOptions::paper_strict plan.
constexpr const char* kPaperStrictMethod = "blocking-reduction-paper-strict";

/// What the planner chooses a node's layer by.
enum class PlanObjective {
  paper,     ///< the method's own rule (for blocking reduction the paper's Algorithm 2)
  makespan,  ///< the layer whose subtree the line finishes soonest (MakespanOptions)
};
template <>
struct EnumNames<PlanObjective> {
  static constexpr NameTable<PlanObjective, 2> table{
      "objective", {{{PlanObjective::paper, "paper"}, {PlanObjective::makespan, "makespan"}}}};
};
/// Plan::method of PlanObjective::makespan plans, searched and exhaustive.
constexpr const char* kMakespanMethod = "makespan";
constexpr const char* kMakespanExhaustiveMethod = "makespan-exhaustive";
/// MakespanOptions::exhaustive takes apart subassemblies of up to this many parts (every connected
/// subset of a node is checked: 2^(m−1) candidate sets).
constexpr std::size_t kExhaustiveUpTo = 16;

/// PlanObjective::makespan (not in the paper). At each node, the candidate layers of every method
/// are validated as usual: first those that split the node evenly (a two-means split of its parts
/// closed under what blocks it, the pieces of the node without its base), then the paper's default
/// layer, lookahead growth, Morato's clusters and Belhadj's nuclei, with merges and single sets of
/// each; a node of up to 8 parts still short of its bound then tries two-way splits. The subtree
/// each option leads to, its nodes solved the same way, is scored by the line simulation on
/// `robots` robots (makespan, then critical path). Options go best estimate first (the layer's
/// joins plus the longest chain its children must have); one that cannot beat the best found, by
/// that estimate or the node's lower bound (makespan_lower_bound), is not expanded, and a node
/// whose best is within 2% of its bound tries no more; past a budget of 8 expansions per part, the
/// first stage that gives a node a layer decides it. At the root the paper's own layer is expanded
/// whatever its estimate (its many sets rank it low), so that the plan is never worse than the
/// paper's first layer with the best found below it.
struct MakespanOptions {
  int robots = 3;  ///< the line the plan is for
  /// Candidate layers expanded per node and stage (more: slower, sometimes shorter). At 1 the search
  /// costs about the paper's objective on real assemblies; 4 found a plan one step shorter on the
  /// rc-car's 3 robots at 3× the time.
  int width = 1;
  /// Instead of the candidates, every way to split each node in two (any connected set that leaves,
  /// the base's too, in any stable pose), every subtree kept that could still be best: the true
  /// optimum over such trees. Assemblies of up to kExhaustiveUpTo parts.
  bool exhaustive = false;
};

/// Which of the DIGs a plan computes it keeps as records (plan.json's `digs`). A DIG of a large
/// assembly is not sparse enough to print (3,000 bricks: 900,000 entries, 55 MB of JSON), so `automatic`
/// keeps every level's up to `kDigRecordsUpTo` parts and none above.
enum class DigRecords { automatic, none, root, all };
template <>
struct EnumNames<DigRecords> {
  static constexpr NameTable<DigRecords, 4> table{"DIG record choice",
                                                  {{{DigRecords::automatic, "auto"},
                                                    {DigRecords::none, "none"},
                                                    {DigRecords::root, "root"},
                                                    {DigRecords::all, "all"}}}};
};
constexpr std::size_t kDigRecordsUpTo = 200;

/// What the planner does with a subassembly that no stage takes apart (layer.hpp's stages, every
/// pose, held steps): it finds the node's minimal stuck cores (stuck_cores.hpp).
enum class StuckRule {
  join,  ///< plan each core as one part, as --rigid would, and plan again: a complete plan
  fail,  ///< Error(infeasible), one line per core (StuckError)
};
template <>
struct EnumNames<StuckRule> {
  static constexpr NameTable<StuckRule, 2> table{"stuck rule",
                                                 {{{StuckRule::join, "join"}, {StuckRule::fail, "fail"}}}};
};

/// Parts of a node that nothing the planner tries separates, once the rest of the node has left:
/// a stuck pair of touching parts, or the union of such pairs sharing parts; where no pair is
/// stuck, the node less every part whose absence leaves it stuck (stuck_cores.hpp).
struct StuckCore {
  std::vector<std::size_t> parts;  ///< sorted, indices into the assembly planned
  std::string why;                 ///< as JoinedUnit::why
  std::string evidence;            ///< as JoinedUnit::evidence
};

/// Error(infeasible) of a plan that met stuck cores: the message has one line per core (under 200
/// characters each), and the cores themselves are here for plan_assembly to join.
class StuckError : public Error {
 public:
  StuckError(const std::string& message, std::vector<StuckCore> cores)
      : Error(ErrorCategory::infeasible, message), cores_(std::move(cores)) {}
  const std::vector<StuckCore>& cores() const { return cores_; }

 private:
  std::vector<StuckCore> cores_;
};

struct PlanOptions {
  PlanMethod method = PlanMethod::blocking_reduction;
  BlockingMeasure measure = BlockingMeasure::shell;
  int directions = 128;    ///< DIG samples per cone
  double f_accept = 0.85;  ///< largest τ_S of a set worth validating
  FitnessWeights weights;
  /// Not in the paper: when adding a neighbour p would raise τ, try p together with one of its own
  /// free neighbours, and accept the pair if it lowers τ (a stack whose middle part is blocked by
  /// the top one grows whole). Off: the paper's rule, one part at a time.
  bool lookahead = false;
  /// The paper's Algorithm 2 and §III-E/F as written (docs/PAPER.md): each set validated in some
  /// stable resting pose, every piece standing before and after each removal
  /// (StabilityRule::strict), and when no set leaves, one single non-base part, freest first. None
  /// of the planner's extensions (the singles layer, the base leaving, directional-blocking-graph
  /// sets, turning a subassembly over only when nothing else leaves, a held last part, lookahead,
  /// the DIG-row and verdict savings): where the paper's rules give no answer the plan fails
  /// (Error infeasible) naming the subassembly. Blocking reduction only.
  bool paper_strict = false;
  PlanObjective objective = PlanObjective::paper;
  /// plan_blocking_reduction always throws StuckError at stuck cores; plan_assembly joins them
  /// (StuckRule::join) and plans again. paper_strict implies StuckRule::fail.
  StuckRule stuck = StuckRule::join;
  MakespanOptions makespan;  ///< PlanObjective::makespan; blocking reduction only, not with paper_strict
  RemovalOptions removal;
  /// Refuse (Error limit) a DIG whose rows would take more than this many bytes (DigOptions); 0:
  /// half the RAM.
  std::size_t memory_budget = 0;
  DigRecords record_digs = DigRecords::automatic;
  /// Savings that do not change the plan (the tests hold them to that): a node that keeps its
  /// parent's base reads the parent's DIG rows instead of computing its own; a set found locked or
  /// blocked is not checked again while everything its verdict rested on stays. Off: slower, the
  /// same plan (validations and DIG counts aside).
  bool reuse_digs = true;
  bool reuse_verdicts = true;
  /// Receives every decision as one line (nuclei, each growth step with τ before and after and
  /// lock changes, each validation with its outcome and blocking part); null: silent.
  std::function<void(const std::string&)> explain;
  /// The stages as they happen (plan_assembly's contacts and voxels too; planning with parts taken
  /// apart and where in the tree); null: silent.
  ProgressSink progress;
};

/// Plans with the given contacts and engine. Throws StuckError naming the stuck cores when a
/// subassembly cannot be taken apart at all (after planning every other node it can). `sweeps`:
/// exact sweeps answered before to answer from, and to keep this run's in (null: the run's own).
Plan plan_blocking_reduction(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                             const PlanOptions& options = {}, SweepMemo* sweeps = nullptr);

}  // namespace blockplan
