#include <fnmatch.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "blockplan/error.hpp"
#include "rigid_join.hpp"

namespace blockplan {

RigidGroup parse_rigid_group(const std::string& text) {
  const auto equals = text.find('=');
  BP_CHECK(equals != std::string::npos, usage,
           "--rigid takes NAME=PART,PART,... (the group's name, then its parts or patterns), not '" << text << "'");
  RigidGroup group;
  group.name = text.substr(0, equals);
  group.origin = "--rigid";
  BP_CHECK(!group.name.empty(), usage, "--rigid '" << text << "': the group has no name before '='");
  std::string rest = text.substr(equals + 1);
  for (std::size_t begin = 0;;) {
    const auto comma = rest.find(',', begin);
    const std::string member = rest.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    BP_CHECK(!member.empty(), usage, "--rigid '" << text << "': an empty part name");
    group.members.push_back(member);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return group;
}

namespace detail {
namespace {

bool is_pattern(const std::string& member) { return member.find_first_of("*?[") != std::string::npos; }

/// The group's error: a usage error for the command line, an input error naming the file otherwise.
[[noreturn]] void refuse(const RigidGroup& group, const std::string& message) {
  const std::string text = "rigid group '" + group.name + "': " + message;
  if (group.origin == "--rigid") throw Error(ErrorCategory::usage, "--rigid: " + text);
  throw Error(ErrorCategory::input, text, group.origin);
}

/// The index of the first part called `name`, or -1.
int index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::vector<std::size_t> parts_of(const std::vector<std::string>& names, const RigidGroup& group) {
  std::vector<std::size_t> parts;
  for (const std::string& member : group.members) {
    const std::size_t before = parts.size();
    if (is_pattern(member)) {
      for (std::size_t p = 0; p < names.size(); ++p)
        if (fnmatch(member.c_str(), names[p].c_str(), 0) == 0) parts.push_back(p);
    } else if (const int p = index_of(names, member); p >= 0) {
      parts.push_back(static_cast<std::size_t>(p));
    }
    if (parts.size() == before)
      refuse(group, (is_pattern(member) ? "no part matches '" : "no part is called '") + member + "'");
  }
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  if (parts.size() < 2)
    refuse(group, "it holds one part only ('" + names[parts.front()] + "'); a group joins two or more");
  return parts;
}

}  // namespace

std::vector<int> resolve_rigid_groups(const std::vector<std::string>& names, std::vector<RigidGroup>& groups) {
  std::vector<int> group_of(names.size(), -1);
  std::vector<RigidGroup> kept;
  std::vector<std::vector<std::size_t>> kept_parts;
  for (const RigidGroup& group : groups) {
    const std::vector<std::size_t> parts = parts_of(names, group);
    const auto same_name =
        std::find_if(kept.begin(), kept.end(), [&](const RigidGroup& g) { return g.name == group.name; });
    if (same_name != kept.end()) {
      if (kept_parts[static_cast<std::size_t>(same_name - kept.begin())] == parts) continue;  // said twice
      refuse(group, "a group of that name, with other parts, is also given by " + same_name->origin);
    }
    const int named_like = index_of(names, group.name);
    if (named_like >= 0 && !std::binary_search(parts.begin(), parts.end(), static_cast<std::size_t>(named_like)))
      refuse(group, "it is named like a part it does not hold");
    for (std::size_t p : parts)
      if (group_of[p] >= 0)
        refuse(group, "part '" + names[p] + "' is also in rigid group '" +
                          kept[static_cast<std::size_t>(group_of[p])].name + "'");
    for (std::size_t p : parts) group_of[p] = static_cast<int>(kept.size());
    kept.push_back(group);
    kept_parts.push_back(parts);
  }
  groups = std::move(kept);
  return group_of;
}

void join_rigid_groups(Assembly& assembly, const std::vector<RigidGroup>& groups, const std::vector<int>& group_of) {
  if (groups.empty()) return;
  const std::size_t n = assembly.parts.size();
  // the joined part sits where its group's first part was
  std::vector<std::size_t> new_index(n);
  std::vector<std::ptrdiff_t> place_of_group(groups.size(), -1);
  std::vector<Part> parts;
  for (std::size_t p = 0; p < n; ++p) {
    Part& part = assembly.parts[p];
    const int g = group_of[p];
    if (g < 0) {
      new_index[p] = parts.size();
      parts.push_back(std::move(part));
      continue;
    }
    std::ptrdiff_t& place = place_of_group[static_cast<std::size_t>(g)];
    if (place < 0) {
      place = static_cast<std::ptrdiff_t>(parts.size());
      Part joined;
      joined.name = groups[static_cast<std::size_t>(g)].name;
      parts.push_back(std::move(joined));
    }
    Part& joined = parts[static_cast<std::size_t>(place)];
    new_index[p] = static_cast<std::size_t>(place);
    append(joined.mesh, part.mesh);
    joined.repair.shells += part.repair.shells;
    if (part.members.empty()) joined.members.push_back(part.name);
    else joined.members.insert(joined.members.end(), part.members.begin(), part.members.end());
  }
  for (std::ptrdiff_t place : place_of_group) {
    Part& joined = parts[static_cast<std::size_t>(place)];
    joined.mass = mass_properties(joined.mesh);
  }
  assembly.parts = std::move(parts);

  // a joint between a group and another part: the largest of its parts' joints with it
  std::map<std::pair<std::size_t, std::size_t>, Joint> joints;
  for (Joint joint : assembly.joints) {
    const std::size_t a = new_index[joint.a], b = new_index[joint.b];
    if (a == b) continue;  // within a group: one part now
    // the pair's order turned: the planar normal runs from part a into part b
    if (a > b && joint.kind == JointKind::planar) joint.axis = -joint.axis;
    joint.a = std::min(a, b);
    joint.b = std::max(a, b);
    const auto [it, fresh] = joints.emplace(std::make_pair(joint.a, joint.b), joint);
    if (!fresh && joint.volume > it->second.volume) it->second = joint;
  }
  assembly.joints.clear();
  for (auto& [pair, joint] : joints) assembly.joints.push_back(joint);
  for (StepNode& node : assembly.step_tree)
    if (node.part >= 0) node.part = static_cast<int>(new_index[static_cast<std::size_t>(node.part)]);
}

nlohmann::ordered_json rigid_groups_json(const std::vector<std::string>& names, std::vector<RigidGroup> groups) {
  const std::vector<int> group_of = resolve_rigid_groups(names, groups);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    nlohmann::ordered_json members = nlohmann::ordered_json::array();
    for (std::size_t p = 0; p < names.size(); ++p)
      if (group_of[p] == static_cast<int>(g)) members.push_back(names[p]);
    list.push_back({{"name", groups[g].name}, {"parts", members}});
  }
  return list;
}

}  // namespace detail

Assembly join_parts(const Assembly& assembly, const std::vector<std::vector<std::size_t>>& units,
                    const std::vector<std::string>& names) {
  Assembly joined = assembly;
  std::vector<RigidGroup> groups;
  std::vector<int> group_of(assembly.parts.size(), -1);
  for (std::size_t u = 0; u < units.size(); ++u) {
    BP_CHECK(units[u].size() >= 2, internal, "a joined unit of " << units[u].size() << " part");
    RigidGroup group;
    group.name = names[u];
    group.origin = "the planner";
    for (std::size_t p : units[u]) {
      BP_CHECK(p < assembly.parts.size() && group_of[p] < 0, internal, "part " << p << " in two joined units");
      group_of[p] = static_cast<int>(u);
      group.members.push_back(assembly.parts[p].name);
    }
    groups.push_back(std::move(group));
  }
  detail::join_rigid_groups(joined, groups, group_of);
  return joined;
}

}  // namespace blockplan
