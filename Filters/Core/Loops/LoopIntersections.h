// Self-intersecting and overlapping trimming loops: split where loop segments cross, touch or
// overlap, keep the pieces that separate inside from outside under the even-odd rule, and
// re-form them into loops with the region on their left.
#ifndef LatticeTriangulation_LoopIntersections_h
#define LatticeTriangulation_LoopIntersections_h

#include "TrimLoops.h"

#include <vector>

namespace lattice
{

/// Whether any two segments of `loops` cross, touch or overlap other than consecutive segments
/// meeting at their shared vertex. A vertex within `tolerance` (a distance) of a segment's line
/// counts as on it.
bool LoopsIntersect(Span<const Loop> loops, double tolerance);

/// The boundary of the even-odd region of `loops` as loops with the region on their left:
/// segments are split at every crossing, touching point and overlap; pieces covered an even
/// number of times cancel; the others are oriented by the parity on their sides and linked so
/// that no two output loops cross (they may touch at vertices). Zero-area parts vanish.
std::vector<Loop> EvenOddBoundary(Span<const Loop> loops, double tolerance);

} // namespace lattice

#endif
