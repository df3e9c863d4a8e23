// The model pipeline (MeshModel): faces that share edges share their points, so closed solids
// give closed meshes; seams close, poles collapse to one point; reversed faces face outwards;
// bad faces are left out with a warning naming them.
#include "MeshModel.h"
#include "ModelShapes.h"
#include "NurbsShapes.h"
#include "Parallel.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

using lattice::Model;
using lattice::ModelMesh;
using lattice::ModelMeshOptions;
using lattice::ModelReport;

namespace
{
using test_models::Box;
using test_models::Sphere;

struct Measures
{
  double Area = 0.0;
  double Volume = 0.0; // signed, divergence theorem: positive when triangles face outwards
  double MinArea = 1e300;
  std::size_t OpenEdgesByPosition = 0; // after merging bitwise-equal positions
};

Measures Measure(const ModelMesh& mesh)
{
  Measures m;
  std::map<std::tuple<double, double, double>, std::int64_t> byPosition;
  std::vector<std::int64_t> merged(mesh.NumberOfPoints());
  for (std::size_t p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const auto key =
      std::make_tuple(mesh.Points[3 * p], mesh.Points[3 * p + 1], mesh.Points[3 * p + 2]);
    merged[p] = byPosition.emplace(key, static_cast<std::int64_t>(byPosition.size())).first->second;
  }
  std::map<std::pair<std::int64_t, std::int64_t>, int> sides;
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const double* a = &mesh.Points[3 * static_cast<std::size_t>(mesh.Triangles[3 * t])];
    const double* b = &mesh.Points[3 * static_cast<std::size_t>(mesh.Triangles[3 * t + 1])];
    const double* c = &mesh.Points[3 * static_cast<std::size_t>(mesh.Triangles[3 * t + 2])];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    m.Area += area;
    m.MinArea = std::min(m.MinArea, area);
    m.Volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                  a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t x = merged[static_cast<std::size_t>(mesh.Triangles[3 * t + k])];
      const std::int64_t y = merged[static_cast<std::size_t>(mesh.Triangles[3 * t + (k + 1) % 3])];
      ++sides[{ std::min(x, y), std::max(x, y) }];
    }
  }
  for (const auto& s : sides)
    m.OpenEdgesByPosition += s.second != 2 ? 1 : 0;
  return m;
}

ModelMeshOptions Options(bool shared)
{
  ModelMeshOptions o;
  o.SharedPoints = shared;
  o.Face.ChordalDeviation = true;
  return o;
}

} // namespace

TEST(MeshModel, BoxIsClosedWithSharedPointsAndWithPerFacePoints)
{
  const Model box = Box(1.0, 2.0, 3.0);
  for (bool shared : { true, false })
  {
    ModelMeshOptions o = Options(shared);
    // Different lattices on faces that share an edge: each edge carries both faces' crossings.
    o.Face.MaximumEdgeLength = 0.37;
    ModelMesh mesh;
    ModelReport report;
    ASSERT_TRUE(lattice::MeshModel(box, o, mesh, report)) << report.Messages.Errors.front();
    EXPECT_TRUE(report.Messages.Warnings.empty());
    EXPECT_EQ(report.FacesMeshed, 6u);
    EXPECT_EQ(report.BoundaryEdges, 0u);
    EXPECT_EQ(report.NonManifoldEdges, 0u);
    const Measures m = Measure(mesh);
    EXPECT_EQ(m.OpenEdgesByPosition, 0u) << "positions of shared points must be bitwise equal";
    EXPECT_NEAR(m.Area, 2 * (1 * 2 + 2 * 3 + 1 * 3), 1e-12);
    EXPECT_NEAR(m.Volume, 6.0, 1e-12);
    EXPECT_LE(report.Deviation.MaxEdgeLength, 0.37 * (1 + 1e-9));
    for (const auto& f : report.Faces)
    {
      EXPECT_TRUE(f.Meshed);
      EXPECT_EQ(f.UnsharedBoundaryPoints, 0u) << "face " << f.Id;
    }
    // Faces of different sizes got different lattices (else the test would not test sharing).
    EXPECT_NE(report.Faces[0].NU * 1000 + report.Faces[0].NV,
      report.Faces[2].NU * 1000 + report.Faces[2].NV);
    // Shared: each edge point once; per face: once per face along it.
    static std::size_t sharedPoints = 0;
    if (shared)
    {
      sharedPoints = mesh.NumberOfPoints();
    }
    else
    {
      EXPECT_GT(mesh.NumberOfPoints(), sharedPoints);
    }
  }
}

// At a tolerance, a planar face needs no lattice line inside it and a straight edge no point
// between its ends: a box of any proportions keeps its 8 corners as its only edge points, each
// face one cell (refined cut cells; without refinement square cells stay). Closed and exact.
TEST(MeshModel, PlanarFacesAndStraightEdgesCarryNoExtraPoints)
{
  for (double thin : { 1.0, 0.03, 1e-3 })
    for (double angle : { 0.0, 20.0 })
    {
      const Model box = Box(1.0, 0.25, thin);
      ModelMeshOptions o = Options(true);
      o.RelativeTolerance = 1e-4;
      o.Face.CutCellMinimumAngle = angle;
      ModelMesh mesh;
      ModelReport report;
      ASSERT_TRUE(lattice::MeshModel(box, o, mesh, report));
      if (angle > 0.0)
      {
        for (const auto& f : report.Faces)
        {
          EXPECT_EQ(f.NU, 1) << "face " << f.Id << ", thickness " << thin;
          EXPECT_EQ(f.NV, 1) << "face " << f.Id << ", thickness " << thin;
        }
        EXPECT_EQ(report.EdgePoints, 8u) << "the corners only";
      }
      EXPECT_EQ(report.BoundaryEdges, 0u);
      EXPECT_EQ(report.NonManifoldEdges, 0u);
      const Measures m = Measure(mesh);
      EXPECT_NEAR(m.Volume, 0.25 * thin, 1e-12);
      EXPECT_GT(m.MinArea, 0.0);
    }
}

TEST(MeshModel, ReversedFacesGiveOutwardTrianglesAndNormals)
{
  ModelMeshOptions o = Options(false);
  o.Face.MaximumEdgeLength = 0.5;
  ModelMesh mesh;
  ModelReport report;
  ASSERT_TRUE(lattice::MeshModel(Box(1.0, 1.0, 1.0, true), o, mesh, report));
  const Measures m = Measure(mesh);
  EXPECT_NEAR(m.Volume, 1.0, 1e-12);
  // Every normal points away from the box's centre.
  for (std::size_t p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    double dot = 0.0;
    for (int c = 0; c < 3; ++c)
      dot += (mesh.Points[3 * p + c] - 0.5) * mesh.Normals[3 * p + c];
    EXPECT_GT(dot, 0.0);
  }
}

TEST(MeshModel, SphereSeamClosesAndPolesCollapse)
{
  const double r = 2.0;
  for (bool reversed : { false, true })
  {
    ModelMeshOptions o = Options(true);
    o.RelativeTolerance = 1e-3;
    ModelMesh mesh;
    ModelReport report;
    ASSERT_TRUE(lattice::MeshModel(Sphere(r, reversed), o, mesh, report));
    EXPECT_EQ(report.BoundaryEdges, 0u);
    EXPECT_EQ(report.NonManifoldEdges, 0u);
    EXPECT_EQ(report.Faces[0].UnsharedBoundaryPoints, 0u);
    const Measures m = Measure(mesh);
    EXPECT_EQ(m.OpenEdgesByPosition, 0u);
    EXPECT_GT(m.MinArea, 0.0) << "no zero-area triangle at the poles";
    const double pi = 3.14159265358979323846;
    EXPECT_NEAR(m.Area, 4 * pi * r * r, 4 * pi * r * r * 2 * report.Tolerance / r);
    // One orientation faces outwards, the other inwards: the flag flips the triangles.
    // A mesh within tolerance d of the surface encloses the volume to within area x d.
    EXPECT_NEAR(std::abs(m.Volume), 4.0 / 3.0 * pi * r * r * r, 4 * pi * r * r * report.Tolerance);
    EXPECT_LE(report.Deviation.Max, report.Tolerance);
    EXPECT_GT(report.Tolerance, 0.0);
    static double firstVolume = 0.0;
    if (!reversed)
      firstVolume = m.Volume;
    else
      EXPECT_NEAR(m.Volume, -firstVolume, 1e-9);
  }
}

TEST(MeshModel, SameMeshForAnyThreadCount)
{
  const Model box = Box(1.0, 2.0, 3.0);
  ModelMeshOptions o = Options(false);
  o.Face.MaximumEdgeLength = 0.3;
  ModelMesh serial, threaded;
  ModelReport r1, r2;
  ASSERT_TRUE(lattice::MeshModel(box, o, serial, r1));
  o.Face.ParallelFor = lattice::ThreadParallelFor(3);
  ASSERT_TRUE(lattice::MeshModel(box, o, threaded, r2));
  ASSERT_EQ(serial.Points.size(), threaded.Points.size());
  ASSERT_EQ(serial.Triangles.size(), threaded.Triangles.size());
  EXPECT_EQ(0,
    std::memcmp(
      serial.Points.data(), threaded.Points.data(), serial.Points.size() * sizeof(double)));
  EXPECT_EQ(0,
    std::memcmp(serial.Triangles.data(), threaded.Triangles.data(),
      serial.Triangles.size() * sizeof(std::int64_t)));
}

TEST(MeshModel, BadFaceIsLeftOutAndNamed)
{
  Model box = Box(1.0, 1.0, 1.0);
  box.Faces[3].Name = "lid";
  box.Faces[3].Surface.U.Knots = { 0, 1 }; // invalid knot vector
  ModelMeshOptions o = Options(true);
  ModelMesh mesh;
  ModelReport report;
  ASSERT_TRUE(lattice::MeshModel(box, o, mesh, report));
  EXPECT_EQ(report.FacesMeshed, 5u);
  ASSERT_FALSE(report.Messages.Warnings.empty());
  EXPECT_NE(report.Messages.Warnings.front().find("face 4 (lid)"), std::string::npos)
    << report.Messages.Warnings.front();
  EXPECT_GT(report.BoundaryEdges, 0u); // the hole where the face is missing
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
    EXPECT_NE(mesh.TriangleFaces[t], 3);

  // A model whose every face is bad is an error; so is an edge reference out of range.
  Model bad = Box(1.0, 1.0, 1.0);
  for (auto& f : bad.Faces)
    f.Loops[0].Uses[0].Edge = 99;
  EXPECT_FALSE(lattice::MeshModel(bad, o, mesh, report));
  EXPECT_EQ(mesh.NumberOfTriangles(), 0u);
  EXPECT_FALSE(report.Messages.Errors.empty());
  EXPECT_FALSE(lattice::MeshModel(Model(), o, mesh, report));

  // An edge with a vertex that does not exist: the faces along it are left out, named.
  Model wrongVertex = Box(1.0, 1.0, 1.0);
  wrongVertex.Edges[0].EndVertex = 99;
  ASSERT_TRUE(lattice::MeshModel(wrongVertex, o, mesh, report));
  EXPECT_EQ(report.FacesMeshed, 4u);
  ASSERT_FALSE(report.Messages.Warnings.empty());
  EXPECT_NE(report.Messages.Warnings.front().find("refers to a vertex that does not exist"),
    std::string::npos)
    << report.Messages.Warnings.front();
}

TEST(MeshModel, FeatureEdgesFollowTheEdges)
{
  ModelMeshOptions o = Options(false);
  o.FeatureEdges = true;
  o.Face.MaximumEdgeLength = 0.25;
  ModelMesh mesh;
  ModelReport report;
  ASSERT_TRUE(lattice::MeshModel(Box(1.0, 1.0, 1.0), o, mesh, report));
  ASSERT_EQ(mesh.EdgeLines.size(), 12u);
  for (const auto& line : mesh.EdgeLines)
  {
    double length = 0.0;
    for (std::size_t k = 0; k + 1 < line.size(); ++k)
    {
      const double* a = &mesh.Points[3 * static_cast<std::size_t>(line[k])];
      const double* b = &mesh.Points[3 * static_cast<std::size_t>(line[k + 1])];
      length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
    }
    EXPECT_NEAR(length, 1.0, 1e-12);
    EXPECT_GE(line.size(), 5u);
  }
}

TEST(MeshModel, PlacedCopiesAreMeshedOnceAndPlaced)
{
  // Two boxes: the second is the first turned a quarter about z and moved by (5, 0, 0),
  // marked as its placed copy (as the CAD reader marks a part placed twice in an assembly).
  const Model one = Box(1.0, 2.0, 3.0);
  const lattice::Placement turn{ { 0, -1, 0, 5, 1, 0, 0, 0, 0, 0, 1, 0 } };
  Model two = one;
  const int nv = static_cast<int>(one.Vertices.size());
  const int ne = static_cast<int>(one.Edges.size());
  for (const auto& v : one.Vertices)
    two.Vertices.push_back({ -v[1] + 5.0, v[0], v[2] });
  for (int e = 0; e < ne; ++e)
  {
    lattice::ModelEdge copy = one.Edges[static_cast<std::size_t>(e)];
    copy.StartVertex += nv;
    copy.EndVertex += nv;
    copy.Prototype = e + 1;
    two.Edges.push_back(copy);
  }
  for (const auto& f : one.Faces)
  {
    lattice::ModelFace copy = f;
    copy.Id = f.Id + static_cast<int>(one.Faces.size());
    copy.Prototype = f.Id;
    copy.Placement = turn;
    for (std::size_t k = 0; k + 2 < copy.Surface.Points.size(); k += 3)
    {
      const double x = copy.Surface.Points[k], y = copy.Surface.Points[k + 1];
      copy.Surface.Points[k] = -y + 5.0;
      copy.Surface.Points[k + 1] = x;
    }
    for (auto& loop : copy.Loops)
      for (auto& use : loop.Uses)
        use.Edge += ne;
    two.Faces.push_back(copy);
  }
  ModelMeshOptions o = Options(true);
  o.Face.MaximumEdgeLength = 0.45;
  ModelMesh mesh, single;
  ModelReport report, singleReport;
  ASSERT_TRUE(lattice::MeshModel(two, o, mesh, report));
  ASSERT_TRUE(lattice::MeshModel(one, o, single, singleReport));
  EXPECT_EQ(report.PlacedCopies, 6u);
  EXPECT_EQ(report.FacesMeshed, 12u);
  EXPECT_EQ(report.BoundaryEdges, 0u);
  EXPECT_EQ(report.NonManifoldEdges, 0u);
  EXPECT_EQ(mesh.NumberOfTriangles(), 2 * single.NumberOfTriangles());
  const Measures m = Measure(mesh);
  EXPECT_NEAR(m.Volume, 2 * 6.0, 1e-9);
  EXPECT_NEAR(m.Area, 2 * 22.0, 1e-9);
  // Without the marks the copy is meshed on its own, to the same mesh.
  for (auto& f : two.Faces)
    f.Prototype = 0;
  ModelMesh plain;
  ModelReport plainReport;
  ASSERT_TRUE(lattice::MeshModel(two, o, plain, plainReport));
  EXPECT_EQ(plainReport.PlacedCopies, 0u);
  EXPECT_EQ(plain.NumberOfTriangles(), mesh.NumberOfTriangles());
  EXPECT_EQ(plainReport.BoundaryEdges, 0u);
}

// With MinimumAngle, the report counts every face triangle once and the small ones not forced
// (face edges fixed); a sphere's curved faces stay closed and refined cut cells leave no more
// such slivers than ear clipping.
TEST(MeshModel, QualityReportCountsTheFacesTriangles)
{
  std::size_t notForced[2] = { 0, 0 };
  for (const double angle : { 0.0, 20.0 })
  {
    ModelMeshOptions o = Options(true);
    o.Face.MinimumAngle = true;
    o.Face.CutCellMinimumAngle = angle;
    o.RelativeTolerance = 1e-3;
    ModelMesh mesh;
    ModelReport report;
    ASSERT_TRUE(lattice::MeshModel(Sphere(1.0, false), o, mesh, report));
    ASSERT_TRUE(report.QualityMeasured);
    // Collapsed pole triangles are counted in the face's (u,v) mesh, not in the output.
    EXPECT_GE(report.Quality.Triangles, mesh.NumberOfTriangles());
    EXPECT_LE(report.Quality.SmallForced, report.Quality.Small);
    EXPECT_EQ(report.Quality.Angles.size(), report.Quality.Triangles);
    EXPECT_EQ(report.BoundaryEdges, 0u);
    notForced[angle > 0.0 ? 1 : 0] = report.Quality.SmallNotForced();
  }
  EXPECT_LE(notForced[1], notForced[0]);
}

// The unit cube with its faces as analytic planes in the same parameters (each bilinear face
// is O + u X + v Y over [0,1]^2): the same closed mesh as with its NURBS faces.
TEST(MeshModel, AnalyticFacesMeshAsTheirNurbsTwins)
{
  const Model nurbs = Box(1.0, 1.0, 1.0);
  Model analytic = nurbs;
  for (lattice::ModelFace& f : analytic.Faces)
  {
    const std::vector<double>& p = f.Surface.Points; // corners (0,0) (1,0) (0,1) (1,1)
    lattice::AnalyticSurfaceData& a = f.Analytic;
    a.Type = lattice::AnalyticSurfaceData::Kind::Plane;
    for (std::size_t k = 0; k < 3; ++k)
    {
      a.Origin[k] = p[k];
      a.XAxis[k] = p[3 + k] - p[k];
      a.YAxis[k] = p[6 + k] - p[k];
    }
    a.ZAxis = { a.XAxis[1] * a.YAxis[2] - a.XAxis[2] * a.YAxis[1],
      a.XAxis[2] * a.YAxis[0] - a.XAxis[0] * a.YAxis[2],
      a.XAxis[0] * a.YAxis[1] - a.XAxis[1] * a.YAxis[0] };
    a.Range = { 0.0, 1.0, 0.0, 1.0 };
    f.Surface = lattice::NurbsSurfaceData(); // not to be used
  }
  for (double edge : { 0.0, 0.3 })
  {
    ModelMeshOptions o = Options(true);
    o.Face.MaximumEdgeLength = edge;
    ModelMesh a, b;
    ModelReport ra, rb;
    ASSERT_TRUE(lattice::MeshModel(nurbs, o, a, ra));
    ASSERT_TRUE(lattice::MeshModel(analytic, o, b, rb)) << rb.Messages.Warnings.size();
    EXPECT_EQ(rb.FacesMeshed, 6u);
    ASSERT_EQ(a.NumberOfTriangles(), b.NumberOfTriangles()) << "edge length " << edge;
    ASSERT_EQ(a.NumberOfPoints(), b.NumberOfPoints());
    for (std::size_t k = 0; k < a.Points.size(); ++k)
      EXPECT_NEAR(a.Points[k], b.Points[k], 1e-12);
    const Measures m = Measure(b);
    EXPECT_EQ(m.OpenEdgesByPosition, 0u);
    EXPECT_NEAR(m.Area, 6.0, 1e-12);
    EXPECT_NEAR(m.Volume, 1.0, 1e-12);
  }
}

// A face whose tolerance needs more than MaximumResolution cells per direction keeps its work
// bounded: at most 4 sqrt(MaximumResolution) per direction, with a warning that says so.
TEST(MeshModel, FacesOutOfReachOfTheToleranceAreBounded)
{
  ModelMeshOptions o = Options(true);
  o.RelativeTolerance = 1e-9;
  o.Face.MaximumResolution = 400; // at most 80 cells per direction
  ModelMesh mesh;
  ModelReport report;
  ASSERT_TRUE(lattice::MeshModel(Sphere(1.0, false), o, mesh, report));
  ASSERT_EQ(report.Faces.size(), 1u);
  EXPECT_LE(report.Faces[0].NU, 80);
  EXPECT_LE(report.Faces[0].NV, 80);
  EXPECT_GE(std::max(report.Faces[0].NU, report.Faces[0].NV), 40);
  bool warned = false;
  for (const std::string& w : report.Messages.Warnings)
    warned = warned || w.find("capped at") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_EQ(Measure(mesh).OpenEdgesByPosition, 0u);
}

namespace
{

// A unit square with a lens cut out and the lens as a second face: two shallow parabolic
// arcs between (0.25, 0.25) and (0.75, 0.75), each `s` off the diagonal chord (so that no
// inner point of theirs is on the lens's (u,v) box), the lens bounded by them alone.
lattice::Model SquareWithLens(double s)
{
  using lattice::Vec2;
  lattice::Model m;
  const Vec2 a{ 0.25, 0.25 }, b{ 0.75, 0.75 };
  m.Vertices = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { a.u, a.v, 0 },
    { b.u, b.v, 0 } };
  for (int k = 0; k < 4; ++k)
  {
    lattice::ModelEdge e;
    e.StartVertex = k + 1;
    e.EndVertex = (k + 1) % 4 + 1;
    m.Edges.push_back(e);
  }
  lattice::ModelEdge lower, upper;
  lower.StartVertex = upper.EndVertex = 5;
  lower.EndVertex = upper.StartVertex = 6;
  m.Edges.push_back(lower); // 5: a -> b right of the chord
  m.Edges.push_back(upper); // 6: b -> a left of it
  auto arc = [](Vec2 from, Vec2 to, double off)
  {
    lattice::NurbsCurveData c;
    c.Basis.Degree = 2;
    c.Basis.Knots = { 0, 0, 0, 1, 1, 1 };
    const double k = 2 * off / std::sqrt(2.0); // 2 off along (-1, 1) / sqrt(2)
    c.Points = { from, { 0.5 * (from.u + to.u) - k, 0.5 * (from.v + to.v) + k }, to };
    return c;
  };
  const lattice::NurbsCurveData below = arc(a, b, -s), above = arc(b, a, s);
  lattice::ModelFace square, lens;
  square.Id = 1;
  lens.Id = 2;
  square.SurfaceType = lens.SurfaceType = "Plane";
  square.Surface.U.Degree = square.Surface.V.Degree = 1;
  square.Surface.U.Knots = square.Surface.V.Knots = { 0, 0, 1, 1 };
  square.Surface.Points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 };
  lens.Surface = square.Surface;
  const Vec2 corner[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  lattice::ModelLoop outer, hole, rim;
  for (int k = 0; k < 4; ++k)
    outer.Uses.push_back(
      { k + 1, false, test_models::Line2(corner[k], corner[(k + 1) % 4], 0, 1) });
  rim.Uses.push_back({ 5, false, below });
  rim.Uses.push_back({ 6, false, above });
  hole.Uses.push_back({ 6, true, above });
  hole.Uses.push_back({ 5, true, below });
  square.Loops = { outer, hole };
  lens.Loops = { rim };
  m.Faces = { square, lens };
  return m;
}

} // namespace

// A thin face between two arcs that each follow their chord within the tolerance: each arc
// keeps two inner points (the edges' own samples that the lattice crossings make unnecessary
// go, but never down to a line), so the lens is meshed and shares every point with the square.
TEST(MeshModel, AFaceBetweenTwoArcsKeepsItsArea)
{
  for (double r : { 2e-4, 0.05 })
  {
    const lattice::Model model = SquareWithLens(r);
    ModelMeshOptions o = Options(true);
    o.RelativeTolerance = 1e-3;
    ModelMesh mesh;
    ModelReport report;
    ASSERT_TRUE(lattice::MeshModel(model, o, mesh, report)) << report.Messages.Errors.front();
    EXPECT_TRUE(report.Messages.Warnings.empty())
      << "r " << r << ": " << report.Messages.Warnings.front();
    EXPECT_EQ(report.FacesMeshed, 2u) << "r " << r;
    ASSERT_EQ(report.Faces.size(), 2u);
    EXPECT_GE(report.Faces[1].Triangles, 2u) << "r " << r;
    for (const auto& f : report.Faces)
    {
      EXPECT_EQ(f.UnsharedBoundaryPoints, 0u) << "r " << r << " face " << f.Id;
      EXPECT_EQ(f.LostEdgePoints, 0u) << "r " << r << " face " << f.Id;
    }
    EXPECT_NEAR(Measure(mesh).Area, 1.0, 1e-12) << "r " << r;
    EXPECT_EQ(report.NonManifoldEdges, 0u);
  }
}
