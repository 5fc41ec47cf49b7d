// Generated assemblies from 10 to 10,000 parts, deterministic for a seed, each with a known
// feasible disassembly by straight-line translations (top down). Parts touch exactly and never
// overlap; part 0 is the base, always the largest.
#pragma once

#include <cstdint>
#include <string>

#include "blockplan/cases.hpp"
#include "blockplan/name_table.hpp"

namespace blockplan {

enum class GeneratedKind {
  module_grid,  ///< a base plate carrying a grid of module boxes (tray, board, chips, lid), bridges
                ///< spanning neighbouring modules, antennas on some
  tower,        ///< towers of plates on posts whose ends sit in blind holes: deep precedence stacks
  bricks,       ///< running-bond brick walls, studs in recesses: most single bricks are locked
  frame,        ///< a lattice of cube cells, beams in the sockets of corner blocks, neighbouring cells
                ///< sharing beams: every part is locked alone, layers lift off as groups
};
template <>
struct EnumNames<GeneratedKind> {
  static constexpr NameTable<GeneratedKind, 4> table{"kind",
                                                     {{{GeneratedKind::module_grid, "module-grid"},
                                                       {GeneratedKind::tower, "tower"},
                                                       {GeneratedKind::bricks, "bricks"},
                                                       {GeneratedKind::frame, "frame"}}}};
};

struct GenerateRequest {
  GeneratedKind kind = GeneratedKind::module_grid;
  /// wanted part count, 10..10,000; the result is within ±10%, except for a frame: the lattice
  /// nearest it (20 parts at the least; 20, 32, 44, 51, 56, 70, 81, … in the small sizes)
  int parts = 100;
  std::uint64_t seed = 1;  ///< same seed, same assembly, on any machine
};

/// Builds the assembly in memory (no files). Throws Error(usage) for a part count out of range.
Case generate(const GenerateRequest& request);

}  // namespace blockplan
