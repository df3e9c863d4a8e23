// The meshing pipeline of one trimmed surface, owned by the core and run by every entry point
// (the VTK filter, the CLI through it, the tests). Its stages, in order (docs/architecture.md):
//   sample trim curves -> choose the lattice -> [TriangulateDomain: prepare loops -> snap loops
//   to lattice lines -> trace loops -> snap nodes -> clip and triangulate cells -> compact]
//   -> measure chordal deviation -> evaluate the surface -> measure angles.
// Each stage is a function with its own input and output types, callable and testable alone.
#ifndef LatticeTriangulation_MeshTrimmedSurface_h
#define LatticeTriangulation_MeshTrimmedSurface_h

#include "Buffer.h"
#include "Diagnostics.h"
#include "LatticeDensity.h"
#include "MeshMeasures.h"
#include "MeshOptions.h"
#include "PlanarMesh.h"
#include "Surface.h"
#include "TriangleQuality.h"
#include "TrimCurves.h"
#include "TrimLoops.h"

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace lattice
{

/// What the region of a surface is cut out by: polylines and curve loops in (u,v), together
/// under the even-odd rule. Neither = the whole domain.
struct TrimInput
{
  std::vector<Loop> Loops;
  std::vector<CurveLoop> CurveLoops; // sampled to the tolerance by the first stage
};

/// The mesh on the surface. The planar mesh keeps the (u,v) points, triangles and lattice cell
/// per triangle, with 32-bit ids where they fit; the other arrays are per point (Points 3,
/// Normals 3, TCoords 2 values) or per triangle, empty when not asked for.
struct SurfaceMesh
{
  std::variant<PlanarMesh32, PlanarMesh> Planar;
  std::variant<Buffer<double>, Buffer<float>> Points;
  Buffer<float> Normals;
  Buffer<float> TCoords;
  Buffer<float> ChordalDeviation;
  Buffer<float> MinimumAngle;
  std::size_t NumberOfTriangles() const;
  std::size_t NumberOfPoints() const;
};

/// What a run found and did, for the caller to show.
struct MeshReport
{
  Diagnostics Messages;
  /// The lattice used: the options' resolution, or the one the accuracy limits chose.
  int NU = 0;
  int NV = 0;
  bool LatticeChosen = false;
  DensityChoice Density; // when LatticeChosen
  bool DeviationMeasured = false;
  DeviationSummary Deviation; // when DeviationMeasured
  /// With the options' MinimumAngle: triangles under 10 degrees and those of them not forced by
  /// the input (TriangleQuality.h), measured over the 3D points.
  bool QualityMeasured = false;
  QualityReport Quality; // when QualityMeasured
  /// Wall-clock seconds of each stage that ran, in order.
  std::vector<std::pair<std::string, double>> StageSeconds;
};

/// Stage "sample trim curves": the curve loops as polylines that follow the curves on the
/// surface to the options' ChordalTolerance (or 1e-4 of the surface's size when none is set;
/// never below 1e-10 of it), appended to `loops`. Returns false (with errors) on bad curves.
/// With the lattice given and refinement on (CutCellMinimumAngle > 0), samples next to a lattice
/// line move onto it (SampleCurveLoops).
bool SampleTrimCurves(const Surface& surface, const std::vector<CurveLoop>& curveLoops,
  const MeshOptions& options, std::vector<Loop>& loops, Diagnostics& diagnostics,
  const Lattice* grid = nullptr);

/// Stage "choose the lattice": with an accuracy limit set, the coarsest lattice that meets it
/// (warning when MaximumResolution caps it); else the options' NU x NV. `trimmed` says whether
/// any trim is given (untrimmed lattices get a tighter bound and no node snapping).
void ChooseLattice(
  const Surface& surface, const MeshOptions& options, bool trimmed, MeshReport& report);

/// Stage "evaluate the surface": points (in the options' precision), normals and texture
/// coordinates of every (u,v) point of `planar`, or, with `latticeNodes` (an untrimmed mesh
/// made without planar points, MeshOptions::PlanarPoints), of that lattice's nodes on the
/// lines of the options' piece.
template<typename Index>
void EvaluateSurface(const Surface& surface, const BasicPlanarMesh<Index>& planar,
  const MeshOptions& options, SurfaceMesh& mesh, const Lattice* latticeNodes = nullptr);

/// The whole pipeline. Returns false on bad input (errors in report.Messages; `mesh` is then
/// empty) or when progress asked to abort (checked every ~1 % of the lattice rows while
/// triangulating, and between the later stages; error "aborted").
bool MeshTrimmedSurface(const Surface& surface, const TrimInput& trims, const MeshOptions& options,
  SurfaceMesh& mesh, MeshReport& report);

} // namespace lattice

#endif
