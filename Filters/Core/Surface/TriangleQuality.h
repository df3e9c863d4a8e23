// Triangle quality of a lattice mesh: the share of triangles with a small smallest angle
// (under 10 degrees by default) that the input does NOT force (issue 10, item 3).
//
// Every triangle lies in one lattice cell, and a cell's triangles cover the polygon
// "cell ∩ region". From the mesh alone, per cell: the cell polygon's boundary edges are the
// edges used by exactly one triangle of that cell; its polygon vertices are the ends of those
// edges; the polygon angle at a vertex is, per wedge (a connected fan of the cell's triangles
// around the vertex, joined across edges used by exactly two of them), the sum of the triangle
// angles at the vertex in that fan. A triangle whose smallest angle is under SmallAngle is
// FORCED when
//  (a) one of its corners is a polygon vertex whose polygon angle (of the corner's wedge) is
//      under SmallAngle: a sharp trim corner, or a trim meeting a lattice line at a shallow
//      angle;
//  (b) it lies at a polygon edge that may not be split and that a polygon vertex hovers over.
//      Refinement (constrained Delaunay, Ruppert) may add points inside a cell and on trim
//      segments, never on lattice lines (shared with the neighbouring cell). So the FIXED edges
//      of cell (i, j) are its polygon edges with both ends exactly (==) on one side line
//      u = U(i), u = U(i+1), v = V(j) or v = V(j+1); with QualityOptions::TrimEdgesFixed (a
//      B-rep face, whose trims are shared with the neighbouring face) every polygon edge. A
//      polygon vertex p of the cell, not an end of the fixed edge e = (a, b) (L = |e|), HOVERS
//      over e when it is strictly on the region's side of e (the side of the cell's triangle on
//      e), its foot on the line of e is strictly inside e, x from a and L - x from b, and its
//      distance d from that line is under tan(SmallAngle) * min(x, L - x) (p in the open half
//      rhombus over e, of height tan(SmallAngle) * L / 2). Proof that this forces: any
//      triangulation adding no point on e has a triangle (a, b, q) on e that leaves p outside
//      (or q = p), so its angle at a is at most atan(d / x) or its angle at b at most
//      atan(d / (L - x)), both under SmallAngle. A cell side piece e is also forced when the
//      polygon is FLAT over it: every polygon vertex strictly lower than tan(SmallAngle) * L / 2
//      over e's line on the region's side (a strip between a lattice line and a trim running
//      beside it). Proof: a triangle on e with both base angles at least SmallAngle has its
//      apex at least L / (cot + cot) >= tan(SmallAngle) * L / 2 over e, and every point of the
//      polygon, Steiner points included, lies in the hull of its vertices, lower. Forced, per
//      hovered (or flat) e: the cell's triangle on e, and, as refinement may move the bad
//      angle, every small triangle of the cell with a corner at a, at b or at a vertex
//      hovering over e whose three corners are all within distance L (<=) of e's midpoint;
//  (c) the lattice cell's own two triangles (split along its lower-left to upper-right
//      diagonal) have a smallest angle under SmallAngle (cell aspect).
// Angles are measured in (u,v), or, given 3D positions per mesh point, in 3D: then (a) uses 3D
// angles and (c) the cell corners' 3D positions from `cellCorners3` (the (u,v) cell when that
// is not given); (b) is always in (u,v) (the lattice is planar), only which triangles are small
// is then measured in 3D. Angle comparisons are strict: an angle of exactly SmallAngle is not
// small, a vertex at exactly d = tan(SmallAngle) * min(x, L - x) does not hover.
//
// Cost: O(n) for the angles plus O(k log k) for each cell holding k triangles of which at least
// one is small (edges sorted per cell, wedges by union-find), so O(n log n) in all; no pairwise
// search. (b): the cell's polygon vertices sorted by u and by v; each fixed edge looks only at
// the vertices in the bounding box of its half rhombus, through whichever is cheapest of the u
// range, the v range (binary searches; for side pieces, which do not overlap along a side,
// the along-side range sums to O(k)) and, with TrimEdgesFixed, a sparse bucket grid of the
// median polygon edge length (the box's columns of buckets, each a binary search).
#ifndef LatticeTriangulation_TriangleQuality_h
#define LatticeTriangulation_TriangleQuality_h

#include "Lattice.h"
#include "PlanarMesh.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace lattice
{

struct QualityOptions
{
  double SmallAngle = 10.0; // degrees: a triangle is small when its smallest angle is under it
  // Clause (b): trim segments may not be split either (a B-rep model face, whose trims are shared
  // with the neighbouring face), so every polygon edge is fixed, not only the cell side pieces.
  bool TrimEdgesFixed = false;
  bool KeepAngles = false; // keep every triangle's smallest angle, sorted, in the report
};

/// Forced-clause bits written per triangle to MeasureQuality's `forced` (0 when the triangle is
/// not small or not forced).
enum QualityClause : unsigned char
{
  ForcedSharpCorner = 1, // (a)
  ForcedNearVertex = 2,  // (b): a vertex hovering over a fixed edge (name kept)
  ForcedCellAspect = 4   // (c)
};

struct QualityReport
{
  std::size_t Triangles = 0;
  std::size_t Small = 0;       // smallest angle under SmallAngle
  std::size_t SmallForced = 0; // of those, forced by (a), (b) or (c)
  // Small triangles each clause applies to (a triangle may count under several).
  std::size_t ForcedBySharpCorner = 0;
  std::size_t ForcedByNearVertex = 0; // (b) (name kept: a vertex hovering over a fixed edge)
  std::size_t ForcedByCellAspect = 0;
  // Smallest angles, degrees (the n/100-th and n/2-th of the n sorted; 0 with no triangle;
  // NaN after a Merge of reports that do not keep their angles).
  double Minimum = 0.0;
  double Percentile1 = 0.0;
  double Median = 0.0;
  std::vector<float> Angles; // sorted, when QualityOptions::KeepAngles

  std::size_t SmallNotForced() const { return this->Small - this->SmallForced; }
  /// Percent of all triangles that are small and not forced (0 with no triangle).
  double ShareSmallNotForced() const;
  /// Percent of all triangles that are small (0 with no triangle).
  double ShareSmall() const;
};

/// Adds `b` to `a`: counts summed, minimum of the minima; when both keep their angles (or one
/// of them is empty) the angles are merged and the percentiles recomputed, else these are NaN.
void Merge(QualityReport& a, const QualityReport& b);

/// The report over `mesh` on `grid` (see the top of this file). `points3`: 3 coordinates per
/// mesh point to measure angles in 3D (null: in (u,v)); `cellCorners3`: the 3D corners of cell
/// (i, j) in the order (i,j), (i+1,j), (i+1,j+1), (i,j+1), for (c) in 3D mode. `forced`, when
/// given, receives the QualityClause bits of each triangle. Triangles whose cell index is not
/// a cell of `grid` are measured but never forced.
template<typename Index>
QualityReport MeasureQuality(const BasicPlanarMesh<Index>& mesh, const Lattice& grid,
  const QualityOptions& options, const double* points3 = nullptr,
  const std::function<std::array<std::array<double, 3>, 4>(int, int)>& cellCorners3 = {},
  std::vector<unsigned char>* forced = nullptr);

/// The same with single-precision 3D points (not null).
template<typename Index>
QualityReport MeasureQuality(const BasicPlanarMesh<Index>& mesh, const Lattice& grid,
  const QualityOptions& options, const float* points3,
  const std::function<std::array<std::array<double, 3>, 4>(int, int)>& cellCorners3 = {},
  std::vector<unsigned char>* forced = nullptr);

/// (u,v) angles, written with an explicit nullptr.
template<typename Index>
QualityReport MeasureQuality(const BasicPlanarMesh<Index>& mesh, const Lattice& grid,
  const QualityOptions& options, std::nullptr_t,
  const std::function<std::array<std::array<double, 3>, 4>(int, int)>& cellCorners3 = {},
  std::vector<unsigned char>* forced = nullptr)
{
  return MeasureQuality(
    mesh, grid, options, static_cast<const double*>(nullptr), cellCorners3, forced);
}

extern template QualityReport MeasureQuality(const BasicPlanarMesh<std::int32_t>&, const Lattice&,
  const QualityOptions&, const double*,
  const std::function<std::array<std::array<double, 3>, 4>(int, int)>&,
  std::vector<unsigned char>*);
extern template QualityReport MeasureQuality(const BasicPlanarMesh<std::int64_t>&, const Lattice&,
  const QualityOptions&, const double*,
  const std::function<std::array<std::array<double, 3>, 4>(int, int)>&,
  std::vector<unsigned char>*);
extern template QualityReport MeasureQuality(const BasicPlanarMesh<std::int32_t>&, const Lattice&,
  const QualityOptions&, const float*,
  const std::function<std::array<std::array<double, 3>, 4>(int, int)>&,
  std::vector<unsigned char>*);
extern template QualityReport MeasureQuality(const BasicPlanarMesh<std::int64_t>&, const Lattice&,
  const QualityOptions&, const float*,
  const std::function<std::array<std::array<double, 3>, 4>(int, int)>&,
  std::vector<unsigned char>*);

} // namespace lattice

#endif
