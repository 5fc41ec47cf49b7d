// The blocking-reduction planner (paper §III-D Alg. 2, §III-E): subassembly identification by
// blocking reduction, recursion, the disassembly tree.
//
// At each node (a subassembly standing on the floor): the base is its largest part; nuclei are the
// other parts whose fitness (Belhadj: volume, contact area, liaison count, each normalised by its
// largest value) lies above the largest gap of the sorted scores; the DIG of the node is computed
// with each part's freedom from its contacts with the base only. Each nucleus grows through a queue
// of its neighbours, most blocking first: an addition that frees a locked set is accepted, one that
// locks it rejected, any other accepted iff τ_S does not rise. Sets with τ_S ≤ f_accept are
// validated in turn (removal.hpp); those that leave form the node's precedence layer, the rest and
// the parts left over stay with the base as the remainder. Every removed set (re-rested on the
// floor) and the remainder are decomposed again. Only when no group leaves does a single part go.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "blockplan/blocking.hpp"
#include "blockplan/progress.hpp"
#include "blockplan/removal.hpp"
#include "blockplan/voxel.hpp"

namespace blockplan {

/// Weights of Belhadj's nucleus fitness; each term is normalised to [0, 1] over the candidates.
struct FitnessWeights {
  double volume = 1, contact_area = 1, liaisons = 1;
};

/// How candidate sets are found at each node; validation, recursion and the tree are shared.
enum class PlanMethod {
  blocking_reduction,  ///< the paper's (this header)
  morato,              ///< k-means on centroids, clusters split into connected pieces (baselines.hpp)
  belhadj,             ///< fitness nuclei grown by contact area (baselines.hpp)
};
PlanMethod parse_method(const std::string& name);  ///< "blocking-reduction" | "morato" | "belhadj"
const char* method_name(PlanMethod method);

/// Which of the DIGs a plan computes it keeps as records (plan.json's `digs`). A DIG of a large
/// assembly is not sparse enough to print (3,000 bricks: 900,000 entries, 55 MB of JSON), so `automatic`
/// keeps every level's up to `kDigRecordsUpTo` parts and none above.
enum class DigRecords { automatic, none, root, all };
constexpr std::size_t kDigRecordsUpTo = 200;
DigRecords parse_dig_records(const std::string& name);  ///< "auto" | "none" | "root" | "all"

struct PlanOptions {
  PlanMethod method = PlanMethod::blocking_reduction;
  EngineKind engine = EngineKind::voxel;
  VoxelOptions voxel;  ///< resolution (0: default_resolution) and memory budget, voxel engine
  BlockingMeasure measure = BlockingMeasure::shell;
  int directions = 128;     ///< DIG samples per cone
  double f_accept = 0.85;   ///< largest τ_S of a set worth validating
  FitnessWeights weights;
  /// Not in the paper: when adding a neighbour p would raise τ, try p together with one of its own
  /// free neighbours, and accept the pair if it lowers τ (a stack whose middle part is blocked by
  /// the top one grows whole). Off: the paper's rule, one part at a time.
  bool lookahead = false;
  RemovalOptions removal;
  /// plan_assembly, voxel engine: a removal direction the voxels find free is swept again exactly
  /// before it is taken, so that a graze finer than the voxels cannot make a step verify rejects.
  /// Off: the voxels alone decide (what accuracy studies measure).
  bool confirm_exact = true;
  DigRecords record_digs = DigRecords::automatic;
  /// Receives every decision as one line (nuclei, each growth step with τ before and after and
  /// lock changes, each validation with its outcome and blocking part); null: silent.
  std::function<void(const std::string&)> explain;
  /// plan_assembly's stages (contacts, voxels with parts done, planning with parts taken apart)
  /// as they happen; null: silent.
  ProgressSink progress;
};

/// One straight-line removal: `moving` leaves the rest of the subassembly `parent` (its parts less
/// the sets its earlier steps took out: step_reference()). The reference is not stored: over a
/// deep tree the references add up to n² part indices.
struct RemovalStep {
  std::vector<std::size_t> moving;
  std::size_t reference_size = 0;  ///< parts the moving set leaves behind
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< unit
  double distance = 0;                                  ///< model units, to clear the reference's bounds
  bool reoriented = false;                              ///< the subassembly was turned over first
  bool held = false;  ///< the one part left behind is held meanwhile (Removal::held)
  Eigen::Vector3d gravity_before = Eigen::Vector3d::Zero();  ///< its pose before the step
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();         ///< the pose the removal happens in
  int node = -1;    ///< the tree node of the moving set
  int parent = -1;  ///< the tree node it leaves
};

struct TreeNode {
  std::vector<std::size_t> parts;  ///< sorted
  int parent = -1;
  /// The precedence layer (removed sets, in the order of their steps), then the remainder.
  std::vector<int> children;
  int step = -1;           ///< the step that removed this set; −1 for the root and remainders
  bool remainder = false;  ///< what stayed with the base at its parent
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< the pose it is taken apart in
  double tau = 0;          ///< τ_S within its parent when accepted (removed sets)
  /// A leaf: one part.
  bool leaf() const { return parts.size() == 1; }
};

/// A DIG the plan computed: at `node`, with freedom from contacts with `base`; its non-zero
/// entries (blocked part, blocking part, w). Nodes that kept their parent's base reuse its DIG.
struct LevelDigRecord {
  int node = -1;
  std::size_t base = 0;
  std::vector<std::tuple<std::size_t, std::size_t, double>> entries;
};

struct PlanTimings {
  double contacts = 0, engine = 0, dig = 0, identify = 0, validate = 0, total = 0;  ///< seconds
};

struct Plan {
  std::string method = "blocking-reduction";
  EngineKind engine = EngineKind::voxel;
  double resolution = 0;  ///< voxel edge (voxel engine) or shell spacing (exact), model units
  std::vector<TreeNode> nodes;     ///< nodes[0] is the whole assembly
  std::vector<RemovalStep> steps;  ///< in the order they are carried out
  std::vector<LevelDigRecord> digs_per_level;
  PlanTimings timings;
  /// Parts the voxel engine does not see (specks, voxel.hpp), for the user to hear of.
  std::vector<Finding> warnings;
  std::size_t digs = 0, validations = 0;  ///< how many DIGs and removal checks the plan took
  /// removal checks answered by an earlier one: the same set, pose and everything it was stuck on
  std::size_t validations_reused = 0;
  /// plan_assembly with a confirmed voxel engine: how its sweeps were settled (voxels or exact).
  SweepCounts sweeps;
};

/// The nuclei of a subassembly: its non-base parts whose fitness lies above the largest gap in the
/// sorted scores (all of them when the scores are equal), best first.
std::vector<std::size_t> find_nuclei(const Assembly& assembly, const LiaisonGraph& graph,
                                     const std::vector<std::size_t>& parts, std::size_t base,
                                     const FitnessWeights& weights);

/// Plans with the given contacts and engine. Throws Error(infeasible) naming the parts that stay
/// locked when a subassembly cannot be taken apart at all.
Plan plan_blocking_reduction(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                             const PlanOptions& options = {});

/// Finds the contacts, builds the engine and plans; the timings include both.
Plan plan_assembly(const Assembly& assembly, const PlanOptions& options = {});

/// What step `k` of the plan leaves behind: its parent's parts less the sets of the parent's
/// earlier steps and its own, sorted.
std::vector<std::size_t> step_reference(const Plan& plan, std::size_t k);

/// The assembly sequence: the steps reversed, each a join of its moving set onto its reference
/// (leaf-first: a subassembly is complete before it is joined).
std::vector<const RemovalStep*> assembly_sequence(const Plan& plan);

}  // namespace blockplan
