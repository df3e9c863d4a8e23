// Steiner points on the sides of cut cells, placed once for both cells beside a side so that
// the mesh stays conforming: quality refinement may then open thin triangles along lattice
// lines too (a trim vertex close to a long cell side, a trim leaving a side at a shallow
// angle), which it could not do by adding points inside the cell alone.
#ifndef LatticeTriangulation_CellSides_h
#define LatticeTriangulation_CellSides_h

#include "LoopTracer.h"
#include "NodeSnapper.h"
#include "Parallel.h"

#include <cstdint>
#include <vector>

namespace lattice
{

/// Points on lattice edges, as EdgePoint (sorted by edge, then along it), with their
/// coordinates; ids are FirstId, FirstId + 1, ... in the order of Positions.
struct SidePoints
{
  std::int64_t FirstId = 0;
  std::vector<EdgePoint> Points;
  std::vector<Vec2> Positions; // of id FirstId + k
  /// The points of one edge (EdgeKey), sorted along it.
  Span<const EdgePoint> OnEdge(std::int64_t edgeKey) const;
  bool Empty() const { return this->Points.empty(); }
};

/// Stage "split cell sides": every lattice edge between two cells that loops pass through (or
/// on the domain border, beside one) is cut into pieces at its points (crossings, loop vertices
/// on it), and each piece not ending at a node that snapping moved is bisected while a loop
/// point of those cells lies in its diametral circle (Ruppert's encroachment, decided before
/// the cells are triangulated, so both cells take the same points) or it is longer than 3
/// times the distance from its nearer end to the nearest other loop point (grading away from
/// small features), at most `maxDepth` times. Cells no loop passes through get no point on
/// their sides: full cells keep their two triangles. Ids start at `firstId`. Bands of rows run
/// through `parallel` (empty: serially); the result does not depend on it.
SidePoints SplitCellSides(const TracedLoops& traced, const NodeAliases& nodes, std::int64_t firstId,
  const ParallelFor& parallel = ParallelFor(), int maxDepth = 6);

} // namespace lattice

#endif
