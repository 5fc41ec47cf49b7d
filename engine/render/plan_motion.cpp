#include "blockplan/plan_motion.hpp"

#include <algorithm>
#include <map>

#include "blockplan/error.hpp"
#include "blockplan/plan_pictures.hpp"
#include "blockplan/text.hpp"

namespace blockplan {
namespace {

class MotionBuilder {
 public:
  MotionBuilder(const Assembly& a, const PlanTree& tree) : a_(a), tree_(tree) {}

  /// The tree as nested nodes, every part of the assembly in exactly one leaf.
  void build_nodes() {
    BP_CHECK(!tree_.parts.empty(), input, "the plan's tree has no nodes");
    std::vector<int> seen_tree(tree_.parts.size(), 0);
    std::vector<int> part_seen(a_.parts.size(), 0);
    std::vector<std::pair<int, int>> stack{{0, -1}};  // (tree node, parent motion node)
    while (!stack.empty()) {
      const auto [tree_id, parent] = stack.back();
      stack.pop_back();
      BP_CHECK(!seen_tree[tree_id]++, input, "tree node " << tree_id << " has more than one parent");
      const std::vector<std::string>& names = tree_.parts[tree_id];
      BP_CHECK(!names.empty(), input, "tree node " << tree_id << " has no parts");
      std::vector<std::size_t> parts;
      for (const std::string& name : names) {
        const int p = a_.find_part(name);
        BP_CHECK(p >= 0, input,
                 "tree node " << tree_id << " holds part '" << name << "', which assembly '" << a_.name
                              << "' does not have");
        parts.push_back(static_cast<std::size_t>(p));
      }
      std::sort(parts.begin(), parts.end());
      const std::vector<int>& children = tree_.jobs.children[tree_id];
      const bool part_leaf = children.empty() && parts.size() == 1;
      const int index = add_node(part_leaf ? names.front() : "subassembly " + std::to_string(tree_id), tree_id,
                                 part_leaf ? static_cast<int>(parts.front()) : -1, parent);
      node_of_set_.emplace(parts, index);
      if (!children.empty()) {
        // reversed, so that the children come out of the stack in the tree's order
        for (auto c = children.rbegin(); c != children.rend(); ++c) stack.emplace_back(*c, index);
        continue;
      }
      for (std::size_t p : parts) {
        BP_CHECK(!part_seen[p]++, input, "part '" << a_.parts[p].name << "' is in more than one leaf of the tree");
        if (!part_leaf) add_node(a_.parts[p].name, -1, static_cast<int>(p), index);
      }
    }
    for (std::size_t p = 0; p < a_.parts.size(); ++p)
      BP_CHECK(part_seen[p], input, "part '" << a_.parts[p].name << "' is in no leaf of the plan's tree");
    // with every part in one leaf, a node whose count is its children's holds what they hold
    std::vector<std::size_t> count(m_.nodes.size(), 0);
    for (std::size_t i = m_.nodes.size(); i-- > 0;) {
      const MotionNode& n = m_.nodes[i];
      count[i] = n.part >= 0 ? 1 : 0;
      for (int c : n.children) count[i] += count[c];
      BP_CHECK(n.tree_node < 0 || count[i] == tree_.parts[n.tree_node].size(), input,
               "tree node " << n.tree_node << " holds " << tree_.parts[n.tree_node].size() << " parts, its leaves "
                            << count[i]);
    }
    local_.assign(m_.nodes.size(), Eigen::Isometry3d::Identity());
    step_of_.assign(m_.nodes.size(), -1);
  }

  /// The parts step k moves, sorted.
  std::vector<std::size_t> moving(const PlanStep& step, std::size_t k) const {
    std::vector<std::size_t> parts;
    for (const std::string& name : step.moving) {
      const int p = a_.find_part(name);
      BP_CHECK(p >= 0, input,
               "step " << k << " moves part '" << name << "', which assembly '" << a_.name << "' does not have");
      parts.push_back(static_cast<std::size_t>(p));
    }
    std::sort(parts.begin(), parts.end());
    return parts;
  }

  /// Step k's node: the tree node whose parts are the step's moving set.
  int node_of_step(const PlanStep& step, std::size_t k) const {
    const std::vector<std::size_t> parts = moving(step, k);
    const auto found = node_of_set_.find(parts);
    BP_CHECK(
        found != node_of_set_.end() && m_.nodes[found->second].parent >= 0, input,
        "step " << k << " moves " << part_set_text(a_, parts, 4) << ", which is no subassembly of the plan's tree");
    return found->second;
  }

  void play(const std::vector<PlanStep>& steps, const MotionOptions& options) {
    std::vector<int> node_of(steps.size());
    for (std::size_t k = 0; k < steps.size(); ++k) {
      node_of[k] = node_of_step(steps[k], k);
      step_of_[node_of[k]] = static_cast<int>(k);
    }
    std::vector<char> gone(m_.nodes.size(), 0);
    double t = 0;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      MotionStep s;
      s.node = node_of[k];
      s.subassembly = m_.nodes[s.node].parent;
      BP_CHECK(!gone[s.node], input,
               "step " << k << " moves " << part_set_text(a_, moving(steps[k], k), 4) << " a second time");
      const int leaves_at = step_of_[s.subassembly];
      BP_CHECK(leaves_at < static_cast<int>(k), input,
               "step " << k << " takes " << part_set_text(a_, moving(steps[k], k), 4) << " out of subassembly "
                       << m_.nodes[s.subassembly].tree_node << " before that subassembly leaves (step " << leaves_at
                       << ")");
      s.start = t;
      s.turned = turn_over(s.subassembly, steps[k].gravity, gone, t, options);
      if (s.turned) t += options.seconds_per_turn;
      s.move = t;
      s.shift = removal_shift(a_, steps[k]);
      mark(s.node, t);
      local_[s.node] = local_[s.node] * Eigen::Translation3d(s.shift);
      t += options.seconds_per_move;
      mark(s.node, t);
      s.end = t;
      gone[s.node] = 1;
      m_.steps.push_back(s);
    }
    m_.duration = t;
  }

  PlanMotion take() { return std::move(m_); }

 private:
  int add_node(const std::string& name, int tree_id, int part, int parent) {
    MotionNode n;
    n.name = name;
    n.tree_node = tree_id;
    n.part = part;
    n.parent = parent;
    m_.nodes.push_back(std::move(n));
    const int index = static_cast<int>(m_.nodes.size()) - 1;
    if (parent >= 0) m_.nodes[parent].children.push_back(index);
    return index;
  }

  /// Keys `node` at time t with its current transform (the first key is at 0).
  void mark(int node, double t) {
    std::vector<MotionKey>& keys = m_.nodes[node].keys;
    MotionKey key;
    key.translation = local_[node].translation();
    key.rotation = Eigen::Quaterniond(local_[node].rotation());
    if (keys.empty() && t > 0) keys.push_back(key);  // at rest until now
    key.time = t;
    if (!keys.empty() && keys.back().time >= t) keys.back() = key;
    else keys.push_back(key);
  }

  Eigen::Quaterniond world_rotation(int node) const {
    Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
    for (int n = node; n >= 0; n = m_.nodes[n].parent) r = Eigen::Quaterniond(local_[n].rotation()) * r;
    return r;
  }

  /// Turns the parts still in `sub` about their centre until `gravity` (model frame) points down
  /// the scene (the assembly's gravity), from time t; whether it had to.
  bool turn_over(int sub, const Eigen::Vector3d& gravity, const std::vector<char>& gone, double t,
                 const MotionOptions& options) {
    std::vector<int> present;
    for (int c : m_.nodes[sub].children)
      if (!gone[c]) present.push_back(c);
    // the parts still in `sub` have turned together since it came apart: one transform for all
    const Eigen::Isometry3d& now = local_[present.front()];
    const Eigen::Quaterniond frame = world_rotation(sub);
    const Eigen::Vector3d seen = frame * (now.rotation() * gravity.normalized());
    const Eigen::Vector3d down = a_.gravity.normalized();
    if (seen.dot(down) > 1 - 1e-9) return false;
    const Eigen::Quaterniond in_world = Eigen::Quaterniond::FromTwoVectors(seen, down);
    const Eigen::Quaterniond turn = frame.conjugate() * in_world * frame;
    Box3 box;
    for (int c : present) add_parts_bounds(c, box);
    const Eigen::Vector3d pivot = now * box.center();
    std::vector<Eigen::Isometry3d> from;
    for (int c : present) from.push_back(local_[c]), mark(c, t);
    const int samples = std::max(1, options.turn_samples);
    for (int i = 1; i <= samples; ++i) {
      const double f = double(i) / samples;
      const Eigen::Isometry3d about =
          Eigen::Translation3d(pivot) * Eigen::Quaterniond::Identity().slerp(f, turn) * Eigen::Translation3d(-pivot);
      for (std::size_t j = 0; j < present.size(); ++j) {
        local_[present[j]] = about * from[j];
        mark(present[j], t + f * options.seconds_per_turn);
      }
    }
    return true;
  }

  void add_parts_bounds(int node, Box3& box) const {
    const MotionNode& n = m_.nodes[node];
    if (n.part >= 0) box.extend(a_.parts[n.part].mass.bounds);
    for (int c : n.children) add_parts_bounds(c, box);
  }

  const Assembly& a_;
  const PlanTree& tree_;
  PlanMotion m_;
  std::map<std::vector<std::size_t>, int> node_of_set_;
  std::vector<Eigen::Isometry3d> local_;
  std::vector<int> step_of_;  ///< by node: the step it leaves in, -1 if none
};

}  // namespace

PlanMotion plan_motion(const Assembly& assembly, const std::vector<PlanStep>& steps, const PlanTree& tree,
                       const MotionOptions& options) {
  BP_CHECK(options.seconds_per_move > 0 && options.seconds_per_turn > 0, usage, "a step must take some time");
  MotionBuilder builder(assembly, tree);
  builder.build_nodes();
  builder.play(steps, options);
  return builder.take();
}

Eigen::Isometry3d MotionKey::isometry() const {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translate(translation).rotate(rotation);
  return out;
}

Eigen::Isometry3d motion_transform(const MotionNode& node, double time) {
  if (node.keys.empty()) return Eigen::Isometry3d::Identity();
  const auto after = std::upper_bound(node.keys.begin(), node.keys.end(), time,
                                      [](double t, const MotionKey& k) { return t < k.time; });
  if (after == node.keys.begin()) return node.keys.front().isometry();
  if (after == node.keys.end()) return node.keys.back().isometry();
  const MotionKey& k0 = *(after - 1);
  const MotionKey& k1 = *after;
  const double f = (time - k0.time) / (k1.time - k0.time);
  MotionKey between;
  between.translation = k0.translation + f * (k1.translation - k0.translation);
  between.rotation = k0.rotation.slerp(f, k1.rotation);
  return between.isometry();
}

}  // namespace blockplan
