// lattice-cad-check: an independent check of a triangle mesh of a CAD model against OCCT's
// exact geometry. The mesh is either a .vtp whose triangles carry the cell array FaceId (the
// 1-based index of the face in TopExp::MapShapes(shape, TopAbs_FACE)) or OCCT's own
// BRepMesh_IncrementalMesh of the model (--brepmesh), which is the reference it is compared to.
//
// For every triangle, sample points (vertices, edge midpoints, centroid, interior points) are
// projected onto the untrimmed surface of the triangle's face: deviation. Further: minimum
// angles, boundary and non-manifold edges after merging bitwise-identical points, closedness
// per closed shell, area against BRepGProp, signed volume per closed solid against BRepGProp,
// triangles whose normal opposes the face's outward normal.
//
// Exit status: 0 when the report was produced (whatever it says), 1 when the model or mesh
// could not be read (a mesh without FaceId is such an error), 2 for a usage error.

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <ElSLib.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Geom_Surface.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pln.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

#include <BRep_Builder.hxx>
#ifdef LT_CAD_CHECK_USE_CADSHAPE
#include "CADShape.h"

#include <IFSelect_ReturnStatus.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#else
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeFix_Shape.hxx>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace
{

constexpr double Degrees = 57.29577951308232;

// The reference reading time: OCCT's own XCAF reader with names and colours (ReadFile and
// Transfer into a document), as a CAD viewer reads; BRepTools::Read for BREP. < 0 on failure.
double XcafReadSeconds(const std::string& path)
{
#ifdef LT_CAD_CHECK_USE_CADSHAPE
  std::string ext = path.substr(path.find_last_of('.') + 1);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto start = std::chrono::steady_clock::now();
  try
  {
    if (ext == "brep" || ext == "brp")
    {
      TopoDS_Shape shape;
      BRep_Builder builder;
      if (!BRepTools::Read(shape, path.c_str(), builder))
        return -1.0;
    }
    else
    {
      Handle(XCAFApp_Application) application = XCAFApp_Application::GetApplication();
      Handle(TDocStd_Document) doc;
      application->NewDocument("MDTV-XCAF", doc);
      bool ok = false;
      auto read = [&](auto& reader)
      {
        reader.SetColorMode(Standard_True);
        reader.SetNameMode(Standard_True);
        ok = reader.ReadFile(path.c_str()) == IFSelect_RetDone && reader.Transfer(doc);
      };
      if (ext == "step" || ext == "stp")
      {
        STEPCAFControl_Reader reader;
        read(reader);
      }
      else
      {
        IGESCAFControl_Reader reader;
        read(reader);
      }
      application->Close(doc);
      if (!ok)
        return -1.0;
    }
  }
  catch (const Standard_Failure&)
  {
    return -1.0;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
#else
  (void)path;
  return -1.0;
#endif
}

// ---------------------------------------------------------------------------------------
// Loading. With the project's reader (IO/CAD) this is lattice::cad::LoadShape, so that the
// FaceId numbering is the mesher's; until it exists, the same steps done here.

bool LoadModel(const std::string& path, TopoDS_Shape& shape, std::string& error)
{
#ifdef LT_CAD_CHECK_USE_CADSHAPE
  lattice::cad::LoadOptions options;
  lattice::cad::LoadedShape loaded;
  if (!lattice::cad::LoadShape(path, options, loaded, error))
    return false;
  shape = loaded.Shape;
  return !shape.IsNull() || (error = "empty shape", false);
#else
  std::string ext = path.substr(path.find_last_of('.') + 1);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  try
  {
    if (ext == "step" || ext == "stp")
    {
      STEPControl_Reader reader;
      if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        return error = "cannot read STEP file " + path, false;
      reader.TransferRoots();
      shape = reader.OneShape();
    }
    else if (ext == "iges" || ext == "igs")
    {
      IGESControl_Reader reader;
      if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        return error = "cannot read IGES file " + path, false;
      reader.TransferRoots();
      shape = reader.OneShape();
    }
    else if (ext == "brep" || ext == "brp")
    {
      BRep_Builder builder;
      if (!BRepTools::Read(shape, path.c_str(), builder))
        return error = "cannot read BREP file " + path, false;
    }
    else
      return error = "unknown model extension ." + ext + " (expected .step .stp .iges .igs .brep)",
             false;
    if (shape.IsNull())
      return error = "no shape in " + path, false;
    ShapeFix_Shape fix(shape);
    fix.Perform();
    shape = fix.Shape();
  }
  catch (const Standard_Failure& failure)
  {
    error = std::string("OCCT exception while reading: ") + failure.GetMessageString();
    return false;
  }
  return true;
#endif
}

// ---------------------------------------------------------------------------------------
// The model: faces in FaceId order, shells and solids as lists of faces.

struct FaceInfo
{
  TopoDS_Face Face;
  Handle(Geom_Surface) Surface; // with the face's location applied
  GeomAbs_SurfaceType Type = GeomAbs_OtherSurface;
  bool Reversed = false;
  double Area = 0.0;
};

struct ShellInfo
{
  bool Closed = false; // in the model: no free edges
  // B-rep edges of the shell with more than two faces (a shell touching itself along an
  // edge): the mesh edges along them are rightly non-manifold.
  int NonManifoldEdges = 0;
  std::vector<int> Faces;
};

struct SolidInfo
{
  bool Closed = true; // every shell closed
  double Volume = 0.0;
  std::vector<std::pair<int, int>> Faces; // FaceId, +1 or -1 (orientation in the solid vs map)
};

struct ModelInfo
{
  TopoDS_Shape Shape;
  std::vector<FaceInfo> Faces; // FaceId k is Faces[k - 1]
  std::vector<ShellInfo> Shells;
  std::vector<SolidInfo> Solids;
  double Box[6] = { 0, 0, 0, 0, 0, 0 };
  double Diagonal = 0.0;
};

const char* SurfaceTypeName(GeomAbs_SurfaceType type)
{
  switch (type)
  {
    case GeomAbs_Plane:
      return "Plane";
    case GeomAbs_Cylinder:
      return "Cylinder";
    case GeomAbs_Cone:
      return "Cone";
    case GeomAbs_Sphere:
      return "Sphere";
    case GeomAbs_Torus:
      return "Torus";
    case GeomAbs_BezierSurface:
      return "Bezier";
    case GeomAbs_BSplineSurface:
      return "BSpline";
    case GeomAbs_SurfaceOfRevolution:
      return "Revolution";
    case GeomAbs_SurfaceOfExtrusion:
      return "Extrusion";
    case GeomAbs_OffsetSurface:
      return "Offset";
    default:
      return "Other";
  }
}

void DescribeModel(const TopoDS_Shape& shape, ModelInfo& model)
{
  model.Shape = shape;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  model.Faces.resize(static_cast<std::size_t>(faces.Extent()));
  for (int k = 1; k <= faces.Extent(); ++k)
  {
    FaceInfo& f = model.Faces[static_cast<std::size_t>(k - 1)];
    f.Face = TopoDS::Face(faces(k));
    f.Reversed = f.Face.Orientation() == TopAbs_REVERSED;
    try
    {
      f.Surface = BRep_Tool::Surface(f.Face);
      if (!f.Surface.IsNull())
        f.Type = GeomAdaptor_Surface(f.Surface).GetType();
      GProp_GProps props;
      BRepGProp::SurfaceProperties(f.Face, props);
      f.Area = std::abs(props.Mass());
    }
    catch (const Standard_Failure&)
    {
    }
  }
  TopTools_IndexedMapOfShape shells;
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  for (int k = 1; k <= shells.Extent(); ++k)
  {
    ShellInfo s;
    s.Closed = BRep_Tool::IsClosed(shells(k));
    TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
    TopExp::MapShapesAndUniqueAncestors(shells(k), TopAbs_EDGE, TopAbs_FACE, edgeFaces);
    for (int e = 1; e <= edgeFaces.Extent(); ++e)
      s.NonManifoldEdges += edgeFaces(e).Extent() > 2 ? 1 : 0;
    TopTools_IndexedMapOfShape own;
    TopExp::MapShapes(shells(k), TopAbs_FACE, own);
    for (int j = 1; j <= own.Extent(); ++j)
      s.Faces.push_back(faces.FindIndex(own(j)));
    model.Shells.push_back(std::move(s));
  }
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  for (int k = 1; k <= solids.Extent(); ++k)
  {
    SolidInfo s;
    for (TopExp_Explorer e(solids(k), TopAbs_SHELL); e.More(); e.Next())
      s.Closed = s.Closed && BRep_Tool::IsClosed(e.Current());
    for (TopExp_Explorer e(solids(k), TopAbs_FACE); e.More(); e.Next())
    {
      const int id = faces.FindIndex(e.Current());
      if (id < 1)
        continue;
      const bool same = e.Current().Orientation() ==
        model.Faces[static_cast<std::size_t>(id - 1)].Face.Orientation();
      s.Faces.emplace_back(id, same ? 1 : -1);
    }
    try
    {
      GProp_GProps props;
      BRepGProp::VolumeProperties(solids(k), props);
      s.Volume = props.Mass();
    }
    catch (const Standard_Failure&)
    {
    }
    model.Solids.push_back(std::move(s));
  }
  Bnd_Box box;
  // The exact box of the geometry (not BRepBndLib::Add's, which bounds B-spline control
  // points and adds tolerances: twice the diagonal on screw.step), without any triangulation:
  // the box the mesher's --relative-tolerance refers to.
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/false, /*useShapeTolerance=*/false);
  if (!box.IsVoid())
  {
    box.Get(model.Box[0], model.Box[2], model.Box[4], model.Box[1], model.Box[3], model.Box[5]);
    model.Diagonal = std::sqrt(box.SquareExtent());
  }
}

// ---------------------------------------------------------------------------------------
// The mesh: triangles with FaceId, points as given (not merged).

struct TriMesh
{
  std::vector<gp_XYZ> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> FaceIds;
  long long FannedCells = 0;   // polygons, quads, strips split into triangles
  long long SkippedCells = 0;  // vertices and lines
  double OwnDeflection = -1.0; // BRepMesh: the largest Poly_Triangulation::Deflection()
};

// The triangulations BRepMesh left on the faces, FaceId by the face map, oriented like the face.
void ExtractTriangulation(const ModelInfo& model, TriMesh& mesh)
{
  for (std::size_t k = 0; k < model.Faces.size(); ++k)
  {
    const FaceInfo& f = model.Faces[k];
    TopLoc_Location location;
    const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(f.Face, location);
    if (tri.IsNull() || tri->NbTriangles() == 0)
      continue;
    mesh.OwnDeflection = std::max(mesh.OwnDeflection, tri->Deflection());
    const gp_Trsf& trsf = location.Transformation();
    const int base = static_cast<int>(mesh.Points.size());
    for (int i = 1; i <= tri->NbNodes(); ++i)
      mesh.Points.push_back(tri->Node(i).Transformed(trsf).XYZ());
    for (int i = 1; i <= tri->NbTriangles(); ++i)
    {
      int a, b, c;
      tri->Triangle(i).Get(a, b, c);
      if (f.Reversed)
        std::swap(b, c);
      mesh.Triangles.push_back({ { base + a - 1, base + b - 1, base + c - 1 } });
      mesh.FaceIds.push_back(static_cast<int>(k + 1));
    }
  }
}

bool ReadMesh(const std::string& path, TriMesh& mesh, std::string& error)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    return error = "cannot read " + path + " as VTK XML polydata (.vtp)", false;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  if (!poly || poly->GetNumberOfCells() == 0)
    return error = "no cells in " + path, false;
  vtkDataArray* ids = poly->GetCellData()->GetArray("FaceId");
  if (!ids)
    return error = "mesh " + path +
             " has no cell array FaceId: each triangle must carry the 1-based FaceId of its CAD "
             "face (TopExp::MapShapes order)",
           false;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    mesh.Points.emplace_back(p[0], p[1], p[2]);
  }
  for (vtkIdType cell = 0; cell < poly->GetNumberOfCells(); ++cell)
  {
    const int type = poly->GetCellType(cell);
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    poly->GetCellPoints(cell, n, pts);
    const double value = ids->GetComponent(cell, 0);
    const int face =
      std::isfinite(value) && std::abs(value) < 2e9 ? static_cast<int>(std::lround(value)) : -1;
    auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c)
    {
      mesh.Triangles.push_back(
        { { static_cast<int>(a), static_cast<int>(b), static_cast<int>(c) } });
      mesh.FaceIds.push_back(face);
    };
    if (type == VTK_TRIANGLE && n == 3)
      add(pts[0], pts[1], pts[2]);
    else if ((type == VTK_POLYGON || type == VTK_QUAD) && n >= 3)
    {
      ++mesh.FannedCells;
      for (vtkIdType j = 1; j + 1 < n; ++j)
        add(pts[0], pts[j], pts[j + 1]);
    }
    else if (type == VTK_TRIANGLE_STRIP && n >= 3)
    {
      ++mesh.FannedCells;
      for (vtkIdType j = 0; j + 2 < n; ++j)
        if (j % 2 == 0)
          add(pts[j], pts[j + 1], pts[j + 2]);
        else
          add(pts[j + 1], pts[j], pts[j + 2]);
    }
    else
      ++mesh.SkippedCells;
  }
  if (mesh.Triangles.empty())
    return error = "no triangles in " + path, false;
  return true;
}

bool WriteMesh(const std::string& path, const TriMesh& mesh, std::string& error)
{
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
    points->SetPoint(
      static_cast<vtkIdType>(i), mesh.Points[i].X(), mesh.Points[i].Y(), mesh.Points[i].Z());
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> faceIds;
  faceIds->SetName("FaceId");
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const vtkIdType ids[3] = { mesh.Triangles[t][0], mesh.Triangles[t][1], mesh.Triangles[t][2] };
    cells->InsertNextCell(3, ids);
    faceIds->InsertNextValue(mesh.FaceIds[t]);
  }
  poly->SetPoints(points);
  poly->SetPolys(cells);
  poly->GetCellData()->AddArray(faceIds);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(poly);
  if (writer->Write() != 1)
    return error = "cannot write " + path, false;
  return true;
}

// ---------------------------------------------------------------------------------------
// Distance of a point to a face's untrimmed surface: closed forms for the elementary
// surfaces, Newton from the previous foot point otherwise, verified by global projections
// whenever a distance would raise the face's maximum (so the maximum is never a Newton
// artefact; Newton can only over-estimate, never under-estimate a distance).

double RayDistance(double r, double z, double dr, double dz)
{
  const double t = std::max(0.0, r * dr + z * dz);
  return std::hypot(r - t * dr, z - t * dz);
}

class FaceProjector
{
public:
  // generic: no closed forms, Newton and global projections on every surface (a cross-check).
  FaceProjector(const FaceInfo& face, bool generic)
    : Surface(face.Surface)
    , Type(generic ? GeomAbs_OtherSurface : face.Type)
  {
    if (Surface.IsNull())
      return;
    GeomAdaptor_Surface adaptor(Surface);
    switch (Type)
    {
      case GeomAbs_Plane:
        Plane = adaptor.Plane();
        break;
      case GeomAbs_Cylinder:
        Cylinder = adaptor.Cylinder();
        break;
      case GeomAbs_Cone:
        Cone = adaptor.Cone();
        break;
      case GeomAbs_Sphere:
        Sphere = adaptor.Sphere();
        break;
      case GeomAbs_Torus:
        Torus = adaptor.Torus();
        break;
      default:
      {
        Generic = std::make_unique<ShapeAnalysis_Surface>(Surface);
        BRepTools::UVBounds(face.Face, UMin, UMax, VMin, VMax);
        URange = std::max(UMax - UMin, 1e-300);
        VRange = std::max(VMax - VMin, 1e-300);
        UPeriodic = Surface->IsUPeriodic();
        VPeriodic = Surface->IsVPeriodic();
        // Untrimmed surface near the face: its UV box enlarged by a tenth, within the
        // surface's own bounds.
        double su0, su1, sv0, sv1;
        Surface->Bounds(su0, su1, sv0, sv1);
        UMin = std::max(su0, UMin - 0.1 * URange);
        UMax = std::min(su1, UMax + 0.1 * URange);
        VMin = std::max(sv0, VMin - 0.1 * VRange);
        VMax = std::min(sv1, VMax + 0.1 * VRange);
        // Start grid: 4 nodes per knot span of a B-spline (8..32 per direction).
        int nu = 16, nv = 16;
        if (adaptor.GetType() == GeomAbs_BSplineSurface)
        {
          nu = std::min(32, std::max(8, 4 * (adaptor.NbUKnots() - 1) + 1));
          nv = std::min(32, std::max(8, 4 * (adaptor.NbVKnots() - 1) + 1));
        }
        for (int i = 0; i <= nu; ++i)
          for (int j = 0; j <= nv; ++j)
          {
            const gp_Pnt2d node(UMin + (UMax - UMin) * i / nu, VMin + (VMax - VMin) * j / nv);
            try
            {
              GridPoints.push_back(Surface->Value(node.X(), node.Y()));
              GridUV.push_back(node);
            }
            catch (const Standard_Failure&)
            {
            }
          }
        break;
      }
    }
  }

  bool Valid() const { return !Surface.IsNull(); }

  // Distance of p to the surface; uv receives the foot point's parameters.
  // fresh: p is the first sample of a triangle (the previous foot point may be far).
  double Distance(const gp_Pnt& p, gp_Pnt2d& uv, double faceMax, bool fresh)
  {
    switch (Type)
    {
      case GeomAbs_Plane:
        ElSLib::Parameters(
          Plane, p, uv.ChangeCoord().ChangeCoord(1), uv.ChangeCoord().ChangeCoord(2));
        return Plane.Distance(p);
      case GeomAbs_Cylinder:
      {
        ElSLib::Parameters(
          Cylinder, p, uv.ChangeCoord().ChangeCoord(1), uv.ChangeCoord().ChangeCoord(2));
        return std::abs(gp_Lin(Cylinder.Axis()).Distance(p) - Cylinder.Radius());
      }
      case GeomAbs_Cone:
      {
        ElSLib::Parameters(
          Cone, p, uv.ChangeCoord().ChangeCoord(1), uv.ChangeCoord().ChangeCoord(2));
        const gp_Vec d(Cone.Apex(), p);
        const gp_Dir axis = Cone.Axis().Direction();
        const double z = d.Dot(gp_Vec(axis));
        const double r = std::sqrt(std::max(0.0, d.SquareMagnitude() - z * z));
        // The full (double) cone: in the half-plane through p, two rays from the apex.
        const double a = Cone.SemiAngle();
        return std::min(RayDistance(r, z, std::abs(std::sin(a)), std::cos(a)),
          RayDistance(r, z, std::abs(std::sin(a)), -std::cos(a)));
      }
      case GeomAbs_Sphere:
        ElSLib::Parameters(
          Sphere, p, uv.ChangeCoord().ChangeCoord(1), uv.ChangeCoord().ChangeCoord(2));
        return std::abs(p.Distance(Sphere.Location()) - Sphere.Radius());
      case GeomAbs_Torus:
      {
        ElSLib::Parameters(
          Torus, p, uv.ChangeCoord().ChangeCoord(1), uv.ChangeCoord().ChangeCoord(2));
        const gp_Vec d(Torus.Location(), p);
        const double z = d.Dot(gp_Vec(Torus.Axis().Direction()));
        const double r = std::sqrt(std::max(0.0, d.SquareMagnitude() - z * z));
        const double R = Torus.MajorRadius(), m = Torus.MinorRadius();
        return std::min(std::abs(std::hypot(r - R, z) - m), std::abs(std::hypot(r + R, z) - m));
      }
      default:
        return GenericDistance(p, uv, faceMax, fresh);
    }
  }

  // Unit normal Su x Sv at uv (not yet oriented like the face); false where it degenerates.
  bool Normal(const gp_Pnt2d& uv, gp_Vec& n) const
  {
    gp_Pnt p;
    gp_Vec du, dv;
    try
    {
      Surface->D1(uv.X(), uv.Y(), p, du, dv);
    }
    catch (const Standard_Failure&)
    {
      return false;
    }
    n = du.Crossed(dv);
    const double m = n.Magnitude();
    if (!(m > 1e-14 * du.Magnitude() * dv.Magnitude()) || m == 0.0)
      return false;
    n /= m;
    return true;
  }

private:
  // Newton on |S(u,v) - p|^2 from `start` (Gauss-Newton where the Hessian is not positive,
  // halved steps while the distance grows), kept within the face's UV box enlarged by a tenth
  // (periodic directions free). Returns the distance at the end; uv receives the parameters.
  double Newton(const gp_Pnt& p, gp_Pnt2d start, gp_Pnt2d& uv) const
  {
    double u = start.X(), v = start.Y();
    auto clamp = [&](double& a, double lo, double hi, bool periodic)
    {
      if (!periodic)
        a = std::min(std::max(a, lo), hi);
    };
    clamp(u, UMin, UMax, UPeriodic);
    clamp(v, VMin, VMax, VPeriodic);
    gp_Pnt s;
    gp_Vec su, sv, suu, svv, suv;
    Surface->D2(u, v, s, su, sv, suu, svv, suv);
    double dist2 = s.SquareDistance(p);
    for (int iteration = 0; iteration < 30; ++iteration)
    {
      const gp_Vec r(p, s);
      const double gu = su.Dot(r), gv = sv.Dot(r);
      double huu = su.Dot(su) + suu.Dot(r), hvv = sv.Dot(sv) + svv.Dot(r),
             huv = su.Dot(sv) + suv.Dot(r);
      double det = huu * hvv - huv * huv;
      if (!(huu > 0 && det > 1e-300))
      {
        huu = su.Dot(su);
        hvv = sv.Dot(sv);
        huv = su.Dot(sv);
        det = huu * hvv - huv * huv;
        if (!(det > 1e-300))
          break;
      }
      double du = -(hvv * gu - huv * gv) / det, dv = -(huu * gv - huv * gu) / det;
      bool improved = false;
      for (int halving = 0; halving < 12; ++halving, du *= 0.5, dv *= 0.5)
      {
        double un = u + du, vn = v + dv;
        clamp(un, UMin, UMax, UPeriodic);
        clamp(vn, VMin, VMax, VPeriodic);
        gp_Pnt sn;
        gp_Vec sun, svn, suun, svvn, suvn;
        Surface->D2(un, vn, sn, sun, svn, suun, svvn, suvn);
        const double d2 = sn.SquareDistance(p);
        if (d2 <= dist2)
        {
          const double stepU = std::abs(un - u), stepV = std::abs(vn - v);
          u = un;
          v = vn;
          s = sn;
          su = sun;
          sv = svn;
          suu = suun;
          svv = svvn;
          suv = suvn;
          improved = d2 < dist2 && (stepU > 1e-14 * URange || stepV > 1e-14 * VRange);
          dist2 = d2;
          break;
        }
      }
      if (!improved)
        break;
    }
    uv.SetCoord(u, v);
    return std::sqrt(dist2);
  }

  gp_Pnt2d Nearest(const gp_Pnt& p) const
  {
    std::size_t best = 0;
    double bestD2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < GridPoints.size(); ++i)
    {
      const double d2 = GridPoints[i].SquareDistance(p);
      if (d2 < bestD2)
      {
        bestD2 = d2;
        best = i;
      }
    }
    return GridUV.empty() ? gp_Pnt2d(0.5 * (UMin + UMax), 0.5 * (VMin + VMax)) : GridUV[best];
  }

  double GenericDistance(const gp_Pnt& p, gp_Pnt2d& uv, double faceMax, bool fresh)
  {
    double gap = std::numeric_limits<double>::infinity();
    try
    {
      if (fresh || !HasPrevious)
      {
        // A new triangle: start from the nearer of the last foot point and the nearest
        // node of a grid over the face's UV box.
        gp_Pnt2d start = Nearest(p);
        if (HasPrevious &&
          Surface->Value(Previous.X(), Previous.Y()).SquareDistance(p) <
            Surface->Value(start.X(), start.Y()).SquareDistance(p))
          start = Previous;
        gap = Newton(p, start, uv);
      }
      else
        gap = Newton(p, Previous, uv);
      if (!std::isfinite(gap) || gap > faceMax)
      {
        // Would raise the face's maximum: global projections, keep the smallest distance.
        gp_Pnt2d global = Generic->ValueOfUV(p, Precision::Confusion());
        gp_Pnt2d polished;
        const double d = Newton(p, global, polished);
        if (d < gap)
        {
          gap = d;
          uv = polished;
        }
      }
      if (gap > faceMax)
      {
        GeomAPI_ProjectPointOnSurf projection(p, Surface, UMin, UMax, VMin, VMax);
        if (projection.NbPoints() > 0 && projection.LowerDistance() < gap)
        {
          gap = projection.LowerDistance();
          double u, v;
          projection.LowerDistanceParameters(u, v);
          uv.SetCoord(u, v);
        }
      }
    }
    catch (const Standard_Failure&)
    {
    }
    if (std::isfinite(gap))
    {
      Previous = uv;
      HasPrevious = true;
    }
    return gap;
  }

  Handle(Geom_Surface) Surface;
  GeomAbs_SurfaceType Type;
  gp_Pln Plane;
  gp_Cylinder Cylinder;
  gp_Cone Cone;
  gp_Sphere Sphere;
  gp_Torus Torus;
  std::unique_ptr<ShapeAnalysis_Surface> Generic;
  double UMin = 0, UMax = 0, VMin = 0, VMax = 0, URange = 1, VRange = 1;
  bool UPeriodic = false, VPeriodic = false;
  std::vector<gp_Pnt> GridPoints;
  std::vector<gp_Pnt2d> GridUV;
  gp_Pnt2d Previous;
  bool HasPrevious = false;
};

// Sample points of a triangle, barycentric: centroid, vertices, edge midpoints, 5 interior
// points; --samples N takes the first N (1: centroid, 4: and vertices, 7: and midpoints).
const double SampleWeights[12][3] = { { 1.0 / 3, 1.0 / 3, 1.0 / 3 }, { 1, 0, 0 }, { 0, 1, 0 },
  { 0, 0, 1 }, { 0.5, 0.5, 0 }, { 0, 0.5, 0.5 }, { 0.5, 0, 0.5 }, { 4.0 / 6, 1.0 / 6, 1.0 / 6 },
  { 1.0 / 6, 4.0 / 6, 1.0 / 6 }, { 1.0 / 6, 1.0 / 6, 4.0 / 6 }, { 5.0 / 12, 5.0 / 12, 1.0 / 6 },
  { 1.0 / 6, 5.0 / 12, 5.0 / 12 } };
constexpr int CentroidSample = 0;

// ---------------------------------------------------------------------------------------
// Topology after merging points with identical coordinates.

struct EdgeStats
{
  long long Edges = 0;
  long long Boundary = 0;
  long long NonManifold = 0;
  long long Inconsistent = 0; // used twice in the same direction
};

EdgeStats CountEdges(const std::vector<std::array<int, 3>>& merged, const std::vector<int>& which)
{
  std::vector<std::uint64_t> keys; // (low id << 32 | high id) << 1 | direction bit
  keys.reserve(which.size() * 3);
  for (int t : which)
    for (int e = 0; e < 3; ++e)
    {
      const std::uint32_t a = static_cast<std::uint32_t>(merged[static_cast<std::size_t>(t)][e]);
      const std::uint32_t b =
        static_cast<std::uint32_t>(merged[static_cast<std::size_t>(t)][(e + 1) % 3]);
      if (a == b)
        continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      keys.push_back((key << 1) | (a < b ? 1u : 0u));
    }
  std::sort(keys.begin(), keys.end());
  EdgeStats s;
  for (std::size_t i = 0; i < keys.size();)
  {
    std::size_t j = i;
    while (j < keys.size() && (keys[j] >> 1) == (keys[i] >> 1))
      ++j;
    const std::size_t uses = j - i;
    ++s.Edges;
    if (uses == 1)
      ++s.Boundary;
    else if (uses > 2)
      ++s.NonManifold;
    else if ((keys[i] & 1u) == (keys[i + 1] & 1u))
      ++s.Inconsistent;
    i = j;
  }
  return s;
}

struct CoordKey
{
  std::uint64_t Bits[3];
  bool operator==(const CoordKey& o) const
  {
    return Bits[0] == o.Bits[0] && Bits[1] == o.Bits[1] && Bits[2] == o.Bits[2];
  }
};
struct CoordHash
{
  std::size_t operator()(const CoordKey& k) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t b : k.Bits)
      h = (h ^ b) * 1099511628211ull ^ (b >> 29);
    return static_cast<std::size_t>(h);
  }
};

// ---------------------------------------------------------------------------------------
// The report.

struct FaceReport
{
  long long Triangles = 0;
  double MaxDeviation = 0.0;
  double SumDeviation = 0.0;
  long long Samples = 0;
  double Area = 0.0; // mesh
};

struct ShellReport
{
  bool ClosedInModel = false;
  int ModelNonManifoldEdges = 0;
  long long Triangles = 0;
  EdgeStats Edges;
};

struct SolidReport
{
  bool Closed = false;
  double ModelVolume = 0.0;
  double MeshVolume = 0.0;
};

struct Report
{
  std::string ModelPath, MeshSource;
  double Deflection = 0.0;
  bool RelativeDeflection = false;
  double AngularDeflection = 0.0;
  double MeshingSeconds = -1.0;  // < 0: unknown
  double XcafReadSeconds = -1.0; // < 0: not measured
  double OwnDeflection = -1.0;   // largest Poly_Triangulation::Deflection (< 0: not BRepMesh)
  double CheckSeconds = 0.0;
  int Samples = 12;
  bool GenericProjection = false;
  long long Points = 0, MergedPoints = 0, Triangles = 0, FannedCells = 0, SkippedCells = 0;
  long long OutOfRange = 0, DegenerateTriangles = 0, Flipped = 0, NormalUnknown = 0;
  long long Unprojected = 0; // samples whose projection failed
  std::vector<int> Missing;
  std::vector<FaceReport> Faces;
  double MaxDeviation = 0.0, MeanDeviation = 0.0;
  int MaxDeviationFace = 0;
  double MedianMinAngle = 0.0, SmallestMinAngle = 0.0, Under10 = 0.0;
  EdgeStats Edges;
  std::vector<ShellReport> Shells;
  std::vector<SolidReport> Solids;
  double ModelArea = 0.0, MeshArea = 0.0, MaxFaceAreaError = 0.0;
  int MaxFaceAreaErrorFace = 0;
};

void Analyse(const ModelInfo& model, const TriMesh& mesh, Report& r)
{
  const std::size_t nFaces = model.Faces.size();
  r.Points = static_cast<long long>(mesh.Points.size());
  r.Triangles = static_cast<long long>(mesh.Triangles.size());
  r.FannedCells = mesh.FannedCells;
  r.SkippedCells = mesh.SkippedCells;
  r.OwnDeflection = mesh.OwnDeflection;
  r.Faces.assign(nFaces, FaceReport());

  // Triangles per face; out-of-range ids and point ids counted.
  std::vector<std::vector<int>> byFace(nFaces);
  std::vector<int> all;
  all.reserve(mesh.Triangles.size());
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    bool pointsOk = true;
    for (int v : mesh.Triangles[t])
      pointsOk = pointsOk && v >= 0 && static_cast<std::size_t>(v) < mesh.Points.size();
    if (!pointsOk)
    {
      ++r.OutOfRange; // a broken cell: counted with the bad FaceIds, left out of everything
      continue;
    }
    all.push_back(static_cast<int>(t));
    const int id = mesh.FaceIds[t];
    if (id < 1 || static_cast<std::size_t>(id) > nFaces)
      ++r.OutOfRange;
    else
      byFace[static_cast<std::size_t>(id - 1)].push_back(static_cast<int>(t));
  }
  for (std::size_t k = 0; k < nFaces; ++k)
    if (byFace[k].empty())
      r.Missing.push_back(static_cast<int>(k + 1));

  // Minimum angles.
  std::vector<double> minAngles;
  minAngles.reserve(all.size());
  for (int t : all)
  {
    const auto& tri = mesh.Triangles[static_cast<std::size_t>(t)];
    double smallest = 180.0;
    for (int c = 0; c < 3; ++c)
    {
      const gp_XYZ& o = mesh.Points[static_cast<std::size_t>(tri[c])];
      const gp_XYZ a = mesh.Points[static_cast<std::size_t>(tri[(c + 1) % 3])] - o;
      const gp_XYZ b = mesh.Points[static_cast<std::size_t>(tri[(c + 2) % 3])] - o;
      const double angle = a.SquareModulus() == 0.0 || b.SquareModulus() == 0.0
        ? 0.0
        : std::atan2(a.Crossed(b).Modulus(), a.Dot(b)) * Degrees;
      smallest = std::min(smallest, angle);
    }
    minAngles.push_back(smallest);
  }
  if (!minAngles.empty())
  {
    const long long under =
      std::count_if(minAngles.begin(), minAngles.end(), [](double a) { return a < 10.0; });
    r.Under10 = 100.0 * static_cast<double>(under) / static_cast<double>(minAngles.size());
    r.SmallestMinAngle = *std::min_element(minAngles.begin(), minAngles.end());
    std::nth_element(minAngles.begin(), minAngles.begin() + static_cast<long>(minAngles.size() / 2),
      minAngles.end());
    r.MedianMinAngle = minAngles[minAngles.size() / 2];
  }

  // Deviation, area, orientation, per face.
  double sumDeviation = 0.0;
  long long samples = 0;
  for (std::size_t k = 0; k < nFaces; ++k)
  {
    FaceReport& fr = r.Faces[k];
    fr.Triangles = static_cast<long long>(byFace[k].size());
    if (byFace[k].empty())
      continue;
    FaceProjector projector(model.Faces[k], r.GenericProjection);
    const double orientation = model.Faces[k].Reversed ? -1.0 : 1.0;
    for (int t : byFace[k])
    {
      const auto& tri = mesh.Triangles[static_cast<std::size_t>(t)];
      const gp_XYZ& p0 = mesh.Points[static_cast<std::size_t>(tri[0])];
      const gp_XYZ& p1 = mesh.Points[static_cast<std::size_t>(tri[1])];
      const gp_XYZ& p2 = mesh.Points[static_cast<std::size_t>(tri[2])];
      const gp_XYZ cross = (p1 - p0).Crossed(p2 - p0);
      fr.Area += 0.5 * cross.Modulus();
      if (cross.SquareModulus() == 0.0)
        ++r.DegenerateTriangles;
      if (!projector.Valid())
      {
        r.Unprojected += r.Samples;
        continue;
      }
      gp_Pnt2d uv, centroidUV;
      bool centroidKnown = false;
      for (int s = 0; s < r.Samples; ++s)
      {
        const gp_Pnt p(
          p0 * SampleWeights[s][0] + p1 * SampleWeights[s][1] + p2 * SampleWeights[s][2]);
        const double d = projector.Distance(p, uv, fr.MaxDeviation, s == 0);
        if (!std::isfinite(d))
        {
          ++r.Unprojected;
          continue;
        }
        fr.MaxDeviation = std::max(fr.MaxDeviation, d);
        fr.SumDeviation += d;
        ++fr.Samples;
        if (s == CentroidSample)
        {
          centroidUV = uv;
          centroidKnown = true;
        }
      }
      if (!centroidKnown)
      {
        const double d = projector.Distance(gp_Pnt((p0 + p1 + p2) / 3.0), centroidUV,
          std::numeric_limits<double>::infinity(), r.Samples == 1);
        centroidKnown = std::isfinite(d);
      }
      gp_Vec n;
      if (centroidKnown && cross.SquareModulus() > 0.0 && projector.Normal(centroidUV, n))
      {
        if (orientation * n.XYZ().Dot(cross) < 0.0)
          ++r.Flipped;
      }
      else
        ++r.NormalUnknown;
    }
    sumDeviation += fr.SumDeviation;
    samples += fr.Samples;
    if (fr.MaxDeviation > r.MaxDeviation)
    {
      r.MaxDeviation = fr.MaxDeviation;
      r.MaxDeviationFace = static_cast<int>(k + 1);
    }
  }
  r.MeanDeviation = samples > 0 ? sumDeviation / static_cast<double>(samples) : 0.0;
  for (std::size_t k = 0; k < nFaces; ++k)
  {
    r.ModelArea += model.Faces[k].Area;
    r.MeshArea += r.Faces[k].Area;
    if (model.Faces[k].Area > 0.0)
    {
      const double e = std::abs(r.Faces[k].Area - model.Faces[k].Area) / model.Faces[k].Area;
      if (e > r.MaxFaceAreaError)
      {
        r.MaxFaceAreaError = e;
        r.MaxFaceAreaErrorFace = static_cast<int>(k + 1);
      }
    }
  }

  // Topology after merging identical coordinates (-0 and +0 are the same location).
  std::vector<std::array<int, 3>> merged(mesh.Triangles.size(), { { 0, 0, 0 } });
  {
    std::unordered_map<CoordKey, int, CoordHash> ids;
    ids.reserve(mesh.Points.size());
    std::vector<int> pointId(mesh.Points.size());
    for (std::size_t i = 0; i < mesh.Points.size(); ++i)
    {
      CoordKey key;
      for (int c = 0; c < 3; ++c)
      {
        const double x = mesh.Points[i].Coord(c + 1) + 0.0;
        std::memcpy(&key.Bits[c], &x, sizeof(double));
      }
      pointId[i] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
    }
    r.MergedPoints = static_cast<long long>(ids.size());
    for (int t : all)
      for (int c = 0; c < 3; ++c)
        merged[static_cast<std::size_t>(t)][c] =
          pointId[static_cast<std::size_t>(mesh.Triangles[static_cast<std::size_t>(t)][c])];
  }
  r.Edges = CountEdges(merged, all);
  for (const ShellInfo& shell : model.Shells)
  {
    ShellReport sr;
    sr.ClosedInModel = shell.Closed;
    sr.ModelNonManifoldEdges = shell.NonManifoldEdges;
    std::vector<int> which;
    for (int f : shell.Faces)
      if (f >= 1)
        which.insert(which.end(), byFace[static_cast<std::size_t>(f - 1)].begin(),
          byFace[static_cast<std::size_t>(f - 1)].end());
    sr.Triangles = static_cast<long long>(which.size());
    sr.Edges = CountEdges(merged, which);
    r.Shells.push_back(sr);
  }

  // Signed volume per solid, relative to the box centre (divergence theorem).
  const gp_XYZ centre(0.5 * (model.Box[0] + model.Box[1]), 0.5 * (model.Box[2] + model.Box[3]),
    0.5 * (model.Box[4] + model.Box[5]));
  std::vector<double> faceVolume(nFaces, 0.0);
  for (std::size_t k = 0; k < nFaces; ++k)
    for (int t : byFace[k])
    {
      const auto& tri = mesh.Triangles[static_cast<std::size_t>(t)];
      const gp_XYZ a = mesh.Points[static_cast<std::size_t>(tri[0])] - centre;
      const gp_XYZ b = mesh.Points[static_cast<std::size_t>(tri[1])] - centre;
      const gp_XYZ c = mesh.Points[static_cast<std::size_t>(tri[2])] - centre;
      faceVolume[k] += a.Dot(b.Crossed(c)) / 6.0;
    }
  for (const SolidInfo& solid : model.Solids)
  {
    SolidReport sr;
    sr.Closed = solid.Closed;
    sr.ModelVolume = solid.Volume;
    for (const auto& f : solid.Faces)
      sr.MeshVolume += f.second * faceVolume[static_cast<std::size_t>(f.first - 1)];
    r.Solids.push_back(sr);
  }
}

// ---------------------------------------------------------------------------------------
// Output.

std::string Num(double v)
{
  if (!std::isfinite(v))
    return "null";
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

std::string Quoted(const std::string& text)
{
  std::string out = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
      out += '\\';
    if (static_cast<unsigned char>(c) < 0x20)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

double RelativeError(double value, double reference)
{
  return reference != 0.0 ? std::abs(value - reference) / std::abs(reference)
                          : (value == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
}

struct Summary
{
  long long ClosedShells = 0, ClosedShellsClosedInMesh = 0, ClosedShellBoundary = 0,
            ClosedShellNonManifold = 0, ClosedSolids = 0, NegativeVolumes = 0,
            NonManifoldInModel = 0;
  double MaxVolumeError = 0.0;
};

Summary Summarise(const Report& r)
{
  Summary s;
  for (const ShellReport& sh : r.Shells)
    if (sh.ClosedInModel)
    {
      ++s.ClosedShells;
      // Non-manifold mesh edges count only where the B-rep shell is manifold.
      const bool manifold = sh.ModelNonManifoldEdges == 0;
      s.NonManifoldInModel += manifold ? 0 : 1;
      s.ClosedShellBoundary += sh.Edges.Boundary;
      s.ClosedShellNonManifold += manifold ? sh.Edges.NonManifold : 0;
      if (sh.Triangles > 0 && sh.Edges.Boundary == 0 && (sh.Edges.NonManifold == 0 || !manifold))
        ++s.ClosedShellsClosedInMesh;
    }
  for (const SolidReport& so : r.Solids)
    if (so.Closed)
    {
      ++s.ClosedSolids;
      if (!(so.MeshVolume > 0.0))
        ++s.NegativeVolumes;
      s.MaxVolumeError = std::max(s.MaxVolumeError, RelativeError(so.MeshVolume, so.ModelVolume));
    }
  return s;
}

void PrintJson(const ModelInfo& model, const Report& r, bool perFace, std::ostream& out)
{
  const Summary s = Summarise(r);
  const double d = model.Diagonal > 0 ? model.Diagonal : 1.0;
  out << "{\n  \"model\": " << Quoted(r.ModelPath) << ",\n  \"mesh\": " << Quoted(r.MeshSource)
      << ",\n  \"bbox\": [" << Num(model.Box[0]) << ", " << Num(model.Box[1]) << ", "
      << Num(model.Box[2]) << ", " << Num(model.Box[3]) << ", " << Num(model.Box[4]) << ", "
      << Num(model.Box[5]) << "],\n  \"diagonal\": " << Num(model.Diagonal);
  if (r.MeshSource == "brepmesh")
    out << ",\n  \"deflection\": " << Num(r.Deflection)
        << ",\n  \"deflection_is_relative\": " << (r.RelativeDeflection ? "true" : "false")
        << ",\n  \"angular_deflection\": " << Num(r.AngularDeflection)
        << ",\n  \"brepmesh_recorded_deflection\": " << Num(r.OwnDeflection);
  out << ",\n  \"faces\": " << model.Faces.size()
      << ",\n  \"faces_with_triangles\": " << model.Faces.size() - r.Missing.size()
      << ",\n  \"missing_faces\": [";
  for (std::size_t i = 0; i < r.Missing.size(); ++i)
    out << (i ? ", " : "") << r.Missing[i];
  out << "],\n  \"faceid_out_of_range\": " << r.OutOfRange << ",\n  \"triangles\": " << r.Triangles
      << ",\n  \"points\": " << r.Points << ",\n  \"merged_points\": " << r.MergedPoints
      << ",\n  \"fanned_cells\": " << r.FannedCells << ",\n  \"skipped_cells\": " << r.SkippedCells
      << ",\n  \"degenerate_triangles\": " << r.DegenerateTriangles
      << ",\n  \"meshing_seconds\": " << (r.MeshingSeconds >= 0 ? Num(r.MeshingSeconds) : "null")
      << ",\n  \"xcaf_read_seconds\": "
      << (r.XcafReadSeconds >= 0 ? Num(r.XcafReadSeconds) : "null")
      << ",\n  \"triangles_per_second\": "
      << (r.MeshingSeconds > 0 ? Num(static_cast<double>(r.Triangles) / r.MeshingSeconds) : "null")
      << ",\n  \"samples_per_triangle\": " << r.Samples
      << ",\n  \"unprojected_samples\": " << r.Unprojected
      << ",\n  \"deviation\": {\"max\": " << Num(r.MaxDeviation)
      << ", \"mean\": " << Num(r.MeanDeviation) << ", \"max_relative\": " << Num(r.MaxDeviation / d)
      << ", \"mean_relative\": " << Num(r.MeanDeviation / d)
      << ", \"max_face\": " << r.MaxDeviationFace << "}"
      << ",\n  \"min_angle\": {\"median\": " << Num(r.MedianMinAngle)
      << ", \"smallest\": " << Num(r.SmallestMinAngle)
      << ", \"under_10_percent\": " << Num(r.Under10) << "}"
      << ",\n  \"edges\": {\"total\": " << r.Edges.Edges << ", \"boundary\": " << r.Edges.Boundary
      << ", \"non_manifold\": " << r.Edges.NonManifold
      << ", \"orientation_inconsistent\": " << r.Edges.Inconsistent << "}"
      << ",\n  \"flipped_triangles\": " << r.Flipped
      << ",\n  \"normal_unknown_triangles\": " << r.NormalUnknown
      << ",\n  \"area\": {\"model\": " << Num(r.ModelArea) << ", \"mesh\": " << Num(r.MeshArea)
      << ", \"relative_error\": " << Num(RelativeError(r.MeshArea, r.ModelArea))
      << ", \"max_face_relative_error\": " << Num(r.MaxFaceAreaError)
      << ", \"max_face\": " << r.MaxFaceAreaErrorFace << "}"
      << ",\n  \"closed_shells\": " << s.ClosedShells
      << ",\n  \"closed_shells_closed_in_mesh\": " << s.ClosedShellsClosedInMesh
      << ",\n  \"closed_shell_boundary_edges\": " << s.ClosedShellBoundary
      << ",\n  \"closed_shell_non_manifold_edges\": " << s.ClosedShellNonManifold
      << ",\n  \"closed_shells_non_manifold_in_model\": " << s.NonManifoldInModel
      << ",\n  \"shells\": [";
  for (std::size_t i = 0; i < r.Shells.size(); ++i)
  {
    const ShellReport& sh = r.Shells[i];
    out << (i ? ",\n    " : "\n    ") << "{\"id\": " << i + 1
        << ", \"closed_in_model\": " << (sh.ClosedInModel ? "true" : "false")
        << ", \"faces\": " << model.Shells[i].Faces.size() << ", \"triangles\": " << sh.Triangles
        << ", \"boundary_edges\": " << sh.Edges.Boundary
        << ", \"non_manifold_edges\": " << sh.Edges.NonManifold
        << ", \"model_non_manifold_edges\": " << sh.ModelNonManifoldEdges
        << ", \"orientation_inconsistent_edges\": " << sh.Edges.Inconsistent << "}";
  }
  out << "],\n  \"closed_solids\": " << s.ClosedSolids
      << ",\n  \"solids_with_nonpositive_volume\": " << s.NegativeVolumes
      << ",\n  \"max_volume_relative_error\": " << Num(s.MaxVolumeError) << ",\n  \"solids\": [";
  for (std::size_t i = 0; i < r.Solids.size(); ++i)
  {
    const SolidReport& so = r.Solids[i];
    out << (i ? ",\n    " : "\n    ") << "{\"id\": " << i + 1
        << ", \"closed\": " << (so.Closed ? "true" : "false")
        << ", \"model_volume\": " << Num(so.ModelVolume)
        << ", \"mesh_volume\": " << Num(so.MeshVolume)
        << ", \"relative_error\": " << Num(RelativeError(so.MeshVolume, so.ModelVolume)) << "}";
  }
  out << "]";
  if (perFace)
  {
    out << ",\n  \"per_face\": [";
    for (std::size_t k = 0; k < r.Faces.size(); ++k)
    {
      const FaceReport& f = r.Faces[k];
      out << (k ? ",\n    " : "\n    ") << "{\"id\": " << k + 1 << ", \"type\": \""
          << SurfaceTypeName(model.Faces[k].Type) << "\", \"triangles\": " << f.Triangles
          << ", \"max_deviation\": " << Num(f.MaxDeviation) << ", \"mean_deviation\": "
          << Num(f.Samples ? f.SumDeviation / static_cast<double>(f.Samples) : 0.0)
          << ", \"model_area\": " << Num(model.Faces[k].Area) << ", \"mesh_area\": " << Num(f.Area)
          << "}";
    }
    out << "]";
  }
  out << ",\n  \"check_seconds\": " << Num(r.CheckSeconds) << "\n}\n";
}

void PrintTable(const ModelInfo& model, const Report& r, bool perFace, std::ostream& out)
{
  const Summary s = Summarise(r);
  const double d = model.Diagonal > 0 ? model.Diagonal : 1.0;
  auto row = [&](const std::string& key, const std::string& value)
  { out << std::left << std::setw(34) << key << value << "\n"; };
  row("model", r.ModelPath);
  row("mesh", r.MeshSource);
  if (r.MeshSource == "brepmesh")
    row("deflection",
      Num(r.Deflection) + (r.RelativeDeflection ? " (relative, per edge/face)" : " (absolute)") +
        ", angular " + Num(r.AngularDeflection));
  if (r.OwnDeflection >= 0)
    row("BRepMesh recorded deflection",
      Num(r.OwnDeflection) + " (Poly_Triangulation::Deflection, largest)");
  row("bounding-box diagonal", Num(model.Diagonal));
  row("faces in model", std::to_string(model.Faces.size()));
  std::string missing = std::to_string(model.Faces.size() - r.Missing.size());
  if (!r.Missing.empty())
  {
    missing += " (missing:";
    for (std::size_t i = 0; i < r.Missing.size() && i < 50; ++i)
      missing += " " + std::to_string(r.Missing[i]);
    missing += r.Missing.size() > 50 ? " ...)" : ")";
  }
  row("faces with triangles", missing);
  if (r.OutOfRange)
    row("FaceId out of range", std::to_string(r.OutOfRange) + " triangles");
  row("triangles", std::to_string(r.Triangles));
  row("points", std::to_string(r.Points) + " (" + std::to_string(r.MergedPoints) + " distinct)");
  if (r.FannedCells || r.SkippedCells)
    row("non-triangle cells",
      std::to_string(r.FannedCells) + " split, " + std::to_string(r.SkippedCells) +
        " skipped (vertices/lines)");
  if (r.MeshingSeconds >= 0)
  {
    row("meshing time (s)", Num(r.MeshingSeconds));
    if (r.MeshingSeconds > 0)
      row("triangles/s", Num(static_cast<double>(r.Triangles) / r.MeshingSeconds));
  }
  row("deviation max",
    Num(r.MaxDeviation) + " (" + Num(r.MaxDeviation / d) + " of diagonal, face " +
      std::to_string(r.MaxDeviationFace) + ")");
  row("deviation mean",
    Num(r.MeanDeviation) + " (" + std::to_string(r.Samples) + " samples/triangle)");
  if (r.Unprojected)
    row("unprojected samples", std::to_string(r.Unprojected));
  row("min angle median (deg)", Num(r.MedianMinAngle));
  row("triangles with min angle < 10", Num(r.Under10) + " %");
  row("degenerate triangles", std::to_string(r.DegenerateTriangles));
  row("boundary edges (merged points)", std::to_string(r.Edges.Boundary));
  row("non-manifold edges", std::to_string(r.Edges.NonManifold));
  row("orientation-inconsistent edges", std::to_string(r.Edges.Inconsistent));
  row("closed shells closed in mesh",
    std::to_string(s.ClosedShellsClosedInMesh) + " of " + std::to_string(s.ClosedShells) +
      " (boundary edges " + std::to_string(s.ClosedShellBoundary) + ", non-manifold " +
      std::to_string(s.ClosedShellNonManifold) + "; " + std::to_string(s.NonManifoldInModel) +
      " non-manifold in the model, whose non-manifold edges are not counted)");
  row("area model / mesh",
    Num(r.ModelArea) + " / " + Num(r.MeshArea) + " (relative error " +
      Num(RelativeError(r.MeshArea, r.ModelArea)) + ")");
  row("face area error max (relative)",
    Num(r.MaxFaceAreaError) + " (face " + std::to_string(r.MaxFaceAreaErrorFace) + ")");
  row("flipped triangles",
    std::to_string(r.Flipped) + " (normal unknown: " + std::to_string(r.NormalUnknown) + ")");
  row("closed solids",
    std::to_string(s.ClosedSolids) + " (non-positive mesh volume: " +
      std::to_string(s.NegativeVolumes) + ", max volume error " + Num(s.MaxVolumeError) + ")");
  for (std::size_t i = 0; i < r.Solids.size() && i < 20; ++i)
    row("  solid " + std::to_string(i + 1),
      "volume model " + Num(r.Solids[i].ModelVolume) + ", mesh " + Num(r.Solids[i].MeshVolume) +
        (r.Solids[i].Closed ? "" : " (not closed)"));
  if (perFace)
  {
    out << "\n  face  type        triangles  max deviation  area model     area mesh\n";
    for (std::size_t k = 0; k < r.Faces.size(); ++k)
      out << std::right << std::setw(6) << k + 1 << "  " << std::left << std::setw(11)
          << SurfaceTypeName(model.Faces[k].Type) << std::right << std::setw(10)
          << r.Faces[k].Triangles << "  " << std::setw(13) << Num(r.Faces[k].MaxDeviation) << "  "
          << std::setw(13) << Num(model.Faces[k].Area) << "  " << std::setw(13)
          << Num(r.Faces[k].Area) << "\n";
  }
  if (r.XcafReadSeconds >= 0)
    row("OCCT XCAF read (s)", Num(r.XcafReadSeconds));
  row("check time (s)", Num(r.CheckSeconds));
}

void PrintInfo(const ModelInfo& model, const std::string& path, bool json)
{
  long long closedShells = 0;
  for (const ShellInfo& s : model.Shells)
    closedShells += s.Closed ? 1 : 0;
  double area = 0.0;
  for (const FaceInfo& f : model.Faces)
    area += f.Area;
  if (json)
    std::cout << "{\n  \"model\": " << Quoted(path) << ",\n  \"faces\": " << model.Faces.size()
              << ",\n  \"shells\": " << model.Shells.size()
              << ",\n  \"closed_shells\": " << closedShells
              << ",\n  \"solids\": " << model.Solids.size() << ",\n  \"area\": " << Num(area)
              << ",\n  \"diagonal\": " << Num(model.Diagonal) << "\n}\n";
  else
    std::cout << "model " << path << "\nfaces " << model.Faces.size() << "\nshells "
              << model.Shells.size() << " (" << closedShells << " closed)\nsolids "
              << model.Solids.size() << "\narea " << Num(area) << "\ndiagonal "
              << Num(model.Diagonal) << "\n";
}

const char* Usage =
  "usage: lattice-cad-check MODEL.(step|stp|iges|igs|brep)\n"
  "         [--mesh MESH.vtp [--mesh-seconds S]\n"
  "          | --brepmesh (--deflection ABS | --relative-deflection R) [--angular-deflection A]]\n"
  "         [--samples N] [--generic-projection] [--per-face] [--json] [--write-mesh OUT.vtp] "
  "[--info]\n"
  "         [--xcaf-read-time]\n"
  "  --mesh FILE            check this mesh (cell array FaceId required)\n"
  "  --mesh-seconds S       its meshing time, for the report\n"
  "  --brepmesh             mesh with BRepMesh_IncrementalMesh (one thread; only that call is "
  "timed)\n"
  "  --deflection ABS       BRepMesh absolute linear deflection\n"
  "  --relative-deflection R  BRepMesh deflection relative to each edge/face size\n"
  "  --angular-deflection A BRepMesh angular deflection in radians (default 0.5)\n"
  "  --samples N            sample points per triangle, 1..12 (default 12): centroid, 3 vertices,\n"
  "                         3 edge midpoints, 5 interior points, the first N of them\n"
  "  --generic-projection   no closed-form distances to planes, cylinders, cones, spheres,\n"
  "                         tori: Newton and OCCT projections everywhere (slower; a cross-check)\n"
  "  --per-face             per-face deviation and area\n"
  "  --json                 one JSON object instead of the table\n"
  "  --write-mesh FILE      write the checked mesh as .vtp with FaceId (points not merged)\n"
  "  --info                 only load the model and print faces, shells, solids, diagonal\n"
  "  --xcaf-read-time       also time OCCT's XCAF reader on the file (names and colours;\n"
  "                         BRepTools::Read for BREP), first thing: xcaf_read_seconds\n";

} // namespace

int main(int argc, char* argv[])
{
  std::string modelPath, meshPath, writePath;
  bool brepmesh = false, json = false, perFace = false, info = false, generic = false;
  bool timeXcafRead = false;
  double deflection = -1.0, relativeDeflection = -1.0, angular = 0.5, meshSeconds = -1.0;
  int samples = 12;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "lattice-cad-check: " << a << " needs " << what << "\n" << Usage;
        std::exit(2);
      }
      return argv[++i];
    };
    auto number = [&](const char* what)
    {
      const std::string text = value(what);
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
      {
        std::cerr << "lattice-cad-check: " << a << ": not a number: " << text << "\n";
        std::exit(2);
      }
      return v;
    };
    if (a == "--mesh")
      meshPath = value("a file");
    else if (a == "--mesh-seconds")
      meshSeconds = number("seconds");
    else if (a == "--brepmesh")
      brepmesh = true;
    else if (a == "--deflection")
      deflection = number("a length");
    else if (a == "--relative-deflection")
      relativeDeflection = number("a ratio");
    else if (a == "--angular-deflection")
      angular = number("radians");
    else if (a == "--samples")
      samples = static_cast<int>(number("a count"));
    else if (a == "--json")
      json = true;
    else if (a == "--per-face")
      perFace = true;
    else if (a == "--generic-projection")
      generic = true;
    else if (a == "--info")
      info = true;
    else if (a == "--xcaf-read-time")
      timeXcafRead = true;
    else if (a == "--write-mesh")
      writePath = value("a file");
    else if (a == "-h" || a == "--help")
    {
      std::cout << Usage;
      return 0;
    }
    else if (!a.empty() && a[0] == '-')
    {
      std::cerr << "lattice-cad-check: unknown option " << a << "\n" << Usage;
      return 2;
    }
    else if (modelPath.empty())
      modelPath = a;
    else
    {
      std::cerr << "lattice-cad-check: more than one model given\n" << Usage;
      return 2;
    }
  }
  if (modelPath.empty() || (!info && brepmesh == !meshPath.empty()))
  {
    std::cerr << "lattice-cad-check: give a model and either --mesh or --brepmesh\n" << Usage;
    return 2;
  }
  if (brepmesh && ((deflection > 0) == (relativeDeflection > 0)))
  {
    std::cerr << "lattice-cad-check: --brepmesh needs exactly one positive --deflection or "
                 "--relative-deflection\n";
    return 2;
  }
  if (samples < 1 || samples > 12 || !(angular > 0))
  {
    std::cerr << "lattice-cad-check: --samples must be 1..12 and --angular-deflection positive\n";
    return 2;
  }

  // OCCT's messages (IGES reading prints to stdout) go to stderr, warnings and worse only:
  // stdout carries the report alone.
  const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
  messenger->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  messenger->AddPrinter(new Message_PrinterOStream("cerr", false, Message_Warning));

  // First, before this process has read anything (as a viewer opening the file would).
  const double xcafRead = timeXcafRead ? XcafReadSeconds(modelPath) : -1.0;
  std::string error;
  TopoDS_Shape shape;
  if (!LoadModel(modelPath, shape, error))
  {
    std::cerr << "lattice-cad-check: " << error << "\n";
    return 1;
  }
  ModelInfo model;
  DescribeModel(shape, model);
  if (info)
  {
    PrintInfo(model, modelPath, json);
    return 0;
  }

  Report report;
  report.ModelPath = modelPath;
  report.XcafReadSeconds = xcafRead;
  report.Samples = samples;
  report.GenericProjection = generic;
  TriMesh mesh;
  if (brepmesh)
  {
    report.MeshSource = "brepmesh";
    report.RelativeDeflection = relativeDeflection > 0;
    report.Deflection = report.RelativeDeflection ? relativeDeflection : deflection;
    report.AngularDeflection = angular;
    BRepTools::Clean(shape);
    try
    {
      const auto start = std::chrono::steady_clock::now();
      BRepMesh_IncrementalMesh mesher(
        shape, report.Deflection, report.RelativeDeflection, angular, /*inParallel=*/false);
      report.MeshingSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    catch (const Standard_Failure& failure)
    {
      std::cerr << "lattice-cad-check: BRepMesh failed: " << failure.GetMessageString() << "\n";
      return 1;
    }
    ExtractTriangulation(model, mesh);
  }
  else
  {
    report.MeshSource = meshPath;
    report.MeshingSeconds = meshSeconds;
    if (!ReadMesh(meshPath, mesh, error))
    {
      std::cerr << "lattice-cad-check: " << error << "\n";
      return 1;
    }
  }
  if (!writePath.empty() && !WriteMesh(writePath, mesh, error))
  {
    std::cerr << "lattice-cad-check: " << error << "\n";
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  Analyse(model, mesh, report);
  report.CheckSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (json)
    PrintJson(model, report, perFace, std::cout);
  else
    PrintTable(model, report, perFace, std::cout);
  return 0;
}
