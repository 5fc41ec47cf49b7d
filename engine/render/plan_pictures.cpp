#include "blockplan/plan_pictures.hpp"

#include <algorithm>
#include <cstdio>

#include "blockplan/error.hpp"
#include "blockplan/freedom.hpp"
#include "blockplan/subassembly_splits.hpp"

namespace blockplan {
namespace {

/// A view direction that is not along `up`.
Eigen::Vector3d view_for(const Eigen::Vector3d& up) {
  Eigen::Vector3d view(1.0, -1.4, 0.9);
  if (std::abs(view.normalized().dot(up.normalized())) > 0.95) view = Eigen::Vector3d(1.0, 0.3, -1.4);
  return view;
}

double part_radius(const Part& p) { return std::max(1e-9, p.mass.bounds.diagonal().norm() / 2); }

}  // namespace

Picture assembly_picture(const Assembly& a) {
  Picture picture;
  picture.notes.push_back(a.name + ": " + std::to_string(a.parts.size()) + " parts");
  picture.up = -a.gravity;
  picture.view = view_for(picture.up);
  return picture;
}

std::vector<std::vector<std::size_t>> step_subassemblies(const Assembly& a, const std::vector<PlanStep>& steps) {
  SubassemblySplits subs(a.parts.size());
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    std::vector<std::size_t> moving;
    for (const std::string& name : steps[k].moving) {
      const int p = a.find_part(name);
      BP_CHECK(p >= 0, input,
               "step " << k << " moves part '" << name << "', which " << a.name
                       << " does not have: the plan is not for this assembly");
      moving.push_back(static_cast<std::size_t>(p));
    }
    BP_CHECK(!moving.empty(), input, "step " << k << " moves nothing");
    std::sort(moving.begin(), moving.end());
    moving.erase(std::unique(moving.begin(), moving.end()), moving.end());
    const std::size_t s = subs.holding(moving.front());
    for (std::size_t p : moving)
      BP_CHECK(subs.holding(p) == s, input,
               "step " << k << " moves parts of two separate subassemblies ('" << a.parts[moving.front()].name
                       << "' and '" << a.parts[p].name << "')");
    out.push_back(subs.parts(s));
    subs.split(s, moving);
  }
  return out;
}

Picture step_picture(const Assembly& a, const std::vector<PlanStep>& steps,
                     const std::vector<std::vector<std::size_t>>& subassemblies, std::size_t k) {
  BP_CHECK(k < steps.size() && k < subassemblies.size(), usage, "step " << k << " out of range");
  const PlanStep& step = steps[k];
  Picture picture;
  picture.parts.assign(a.parts.size(), PartStyle{});
  for (PartStyle& s : picture.parts) s.shown = false, s.dimmed = true;
  for (std::size_t p : subassemblies[k]) picture.parts[p].shown = true;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double volume = 0, radius = 0;
  std::vector<std::string> names;
  for (const std::string& name : step.moving) {
    const auto p = static_cast<std::size_t>(a.find_part(name));
    picture.parts[p].dimmed = false;
    centre += a.parts[p].mass.centroid * a.parts[p].mass.volume;
    volume += a.parts[p].mass.volume;
    radius = std::max(radius, part_radius(a.parts[p]));
    names.push_back(name);
  }
  centre /= std::max(volume, 1e-300);
  const double length = std::max(step.distance, 2.5 * radius);
  picture.arrows.push_back({centre, centre + step.direction.normalized() * length, {200, 0, 0}});
  std::string moving = names.front();
  for (std::size_t i = 1; i < names.size() && i < 6; ++i) moving += ", " + names[i];
  if (names.size() > 6) moving += ", … " + std::to_string(names.size() - 6) + " more";
  const std::size_t left = subassemblies[k].size() - names.size();
  picture.notes.push_back("step " + std::to_string(k + 1) + " of " + std::to_string(steps.size()) + ": {" + moving +
                          "} leaves " + std::to_string(left) + (left == 1 ? " part" : " parts") + " along " +
                          direction_text(step.direction));
  if (step.reoriented)
    picture.notes.push_back("the subassembly is turned over first: gravity now " + direction_text(step.gravity));
  picture.up = -step.gravity;
  picture.view = view_for(picture.up);
  return picture;
}

Eigen::Vector3d removal_shift(const Assembly& a, const PlanStep& step) {
  double radius = 0;
  for (const std::string& name : step.moving) {
    const int p = a.find_part(name);
    BP_CHECK(p >= 0, input, "the plan moves part '" << name << "', which assembly '" << a.name << "' does not have");
    radius = std::max(radius, part_radius(a.parts[static_cast<std::size_t>(p)]));
  }
  return step.direction.normalized() * std::max(step.distance, radius);
}

Picture exploded_picture(const Assembly& a, const std::vector<PlanStep>& steps) {
  Picture picture;
  picture.parts.assign(a.parts.size(), PartStyle{});
  for (const PlanStep& step : steps) {
    const Eigen::Vector3d shift = removal_shift(a, step);
    for (const std::string& name : step.moving)
      picture.parts[static_cast<std::size_t>(a.find_part(name))].offset += shift;
  }
  picture.notes.push_back(a.name + ", exploded along the plan's " + std::to_string(steps.size()) + " removals");
  picture.up = -a.gravity;
  picture.view = view_for(picture.up);
  return picture;
}

Picture cone_picture(const Assembly& a, const LiaisonGraph& graph, const GeometryEngine& engine, std::size_t part,
                     const ConePictureOptions& options) {
  BP_CHECK(part < a.parts.size(), usage, "part index " << part << " out of range");
  std::vector<std::size_t> others;
  for (std::size_t p = 0; p < a.parts.size(); ++p)
    if (p != part) others.push_back(p);
  const Freedom cone = local_freedom(constraint_normals(graph, {part}, others));
  Picture picture;
  picture.parts.assign(a.parts.size(), PartStyle{});
  for (std::size_t p = 0; p < a.parts.size(); ++p) picture.parts[p].dimmed = p != part;
  const Part& me = a.parts[part];
  const Eigen::Vector3d centre = me.mass.centroid;
  const double r = part_radius(me);
  picture.notes.push_back(
      me.name + ": " + enum_name(cone.type) + " (" + std::to_string(cone.dof()) + " DOF" +
      (cone.type == FreedomType::cone ? ", " + std::to_string(cone.solid_angle).substr(0, 5) + " sr" : "") + ")");
  if (cone.type == FreedomType::locked) {
    picture.notes.push_back("locked: its contacts leave no removal direction, so it has no shells");
    return picture;
  }
  for (const Eigen::Vector3d& u : sample_directions(cone, options.rays))
    picture.lines.push_back({centre, centre + u * 3 * r, {40, 40, 160}});
  // shells: the paper's concentric caps of the removal space, red where another part fills them
  std::vector<RaySegment> segments;
  const std::vector<Eigen::Vector3d> samples = sample_directions(cone, options.shell_points);
  const int shells = std::max(1, options.shells);
  std::size_t blocked = 0;
  for (const Eigen::Vector3d& u : samples) {
    engine.trace(centre, u, 3 * r, segments);
    for (int k = 1; k <= shells; ++k) {
      const double at = r * (1.0 + 2.0 * (k - 1) / std::max(1, shells - 1));
      bool inside = false;
      for (const RaySegment& s : segments)
        if (s.part != static_cast<int>(part) && at >= s.enter && at < s.exit) inside = true;
      blocked += inside ? 1 : 0;
      picture.markers.push_back({centre + u * at, inside ? Rgb{220, 30, 30} : Rgb{30, 110, 220}});
    }
  }
  char line[160];
  std::snprintf(line, sizeof line, "%d shells, %zu points: %zu inside other parts (red), %zu free (blue)", shells,
                picture.markers.size(), blocked, picture.markers.size() - blocked);
  picture.notes.push_back(line);
  picture.marker_size = 4;
  picture.up = -a.gravity;
  picture.view = view_for(picture.up);
  return picture;
}

std::vector<std::filesystem::path> render_plan(const Assembly& a, const std::vector<PlanStep>& steps,
                                               const std::filesystem::path& dir, const RenderOptions& options,
                                               const ProgressSink& progress) {
  const std::size_t pictures = steps.size() + 2;
  const auto report = [&](std::size_t done) {
    if (progress) progress({"pictures", done, pictures, "pictures"});
  };
  report(0);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  BP_CHECK(!ec, input, "cannot create " << dir.string() << ": " << ec.message());
  std::vector<std::filesystem::path> files;
  files.push_back(dir / "assembly.png");
  render_picture(a, assembly_picture(a), files.back(), options);
  report(1);
  const auto subs = step_subassemblies(a, steps);
  const std::size_t width = std::max<std::size_t>(2, std::to_string(steps.size()).size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    std::string number = std::to_string(k + 1);
    number.insert(0, static_cast<std::size_t>(width) - std::min<std::size_t>(number.size(), width), '0');
    files.push_back(dir / ("step-" + number + ".png"));
    render_picture(a, step_picture(a, steps, subs, k), files.back(), options);
    report(k + 2);
  }
  files.push_back(dir / "exploded.png");
  render_picture(a, exploded_picture(a, steps), files.back(), options);
  report(pictures);
  return files;
}

}  // namespace blockplan
