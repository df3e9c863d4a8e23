// The lattice triangulation of a trimmed (u,v) domain (Sadoyan et al., CAD 38, 2006):
// cells wholly inside the region become two triangles, cells cut by the trimming loops become
// the polygons "cell ∩ region", triangulated; every triangle lies in one lattice cell.
//
// This is the entry point of the algorithm core; it has no VTK types in its interface.
#ifndef LatticeTriangulation_LatticeTriangulator_h
#define LatticeTriangulation_LatticeTriangulator_h

#include "Geometry.h"
#include "Lattice.h"
#include "TrimLoops.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace lattice
{

struct TriangulationOptions
{
  lattice::Domain Domain;
  int NU = 64;
  int NV = 64;
  /// Refuse (with the estimate in the error) when the mesh would need more memory than this;
  /// 0 means "physical memory of this machine".
  std::uint64_t MemoryLimitBytes = 0;
  /// Called with the fraction done in [0, 1]; returning false aborts the run.
  std::function<bool(double)> Progress;
};

/// The triangulated domain, in (u,v). Points are the lattice nodes used (in row-major order),
/// then loop vertices and crossings; triangles are counter-clockwise.
struct PlanarMesh
{
  std::vector<Vec2> Points;
  std::vector<std::int64_t> Triangles; // 3 point ids per triangle
  std::vector<std::int64_t> TriangleCells; // lattice cell index (j * NU + i) per triangle
  std::size_t NumberOfTriangles() const { return this->TriangleCells.size(); }
  void Clear()
  {
    this->Points.clear();
    this->Triangles.clear();
    this->TriangleCells.clear();
  }
};

/// Rough peak memory of a run, for refusing resolutions the machine cannot hold.
std::uint64_t EstimateMemoryBytes(int nu, int nv);

/// Triangulates the region of `loops` (even-odd rule; no loops = the whole domain) on an
/// NU x NV lattice. On error, `mesh` is empty and `diagnostics` says why.
void TriangulateDomain(const TriangulationOptions& options, Span<const Loop> loops,
  PlanarMesh& mesh, Diagnostics& diagnostics);

} // namespace lattice

#endif
