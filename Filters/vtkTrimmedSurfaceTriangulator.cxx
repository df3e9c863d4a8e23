#include "vtkTrimmedSurfaceTriangulator.h"

#include "ChordalDeviation.h"
#include "LatticeDensity.h"
#include "LatticeTriangulator.h"
#include "Nurbs.h"
#include "Surface.h"
#include "TrimCurves.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkParametricFunction.h"
#include "vtkParametricNURBSSurface.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkVersion.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkTrimmedSurfaceTriangulator);
vtkCxxSetObjectMacro(vtkTrimmedSurfaceTriangulator, ParametricFunction, vtkParametricFunction);

static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "64-bit vtkIdType is required");

namespace
{
// Adapts a vtkParametricFunction to the core's surface interface.
class ParametricFunctionSurface : public lattice::Surface
{
public:
  ParametricFunctionSurface(vtkParametricFunction* f, bool threadSafe)
    : Function(f)
    , ThreadSafe(threadSafe)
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
  bool IsThreadSafe() const override { return this->ThreadSafe; }

private:
  vtkParametricFunction* Function;
  bool ThreadSafe;
};

// Every polyline and polygon of the input is one loop.
std::vector<lattice::Loop> ExtractLoops(
  vtkPolyData* input, const lattice::Domain& domain, bool normalized)
{
  std::vector<lattice::Loop> loops;
  if (!input || !input->GetPoints())
  {
    return loops;
  }
  vtkPoints* points = input->GetPoints();
  const double su = normalized ? domain.u1 - domain.u0 : 1.0;
  const double sv = normalized ? domain.v1 - domain.v0 : 1.0;
  const double ou = normalized ? domain.u0 : 0.0;
  const double ov = normalized ? domain.v0 : 0.0;
  for (vtkCellArray* cells : { input->GetLines(), input->GetPolys() })
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      lattice::Loop loop;
      loop.Points.reserve(static_cast<std::size_t>(n));
      for (vtkIdType k = 0; k < n; ++k)
      {
        double x[3];
        points->GetPoint(ids[k], x);
        loop.Points.push_back({ ou + su * x[0], ov + sv * x[1] });
      }
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

// Hands a core buffer to a VTK array without copying; VTK releases it with free().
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
  array->SetArray(
    reinterpret_cast<Value*>(buffer.Release()), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
}

template<typename Real, typename ArrayT, typename Mesh>
void FillPoints(const lattice::Surface& surface, Mesh& mesh, const lattice::Domain& domain,
  vtkPolyData* output, bool normals, bool tcoords, int threads)
{
  const vtkIdType n = static_cast<vtkIdType>(mesh.Points.size());
  vtkNew<ArrayT> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> normalArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> tcoordArray;
  tcoordArray->SetName("TCoords");
  tcoordArray->SetNumberOfComponents(2);
  lattice::SurfacePointBuffers<Real> buffers;
  buffers.Points = xyz->GetPointer(0);
  if (normals)
  {
    normalArray->SetNumberOfTuples(n);
    buffers.Normals = normalArray->GetPointer(0);
  }
  if (tcoords)
  {
    tcoordArray->SetNumberOfTuples(n);
    buffers.TCoords = tcoordArray->GetPointer(0);
  }
  lattice::AssembleSurfacePoints(surface,
    lattice::Span<const lattice::Vec2>(mesh.Points.data(), mesh.Points.size()), domain, buffers,
    threads);
  // The (u,v) points themselves become the UV array.
  static_assert(sizeof(lattice::Vec2) == 2 * sizeof(double), "Vec2 must be two doubles");
  vtkNew<vtkDoubleArray> uv;
  uv->SetName("UV");
  Adopt(uv.Get(), mesh.Points, 2);

  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  output->SetPoints(points);
  output->GetPointData()->AddArray(uv);
  if (normals)
  {
    output->GetPointData()->SetNormals(normalArray);
  }
  if (tcoords)
  {
    output->GetPointData()->SetTCoords(tcoordArray);
  }
}

// Smallest angle (degrees) of each triangle, from the output points.
template<typename Mesh>
void FillMinimumAngle(const Mesh& mesh, vtkPolyData* output)
{
  const std::size_t n = mesh.NumberOfTriangles();
  vtkNew<vtkFloatArray> angles;
  angles->SetName("MinimumAngle");
  angles->SetNumberOfTuples(static_cast<vtkIdType>(n));
  vtkPoints* points = output->GetPoints();
  const double toDegrees = 180.0 / 3.14159265358979323846;
  for (std::size_t t = 0; t < n; ++t)
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      points->GetPoint(static_cast<vtkIdType>(mesh.Triangles[3 * t + k]), p[k]);
    }
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k)
    {
      const double* a = p[k];
      const double* b = p[(k + 1) % 3];
      const double* c = p[(k + 2) % 3];
      const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
                   cz = e1[0] * e2[1] - e1[1] * e2[0];
      const double dot = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
      smallest =
        std::min(smallest, std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * toDegrees);
    }
    angles->SetValue(static_cast<vtkIdType>(t), static_cast<float>(smallest));
  }
  output->GetCellData()->AddArray(angles);
}

// Connectivity straight from the core's buffers (offsets 0, 3, 6, ...) and LatticeCell.
template<typename IdArray, typename CellIndexArray, typename Mesh>
void FillTriangles(Mesh& mesh, vtkPolyData* output)
{
  using Id = typename IdArray::ValueType;
  const vtkIdType numTriangles = static_cast<vtkIdType>(mesh.NumberOfTriangles());
  vtkNew<IdArray> offsets;
  offsets->SetNumberOfTuples(numTriangles + 1);
  Id* o = offsets->GetPointer(0);
  for (vtkIdType t = 0; t <= numTriangles; ++t)
  {
    o[t] = static_cast<Id>(3 * t);
  }
  vtkNew<IdArray> connectivity;
  Adopt(connectivity.Get(), mesh.Triangles, 1);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);

  vtkNew<CellIndexArray> cells;
  cells->SetName("LatticeCell");
  Adopt(cells.Get(), mesh.TriangleCells, 1);
  output->GetCellData()->AddArray(cells);
}
}

namespace
{
// Diagonal of the bounding box of the surface sampled on a 17 x 17 grid.
double SurfaceSize(const lattice::Surface& surface, const lattice::Domain& d)
{
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (int j = 0; j <= 16; ++j)
    for (int i = 0; i <= 16; ++i)
    {
      double p[3], du[3], dv[3];
      lattice::SurfaceDerivatives(
        surface, d, d.u0 + (d.u1 - d.u0) * i / 16.0, d.v0 + (d.v1 - d.v0) * j / 16.0, p, du, dv);
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], p[c]);
        hi[c] = std::max(hi[c], p[c]);
      }
    }
  const double size = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return size > 0.0 && std::isfinite(size) ? size : 1.0;
}

const char* BlockName(vtkMultiBlockDataSet* blocks, unsigned int k)
{
  vtkInformation* meta = blocks->HasMetaData(k) ? blocks->GetMetaData(k) : nullptr;
  return meta && meta->Has(vtkCompositeDataSet::NAME()) ? meta->Get(vtkCompositeDataSet::NAME())
                                                        : "";
}

std::vector<double> Values(vtkDataArray* a)
{
  std::vector<double> v;
  if (a)
  {
    const int nc = a->GetNumberOfComponents();
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
      for (int c = 0; c < nc; ++c)
        v.push_back(a->GetComponent(t, c));
  }
  return v;
}

// The trimmed-surface format (README "Trimmed NURBS files"): blocks "Surface" (control grid),
// "Trims" (polylines) and "TrimCurves" (one polydata per B-spline curve).
bool ReadTrimmedSurface(vtkMultiBlockDataSet* blocks,
  vtkSmartPointer<vtkParametricNURBSSurface>& surface, vtkPolyData*& trims,
  std::vector<lattice::CurveLoop>& curveLoops, std::string& error)
{
  trims = nullptr;
  for (unsigned int k = 0; k < blocks->GetNumberOfBlocks(); ++k)
  {
    const std::string name = BlockName(blocks, k);
    vtkDataObject* block = blocks->GetBlock(k);
    if (name == "Surface")
    {
      auto* grid = vtkStructuredGrid::SafeDownCast(block);
      if (!grid)
      {
        error = "block Surface must be a vtkStructuredGrid (the control net)";
        return false;
      }
      surface = vtkSmartPointer<vtkParametricNURBSSurface>::New();
      if (!surface->SetFromControlGrid(grid))
      {
        error = std::string("block Surface: ") + surface->GetErrorMessage();
        return false;
      }
    }
    else if (name == "Trims")
    {
      trims = vtkPolyData::SafeDownCast(block);
      if (!trims)
      {
        error = "block Trims must be a vtkPolyData of polylines or polygons";
        return false;
      }
    }
    else if (name == "TrimCurves")
    {
      auto* curves = vtkMultiBlockDataSet::SafeDownCast(block);
      if (!curves)
      {
        error = "block TrimCurves must be a multiblock of one vtkPolyData per curve";
        return false;
      }
      std::vector<std::pair<int, lattice::NurbsCurveData>> byLoop;
      for (unsigned int c = 0; c < curves->GetNumberOfBlocks(); ++c)
      {
        auto* pd = vtkPolyData::SafeDownCast(curves->GetBlock(c));
        vtkFieldData* fd = pd ? pd->GetFieldData() : nullptr;
        if (!pd || !pd->GetPoints() || !fd || !fd->GetArray("Knots") || !fd->GetArray("Degree"))
        {
          error = "trim curve " + std::to_string(c) +
            " must be a vtkPolyData with control points and field data Knots and Degree";
          return false;
        }
        lattice::NurbsCurveData curve;
        const double degree = fd->GetArray("Degree")->GetComponent(0, 0);
        if (!(degree >= 1.0 && degree <= 15.0))
        {
          error = "trim curve " + std::to_string(c) + " has degree " + std::to_string(degree) +
            ", not an integer in [1, 15]";
          return false;
        }
        curve.Basis.Degree = static_cast<int>(degree);
        curve.Basis.Knots = Values(fd->GetArray("Knots"));
        for (vtkIdType p = 0; p < pd->GetNumberOfPoints(); ++p)
        {
          double x[3];
          pd->GetPoint(p, x);
          curve.Points.push_back({ x[0], x[1] });
        }
        curve.Weights = Values(pd->GetPointData()->GetArray("Weights"));
        const double loopValue =
          fd->GetArray("Loop") ? fd->GetArray("Loop")->GetComponent(0, 0) : 0.0;
        const int loop =
          std::isfinite(loopValue) && std::abs(loopValue) < 1e9 ? static_cast<int>(loopValue) : 0;
        byLoop.emplace_back(loop, std::move(curve));
      }
      std::stable_sort(byLoop.begin(), byLoop.end(),
        [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t c = 0; c < byLoop.size(); ++c)
      {
        if (c == 0 || byLoop[c].first != byLoop[c - 1].first)
          curveLoops.emplace_back();
        curveLoops.back().Curves.push_back(byLoop[c].second);
      }
    }
  }
  return true;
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

int vtkTrimmedSurfaceTriangulator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkDataObject* inputObject = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkDataObject::GetData(inputVector[0], 0)
    : nullptr;
  vtkPolyData* input = vtkPolyData::SafeDownCast(inputObject);
  output->Initialize();

  // A trimmed NURBS surface read from a file: its surface replaces ParametricFunction.
  vtkSmartPointer<vtkParametricNURBSSurface> fileSurface;
  std::vector<lattice::CurveLoop> curveLoops;
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(inputObject))
  {
    std::string error;
    if (!ReadTrimmedSurface(blocks, fileSurface, input, curveLoops, error))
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
  lattice::TriangulationOptions options;
  if (this->UseFunctionDomain)
  {
    options.Domain = { function->GetMinimumU(), function->GetMaximumU(), function->GetMinimumV(),
      function->GetMaximumV() };
  }
  else
  {
    options.Domain = { this->Domain[0], this->Domain[1], this->Domain[2], this->Domain[3] };
  }
  options.LoopTolerance = this->LoopTolerance;
  options.NodeSnapFraction = this->NodeSnapFraction;
  options.NU = this->Resolution[0];
  options.NV = this->Resolution[1];
  options.Progress = [this](double f)
  {
    this->UpdateProgress(0.7 * f);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20221220)
    return !this->CheckAbort();
#else
    return !this->GetAbortExecute();
#endif
  };

  std::vector<lattice::Loop> loops =
    ExtractLoops(input, options.Domain, this->TrimCoordinates == NORMALIZED_TRIMS);
  if (input && loops.empty() && input->GetNumberOfPoints() > 0)
  {
    vtkWarningMacro("The input has " << input->GetNumberOfPoints()
                                     << " points but no polylines or polygons: meshing the "
                                        "whole domain.");
  }

  // NURBS surfaces are evaluated by the core directly: basis functions once per lattice row,
  // exact second derivatives and control-net bounds for the lattice density.
  const ParametricFunctionSurface generic(function, this->NumberOfThreads != 1);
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
  const lattice::Surface& surface = nurbs ? static_cast<const lattice::Surface&>(*nurbs) : generic;

  // Trim curves become polylines that follow the curve on the surface to the tolerance.
  if (!curveLoops.empty())
  {
    // Not below 1e-10 of the surface's size: finer sampling only costs time and memory.
    const double size = SurfaceSize(surface, options.Domain);
    const double tolerance =
      std::max(1e-10 * size, this->ChordalTolerance > 0.0 ? this->ChordalTolerance : 1e-4 * size);
    lattice::Diagnostics diagnostics;
    lattice::SampleCurveLoops(curveLoops, surface, options.Domain, tolerance, loops, diagnostics);
    if (!diagnostics.Ok())
    {
      for (const std::string& e : diagnostics.Errors)
      {
        vtkErrorMacro(<< e);
      }
      return 0;
    }
  }
  double deviationBound = 0.0;
  if (this->ChordalTolerance > 0.0 || this->MaximumEdgeLength > 0.0)
  {
    if (!(options.Domain.u1 > options.Domain.u0) || !(options.Domain.v1 > options.Domain.v0) ||
      !std::isfinite(options.Domain.u1 - options.Domain.u0) ||
      !std::isfinite(options.Domain.v1 - options.Domain.v0))
    {
      vtkErrorMacro("The domain [" << options.Domain.u0 << ", " << options.Domain.u1 << "] x ["
                                   << options.Domain.v0 << ", " << options.Domain.v1
                                   << "] is empty or not finite.");
      return 0;
    }
    lattice::DensityRequest request;
    request.ChordalTolerance = this->ChordalTolerance;
    request.MaximumEdgeLength = this->MaximumEdgeLength;
    // Without trims no node is snapped, and the bound need not allow for it.
    request.NodeSnapFraction = loops.empty() ? 0.0 : this->NodeSnapFraction;
    request.Untrimmed = loops.empty();
    request.MaximumResolution = this->MaximumResolution;
    const lattice::DensityChoice choice = lattice::ChooseDensity(surface, options.Domain, request);
    options.NU = choice.NU;
    options.NV = choice.NV;
    deviationBound = choice.DeviationBound;
    if (choice.Capped && !std::isfinite(choice.DeviationBound))
    {
      vtkWarningMacro("The surface's derivatives are not finite somewhere in the domain (a "
                      "singular point), so no lattice can be bounded: capped at "
        << choice.NU << " x " << choice.NV << " (MaximumResolution " << this->MaximumResolution
        << "); the accuracy asked for is not guaranteed.");
    }
    else if (choice.Capped)
    {
      vtkWarningMacro("The accuracy asked for (ChordalTolerance "
        << this->ChordalTolerance << ", MaximumEdgeLength " << this->MaximumEdgeLength
        << ") needs more than MaximumResolution = " << this->MaximumResolution
        << " cells per direction: capped at " << choice.NU << " x " << choice.NV
        << ", where the deviation bound is " << choice.DeviationBound
        << " and the edge-length bound " << choice.EdgeLengthBound << ".");
    }
  }
  this->ResolutionUsed[0] = options.NU;
  this->ResolutionUsed[1] = options.NV;

  // 32-bit ids and cell indices where they fit: half the memory, and faster.
  auto execute = [&](auto& mesh, auto* idArrayTag, auto* cellArrayTag) -> bool
  {
    using IdArray = std::remove_pointer_t<decltype(idArrayTag)>;
    using CellIndexArray = std::remove_pointer_t<decltype(cellArrayTag)>;
    lattice::Diagnostics diagnostics;
    lattice::TriangulateDomain(options, loops, mesh, diagnostics);
    for (const std::string& w : diagnostics.Warnings)
    {
      vtkWarningMacro(<< w);
    }
    if (!diagnostics.Ok())
    {
      for (const std::string& e : diagnostics.Errors)
      {
        vtkErrorMacro(<< e);
      }
      output->Initialize();
      return false;
    }

    const int threads = this->NumberOfThreads;
    // Measured on the (u,v) mesh before its points move into the output.
    vtkNew<vtkFloatArray> deviation;
    if (this->GenerateChordalDeviation)
    {
      deviation->SetName("ChordalDeviation");
      deviation->SetNumberOfTuples(static_cast<vtkIdType>(mesh.NumberOfTriangles()));
      lattice::MeasureChordalDeviation(
        surface, options.Domain, mesh, deviation->GetPointer(0), threads);
    }
    if (this->OutputPointsPrecision == SINGLE_PRECISION)
    {
      FillPoints<float, vtkFloatArray>(surface, mesh, options.Domain, output,
        this->GenerateNormals != 0, this->GenerateTextureCoordinates != 0, threads);
    }
    else
    {
      FillPoints<double, vtkDoubleArray>(surface, mesh, options.Domain, output,
        this->GenerateNormals != 0, this->GenerateTextureCoordinates != 0, threads);
    }
    this->UpdateProgress(0.9);

    if (this->GenerateMinimumAngle)
    {
      FillMinimumAngle(mesh, output);
    }
    FillTriangles<IdArray, CellIndexArray>(mesh, output);
    if (this->GenerateChordalDeviation)
    {
      output->GetCellData()->AddArray(deviation);
    }
    vtkNew<vtkIntArray> resolution;
    resolution->SetName("LatticeResolution");
    resolution->SetNumberOfTuples(2);
    resolution->SetValue(0, options.NU);
    resolution->SetValue(1, options.NV);
    output->GetFieldData()->AddArray(resolution);
    if (deviationBound > 0.0)
    {
      vtkNew<vtkDoubleArray> bound;
      bound->SetName("ChordalDeviationBound");
      bound->SetNumberOfTuples(1);
      bound->SetValue(0, deviationBound);
      output->GetFieldData()->AddArray(bound);
    }
    return true;
  };
  bool ok;
  if (lattice::FitsInt32(options.NU, options.NV, loops))
  {
    lattice::PlanarMesh32 mesh;
    ok =
      execute(mesh, static_cast<vtkTypeInt32Array*>(nullptr), static_cast<vtkIntArray*>(nullptr));
  }
  else
  {
    lattice::PlanarMesh mesh;
    ok = execute(
      mesh, static_cast<vtkTypeInt64Array*>(nullptr), static_cast<vtkIdTypeArray*>(nullptr));
  }
  if (!ok)
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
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
  os << indent << "GenerateNormals: " << (this->GenerateNormals ? "On" : "Off") << "\n";
  os << indent
     << "GenerateTextureCoordinates: " << (this->GenerateTextureCoordinates ? "On" : "Off") << "\n";
  os << indent << "GenerateMinimumAngle: " << (this->GenerateMinimumAngle ? "On" : "Off") << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ChordalTolerance: " << this->ChordalTolerance << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumResolution: " << this->MaximumResolution << "\n";
  os << indent << "ResolutionUsed: " << this->ResolutionUsed[0] << " x " << this->ResolutionUsed[1]
     << "\n";
  os << indent << "GenerateChordalDeviation: " << (this->GenerateChordalDeviation ? "On" : "Off")
     << "\n";
}
