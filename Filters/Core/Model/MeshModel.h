// The meshing pipeline of a whole B-rep model (docs/architecture.md, "Whole models"): every
// face on its own lattice, every edge discretised once and shared by the faces along it, so
// that a closed solid gives a closed mesh. Its stages, in order:
//   check the model -> sample edges -> choose each face's lattice -> cross edges with the
//   lattices -> place edge points -> mesh faces (the single-surface stages, per face, in
//   parallel) -> assemble.
#ifndef LatticeTriangulation_MeshModel_h
#define LatticeTriangulation_MeshModel_h

#include "Buffer.h"
#include "Diagnostics.h"
#include "MeshMeasures.h"
#include "MeshOptions.h"
#include "Model.h"
#include "TriangleQuality.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lattice
{

struct ModelMeshOptions
{
  /// Per-face options: accuracy limits (ChordalTolerance absolute), MaximumResolution, loop
  /// and node-snap tolerances, attributes, the parallel loop and progress. NU x NV and Domain
  /// are chosen per face. SinglePrecisionPoints is ignored (model points are double). Piece of
  /// NumberOfPieces is an equal share of the faces in order, each face whole: the pieces
  /// together are the whole mesh (edge points are placed once for the whole model).
  MeshOptions Face;
  /// > 0: the chordal tolerance is this fraction of the model's bounding-box diagonal
  /// (OCCT's relative deflection, but of the whole model); overrides Face.ChordalTolerance.
  /// With no accuracy limit at all, DefaultRelativeTolerance is used.
  double RelativeTolerance = 0.0;
  static constexpr double DefaultRelativeTolerance = 1e-3;
  /// true: one point per location (a closed solid has no boundary edge; normals and texture
  /// coordinates of points on edges are those of the lowest-numbered face). false: each face
  /// has its own copies of its edge points, bitwise equal in position, with its own normals
  /// (crisp shading where faces meet at an angle).
  bool SharedPoints = false;
  /// Also output each B-rep edge (not seams or poles) as a polyline through its points.
  bool FeatureEdges = false;
};

struct ModelMesh
{
  Buffer<double> Points;              // 3 per point
  Buffer<float> Normals;              // 3 per point, outward (face orientation applied)
  Buffer<float> TCoords;              // 2 per point, the face's (u,v) normalised to [0,1]
  Buffer<std::int64_t> Triangles;     // 3 point ids each, counter-clockwise seen from outside
  Buffer<std::int32_t> TriangleFaces; // index into Model::Faces of each triangle
  Buffer<float> ChordalDeviation;     // per triangle, when asked for
  Buffer<float> MinimumAngle;         // per triangle, when asked for
  /// Feature edges: polylines (point ids) and the EdgeId (1-based) of each.
  std::vector<std::vector<std::int64_t>> EdgeLines;
  std::vector<int> EdgeLineIds;
  std::size_t NumberOfTriangles() const { return this->TriangleFaces.size(); }
  std::size_t NumberOfPoints() const { return this->Points.size() / 3; }
};

struct FaceMeshReport
{
  int Id = 0;
  bool Meshed = false;
  int NU = 0;
  int NV = 0;
  std::size_t Triangles = 0;
  double MaxDeviation = 0.0; // when measured
  /// Points on the face's mesh boundary that are not one of its edges' points (cracks).
  std::size_t UnsharedBoundaryPoints = 0;
  /// Points of its edges that its mesh does not have (cracks).
  std::size_t LostEdgePoints = 0;
};

struct ModelReport
{
  Diagnostics Messages;
  double Diagonal = 0.0;  // of the model's bounding box
  double Tolerance = 0.0; // the absolute chordal tolerance used (0 = none)
  std::vector<FaceMeshReport> Faces;
  std::size_t FacesMeshed = 0;
  /// Faces that are placed copies of another (an assembly placing a part several times): their
  /// prototype's mesh, placed, with their own edge points.
  std::size_t PlacedCopies = 0;
  std::size_t EdgePoints = 0; // points on edges, vertices included, shared by their faces
  /// Over one point per location: edges of one triangle and of more than two.
  std::size_t BoundaryEdges = 0;
  std::size_t NonManifoldEdges = 0;
  bool DeviationMeasured = false;
  DeviationSummary Deviation;
  /// With MinimumAngle: triangles under 10 degrees not forced (TriangleQuality.h), over the
  /// meshed faces (placed copies not counted again), in 3D, every face edge fixed (shared).
  bool QualityMeasured = false;
  QualityReport Quality;
  std::vector<std::pair<std::string, double>> StageSeconds;
};

/// Meshes `model`. Faces that cannot be meshed are reported by id (and name) as warnings and
/// left out; the rest is meshed. Returns false only on bad options, a model without a face
/// that meshes, or when progress asked to abort (errors in report.Messages; `mesh` empty).
bool MeshModel(
  const Model& model, const ModelMeshOptions& options, ModelMesh& mesh, ModelReport& report);

} // namespace lattice

#endif
