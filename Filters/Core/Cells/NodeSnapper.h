// Node snapping, against slivers: a lattice node closer than a fraction of a cell edge to a
// trim point on one of its four edges is moved onto the nearest such point, where the polygons
// of the four cells around it stay simple and cover the same area. The trims do not change,
// area is conserved and the mesh stays conforming; triangles of those cells may reach past
// their cell, along the lattice line, by at most that distance. Nodes that are trim points
// stay.
#ifndef LatticeTriangulation_NodeSnapper_h
#define LatticeTriangulation_NodeSnapper_h

#include "LoopTracer.h"
#include "Parallel.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace lattice
{

/// Where lattice nodes are meshed: the node itself, or the trim point it was moved to.
class NodeAliases
{
public:
  /// The id node `node` is meshed as.
  std::int64_t Of(std::int64_t node) const;
  /// Whether a corner of `cell` was moved (its polygons must then be clipped even when no
  /// loop passes through it).
  bool MovedCorner(std::int64_t cell) const;
  /// Every such cell, in increasing order (after FinishCells).
  Span<const std::int64_t> CellsWithMovedCornersSorted() const
  {
    return { this->CellsWithMovedCorners.data(), this->CellsWithMovedCorners.size() };
  }
  bool Empty() const { return this->Moves.empty(); }
  std::size_t NumberOfMoves() const { return this->Moves.size(); }

  /// Moves node onto point id `to` (used while snapping).
  void Move(std::int64_t node, std::int64_t to);
  void Undo(std::int64_t node);
  /// Marks the (up to four) cells around node (i, j) of `grid` as having a moved corner.
  void MarkCellsAround(const Lattice& grid, int i, int j);
  void FinishCells();

private:
  std::vector<std::pair<std::int64_t, std::int64_t>> Moves; // (node, point id), by node
  std::vector<std::int64_t> CellsWithMovedCorners;          // sorted, unique after FinishCells
};

/// Chooses the node moves for `traced` with snap distance `fraction` of a cell edge (0 = none).
/// Moves are decided in node order, each seeing those kept before it; the ones no earlier move
/// can affect are judged through `parallel` (empty: serially), with the same result.
NodeAliases SnapNodes(
  const TracedLoops& traced, double fraction, const ParallelFor& parallel = ParallelFor());

} // namespace lattice

#endif
