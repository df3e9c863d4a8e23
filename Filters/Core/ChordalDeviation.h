// Measured accuracy of a mesh lifted through S(u,v): how far each flat triangle strays from
// the surface, and how long its edges are in 3D.
#ifndef LatticeTriangulation_ChordalDeviation_h
#define LatticeTriangulation_ChordalDeviation_h

#include "LatticeTriangulator.h"
#include "Surface.h"

namespace lattice
{

struct DeviationSummary
{
  double Max = 0.0;  // largest sampled deviation over all triangles
  double Mean = 0.0; // mean over triangles of each triangle's largest sampled deviation
  double MaxEdgeLength = 0.0;
  std::size_t Triangles = 0;
};

/// For each triangle: the largest distance between the flat triangle through the surface
/// points of its corners and the surface at the same (u,v), sampled at the 12 non-corner points
/// of the order-4 barycentric lattice (edge quarter points and midpoints, three interior
/// points). Writes it to perTriangle (may be null). The result does not depend on `threads`
/// (0 = all hardware threads).
template<typename Index>
DeviationSummary MeasureChordalDeviation(const Surface& surface, const Domain& domain,
  const BasicPlanarMesh<Index>& mesh, float* perTriangle, int threads);

extern template DeviationSummary MeasureChordalDeviation<std::int32_t>(
  const Surface&, const Domain&, const BasicPlanarMesh<std::int32_t>&, float*, int);
extern template DeviationSummary MeasureChordalDeviation<std::int64_t>(
  const Surface&, const Domain&, const BasicPlanarMesh<std::int64_t>&, float*, int);

} // namespace lattice

#endif
