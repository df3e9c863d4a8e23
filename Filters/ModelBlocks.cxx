#include "ModelBlocks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkStructuredGrid.h"

#include <cmath>

namespace lattice
{
namespace input
{
namespace
{

template<typename Array>
vtkSmartPointer<Array> NamedArray(const char* name, int components = 1)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

void AddInt(vtkFieldData* fd, const char* name, int value)
{
  auto a = NamedArray<vtkIntArray>(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void AddString(vtkFieldData* fd, const char* name, const std::string& value)
{
  auto a = NamedArray<vtkStringArray>(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void SetBlock(vtkMultiBlockDataSet* parent, unsigned int k, vtkDataObject* block, const char* name)
{
  parent->SetBlock(k, block);
  parent->GetMetaData(k)->Set(vtkCompositeDataSet::NAME(), name);
}

// The model format's version (root field data LatticeModel): 2 adds analytic faces (face
// field data AnalyticSurface, ...); files of version 1 read as they are.
constexpr int FormatVersion = 2;

// An analytic face's surface block: one point, its frame's origin (the face's field data
// holds the surface; readers of format 1 reject the face instead of misreading it). Polydata,
// not a structured grid: building one of those costs seven times as much, on every face.
vtkSmartPointer<vtkPolyData> AnalyticPoint(const AnalyticSurfaceData& a)
{
  auto point = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(a.Origin.data());
  point->SetPoints(points);
  return point;
}

void AddAnalytic(vtkFieldData* fd, const AnalyticSurfaceData& a)
{
  AddString(fd, "AnalyticSurface", AnalyticKindName(a.Type));
  auto frame = NamedArray<vtkDoubleArray>("AnalyticFrame", 12);
  double f[12];
  for (int k = 0; k < 3; ++k)
  {
    f[k] = a.Origin[static_cast<std::size_t>(k)];
    f[3 + k] = a.XAxis[static_cast<std::size_t>(k)];
    f[6 + k] = a.YAxis[static_cast<std::size_t>(k)];
    f[9 + k] = a.ZAxis[static_cast<std::size_t>(k)];
  }
  frame->InsertNextTuple(f);
  fd->AddArray(frame);
  auto sizes = NamedArray<vtkDoubleArray>("AnalyticSizes", 3);
  const double s[3] = { a.Radius, a.MinorRadius, a.SemiAngle };
  sizes->InsertNextTuple(s);
  fd->AddArray(sizes);
  auto range = NamedArray<vtkDoubleArray>("AnalyticRange", 4);
  const double r[4] = { a.Range.u0, a.Range.u1, a.Range.v0, a.Range.v1 };
  range->InsertNextTuple(r);
  fd->AddArray(range);
}

vtkSmartPointer<vtkStructuredGrid> SurfaceGrid(const NurbsSurfaceData& s)
{
  const int nu = s.U.NumberOfControlPoints();
  const int nv = s.V.NumberOfControlPoints();
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(nu, nv, 1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const std::size_t n = s.Points.size() / 3;
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (std::size_t k = 0; k < n; ++k)
    points->SetPoint(static_cast<vtkIdType>(k), &s.Points[3 * k]);
  grid->SetPoints(points);
  auto weights = NamedArray<vtkDoubleArray>("Weights");
  for (std::size_t k = 0; k < n; ++k)
    weights->InsertNextValue(s.Weights.empty() ? 1.0 : s.Weights[k]);
  grid->GetPointData()->AddArray(weights);
  auto ku = NamedArray<vtkDoubleArray>("KnotsU");
  for (double t : s.U.Knots)
    ku->InsertNextValue(t);
  auto kv = NamedArray<vtkDoubleArray>("KnotsV");
  for (double t : s.V.Knots)
    kv->InsertNextValue(t);
  auto degrees = NamedArray<vtkIntArray>("Degrees", 2);
  degrees->InsertNextTuple2(s.U.Degree, s.V.Degree);
  grid->GetFieldData()->AddArray(ku);
  grid->GetFieldData()->AddArray(kv);
  grid->GetFieldData()->AddArray(degrees);
  return grid;
}

vtkSmartPointer<vtkPolyData> TrimCurvePolyData(const ModelFace& face)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto weights = NamedArray<vtkDoubleArray>("Weights");
  auto loop = NamedArray<vtkIntArray>("Loop");
  auto edge = NamedArray<vtkIntArray>("EdgeId");
  auto reversed = NamedArray<vtkIntArray>("Reversed");
  auto degree = NamedArray<vtkIntArray>("Degree");
  auto offset = NamedArray<vtkIntArray>("KnotOffset");
  auto knots = NamedArray<vtkDoubleArray>("Knots");
  for (std::size_t l = 0; l < face.Loops.size(); ++l)
  {
    for (const EdgeUse& use : face.Loops[l].Uses)
    {
      lines->InsertNextCell(static_cast<vtkIdType>(use.Curve.Points.size()));
      for (std::size_t k = 0; k < use.Curve.Points.size(); ++k)
      {
        lines->InsertCellPoint(
          points->InsertNextPoint(use.Curve.Points[k].u, use.Curve.Points[k].v, 0.0));
        weights->InsertNextValue(use.Curve.Weights.empty() ? 1.0 : use.Curve.Weights[k]);
      }
      loop->InsertNextValue(static_cast<int>(l));
      edge->InsertNextValue(use.Edge);
      reversed->InsertNextValue(use.Reversed ? 1 : 0);
      degree->InsertNextValue(use.Curve.Basis.Degree);
      offset->InsertNextValue(static_cast<int>(knots->GetNumberOfTuples()));
      for (double t : use.Curve.Basis.Knots)
        knots->InsertNextValue(t);
    }
  }
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->GetPointData()->AddArray(weights);
  for (vtkDataArray* a : { loop.Get(), edge.Get(), reversed.Get(), degree.Get(), offset.Get() })
    pd->GetCellData()->AddArray(a);
  pd->GetFieldData()->AddArray(knots);
  return pd;
}

vtkSmartPointer<vtkPolyData> EdgePolyData(const Model& model)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto weights = NamedArray<vtkDoubleArray>("Weights");
  auto start = NamedArray<vtkIntArray>("StartVertex");
  auto end = NamedArray<vtkIntArray>("EndVertex");
  auto range = NamedArray<vtkDoubleArray>("Range", 2);
  auto degenerated = NamedArray<vtkIntArray>("Degenerated");
  auto degree = NamedArray<vtkIntArray>("Degree");
  auto offset = NamedArray<vtkIntArray>("KnotOffset");
  auto prototype = NamedArray<vtkIntArray>("Prototype");
  auto knots = NamedArray<vtkDoubleArray>("Knots");
  for (const ModelEdge& e : model.Edges)
  {
    const std::size_t n = e.Curve.Points.size() / 3;
    if (n == 0)
    {
      // No 3D curve (a degenerated edge, or none given): a segment between its vertices, so
      // that the cell is a valid polyline (VTK 9.1 rejects polylines of one point).
      lines->InsertNextCell(2);
      for (int v : { e.StartVertex, e.EndVertex })
      {
        const auto& x = v >= 1 && v <= static_cast<int>(model.Vertices.size())
          ? model.Vertices[static_cast<std::size_t>(v - 1)]
          : std::array<double, 3>{ { 0.0, 0.0, 0.0 } };
        lines->InsertCellPoint(points->InsertNextPoint(x.data()));
        weights->InsertNextValue(1.0);
      }
    }
    else
    {
      lines->InsertNextCell(static_cast<vtkIdType>(n));
      for (std::size_t k = 0; k < n; ++k)
      {
        lines->InsertCellPoint(points->InsertNextPoint(&e.Curve.Points[3 * k]));
        weights->InsertNextValue(e.Curve.Weights.empty() ? 1.0 : e.Curve.Weights[k]);
      }
    }
    start->InsertNextValue(e.StartVertex);
    end->InsertNextValue(e.EndVertex);
    range->InsertNextTuple2(e.T0, e.T1);
    degenerated->InsertNextValue(e.Degenerated ? 1 : 0);
    prototype->InsertNextValue(e.Prototype);
    degree->InsertNextValue(n == 0 ? 0 : e.Curve.Basis.Degree);
    offset->InsertNextValue(static_cast<int>(knots->GetNumberOfTuples()));
    if (n != 0)
      for (double t : e.Curve.Basis.Knots)
        knots->InsertNextValue(t);
  }
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->GetPointData()->AddArray(weights);
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{ start.Get(), end.Get(), range.Get(),
         degenerated.Get(), degree.Get(), offset.Get(), prototype.Get() })
    pd->GetCellData()->AddArray(a);
  pd->GetFieldData()->AddArray(knots);
  return pd;
}

const char* BlockName(vtkMultiBlockDataSet* blocks, unsigned int k)
{
  vtkInformation* meta = blocks->HasMetaData(k) ? blocks->GetMetaData(k) : nullptr;
  return meta && meta->Has(vtkCompositeDataSet::NAME()) ? meta->Get(vtkCompositeDataSet::NAME())
                                                        : "";
}

vtkDataObject* Named(vtkMultiBlockDataSet* blocks, const char* name)
{
  for (unsigned int k = 0; k < blocks->GetNumberOfBlocks(); ++k)
    if (std::string(BlockName(blocks, k)) == name)
      return blocks->GetBlock(k);
  return nullptr;
}

// An integer cell/field value, or `fallback` when the array is missing or the value absurd.
int IntValue(vtkDataArray* a, vtkIdType t, int fallback = 0)
{
  if (!a || t >= a->GetNumberOfTuples())
    return fallback;
  const double x = a->GetComponent(t, 0);
  return std::isfinite(x) && std::abs(x) < 2e9 ? static_cast<int>(x) : fallback;
}

std::string StringValue(vtkFieldData* fd, const char* name)
{
  auto* s = vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray(name) : nullptr);
  return s && s->GetNumberOfValues() > 0 ? s->GetValue(0) : std::string();
}

bool ReadSurface(vtkStructuredGrid* grid, NurbsSurfaceData& s, std::string& error)
{
  int dims[3];
  grid->GetDimensions(dims);
  vtkFieldData* fd = grid->GetFieldData();
  vtkDataArray* ku = fd ? fd->GetArray("KnotsU") : nullptr;
  vtkDataArray* kv = fd ? fd->GetArray("KnotsV") : nullptr;
  vtkDataArray* degrees = fd ? fd->GetArray("Degrees") : nullptr;
  if (!grid->GetPoints() || dims[2] != 1 || dims[0] < 2 || dims[1] < 2 || !ku || !kv || !degrees ||
    degrees->GetNumberOfValues() < 2)
  {
    error = "Surface must be a (nu, nv, 1) control grid with field data KnotsU, KnotsV, Degrees";
    return false;
  }
  s.U.Degree = static_cast<int>(degrees->GetComponent(0, 0));
  s.V.Degree = static_cast<int>(degrees->GetNumberOfComponents() > 1 ? degrees->GetComponent(0, 1)
                                                                     : degrees->GetComponent(1, 0));
  for (vtkIdType k = 0; k < ku->GetNumberOfTuples(); ++k)
    s.U.Knots.push_back(ku->GetComponent(k, 0));
  for (vtkIdType k = 0; k < kv->GetNumberOfTuples(); ++k)
    s.V.Knots.push_back(kv->GetComponent(k, 0));
  vtkDataArray* weights = grid->GetPointData()->GetArray("Weights");
  bool rational = false;
  for (vtkIdType k = 0; k < grid->GetNumberOfPoints(); ++k)
  {
    double p[3];
    grid->GetPoint(k, p);
    s.Points.insert(s.Points.end(), { p[0], p[1], p[2] });
    const double w =
      weights && k < weights->GetNumberOfTuples() ? weights->GetComponent(k, 0) : 1.0;
    s.Weights.push_back(w);
    rational = rational || w != 1.0;
  }
  if (!rational)
    s.Weights.clear();
  return true;
}

bool ReadAnalytic(
  vtkFieldData* fd, const std::string& kind, AnalyticSurfaceData& a, std::string& error)
{
  a.Type = AnalyticKindFromName(kind);
  vtkDataArray* frame = fd->GetArray("AnalyticFrame");
  vtkDataArray* sizes = fd->GetArray("AnalyticSizes");
  vtkDataArray* range = fd->GetArray("AnalyticRange");
  if (a.Type == AnalyticSurfaceData::Kind::None)
  {
    error = "AnalyticSurface '" + kind + "' is not Plane, Cylinder, Cone, Sphere or Torus";
    return false;
  }
  if (!frame || frame->GetNumberOfComponents() != 12 || frame->GetNumberOfTuples() < 1 || !sizes ||
    sizes->GetNumberOfComponents() != 3 || sizes->GetNumberOfTuples() < 1 || !range ||
    range->GetNumberOfComponents() != 4 || range->GetNumberOfTuples() < 1)
  {
    error = "an analytic face needs field data AnalyticFrame (12 components), AnalyticSizes (3) "
            "and AnalyticRange (4)";
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    a.Origin[static_cast<std::size_t>(k)] = frame->GetComponent(0, k);
    a.XAxis[static_cast<std::size_t>(k)] = frame->GetComponent(0, 3 + k);
    a.YAxis[static_cast<std::size_t>(k)] = frame->GetComponent(0, 6 + k);
    a.ZAxis[static_cast<std::size_t>(k)] = frame->GetComponent(0, 9 + k);
  }
  a.Radius = sizes->GetComponent(0, 0);
  a.MinorRadius = sizes->GetComponent(0, 1);
  a.SemiAngle = sizes->GetComponent(0, 2);
  a.Range = { range->GetComponent(0, 0), range->GetComponent(0, 1), range->GetComponent(0, 2),
    range->GetComponent(0, 3) };
  return true;
}

bool ReadTrimCurves(vtkPolyData* pd, int faceId, ModelFace& face, std::string& error)
{
  vtkCellData* cd = pd->GetCellData();
  vtkDataArray* knots = pd->GetFieldData() ? pd->GetFieldData()->GetArray("Knots") : nullptr;
  vtkDataArray* weights = pd->GetPointData()->GetArray("Weights");
  const char* needed[] = { "Loop", "EdgeId", "Reversed", "Degree", "KnotOffset" };
  for (const char* name : needed)
  {
    if (!cd->GetArray(name))
    {
      error = "face " + std::to_string(faceId) + ": TrimCurves needs cell data " + name;
      return false;
    }
  }
  if (!knots || !pd->GetPoints() || !pd->GetLines())
  {
    error = "face " + std::to_string(faceId) + ": TrimCurves needs points, lines and Knots";
    return false;
  }
  auto it = vtk::TakeSmartPointer(pd->GetLines()->NewIterator());
  int lastLoop = -1;
  vtkIdType c = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    EdgeUse use;
    use.Edge = IntValue(cd->GetArray("EdgeId"), c);
    use.Reversed = IntValue(cd->GetArray("Reversed"), c) != 0;
    use.Curve.Basis.Degree = IntValue(cd->GetArray("Degree"), c);
    const int offset = IntValue(cd->GetArray("KnotOffset"), c, -1);
    const vtkIdType count = n + use.Curve.Basis.Degree + 1;
    if (offset < 0 || use.Curve.Basis.Degree < 1 || offset + count > knots->GetNumberOfTuples())
    {
      error = "face " + std::to_string(faceId) + ": trim curve " + std::to_string(c) +
        " has a bad Degree or KnotOffset";
      return false;
    }
    for (vtkIdType k = 0; k < count; ++k)
      use.Curve.Basis.Knots.push_back(knots->GetComponent(offset + k, 0));
    bool rational = false;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3];
      pd->GetPoint(ids[k], x);
      use.Curve.Points.push_back({ x[0], x[1] });
      const double w = weights ? weights->GetComponent(ids[k], 0) : 1.0;
      use.Curve.Weights.push_back(w);
      rational = rational || w != 1.0;
    }
    if (!rational)
      use.Curve.Weights.clear();
    const int loop = IntValue(cd->GetArray("Loop"), c);
    if (loop != lastLoop)
    {
      face.Loops.emplace_back();
      lastLoop = loop;
    }
    face.Loops.back().Uses.push_back(std::move(use));
  }
  return true;
}

} // namespace

bool IsModel(vtkMultiBlockDataSet* blocks)
{
  return blocks && blocks->GetFieldData() && blocks->GetFieldData()->GetArray("LatticeModel");
}

void ModelToBlocks(const Model& model, vtkMultiBlockDataSet* out)
{
  out->Initialize();
  vtkFieldData* fd = out->GetFieldData();
  AddInt(fd, "LatticeModel", FormatVersion);
  AddInt(fd, "HealingFixes", model.HealingFixes);
  if (!model.SourceFile.empty())
    AddString(fd, "SourceFile", model.SourceFile);

  vtkNew<vtkPolyData> vertices;
  vtkNew<vtkPoints> vp;
  vp->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  for (const auto& v : model.Vertices)
  {
    verts->InsertNextCell(1);
    verts->InsertCellPoint(vp->InsertNextPoint(v.data()));
  }
  vertices->SetPoints(vp);
  vertices->SetVerts(verts);

  vtkNew<vtkMultiBlockDataSet> faces;
  faces->SetNumberOfBlocks(static_cast<unsigned int>(model.Faces.size()));
  for (std::size_t f = 0; f < model.Faces.size(); ++f)
  {
    const ModelFace& face = model.Faces[f];
    vtkNew<vtkMultiBlockDataSet> block;
    block->SetNumberOfBlocks(2);
    const bool analytic = face.Analytic.Type != AnalyticSurfaceData::Kind::None;
    if (analytic)
      SetBlock(block, 0, AnalyticPoint(face.Analytic), "Surface");
    else
      SetBlock(block, 0, SurfaceGrid(face.Surface), "Surface");
    vtkSmartPointer<vtkPolyData> curves = TrimCurvePolyData(face);
    SetBlock(block, 1, curves, "TrimCurves");
    // The face's attributes on its TrimCurves leaf: VTK's XML multiblock files keep the field
    // data of leaves only.
    vtkFieldData* ffd = curves->GetFieldData();
    AddInt(ffd, "FaceId", face.Id);
    AddInt(ffd, "SolidId", face.SolidId);
    AddInt(ffd, "ShellId", face.ShellId);
    AddInt(ffd, "PartId", face.PartId);
    AddInt(ffd, "Reversed", face.Reversed ? 1 : 0);
    AddString(ffd, "SurfaceType", face.SurfaceType);
    if (analytic)
      AddAnalytic(ffd, face.Analytic);
    auto error = NamedArray<vtkDoubleArray>("ApproximationError");
    error->InsertNextValue(face.ApproximationError);
    ffd->AddArray(error);
    if (!face.Name.empty())
      AddString(ffd, "Name", face.Name);
    if (face.Prototype > 0)
    {
      AddInt(ffd, "Prototype", face.Prototype);
      auto placement = NamedArray<vtkDoubleArray>("Placement", 12);
      placement->InsertNextTuple(face.Placement.data());
      ffd->AddArray(placement);
    }
    if (face.HasColor)
    {
      auto color = NamedArray<vtkDoubleArray>("Color", 3);
      color->InsertNextTuple(face.Color.data());
      ffd->AddArray(color);
    }
    const std::string name = "Face " + std::to_string(face.Id);
    SetBlock(faces, static_cast<unsigned int>(f), block, name.c_str());
  }

  out->SetNumberOfBlocks(3);
  SetBlock(out, 0, vertices, "Vertices");
  SetBlock(out, 1, EdgePolyData(model), "Edges");
  SetBlock(out, 2, faces, "Faces");
}

bool ModelFromBlocks(vtkMultiBlockDataSet* blocks, Model& model, std::string& error)
{
  model = Model();
  auto* vertices = vtkPolyData::SafeDownCast(Named(blocks, "Vertices"));
  auto* edges = vtkPolyData::SafeDownCast(Named(blocks, "Edges"));
  auto* faces = vtkMultiBlockDataSet::SafeDownCast(Named(blocks, "Faces"));
  if (!vertices || !edges || !faces)
  {
    error = "a model needs blocks Vertices and Edges (vtkPolyData) and Faces (multiblock)";
    return false;
  }
  vtkFieldData* fd = blocks->GetFieldData();
  model.HealingFixes = IntValue(fd->GetArray("HealingFixes"), 0);
  model.SourceFile = StringValue(fd, "SourceFile");
  const int version = IntValue(fd->GetArray("LatticeModel"), 0, 1);
  if (version < 1 || version > FormatVersion)
  {
    error = "model format version " + std::to_string(version) +
      " is not one this reader knows (1 to " + std::to_string(FormatVersion) + ")";
    return false;
  }
  for (vtkIdType k = 0; k < vertices->GetNumberOfPoints(); ++k)
  {
    std::array<double, 3> p;
    vertices->GetPoint(k, p.data());
    model.Vertices.push_back(p);
  }

  vtkCellData* cd = edges->GetCellData();
  vtkDataArray* range = cd->GetArray("Range");
  vtkDataArray* knots = edges->GetFieldData() ? edges->GetFieldData()->GetArray("Knots") : nullptr;
  vtkDataArray* weights = edges->GetPointData()->GetArray("Weights");
  if (!range || range->GetNumberOfComponents() != 2 || !cd->GetArray("StartVertex") ||
    !cd->GetArray("EndVertex"))
  {
    error = "block Edges needs cell data StartVertex, EndVertex and Range (2 components)";
    return false;
  }
  if (edges->GetLines())
  {
    auto it = vtk::TakeSmartPointer(edges->GetLines()->NewIterator());
    vtkIdType c = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      ModelEdge e;
      e.StartVertex = IntValue(cd->GetArray("StartVertex"), c);
      e.EndVertex = IntValue(cd->GetArray("EndVertex"), c);
      e.T0 = range->GetComponent(c, 0);
      e.T1 = range->GetComponent(c, 1);
      e.Degenerated = IntValue(cd->GetArray("Degenerated"), c) != 0;
      e.Prototype = IntValue(cd->GetArray("Prototype"), c);
      const int degree = IntValue(cd->GetArray("Degree"), c);
      const int offset = IntValue(cd->GetArray("KnotOffset"), c, -1);
      if (degree >= 1 && knots && offset >= 0 &&
        offset + n + degree + 1 <= knots->GetNumberOfTuples())
      {
        e.Curve.Basis.Degree = degree;
        for (vtkIdType k = 0; k < n + degree + 1; ++k)
          e.Curve.Basis.Knots.push_back(knots->GetComponent(offset + k, 0));
        for (vtkIdType k = 0; k < n; ++k)
        {
          double x[3];
          edges->GetPoint(ids[k], x);
          e.Curve.Points.insert(e.Curve.Points.end(), { x[0], x[1], x[2] });
          e.Curve.Weights.push_back(weights ? weights->GetComponent(ids[k], 0) : 1.0);
        }
      }
      model.Edges.push_back(std::move(e));
    }
  }

  for (unsigned int f = 0; f < faces->GetNumberOfBlocks(); ++f)
  {
    auto* block = vtkMultiBlockDataSet::SafeDownCast(faces->GetBlock(f));
    ModelFace face;
    face.Id = static_cast<int>(f) + 1;
    vtkDataObject* surface = block ? Named(block, "Surface") : nullptr;
    auto* curves = block ? vtkPolyData::SafeDownCast(Named(block, "TrimCurves")) : nullptr;
    if (!surface || !curves)
    {
      error =
        "face block " + std::to_string(f) + " needs blocks Surface and TrimCurves (vtkPolyData)";
      return false;
    }
    vtkFieldData* ffd = curves->GetFieldData();
    face.Id = IntValue(ffd->GetArray("FaceId"), 0, face.Id);
    face.SolidId = IntValue(ffd->GetArray("SolidId"), 0);
    face.ShellId = IntValue(ffd->GetArray("ShellId"), 0);
    face.PartId = IntValue(ffd->GetArray("PartId"), 0);
    face.Reversed = IntValue(ffd->GetArray("Reversed"), 0) != 0;
    face.SurfaceType = StringValue(ffd, "SurfaceType");
    face.Name = StringValue(ffd, "Name");
    if (vtkDataArray* a = ffd->GetArray("ApproximationError"))
      face.ApproximationError = a->GetComponent(0, 0);
    face.Prototype = IntValue(ffd->GetArray("Prototype"), 0);
    if (vtkDataArray* a = ffd->GetArray("Placement"))
    {
      if (a->GetNumberOfComponents() == 12 && a->GetNumberOfTuples() > 0)
        a->GetTuple(0, face.Placement.data());
      else
        face.Prototype = 0;
    }
    else
    {
      face.Prototype = 0;
    }
    if (vtkDataArray* a = ffd->GetArray("Color"))
    {
      if (a->GetNumberOfComponents() == 3 && a->GetNumberOfTuples() > 0)
      {
        face.HasColor = true;
        a->GetTuple(0, face.Color.data());
      }
    }
    std::string why;
    const std::string analytic = StringValue(ffd, "AnalyticSurface");
    if (!analytic.empty())
    {
      if (!ReadAnalytic(ffd, analytic, face.Analytic, why))
      {
        error = "face " + std::to_string(face.Id) + ": " + why;
        return false;
      }
    }
    else if (!vtkStructuredGrid::SafeDownCast(surface))
    {
      error = "face " + std::to_string(face.Id) +
        ": its Surface block is not a vtkStructuredGrid (a NURBS control net)";
      return false;
    }
    else if (!ReadSurface(vtkStructuredGrid::SafeDownCast(surface), face.Surface, why))
    {
      error = "face " + std::to_string(face.Id) + ": " + why;
      return false;
    }
    if (!ReadTrimCurves(curves, face.Id, face, error))
      return false;
    model.Faces.push_back(std::move(face));
  }
  return true;
}

} // namespace input
} // namespace lattice
