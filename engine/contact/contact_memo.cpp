#include "blockplan/contact_memo.hpp"

namespace blockplan {

const ContactMemo::Pair* ContactMemo::find(std::size_t a, std::size_t b) {
  const auto it = pairs_.find({a, b});
  if (it == pairs_.end()) return nullptr;
  ++given_again_;
  return &it->second;
}

void ContactMemo::keep(std::size_t a, std::size_t b, Pair pair) { pairs_[{a, b}] = std::move(pair); }

ContactMemo ContactMemo::renumbered(const std::vector<std::ptrdiff_t>& new_index) const {
  ContactMemo out;
  for (const auto& [key, pair] : pairs_) {
    if (key.first >= new_index.size() || key.second >= new_index.size()) continue;
    const std::ptrdiff_t a = new_index[key.first], b = new_index[key.second];
    // a pair whose order turns may be sampled on its other part (of two alike, the first is)
    if (a < 0 || b < 0 || a > b) continue;
    Pair renamed = pair;
    if (renamed.contact) {
      renamed.contact->a = static_cast<std::size_t>(a);
      renamed.contact->b = static_cast<std::size_t>(b);
    }
    out.keep(static_cast<std::size_t>(a), static_cast<std::size_t>(b), std::move(renamed));
  }
  return out;
}

}  // namespace blockplan
