// Trimming loops: closed polylines in the (u,v) domain that cut the usable region out of it.
//
// The region is defined by the even-odd rule over all loops, so the orientation of a loop in
// the input does not matter. PrepareLoops validates and cleans the input and orients every
// loop so that the region lies on its left (outer boundaries counter-clockwise, holes
// clockwise), which is what the cell clipper relies on.
#ifndef LatticeTriangulation_TrimLoops_h
#define LatticeTriangulation_TrimLoops_h

#include "Diagnostics.h"
#include "Geometry.h"
#include "Lattice.h"

#include <vector>

namespace lattice
{

/// One closed loop; the closing segment from the last point back to the first is implied
/// (repeating the first point at the end is allowed).
struct Loop
{
  std::vector<Vec2> Points;
};

/// Validates and cleans `input` into `prepared` (region on the left of every loop).
/// Consecutive points closer than `mergeTolerance` times the domain diagonal are merged, and
/// a loop ending that close to its start is closed there. Loops leaving the domain are clipped
/// to it (warning). Loops that cross, overlap or touch are replaced by the even-odd boundary
/// (warning). Loops with fewer than 3 distinct points, or simple ones with zero area, are
/// dropped (one warning naming the first few); when every loop is dropped `prepared` is empty.
/// Error: a non-finite coordinate. Loops are numbered from 0 in messages.
void PrepareLoops(Span<const Loop> input, const Domain& domain, std::vector<Loop>& prepared,
  Diagnostics& diagnostics, double mergeTolerance = 0.0);

} // namespace lattice

#endif
