// Loop tracing: the prepared trimming loops cut at the lattice lines into chains, one per run
// of a loop through a cell, with every loop/lattice-line crossing computed once and shared by
// the two cells beside it (so neighbouring cell polygons meet exactly).
#ifndef LatticeTriangulation_LoopTracer_h
#define LatticeTriangulation_LoopTracer_h

#include "Geometry.h"
#include "Lattice.h"
#include "TrimLoops.h"

#include <cstdint>
#include <vector>

namespace lattice
{

/// A maximal run of a loop inside one cell: from the crossing where the loop enters the cell
/// to the crossing where it leaves, or a whole loop that never leaves the cell (Closed).
struct Chain
{
  std::int64_t Cell = 0;
  std::size_t Begin = 0; // range of its point ids (TracedLoops::PointsOf)
  std::size_t End = 0;
  bool Closed = false;
  /// Lattice lines of the entry and exit crossings: 2 * line for the vertical line
  /// u = U(line), 2 * line + 1 for the horizontal line v = V(line); -1 for closed chains.
  std::int32_t EntryLine = -1;
  std::int32_t ExitLine = -1;
  /// Where the entry/exit crossing sits on the infinitesimally shifted lattice line, relative
  /// to its computed point: the crossing of line u = U - e is at v0 + e * Shift (and of
  /// v = V - e' at u0 + e' * Shift). It orders crossings that coincide on a cell side, e.g.
  /// the two crossings of a loop that touches a lattice line at a vertex.
  double EntryShift = 0.0;
  double ExitShift = 0.0;
};

/// A point lying exactly on a lattice edge (a crossing, or a loop vertex on a lattice line),
/// other than a lattice node. Both cells sharing the edge insert it into their polygons, so
/// the mesh is conforming even where a loop runs along or touches a lattice line.
struct EdgePoint
{
  std::int64_t Edge; // see EdgeKey
  double T;          // coordinate along the edge (v on vertical lines, u on horizontal ones)
  std::int64_t Id;
  bool operator<(const EdgePoint& o) const
  {
    return Edge != o.Edge ? Edge < o.Edge : (T != o.T ? T < o.T : Id < o.Id);
  }
};

/// Key of the edge of vertical line `line` between rows `rowOrColumn` and `rowOrColumn + 1`
/// (vertical) or of horizontal line `line` between columns `rowOrColumn` and `+ 1`.
inline std::int64_t EdgeKey(bool vertical, int line, int rowOrColumn)
{
  return ((static_cast<std::int64_t>(line) << 32) | static_cast<std::uint32_t>(rowOrColumn)) * 2 +
    (vertical ? 0 : 1);
}

/// The loops cut at the lattice lines, read through per-cell and per-line views. Point ids
/// below Lattice::NumberOfNodes() are lattice nodes; the others are loop vertices and
/// crossings (ExtraPoint). Points that coincide exactly share one id: a crossing at a loop
/// vertex is that vertex, a crossing or loop vertex at a lattice node is that node. Points on
/// lattice lines lie exactly on them.
class TracedLoops
{
public:
  explicit TracedLoops(const Lattice& lattice);

  const Lattice& Grid() const { return *this->Lat; }
  /// Coordinates of a point id.
  Vec2 Point(std::int64_t id) const;
  std::size_t NumberOfExtraPoints() const { return this->ExtraPoints.size(); }
  /// Node ids plus extra points: every id is below this.
  std::int64_t NumberOfIds() const;

  /// The chains of cell `cell` (j * NU + i), in loop order; of row j, by cell.
  Span<const Chain> ChainsInCell(std::int64_t cell) const;
  Span<const Chain> ChainsInRow(int j) const;
  /// The point ids of a chain, from its entry to its exit.
  Span<const std::int64_t> PointsOf(const Chain& chain) const;
  /// Every chain point id (nodes among them are loop points).
  Span<const std::int64_t> AllChainPoints() const { return this->ChainPoints; }

  /// Columns where loops cross horizontal line j, sorted: the lattice nodes of that line are
  /// inside by the even-odd rule when an odd number of crossings lie left of them.
  Span<const int> CrossingColumns(int j) const;
  /// Whether node (i, j) is inside (parity of CrossingColumns(j) below i).
  bool NodeInside(int i, int j) const;

  /// Points on lattice edges, sorted; those of one edge.
  Span<const EdgePoint> AllEdgePoints() const { return this->EdgePoints; }
  Span<const EdgePoint> PointsOnEdge(std::int64_t edgeKey) const;
  /// The cells whose boundary holds such points, in increasing order (walked along a row).
  Span<const std::int64_t> CellsWithEdgePointsSorted() const
  {
    return { this->CellsWithEdgePoints.data(), this->CellsWithEdgePoints.size() };
  }

private:
  friend class LoopTracer;
  const Lattice* Lat;
  std::vector<Vec2> ExtraPoints;
  std::vector<std::int64_t> ChainPoints;
  std::vector<Chain> Chains;                // sorted by cell, then in loop order
  std::vector<std::size_t> RowChainOffsets; // chains of row j: [offsets[j], offsets[j + 1])
  std::vector<int> Crossings;               // columns, grouped by horizontal line, sorted
  std::vector<std::size_t> LineCrossingOffsets;
  std::vector<EdgePoint> EdgePoints;             // sorted, unique
  std::vector<std::int64_t> CellsWithEdgePoints; // sorted, unique
};

/// Moves loop vertices within the rounding level of a lattice line exactly onto it (they are
/// taken to lie on it, and a vertex a few ulps off would make its cell's polygon cross
/// itself); drops repeats and loops left without area.
void SnapToLatticeLines(const Lattice& grid, std::vector<Loop>& loops);

/// Cuts prepared loops (region on the left, see PrepareLoops) at the lattice lines.
TracedLoops TraceLoops(const Lattice& lattice, Span<const Loop> loops);

} // namespace lattice

#endif
