// The options of one meshing run, with the defaults and ranges of MeshParameters.h, and their
// validation. One struct for every entry point: the filter, the CLI and the tests fill it.
#ifndef LatticeTriangulation_MeshOptions_h
#define LatticeTriangulation_MeshOptions_h

#include "Diagnostics.h"
#include "Lattice.h"
#include "MeshParameters.h"
#include "Parallel.h"

#include <cstdint>
#include <functional>

namespace lattice
{

struct MeshOptions
{
  lattice::Domain Domain;
  /// Lattice cells along u and v, used when neither accuracy limit is set.
  int NU = parameters::Resolution.Default;
  int NV = parameters::Resolution.Default;
  /// Accuracy limits (0 = off): the lattice is then chosen so that the mesh stays within
  /// ChordalTolerance of the surface and no edge is longer than MaximumEdgeLength in 3D,
  /// with at most MaximumResolution cells per direction.
  double ChordalTolerance = parameters::ChordalTolerance.Default;
  double MaximumEdgeLength = parameters::MaximumEdgeLength.Default;
  int MaximumResolution = parameters::MaximumResolution.Default;
  /// Loop points closer than this fraction of the domain diagonal are merged (and a loop
  /// ending that close to its start is closed there).
  double LoopTolerance = parameters::LoopTolerance.Default;
  /// Lattice nodes closer than this fraction of a cell edge to a trim point on that edge are
  /// moved onto it where that keeps the cell polygons simple, so that no sliver is made
  /// between them (0 turns it off).
  double NodeSnapFraction = parameters::NodeSnapFraction.Default;
  /// Quality refinement of the cut cells: target smallest angle in degrees (0 = off) and the cap
  /// on Steiner points per polygon vertex. Refinement never adds points on lattice lines (full
  /// cells keep their two triangles and neighbours stay conforming); it splits trim segments
  /// only where SplitTrimSegments allows (a B-rep model turns it off: its face boundaries are
  /// shared with the neighbouring faces).
  double CutCellMinimumAngle = parameters::CutCellMinimumAngle.Default;
  double CutCellPointsPerVertex = parameters::CutCellPointsPerVertex.Default;
  bool SplitTrimSegments = true;
  /// Without refinement (CutCellMinimumAngle 0), triangulate the cut cells by the constrained
  /// Delaunay triangulation with no Steiner point instead of ear clipping: the same number of
  /// triangles, none of zero area where a cell polygon has collinear points (a B-rep face's
  /// edge points along a straight cell side). Off: ear clipping, the fastest.
  bool DelaunayPlainCells = false;
  /// How much longer the surface is along v than along u at a (u,v) point (|S_v| / |S_u|):
  /// refinement then measures angles in a cut cell stretched by the nearest power of two of
  /// it, so that its triangles are good on the surface rather than in (u,v) (a power of two
  /// keeps every coordinate exact). Empty: angles in (u,v).
  std::function<double(const Vec2&)> Stretch;
  /// Refuse (with the estimate in the error) when the mesh would need more memory than this;
  /// 0 means "physical memory of this machine".
  std::uint64_t MemoryLimitBytes = 0;

  /// Output: points in float instead of double; the optional attributes.
  bool SinglePrecisionPoints = false;
  bool Normals = true;
  bool TextureCoordinates = true;
  bool ChordalDeviation = false; // per-triangle measured deviation, and its summary
  bool MinimumAngle = false;     // per-triangle smallest angle in 3D, degrees
  /// Keep the (u,v) points of the planar mesh (PlanarMesh::Points). Off, an untrimmed mesh
  /// without measures leaves them out: its points are the lattice nodes, evaluated from the
  /// lattice directly (64 MB less to write and read at 2000 x 2000).
  bool PlanarPoints = true;
  /// Keep the lattice cell of each triangle (PlanarMesh::TriangleCells); off, it is neither
  /// computed nor stored (the quality measure of MinimumAngle still keeps it).
  bool TriangleCells = true;

  /// Piece Piece of NumberOfPieces: only the cells of the piece's band of lattice rows
  /// (PieceRows), with the points their triangles use. The pieces together are the whole mesh:
  /// the same triangles, none twice, points on the bands' common lines at bitwise-equal
  /// positions.
  int Piece = 0;
  int NumberOfPieces = 1;

  /// The parallel loop of the parallel stages (empty = serial).
  lattice::ParallelFor ParallelFor;
  /// Called with the fraction done in [0, 1]; returning false aborts the run.
  std::function<bool(double)> Progress;

  /// Whether every value is in its range (parameters::*) and the domain is finite and not
  /// empty (NU x NV only when no accuracy limit is set); says what is wrong in `diagnostics`
  /// when not.
  bool Validate(Diagnostics& diagnostics) const;
};

} // namespace lattice

#endif
