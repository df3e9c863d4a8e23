// Reading CAD files (STEP, IGES, BREP) with Open CASCADE (CADRead.cxx: LoadShape) and
// converting the B-rep into a lattice::Model (CADConvert.cxx: ShapeToModel;
// docs/model-format.md). Plain C++ and OCCT, no VTK: vtkCADReader and other tools link the
// static library LatticeTriangulationCADShape.
//
// Numbering: face k, edge k and vertex k of the model are the k-th (1-based) entries of
// TopExp::MapShapes(LoadedShape::Shape, TopAbs_FACE / TopAbs_EDGE / TopAbs_VERTEX) of the
// shape LoadShape returns (healed when LoadOptions::Heal). ShapeToModel never renumbers.
#ifndef LatticeTriangulation_CADShape_h
#define LatticeTriangulation_CADShape_h

#include "Diagnostics.h"
#include "Model.h"

#include <TopoDS_Shape.hxx>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace lattice
{
namespace cad
{

struct LoadOptions
{
  /// Heal what OCCT's shape healing can: by default only the faces and shells that fail the
  /// checks the conversion relies on (CADHeal.h: HealFaults), with HealWholeShape the whole
  /// shape (ShapeFix_Shape: slower than reading most files). LoadedShape::HealingFixes counts
  /// what it changed. The STEP and IGES translators' own whole-shape healing is off either
  /// way, so without Heal nothing is healed.
  bool Heal = true;
  bool HealWholeShape = false;
  /// Read names, colours and assemblies through an XCAF document (STEP, IGES); when off, the
  /// plain STEPControl_Reader / IGESControl_Reader is used.
  bool UseXCAF = true;
};

/// What the file says about one face (index k - 1 for face k), from the XCAF document.
struct FaceAttributes
{
  int PartId = 0;        // 1-based XCAF part (simple shape) index; 1 for every face without XCAF
  std::string Name;      // the face's own name, else its part's name (may be empty)
  bool HasColor = false; // a surface colour, the face's own or inherited from its solid/part
  std::array<double, 3> Color{ { 0.0, 0.0, 0.0 } }; // sRGB in [0,1]
};

struct LoadedShape
{
  TopoDS_Shape Shape; // the healed shape: the numbering of faces, edges and vertices
  std::string SourceFile;
  std::string Format; // "STEP", "IGES" or "BREP"
  bool FromXCAF = false;
  /// What healing changed: the faces and shells it fixed (by default), or with HealWholeShape
  /// the messages ShapeFix_Shape recorded (one per change to a sub-shape: an edge added,
  /// removed or reordered in a wire, a missing pcurve or 3D curve built, a tolerance or
  /// orientation fixed, a wire or shell rebuilt, ...; at least 1 when it reports any DONE
  /// status). 0: healing changed nothing (or was off).
  int HealingFixes = 0;
  std::vector<std::string> Warnings;
  std::vector<FaceAttributes> Faces; // per face of Shape (FaceId - 1); empty without XCAF data
  int NumberOfParts = 0;
  double Seconds = 0.0; // time to read and heal
};

/// Reads `path` (.step/.stp/.iges/.igs/.brep/.brp, extension case-insensitive), heals it when
/// asked. False with `error` naming the file when the file is missing or unreadable, the
/// extension unknown, the shape empty (no faces), or OCCT failed on it (a crash inside OCCT
/// included: OcctSignals.h). A broken file whose translation skips what it cannot read gives
/// the rest of the shape.
bool LoadShape(
  const std::string& path, const LoadOptions& options, LoadedShape& out, std::string& error);

/// Whether the extension of `path` is one LoadShape reads.
bool IsCADFileName(const std::string& path);

/// How ShapeToModel reports the file's tolerance facts (edges whose faces disagree at the same
/// parameter beyond the edge tolerance, surfaces and (u,v) curves approximated, (u,v) curves
/// leaving their surface's range, ...), which a file can have on every edge.
enum class FactReport
{
  Summary, ///< one warning per kind: "<kind>: N <unit>s, the worst: <its line>"
  Details  ///< that, after one warning per fact ("edge K: ...", "face K (name): ...")
};

/// Fills `model` from the shape: vertices, edges (ranges, end vertices, 3D curves as
/// B-splines) and faces (surface, loops of edge uses with their (u,v) curves, ids, type, name,
/// colour). Every face keeps its own parameters, so that the file's (u,v) curves and the one
/// parameter of each edge hold: planes, cylinders, cones, spheres and tori stay analytic
/// (ModelFace::Analytic), B-spline and Bezier surfaces are kept exactly, others (revolutions,
/// extrusions, offsets) are approximated in their own parameters (ApproximationError).
/// A face that cannot be converted is left out with a warning "face K (name): ..."; edges whose
/// faces disagree at the same parameter by more than the edge tolerance are tolerance facts,
/// reported as `report` says. False (with an error in `diagnostics`) only when the shape
/// cannot be converted at all. `progress`, when set, is called with the fraction done in [0,1].
bool ShapeToModel(const LoadedShape& loaded, Model& model, Diagnostics& diagnostics,
  const std::function<void(double)>& progress = {}, FactReport report = FactReport::Summary);

/// The name of the type of a face's surface, as in ModelFace::SurfaceType ("Plane",
/// "Cylinder", "Cone", "Sphere", "Torus", "SurfaceOfRevolution", "SurfaceOfExtrusion",
/// "BSpline", "Bezier", "Offset", ...); a trimmed surface gives its basis surface's type.
std::string SurfaceTypeName(const TopoDS_Shape& face);

} // namespace cad
} // namespace lattice

#endif
