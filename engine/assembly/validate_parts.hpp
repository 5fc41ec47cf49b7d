// Internal: validate_assembly over the parts whose meshes could be read (`loaded`, one flag per
// part); load_assembly records the others' read failures as faults first. `groups` are the rigid
// groups to join: LoadOptions::rigid, and an assembly.json's own. `copy_of` (empty, or one entry
// per part): the first part read from the same mesh file and turned the same way (itself if none
// comes before it), whose repair, moved, is the part's (or whose refusal); a copy's own mesh is
// not read.
#pragma once

#include <cstddef>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

void validate_parts(Assembly& assembly, const LoadOptions& options, std::vector<char> loaded,
                    std::vector<RigidGroup> groups, const std::vector<std::size_t>& copy_of = {});

}  // namespace blockplan
