// STEP files: what is one, and reading one (the translation itself runs in the STEP module,
// step_translate.cpp; here its checks, its isolation in a child process, the parts' names).
#include "blockplan/step_read.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>

#include "blockplan/error.hpp"
#include "module.hpp"
#include "step_isolated.hpp"
#include "step_module.hpp"

namespace blockplan {
namespace fs = std::filesystem;

bool is_step_file(const fs::path& path) {
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".step" || ext == ".stp";
}

bool looks_like_step(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  // a byte-order mark or leading blank lines are allowed before the header
  std::size_t start = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (start < head.size() && std::isspace(static_cast<unsigned char>(head[start]))) ++start;
  return head.compare(start, 13, "ISO-10303-21;") == 0;
}

namespace {

std::size_t root_count(const StepModel& model) {
  return static_cast<std::size_t>(
      std::count_if(model.tree.begin(), model.tree.end(), [](const StepNode& n) { return n.parent < 0; }));
}

/// Each part's name: the names of the nodes from below the root (the roots too when there are
/// several) down to its solid, leaving out a representation item that is its parent's only solid.
void name_parts(StepModel& model, std::size_t roots) {
  std::vector<int> item_parts(model.tree.size(), 0);  // per node: children that are items with a part
  for (const StepNode& node : model.tree)
    if (node.representation_item && node.part >= 0 && node.parent >= 0)
      ++item_parts[static_cast<std::size_t>(node.parent)];
  for (std::size_t n = 0; n < model.tree.size(); ++n) {
    if (model.tree[n].part < 0) continue;
    std::vector<std::string> names;
    for (int at = static_cast<int>(n); at >= 0; at = model.tree[static_cast<std::size_t>(at)].parent) {
      const StepNode& node = model.tree[static_cast<std::size_t>(at)];
      const bool sole_item =
          node.representation_item && node.parent >= 0 && item_parts[static_cast<std::size_t>(node.parent)] == 1;
      if (node.parent < 0 && roots == 1) break;
      if (!sole_item) names.push_back(node.name);
    }
    std::string name;
    for (auto it = names.rbegin(); it != names.rend(); ++it) name += (name.empty() ? "" : "/") + *it;
    // a single-solid file: the solid is the root itself
    model.parts[static_cast<std::size_t>(model.tree[n].part)].name = name.empty() ? model.tree.front().product : name;
  }
}

}  // namespace

StepModel read_step(const fs::path& path, const StepReadOptions& options) {
  BP_CHECK(options.deflection >= 0 && options.relative_deflection > 0 && options.angular_deflection > 0, usage,
           "STEP tessellation: deflections must be positive");
  std::error_code ec;
  BP_CHECK(fs::is_regular_file(path, ec), input, "cannot open for reading");
  BP_CHECK(looks_like_step(path), input, "not a STEP file: it does not begin with the STEP header \"ISO-10303-21;\"");
  if (options.isolate) return detail::read_step_isolated(path, options);
  StepModel model;
  detail::rethrow(detail::module<detail::StepModule>("step").translate(path, options, model));
  BP_CHECK(!model.parts.empty() || model.unreadable_entities == 0, input,
           "STEP file holds no solid OpenCASCADE can read: " << model.unreadable_entities << " unsupported entit"
                                                             << (model.unreadable_entities == 1 ? "y" : "ies") << " ("
                                                             << model.unreadable << ")");
  BP_CHECK(
      !model.parts.empty(), input,
      "STEP file holds no solid: its " << model.tree.size() << " shape(s) are wireframes, surfaces or empty compounds");
  const std::size_t roots = root_count(model);
  name_parts(model, roots);
  model.name = roots == 1 ? model.tree.front().product : path.stem().string();
  // names are unique by construction (ordinals per product name and parent), except under two
  // roots of one name; then the later ones get a suffix
  std::map<std::string, int> uses;
  for (StepPart& p : model.parts)
    if (++uses[p.name] > 1) p.name += "~" + std::to_string(uses[p.name]);
  return model;
}

}  // namespace blockplan
