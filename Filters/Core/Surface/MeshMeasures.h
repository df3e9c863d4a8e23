// Measures of a mesh lifted through S(u,v): how far each flat triangle strays from the
// surface, how long its edges are in 3D, and each triangle's smallest angle.
#ifndef LatticeTriangulation_ChordalDeviation_h
#define LatticeTriangulation_ChordalDeviation_h

#include "Parallel.h"
#include "PlanarMesh.h"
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
/// points of its corners and the surface at the same (u,v) (to the surface as a set where it
/// knows that distance: Surface::DistanceTo, the analytic surfaces), sampled at the 12 non-corner
/// points of the order-4 barycentric lattice (edge quarter points and midpoints, three interior
/// points). Writes it to perTriangle (may be null). Runs through `parallel`; the result does not
/// depend on the thread count. With `toSurface`, surfaces without DistanceTo get the distance
/// to the surface too, from Gauss-Newton steps from the same (u,v) within the domain (the
/// smaller of that and the same-(u,v) distance): a CAD face's tolerance is that distance.
template<typename Index>
DeviationSummary MeasureChordalDeviation(const Surface& surface, const Domain& domain,
  const BasicPlanarMesh<Index>& mesh, float* perTriangle, const ParallelFor& parallel,
  bool toSurface = false);

extern template DeviationSummary MeasureChordalDeviation<std::int32_t>(const Surface&,
  const Domain&, const BasicPlanarMesh<std::int32_t>&, float*, const ParallelFor&, bool);
extern template DeviationSummary MeasureChordalDeviation<std::int64_t>(const Surface&,
  const Domain&, const BasicPlanarMesh<std::int64_t>&, float*, const ParallelFor&, bool);

/// Smallest angle, in degrees, of each of the `count` triangles (3 point ids each) over the 3D
/// points `points` (3 coordinates each), written to `out`.
template<typename Real, typename Index>
void MeasureMinimumAngles(
  const Real* points, const Index* triangles, std::size_t count, float* out);

} // namespace lattice

#endif
