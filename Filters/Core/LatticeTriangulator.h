// The lattice triangulation of a trimmed (u,v) domain (Sadoyan et al., CAD 38, 2006):
// cells wholly inside the region become two triangles, cells cut by the trimming loops become
// the polygons "cell ∩ region", triangulated; every triangle lies in one lattice cell.
//
// This is the entry point of the algorithm core; it has no VTK types in its interface.
#ifndef LatticeTriangulation_LatticeTriangulator_h
#define LatticeTriangulation_LatticeTriangulator_h

#include "Buffer.h"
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
  /// Loop points closer than this fraction of the domain diagonal are merged (and a loop
  /// ending that close to its start is closed there).
  double LoopTolerance = 1e-10;
  /// Lattice nodes closer than this fraction of a cell edge to a trim point on that edge are
  /// moved onto it where that keeps the cell polygons simple, so that no sliver is made
  /// between them (0 turns it off).
  double NodeSnapFraction = 0.1;
  /// Called with the fraction done in [0, 1]; returning false aborts the run.
  std::function<bool(double)> Progress;
};

/// The triangulated domain, in (u,v). Points are the lattice nodes used (in row-major order),
/// then loop vertices and crossings; triangles are counter-clockwise. Index is the integer
/// type of point ids and cell indices: 32-bit halves the memory where it fits (see
/// FitsInt32).
template<typename Index>
struct BasicPlanarMesh
{
  Buffer<Vec2> Points;
  Buffer<Index> Triangles;     // 3 point ids per triangle
  Buffer<Index> TriangleCells; // lattice cell index (j * NU + i) per triangle
  std::size_t NumberOfTriangles() const { return this->TriangleCells.size(); }
  void Clear()
  {
    this->Points.clear();
    this->Triangles.clear();
    this->TriangleCells.clear();
  }
};
using PlanarMesh = BasicPlanarMesh<std::int64_t>;
using PlanarMesh32 = BasicPlanarMesh<std::int32_t>;

/// Rough peak memory of a run, for refusing resolutions the machine cannot hold.
std::uint64_t EstimateMemoryBytes(int nu, int nv);

/// Triangulates the region of `loops` (even-odd rule; no loops = the whole domain) on an
/// NU x NV lattice. On error, `mesh` is empty and `diagnostics` says why.
void TriangulateDomain(const TriangulationOptions& options, Span<const Loop> loops,
  PlanarMesh& mesh, Diagnostics& diagnostics);
void TriangulateDomain(const TriangulationOptions& options, Span<const Loop> loops,
  PlanarMesh32& mesh, Diagnostics& diagnostics);

/// Whether every point id, cell index and connectivity offset of the mesh of `loops` on an
/// NU x NV lattice is sure to fit in 32 bits (a bound on the number of crossings is used).
bool FitsInt32(int nu, int nv, Span<const Loop> loops);

} // namespace lattice

#endif
