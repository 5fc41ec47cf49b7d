// Hashes of keys made of 64-bit words (part indices, bitsets, the bits of doubles), for the memos'
// hash maps: one mix for all of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace blockplan {

/// Words mixed in one at a time: an FNV-style multiply, its high bits folded down.
struct WordHash {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  void add(std::uint64_t word) { h = (h ^ word) * 0x100000001b3ULL, h ^= h >> 29; }
  /// −0 and 0 compare equal, so they hash alike
  void add_double(double value) {
    value += 0.0;
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    add(bits);
  }
  std::size_t value() const { return static_cast<std::size_t>(h); }
};

/// A hash map's hasher for keys that are vectors of words.
struct WordsHash {
  template <class Word>
  std::size_t operator()(const std::vector<Word>& key) const {
    WordHash hash;
    for (Word w : key) hash.add(static_cast<std::uint64_t>(w));
    return hash.value();
  }
};

}  // namespace blockplan
