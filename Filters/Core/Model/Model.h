// A B-rep model as plain data: trimmed NURBS faces whose loops are oriented uses of shared
// edges (docs/model-format.md). The CAD reader fills it from OCCT; the model pipeline
// (MeshModel.h) meshes it so that faces sharing an edge share its points.
#ifndef LatticeTriangulation_Model_h
#define LatticeTriangulation_Model_h

#include "AnalyticSurface.h"
#include "Nurbs.h"

#include <array>
#include <string>
#include <vector>

namespace lattice
{

/// A B-rep edge: its end vertices and parameter range. Every face's trim curve of this edge
/// is parametrised by the same t over [T0, T1].
struct ModelEdge
{
  int StartVertex = 0; // 1-based index into Model::Vertices, at T0
  int EndVertex = 0;   // at T1
  double T0 = 0.0;
  double T1 = 1.0;
  bool Degenerated = false; // a pole: no 3D extent, StartVertex == EndVertex
  NurbsCurve3Data Curve;    // the 3D curve (empty for degenerated edges); for display only
  /// An assembly that places one part several times: the edge (1-based) this one is a placed
  /// copy of (0 = none). The copy is complete in itself; meshers may reuse the prototype's work.
  int Prototype = 0;
};

/// A rigid placement x' = R x + t, row-major 3 x 4: [R | t].
using Placement = std::array<double, 12>;
constexpr Placement IdentityPlacement{ { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 } };

/// One use of an edge in a face's loop: the edge's (u,v) curve on that face over [T0, T1],
/// run from T1 to T0 when Reversed.
struct EdgeUse
{
  int Edge = 0; // 1-based index into Model::Edges
  bool Reversed = false;
  NurbsCurveData Curve;
};

struct ModelLoop
{
  std::vector<EdgeUse> Uses; // in loop order; each starts where the previous one ends
};

struct ModelFace
{
  int Id = 0; // 1-based FaceId (TopExp::MapShapes order)
  int SolidId = 0;
  int ShellId = 0;
  int PartId = 0;
  bool Reversed = false; // outward normal is -(S_u x S_v)
  /// The surface: Analytic when its Type is not None (a plane, cylinder, cone, sphere or
  /// torus in its own parameters), else the NURBS Surface.
  AnalyticSurfaceData Analytic;
  NurbsSurfaceData Surface;
  std::vector<ModelLoop> Loops;
  std::string SurfaceType;         // original type, e.g. "Plane", "BSpline"
  double ApproximationError = 0.0; // 0 = exact conversion
  std::string Name;
  bool HasColor = false;
  std::array<double, 3> Color{ { 0.0, 0.0, 0.0 } };
  /// The face (FaceId) this one is a copy of, placed by `Placement` (0 = none): the same part
  /// placed again in an assembly. Its own data stays complete.
  int Prototype = 0;
  lattice::Placement Placement = IdentityPlacement;
};

struct Model
{
  std::vector<std::array<double, 3>> Vertices; // vertex k is Vertices[k - 1]
  std::vector<ModelEdge> Edges;                // edge k is Edges[k - 1]
  std::vector<ModelFace> Faces;                // in FaceId order
  int HealingFixes = 0;
  std::string SourceFile;
};

} // namespace lattice

#endif
