#include "removal_cache.hpp"

#include <algorithm>

namespace blockplan::detail {

std::size_t RemovalCache::AnswerKeyHash::operator()(const AnswerKey& key) const {
  const auto& [set, reference, gravity, hold] = key;
  WordHash hash;
  for (std::size_t p : set) hash.add(p);
  for (std::uint64_t word : reference) hash.add(word);
  for (double g : gravity) hash.add_double(g);
  hash.add(hold ? 1 : 0);
  return hash.value();
}

bool stuck_in_every_pose(const Removal& r) {
  if (r.verdict != RemovalVerdict::locked && r.verdict != RemovalVerdict::blocked) return false;
  const bool free_all_round = r.freedom.type == FreedomType::cone && r.freedom.shape == ConeShape::sphere;
  return r.verdict == RemovalVerdict::locked || !free_all_round;
}

Removal RemovalCache::run(const RemovalQuery& q) {
  RemovalRequest request;
  request.moving = q.moving;
  request.reference = q.reference;
  request.gravity = q.gravity;
  RemovalOptions options = options_;
  options.hold_lone_part = q.hold_lone_part;
  options.freedoms = &freedoms_;
  options.poses = &poses_;
  if (q.directions >= 0) options.directions = q.directions;
  if (before_check_) before_check_(checks_, q.node);
  ++checks_;
  return check_removal(assembly_, graph_, *engine_, request, options);
}

Removal RemovalCache::check(const RemovalQuery& q) {
  if (q.directions >= 0) return run(q);  // a probe: neither looked up nor remembered
  AnswerKey answer_key;
  if (memory_.answers) {
    std::vector<std::uint64_t> bits((assembly_.parts.size() + 63) / 64, 0);
    for (std::size_t p : q.reference) bits[p / 64] |= std::uint64_t{1} << (p % 64);
    answer_key = {q.moving, std::move(bits), {q.gravity.x(), q.gravity.y(), q.gravity.z()}, q.hold_lone_part};
    if (const auto it = answers_.find(answer_key); it != answers_.end()) {
      ++reused_;
      return it->second;
    }
  }
  const Removal r = check_uncached(q);
  if (memory_.answers) answers_.emplace(std::move(answer_key), r);
  return r;
}

Removal RemovalCache::check_uncached(const RemovalQuery& q) {
  std::vector<std::size_t> key = q.moving;
  std::sort(key.begin(), key.end());
  if (memory_.verdicts) {
    auto same_answer_in = [&](const Removal& r) {
      return (r.gravity - q.gravity).norm() < 1e-12 || stuck_in_every_pose(r);
    };
    auto still_there = [&](std::size_t d) { return std::binary_search(q.reference.begin(), q.reference.end(), d); };
    if (const auto it = stuck_.find(key);
        it != stuck_.end() && same_answer_in(it->second) &&
        std::all_of(it->second.depends_on.begin(), it->second.depends_on.end(), still_there)) {
      ++reused_;
      return it->second;
    }
  }
  Removal r = run(q);
  if (!memory_.verdicts) return r;
  if (r.verdict == RemovalVerdict::locked || r.verdict == RemovalVerdict::blocked) stuck_[key] = r;
  else stuck_.erase(key);
  return r;
}

}  // namespace blockplan::detail
