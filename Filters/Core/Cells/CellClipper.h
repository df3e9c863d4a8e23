// Cell clipping: the polygons "cell ∩ region" of one lattice cell, from the chains the loop
// tracer left in it, the cell's corners (moved by node snapping where it did) and the points
// lying on its sides.
#ifndef LatticeTriangulation_CellClipper_h
#define LatticeTriangulation_CellClipper_h

#include "CellSides.h"
#include "Lattice.h"
#include "LoopTracer.h"
#include "NodeSnapper.h"

#include <cstdint>
#include <vector>

namespace lattice
{

/// The polygons of one cut cell: counter-clockwise outer boundaries, each with the clockwise
/// holes that lie inside it.
struct CellPolygons
{
  std::vector<Ring> Outers;
  std::vector<std::vector<Ring>> Holes; // Holes[k] belong to Outers[k]
  void Clear()
  {
    this->Outers.clear();
    this->Holes.clear();
  }
};

class CellClipper
{
public:
  /// Clips against `traced`, with the lattice corners where `nodes` put them, and the points
  /// `sides` adds on the cells' sides (SplitCellSides; may be null), inserted like the traced
  /// points on lattice edges. All are only read, and must outlive the clipper.
  CellClipper(
    const TracedLoops& traced, const NodeAliases& nodes, const SidePoints* sides = nullptr);

  /// Builds the polygons of cell (i, j) from its chains. `cellInside` is the even-odd status
  /// of the cell's corners when no chain crosses its boundary. Open chains are joined along
  /// the cell boundary counter-clockwise (the region is on their left), closed ones become
  /// outer boundaries or holes by orientation; points on the cell's sides are inserted.
  void Clip(int i, int j, Span<const Chain> chains, bool cellInside, CellPolygons& polygons);

private:
  struct BoundaryEvent
  {
    int Side;    // 0 bottom, 1 right, 2 top, 3 left: counter-clockwise from the lower left
    double Key;  // increases counter-clockwise along the side
    double Key2; // breaks ties of Key (coinciding crossings), also counter-clockwise
    bool Entry;  // chain starts here (else the chain ends here)
    std::size_t ChainIndex;
  };
  BoundaryEvent MakeEvent(int i, int j, std::int64_t id, std::int32_t line, double shift,
    bool entry, std::size_t chain) const;
  void AppendChain(const Chain& chain, Ring& ring) const;
  void CollectChains(int i, int j, Span<const Chain> chains, std::vector<Ring>& closedCcw,
    std::vector<Ring>& closedCw);
  void WalkBoundary(
    Span<const Chain> chains, const std::int64_t (&corner)[4], std::vector<Ring>& outers);
  void InsertEdgePoints(int i, int j, const std::int64_t (&corner)[4], Ring& ring) const;

  const TracedLoops& Traced;
  const NodeAliases& Nodes;
  const SidePoints* Sides = nullptr;
  std::vector<BoundaryEvent> Events;
  std::vector<char> Used;
  std::vector<std::size_t> ExitPos; // WalkBoundary's
  mutable Ring Inserted;            // InsertEdgePoints' buffer
};

/// Each hole goes to the smallest outer boundary that contains it, probed at a hole vertex
/// that is not on that boundary; holes in no outer boundary are dropped.
void AssignHoles(std::vector<Ring>& holes, CellPolygons& polygons);

} // namespace lattice

#endif
