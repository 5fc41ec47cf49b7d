#include "blockplan/text.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace blockplan {

std::string length_text(double v, const Assembly& assembly) {
  std::ostringstream s;
  s.precision(4);
  s << v << " " << units_name(assembly.units);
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

std::string part_names(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown,
                       const char* separator) {
  std::string s;
  for (std::size_t k = 0; k < parts.size() && k < shown; ++k) s += (k ? separator : "") + assembly.parts[parts[k]].name;
  if (parts.size() > shown) s += separator + std::string("… ") + std::to_string(parts.size() - shown) + " more";
  return s;
}

std::string part_set_text(const Assembly& assembly, const std::vector<std::size_t>& parts, std::size_t shown) {
  return "{" + part_names(assembly, parts, shown) + "}";
}

}  // namespace blockplan
