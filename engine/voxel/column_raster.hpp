// Internal: a closed mesh cut by a lattice of vertical (z) lines into the spans where each line is
// inside the solid. Shared by voxelisation (one line per voxel column) and the overlap check.
//
// Watertight by construction: a line that passes exactly through an edge or a vertex is counted by
// exactly one of the triangles on either side (a top-left style tie rule on canonically ordered
// edges), so a line never slips between two triangles nor is counted twice; on silhouette edges the
// front and back triangle agree, and their crossings cancel. Spans are half-open [enter, exit): of two
// solids that touch on a face, a point on the face belongs to the upper one only, so touching parts
// never share a voxel centre.
#pragma once

#include <cstdint>
#include <vector>

#include "blockplan/mesh.hpp"

namespace blockplan::detail {

/// Lines along `axis` through (u, v) = (xs[i], ys[j]), both ascending, where (u, v, w) is the
/// cyclic relabelling of (x, y, z) that makes `axis` the w direction: axis 2 (z) → (x, y, z),
/// axis 0 (x) → (y, z, x), axis 1 (y) → (z, x, y). Cyclic relabelling is a rotation, so outward
/// stays outward. Callers pass coordinates computed exactly as their grid computes them (e.g.
/// OctoMap's keyToCoord), so neighbouring parts test identical lines.
struct ColumnLattice {
  std::vector<double> xs, ys;
  int axis = 2;
  std::size_t column_count() const { return xs.size() * ys.size(); }
  std::size_t index(std::size_t i, std::size_t j) const { return j * xs.size() + i; }
};

struct Span {
  double enter, exit;  ///< range along the axis inside the solid, enter < exit
};

/// Spans of every column, in column order (index() above), each column's spans sorted and disjoint.
struct ColumnSpans {
  std::vector<std::uint32_t> first;  ///< column c owns spans[first[c] .. first[c+1])
  std::vector<Span> spans;
  std::size_t begin(std::size_t column) const { return first[column]; }
  std::size_t end(std::size_t column) const { return first[column + 1]; }
};

/// Cuts `mesh` (closed, outward oriented) by the lattice. Cost O(triangles + crossings).
ColumnSpans cut_columns(const TriMesh& mesh, const ColumnLattice& lattice);
/// The same into `out`, reusing its storage.
void cut_columns(const TriMesh& mesh, const ColumnLattice& lattice, ColumnSpans& out);
/// Frees the calling thread's scratch, which cut_columns keeps between calls (about 100 bytes a
/// column of the largest lattice the thread cut: the voxeliser cuts in bands of 2^18 columns, so
/// about 26 MB at most there; the overlap check's lattices are bounded by its columns across).
void release_cut_scratch();

}  // namespace blockplan::detail
