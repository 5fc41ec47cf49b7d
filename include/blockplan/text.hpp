// How numbers, directions and part sets read in messages, plans and reports: one way everywhere.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "blockplan/assembly.hpp"

namespace blockplan {

/// A direction or gravity vector as people read it: "(0, 0, 1)", three significant digits, components
/// below 5e-4 shown as 0.
std::string direction_text(const Eigen::Vector3d& v);
/// A point in model units: "(12.5, 0, -3.25)", four significant digits, rounding dust (below 1e-9)
/// shown as 0.
std::string point_text(const Eigen::Vector3d& p);
/// "12.5 mm": a length in model units with the assembly's unit, four significant digits.
std::string length_text(double v, const Assembly& assembly);
/// The longest prefix up to and including a space that every one of two or more `names` shares
/// ("PumpAssembly - " for "PumpAssembly - Screw1-1" and "PumpAssembly - Screw2-1"), and that leaves
/// each of them a name; empty when there is none.
std::string common_name_prefix(const std::vector<std::string>& names);
/// The first `shown` names of `parts`, then "… k more".
std::string part_names(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown = 6,
                       const char* separator = ", ");
/// The same in braces, as a set: "{a, b, … 3 more}"; a prefix common to them all printed once, before
/// the braces: "PumpAssembly - {Screw1-1, Screw2-1}".
std::string part_set_text(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown = 6);
/// The same for names.
std::string name_set_text(const std::vector<std::string>& names, std::size_t shown = 6);

}  // namespace blockplan
