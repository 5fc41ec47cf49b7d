#include "blockplan/verify.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

#include "blockplan/error.hpp"
#include "blockplan/stability.hpp"

namespace blockplan {
namespace {

struct Subassembly {
  std::vector<std::size_t> parts;          ///< sorted
  std::optional<Eigen::Vector3d> gravity;  ///< its pose; none: just put down, any pose it stands in
};

Verdict invalid(int step, const std::string& reason, int checked) { return {false, step, reason, checked}; }

}  // namespace

Verdict verify_plan(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& exact,
                    const std::vector<PlanStep>& steps, const RemovalOptions& options) {
  const std::size_t n = assembly.parts.size();
  const double tol = options.tolerance > 0 ? options.tolerance : graph.distance_tolerance;
  std::vector<Subassembly> subs(1);
  for (std::size_t p = 0; p < n; ++p) subs[0].parts.push_back(p);
  // the assembly as given, if it stands so; otherwise it was put down in some pose first
  if (check_standing(assembly, graph, subs[0].parts, assembly.gravity,
                     floor_height(assembly, subs[0].parts, assembly.gravity), tol)
          .stable)
    subs[0].gravity = assembly.gravity;
  std::vector<std::size_t> sub_of(n, 0);
  RemovalOptions replay = options;
  replay.reorient = false;  // a turn must be in the plan, not found here
  replay.check_stability = true;

  for (std::size_t k = 0; k < steps.size(); ++k) {
    const PlanStep& step = steps[k];
    const int at = static_cast<int>(k);
    RemovalRequest q;
    for (const std::string& name : step.moving) {
      const int p = assembly.find_part(name);
      BP_CHECK(p >= 0, input,
               "step " << k << " moves part '" << name << "', which " << assembly.name << " does not have: the plan is not for this assembly");
      if (std::find(q.moving.begin(), q.moving.end(), static_cast<std::size_t>(p)) != q.moving.end())
        return invalid(at, "step " + std::to_string(k) + " names part '" + name + "' twice", at);
      q.moving.push_back(static_cast<std::size_t>(p));
    }
    const std::size_t s = sub_of[q.moving.front()];
    for (std::size_t p : q.moving)
      if (sub_of[p] != s)
        return invalid(at, "step " + std::to_string(k) + " moves parts of two separate subassemblies ('" +
                               assembly.parts[q.moving.front()].name + "' and '" + assembly.parts[p].name + "')",
                       at);
    std::vector<std::size_t> moving_sorted = q.moving;
    std::sort(moving_sorted.begin(), moving_sorted.end());
    for (std::size_t p : subs[s].parts)
      if (!std::binary_search(moving_sorted.begin(), moving_sorted.end(), p)) q.reference.push_back(p);
    if (q.reference.empty())
      return invalid(at, "step " + std::to_string(k) + " moves a whole subassembly away from nothing", at);
    if (subs[s].gravity && (step.gravity - *subs[s].gravity).norm() > 1e-6 && !step.reoriented)
      return invalid(at, "step " + std::to_string(k) + " changes the subassembly's pose without declaring a reorientation",
                     at);
    q.gravity = step.gravity;
    q.direction = step.direction;
    const Removal r = check_removal(assembly, graph, exact, q, replay);
    if (!r.removable()) return invalid(at, "step " + std::to_string(k) + ": " + describe(assembly, q, r), at);

    // the rest keeps the step's pose; the removed set is put down anew
    Subassembly moved{moving_sorted, std::nullopt};
    subs[s].parts = q.reference;
    subs[s].gravity = step.gravity;
    subs.push_back(std::move(moved));
    for (std::size_t p : moving_sorted) sub_of[p] = subs.size() - 1;
  }
  for (const Subassembly& sub : subs)
    if (sub.parts.size() > 1) {
      std::ostringstream s;
      s << "the plan is incomplete: {";
      for (std::size_t k = 0; k < sub.parts.size() && k < 6; ++k) s << (k ? ", " : "") << assembly.parts[sub.parts[k]].name;
      s << (sub.parts.size() > 6 ? ", …" : "") << "} is never taken apart";
      return invalid(static_cast<int>(steps.size()), s.str(), static_cast<int>(steps.size()));
    }
  return {true, -1, "", static_cast<int>(steps.size())};
}

}  // namespace blockplan
