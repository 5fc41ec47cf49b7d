#include "blockplan/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace blockplan {

std::string length_text(double v, const Assembly& assembly) {
  std::ostringstream s;
  s.precision(4);
  s << v << " " << enum_name(assembly.units);
  return s.str();
}

std::string direction_text(const Eigen::Vector3d& v) {
  char buf[96];
  auto clean = [](double x) { return std::abs(x) < 5e-4 ? 0.0 : x; };
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", clean(v.x()), clean(v.y()), clean(v.z()));
  return buf;
}

std::string point_text(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(4);
  auto clean = [](double x) { return std::abs(x) < 1e-9 ? 0.0 : x; };
  s << "(" << clean(p.x()) << ", " << clean(p.y()) << ", " << clean(p.z()) << ")";
  return s.str();
}

std::string common_name_prefix(const std::vector<std::string>& names) {
  if (names.size() < 2) return {};
  std::size_t length = names.front().size();
  for (const std::string& name : names) {
    length = std::min(length, name.size());
    length = static_cast<std::size_t>(
        std::mismatch(name.begin(), name.begin() + static_cast<std::ptrdiff_t>(length), names.front().begin()).first -
        name.begin());
  }
  // cut after the last space, short of a whole name
  for (const std::string& name : names)
    if (length == name.size()) --length;
  const std::size_t space = names.front().rfind(' ', length == 0 ? 0 : length - 1);
  if (length == 0 || space == std::string::npos || space + 1 > length) return {};
  return names.front().substr(0, space + 1);
}

std::string part_names(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown,
                       const char* separator) {
  std::string s;
  for (std::size_t k = 0; k < parts.size() && k < shown; ++k) s += (k ? separator : "") + assembly.parts[parts[k]].name;
  if (parts.size() > shown) s += separator + std::string("… ") + std::to_string(parts.size() - shown) + " more";
  return s;
}

std::string name_set_text(const std::vector<std::string>& names, std::size_t shown) {
  const std::string prefix = common_name_prefix(names);
  std::string s = prefix + "{";
  for (std::size_t k = 0; k < names.size() && k < shown; ++k) s += (k ? ", " : "") + names[k].substr(prefix.size());
  if (names.size() > shown) s += ", … " + std::to_string(names.size() - shown) + " more";
  return s + "}";
}

std::string part_set_text(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown) {
  std::vector<std::string> names;
  for (std::size_t p : parts) names.push_back(assembly.parts[p].name);
  return name_set_text(names, shown);
}

}  // namespace blockplan
