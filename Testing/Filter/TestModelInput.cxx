// B-rep models through the VTK layer, without OCCT: the model format both ways (ModelBlocks),
// written and read as .vtm, meshed by the triangulator into one closed mesh with FaceId,
// feature edges and colours; bad model blocks are errors.
#include "ModelBlocks.h"
#include "ModelShapes.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "SortedTriangles.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStructuredGrid.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLMultiBlockDataWriter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
struct Messages
{
  std::string Errors;
  std::string Warnings;
  static void Callback(vtkObject*, unsigned long event, void* self, void* data)
  {
    auto* m = static_cast<Messages*>(self);
    (event == vtkCommand::ErrorEvent ? m->Errors : m->Warnings) += static_cast<const char*>(data);
  }
  void Watch(vtkObject* o)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&Messages::Callback);
    cb->SetClientData(this);
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

// Edges of the triangles used once and more than twice, over points merged by position.
std::pair<int, int> OpenEdges(vtkPolyData* mesh)
{
  std::map<std::array<double, 3>, vtkIdType> byPosition;
  std::vector<vtkIdType> merged(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    mesh->GetPoint(p, x.data());
    merged[static_cast<std::size_t>(p)] =
      byPosition.emplace(x, static_cast<vtkIdType>(byPosition.size())).first->second;
  }
  std::map<std::pair<vtkIdType, vtkIdType>, int> sides;
  vtkIdType n;
  const vtkIdType* ids;
  auto polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = merged[static_cast<std::size_t>(ids[k])];
      const vtkIdType b = merged[static_cast<std::size_t>(ids[(k + 1) % n])];
      ++sides[{ std::min(a, b), std::max(a, b) }];
    }
  int boundary = 0, nonManifold = 0;
  for (const auto& s : sides)
  {
    boundary += s.second == 1;
    nonManifold += s.second > 2;
  }
  return { boundary, nonManifold };
}

vtkSmartPointer<vtkMultiBlockDataSet> Blocks(const lattice::Model& model);

// The model written to a .vtm file (in the test's temporary folder) and read back; null when
// the file could not be written.
vtkSmartPointer<vtkMultiBlockDataSet> ThroughVtm(const lattice::Model& model, const char* name)
{
  const std::string path = testing::TempDir() + name;
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  writer->SetInputData(Blocks(model));
  writer->SetFileName(path.c_str());
  if (!writer->Write())
    return nullptr;
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> read =
    vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  std::remove(path.c_str());
  return read;
}

vtkSmartPointer<vtkMultiBlockDataSet> Blocks(const lattice::Model& model)
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  lattice::input::ModelToBlocks(model, blocks);
  return blocks;
}
vtkDataObject* Named(vtkMultiBlockDataSet* parent, const char* name)
{
  for (unsigned int k = 0; k < parent->GetNumberOfBlocks(); ++k)
    if (parent->HasMetaData(k) &&
      std::string(parent->GetMetaData(k)->Get(vtkCompositeDataSet::NAME())) == name)
      return parent->GetBlock(k);
  return nullptr;
}

} // namespace

TEST(ModelInput, FormatRoundTripsThroughVtm)
{
  lattice::Model box = test_models::Box(1.0, 2.0, 3.0);
  box.Faces[2].Name = "front";
  box.Faces[2].HasColor = true;
  box.Faces[2].Color = { { 1.0, 0.5, 0.0 } };
  box.HealingFixes = 3;
  box.Faces[1].Reversed = true;
  const vtkSmartPointer<vtkMultiBlockDataSet> read = ThroughVtm(box, "lt-box-model.vtm");
  ASSERT_TRUE(lattice::input::IsModel(read));
  lattice::Model back;
  std::string error;
  ASSERT_TRUE(lattice::input::ModelFromBlocks(read, back, error)) << error;
  EXPECT_EQ(back.HealingFixes, 3);
  ASSERT_EQ(back.Vertices.size(), box.Vertices.size());
  EXPECT_EQ(back.Vertices, box.Vertices);
  ASSERT_EQ(back.Edges.size(), box.Edges.size());
  for (std::size_t e = 0; e < box.Edges.size(); ++e)
  {
    EXPECT_EQ(back.Edges[e].StartVertex, box.Edges[e].StartVertex);
    EXPECT_EQ(back.Edges[e].EndVertex, box.Edges[e].EndVertex);
    EXPECT_EQ(back.Edges[e].T0, box.Edges[e].T0);
    EXPECT_EQ(back.Edges[e].T1, box.Edges[e].T1);
  }
  ASSERT_EQ(back.Faces.size(), box.Faces.size());
  for (std::size_t f = 0; f < box.Faces.size(); ++f)
  {
    const lattice::ModelFace& a = box.Faces[f];
    const lattice::ModelFace& b = back.Faces[f];
    EXPECT_EQ(b.Id, a.Id);
    EXPECT_EQ(b.Reversed, a.Reversed);
    EXPECT_EQ(b.Name, a.Name);
    EXPECT_EQ(b.HasColor, a.HasColor);
    EXPECT_EQ(b.Color, a.Color);
    EXPECT_EQ(b.SurfaceType, a.SurfaceType);
    EXPECT_EQ(b.Surface.Points, a.Surface.Points);
    EXPECT_EQ(b.Surface.U.Knots, a.Surface.U.Knots);
    ASSERT_EQ(b.Loops.size(), a.Loops.size());
    for (std::size_t l = 0; l < a.Loops.size(); ++l)
    {
      ASSERT_EQ(b.Loops[l].Uses.size(), a.Loops[l].Uses.size());
      for (std::size_t u = 0; u < a.Loops[l].Uses.size(); ++u)
      {
        EXPECT_EQ(b.Loops[l].Uses[u].Edge, a.Loops[l].Uses[u].Edge);
        EXPECT_EQ(b.Loops[l].Uses[u].Reversed, a.Loops[l].Uses[u].Reversed);
        EXPECT_EQ(b.Loops[l].Uses[u].Curve.Basis.Knots, a.Loops[l].Uses[u].Curve.Basis.Knots);
      }
    }
  }
}

// Format 2: an analytic face (a torus here, every field set) round-trips bitwise; a file of a
// later version is refused with the version named.
TEST(ModelInput, AnalyticFacesRoundTripAndVersionsAreChecked)
{
  lattice::Model box = test_models::Box(1.0, 1.0, 1.0);
  lattice::AnalyticSurfaceData& a = box.Faces[3].Analytic;
  a.Type = lattice::AnalyticSurfaceData::Kind::Torus;
  a.Origin = { { 0.1, 0.2, 0.3 } };
  a.XAxis = { { 0.0, 1.0, 0.0 } };
  a.YAxis = { { 0.0, 0.0, 1.0 } };
  a.ZAxis = { { 1.0, 0.0, 0.0 } };
  a.Radius = 2.5;
  a.MinorRadius = 0.75;
  a.SemiAngle = 0.125;
  a.Range = { -0.5, 1.5, 0.25, 3.0 };
  const vtkSmartPointer<vtkMultiBlockDataSet> read = ThroughVtm(box, "lt-analytic-model.vtm");
  ASSERT_TRUE(read);
  lattice::Model back;
  std::string error;
  ASSERT_TRUE(lattice::input::ModelFromBlocks(read, back, error)) << error;
  ASSERT_EQ(back.Faces.size(), box.Faces.size());
  const lattice::AnalyticSurfaceData& b = back.Faces[3].Analytic;
  EXPECT_EQ(b.Type, a.Type);
  EXPECT_EQ(b.Origin, a.Origin);
  EXPECT_EQ(b.XAxis, a.XAxis);
  EXPECT_EQ(b.YAxis, a.YAxis);
  EXPECT_EQ(b.ZAxis, a.ZAxis);
  EXPECT_EQ(b.Radius, a.Radius);
  EXPECT_EQ(b.MinorRadius, a.MinorRadius);
  EXPECT_EQ(b.SemiAngle, a.SemiAngle);
  EXPECT_EQ(b.Range.u0, a.Range.u0);
  EXPECT_EQ(b.Range.u1, a.Range.u1);
  EXPECT_EQ(b.Range.v0, a.Range.v0);
  EXPECT_EQ(b.Range.v1, a.Range.v1);
  for (std::size_t f = 0; f < box.Faces.size(); ++f)
    if (f != 3)
    {
      EXPECT_EQ(back.Faces[f].Analytic.Type, lattice::AnalyticSurfaceData::Kind::None);
      EXPECT_EQ(back.Faces[f].Surface.Points, box.Faces[f].Surface.Points);
    }

  auto later = Blocks(box);
  vtkIntArray::SafeDownCast(later->GetFieldData()->GetArray("LatticeModel"))->SetValue(0, 99);
  EXPECT_FALSE(lattice::input::ModelFromBlocks(later, back, error));
  EXPECT_NE(error.find("version 99"), std::string::npos) << error;
  // Version 1 (no analytic faces) still reads.
  auto first = Blocks(test_models::Box(1.0, 1.0, 1.0));
  vtkIntArray::SafeDownCast(first->GetFieldData()->GetArray("LatticeModel"))->SetValue(0, 1);
  EXPECT_TRUE(lattice::input::ModelFromBlocks(first, back, error)) << error;

  // An analytic face's Surface block is one point: written as polydata, read whatever the
  // dataset (files written before hold a one-point structured grid); a NURBS face needs its
  // control net as a structured grid.
  auto blocks = Blocks(box);
  auto* faces = vtkMultiBlockDataSet::SafeDownCast(Named(blocks, "Faces"));
  ASSERT_NE(faces, nullptr);
  auto* analyticFace = vtkMultiBlockDataSet::SafeDownCast(faces->GetBlock(3));
  EXPECT_NE(vtkPolyData::SafeDownCast(analyticFace->GetBlock(0)), nullptr);
  vtkNew<vtkStructuredGrid> onePoint;
  onePoint->SetDimensions(1, 1, 1);
  vtkNew<vtkPoints> origin;
  origin->InsertNextPoint(a.Origin.data());
  onePoint->SetPoints(origin);
  analyticFace->SetBlock(0, onePoint);
  ASSERT_TRUE(lattice::input::ModelFromBlocks(blocks, back, error)) << error;
  EXPECT_EQ(back.Faces[3].Analytic.Radius, a.Radius);
  auto* nurbsFace = vtkMultiBlockDataSet::SafeDownCast(faces->GetBlock(0));
  nurbsFace->SetBlock(0, vtkSmartPointer<vtkPolyData>::New());
  EXPECT_FALSE(lattice::input::ModelFromBlocks(blocks, back, error));
  EXPECT_NE(error.find("face 1: its Surface block is not a vtkStructuredGrid"), std::string::npos)
    << error;
}

TEST(ModelInput, TriangulatorMeshesAClosedModel)
{
  lattice::Model box = test_models::Box(1.0, 2.0, 3.0);
  box.Faces[4].HasColor = true;
  box.Faces[4].Color = { { 1.0, 0.0, 0.0 } };
  for (int shared : { 1, 0 })
  {
    vtkNew<vtkTrimmedSurfaceTriangulator> t;
    Messages m;
    m.Watch(t);
    t->SetInputData(Blocks(box));
    t->SetMaximumEdgeLength(0.4);
    t->SetSharedPoints(shared);
    t->GenerateFeatureEdgesOn();
    t->Update();
    EXPECT_TRUE(m.Errors.empty()) << m.Errors;
    vtkPolyData* mesh = t->GetOutput();
    EXPECT_EQ(t->GetNumberOfFaces(), 6);
    EXPECT_EQ(t->GetNumberOfFacesMeshed(), 6);
    EXPECT_EQ(t->GetNumberOfBoundaryEdges(), 0);
    EXPECT_EQ(t->GetNumberOfNonManifoldEdges(), 0);
    EXPECT_EQ(OpenEdges(mesh), std::make_pair(0, 0)) << "shared " << shared;
    // Feature edges first (12 lines), then the triangles; every cell array covers both.
    EXPECT_EQ(mesh->GetNumberOfLines(), 12);
    vtkDataArray* faceId = mesh->GetCellData()->GetArray("FaceId");
    vtkDataArray* edgeId = mesh->GetCellData()->GetArray("EdgeId");
    vtkDataArray* color = mesh->GetCellData()->GetArray("FaceColor");
    ASSERT_TRUE(faceId && edgeId && color);
    EXPECT_EQ(faceId->GetNumberOfTuples(), mesh->GetNumberOfCells());
    EXPECT_EQ(color->GetNumberOfComponents(), 3);
    std::set<int> faces, edges;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      const bool line = c < mesh->GetNumberOfLines();
      EXPECT_EQ(line, faceId->GetTuple1(c) == 0) << c;
      EXPECT_EQ(line, edgeId->GetTuple1(c) != 0) << c;
      (line ? edges : faces)
        .insert(static_cast<int>(line ? edgeId->GetTuple1(c) : faceId->GetTuple1(c)));
      if (!line && faceId->GetTuple1(c) == 5)
      {
        EXPECT_EQ(color->GetComponent(c, 0), 255.0);
        EXPECT_EQ(color->GetComponent(c, 1), 0.0);
      }
    }
    EXPECT_EQ(faces, (std::set<int>{ 1, 2, 3, 4, 5, 6 }));
    EXPECT_EQ(edges.size(), 12u);
    EXPECT_TRUE(mesh->GetPointData()->GetNormals() != nullptr);
    ASSERT_TRUE(mesh->GetFieldData()->GetArray("FaceLatticeResolution"));
    EXPECT_EQ(mesh->GetFieldData()->GetArray("FaceLatticeResolution")->GetNumberOfTuples(), 6);
  }
}

TEST(ModelInput, RelativeToleranceIsOfTheDiagonal)
{
  vtkNew<vtkTrimmedSurfaceTriangulator> t;
  t->SetInputData(Blocks(test_models::Sphere(2.0, false)));
  t->SetRelativeTolerance(1e-3);
  t->GenerateChordalDeviationOn();
  t->Update();
  // The sphere's box has diagonal 4 sqrt(3); its boundary (a meridian) alone would give
  // sqrt(20). The box is sampled, so from below, within a few per cent.
  const double exact = 1e-3 * 4.0 * std::sqrt(3.0);
  EXPECT_LE(t->GetToleranceUsed(), exact * (1 + 1e-12));
  EXPECT_GE(t->GetToleranceUsed(), 0.95 * exact);
  EXPECT_GT(t->GetMeasuredDeviation()[0], 0.0);
  EXPECT_LE(t->GetMeasuredDeviation()[0], t->GetToleranceUsed());
  EXPECT_EQ(t->GetNumberOfBoundaryEdges(), 0);
}

TEST(ModelInput, BadModelsAreErrors)
{
  auto blocks = Blocks(test_models::Box(1.0, 1.0, 1.0));
  blocks->SetBlock(2, nullptr); // no Faces
  vtkNew<vtkTrimmedSurfaceTriangulator> t;
  Messages m;
  m.Watch(t);
  t->SetInputData(blocks);
  t->Update();
  EXPECT_NE(m.Errors.find("Bad model input"), std::string::npos) << m.Errors;
  EXPECT_EQ(t->GetOutput()->GetNumberOfCells(), 0);

  // A face refers to an edge that does not exist: left out, named; the rest is meshed.
  lattice::Model box = test_models::Box(1.0, 1.0, 1.0);
  box.Faces[0].Name = "base";
  box.Faces[0].Loops[0].Uses[0].Edge = 40;
  vtkNew<vtkTrimmedSurfaceTriangulator> t2;
  Messages m2;
  m2.Watch(t2);
  t2->SetInputData(Blocks(box));
  t2->Update();
  EXPECT_TRUE(m2.Errors.empty()) << m2.Errors;
  EXPECT_NE(m2.Warnings.find("face 1 (base) is left out"), std::string::npos) << m2.Warnings;
  EXPECT_EQ(t2->GetNumberOfFacesMeshed(), 5);
  EXPECT_GT(t2->GetOutput()->GetNumberOfPolys(), 0);
}

// A model's pieces are shares of its faces, each whole: together they are the serial mesh,
// triangle for triangle with bitwise-equal points; more pieces than faces leave some empty.
TEST(ModelInput, PiecesAreSharesOfTheFaces)
{
  const lattice::Model box = test_models::Box(1.0, 2.0, 3.0);
  vtkNew<vtkTrimmedSurfaceTriangulator> serial;
  serial->SetInputData(Blocks(box));
  serial->SetMaximumEdgeLength(0.4);
  serial->Update();
  const auto expected = test_meshes::SortedTriangles(serial->GetOutput());
  ASSERT_GT(expected.size(), 100u);
  for (const int pieces : { 2, 4, 9 })
  {
    std::vector<test_meshes::PointTriangle> together;
    int empty = 0;
    for (int piece = 0; piece < pieces; ++piece)
    {
      vtkNew<vtkTrimmedSurfaceTriangulator> t;
      Messages m;
      m.Watch(t);
      t->SetInputData(Blocks(box));
      t->SetMaximumEdgeLength(0.4);
      t->UpdatePiece(piece, pieces, 0);
      EXPECT_TRUE(m.Errors.empty()) << m.Errors;
      const auto mine = test_meshes::SortedTriangles(t->GetOutput());
      empty += mine.empty() ? 1 : 0;
      together.insert(together.end(), mine.begin(), mine.end());
    }
    std::sort(together.begin(), together.end());
    EXPECT_TRUE(together == expected)
      << pieces << " pieces: " << together.size() << " triangles, serial " << expected.size();
    EXPECT_EQ(empty, std::max(0, pieces - 6));
  }
}
