// Internal: validate_assembly over the parts whose meshes could be read (`loaded`, one flag per
// part); load_assembly records the others' read failures as faults first. `groups` are the rigid
// groups to join: LoadOptions::rigid, and an assembly.json's own.
#pragma once

#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

void validate_parts(Assembly& assembly, const LoadOptions& options, std::vector<char> loaded,
                    std::vector<RigidGroup> groups);

}  // namespace blockplan
