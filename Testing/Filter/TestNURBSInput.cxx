// NURBS through the VTK layer: vtkParametricNURBSSurface, accuracy-driven density with the
// ChordalDeviation array, trimmed NURBS .vtm files and their bad-input errors.
#include "vtkParametricNURBSSurface.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLMultiBlockDataReader.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace
{
struct Messages
{
  int Errors = 0;
  std::string All;
  void Watch(vtkObject* o)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* msg)
      {
        auto* me = static_cast<Messages*>(self);
        me->Errors += event == vtkCommand::ErrorEvent ? 1 : 0;
        me->All += static_cast<const char*>(msg);
      });
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

double UvArea(vtkPolyData* mesh)
{
  vtkDataArray* uv = mesh->GetPointData()->GetArray("UV");
  double area = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    double a[2], b[2], d[2];
    uv->GetTuple(ids[0], a);
    uv->GetTuple(ids[1], b);
    uv->GetTuple(ids[2], d);
    area += 0.5 * ((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]));
  }
  return area;
}
}

TEST(NURBSInput, SpherePresetLiesOnTheSphere)
{
  vtkNew<vtkParametricNURBSSurface> sphere;
  sphere->SetToSphere(2.0);
  EXPECT_STREQ(sphere->GetErrorMessage(), "");
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(sphere);
  f->SetResolution(40, 20);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k)
  {
    double p[3];
    out->GetPoint(k, p);
    EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 2.0, 1e-12);
  }
}

TEST(NURBSInput, ChordalToleranceIsMetAndReported)
{
  vtkNew<vtkParametricNURBSSurface> torus;
  torus->SetToTorus(1.0, 0.3);
  for (double tolerance : { 1e-2, 1e-3 })
  {
    vtkNew<vtkTrimmedSurfaceTriangulator> f;
    f->SetParametricFunction(torus);
    f->SetChordalTolerance(tolerance);
    f->GenerateChordalDeviationOn();
    f->Update();
    vtkPolyData* out = f->GetOutput();
    vtkDataArray* deviation = out->GetCellData()->GetArray("ChordalDeviation");
    ASSERT_NE(deviation, nullptr);
    ASSERT_EQ(deviation->GetNumberOfTuples(), out->GetNumberOfCells());
    EXPECT_LE(deviation->GetRange()[1], tolerance);
    EXPECT_GT(deviation->GetRange()[1], 0.25 * tolerance); // not wastefully fine
    vtkDataArray* resolution = out->GetFieldData()->GetArray("LatticeResolution");
    ASSERT_NE(resolution, nullptr);
    EXPECT_EQ(resolution->GetComponent(0, 0), f->GetResolutionUsed()[0]);
    EXPECT_EQ(resolution->GetComponent(1, 0), f->GetResolutionUsed()[1]);
    EXPECT_EQ(out->GetNumberOfCells(), 2 * f->GetResolutionUsed()[0] * f->GetResolutionUsed()[1]);
  }
}

TEST(NURBSInput, CappedResolutionWarns)
{
  vtkNew<vtkParametricNURBSSurface> torus;
  torus->SetToTorus(1.0, 0.3);
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  Messages m;
  m.Watch(f);
  f->SetParametricFunction(torus);
  f->SetChordalTolerance(1e-9);
  f->SetMaximumResolution(50);
  f->Update();
  EXPECT_EQ(m.Errors, 0);
  EXPECT_NE(m.All.find("needs more than MaximumResolution"), std::string::npos) << m.All;
  EXPECT_LE(f->GetResolutionUsed()[0], 50);
}

TEST(NURBSInput, InvalidSurfaceIsAnError)
{
  vtkNew<vtkParametricNURBSSurface> bad;
  const double knots[] = { 0, 0, 1, 1 }; // degree 3 needs 8 knots for 4 points
  bad->SetNumberOfControlPoints(4, 4);
  bad->SetKnotsU(4, knots);
  EXPECT_STRNE(bad->GetErrorMessage(), "");
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  Messages m;
  m.Watch(f);
  f->SetParametricFunction(bad);
  f->Update();
  EXPECT_GE(m.Errors, 1);
  EXPECT_NE(m.All.find("NURBS surface is invalid"), std::string::npos) << m.All;
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
}

TEST(NURBSInput, NetLayoutNotMatchingTheKnotsIsAnError)
{
  // Knots for a 6 x 4 net, a 4 x 6 net: the right number of points, the wrong layout.
  vtkNew<vtkParametricNURBSSurface> bad;
  const double ku[] = { 0, 0, 0, 0, 0.33, 0.66, 1, 1, 1, 1 }, kv[] = { 0, 0, 0, 0, 1, 1, 1, 1 };
  bad->SetKnotsU(10, ku);
  bad->SetKnotsV(8, kv);
  bad->SetNumberOfControlPoints(4, 6);
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  Messages m;
  m.Watch(f);
  f->SetParametricFunction(bad);
  f->Update();
  EXPECT_NE(m.All.find("need a 6 x 4 control net, not 4 x 6"), std::string::npos) << m.All;
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
}

TEST(NURBSInput, TrimmedNurbsFileMeshesItsRegion)
{
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(LT_DATA_DIR "/bent-plate.vtm");
  reader->Update();
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  Messages m;
  m.Watch(f);
  f->SetInputConnection(reader->GetOutputPort());
  f->SetChordalTolerance(1e-4);
  f->GenerateParametricCoordinatesOn();
  f->Update();
  EXPECT_EQ(m.Errors, 0) << m.All;
  vtkPolyData* out = f->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 1000);
  // The region in (u,v): the rounded rectangle [0.05, 0.95]^2 with corner radius 0.15, minus
  // the circle of radius 0.16 and the star (shoelace of its 10 points). The sampled curves are
  // inscribed polygons, which changes the area by about the sampling error times the length.
  const double rounded = 0.9 * 0.9 - (4 - M_PI) * 0.15 * 0.15;
  double star = 0.0;
  for (int k = 0; k < 10; ++k)
  {
    auto at = [](int i)
    {
      const double r = i % 2 == 0 ? 0.1 : 0.045, a = M_PI / 2 + M_PI * i / 5;
      return std::array<double, 2>{ 0.27 + r * std::cos(a), 0.3 + r * std::sin(a) };
    };
    const auto p = at(k), q = at((k + 1) % 10);
    star += 0.5 * (p[0] * q[1] - q[0] * p[1]);
  }
  const double expected = rounded - M_PI * 0.16 * 0.16 - star;
  EXPECT_NEAR(UvArea(out), expected, 2e-4);
}

TEST(NURBSInput, BadFileBlocksAreErrors)
{
  struct Case
  {
    const char* Block;
    vtkSmartPointer<vtkDataObject> Data;
    const char* Message;
  };
  vtkNew<vtkStructuredGrid> noKnots;
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < 9; ++k)
    pts->InsertNextPoint(k % 3, k / 3, 0);
  noKnots->SetDimensions(3, 3, 1);
  noKnots->SetPoints(pts);
  const Case cases[] = {
    { "Surface", vtkSmartPointer<vtkPolyData>::New(), "block Surface must be a vtkStructuredGrid" },
    { "Surface", noKnots.Get(), "KnotsU, KnotsV and Degrees" },
    { "Trims", vtkSmartPointer<vtkStructuredGrid>::New(), "block Trims must be a vtkPolyData" },
    { "TrimCurves", vtkSmartPointer<vtkPolyData>::New(), "block TrimCurves must be a multiblock" },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, c.Data);
    blocks->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), c.Block);
    vtkNew<vtkParametricNURBSSurface> fallback;
    vtkNew<vtkTrimmedSurfaceTriangulator> f;
    Messages m;
    m.Watch(f);
    m.Watch(f->GetExecutive());
    f->SetParametricFunction(fallback);
    f->SetInputData(blocks);
    f->Update();
    EXPECT_GE(m.Errors, 1) << c.Message;
    EXPECT_NE(m.All.find(c.Message), std::string::npos) << m.All;
    EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
  }
}

TEST(NURBSInput, PresetIsForgottenWhenTheDefinitionChanges)
{
  vtkNew<vtkParametricNURBSSurface> s;
  EXPECT_EQ(s->GetPreset(), 0); // the bicubic patch
  s->SetPreset(2);
  EXPECT_EQ(s->GetPreset(), 2);
  s->SetToSphere(3.0);
  EXPECT_EQ(s->GetPreset(), -1);
  s->SetPreset(9);
  EXPECT_EQ(s->GetPreset(), 4); // clamped
  double p[4];
  s->GetControlPoint(0, 0, p);
  s->SetControlPoint(0, 0, p[0], p[1], p[2] + 0.1, p[3]);
  EXPECT_EQ(s->GetPreset(), -1);
  s->SetPreset(1);
  s->SetDegreeU(s->GetDegreeU()); // no change: still the preset
  EXPECT_EQ(s->GetPreset(), 1);
  s->SetDegreeU(s->GetDegreeU() + 1);
  EXPECT_EQ(s->GetPreset(), -1);
}
