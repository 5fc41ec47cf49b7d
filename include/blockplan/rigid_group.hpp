// Rigid groups: parts the user joins into one unit, planned, swept and drawn as a single part. For
// what must not or cannot be taken apart by straight-line removals: a weldment exported as its
// pieces, a bought-in sub-assembly, parts that only come apart by bending them (the rc-car's bowed
// bumper bars through their supports).
#pragma once

#include <string>
#include <vector>

namespace blockplan {

struct RigidGroup {
  std::string name;  ///< the unit's part name in plans, trees and messages
  /// Part names, or glob patterns (`*`, `?`, `[abc]`, as fnmatch(3) without flags) naming several;
  /// each must name at least one part.
  std::vector<std::string> members;
  /// Where the group was given, for messages: an assembly.json, a plan.json, or "--rigid".
  std::string origin;
};

/// `NAME=MEMBER,MEMBER,...` as `--rigid` takes it (a name holding a comma is matched by `?`);
/// Error(usage) when there is no `=`, no name or no member.
RigidGroup parse_rigid_group(const std::string& text);

}  // namespace blockplan
