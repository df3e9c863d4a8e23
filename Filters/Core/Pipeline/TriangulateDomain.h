// The planar half of the pipeline: the lattice triangulation of a trimmed (u,v) domain
// (Sadoyan et al., CAD 38, 2006). Cells wholly inside the region become two triangles, cells
// cut by the trimming loops become the polygons "cell ∩ region", triangulated; every triangle
// lies in one lattice cell. The stages, in order (docs/architecture.md):
//   prepare loops -> snap loops to lattice lines -> trace loops -> snap nodes ->
//   clip and triangulate cells -> compact points.
// MeshTrimmedSurface runs these after choosing the lattice, then lifts the result onto the
// surface; tests of the planar method call TriangulateDomain directly.
#ifndef LatticeTriangulation_TriangulateDomain_h
#define LatticeTriangulation_TriangulateDomain_h

#include "Buffer.h"
#include "CellSides.h"
#include "Diagnostics.h"
#include "Lattice.h"
#include "LoopTracer.h"
#include "MeshOptions.h"
#include "NodeSnapper.h"
#include "PlanarMesh.h"
#include "TrimLoops.h"

#include <cstdint>
#include <vector>

namespace lattice
{

/// Rough peak memory of a run, for refusing resolutions the machine cannot hold.
std::uint64_t EstimateMemoryBytes(int nu, int nv);

/// Whether `options` (an NU x NV lattice over its domain) are valid and fit in memory; says
/// why not in `diagnostics`.
bool ValidateLattice(const MeshOptions& options, Diagnostics& diagnostics);

/// Whether every point id, cell index and connectivity offset of the mesh of `loops` on an
/// NU x NV lattice is sure to fit in 32 bits (a bound on the number of crossings is used, and
/// on the Steiner points refinement may add: at most steinerPerVertex per polygon vertex plus 8
/// per cut cell, and the side points). With the domain, the crossings are counted per segment
/// (else every segment may cross every line).
bool FitsInt32(int nu, int nv, Span<const Loop> loops, double steinerPerVertex = 0.0,
  const Domain* domain = nullptr);

/// Lattice rows [Begin, End) of cells.
struct RowBand
{
  int Begin = 0;
  int End = 0;
};

/// The rows of piece `piece` of `pieces` on a lattice of `nv` rows: equal bands in order
/// (empty when there are more pieces than rows).
RowBand PieceRows(int piece, int pieces, int nv);

/// The triangles of every cell, before compaction: ids of lattice nodes and traced points,
/// numbered sparsely, then of the Steiner points refinement added, from
/// TracedLoops::NumberOfIds() on (Index holds them all: FitsInt32 counts every lattice node),
/// and the cell of each triangle.
template<typename Index>
struct CellTriangles
{
  Buffer<Index> Triangles;
  Buffer<Index> Cells;
  std::vector<Vec2> SteinerPoints; // id = traced.NumberOfIds() + index
};

/// Stage "clip and triangulate cells": full cells become two triangles, cut cells (chains,
/// points on their sides or moved corners) their clipped polygons, triangulated: as a
/// constrained Delaunay triangulation refined towards options.CutCellMinimumAngle (Steiner
/// points inside the cell, never on its sides), or, when that is 0 or the polygon defeats the
/// CDT (rings crossing themselves), by ear clipping and flips. Row by row, cells in order.
/// Returns false when progress asked to abort.
/// `sides`: points on the cells' sides (SplitCellSides, ids from traced.NumberOfIds() on),
/// which become the first Steiner points.
/// Only the rows of the options' piece (PieceRows).
template<typename Index>
bool ClipAndTriangulateCells(const TracedLoops& traced, const NodeAliases& nodes,
  const MeshOptions& options, CellTriangles<Index>& out, const SidePoints* sides = nullptr);

/// Stage "compact points": keeps the points the triangles use, numbered in id order (lattice
/// nodes row-major first), and renumbers the triangles.
template<typename Index>
void CompactPoints(const TracedLoops& traced, CellTriangles<Index>& cells,
  BasicPlanarMesh<Index>& mesh, const ParallelFor& parallel = ParallelFor());

/// The whole lattice, no trims: every node in row-major order, two triangles per cell; for a
/// piece, its rows of cells and the node lines around them. Returns false when progress asked
/// to abort.
template<typename Index>
bool MeshFullLattice(const Lattice& grid, const MeshOptions& options, BasicPlanarMesh<Index>& mesh);

/// Triangulates the region of `loops` (even-odd rule; no loops = the whole domain) on the
/// options' NU x NV lattice: the stages above, in order. On error, `mesh` is empty and
/// `diagnostics` says why.
void TriangulateDomain(
  const MeshOptions& options, Span<const Loop> loops, PlanarMesh& mesh, Diagnostics& diagnostics);
void TriangulateDomain(
  const MeshOptions& options, Span<const Loop> loops, PlanarMesh32& mesh, Diagnostics& diagnostics);

} // namespace lattice

#endif
