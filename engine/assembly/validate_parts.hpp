// Internal: validate_assembly over the parts whose meshes could be read (`loaded`, one flag per
// part); load_assembly records the others' read failures as faults first.
#pragma once

#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

void validate_parts(Assembly& assembly, const LoadOptions& options, std::vector<char> loaded);

}  // namespace blockplan
