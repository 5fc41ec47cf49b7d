// Internal: rigid groups (rigid_group.hpp) resolved against an assembly's parts and joined into one
// part each. validate_parts resolves them before the overlap check (a group's own parts may overlap
// as they like: they are one part) and joins them once every part has passed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"
#include "blockplan/rigid_group.hpp"

namespace blockplan::detail {

/// Each part's group, an index into `groups` (-1: in none), the parts called `names` in order. A group given twice with
/// the same name and the same parts (by an assembly.json and again by the plan made from it) counts once: the repeat is
/// dropped from `groups`. Throws Error naming the group's origin (usage for `--rigid`, input for a file) where a member
/// names no part, a group holds fewer than two parts, a part is in two groups, two groups share a name, or a group is
/// named like a part it does not hold.
std::vector<int> resolve_rigid_groups(const std::vector<std::string>& names, std::vector<RigidGroup>& groups);

/// Replaces the parts of each group by one part named by the group: their meshes side by side (each
/// closed, so the union is too; inside rules count winding, so members that overlap are simply
/// inside), their summed mass properties, `members` their names. It takes the place of its first
/// part. Joints between a group and one other part keep the largest; STEP tree nodes follow their
/// parts.
void join_rigid_groups(Assembly& assembly, const std::vector<RigidGroup>& groups, const std::vector<int>& group_of);

/// A "rigid" list as assembly.json and plan.json hold it, [{"name": "...", "parts": ["name or
/// pattern", ...]}, ...], each group's origin `origin`; Error(input) naming `label` (the list's place,
/// "assembly.rigid") and the item where it is malformed. Unknown keys starting with '_' are the user's.
std::vector<RigidGroup> parse_rigid_groups(const nlohmann::json& list, const std::string& origin,
                                           const std::string& label);

/// The "rigid" list of an assembly.json written for parts called `names` (`init`): each group's
/// members resolved to those names (patterns expanded), refused as resolve_rigid_groups refuses.
nlohmann::ordered_json rigid_groups_json(const std::vector<std::string>& names, std::vector<RigidGroup> groups);

}  // namespace blockplan::detail
