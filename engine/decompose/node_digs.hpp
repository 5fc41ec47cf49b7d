// The DIGs of the planner's nodes (decompose.cpp): computed with freedom from each node's base
// alone, shared where the rows are the same, and recorded for plan.json.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "blockplan/decompose.hpp"
#include "blockplan/freedom_memo.hpp"
#include "layer.hpp"
#include "node_dig.hpp"

namespace blockplan::detail {

class NodeDigs {
 public:
  /// `options`: the plan's (effective); `freedoms`: the run's remembered cones; `explain` hears
  /// which rows a node reads; `progress_for` gives the DIG's row progress for a node (null: none).
  NodeDigs(const Assembly& assembly, const LiaisonGraph& graph, const GeometryEngine& engine,
           const PlanOptions& options, FreedomMemo& freedoms, std::function<void(const std::string&)> explain,
           std::function<std::function<void(std::size_t, std::size_t)>(const NodeState&)> progress_for);

  /// The DIG of `node`. In one tree (`searched` false): the rows of an earlier node with the same
  /// base that holds it (its parent's), else computed afresh. For the makespan searches, which
  /// reach a node from several parents and give each half of a node a base of its own: rows kept by
  /// part and the base whose contacts shape its cone (none touched: the whole sphere), a row
  /// depending on nothing else (node_dig.hpp), so only the rows of parts touching a new base are
  /// computed. PlanOptions::reuse_digs off: every node's own.
  NodeDig of(const NodeState& node, bool searched);

  /// Records of the DIGs computed (PlanOptions::record_digs), in the order their nodes entered the
  /// tree: a node with an id at once, a searched one (id −1) once `place` gives it its id.
  void place(const NodeState& node);
  std::vector<LevelDigRecord> take_records() { return std::move(records_); }
  std::size_t computed() const { return computed_; }  ///< DIG computations (of any rows)

 private:
  struct Source {
    std::vector<std::size_t> parts;  ///< the node it was computed at, sorted
    std::shared_ptr<const Dig> dig;
  };
  DigOptions options_for(const NodeState& node) const;
  /// `row_of(i)`: the row of node part i.
  void record(const NodeState& node, const std::function<const NodeDig::Row&(std::size_t)>& row_of,
              bool own_columns_only);

  const Assembly& a_;
  const LiaisonGraph& graph_;
  const GeometryEngine& engine_;
  const PlanOptions& o_;
  FreedomMemo& freedoms_;
  std::function<void(const std::string&)> explain_;
  std::function<std::function<void(std::size_t, std::size_t)>(const NodeState&)> progress_for_;
  std::map<std::size_t, std::vector<Source>> by_base_;                         ///< one tree's DIGs
  std::map<std::pair<std::size_t, std::size_t>, std::vector<DigEntry>> rows_;  ///< searched rows, by part and base
  std::map<std::vector<std::size_t>, LevelDigRecord> unplaced_;                ///< searched records, by node parts
  std::vector<LevelDigRecord> records_;
  std::size_t computed_ = 0;
};

}  // namespace blockplan::detail
