// Random small assemblies (1–8 parts) for property tests and fuzzing: boxes, cylinders and prisms
// with holes, sizes over four orders of magnitude, stacked, side by side, apart, floating, nested in
// a hole, sealed in a cavity, interpenetrating or coincident, the whole turned and moved at random.
// Unlike generate.hpp's assemblies these need not come apart: what the pipeline must do is answer
// every one of them correctly — a verified plan or a clear refusal.
//
// One builder reads its choices either from a seed or from raw bytes (a libFuzzer input), so the
// property test and the fuzz target exercise the same code, and a failing seed is a reproducible case
// (`blockplan generate random --seed S --out DIR`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "blockplan/cases.hpp"
#include "blockplan/name_table.hpp"

namespace blockplan {

/// How a random part was placed against an earlier one (the first part is `first`).
enum class Arrangement {
  first,             ///< the first part, on the floor
  on_top,            ///< resting on top of the other (possibly overhanging it)
  beside,            ///< against one of its side faces, on the same floor
  apart,             ///< on the floor, clear of it
  floating,          ///< above it with a gap, touching nothing
  nested,            ///< in its hole (a fit face to face, or with clearance)
  sealed,            ///< in a closed cavity of it (the two were made together): locked for good
  interpenetrating,  ///< sunk into it: an overlap the loader must refuse or take as a fit
  coincident,        ///< the same solid as it, or nearly
};
template <>
struct EnumNames<Arrangement> {
  static constexpr NameTable<Arrangement, 9> table{"arrangement",
                                                   {{{Arrangement::first, "first"},
                                                     {Arrangement::on_top, "on-top-of"},
                                                     {Arrangement::beside, "beside"},
                                                     {Arrangement::apart, "apart-from"},
                                                     {Arrangement::floating, "floating-over"},
                                                     {Arrangement::nested, "nested-in"},
                                                     {Arrangement::sealed, "sealed-in"},
                                                     {Arrangement::interpenetrating, "sunk-into"},
                                                     {Arrangement::coincident, "coincident-with"}}}};
};

struct RandomPart {
  Arrangement arrangement = Arrangement::first;
  int relative_to = -1;  ///< index of the part it was placed against, −1 for the first
};

struct RandomAssembly {
  Case assembly;                   ///< the parts (named by shape and index), units, a description
  std::vector<RandomPart> layout;  ///< one per part, in order
  /// True when some pair was placed to overlap (interpenetrating, coincident): the load may refuse.
  bool overlaps() const;
};

/// The assembly seed `seed` gives: the same on any machine and standard library.
RandomAssembly random_assembly(std::uint64_t seed);

/// The assembly the bytes describe: each choice reads the next byte or two, and zeros once they run
/// out (so every input, the empty one included, is an assembly; similar inputs, similar assemblies).
RandomAssembly random_assembly(const std::uint8_t* data, std::size_t size);

}  // namespace blockplan
