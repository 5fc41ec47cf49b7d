// What one run of the contact finder sampled, kept for the next run over the same parts: planning a
// product with a stuck unit finds its contacts again once the unit is joined (pipeline.hpp), and
// every pair of parts the join left as they were would give the same contact.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "blockplan/contact.hpp"

namespace blockplan {

/// The pairs find_contacts sampled (ContactOptions::memo), by part indices: each pair's contact as
/// sampled (before the slide axes are unified across pairs, which find_contacts does again over
/// every pair), or none. A pair depends on its two parts alone (their meshes, the boxes grown by
/// the tolerance, the sampling density of the smaller), so a pair found here is taken instead of
/// sampled: the same contact, to the bit.
class ContactMemo {
 public:
  struct Pair {
    std::optional<Contact> contact;  ///< none: the surfaces do not touch
    double band_deg = 0;             ///< the walls' band where the contact has a slide axis
  };

  /// The pair (a, b), a < b, as sampled before (counted), or null.
  const Pair* find(std::size_t a, std::size_t b);
  void keep(std::size_t a, std::size_t b, Pair pair);
  std::size_t size() const { return pairs_.size(); }
  std::size_t given_again() const { return given_again_; }  ///< pairs found

  /// The pairs whose parts both go on into another assembly, in the same order, renumbered:
  /// `new_index[p]` is part p's index there, or −1 where part p does not go on as it is (joined
  /// into a unit, or gone). A pair whose order turns is left out: of two parts alike in size the
  /// first is sampled, so it might not be the same contact (join_parts keeps the order).
  ContactMemo renumbered(const std::vector<std::ptrdiff_t>& new_index) const;

 private:
  std::map<std::pair<std::size_t, std::size_t>, Pair> pairs_;
  std::size_t given_again_ = 0;
};

}  // namespace blockplan
