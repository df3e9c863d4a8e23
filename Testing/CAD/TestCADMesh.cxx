// CAD models meshed (LoadShape, ShapeToModel, MeshModel): edges carry only the points the
// tolerance and the faces' lattices need, and faces get no more lattice lines than the
// tolerance needs, checked against closed-form counts.
#include "CADShape.h"
#include "MeshModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>

namespace
{

lattice::Model ReadModel(const std::string& name)
{
  lattice::cad::LoadedShape shape;
  std::string error;
  const std::string path = (std::filesystem::path(LT_CAD_GENERATED_DIR) / name).string();
  EXPECT_TRUE(lattice::cad::LoadShape(path, lattice::cad::LoadOptions(), shape, error)) << error;
  lattice::Model model;
  lattice::Diagnostics diagnostics;
  EXPECT_TRUE(lattice::cad::ShapeToModel(shape, model, diagnostics));
  return model;
}

} // namespace

// A cylinder (radius 1, height 2) and its two caps. The cylinder needs as many columns as
// the sagitta r (1 - cos(pi / n)) <= tolerance asks, and one row; each circle carries those
// columns' crossings and nothing more (its own samples would be finer where the caps' (u,v)
// circle was cut by chords), so without refinement the cylinder is 2 n triangles and each cap
// n - 2. Closed, within the tolerance, at both tolerances.
TEST(CADMesh, CirclesBetweenACylinderAndItsCapsCarryTheCylindersCrossingsOnly)
{
  const lattice::Model model = ReadModel("cylinder.brep");
  ASSERT_EQ(model.Faces.size(), 3u);
  for (double relative : { 1e-3, 1e-4 })
  {
    lattice::ModelMeshOptions options;
    options.RelativeTolerance = relative;
    options.SharedPoints = true;
    options.FeatureEdges = true;
    options.Face.CutCellMinimumAngle = 0.0;
    options.Face.ChordalDeviation = true;
    lattice::ModelMesh mesh;
    lattice::ModelReport report;
    ASSERT_TRUE(lattice::MeshModel(model, options, mesh, report));
    EXPECT_EQ(report.BoundaryEdges, 0u);
    EXPECT_EQ(report.NonManifoldEdges, 0u);
    const double tolerance = report.Tolerance;
    EXPECT_LE(report.Deviation.Max, tolerance);
    int n = 0;
    for (int k = 3; k < 100000 && n == 0; ++k)
      if (1.0 - std::cos(M_PI / k) <= tolerance)
        n = k;
    std::size_t cylinder = 0;
    for (std::size_t f = 0; f < model.Faces.size(); ++f)
    {
      const bool curved =
        model.Faces[f].Analytic.Type == lattice::AnalyticSurfaceData::Kind::Cylinder;
      const lattice::FaceMeshReport& r = report.Faces[f];
      if (curved)
      {
        cylinder = f;
        EXPECT_EQ(r.NU, n) << "at " << relative;
        EXPECT_EQ(r.NV, 1);
        EXPECT_EQ(r.Triangles, 2u * static_cast<std::size_t>(n));
      }
      else
      {
        EXPECT_EQ(r.Triangles, static_cast<std::size_t>(n - 2)) << "cap at " << relative;
      }
    }
    EXPECT_EQ(model.Faces[cylinder].Analytic.Type, lattice::AnalyticSurfaceData::Kind::Cylinder);
    // The circles (the B-rep edges at z = 0 and z = 2) each carry n points.
    int circles = 0;
    for (const auto& line : mesh.EdgeLines)
    {
      std::set<std::tuple<double, double, double>> points;
      for (std::int64_t p : line)
      {
        const double* x = &mesh.Points[3 * static_cast<std::size_t>(p)];
        points.emplace(x[0], x[1], x[2]);
      }
      const double* first = &mesh.Points[3 * static_cast<std::size_t>(line.front())];
      const double* last = &mesh.Points[3 * static_cast<std::size_t>(line.back())];
      if (line.size() > 2 && first[2] == last[2])
      {
        ++circles;
        EXPECT_EQ(points.size(), static_cast<std::size_t>(n)) << "at " << relative;
      }
    }
    EXPECT_EQ(circles, 2);
  }
}

// A tube whose wall (0.02) is thinner than the sagitta of its circles' chords at R = 1e-2:
// where the samples the crossings make unneeded would let the two circles' polygons cross,
// the edges keep them; with a wall of 0.002 even the edges' own samples would cross, and the
// edges get denser. Closed and within the tolerance in every setting, no face meshed under the
// even-odd rule; at R = 1e-3 the chords are shallow enough to drop the samples.
TEST(CADMesh, ThinWallsKeepTheirLoopsApart)
{
  for (const char* name : { "thin-tube.brep", "thinner-tube.brep" })
  {
    const lattice::Model model = ReadModel(name);
    ASSERT_EQ(model.Faces.size(), 4u);
    for (double relative : { 1e-2, 1e-3 })
      for (double angle : { 0.0, 20.0 })
      {
        lattice::ModelMeshOptions options;
        options.RelativeTolerance = relative;
        options.SharedPoints = true;
        options.Face.CutCellMinimumAngle = angle;
        options.Face.ChordalDeviation = true;
        lattice::ModelMesh mesh;
        lattice::ModelReport report;
        ASSERT_TRUE(lattice::MeshModel(model, options, mesh, report));
        EXPECT_EQ(report.FacesMeshed, 4u);
        EXPECT_EQ(report.BoundaryEdges, 0u) << "at " << relative << ", " << angle;
        EXPECT_EQ(report.NonManifoldEdges, 0u);
        EXPECT_LE(report.Deviation.Max, report.Tolerance);
        for (const std::string& w : report.Messages.Warnings)
          EXPECT_EQ(w.find("cross"), std::string::npos) << w;
        for (const lattice::FaceMeshReport& f : report.Faces)
          EXPECT_EQ(f.UnsharedBoundaryPoints, 0u) << "face " << f.Id;
        // The sagitta of the coarse lattice's chords is over the wall's thickness (else the
        // case tests nothing).
        const int columns = report.Faces[0].NU > 1 ? report.Faces[0].NU : report.Faces[1].NU;
        if (relative == 1e-2)
        {
          EXPECT_GT(1.6 * (1.0 - std::cos(M_PI / columns)), 0.02);
        }
      }
  }
}
