// Trimming loops given as chains of B-spline/NURBS curves in (u,v), sampled into polylines
// fine enough that the mesh boundary follows the curve on the surface to a tolerance.
#ifndef LatticeTriangulation_TrimCurves_h
#define LatticeTriangulation_TrimCurves_h

#include "Lattice.h"
#include "Nurbs.h"
#include "Surface.h"
#include "TrimLoops.h"

#include <vector>

namespace lattice
{

/// One closed trimming loop: curves in order, each starting where the previous one ends (the
/// last one ends at the first one's start; a gap is closed by a straight segment).
struct CurveLoop
{
  std::vector<NurbsCurveData> Curves;
};

/// Samples every curve: each knot span starts as 4 segments, and a segment [a, b] is halved
/// until the surface image of the straight (u,v) segment stays within `tolerance` of the
/// surface image of the curve, S(C(t)), at the segment's quarter points and midpoint (and the
/// (u,v) segment within 1e-3 of the domain's diagonal of the curve, so that the loop stays
/// close where the surface is flat). Invalid curves are errors naming loop and curve; the
/// loops of valid input are appended to `out`.
/// With a lattice, a sample inside a curve that falls closer than LineSnapFraction of a cell
/// to a lattice line the curve crosses next to it moves onto that crossing (exactly on the
/// line) where both chords beside it still meet the tolerance: a loop vertex a hair off a
/// lattice line leaves a sliver in the cut cells, one on it none.
void SampleCurveLoops(const std::vector<CurveLoop>& loops, const Surface& surface,
  const Domain& domain, double tolerance, std::vector<Loop>& out, Diagnostics& diagnostics,
  const Lattice* grid = nullptr);

/// The fraction of a cell within which trim curve samples move onto a lattice line.
constexpr double LineSnapFraction = 0.15;

} // namespace lattice

#endif
