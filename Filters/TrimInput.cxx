#include "TrimInput.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkParametricNURBSSurface.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace lattice
{
namespace input
{

// Every polyline and polygon of the input is one loop.
std::vector<Loop> LoopsFromPolyData(vtkPolyData* input, const Domain& domain, bool normalized)
{
  std::vector<Loop> loops;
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
      Loop loop;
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

namespace
{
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

// Trim curve c: a vtkPolyData of control points (x, y) = (u, v), point array Weights, field
// data Knots, Degree and Loop (the loop it belongs to).
bool ReadTrimCurve(
  vtkDataObject* block, unsigned int c, NurbsCurveData& curve, int& loop, std::string& error)
{
  auto* pd = vtkPolyData::SafeDownCast(block);
  vtkFieldData* fd = pd ? pd->GetFieldData() : nullptr;
  if (!pd || !pd->GetPoints() || !fd || !fd->GetArray("Knots") || !fd->GetArray("Degree"))
  {
    error = "trim curve " + std::to_string(c) +
      " must be a vtkPolyData with control points and field data Knots and Degree";
    return false;
  }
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
  const double loopValue = fd->GetArray("Loop") ? fd->GetArray("Loop")->GetComponent(0, 0) : 0.0;
  loop = std::isfinite(loopValue) && std::abs(loopValue) < 1e9 ? static_cast<int>(loopValue) : 0;
  return true;
}

// The TrimCurves block: curves with the same Loop number chain into one loop, in block order.
bool ReadTrimCurves(vtkDataObject* block, std::vector<CurveLoop>& curveLoops, std::string& error)
{
  auto* curves = vtkMultiBlockDataSet::SafeDownCast(block);
  if (!curves)
  {
    error = "block TrimCurves must be a multiblock of one vtkPolyData per curve";
    return false;
  }
  std::vector<std::pair<int, NurbsCurveData>> byLoop;
  for (unsigned int c = 0; c < curves->GetNumberOfBlocks(); ++c)
  {
    NurbsCurveData curve;
    int loop = 0;
    if (!ReadTrimCurve(curves->GetBlock(c), c, curve, loop, error))
      return false;
    byLoop.emplace_back(loop, std::move(curve));
  }
  std::stable_sort(
    byLoop.begin(), byLoop.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t c = 0; c < byLoop.size(); ++c)
  {
    if (c == 0 || byLoop[c].first != byLoop[c - 1].first)
      curveLoops.emplace_back();
    curveLoops.back().Curves.push_back(byLoop[c].second);
  }
  return true;
}

} // namespace

bool ReadTrimmedSurfaceBlocks(vtkMultiBlockDataSet* blocks,
  vtkSmartPointer<vtkParametricNURBSSurface>& surface, vtkPolyData*& trims,
  std::vector<CurveLoop>& curveLoops, std::string& error)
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
    else if (name == "TrimCurves" && !ReadTrimCurves(block, curveLoops, error))
    {
      return false;
    }
  }
  return true;
}

} // namespace input
} // namespace lattice
