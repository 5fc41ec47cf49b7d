#include "blockplan/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/file_write.hpp"
#include "blockplan/pipeline.hpp"
#include "blockplan/report.hpp"
#include "blockplan/text.hpp"
#include "blockplan/verify.hpp"
#include "blockplan/voxel.hpp"
#include "elapsed.hpp"

namespace blockplan {
namespace {

using detail::Clock;
using detail::since;

/// Passes every question on to an engine and keeps the sweeps it was asked, so that the exact
/// engine can be asked the same ones.
class RecordingEngine final : public GeometryEngine {
 public:
  explicit RecordingEngine(const GeometryEngine& inner) : inner_(inner) {}
  EngineKind kind() const override { return inner_.kind(); }
  double resolution() const override { return inner_.resolution(); }
  void trace(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t,
             std::vector<RaySegment>& out) const override {
    inner_.trace(o, d, t, out);
  }
  SweepHit sweep(const SweepRequest& request) const override {
    const SweepHit hit = inner_.sweep(request);
    std::lock_guard<std::mutex> lock(mutex_);
    sweeps_.push_back({request, hit});
    return hit;
  }
  std::vector<std::pair<SweepRequest, SweepHit>> sweeps() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return sweeps_;
  }

 private:
  const GeometryEngine& inner_;
  mutable std::mutex mutex_;
  mutable std::vector<std::pair<SweepRequest, SweepHit>> sweeps_;
};

bool same_steps(const Plan& a, const Plan& b) {
  if (a.steps.size() != b.steps.size()) return false;
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    std::vector<std::size_t> ma = a.steps[k].moving, mb = b.steps[k].moving;
    std::sort(ma.begin(), ma.end());
    std::sort(mb.begin(), mb.end());
    if (ma != mb || (a.steps[k].direction - b.steps[k].direction).norm() > 1e-6) return false;
  }
  return true;
}

/// Each node of the plan's tree by its parts (unique within a tree: siblings are disjoint, and a
/// child has fewer parts than its parent): whether it is a remainder, and its children's parts,
/// sorted, so that the order of the removals within a layer does not count.
using TreeByParts = std::map<std::vector<std::size_t>, std::pair<bool, std::vector<std::vector<std::size_t>>>>;

TreeByParts tree_by_parts(const Plan& plan) {
  TreeByParts out;
  for (const TreeNode& node : plan.nodes) {
    std::vector<std::vector<std::size_t>> children;
    for (int c : node.children) children.push_back(plan.nodes[static_cast<std::size_t>(c)].parts);
    std::sort(children.begin(), children.end());
    out[node.parts] = {node.remainder, std::move(children)};
  }
  return out;
}

bool same_tree(const Plan& a, const Plan& b) { return tree_by_parts(a) == tree_by_parts(b); }

/// The outcome of a run whose voxelising was refused: the part that vanished, or the budget.
std::string refused_outcome(const Error& e, const Assembly& a, double resolution, std::size_t budget) {
  if (e.category() == ErrorCategory::input && !e.part().empty()) return "vanished: " + e.part();
  const std::size_t bytes = estimate_voxels(a, resolution).bytes;
  if (e.category() == ErrorCategory::limit && bytes > (budget ? budget : default_memory_budget()))
    return "over budget: " + bytes_text(static_cast<double>(bytes));
  return std::string(category_name(e.category())) + ": " + e.message();
}

/// The outcome of a voxel-only plan that ended at parts it could not separate.
std::string infeasible_outcome(const StuckError& e, const Assembly& a) {
  std::string out = "infeasible: ";
  for (std::size_t k = 0; k < e.cores().size(); ++k) out += (k ? "; " : "") + part_set_text(a, e.cores()[k].parts);
  return out;
}

/// The sweeps an exact plan made, each answered again by the voxel engine alone (StudyRow's
/// exact_sweeps, false_blocked, false_free and the worst of each).
void compare_with_voxels(const Assembly& a, const std::vector<std::pair<SweepRequest, SweepHit>>& exact_sweeps,
                         const GeometryEngine& voxels, StudyRow& row) {
  row.exact_sweeps = exact_sweeps.size();
  double nearest_blocked = std::numeric_limits<double>::infinity(), nearest_free = nearest_blocked;
  for (const auto& [request, exact] : exact_sweeps) {
    const SweepHit voxel = voxels.sweep(request);
    if (voxel.free() == exact.free()) continue;
    const std::string what = part_set_text(a, request.moving) + " along " + direction_text(request.direction) + ": ";
    if (!voxel.free()) {
      ++row.false_blocked;
      if (voxel.distance < nearest_blocked)
        nearest_blocked = voxel.distance,
        row.worst_false_blocked = what + "the voxels meet " + a.parts[static_cast<std::size_t>(voxel.part)].name +
                                  " after " + length_text(voxel.distance, a) + ", the exact engine finds it free";
    } else {
      ++row.false_free;
      if (exact.distance < nearest_free)
        nearest_free = exact.distance,
        row.worst_false_free = what + "the exact engine meets " + a.parts[static_cast<std::size_t>(exact.part)].name +
                               " after " + length_text(exact.distance, a) + ", the voxels find it free";
    }
  }
}

/// Plans with the confirmed engine (voxels, the uncertain answers settled exactly) and counts what
/// it settled (StudyRow's settled_exactly, overturned).
void count_settled(const Assembly& a, const LiaisonGraph& graph, const GeometryEngine& voxels,
                   const GeometryEngine& exact, const PlanOptions& options, StudyRow& row) {
  SweepTally tally;
  const auto confirmed = make_confirmed_engine(voxels, exact, &tally);
  try {
    plan_blocking_reduction(a, graph, *confirmed, options);
  } catch (const StuckError&) {
    // the sweeps made until then are counted as well
  }
  const SweepCounts c = tally.counts();
  row.settled_exactly =
      c.free_confirmed + c.free_overturned + c.blocked_confirmed + c.blocked_overturned + c.exact_at_once;
  row.overturned = c.free_overturned + c.blocked_overturned;
}

}  // namespace

std::string study_csv_header() {
  return "resolution,outcome,voxels,memory_bytes,voxelize_s,dig_s,plan_s,mean_abs_dw,max_abs_dw,removal_agreement,"
         "plan_equal,tree_equal,plan_valid,sweeps,slender,exact_sweeps,false_blocked,false_free,settled_exactly,"
         "overturned,worst_false_blocked,worst_false_free,assembly,run";
}

std::string study_csv_line(const StudyRow& r) {
  std::ostringstream s;
  s.precision(9);
  s << r.resolution << "," << csv_field(r.outcome) << "," << r.voxels << "," << r.memory_bytes << "," << r.voxelize_s
    << "," << r.dig_s << "," << r.plan_s << "," << r.mean_abs_dw << "," << r.max_abs_dw << "," << r.removal_agreement
    << "," << (r.plan_equal ? "true" : "false") << "," << (r.tree_equal ? "true" : "false") << ","
    << (r.plan_valid ? "true" : "false") << "," << r.sweeps << "," << r.slender << "," << r.exact_sweeps << ","
    << r.false_blocked << "," << r.false_free << "," << r.settled_exactly << "," << r.overturned << ","
    << csv_field(r.worst_false_blocked) << "," << csv_field(r.worst_false_free) << "," << csv_field(r.assembly) << ","
    << r.run;
  return s.str();
}

std::string study_json_line(const StudyRow& r) {
  return nlohmann::json{{"run", r.run},
                        {"assembly", r.assembly},
                        {"resolution", r.resolution},
                        {"outcome", r.outcome},
                        {"voxels", r.voxels},
                        {"memory_bytes", r.memory_bytes},
                        {"voxelize_s", r.voxelize_s},
                        {"dig_s", r.dig_s},
                        {"plan_s", r.plan_s},
                        {"mean_abs_dw", r.mean_abs_dw},
                        {"max_abs_dw", r.max_abs_dw},
                        {"removal_agreement", r.removal_agreement},
                        {"sweeps", r.sweeps},
                        {"slender", r.slender},
                        {"plan_equal", r.plan_equal},
                        {"tree_equal", r.tree_equal},
                        {"plan_valid", r.plan_valid},
                        {"exact_sweeps", r.exact_sweeps},
                        {"false_blocked", r.false_blocked},
                        {"false_free", r.false_free},
                        {"worst_false_blocked", r.worst_false_blocked},
                        {"worst_false_free", r.worst_false_free},
                        {"settled_exactly", r.settled_exactly},
                        {"overturned", r.overturned}}
      .dump();
}

StudyRow study_row_from_json(const std::string& line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
    StudyRow r;
    r.run = j.at("run").get<int>();
    r.assembly = j.at("assembly").get<std::string>();
    r.resolution = j.at("resolution").get<double>();
    r.outcome = j.value("outcome", std::string("ok"));  // lines written before the column: every run planned
    r.voxels = j.at("voxels").get<std::size_t>();
    r.memory_bytes = j.at("memory_bytes").get<std::size_t>();
    r.voxelize_s = j.at("voxelize_s").get<double>();
    r.dig_s = j.at("dig_s").get<double>();
    r.plan_s = j.at("plan_s").get<double>();
    r.mean_abs_dw = j.at("mean_abs_dw").get<double>();
    r.max_abs_dw = j.at("max_abs_dw").get<double>();
    r.removal_agreement = j.at("removal_agreement").get<double>();
    r.sweeps = j.at("sweeps").get<std::size_t>();
    r.slender = j.value("slender", std::size_t{0});  // lines written before the column: none counted
    r.plan_equal = j.at("plan_equal").get<bool>();
    r.tree_equal = j.at("tree_equal").get<bool>();
    r.plan_valid = j.at("plan_valid").get<bool>();
    // lines written before these columns: nothing measured
    r.exact_sweeps = j.value("exact_sweeps", std::size_t{0});
    r.false_blocked = j.value("false_blocked", std::size_t{0});
    r.false_free = j.value("false_free", std::size_t{0});
    r.worst_false_blocked = j.value("worst_false_blocked", std::string());
    r.worst_false_free = j.value("worst_false_free", std::string());
    r.settled_exactly = j.value("settled_exactly", std::size_t{0});
    r.overturned = j.value("overturned", std::size_t{0});
    return r;
  } catch (const nlohmann::json::exception& e) {
    BP_FAIL(input, "not a study result line: " << e.what());
  }
}

namespace {

/// The voxel DIG against the exact one, same cones (base contacts), same directions, same shells:
/// |Δw| over the entries either engine has (every other one is 0 on both), merged row by row.
void compare_digs(const Assembly& a, const LiaisonGraph& graph, const GeometryEngine& voxels,
                  const GeometryEngine& exact, const PlanOptions& options, double resolution, StudyRow& row) {
  DigOptions d;
  d.measure = options.measure;
  d.directions = options.directions;
  d.step = resolution;
  d.base_only = true;
  const auto t = Clock::now();
  const Dig dv = compute_dig(a, graph, voxels, d);
  row.dig_s = since(t);
  const Dig de = compute_dig(a, graph, exact, d);
  double sum = 0, largest = 0;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const auto &rv = dv.rows[i], &re = de.rows[i];
    std::size_t x = 0, y = 0;
    while (x < rv.size() || y < re.size()) {
      double w;
      if (y == re.size() || (x < rv.size() && rv[x].part < re[y].part)) w = rv[x++].w;
      else if (x == rv.size() || re[y].part < rv[x].part) w = re[y++].w;
      else w = std::abs(rv[x++].w - re[y++].w);
      sum += w;
      largest = std::max(largest, w);
    }
  }
  const auto n = static_cast<double>(a.parts.size());
  row.mean_abs_dw = n > 1 ? sum / (n * (n - 1)) : 0;
  row.max_abs_dw = largest;
}

/// The voxel-only plan (none if it met parts it could not separate: the row's outcome says so),
/// with every sweep it asked for put to the exact engine too.
std::optional<Plan> voxel_plan(const Assembly& a, const LiaisonGraph& graph, const GeometryEngine& voxels,
                               const GeometryEngine& exact, const PlanOptions& options, StudyRow& row) {
  const RecordingEngine recording(voxels);
  const auto t = Clock::now();
  std::optional<Plan> plan;
  try {
    plan = plan_blocking_reduction(a, graph, recording, options);
  } catch (const StuckError& e) {
    row.outcome = infeasible_outcome(e, a);  // the sweeps it made until then still compare
  }
  row.plan_s = since(t);
  const auto sweeps = recording.sweeps();
  std::size_t agree = 0;
  for (const auto& [request, hit] : sweeps) agree += exact.sweep(request).free() == hit.free() ? 1 : 0;
  row.sweeps = sweeps.size();
  row.removal_agreement = sweeps.empty() ? 1.0 : static_cast<double>(agree) / static_cast<double>(sweeps.size());
  return plan;
}

/// The exact engine's plan (none if it finds none either), every sweep it made put to the voxels
/// alone.
std::optional<Plan> exact_plan(const Assembly& a, const LiaisonGraph& graph, const GeometryEngine& voxels,
                               const GeometryEngine& exact, const PlanOptions& options, StudyRow& row) {
  const RecordingEngine recording(exact);
  std::optional<Plan> plan;
  try {
    plan = plan_blocking_reduction(a, graph, recording, options);
  } catch (const StuckError&) {
    // its sweeps until then still compare
  }
  compare_with_voxels(a, recording.sweeps(), voxels, row);
  return plan;
}

}  // namespace

StudyRow run_study(const Assembly& a, const LiaisonGraph& graph, double resolution, const PlanOptions& options,
                   int run_index) {
  StudyRow row;
  row.run = run_index;
  row.assembly = a.name;
  row.resolution = resolution;
  const auto t = Clock::now();
  VoxelOptions vo;
  vo.resolution = resolution;
  vo.memory_budget = options.memory_budget;
  EngineSetup voxel;
  try {
    voxel = make_engine(a, EngineKind::voxel, vo);
  } catch (const Error& e) {
    if (e.category() != ErrorCategory::input && e.category() != ErrorCategory::limit) throw;
    row.outcome = refused_outcome(e, a, resolution, options.memory_budget);
    return row;
  }
  row.voxelize_s = since(t);
  row.voxels = voxel.scene->voxel_count();
  row.memory_bytes = voxel.scene->memory_bytes();
  row.slender = voxel.scene->slender_count();
  const auto exact = make_exact_engine(a);
  compare_digs(a, graph, *voxel.engine, *exact, options, resolution, row);
  const std::optional<Plan> vp = voxel_plan(a, graph, *voxel.engine, *exact, options, row);
  const std::optional<Plan> ep = exact_plan(a, graph, *voxel.engine, *exact, options, row);
  count_settled(a, graph, *voxel.engine, *exact, options, row);  // the plan `plan` makes
  if (!vp) return row;
  row.plan_valid = verify_plan(a, graph, *exact, plan_steps(a, *vp)).valid;
  if (!ep) return row;
  row.plan_equal = same_steps(*vp, *ep);
  row.tree_equal = same_tree(*vp, *ep);
  return row;
}

}  // namespace blockplan
