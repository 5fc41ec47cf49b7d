#include "stuck_cores.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include "blockplan/part_set.hpp"
#include "blockplan/text.hpp"

namespace blockplan::detail {
namespace {

/// Union-find over part indices, for stuck pairs that share parts.
class Units {
 public:
  std::size_t find(std::size_t p) {
    auto [it, fresh] = parent_.emplace(p, p);
    if (it->second == p) return p;
    return it->second = find(it->second);
  }
  void join(std::size_t a, std::size_t b) {
    const std::size_t x = find(a), y = find(b);
    if (x != y) parent_[std::max(x, y)] = std::min(x, y);
  }
  std::vector<std::vector<std::size_t>> sets() {
    std::map<std::size_t, std::vector<std::size_t>> by_root;
    std::vector<std::size_t> members;
    for (const auto& entry : parent_) members.push_back(entry.first);
    for (std::size_t p : members) by_root[find(p)].push_back(p);
    std::vector<std::vector<std::size_t>> out;
    for (auto& entry : by_root) out.push_back(std::move(entry.second));  // roots are each set's least part
    return out;
  }

 private:
  std::map<std::size_t, std::size_t> parent_;
};

/// The stuck pairs of touching parts of `node`, joined where they share a part.
std::vector<std::vector<std::size_t>> stuck_pairs(const std::vector<std::size_t>& node, const LiaisonGraph& graph,
                                                  const StuckTest& stuck) {
  Units units;
  for (const Contact& c : graph.contacts)
    if (std::binary_search(node.begin(), node.end(), c.a) && std::binary_search(node.begin(), node.end(), c.b) &&
        units.find(c.a) != units.find(c.b) && stuck({c.a, c.b}))
      units.join(c.a, c.b);
  std::vector<std::vector<std::size_t>> out;
  for (auto& set : units.sets())
    if (set.size() > 1) out.push_back(std::move(set));
  return out;
}

/// `name` without the prefix the unit's names share.
std::string short_name(const std::string& name, std::size_t prefix) { return "'" + name.substr(prefix) + "'"; }

}  // namespace

std::vector<std::vector<std::size_t>> stuck_units(const std::vector<std::size_t>& node, const LiaisonGraph& graph,
                                                  const StuckTest& stuck) {
  std::vector<std::vector<std::size_t>> units = stuck_pairs(node, graph, stuck);
  if (!units.empty()) return units;
  if (!stuck(node)) return {};  // a node the stages split after all (a search that found no tree of them)
  std::vector<std::size_t> core = node;
  for (std::size_t p : node) {
    if (core.size() <= 2) break;
    std::vector<std::size_t> fewer = without(core, {p});
    if (stuck(fewer)) core = std::move(fewer);
  }
  return {core};
}

std::string stuck_evidence(const Assembly& assembly, const std::vector<std::size_t>& unit,
                           const std::vector<Removal>& verdicts, std::string& why) {
  std::vector<std::string> names;
  for (std::size_t p : unit) names.push_back(assembly.parts[p].name);
  const std::size_t prefix = common_name_prefix(names).size();
  auto name_of = [&](std::size_t p) { return short_name(assembly.parts[p].name, prefix); };
  auto first = [&](RemovalVerdict verdict) -> std::ptrdiff_t {
    for (std::size_t k = 0; k < unit.size(); ++k)
      if (verdicts[k].verdict == verdict) return static_cast<std::ptrdiff_t>(k);
    return -1;
  };
  std::ostringstream s;
  s.precision(4);
  if (const std::ptrdiff_t k = first(RemovalVerdict::unstable); k >= 0) {
    why = "unsupported";
    const Removal& r = verdicts[static_cast<std::size_t>(k)];
    s << "removing " << name_of(unit[static_cast<std::size_t>(k)]) << " leaves ";
    if (r.falling.size() == 1) s << name_of(r.falling.front());
    else s << r.falling.size() << " parts";
    s << " unsupported";
    return s.str();
  }
  if (const std::ptrdiff_t k = first(RemovalVerdict::floor); k >= 0) {
    why = "floor";
    s << name_of(unit[static_cast<std::size_t>(k)]) << " is free only into the floor, in every pose it rests in";
    return s.str();
  }
  why = "interlocked";
  // the smallest part that is locked or blocked speaks for the unit: what is sealed in, not its shell
  std::vector<std::size_t> order(unit.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return assembly.parts[unit[x]].mass.volume < assembly.parts[unit[y]].mass.volume;
  });
  for (std::size_t k : order) {
    const Removal& r = verdicts[k];
    if (r.verdict == RemovalVerdict::locked) {
      s << name_of(unit[k]) << " is locked";
      if (r.blocking_part >= 0) s << " by its contact with " << name_of(static_cast<std::size_t>(r.blocking_part));
      s << ": no direction is free";
      return s.str();
    }
    if (r.verdict == RemovalVerdict::blocked && r.blocking_part >= 0) {
      s << name_of(unit[k]) << " is blocked along all " << r.directions_tried << " tried directions, first by "
        << name_of(static_cast<std::size_t>(r.blocking_part)) << " after " << length_text(r.blocked_at, assembly);
      return s.str();
    }
  }
  s << "no part of it leaves the rest of it, alone or in a group, in any pose";
  return s.str();
}

std::string unit_name(const Assembly& assembly, const std::vector<std::size_t>& parts,
                      const std::vector<std::string>& taken) {
  std::vector<std::string> names;
  for (std::size_t p : parts) names.push_back(assembly.parts[p].name);
  std::string name = common_name_prefix(names);
  while (!name.empty() && std::string(" -_/").find(name.back()) != std::string::npos) name.pop_back();
  std::replace(name.begin(), name.end(), '=', '-');  // --rigid NAME=... ends the name at the first '='

  if (name.empty()) {
    const std::size_t length = std::accumulate(names.begin(), names.end(), std::size_t{0},
                                               [](std::size_t n, const std::string& x) { return n + x.size() + 1; });
    if (names.size() <= 3 && length <= 48) {
      for (const std::string& n : names) name += (name.empty() ? "" : "+") + n;
    } else {
      name = names.front() + " +" + std::to_string(names.size() - 1);
    }
  }
  auto used = [&](const std::string& n) {
    if (std::find(taken.begin(), taken.end(), n) != taken.end()) return true;
    const int p = assembly.find_part(n);
    return p >= 0 && !std::binary_search(parts.begin(), parts.end(), static_cast<std::size_t>(p));
  };
  if (!used(name)) return name;
  for (int k = 2;; ++k)
    if (!used(name + " (" + std::to_string(k) + ")")) return name + " (" + std::to_string(k) + ")";
}

std::vector<std::string> loaded_names(const Assembly& assembly, const std::vector<std::size_t>& parts) {
  std::vector<std::string> out;
  for (std::size_t p : parts) {
    const Part& part = assembly.parts[p];
    if (part.members.empty()) out.push_back(part.name);
    else out.insert(out.end(), part.members.begin(), part.members.end());
  }
  return out;
}

namespace {

/// `text` in single quotes for a POSIX shell.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// A member as --rigid reads it: a comma would split it, and '*', '?', '[' are pattern characters,
/// so each of them is matched by '?' (which can match a little more than the name).
std::string member_text(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (c == ',' || c == '*' || c == '?' || c == '[') c = '?';
  return out;
}

}  // namespace

std::string rigid_option_text(const std::string& name, const std::vector<std::string>& members,
                              const std::vector<std::string>& all) {
  std::string list;
  const std::string prefix = common_name_prefix(members);
  const bool pattern_fits = !prefix.empty() && prefix.find_first_of(",*?[") == std::string::npos &&
                            std::count_if(all.begin(), all.end(), [&](const std::string& n) {
                              return n.rfind(prefix, 0) == 0;
                            }) == static_cast<std::ptrdiff_t>(members.size());
  if (pattern_fits) {
    list = prefix + "*";
  } else {
    for (const std::string& m : members) list += (list.empty() ? "" : ",") + member_text(m);
  }
  return "--rigid " + shell_quoted(name + "=" + list);
}

std::string stuck_line(const std::vector<std::string>& parts, const std::string& evidence) {
  std::string line;
  for (std::size_t shown = 6; shown >= 1; --shown) {
    line = name_set_text(parts, shown) + ": " + evidence;
    if (line.size() <= kStuckLineLength) break;
  }
  return line;
}

std::string stuck_line(const Assembly& assembly, const std::vector<std::size_t>& parts, const std::string& evidence) {
  std::vector<std::string> names;
  for (std::size_t p : parts) names.push_back(assembly.parts[p].name);
  return stuck_line(names, evidence);
}

}  // namespace blockplan::detail
