// Blocking fractions and the disassembly interference graph (paper §III-B Alg. 1, §III-C).
//
// Shells of part i are concentric caps of its removal cone centred at its volume centroid, every
// `step` from the centroid out to the far side of the assembly. w_ij = max over shells of the
// fraction of the shell inside part j. One ray per sampled direction of the cone, traced once,
// answers every shell and every part at the same time: shell k of direction u is the point
// centroid + k·step·u, inside part j when it lies on one of the ray's segments in j.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "blockplan/contact.hpp"
#include "blockplan/freedom.hpp"
#include "blockplan/geometry_engine.hpp"
#include "blockplan/name_table.hpp"

namespace blockplan {

enum class BlockingMeasure {
  shell,  ///< the paper's: the largest fraction of any one shell inside j
  swept,  ///< the fraction of removal directions along which j is met at any distance
};
template <>
struct EnumNames<BlockingMeasure> {
  static constexpr NameTable<BlockingMeasure, 2> table{
      "blocking measure", {{{BlockingMeasure::shell, "shell"}, {BlockingMeasure::swept, "swept"}}}};
};

struct DigOptions {
  BlockingMeasure measure = BlockingMeasure::shell;
  int directions = 256;  ///< samples per 3-DOF cone or 2-DOF fan (a ray or line has its own 1 or 2)
  double step = 0;       ///< shell spacing, model units; 0: the engine's resolution
  /// Freedom of each part from contacts with every other part, or only with `base` (what the
  /// decomposer uses at each level).
  bool base_only = false;
  std::size_t base = std::numeric_limits<std::size_t>::max();  ///< default: the largest volume of `parts`
  /// The subassembly to compute the DIG of (the parts still there at a level of the decomposition):
  /// rows and columns of other parts stay 0. Empty: every part.
  std::vector<std::size_t> parts;
  /// Compute only these rows (each in `parts`; the others stay empty). Empty: every row of `parts`.
  std::vector<std::size_t> rows;
  /// Refuse (Error limit) when the rows would take more than this many bytes; 0: half the RAM.
  /// Judged from the rows computed so far, a block at a time in part order, so early and the same
  /// for any thread count.
  std::size_t memory_budget = 0;
  /// Rows done of the rows asked for, after each block of rows (a twentieth of them, at least 64).
  std::function<void(std::size_t done, std::size_t total)> progress;
  /// The run's remembered cones (shared with its removal checks); none: each row classifies its own.
  FreedomMemo* freedoms = nullptr;
  /// Keep each row's cone (Dig::freedom). The planner's DIGs do not: a node's DIG is indexed by
  /// part, and a cone for each of 10,000 parts at each of 816 nodes was a tenth of the DIG stage.
  bool keep_cones = true;
};

/// One non-zero blocking fraction of a DIG row: `part` blocks the row's part by `w` (0 < w ≤ 1).
struct DigEntry {
  std::size_t part = 0;
  double w = 0;
  bool operator==(const DigEntry& other) const { return part == other.part && w == other.w; }
};

namespace detail {
/// Σ_{i∈S} Σ_{j∉S, counted(j)} w_ij, `row_of(i)` giving part i's row, summed in the order of S and
/// of each row: the one sum every τ is, wherever its rows are kept.
template <class RowOf, class Counted>
double tau_sum(RowOf row_of, const std::vector<std::size_t>& set, Counted counted) {
  std::vector<std::size_t> sorted = set;
  std::sort(sorted.begin(), sorted.end());
  double total = 0;
  for (std::size_t i : set)
    for (const DigEntry& e : row_of(i))
      if (counted(e.part) && !std::binary_search(sorted.begin(), sorted.end(), e.part)) total += e.w;
  return total;
}
/// The w of column `j` in `row` (sorted by part), 0 where it has none.
inline double w_in_row(const std::vector<DigEntry>& row, std::size_t j) {
  const auto it =
      std::lower_bound(row.begin(), row.end(), j, [](const DigEntry& e, std::size_t k) { return e.part < k; });
  return it != row.end() && it->part == j ? it->w : 0.0;
}
}  // namespace detail

/// W = [w_ij] (rows: the blocked part i, columns: the blocking part j), not symmetric. Kept as
/// sparse rows: a part is blocked by its neighbourhood, not by the whole assembly, so memory follows
/// the entries (tens per part), not n² (800 MB of doubles at 10,000 parts).
struct Dig {
  std::vector<std::vector<DigEntry>> rows;  ///< by part: its non-zero w_ij, in increasing j
  std::vector<Freedom> freedom;             ///< the cone each row was computed over (DigOptions::keep_cones)
  double step = 0;
  int directions = 0;
  BlockingMeasure measure = BlockingMeasure::shell;

  std::size_t size() const { return rows.size(); }
  double w(std::size_t i, std::size_t j) const;
  std::size_t entries() const;
  /// The n × n matrix, for small assemblies and tests.
  Eigen::MatrixXd dense() const;
  /// τ_i = Σ_j w_ij
  double tau(std::size_t i) const;
  /// τ_S = Σ_{i∈S} Σ_{j∉S} w_ij
  double tau(const std::vector<std::size_t>& set) const;
  /// τ_S within a subassembly: Σ_{i∈S} Σ_{j∉S, counted[j]} w_ij, `counted` a flag per part (the
  /// subassembly's parts), so that parts taken out since the rows were computed do not block.
  double tau(const std::vector<std::size_t>& set, const std::vector<char>& counted) const;
};

/// The DIG of every part. A locked part has no removal space and so no shells: its row holds 1 for
/// every part that locks it (those it touches) and 0 elsewhere, since it is blocked completely by
/// them and by nothing else. OpenMP across parts; identical for any thread count.
Dig compute_dig(const Assembly& assembly, const LiaisonGraph& contacts, const GeometryEngine& engine,
                const DigOptions& options = {});

/// The blocking fractions of part i alone, over the given cone (one DIG row, every part but i).
std::vector<DigEntry> blocking_row(const Assembly& assembly, std::size_t i, const Freedom& cone,
                                   const GeometryEngine& engine, const DigOptions& options);

/// Writes the DIG as CSV: a header row of part names (first cell empty), then one row per part:
/// its name, then w_i1..w_in.
void write_dig_csv(const std::string& file, const Assembly& assembly, const Dig& dig);

}  // namespace blockplan
