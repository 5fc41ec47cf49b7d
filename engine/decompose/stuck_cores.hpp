// Stuck cores: what the planner hands a human when a subassembly does not come apart. A node that no
// stage splits (layer.hpp: candidate sets, single parts, blocking-graph groups, every stable pose,
// held steps) holds at least one set of parts that nothing separates once the rest has left. The
// smallest such sets are found with the planner's own stages as the test, so a core is stuck by
// exactly the rules that would plan it.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/contact.hpp"
#include "blockplan/removal.hpp"

namespace blockplan::detail {

/// Whether `parts`, standing alone in the stuck node's pose, is stuck: no stage splits it.
using StuckTest = std::function<bool(const std::vector<std::size_t>& parts)>;

/// The units to join for `node` (sorted parts, stuck). Each touching pair of its parts that is
/// stuck alone is a minimal core (its proper subsets are single parts); pairs that share a part
/// are one unit, since a part can be in one unit only. Where no pair is stuck, the one unit is
/// the node less each part whose absence leaves it stuck, tried one at a time in the node's order:
/// removing any one part of the result unsticks it. Units come sorted, in order of their first part;
/// none when `node` is not stuck after all.
std::vector<std::vector<std::size_t>> stuck_units(const std::vector<std::size_t>& node, const LiaisonGraph& graph,
                                                  const StuckTest& stuck);

/// Why `unit` stays together, from each of its parts leaving the rest of it (`verdicts[k]` for
/// `unit[k]`): sets StuckCore::why and returns the evidence, a few words naming the parts.
std::string stuck_evidence(const Assembly& assembly, const std::vector<std::size_t>& unit,
                           const std::vector<Removal>& verdicts, std::string& why);

/// The name a unit of `parts` is planned under: the name its parts share as a prefix (a CAD
/// sub-assembly's: "TXT-1 - Chassis-1 Pare-chocs avant-1"), else their names joined by '+' (up to
/// three short ones), else the first and a count; never a name in `taken` (the assembly's other
/// parts, earlier units).
std::string unit_name(const Assembly& assembly, const std::vector<std::size_t>& parts,
                      const std::vector<std::string>& taken);

/// The names `parts` were loaded under: a rigid group's members in its place.
std::vector<std::string> loaded_names(const Assembly& assembly, const std::vector<std::size_t>& parts);

/// The `--rigid 'NAME=MEMBERS'` option that joins `members` (loaded names) on loading, quoted for a
/// POSIX shell: their common prefix as a pattern where it matches them and none of `all` else.
std::string rigid_option_text(const std::string& name, const std::vector<std::string>& members,
                              const std::vector<std::string>& all);

/// "<parts>: <evidence>" in under 200 characters: fewer part names shown until it fits.
std::string stuck_line(const std::vector<std::string>& parts, const std::string& evidence);
std::string stuck_line(const Assembly& assembly, const std::vector<std::size_t>& parts, const std::string& evidence);
constexpr std::size_t kStuckLineLength = 176;  ///< with "blockplan: infeasible: " still under 200

}  // namespace blockplan::detail
