// vtkTrimmedSurfaceTriangulator: output arrays, point sharing, precision, MTime, bad input.
#include "vtkParametricFunctionCatalog.h"
#include "vtkParametricPlane.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "SortedTriangles.h"

#include "Memory.h"
#include "RevolutionSurface.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;

vtkSmartPointer<vtkPolyData> Loops(
  const std::vector<std::vector<std::array<double, 2>>>& loops, bool asLines = false)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  for (const auto& loop : loops)
  {
    cells->InsertNextCell(static_cast<int>(loop.size()));
    for (const auto& p : loop)
    {
      cells->InsertCellPoint(pts->InsertNextPoint(p[0], p[1], 0.0));
    }
  }
  pd->SetPoints(pts);
  if (asLines)
    pd->SetLines(cells);
  else
    pd->SetPolys(cells);
  return pd;
}

std::vector<std::array<double, 2>> Circle(double cx, double cy, double r, int n)
{
  std::vector<std::array<double, 2>> c;
  for (int k = 0; k < n; ++k)
    c.push_back({ cx + r * std::cos(2 * Pi * k / n), cy + r * std::sin(2 * Pi * k / n) });
  return c;
}

// Counts errors raised by an object instead of printing them.
struct ErrorCounter
{
  int Count = 0;
  std::string All;
  void Watch(vtkObjectBase* base)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback(
      [](vtkObject*, unsigned long, void* self, void* msg)
      {
        auto* me = static_cast<ErrorCounter*>(self);
        ++me->Count;
        me->All += static_cast<const char*>(msg);
      });
    vtkObject* o = static_cast<vtkObject*>(base);
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
};
}

namespace
{
// The same points bitwise, in the same order.
void ExpectSamePoints(vtkPoints* a, vtkPoints* b)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    a->GetPoint(i, x);
    b->GetPoint(i, y);
    ASSERT_EQ(x[0], y[0]) << i;
    ASSERT_EQ(x[1], y[1]) << i;
    ASSERT_EQ(x[2], y[2]) << i;
  }
}
} // namespace

TEST(TrimmedSurfaceTriangulator, TorusOutputArraysAreSane)
{
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(torus);
  f->SetTrimCoordinatesToNormalized();
  f->SetInputData(Loops({ Circle(0.5, 0.5, 0.4, 64), Circle(0.5, 0.5, 0.1, 16) }));
  f->SetResolution(40, 30);
  f->GenerateParametricCoordinatesOn();
  f->GenerateLatticeCellsOn();
  f->Update();
  vtkPolyData* out = f->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 0);
  EXPECT_EQ(out->GetNumberOfCells(), out->GetNumberOfPolys());

  vtkDataArray* normals = out->GetPointData()->GetNormals();
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  vtkDataArray* uv = out->GetPointData()->GetArray("UV");
  vtkDataArray* cells = out->GetCellData()->GetArray("LatticeCell");
  ASSERT_NE(normals, nullptr);
  ASSERT_NE(tcoords, nullptr);
  ASSERT_NE(uv, nullptr);
  ASSERT_NE(cells, nullptr);
  EXPECT_STREQ(normals->GetName(), "Normals");
  EXPECT_STREQ(tcoords->GetName(), "TCoords");
  EXPECT_EQ(uv->GetNumberOfComponents(), 2);
  EXPECT_EQ(uv->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_DOUBLE);

  const double ringRadius = torus->GetRingRadius(), crossRadius = torus->GetCrossSectionRadius();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3], t[2], p[3], q[3], d[9];
    normals->GetTuple(i, n);
    tcoords->GetTuple(i, t);
    out->GetPoint(i, p);
    double w[3] = { uv->GetComponent(i, 0), uv->GetComponent(i, 1), 0.0 };
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-6);
    ASSERT_GE(t[0], 0.0);
    ASSERT_LE(t[0], 1.0);
    ASSERT_GE(t[1], 0.0);
    ASSERT_LE(t[1], 1.0);
    // TCoords are UV normalised over the domain; the point is S(UV) and lies on the torus.
    ASSERT_NEAR(t[0], w[0] / (2 * Pi), 1e-6);
    ASSERT_NEAR(t[1], w[1] / (2 * Pi), 1e-6);
    torus->Evaluate(w, q, d);
    ASSERT_NEAR(p[0], q[0], 1e-12);
    ASSERT_NEAR(p[1], q[1], 1e-12);
    ASSERT_NEAR(p[2], q[2], 1e-12);
    const double rho = std::hypot(p[0], p[1]) - ringRadius;
    ASSERT_NEAR(std::hypot(rho, p[2]), crossRadius, 1e-9);
    // The normal is perpendicular to the tube's circle tangent plane: parallel to the
    // vector from the tube centre to the point.
    const double cx = ringRadius * p[0] / std::hypot(p[0], p[1]);
    const double cy = ringRadius * p[1] / std::hypot(p[0], p[1]);
    const double radial[3] = { (p[0] - cx) / crossRadius, (p[1] - cy) / crossRadius,
      p[2] / crossRadius };
    ASSERT_NEAR(std::abs(n[0] * radial[0] + n[1] * radial[1] + n[2] * radial[2]), 1.0, 1e-5);
  }
  // LatticeCell is a valid cell index and the triangle's UV lie in that cell, up to the node
  // snapping (a tenth of a cell by default).
  const double du = 2 * Pi / 40, dv = 2 * Pi / 30;
  vtkIdType npts;
  const vtkIdType* ids;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  vtkIdType t = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++t)
  {
    it->GetCurrentCell(npts, ids);
    ASSERT_EQ(npts, 3);
    const vtkIdType c = static_cast<vtkIdType>(cells->GetTuple1(t));
    ASSERT_GE(c, 0);
    ASSERT_LT(c, 40 * 30);
    for (int k = 0; k < 3; ++k)
    {
      const double u = uv->GetComponent(ids[k], 0), v = uv->GetComponent(ids[k], 1);
      ASSERT_GE(u, (c % 40 - 0.1) * du - 1e-12);
      ASSERT_LE(u, (c % 40 + 1.1) * du + 1e-12);
      ASSERT_GE(v, (c / 40 - 0.1) * dv - 1e-12);
      ASSERT_LE(v, (c / 40 + 1.1) * dv + 1e-12);
    }
  }
}

TEST(TrimmedSurfaceTriangulator, NeighbouringTrianglesSharePoints)
{
  // Every (u,v) position appears once among the output points.
  vtkNew<vtkParametricPlane> plane;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(plane);
  f->SetInputData(Loops({ Circle(0.5, 0.5, 0.37, 50) }));
  f->SetResolution(17, 17);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  std::map<std::pair<double, double>, int> seen;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    const int count = ++seen[std::make_pair(p[0], p[1])];
    EXPECT_EQ(count, 1) << "duplicate point " << p[0] << ", " << p[1];
  }
  // Every point is used by a triangle.
  std::vector<int> used(static_cast<std::size_t>(out->GetNumberOfPoints()), 0);
  vtkIdType npts;
  const vtkIdType* ids;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
      used[static_cast<std::size_t>(ids[k])] = 1;
  }
  for (int u : used)
    EXPECT_EQ(u, 1);
}

TEST(TrimmedSurfaceTriangulator, UntrimmedAndPolylineInputs)
{
  vtkNew<vtkParametricPlane> plane;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(plane);
  f->SetResolution(10, 5);
  f->Update(); // no input connection: the whole domain
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 100);
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 66);

  // Polylines and polygons give the same mesh; a repeated closing point is allowed.
  auto square =
    std::vector<std::array<double, 2>>{ { 0.2, 0.2 }, { 0.8, 0.2 }, { 0.8, 0.8 }, { 0.2, 0.8 } };
  auto closed = square;
  closed.push_back(square.front());
  f->SetInputData(Loops({ square }));
  f->Update();
  const vtkIdType polys = f->GetOutput()->GetNumberOfCells();
  f->SetInputData(Loops({ closed }, true));
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), polys);
  EXPECT_GT(polys, 0);
}

TEST(TrimmedSurfaceTriangulator, PrecisionAndOptionalArrays)
{
  vtkNew<vtkParametricEllipsoid> sphere;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(sphere);
  f->SetResolution(12, 12);
  f->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
  f->GenerateNormalsOff();
  f->GenerateTextureCoordinatesOff();
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetPoints()->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(f->GetOutput()->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(f->GetOutput()->GetPointData()->GetTCoords(), nullptr);
  // UV and LatticeCell only when asked for; asked, UV is the plane's own (u,v) grid.
  EXPECT_EQ(f->GetOutput()->GetPointData()->GetArray("UV"), nullptr);
  EXPECT_EQ(f->GetOutput()->GetCellData()->GetArray("LatticeCell"), nullptr);
  f->GenerateParametricCoordinatesOn();
  f->GenerateLatticeCellsOn();
  f->Update();
  ASSERT_NE(f->GetOutput()->GetPointData()->GetArray("UV"), nullptr);
  ASSERT_NE(f->GetOutput()->GetCellData()->GetArray("LatticeCell"), nullptr);
  EXPECT_EQ(f->GetOutput()->GetCellData()->GetArray("LatticeCell")->GetNumberOfTuples(),
    f->GetOutput()->GetNumberOfCells());
  EXPECT_EQ(f->GetOutput()->GetPointData()->GetArray("UV")->GetNumberOfTuples(),
    f->GetOutput()->GetNumberOfPoints());
  f->GenerateParametricCoordinatesOff();
  f->GenerateLatticeCellsOff();

  // Normals at the poles (where S_u vanishes) are still unit length.
  f->GenerateNormalsOn();
  f->Update();
  vtkDataArray* n = f->GetOutput()->GetPointData()->GetNormals();
  ASSERT_NE(n, nullptr);
  for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
  {
    double v[3];
    n->GetTuple(i, v);
    ASSERT_NEAR(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 1.0, 1e-6);
  }
  // Clamped setters.
  f->SetOutputPointsPrecision(17);
  EXPECT_EQ(f->GetOutputPointsPrecision(), vtkAlgorithm::DEFAULT_PRECISION);
  f->SetTrimCoordinates(-4);
  EXPECT_EQ(f->GetTrimCoordinates(), vtkTrimmedSurfaceTriangulator::PARAMETRIC_TRIMS);
}

TEST(TrimmedSurfaceTriangulator, MinimumAngleArray)
{
  vtkNew<vtkParametricPlane> plane;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(plane);
  f->SetResolution(6, 6);
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetCellData()->GetArray("MinimumAngle"), nullptr); // off by default
  f->GenerateMinimumAngleOn();
  f->Update();
  vtkDataArray* angles = f->GetOutput()->GetCellData()->GetArray("MinimumAngle");
  ASSERT_NE(angles, nullptr);
  ASSERT_EQ(angles->GetNumberOfTuples(), 72);
  // Square cells split along a diagonal: right isosceles triangles.
  for (vtkIdType t = 0; t < angles->GetNumberOfTuples(); ++t)
    EXPECT_NEAR(angles->GetTuple1(t), 45.0, 1e-4);
  // A 2 x 1 cell gives atan(1/2).
  f->SetResolution(3, 6);
  f->Update();
  angles = f->GetOutput()->GetCellData()->GetArray("MinimumAngle");
  for (vtkIdType t = 0; t < angles->GetNumberOfTuples(); ++t)
    EXPECT_NEAR(angles->GetTuple1(t), std::atan(0.5) * 180.0 / Pi, 1e-4);
}

TEST(TrimmedSurfaceTriangulator, ThreadCountDoesNotChangeTheMesh)
{
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> a, b;
  for (auto* f : { a.Get(), b.Get() })
  {
    f->SetParametricFunction(torus);
    f->SetResolution(200, 150);
    f->SetTrimCoordinatesToNormalized();
    f->SetInputData(Loops({ Circle(0.5, 0.5, 0.4, 64) }));
  }
  a->SetNumberOfThreads(1);
  b->SetNumberOfThreads(4);
  a->Update();
  b->Update();
  ExpectSamePoints(a->GetOutput()->GetPoints(), b->GetOutput()->GetPoints());
}

// The output's arrays are the core's blocks, adopted without copying: released, they go back
// to the core's idle blocks (not to free()), a re-run takes them again, and VTK can still grow
// an adopted array (it copies into its own memory and hands the block back).
TEST(TrimmedSurfaceTriangulator, OutputArraysGoBackToTheCoreAndAreReused)
{
  namespace memory = lattice::memory;
  if (!memory::HugePagesAvailable())
    GTEST_SKIP() << "no transparent huge pages here: the arrays are plain malloc";
  const std::size_t savedLimit = memory::GetIdleLimit();
  memory::SetIdleLimit(std::size_t(512) << 20);
  memory::ReleaseIdle();
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> t;
  t->SetParametricFunction(torus);
  t->SetResolution(400, 400);
  t->SetNumberOfThreads(1);
  t->Update();
  vtkPolyData* out = t->GetOutput();
  ASSERT_EQ(out->GetNumberOfPolys(), 2 * 400 * 400);
  vtkNew<vtkPoints> firstPoints;
  firstPoints->SetDataTypeToDouble();
  firstPoints->DeepCopy(out->GetPoints());
  std::size_t large = 0; // bytes of the output's arrays of at least a large block
  for (vtkDataArray* array : { out->GetPoints()->GetData(), out->GetPointData()->GetNormals(),
         out->GetPointData()->GetTCoords(), out->GetPolys()->GetConnectivityArray(),
         out->GetPolys()->GetOffsetsArray() })
  {
    ASSERT_NE(array, nullptr);
    const std::size_t bytes = static_cast<std::size_t>(array->GetDataSize()) *
      static_cast<std::size_t>(array->GetDataTypeSize());
    if (bytes >= memory::LargeBlockBytes)
      large += bytes;
  }
  EXPECT_GT(large, std::size_t(8) << 20);
  const std::size_t idleBefore = memory::IdleBytes();
  out->Initialize();
  const std::size_t idleReleased = memory::IdleBytes();
  EXPECT_GE(idleReleased, idleBefore + large);
  t->Modified();
  t->Update();
  EXPECT_LT(memory::IdleBytes(), idleReleased - large / 2);
  ExpectSamePoints(out->GetPoints(), firstPoints);
  // VTK grows an adopted array by copying it into memory of its own and giving the block back.
  const std::size_t idleBeforeGrowth = memory::IdleBytes();
  const vtkIdType n = out->GetNumberOfPoints();
  out->GetPoints()->InsertNextPoint(1.0, 2.0, 3.0);
  out->GetPoints()->Resize(2 * n);
  EXPECT_GT(memory::IdleBytes(), idleBeforeGrowth);
  double last[3];
  out->GetPoints()->GetPoint(n, last);
  EXPECT_EQ(last[2], 3.0);
  double first[3], expected[3];
  out->GetPoints()->GetPoint(0, first);
  firstPoints->GetPoint(0, expected);
  EXPECT_EQ(first[0], expected[0]);
  out->Initialize();
  memory::SetIdleLimit(savedLimit);
  memory::ReleaseIdle();
}

TEST(TrimmedSurfaceTriangulator, MTimeIncludesTheFunction)
{
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(torus);
  f->SetResolution(4, 4);
  f->Update();
  const vtkMTimeType before = f->GetMTime();
  double before_bounds[6];
  f->GetOutput()->GetBounds(before_bounds);
  torus->SetRingRadius(3.0);
  EXPECT_GT(f->GetMTime(), before);
  f->Update(); // re-executes because the function changed
  double after_bounds[6];
  f->GetOutput()->GetBounds(after_bounds);
  EXPECT_NEAR(after_bounds[1] - before_bounds[1], 2.0, 1e-9); // ring radius 1 -> 3
}

TEST(TrimmedSurfaceTriangulator, BadInputFailsCleanly)
{
  const double nan = std::nan("");
  struct Case
  {
    std::string Name;
    std::function<void(vtkTrimmedSurfaceTriangulator*)> Setup;
    std::string Message;
  };
  vtkNew<vtkParametricPlane> plane;
  const std::vector<Case> cases = {
    { "no function", [](vtkTrimmedSurfaceTriangulator* f) { f->SetParametricFunction(nullptr); },
      "No parametric function" },
    { "zero resolution", [](vtkTrimmedSurfaceTriangulator* f) { f->SetResolution(0, 5); },
      "resolution must be at least 1 x 1" },
    { "NaN loop",
      [nan](vtkTrimmedSurfaceTriangulator* f)
      {
        const std::vector<std::array<double, 2>> bad = { { 0.1, 0.1 }, { nan, 0.5 }, { 0.3, 0.1 } };
        f->SetInputData(Loops({ Circle(0.5, 0.5, 0.2, 8), bad }));
      },
      "trim loop 1 has a NaN" },
    { "huge resolution",
      [](vtkTrimmedSurfaceTriangulator* f) { f->SetResolution(1000000, 1000000); }, "MiB" },
    { "empty domain",
      [](vtkTrimmedSurfaceTriangulator* f)
      {
        f->UseFunctionDomainOff();
        f->SetDomain(1, 1, 0, 1);
      },
      "domain must be finite" },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkTrimmedSurfaceTriangulator> f;
    f->SetParametricFunction(plane);
    f->SetResolution(8, 8);
    c.Setup(f);
    ErrorCounter errors;
    errors.Watch(f);
    errors.Watch(f->GetExecutive());
    f->Update();
    EXPECT_GE(errors.Count, 1) << c.Name;
    EXPECT_NE(errors.All.find(c.Message), std::string::npos) << c.Name << ": " << errors.All;
    EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0) << c.Name;
    EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0) << c.Name;
  }
}

TEST(TrimmedSurfaceTriangulator, DegenerateLoopsAreDroppedWithOneWarning)
{
  vtkNew<vtkParametricPlane> plane;
  const std::vector<std::array<double, 2>> two = { { 0.1, 0.1 }, { 0.5, 0.5 } };
  for (bool alone : { false, true })
  {
    vtkNew<vtkTrimmedSurfaceTriangulator> f;
    f->SetParametricFunction(plane);
    f->SetResolution(8, 8);
    f->SetInputData(alone ? Loops({ two }) : Loops({ two, Circle(0.5, 0.5, 0.2, 8), two }));
    ErrorCounter messages;
    messages.Watch(f);
    f->Update();
    // A warning, not an error: the update succeeds with the valid loops' mesh, or empty.
    EXPECT_NE(messages.All.find(alone ? "1 of 1 trim loops dropped" : "2 of 3 trim loops dropped"),
      std::string::npos)
      << messages.All;
    EXPECT_EQ(messages.All.find("ERROR"), std::string::npos) << messages.All;
    EXPECT_EQ(f->GetOutput()->GetNumberOfCells() > 0, !alone);
  }
}

TEST(TrimmedSurfaceTriangulator, CatalogKnowsTheSurfaces)
{
  for (const char* name : { "plane", "torus", "ellipsoid", "boy", "klein", "mobius", "TORUS" })
  {
    vtkSmartPointer<vtkParametricFunction> f = vtkSmartPointer<vtkParametricFunction>::Take(
      vtkParametricFunctionCatalog::CreateFunction(name));
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->GetDimension(), 2) << name;
  }
  EXPECT_EQ(vtkParametricFunctionCatalog::CreateFunction("teapot"), nullptr);
  EXPECT_NE(
    std::string(vtkParametricFunctionCatalog::GetNames()).find("mobius"), std::string::npos);
}

TEST(TrimmedSurfaceTriangulator, ReportsTheRunItMade)
{
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(torus);
  f->SetResolution(12, 9);
  f->GenerateChordalDeviationOn();
  f->Update();
  EXPECT_EQ(f->GetResolutionUsed()[0], 12);
  EXPECT_EQ(f->GetResolutionUsed()[1], 9);
  // The measured summary is that of the output's ChordalDeviation array.
  vtkDataArray* d = f->GetOutput()->GetCellData()->GetArray("ChordalDeviation");
  ASSERT_NE(d, nullptr);
  double maximum = 0.0;
  for (vtkIdType t = 0; t < d->GetNumberOfTuples(); ++t)
    maximum = std::max(maximum, d->GetTuple1(t));
  EXPECT_GT(maximum, 0.0);
  EXPECT_NEAR(f->GetMeasuredDeviation()[0], maximum, 1e-6 * maximum); // float array
  EXPECT_GT(f->GetMeasuredDeviation()[1], 0.0);
  EXPECT_LT(f->GetMeasuredDeviation()[1], f->GetMeasuredDeviation()[0]);
  EXPECT_GT(f->GetMeasuredLongestEdge(), 0.0);
  std::vector<std::string> stages;
  for (int k = 0; k < f->GetNumberOfStages(); ++k)
  {
    stages.emplace_back(f->GetStageName(k));
    EXPECT_GE(f->GetStageSeconds(k), 0.0);
  }
  const std::vector<std::string> expected = { "choose lattice", "sample trim curves",
    "triangulate domain", "measure chordal deviation", "evaluate surface" };
  EXPECT_EQ(stages, expected);
  EXPECT_EQ(f->GetStageName(99), nullptr);
  std::ostringstream printed;
  f->PrintSelf(printed, vtkIndent());
  EXPECT_NE(printed.str().find("ResolutionUsed: 12 x 9"), std::string::npos) << printed.str();
  EXPECT_NE(printed.str().find("Stage evaluate surface"), std::string::npos);
  // Without the deviation asked for, nothing is measured.
  f->GenerateChordalDeviationOff();
  f->Update();
  EXPECT_EQ(f->GetMeasuredDeviation()[0], 0.0);
  EXPECT_EQ(f->GetNumberOfStages(), 4);
}

// The filter evaluates VTK's torus and ellipsoid through the core's separable form
// (RevolutionSurface): it must give VTK's own values, bit for bit, point by point and by rows.
TEST(TrimmedSurfaceTriangulator, RevolutionSurfacesAreBitwiseVTK)
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.3);
  torus->SetCrossSectionRadius(0.45);
  vtkNew<vtkParametricEllipsoid> ellipsoid;
  ellipsoid->SetXRadius(2.0);
  ellipsoid->SetYRadius(0.7);
  ellipsoid->SetZRadius(1.1);
  const lattice::RevolutionSurface ours[2] = { lattice::RevolutionSurface::Torus(1.3, 0.45),
    lattice::RevolutionSurface::Ellipsoid(2.0, 0.7, 1.1) };
  vtkParametricFunction* theirs[2] = { torus.Get(), ellipsoid.Get() };
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  for (int s = 0; s < 2; ++s)
  {
    for (int row = 0; row < 50; ++row)
    {
      const double v = angle(random);
      std::vector<double> us(40);
      for (double& u : us)
        u = angle(random);
      std::vector<double> p(3 * us.size()), du(3 * us.size()), dv(3 * us.size());
      ours[s].EvaluateRow(
        v, lattice::Span<const double>(us.data(), us.size()), p.data(), du.data(), dv.data());
      for (std::size_t i = 0; i < us.size(); ++i)
      {
        double uvw[3] = { us[i], v, 0.0 }, q[3], d[9];
        theirs[s]->Evaluate(uvw, q, d);
        double q2[3], du2[3], dv2[3];
        ours[s].Evaluate(us[i], v, q2, du2, dv2);
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_EQ(p[3 * i + c], q[c]) << "surface " << s << " u " << us[i] << " v " << v;
          ASSERT_EQ(du[3 * i + c], d[c]);
          ASSERT_EQ(dv[3 * i + c], d[3 + c]);
          ASSERT_EQ(q2[c], q[c]);
          ASSERT_EQ(du2[c], d[c]);
          ASSERT_EQ(dv2[c], d[3 + c]);
        }
      }
    }
  }
}

// The filter honours piece requests: pieces are bands of lattice rows and together give the
// serial mesh, triangle for triangle with bitwise-equal points, untrimmed and trimmed; the
// trims are the whole input in every piece.
TEST(TrimmedSurfaceTriangulator, PiecesTogetherAreTheSerialMesh)
{
  vtkNew<vtkParametricTorus> torus;
  for (const bool trimmed : { false, true })
  {
    auto configure = [&](vtkTrimmedSurfaceTriangulator* f)
    {
      f->SetParametricFunction(torus);
      f->SetResolution(60, 45);
      if (trimmed)
      {
        f->SetTrimCoordinatesToNormalized();
        f->SetInputData(Loops({ Circle(0.5, 0.5, 0.4, 64), Circle(0.5, 0.5, 0.1, 16) }));
      }
    };
    vtkNew<vtkTrimmedSurfaceTriangulator> serial;
    configure(serial);
    serial->Update();
    const auto expected = test_meshes::SortedTriangles(serial->GetOutput());
    ASSERT_GT(expected.size(), 1000u);
    for (const int pieces : { 2, 3, 8 })
    {
      std::vector<test_meshes::PointTriangle> together;
      for (int piece = 0; piece < pieces; ++piece)
      {
        vtkNew<vtkTrimmedSurfaceTriangulator> f;
        configure(f);
        f->UpdatePiece(piece, pieces, 0);
        const auto mine = test_meshes::SortedTriangles(f->GetOutput());
        EXPECT_LT(mine.size(), expected.size());
        together.insert(together.end(), mine.begin(), mine.end());
      }
      std::sort(together.begin(), together.end());
      EXPECT_TRUE(together == expected)
        << pieces << " pieces, trimmed " << trimmed << ": " << together.size()
        << " triangles, serial " << expected.size();
    }
  }
}

// Untrimmed, with UV off, the points are evaluated from the lattice itself (no (u,v) list):
// the same points, normals and texture coordinates, bit for bit, as through the (u,v) points,
// for a separable surface (torus), a NURBS (rows through its basis) and a generic function;
// also for a piece.
TEST(TrimmedSurfaceTriangulator, LatticeNodesEvaluateAsTheirUV)
{
  for (const char* name : { "torus", "nurbs-torus", "boy" })
  {
    vtkSmartPointer<vtkParametricFunction> s = vtkSmartPointer<vtkParametricFunction>::Take(
      vtkParametricFunctionCatalog::CreateFunction(name));
    for (const int pieces : { 1, 3 })
    {
      vtkNew<vtkTrimmedSurfaceTriangulator> withUV, without;
      for (auto* f : { withUV.Get(), without.Get() })
      {
        f->SetParametricFunction(s);
        f->SetResolution(37, 29);
      }
      withUV->GenerateParametricCoordinatesOn();
      withUV->UpdatePiece(pieces - 1, pieces, 0);
      without->UpdatePiece(pieces - 1, pieces, 0);
      vtkPolyData* a = withUV->GetOutput();
      vtkPolyData* b = without->GetOutput();
      ASSERT_GT(a->GetNumberOfPoints(), 0) << name;
      ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << name;
      ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells()) << name;
      EXPECT_EQ(b->GetPointData()->GetArray("UV"), nullptr);
      const std::array<std::array<vtkDataArray*, 2>, 3> arrays = { {
        { a->GetPoints()->GetData(), b->GetPoints()->GetData() },
        { a->GetPointData()->GetNormals(), b->GetPointData()->GetNormals() },
        { a->GetPointData()->GetTCoords(), b->GetPointData()->GetTCoords() },
      } };
      for (const auto& pair : arrays)
      {
        ASSERT_NE(pair[0], nullptr);
        ASSERT_NE(pair[1], nullptr);
        ASSERT_EQ(pair[0]->GetNumberOfValues(), pair[1]->GetNumberOfValues());
        for (vtkIdType k = 0; k < pair[0]->GetNumberOfValues(); ++k)
          ASSERT_EQ(pair[0]->GetVariantValue(k).ToDouble(), pair[1]->GetVariantValue(k).ToDouble())
            << name << " value " << k;
      }
      for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
      {
        vtkIdType na, nb;
        const vtkIdType *ia, *ib;
        a->GetCellPoints(c, na, ia);
        b->GetCellPoints(c, nb, ib);
        ASSERT_EQ(na, 3);
        ASSERT_EQ(nb, 3);
        for (int k = 0; k < 3; ++k)
          ASSERT_EQ(ia[k], ib[k]);
      }
    }
  }
}
