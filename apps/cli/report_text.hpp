// How the CLI shows shared results (vectors, freedom) as text and as JSON.
#pragma once

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "blockplan/freedom.hpp"

namespace blockplan::cli {

inline nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

inline nlohmann::json freedom_json(const Freedom& f) {
  nlohmann::json j{{"type", enum_name(f.type)}, {"dof", f.dof()}};
  if (f.type != FreedomType::locked) j["axis"] = vec(f.axis);
  if (f.type == FreedomType::cone) j["solid_angle_sr"] = f.solid_angle;
  if (f.type == FreedomType::fan) j["arc_deg"] = f.arc_angle * 180 / M_PI;
  return j;
}

inline std::string freedom_text(const Freedom& f) {
  char buf[160];
  switch (f.type) {
    case FreedomType::locked:
      return "locked (0 DOF)";
    case FreedomType::ray:
      std::snprintf(buf, sizeof buf, "ray (1 DOF) along (%.3g, %.3g, %.3g)", f.axis.x(), f.axis.y(), f.axis.z());
      return buf;
    case FreedomType::line:
      std::snprintf(buf, sizeof buf, "line (1 DOF) along ±(%.3g, %.3g, %.3g)", f.axis.x(), f.axis.y(), f.axis.z());
      return buf;
    case FreedomType::fan:
      std::snprintf(buf, sizeof buf, "fan (2 DOF) of %.0f° in the plane ⊥ (%.3g, %.3g, %.3g)", f.arc_angle * 180 / M_PI,
                    f.plane_normal.x() + 0.0, f.plane_normal.y() + 0.0, f.plane_normal.z() + 0.0);
      return buf;
    case FreedomType::cone:
      std::snprintf(buf, sizeof buf, "cone (3 DOF) of %.4g sr about (%.3g, %.3g, %.3g)", f.solid_angle, f.axis.x(),
                    f.axis.y(), f.axis.z());
      return buf;
  }
  return "";
}

}  // namespace blockplan::cli
