#include "vtkTrimmedSurfaceTriangulator.h"

#include "MeshModel.h"
#include "MeshTrimmedSurface.h"
#include "ModelBlocks.h"
#include "Nurbs.h"
#include "RevolutionSurface.h"
#include "TrimInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricFunction.h"
#include "vtkParametricNURBSSurface.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersion.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

vtkStandardNewMacro(vtkTrimmedSurfaceTriangulator);
vtkCxxSetObjectMacro(vtkTrimmedSurfaceTriangulator, ParametricFunction, vtkParametricFunction);

static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "64-bit vtkIdType is required");

namespace
{
// Adapts a vtkParametricFunction to the core's surface interface.
// VTK's own functions are safe to evaluate concurrently; a subclass that is not needs
// NumberOfThreads 1.
class ParametricFunctionSurface : public lattice::Surface
{
public:
  explicit ParametricFunctionSurface(vtkParametricFunction* f)
    : Function(f)
  {
  }
  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override
  {
    double uvw[3] = { u, v, 0.0 };
    double d[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
    this->Function->Evaluate(uvw, p, d);
    std::copy(d, d + 3, du);
    std::copy(d + 3, d + 6, dv);
  }
  bool HasDerivatives() const override { return this->Function->GetDerivativesAvailable() != 0; }

private:
  vtkParametricFunction* Function;
};

// The core's separable form of VTK's torus and ellipsoid; null for any other function.
std::unique_ptr<lattice::RevolutionSurface> RevolutionFor(vtkParametricFunction* f)
{
  if (std::strcmp(f->GetClassName(), "vtkParametricTorus") == 0)
  {
    auto* torus = static_cast<vtkParametricTorus*>(f);
    return std::make_unique<lattice::RevolutionSurface>(
      lattice::RevolutionSurface::Torus(torus->GetRingRadius(), torus->GetCrossSectionRadius()));
  }
  if (std::strcmp(f->GetClassName(), "vtkParametricEllipsoid") == 0)
  {
    auto* e = static_cast<vtkParametricEllipsoid*>(f);
    return std::make_unique<lattice::RevolutionSurface>(
      lattice::RevolutionSurface::Ellipsoid(e->GetXRadius(), e->GetYRadius(), e->GetZRadius()));
  }
  return nullptr;
}

// Hands a core buffer to a VTK array without copying; VTK gives it back through
// memory::Release, which keeps large blocks for reuse (Memory.h).
template<typename ArrayT, typename T>
void Adopt(ArrayT* array, lattice::Buffer<T>& buffer, int components)
{
  using Value = typename ArrayT::ValueType;
  static_assert(sizeof(T) % sizeof(Value) == 0, "buffer element must be whole values");
  const vtkIdType values = static_cast<vtkIdType>(buffer.size() * (sizeof(T) / sizeof(Value)));
  array->SetNumberOfComponents(components);
  if (values == 0)
  {
    return;
  }
  array->SetArray(reinterpret_cast<Value*>(buffer.Release()), values, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(static_cast<void (*)(void*)>(&lattice::memory::Release));
}

// Connectivity straight from the core's buffers (offsets 0, 3, 6, ... built in a core buffer,
// for its huge pages) and, when asked, LatticeCell.
template<typename IdArray, typename CellIndexArray, typename Mesh>
void FillTriangles(
  Mesh& mesh, bool latticeCells, const lattice::ParallelFor& parallel, vtkPolyData* output)
{
  using Id = typename IdArray::ValueType;
  const std::size_t numTriangles = mesh.NumberOfTriangles();
  lattice::Buffer<Id> offsetValues;
  offsetValues.resize(numTriangles + 1, false); // faulted in by the threads writing it
  Id* o = offsetValues.data();
  lattice::RunParallel(parallel, numTriangles + 1, 1 << 18,
    [o](std::size_t begin, std::size_t end)
    {
      lattice::memory::Populate(o + begin, (end - begin) * sizeof(Id));
      for (std::size_t t = begin; t < end; ++t)
        o[t] = static_cast<Id>(3 * t);
    });
  vtkNew<IdArray> offsets;
  Adopt(offsets.Get(), offsetValues, 1);
  vtkNew<IdArray> connectivity;
  Adopt(connectivity.Get(), mesh.Triangles, 1);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);

  if (latticeCells)
  {
    vtkNew<CellIndexArray> cells;
    cells->SetName("LatticeCell");
    Adopt(cells.Get(), mesh.TriangleCells, 1);
    output->GetCellData()->AddArray(cells);
  }
}

// The core's parallel loop backed by vtkSMPTools, so that VTK's and ParaView's SMP settings
// apply. `threads` 0 takes them as they are (backend, thread count, nesting), except that a
// Sequential backend (Debian's default) becomes STDThread; `threads` > 1 caps the thread count
// for this run; 1 runs serially. Inside a parallel region (the filter run from another SMP
// loop) VTK's settings are left alone: LocalScope changes process-wide state.
lattice::ParallelFor SMPParallelFor(int threads)
{
  if (threads == 1)
  {
    return {};
  }
  return [threads](std::size_t n, std::size_t grain, const lattice::RangeBody& body)
  {
    auto loop = [&]
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(n), static_cast<vtkIdType>(grain),
        [&body](vtkIdType begin, vtkIdType end)
        { body(static_cast<std::size_t>(begin), static_cast<std::size_t>(end)); });
    };
    const std::string backend = vtkSMPTools::GetBackend();
    const bool sequential = backend == "Sequential";
    if (vtkSMPTools::IsParallelScope() || (threads == 0 && !sequential))
    {
      loop();
      return;
    }
    const int count =
      threads > 0 ? threads : (sequential ? 0 : vtkSMPTools::GetEstimatedNumberOfThreads());
    const vtkSMPTools::Config config(
      count, sequential ? std::string("STDThread") : backend, vtkSMPTools::GetNestedParallelism());
    vtkSMPTools::LocalScope(config, loop);
  };
}

template<typename ArrayT, typename T>
vtkSmartPointer<ArrayT> AdoptNamed(const char* name, lattice::Buffer<T>& buffer, int components)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  Adopt(array.Get(), buffer, components);
  return array;
}

// The figures of GetSmallAngleReport: triangles, small, small not forced, percent not forced
// (zeros when not measured).
void SmallAngleFigures(bool measured, const lattice::QualityReport& q, double figures[4])
{
  const lattice::QualityReport none;
  const lattice::QualityReport& r = measured ? q : none;
  figures[0] = static_cast<double>(r.Triangles);
  figures[1] = static_cast<double>(r.Small);
  figures[2] = static_cast<double>(r.SmallNotForced());
  figures[3] = r.ShareSmallNotForced();
}

// Field array SmallAngleReport: triangles under 10 degrees not forced by the input
// (TriangleQuality.h), the same figures as GetSmallAngleReport.
void AddSmallAngleReport(const lattice::QualityReport& q, vtkFieldData* fields)
{
  double figures[4];
  SmallAngleFigures(true, q, figures);
  vtkNew<vtkDoubleArray> quality;
  quality->SetName("SmallAngleReport");
  quality->SetNumberOfComponents(4);
  quality->SetComponentName(0, "Triangles");
  quality->SetComponentName(1, "Small");
  quality->SetComponentName(2, "SmallNotForced");
  quality->SetComponentName(3, "PercentNotForced");
  quality->InsertNextTuple(figures);
  fields->AddArray(quality);
}

// The core's mesh into `output`, every array adopted without copying.
void MoveToPolyData(lattice::SurfaceMesh& mesh, const lattice::MeshReport& report,
  const lattice::MeshOptions& options, bool uv, bool latticeCells, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  std::visit(
    [&points](auto& xyz)
    {
      using Real = typename std::decay_t<decltype(xyz)>::value_type;
      using ArrayT =
        std::conditional_t<std::is_same<Real, float>::value, vtkFloatArray, vtkDoubleArray>;
      vtkNew<ArrayT> data;
      Adopt(data.Get(), xyz, 3);
      points->SetData(data);
    },
    mesh.Points);
  output->SetPoints(points);
  std::visit(
    [&](auto& planar)
    {
      // The (u,v) points themselves become the UV array.
      static_assert(sizeof(lattice::Vec2) == 2 * sizeof(double), "Vec2 must be two doubles");
      if (uv)
        output->GetPointData()->AddArray(AdoptNamed<vtkDoubleArray>("UV", planar.Points, 2));
      if (options.Normals)
        output->GetPointData()->SetNormals(AdoptNamed<vtkFloatArray>("Normals", mesh.Normals, 3));
      if (options.TextureCoordinates)
        output->GetPointData()->SetTCoords(AdoptNamed<vtkFloatArray>("TCoords", mesh.TCoords, 2));
      if (options.MinimumAngle)
        output->GetCellData()->AddArray(
          AdoptNamed<vtkFloatArray>("MinimumAngle", mesh.MinimumAngle, 1));
      using Index = typename std::decay_t<decltype(planar.Triangles)>::value_type;
      if constexpr (std::is_same<Index, std::int32_t>::value)
        FillTriangles<vtkTypeInt32Array, vtkIntArray>(
          planar, latticeCells, options.ParallelFor, output);
      else
        FillTriangles<vtkTypeInt64Array, vtkIdTypeArray>(
          planar, latticeCells, options.ParallelFor, output);
    },
    mesh.Planar);
  if (options.ChordalDeviation)
  {
    output->GetCellData()->AddArray(
      AdoptNamed<vtkFloatArray>("ChordalDeviation", mesh.ChordalDeviation, 1));
  }
  vtkNew<vtkIntArray> resolution;
  resolution->SetName("LatticeResolution");
  resolution->SetNumberOfTuples(2);
  resolution->SetValue(0, report.NU);
  resolution->SetValue(1, report.NV);
  output->GetFieldData()->AddArray(resolution);
  if (report.LatticeChosen && report.Density.DeviationBound > 0.0)
  {
    vtkNew<vtkDoubleArray> bound;
    bound->SetName("ChordalDeviationBound");
    bound->SetNumberOfTuples(1);
    bound->SetValue(0, report.Density.DeviationBound);
    output->GetFieldData()->AddArray(bound);
  }
  if (report.QualityMeasured)
    AddSmallAngleReport(report.Quality, output->GetFieldData());
}

// A cell array over the feature-edge lines (first, as vtkPolyData orders lines before polys)
// and then the triangles.
template<typename ArrayT, typename LineValue, typename TriangleValue>
vtkSmartPointer<ArrayT> CellArray(
  const char* name, vtkIdType lines, vtkIdType triangles, LineValue line, TriangleValue triangle)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfTuples(lines + triangles);
  for (vtkIdType c = 0; c < lines; ++c)
    a->SetValue(c, line(c));
  for (vtkIdType t = 0; t < triangles; ++t)
    a->SetValue(lines + t, triangle(t));
  return a;
}

// The model's mesh into `output`: points, normals and texture coordinates adopted; FaceId,
// SolidId, PartId (and FaceColor, where the file has colours) per triangle; feature edges as
// lines with EdgeId.
void MoveModelToPolyData(lattice::ModelMesh& mesh, const lattice::Model& model,
  const lattice::ModelReport& report, const lattice::MeshOptions& options, bool singlePrecision,
  vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  if (singlePrecision)
  {
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.NumberOfPoints()));
    auto* f = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
    for (std::size_t k = 0; k < mesh.Points.size(); ++k)
      f[k] = static_cast<float>(mesh.Points[k]);
  }
  else
  {
    vtkNew<vtkDoubleArray> data;
    Adopt(data.Get(), mesh.Points, 3);
    points->SetData(data);
  }
  output->SetPoints(points);
  if (options.Normals)
    output->GetPointData()->SetNormals(AdoptNamed<vtkFloatArray>("Normals", mesh.Normals, 3));
  if (options.TextureCoordinates)
    output->GetPointData()->SetTCoords(AdoptNamed<vtkFloatArray>("TCoords", mesh.TCoords, 2));

  const vtkIdType nt = static_cast<vtkIdType>(mesh.NumberOfTriangles());
  const vtkIdType nl = static_cast<vtkIdType>(mesh.EdgeLines.size());
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(nt + 1);
  for (vtkIdType t = 0; t <= nt; ++t)
    offsets->SetValue(t, 3 * t);
  vtkNew<vtkIdTypeArray> connectivity;
  Adopt(connectivity.Get(), mesh.Triangles, 1);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);
  if (nl > 0)
  {
    vtkNew<vtkCellArray> lines;
    for (const auto& line : mesh.EdgeLines)
    {
      lines->InsertNextCell(static_cast<vtkIdType>(line.size()));
      for (std::int64_t p : line)
        lines->InsertCellPoint(p);
    }
    output->SetLines(lines);
  }
  const auto& faces = mesh.TriangleFaces;
  auto face = [&](vtkIdType t) -> const lattice::ModelFace&
  { return model.Faces[static_cast<std::size_t>(faces[static_cast<std::size_t>(t)])]; };
  auto zero = [](vtkIdType) { return 0; };
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(
    CellArray<vtkIntArray>("FaceId", nl, nt, zero, [&](vtkIdType t) { return face(t).Id; }));
  cd->AddArray(
    CellArray<vtkIntArray>("SolidId", nl, nt, zero, [&](vtkIdType t) { return face(t).SolidId; }));
  cd->AddArray(
    CellArray<vtkIntArray>("PartId", nl, nt, zero, [&](vtkIdType t) { return face(t).PartId; }));
  if (nl > 0)
    cd->AddArray(CellArray<vtkIntArray>(
      "EdgeId", nl, nt, [&](vtkIdType c) { return mesh.EdgeLineIds[static_cast<std::size_t>(c)]; },
      zero));
  const bool colours = std::any_of(
    model.Faces.begin(), model.Faces.end(), [](const lattice::ModelFace& f) { return f.HasColor; });
  if (colours)
  {
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName("FaceColor");
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(nl + nt);
    for (vtkIdType c = 0; c < nl + nt; ++c)
    {
      const lattice::ModelFace* f = c < nl ? nullptr : &face(c - nl);
      for (int k = 0; k < 3; ++k)
      {
        const double x = f && f->HasColor ? f->Color[static_cast<std::size_t>(k)] : 0.8;
        rgb->SetTypedComponent(
          c, k, static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, x)))));
      }
    }
    cd->AddArray(rgb);
  }
  auto perTriangle = [&](const char* name, lattice::Buffer<float>& values)
  {
    cd->AddArray(CellArray<vtkFloatArray>(
      name, nl, nt, [](vtkIdType) { return 0.0f; },
      [&](vtkIdType t) { return values[static_cast<std::size_t>(t)]; }));
  };
  if (options.ChordalDeviation)
    perTriangle("ChordalDeviation", mesh.ChordalDeviation);
  if (options.MinimumAngle)
    perTriangle("MinimumAngle", mesh.MinimumAngle);
  if (report.QualityMeasured) // face edges count as fixed
    AddSmallAngleReport(report.Quality, output->GetFieldData());
  vtkNew<vtkIntArray> lattices;
  lattices->SetName("FaceLatticeResolution");
  lattices->SetNumberOfComponents(2);
  for (const auto& f : report.Faces)
    lattices->InsertNextTuple2(f.NU, f.NV);
  output->GetFieldData()->AddArray(lattices);
  vtkNew<vtkDoubleArray> tolerance;
  tolerance->SetName("ChordalTolerance");
  tolerance->InsertNextValue(report.Tolerance);
  output->GetFieldData()->AddArray(tolerance);
}
}

vtkTrimmedSurfaceTriangulator::vtkTrimmedSurfaceTriangulator()
{
  this->SetNumberOfInputPorts(1);
}

vtkTrimmedSurfaceTriangulator::~vtkTrimmedSurfaceTriangulator()
{
  this->SetParametricFunction(nullptr);
}

int vtkTrimmedSurfaceTriangulator::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkMTimeType vtkTrimmedSurfaceTriangulator::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ParametricFunction)
  {
    t = std::max(t, this->ParametricFunction->GetMTime());
  }
  return t;
}

int vtkTrimmedSurfaceTriangulator::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Piece k of n is a band of lattice rows (MeshOptions::Piece), or for a model a share of its
  // faces: pvbatch under MPI meshes in parallel, a streaming writer piece by piece.
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkTrimmedSurfaceTriangulator::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every piece needs every trimming loop (or the whole model): ask for the whole input.
  if (inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* in = inputVector[0]->GetInformationObject(0);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

int vtkTrimmedSurfaceTriangulator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  const int piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    : 0;
  this->Piece = std::max(0, piece);
  this->NumberOfPieces = std::max(1, pieces);
  output->Initialize();
  this->NumberOfFaces = this->NumberOfFacesMeshed = this->NumberOfPlacedCopies = 0;
  this->NumberOfBoundaryEdges = this->NumberOfNonManifoldEdges = 0;
  this->ToleranceUsed = 0.0;
  vtkDataObject* input = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkDataObject::GetData(inputVector[0], 0)
    : nullptr;

  // What to mesh: the function and the input's trims, or a trimmed NURBS file's surface and
  // trims.
  vtkSmartPointer<vtkParametricNURBSSurface> fileSurface;
  vtkPolyData* trimLines = vtkPolyData::SafeDownCast(input);
  lattice::TrimInput trims;
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(input))
  {
    if (lattice::input::IsModel(blocks))
    {
      return this->RequestModel(blocks, output);
    }
    std::string error;
    if (!lattice::input::ReadTrimmedSurfaceBlocks(
          blocks, fileSurface, trimLines, trims.CurveLoops, error))
    {
      vtkErrorMacro("Bad trimmed-surface input: " << error << ".");
      return 0;
    }
  }
  vtkParametricFunction* function = fileSurface ? fileSurface.Get() : this->ParametricFunction;
  if (!function)
  {
    vtkErrorMacro("No parametric function: call SetParametricFunction() first, or give a "
                  "multiblock input with a Surface block.");
    return 0;
  }
  const lattice::MeshOptions options = this->MakeOptions(function);
  trims.Loops = lattice::input::LoopsFromPolyData(
    trimLines, options.Domain, this->TrimCoordinates == NORMALIZED_TRIMS);
  if (trimLines && trims.Loops.empty() && trimLines->GetNumberOfPoints() > 0)
  {
    vtkWarningMacro("The input has " << trimLines->GetNumberOfPoints()
                                     << " points but no polylines or polygons: meshing the "
                                        "whole domain.");
  }

  // The surface as the core sees it: NURBS evaluated by the core directly (basis functions
  // once per lattice row, exact second derivatives and control-net bounds for the density).
  const ParametricFunctionSurface generic(function);
  std::shared_ptr<const lattice::NurbsSurface> nurbs;
  if (auto* n = vtkParametricNURBSSurface::SafeDownCast(function))
  {
    nurbs = n->GetCoreSurface();
    const std::string error = n->GetErrorMessage(); // the core's, or a mismatched net layout
    if (!error.empty())
    {
      vtkErrorMacro("The NURBS surface is invalid: " << error << ".");
      return 0;
    }
  }
  // VTK's torus and ellipsoid as the core's surfaces of revolution: bitwise the same values,
  // evaluated row by row (exact class only: a subclass may override Evaluate).
  std::unique_ptr<lattice::RevolutionSurface> revolution = RevolutionFor(function);
  const lattice::Surface& surface = nurbs ? static_cast<const lattice::Surface&>(*nurbs)
    : revolution                          ? static_cast<const lattice::Surface&>(*revolution)
                                          : generic;

  lattice::SurfaceMesh mesh;
  lattice::MeshReport report;
  const bool ok = lattice::MeshTrimmedSurface(surface, trims, options, mesh, report);
  this->KeepReport(report);
  if (!ok)
  {
    return 0;
  }
  MoveToPolyData(mesh, report, options, this->GenerateParametricCoordinates != 0,
    this->GenerateLatticeCells != 0, output);
  return 1;
}

int vtkTrimmedSurfaceTriangulator::RequestModel(vtkMultiBlockDataSet* blocks, vtkPolyData* output)
{
  lattice::Model model;
  std::string error;
  if (!lattice::input::ModelFromBlocks(blocks, model, error))
  {
    vtkErrorMacro("Bad model input: " << error << ".");
    return 0;
  }
  this->NumberOfFaces = static_cast<int>(model.Faces.size());
  lattice::ModelMeshOptions options;
  options.Face = this->MakeOptions(nullptr);
  options.RelativeTolerance = this->RelativeTolerance;
  options.SharedPoints = this->SharedPoints != 0;
  options.FeatureEdges = this->GenerateFeatureEdges != 0;
  lattice::ModelMesh mesh;
  lattice::ModelReport report;
  const bool ok = lattice::MeshModel(model, options, mesh, report);
  for (const std::string& w : report.Messages.Warnings)
  {
    vtkWarningMacro(<< w);
  }
  for (const std::string& e : report.Messages.Errors)
  {
    vtkErrorMacro(<< e);
  }
  this->NumberOfFacesMeshed = static_cast<int>(report.FacesMeshed);
  this->NumberOfPlacedCopies = static_cast<int>(report.PlacedCopies);
  this->ToleranceUsed = report.Tolerance;
  this->NumberOfBoundaryEdges = static_cast<vtkIdType>(report.BoundaryEdges);
  this->NumberOfNonManifoldEdges = static_cast<vtkIdType>(report.NonManifoldEdges);
  this->ResolutionUsed[0] = this->ResolutionUsed[1] = 0;
  for (const auto& f : report.Faces)
  {
    this->ResolutionUsed[0] = std::max(this->ResolutionUsed[0], f.NU);
    this->ResolutionUsed[1] = std::max(this->ResolutionUsed[1], f.NV);
  }
  this->MeasuredDeviation[0] = report.DeviationMeasured ? report.Deviation.Max : 0.0;
  this->MeasuredDeviation[1] = report.DeviationMeasured ? report.Deviation.Mean : 0.0;
  this->MeasuredLongestEdge = report.DeviationMeasured ? report.Deviation.MaxEdgeLength : 0.0;
  SmallAngleFigures(report.QualityMeasured, report.Quality, this->SmallAngleReport);
  this->Stages = report.StageSeconds;
  if (!ok)
  {
    return 0;
  }
  MoveModelToPolyData(
    mesh, model, report, options.Face, this->OutputPointsPrecision == SINGLE_PRECISION, output);
  return 1;
}

lattice::MeshOptions vtkTrimmedSurfaceTriangulator::MakeOptions(vtkParametricFunction* function)
{
  lattice::MeshOptions options;
  if (!function)
  {
    // A model: each face's domain is its own.
  }
  else if (this->UseFunctionDomain)
  {
    options.Domain = { function->GetMinimumU(), function->GetMaximumU(), function->GetMinimumV(),
      function->GetMaximumV() };
  }
  else
  {
    options.Domain = { this->Domain[0], this->Domain[1], this->Domain[2], this->Domain[3] };
  }
  options.NU = this->Resolution[0];
  options.NV = this->Resolution[1];
  options.ChordalTolerance = this->ChordalTolerance;
  options.MaximumEdgeLength = this->MaximumEdgeLength;
  options.MaximumResolution = this->MaximumResolution;
  options.LoopTolerance = this->LoopTolerance;
  options.NodeSnapFraction = this->NodeSnapFraction;
  options.CutCellMinimumAngle = this->CutCellMinimumAngle;
  options.CutCellPointsPerVertex = this->CutCellPointsPerVertex;
  options.SinglePrecisionPoints = this->OutputPointsPrecision == SINGLE_PRECISION;
  options.Normals = this->GenerateNormals != 0;
  options.TextureCoordinates = this->GenerateTextureCoordinates != 0;
  options.ChordalDeviation = this->GenerateChordalDeviation != 0;
  options.MinimumAngle = this->GenerateMinimumAngle != 0;
  options.TriangleCells = this->GenerateLatticeCells != 0;
  options.PlanarPoints = this->GenerateParametricCoordinates != 0;
  options.ParallelFor = SMPParallelFor(this->NumberOfThreads);
  options.Piece = std::min(this->Piece, this->NumberOfPieces - 1);
  options.NumberOfPieces = this->NumberOfPieces;
  options.Progress = [this](double f)
  {
    this->UpdateProgress(f);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20221220)
    return !this->CheckAbort();
#else
    return !this->GetAbortExecute();
#endif
  };
  return options;
}

void vtkTrimmedSurfaceTriangulator::KeepReport(const lattice::MeshReport& report)
{
  for (const std::string& w : report.Messages.Warnings)
  {
    vtkWarningMacro(<< w);
  }
  for (const std::string& e : report.Messages.Errors)
  {
    vtkErrorMacro(<< e);
  }
  this->ResolutionUsed[0] = report.NU;
  this->ResolutionUsed[1] = report.NV;
  this->MeasuredDeviation[0] = report.DeviationMeasured ? report.Deviation.Max : 0.0;
  this->MeasuredDeviation[1] = report.DeviationMeasured ? report.Deviation.Mean : 0.0;
  this->MeasuredLongestEdge = report.DeviationMeasured ? report.Deviation.MaxEdgeLength : 0.0;
  SmallAngleFigures(report.QualityMeasured, report.Quality, this->SmallAngleReport);
  this->Stages = report.StageSeconds;
}

int vtkTrimmedSurfaceTriangulator::GetNumberOfStages()
{
  return static_cast<int>(this->Stages.size());
}

const char* vtkTrimmedSurfaceTriangulator::GetStageName(int stage)
{
  return stage >= 0 && stage < this->GetNumberOfStages()
    ? this->Stages[static_cast<std::size_t>(stage)].first.c_str()
    : nullptr;
}

double vtkTrimmedSurfaceTriangulator::GetStageSeconds(int stage)
{
  return stage >= 0 && stage < this->GetNumberOfStages()
    ? this->Stages[static_cast<std::size_t>(stage)].second
    : 0.0;
}

void vtkTrimmedSurfaceTriangulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParametricFunction: ";
  if (this->ParametricFunction)
  {
    os << "\n";
    this->ParametricFunction->PrintSelf(os, indent.GetNextIndent());
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "Resolution: " << this->Resolution[0] << " x " << this->Resolution[1] << "\n";
  os << indent << "UseFunctionDomain: " << (this->UseFunctionDomain ? "On" : "Off") << "\n";
  os << indent << "Domain: [" << this->Domain[0] << ", " << this->Domain[1] << "] x ["
     << this->Domain[2] << ", " << this->Domain[3] << "]\n";
  os << indent << "TrimCoordinates: "
     << (this->TrimCoordinates == NORMALIZED_TRIMS ? "Normalized" : "Parametric") << "\n";
  os << indent << "LoopTolerance: " << this->LoopTolerance << "\n";
  os << indent << "NodeSnapFraction: " << this->NodeSnapFraction << "\n";
  os << indent << "CutCellMinimumAngle: " << this->CutCellMinimumAngle << "\n";
  os << indent << "CutCellPointsPerVertex: " << this->CutCellPointsPerVertex << "\n";
  os << indent << "GenerateNormals: " << (this->GenerateNormals ? "On" : "Off") << "\n";
  os << indent
     << "GenerateTextureCoordinates: " << (this->GenerateTextureCoordinates ? "On" : "Off") << "\n";
  os << indent << "GenerateMinimumAngle: " << (this->GenerateMinimumAngle ? "On" : "Off") << "\n";
  os << indent
     << "GenerateParametricCoordinates: " << (this->GenerateParametricCoordinates ? "On" : "Off")
     << "\n";
  os << indent << "GenerateLatticeCells: " << (this->GenerateLatticeCells ? "On" : "Off") << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ChordalTolerance: " << this->ChordalTolerance << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumResolution: " << this->MaximumResolution << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "SharedPoints: " << (this->SharedPoints ? "On" : "Off") << "\n";
  os << indent << "GenerateFeatureEdges: " << (this->GenerateFeatureEdges ? "On" : "Off") << "\n";
  os << indent << "NumberOfFaces: " << this->NumberOfFaces << " (" << this->NumberOfFacesMeshed
     << " meshed)\n";
  os << indent << "ToleranceUsed: " << this->ToleranceUsed << "\n";
  os << indent << "NumberOfBoundaryEdges: " << this->NumberOfBoundaryEdges << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "ResolutionUsed: " << this->ResolutionUsed[0] << " x " << this->ResolutionUsed[1]
     << "\n";
  os << indent << "GenerateChordalDeviation: " << (this->GenerateChordalDeviation ? "On" : "Off")
     << "\n";
  os << indent << "MeasuredDeviation: " << this->MeasuredDeviation[0] << " (max), "
     << this->MeasuredDeviation[1] << " (mean)\n";
  os << indent << "MeasuredLongestEdge: " << this->MeasuredLongestEdge << "\n";
  for (const auto& stage : this->Stages)
  {
    os << indent << "Stage " << stage.first << ": " << stage.second << " s\n";
  }
}
