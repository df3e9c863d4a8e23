// Every geometric tolerance of the core in one place: the rounding level of computed (u,v)
// coordinates, at which points count as on a lattice line, on a segment or as one point, the
// relative tolerances of the area checks, trim-curve sampling and degenerate normals. (The
// stopping rules of numerical searches, such as the density's bisections, stay with them.)
#ifndef LatticeTriangulation_Tolerances_h
#define LatticeTriangulation_Tolerances_h

#include <algorithm>
#include <cmath>

namespace lattice
{
namespace tolerance
{

/// Rounding level of coordinates computed on a lattice whose cells are `cellSize` wide over
/// the range [lo, hi] of one parameter: relative to the cell size and to the coordinates'
/// magnitude (interpolated crossings are off by a few ulps of the latter). Points this close
/// to a lattice line count as on it, crossings this close to a node or a vertex are it.
inline double LatticeRounding(double cellSize, double lo, double hi)
{
  return 1e-12 * cellSize + 1e-14 * (std::abs(lo) + std::abs(hi));
}

/// At least LatticeRounding of every lattice on the domain [u0, u1] x [v0, v1], in both
/// directions (the coarsest cell is the domain itself; the cell-size term has a factor 2 to
/// spare, the magnitude term none when |lo| and |hi| are alike). Loop preparation takes
/// vertices this close to a segment as on it, so that what it leaves apart the lattice stages
/// do not make one. Tested against LatticeRounding (Testing/Core/TestPipeline.cxx).
inline double DomainRounding(double u0, double u1, double v0, double v1)
{
  return 2.0 *
    (1e-12 * std::max(u1 - u0, v1 - v0) +
      1e-14 * std::max({ std::abs(u0), std::abs(u1), std::abs(v0), std::abs(v1) }));
}

/// A triangulated cell polygon is accepted when its triangles' area is within this fraction
/// of the polygon's (the sum of its rings' absolute areas).
constexpr double PolygonAreaCheck = 1e-9;

/// A node move (node snapping) is kept when the four cells around the node cover the same
/// area to this fraction of a cell's area.
constexpr double SnapAreaCheck = 1e-9;

/// An edge flip must raise the smaller of the two triangles' smallest angles by this many
/// radians, so that flipping ends despite rounding.
constexpr double FlipAngleMargin = 1e-9;

/// Trim curves are sampled to the chordal tolerance, or to this fraction of the surface's size
/// when none is set, and never finer than TrimCurveFloor of it (finer only costs time and
/// memory); in (u,v) the sampled loop stays within TrimCurveParametric of the domain diagonal.
constexpr double TrimCurveDefault = 1e-4;
constexpr double TrimCurveFloor = 1e-10;
constexpr double TrimCurveParametric = 1e-3;

/// A normal S_u x S_v shorter than this fraction of |S_u| |S_v| is taken as undefined (a pole
/// or an apex), and the normal of a point nudged towards the domain centre is used.
constexpr double DegenerateNormal = 1e-12;

/// Steps of the central differences, as fractions of the domain's size: first derivatives of
/// surfaces without them, and second derivatives from first ones.
constexpr double FirstDerivativeStep = 1e-6;
constexpr double SecondDerivativeStep = 1e-4;

} // namespace tolerance
} // namespace lattice

#endif
