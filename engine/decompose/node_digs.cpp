#include "node_digs.hpp"

#include <algorithm>

#include "blockplan/text.hpp"

namespace blockplan::detail {

NodeDigs::NodeDigs(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
                   const PlanOptions& options, FreedomMemo& freedoms, std::function<void(const std::string&)> explain,
                   std::function<std::function<void(std::size_t, std::size_t)>(const NodeState&)> progress_for)
    : a_(assembly),
      graph_(graph),
      engine_(engine),
      o_(options),
      freedoms_(freedoms),
      explain_(std::move(explain)),
      progress_for_(std::move(progress_for)) {}

DigOptions NodeDigs::options_for(const NodeState& node) const {
  DigOptions d;
  d.measure = o_.measure;
  d.directions = o_.directions;
  d.step = engine_.resolution();
  d.base_only = true;
  d.base = node.base;
  d.memory_budget = o_.memory_budget;
  d.freedoms = &freedoms_;
  d.keep_cones = false;  // the planner reads the rows alone
  if (progress_for_) d.progress = progress_for_(node);
  return d;
}

void NodeDigs::record(const NodeState& node, const std::function<const NodeDig::Row&(std::size_t)>& row_of,
                      bool own_columns_only) {
  const DigRecords keep = o_.record_digs != DigRecords::automatic ? o_.record_digs
                          : a_.parts.size() <= kDigRecordsUpTo    ? DigRecords::all
                                                                  : DigRecords::none;
  if (keep != DigRecords::all && !(keep == DigRecords::root && node.parts.size() == a_.parts.size())) return;
  LevelDigRecord r;
  r.node = node.id;
  r.base = node.base;
  for (std::size_t i : node.parts)
    for (const DigEntry& e : row_of(i))
      if (!own_columns_only || std::binary_search(node.parts.begin(), node.parts.end(), e.part))
        r.entries.emplace_back(i, e.part, e.w);
  // the searches compute DIGs for nodes the plan may not keep: recorded once the node is in it
  if (node.id >= 0) records_.push_back(std::move(r));
  else unplaced_.emplace(node.parts, std::move(r));
}

void NodeDigs::place(const NodeState& node) {
  auto it = unplaced_.find(node.parts);
  if (it == unplaced_.end()) return;
  it->second.node = node.id;
  records_.push_back(std::move(it->second));
  unplaced_.erase(it);
}

NodeDig NodeDigs::of(const NodeState& node, bool searched) {
  if (searched && o_.reuse_digs) {
    constexpr std::size_t kNoBase = static_cast<std::size_t>(-1);
    std::vector<std::size_t> at_base = graph_.neighbours(node.base);
    std::sort(at_base.begin(), at_base.end());
    auto cone_key = [&](std::size_t i) {
      return std::binary_search(at_base.begin(), at_base.end(), i) ? node.base : kNoBase;
    };
    std::vector<const NodeDig::Row*> rows(a_.parts.size(), nullptr);
    std::vector<std::size_t> missing;
    for (std::size_t i : node.parts)
      if (auto it = rows_.find({i, cone_key(i)}); it != rows_.end()) rows[i] = &it->second;
      else missing.push_back(i);
    if (!missing.empty()) {
      DigOptions d = options_for(node);
      d.rows = missing;  // columns: every part
      Dig computed = compute_dig(a_, graph_, engine_, d);
      for (std::size_t i : missing)
        rows[i] = &rows_.emplace(std::make_pair(i, cone_key(i)), std::move(computed.rows[i])).first->second;
      ++computed_;
      record(
          node, [&rows](std::size_t i) -> const NodeDig::Row& { return *rows[i]; }, /*own_columns_only=*/true);
    }
    return NodeDig(std::move(rows), node.parts);
  }
  std::vector<Source>& known = by_base_[node.base];
  const Source* source = nullptr;
  if (o_.reuse_digs)
    for (const Source& k : known)
      if (std::includes(k.parts.begin(), k.parts.end(), node.parts.begin(), node.parts.end())) {
        source = &k;
        if (explain_) explain_("  DIG: the rows of " + part_set_text(a_, k.parts, 8) + " (same base)");
        break;
      }
  if (!source) {
    DigOptions d = options_for(node);
    d.parts = node.parts;
    auto computed = std::make_shared<Dig>(compute_dig(a_, graph_, engine_, d));
    record(
        node, [&computed](std::size_t i) -> const NodeDig::Row& { return computed->rows[i]; },
        /*own_columns_only=*/false);
    known.push_back({node.parts, std::move(computed)});
    source = &known.back();
    ++computed_;
  }
  return NodeDig(source->dig, node.parts, a_.parts.size());
}

}  // namespace blockplan::detail
