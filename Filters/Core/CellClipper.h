// Cell clipping: cuts the trimming loops at the lattice lines and builds, for every cell the
// loops touch, the polygons "cell ∩ region".
//
// Each loop/lattice-line crossing is computed once and becomes one point that both
// neighbouring cells use, so neighbouring cell polygons meet exactly.
#ifndef LatticeTriangulation_CellClipper_h
#define LatticeTriangulation_CellClipper_h

#include "Lattice.h"
#include "TrimLoops.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace lattice
{

/// A maximal run of a loop inside one cell: from the crossing where the loop enters the cell
/// to the crossing where it leaves, or a whole loop that never leaves the cell (Closed).
struct Chain
{
  std::int64_t Cell = 0;
  std::size_t Begin = 0; // range in TracedLoops::ChainPoints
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
  std::int64_t Edge; // see TracedLoops::EdgeKey
  double T;          // coordinate along the edge (v on vertical lines, u on horizontal ones)
  std::int64_t Id;
  bool operator<(const EdgePoint& o) const
  {
    return Edge != o.Edge ? Edge < o.Edge : (T != o.T ? T < o.T : Id < o.Id);
  }
};

/// The loops cut at the lattice lines. Point ids below Lattice::NumberOfNodes() are lattice
/// nodes; id NumberOfNodes() + k is ExtraPoints[k] (a loop vertex or a crossing). Points that
/// coincide exactly share one id: a crossing at a loop vertex is that vertex, a crossing or
/// loop vertex at a lattice node is that node.
struct TracedLoops
{
  std::vector<Vec2> ExtraPoints;
  std::vector<std::int64_t> ChainPoints;
  std::vector<Chain> Chains; // sorted by cell, then in loop order
  /// Crossings with each horizontal line: (line j, column) pairs, sorted; they classify
  /// the lattice nodes by the even-odd rule along that line.
  std::vector<std::pair<int, int>> HorizontalCrossings;
  /// Points on lattice edges, sorted and unique; and the cells (index j * NU + i) whose
  /// boundary holds one of them, sorted and unique.
  std::vector<EdgePoint> EdgePoints;
  std::vector<std::int64_t> CellsWithEdgePoints;
  /// Rounding level of computed coordinates along u and v: points this close to a lattice
  /// line count as on it.
  double RoundU = 0.0;
  double RoundV = 0.0;
  /// Lattice nodes moved onto a nearby trim point on one of their edges (see
  /// CellClipper::SnapNodes): (node, point id) pairs sorted by node.
  std::vector<std::pair<std::int64_t, std::int64_t>> NodeAlias;
  /// The id a lattice node is meshed as: itself, or the point it was snapped to.
  std::int64_t Alias(std::int64_t node) const
  {
    if (this->NodeAlias.empty())
    {
      return node;
    }
    auto it = std::lower_bound(this->NodeAlias.begin(), this->NodeAlias.end(),
      std::pair<std::int64_t, std::int64_t>(node, -1));
    return it != this->NodeAlias.end() && it->first == node ? it->second : node;
  }

  /// Key of the edge of vertical line `line` between rows `row` and `row + 1` (vertical) or
  /// of horizontal line `line` between columns `row` and `row + 1`.
  static std::int64_t EdgeKey(bool vertical, int line, int rowOrColumn)
  {
    return ((static_cast<std::int64_t>(line) << 32) | static_cast<std::uint32_t>(rowOrColumn)) * 2 +
      (vertical ? 0 : 1);
  }
};

/// Rounding level of computed coordinates along u and v for `grid`: relative to the cell size
/// and to the coordinates' magnitude (interpolated points are off by a few ulps of the latter).
void RoundingLevel(const Lattice& grid, double& roundU, double& roundV);

/// Moves loop vertices within the rounding level of a lattice line exactly onto it (they are
/// taken to lie on it, and a vertex a few ulps off would make its cell's polygon cross
/// itself); drops repeats and loops left without area.
void SnapToLatticeLines(const Lattice& grid, std::vector<Loop>& loops);

/// Cuts prepared loops (region on the left) at the lattice lines.
void TraceLoops(const Lattice& lattice, Span<const Loop> loops, TracedLoops& traced);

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
  CellClipper(const Lattice& lattice, const TracedLoops& traced);

  /// Builds the polygons of cell (i, j) from its chains [first, last) in traced.Chains.
  /// `cellInside` is the even-odd status of the cell's corners when no chain crosses its
  /// boundary.
  void Clip(
    int i, int j, std::size_t first, std::size_t last, bool cellInside, CellPolygons& polygons);

  /// Coordinates of a point id.
  Vec2 Point(std::int64_t id) const;

  /// Against slivers: a lattice node closer than `fraction` of the edge length to a trim point
  /// on one of its four edges is moved onto the nearest such point, when the polygons of the
  /// four cells around it stay simple. The trims do not change, area is conserved and the mesh
  /// stays conforming; triangles of those cells may reach past their cell, along the lattice
  /// line, by at most that distance. Nodes that are trim points stay. Updates
  /// traced.NodeAlias and traced.CellsWithEdgePoints.
  void SnapNodes(double fraction, TracedLoops& traced);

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
  void InsertEdgePoints(int i, int j, const std::int64_t (&corner)[4], Ring& ring) const;
  bool CellStaysSimple(int i, int j, double& area);

  const Lattice& Grid;
  const TracedLoops& Traced;
  std::vector<BoundaryEvent> Events;
  std::vector<char> Used;
};

} // namespace lattice

#endif
