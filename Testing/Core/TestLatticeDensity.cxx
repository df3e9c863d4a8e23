// Lattice density from accuracy: the chosen lattice meets the chordal tolerance (measured),
// is not wastefully fine (at most 2x the triangles of the coarsest lattice of the same cell
// aspect that meets it, found by bisection on the measured deviation), and the edge-length
// limit holds.
#include "AccuracySurfaces.h"
#include "AnalyticSurface.h"
#include "LatticeDensity.h"
#include "MeshMeasures.h"
#include "NurbsShapes.h"
#include "TriangulateDomain.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

using namespace lattice;

namespace
{

DeviationSummary Measure(const Surface& s, const Domain& d, int nu, int nv,
  const std::vector<Loop>& loops = {}, double snap = MeshOptions().NodeSnapFraction,
  bool toSurface = false)
{
  MeshOptions options;
  options.NodeSnapFraction = snap;
  options.Domain = d;
  options.NU = nu;
  options.NV = nv;
  PlanarMesh mesh;
  Diagnostics diagnostics;
  TriangulateDomain(options, loops, mesh, diagnostics);
  EXPECT_TRUE(diagnostics.Ok());
  return MeasureChordalDeviation(s, d, mesh, nullptr, lattice::ThreadParallelFor(0), toSurface);
}

// The smallest k such that the lattice (round(k * nu / nv), k) meets the tolerance, assuming
// the measured deviation falls as the lattice is refined (checked at the ends).
std::pair<int, int> CoarsestSufficient(
  const Surface& s, const Domain& d, int nu, int nv, double tolerance)
{
  auto lattice = [nu, nv](int k)
  { return std::make_pair(std::max(1, static_cast<int>(std::lround(double(k) * nu / nv))), k); };
  int lo = 1, hi = nv; // hi meets it
  if (Measure(s, d, lattice(lo).first, lattice(lo).second).Max <= tolerance)
    return lattice(lo);
  while (hi - lo > 1)
  {
    const int mid = (lo + hi) / 2;
    const auto l = lattice(mid);
    if (Measure(s, d, l.first, l.second).Max <= tolerance)
      hi = mid;
    else
      lo = mid;
  }
  return lattice(hi);
}

// `coarsestRatioChecked`: the largest relative tolerance at which the triangle ratio is held.
void CheckTolerances(const char* name, const Surface& s, const Domain& d, double size,
  double coarsestRatioChecked = 0.1)
{
  for (double relative : { 1e-1, 1e-2, 1e-3, 1e-4 })
  {
    const double tolerance = relative * size;
    DensityRequest request;
    request.ChordalTolerance = tolerance;
    request.NodeSnapFraction = 0.0; // untrimmed: no node moves
    request.Untrimmed = true;
    const auto t0 = std::chrono::steady_clock::now();
    const DensityChoice choice = ChooseDensity(s, d, request);
    const DeviationSummary measured = Measure(s, d, choice.NU, choice.NV);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(measured.Max, tolerance) << name << " at " << relative;
    EXPECT_LE(measured.Max, choice.DeviationBound * (1 + 1e-9)) << name << " bound";
    const auto coarsest = CoarsestSufficient(s, d, choice.NU, choice.NV, tolerance);
    const double ratio = double(choice.NU) * choice.NV / (double(coarsest.first) * coarsest.second);
    // Resolutions are integers: one more cell per direction than the coarsest also passes.
    const bool quantum = choice.NU <= coarsest.first + 1 && choice.NV <= coarsest.second + 1;
    EXPECT_TRUE(ratio <= 2.0 || quantum || relative > coarsestRatioChecked)
      << name << " at " << relative << ": " << choice.NU << "x" << choice.NV << " vs coarsest "
      << coarsest.first << "x" << coarsest.second;
    std::printf("| %s | %g | %d x %d | %zu | %d x %d | %.3g | %.3g | %.2f | %.3f s |%s\n", name,
      relative, choice.NU, choice.NV, measured.Triangles, coarsest.first, coarsest.second,
      measured.Max / size, choice.DeviationBound / size, ratio, seconds,
      choice.Guaranteed ? " guaranteed" : " sampled");
  }
}

}

TEST(LatticeDensity, AnalyticTorusMeetsEveryTolerance)
{
  const testsurfaces::Torus torus(1.0, 0.3);
  CheckTolerances("torus R=1 r=0.3", torus, torus.ParameterDomain(), 2.6);
}

TEST(LatticeDensity, AnalyticSphereMeetsEveryTolerance)
{
  const testsurfaces::Sphere sphere(1.0);
  CheckTolerances("sphere R=1", sphere, sphere.ParameterDomain(), 2.0);
}

TEST(LatticeDensity, SurfaceWithoutDerivativesUsesDifferences)
{
  const testsurfaces::Waves waves;
  // At 1e-1 of its size the tolerance is the waves' amplitude: 2 x 2 cells happen to meet it.
  CheckTolerances("waves (no derivatives)", waves, waves.ParameterDomain(), 2.0, 0.01);
}

// The table: NURBS torus and sphere (rational, sampled bounds), a free-form bicubic
// patch (polynomial, guaranteed control-net bounds) and a surface of revolution.
TEST(LatticeDensity, NurbsSurfacesMeetEveryTolerance)
{
  const NurbsSurface torus(NurbsTorus(1.0, 0.3));
  const NurbsSurface sphere(NurbsSphere(1.0));
  const NurbsSurface patch(NurbsBicubicPatch());
  const NurbsSurface vase(
    NurbsRevolution({ 0.3, 0, 0.6, 0.3, 0.2, 0.8, 0.35, 1.2, 0.25, 1.5 }, 2 * M_PI));
  ASSERT_EQ(torus.Error(), "");
  ASSERT_EQ(sphere.Error(), "");
  ASSERT_EQ(patch.Error(), "");
  ASSERT_EQ(vase.Error(), "");
  std::printf(
    "| surface | tolerance / size | resolution chosen | triangles | coarsest sufficient | "
    "measured max / size | bound / size | ratio | time | bounds |\n");
  CheckTolerances("NURBS torus R=1 r=0.3", torus, torus.ParameterDomain(), 2.6);
  CheckTolerances("NURBS sphere R=1", sphere, sphere.ParameterDomain(), 2.0);
  CheckTolerances("bicubic patch", patch, patch.ParameterDomain(), 1.0);
  CheckTolerances("revolved B-spline profile", vase, vase.ParameterDomain(), 1.5);
}

TEST(LatticeDensity, TrimmedMeshMeetsTheToleranceToo)
{
  // A trim through many cells, with node snapping on: triangles reaching past their cell are
  // covered by the bound.
  const testsurfaces::Torus torus(1.0, 0.3);
  const Domain d = torus.ParameterDomain();
  std::vector<Loop> loops(2);
  for (int k = 0; k < 200; ++k)
  {
    const double a = 2 * M_PI * k / 200;
    loops[0].Points.push_back({ M_PI + 2.9 * std::cos(a), M_PI + 2.9 * std::sin(a) });
    loops[1].Points.push_back({ M_PI + 1.1 * std::cos(a), M_PI + 0.7 * std::sin(a) });
  }
  for (double tolerance : { 1e-2, 1e-3 })
  {
    DensityRequest request;
    request.ChordalTolerance = tolerance;
    const DensityChoice choice = ChooseDensity(torus, d, request);
    const DeviationSummary measured = Measure(torus, d, choice.NU, choice.NV, loops);
    EXPECT_GT(measured.Triangles, 0u);
    EXPECT_LE(measured.Max, tolerance);
  }
}

TEST(LatticeDensity, MaximumEdgeLengthHolds)
{
  const testsurfaces::Torus torus(1.0, 0.3);
  const Domain d = torus.ParameterDomain();
  for (double length : { 0.5, 0.1, 0.02 })
  {
    DensityRequest request;
    request.MaximumEdgeLength = length;
    const DensityChoice choice = ChooseDensity(torus, d, request);
    const DeviationSummary measured = Measure(torus, d, choice.NU, choice.NV);
    EXPECT_LE(measured.MaxEdgeLength, length);
    // Not wastefully fine either: the longest edge is more than half the limit.
    EXPECT_GT(measured.MaxEdgeLength, 0.5 * length);
    // Cells close to square in 3D where the torus is widest: u-edge ~ v-edge there.
    const double uEdge = (1.3) * (d.u1 - d.u0) / choice.NU;
    const double vEdge = 0.3 * (d.v1 - d.v0) / choice.NV;
    EXPECT_NEAR(uEdge / vEdge, 1.0, 0.2);
  }
}

TEST(LatticeDensity, BothLimitsTheStricterWins)
{
  const testsurfaces::Sphere sphere(1.0);
  const Domain d = sphere.ParameterDomain();
  DensityRequest chord, edge, both;
  chord.ChordalTolerance = both.ChordalTolerance = 1e-3;
  edge.MaximumEdgeLength = both.MaximumEdgeLength = 0.01;
  const DensityChoice a = ChooseDensity(sphere, d, chord);
  const DensityChoice b = ChooseDensity(sphere, d, edge);
  const DensityChoice c = ChooseDensity(sphere, d, both);
  EXPECT_EQ(c.NU, std::max(a.NU, b.NU));
  EXPECT_EQ(c.NV, std::max(a.NV, b.NV));
}

TEST(LatticeDensity, ResolutionIsCappedAndSaysSo)
{
  const testsurfaces::Sphere sphere(1.0);
  DensityRequest request;
  request.ChordalTolerance = 1e-12;
  request.MaximumResolution = 1000;
  const DensityChoice choice = ChooseDensity(sphere, sphere.ParameterDomain(), request);
  EXPECT_TRUE(choice.Capped);
  EXPECT_LE(choice.NU, 1000);
  EXPECT_LE(choice.NV, 1000);
  EXPECT_GT(choice.DeviationBound, request.ChordalTolerance);
}

TEST(LatticeDensity, FlatSurfaceNeedsOneCell)
{
  const PlaneSurface plane;
  DensityRequest request;
  request.ChordalTolerance = 1e-6;
  const DensityChoice choice = ChooseDensity(plane, Domain{ 0, 1, 0, 1 }, request);
  EXPECT_EQ(choice.NU, 1);
  EXPECT_EQ(choice.NV, 1);
}

TEST(ChordalDeviation, IsZeroOnAPlaneAndTheSagittaOnACylinder)
{
  const PlaneSurface plane;
  EXPECT_EQ(Measure(plane, Domain{ 0, 1, 0, 1 }, 7, 5).Max, 0.0);
  // A unit cylinder cut into n strips around: the largest distance between a flat strip and
  // the cylinder at the same parameters is the sagitta 1 - cos(pi / n) at the strip's middle,
  // which the sampled midpoints hit exactly.
  const testsurfaces::Cylinder cylinder(1.0, 1.0);
  for (int n : { 6, 24, 100 })
  {
    const DeviationSummary m = Measure(cylinder, cylinder.ParameterDomain(), n, 1);
    EXPECT_NEAR(m.Max, 1.0 - std::cos(M_PI / n), 1e-12);
    EXPECT_NEAR(m.MaxEdgeLength, std::hypot(2 * std::sin(M_PI / n), 1.0), 1e-12);
  }
}

TEST(ChordalDeviation, DoesNotDependOnTheThreadCount)
{
  const testsurfaces::Torus torus(1.0, 0.3);
  const Domain d = torus.ParameterDomain();
  MeshOptions options;
  options.Domain = d;
  options.NU = 90;
  options.NV = 40;
  PlanarMesh mesh;
  Diagnostics diagnostics;
  TriangulateDomain(options, {}, mesh, diagnostics);
  std::vector<float> one(mesh.NumberOfTriangles()), four(mesh.NumberOfTriangles());
  const DeviationSummary a =
    MeasureChordalDeviation(torus, d, mesh, one.data(), lattice::ThreadParallelFor(1));
  const DeviationSummary b =
    MeasureChordalDeviation(torus, d, mesh, four.data(), lattice::ThreadParallelFor(4));
  EXPECT_EQ(a.Max, b.Max);
  EXPECT_EQ(a.Mean, b.Mean);
  EXPECT_EQ(one, four);
}

TEST(LatticeDensity, CreasesAreBounded)
{
  // A degree-1 roof with its ridge on the interior knot 0.3: the second derivatives are 0 on
  // both sides, so only the crease term keeps the bound honest.
  NurbsSurfaceData roof;
  roof.U.Degree = roof.V.Degree = 1;
  roof.U.Knots = { 0, 0, 0.3, 1, 1 };
  roof.V.Knots = { 0, 0, 1, 1 };
  roof.Points = { 0, 0, 0, 0.3, 0, 0.5, 1, 0, 0, 0, 1, 0, 0.3, 1, 0.5, 1, 1, 0 };
  const NurbsSurface surface(roof);
  ASSERT_EQ(surface.Error(), "");
  double ju = 0.0, jv = 0.0;
  surface.DerivativeJumps(ju, jv);
  EXPECT_GT(ju, 0.5 / 0.3 + 0.5 / 0.7); // the jump of S_u's z: 0.5/0.3 + 0.5/0.7
  EXPECT_EQ(jv, 0.0);
  for (double tolerance : { 1e-2, 1e-3 })
  {
    DensityRequest request;
    request.ChordalTolerance = tolerance;
    const DensityChoice choice = ChooseDensity(surface, surface.ParameterDomain(), request);
    EXPECT_FALSE(choice.Guaranteed);
    EXPECT_LE(choice.DeviationBound, tolerance);
    const DeviationSummary measured =
      Measure(surface, surface.ParameterDomain(), choice.NU, choice.NV);
    EXPECT_LE(measured.Max, tolerance) << choice.NU << " x " << choice.NV;
  }
}

TEST(LatticeDensity, SingularDerivativesCapTheLattice)
{
  // S = (u, v, sqrt(u)): S_u is infinite at u = 0, so no lattice can be bounded.
  class Root : public Surface
  {
  public:
    void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override
    {
      p[0] = u;
      p[1] = v;
      p[2] = std::sqrt(u);
      du[0] = 1;
      du[1] = 0;
      du[2] = 0.5 / std::sqrt(u);
      dv[0] = 0;
      dv[1] = 1;
      dv[2] = 0;
    }
  };
  const Root root;
  DensityRequest request;
  request.ChordalTolerance = 1e-3;
  request.MaximumResolution = 500;
  const DensityChoice choice = ChooseDensity(root, Domain{ 0, 1, 0, 1 }, request);
  EXPECT_TRUE(choice.Capped);
  EXPECT_FALSE(std::isfinite(choice.DeviationBound) && choice.DeviationBound <= 1e-3);
}

// FewestCells (CAD faces): each direction as coarse as the tolerance allows where one direction
// needs no lattice line. Measured against the exact surfaces, over many tolerances and trims
// with node snapping: the tolerance holds, never more cells than the square-cell rule, flat
// directions get no lattice line, surfaces curved both ways keep square cells.
namespace
{

DensityChoice Fewest(const Surface& s, const Domain& d, double tolerance, double snap)
{
  DensityRequest request;
  request.ChordalTolerance = tolerance;
  request.NodeSnapFraction = snap;
  request.CellShape = DensityRequest::Shape::FewestCells;
  return ChooseDensity(s, d, request);
}

DensityChoice Square(const Surface& s, const Domain& d, double tolerance, double snap)
{
  DensityRequest request;
  request.ChordalTolerance = tolerance;
  request.NodeSnapFraction = snap;
  return ChooseDensity(s, d, request);
}

// A loop through many cells of `d`: an ellipse over most of the domain.
std::vector<Loop> EllipseIn(const Domain& d)
{
  std::vector<Loop> loops(1);
  const double cu = 0.5 * (d.u0 + d.u1), cv = 0.5 * (d.v0 + d.v1);
  for (int k = 0; k < 301; ++k)
  {
    const double a = 2 * M_PI * k / 301;
    loops[0].Points.push_back(
      { cu + 0.47 * (d.u1 - d.u0) * std::cos(a), cv + 0.43 * (d.v1 - d.v0) * std::sin(a) });
  }
  return loops;
}

// An analytic surface: kind, radius R, minor radius r, semi-angle a, parameter range.
lattice::AnalyticSurfaceData Analytic(
  lattice::AnalyticSurfaceData::Kind kind, double R, double r, double a, Domain range)
{
  lattice::AnalyticSurfaceData d;
  d.Type = kind;
  d.Radius = R;
  d.MinorRadius = r;
  d.SemiAngle = a;
  d.Range = range;
  return d;
}

} // namespace

TEST(LatticeDensityFewestCells, FlatDirectionsGetNoLatticeLine)
{
  const PlaneSurface plane;
  // A thin planar face (a pad's side): one cell, where square cells would take 9.
  const Domain thin{ 0, 0.25, 0, 0.03 };
  const DensityChoice fewest = Fewest(plane, thin, 1e-6, 0.1);
  EXPECT_EQ(fewest.NU, 1);
  EXPECT_EQ(fewest.NV, 1);
  EXPECT_FALSE(fewest.Capped);
  // A cylinder: cells around it only, as many as the radius and the tolerance need.
  for (double tolerance : { 1e-2, 1e-3, 1e-4 })
  {
    const testsurfaces::Cylinder cylinder(1.0, 10.0);
    const Domain d = cylinder.ParameterDomain();
    const DensityChoice c = Fewest(cylinder, d, tolerance, 0.1);
    EXPECT_EQ(c.NV, 1) << tolerance;
    // The fewest chords of a unit circle within the tolerance (sagitta 1 - cos(pi / n)).
    const int chords = static_cast<int>(std::ceil(M_PI / std::acos(1.0 - tolerance)));
    EXPECT_GE(c.NU, chords) << tolerance;
    // The bound widens the cells by the node snapping (1 + 2 x 0.1) and samples the rest.
    EXPECT_LE(c.NU, static_cast<int>(std::ceil(1.3 * chords))) << tolerance;
    EXPECT_LE(Measure(cylinder, d, c.NU, c.NV).Max, tolerance);
  }
}

TEST(LatticeDensityFewestCells, MeetsTheToleranceWithNoMoreCellsThanSquareCells)
{
  const testsurfaces::Torus torus(1.0, 0.3);
  const testsurfaces::Sphere sphere(1.0);
  const testsurfaces::Cylinder cylinder(0.5, 3.0);
  const NurbsSurface nurbsTorus(NurbsTorus(1.0, 0.3));
  const NurbsSurface patch(NurbsBicubicPatch());
  const NurbsSurface vase(
    NurbsRevolution({ 0.3, 0, 0.6, 0.3, 0.2, 0.8, 0.35, 1.2, 0.25, 1.5 }, 2 * M_PI));
  struct Case
  {
    const char* Name;
    const Surface* S;
    Domain D;
    double Size;
  };
  const Case cases[] = { { "torus", &torus, torus.ParameterDomain(), 2.6 },
    { "torus quarter", &torus, Domain{ 0, 0.5 * M_PI, 0, 2 * M_PI }, 2.6 },
    { "sphere band", &sphere, Domain{ 0, 2 * M_PI, -1.2, 1.2 }, 2.0 },
    { "cylinder", &cylinder, cylinder.ParameterDomain(), 3.2 },
    { "NURBS torus", &nurbsTorus, nurbsTorus.ParameterDomain(), 2.6 },
    { "bicubic patch", &patch, patch.ParameterDomain(), 1.0 },
    { "revolved profile", &vase, vase.ParameterDomain(), 1.5 } };
  int fewer = 0, runs = 0, same = 0;
  for (const Case& c : cases)
    for (double relative : { 1e-1, 3e-2, 1e-2, 3e-3, 1e-3 })
      for (bool trimmed : { false, true })
      {
        const double tolerance = relative * c.Size;
        const double snap = trimmed ? 0.1 : 0.0;
        const DensityChoice f = Fewest(*c.S, c.D, tolerance, snap);
        const DensityChoice q = Square(*c.S, c.D, tolerance, snap);
        const DeviationSummary measured =
          Measure(*c.S, c.D, f.NU, f.NV, trimmed ? EllipseIn(c.D) : std::vector<Loop>());
        EXPECT_GT(measured.Triangles, 0u);
        EXPECT_LE(measured.Max, tolerance) << c.Name << " at " << relative;
        EXPECT_LE(measured.Max, f.DeviationBound * (1 + 1e-9)) << c.Name << " bound";
        EXPECT_LE(double(f.NU) * f.NV, double(q.NU) * q.NV) << c.Name << " at " << relative;
        fewer += double(f.NU) * f.NV < double(q.NU) * q.NV ? 1 : 0;
        same += f.NU == q.NU && f.NV == q.NV ? 1 : 0;
        ++runs;
        if (std::string(c.Name) == "cylinder")
        {
          EXPECT_EQ(f.NV, 1) << "flat along its axis, at " << relative;
        }
      }
  // Surfaces curved both ways keep square cells; the others gain (not merely the square-cell
  // lattice again).
  EXPECT_EQ(fewer + same, runs);
  EXPECT_GE(fewer, 10) << fewer << " of " << runs;
}

// DistanceToSurface (CAD faces): the tolerance as a distance to the surface. Analytic faces
// get lattices no denser than the same-(u,v) rule, often much coarser (a cone: the sagitta
// alone), and meshes within the tolerance measured against the surface as a set; surfaces
// without distance bounds get the same lattice as without the request.
TEST(LatticeDensityDistanceToSurface, AnalyticFacesAreCoarserAndStayWithin)
{
  using lattice::AnalyticSurfaceData;
  using Kind = AnalyticSurfaceData::Kind;
  const AnalyticSurfaceData cases[] = {
    Analytic(Kind::Cylinder, 5.0, 0.0, 0.0, { 0, 2 * M_PI, -17, 17 }),
    Analytic(Kind::Cone, 7.5, 0.0, M_PI / 4, { 0, 2 * M_PI, -24.75, -17.68 }), // a screw's
    Analytic(Kind::Cone, 2.0, 0.0, 0.3, { 0, M_PI, 0, 4 }),
    Analytic(Kind::Sphere, 3.0, 0.0, 0.0, { 0, 2 * M_PI, -1.2, 1.2 }),
    Analytic(Kind::Torus, 3.0, 1.0, 0.0, { 0, M_PI, 0, 2 * M_PI }),
    Analytic(Kind::Torus, 8.25, 54.87, 0.0, { 0, 1.45, 4.37, 4.54 }), // spindle, near its axis
  };
  int coarser = 0;
  for (const AnalyticSurfaceData& data : cases)
  {
    const lattice::AnalyticSurface s(data);
    ASSERT_TRUE(s.Error().empty()) << s.Error();
    const double size = std::abs(data.Radius) + data.MinorRadius + 10.0;
    for (double relative : { 1e-2, 1e-3, 1e-4 })
      for (bool trimmed : { false, true })
      {
        const double tolerance = relative * size;
        DensityRequest request;
        request.ChordalTolerance = tolerance;
        request.NodeSnapFraction = trimmed ? 0.1 : 0.0;
        request.CellShape = DensityRequest::Shape::FewestCells;
        const DensityChoice same = ChooseDensity(s, data.Range, request);
        request.DistanceToSurface = true;
        const DensityChoice distance = ChooseDensity(s, data.Range, request);
        const char* name = lattice::AnalyticKindName(data.Type);
        EXPECT_LE(double(distance.NU) * distance.NV, double(same.NU) * same.NV) << name;
        coarser += double(distance.NU) * distance.NV < 0.75 * double(same.NU) * same.NV;
        EXPECT_LE(distance.DeviationBound, tolerance) << name;
        const DeviationSummary measured = Measure(s, data.Range, distance.NU, distance.NV,
          trimmed ? EllipseIn(data.Range) : std::vector<Loop>());
        EXPECT_GT(measured.Triangles, 0u);
        EXPECT_LE(measured.Max, tolerance) << name << " at " << relative;
      }
  }
  EXPECT_GE(coarser, 12) << "of 36 runs a quarter fewer cells or better";
}

// NURBS faces have no closed-form distance bounds: the normal parts of their second
// derivatives are sampled instead (with how fast the normal turns and how little the
// parametrisation stretches). A plane as a cubic B-spline whose control points bunch towards
// one end (S_vv large, all of it tangential) needs one cell where the same-(u,v) bound asks for
// many; the torus and the free-form patch get no more cells; all stay within the tolerance
// measured as a distance (Gauss-Newton footpoints), trimmed and not.
TEST(LatticeDensityDistanceToSurface, NurbsFacesUseTheirNormalCurvature)
{
  NurbsSurfaceData bunched;
  bunched.U.Degree = 1;
  bunched.U.Knots = { 0.0, 0.0, 1.0, 1.0 };
  bunched.V.Degree = 3;
  bunched.V.Knots = ClampedUniformKnots(8, 3);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 2; ++i)
    {
      const double t = j / 7.0;
      bunched.Points.insert(
        bunched.Points.end(), { 4.0 * i, 10.0 * (0.3 * t + 0.7 * t * t * t), 0.0 });
    }
  const NurbsSurface plane(bunched);
  const NurbsSurface torus(NurbsTorus(1.0, 0.3));
  const NurbsSurface patch(NurbsBicubicPatch());
  struct Case
  {
    const NurbsSurface* S;
    const char* Name;
  } cases[] = { { &plane, "bunched plane" }, { &torus, "torus" }, { &patch, "patch" } };
  for (const Case& c : cases)
  {
    ASSERT_TRUE(c.S->Error().empty()) << c.Name << ": " << c.S->Error();
    const Domain d = c.S->ParameterDomain();
    for (double tolerance : { 1e-2, 1e-3 })
    {
      DensityRequest request;
      request.ChordalTolerance = tolerance;
      request.CellShape = DensityRequest::Shape::FewestCells;
      request.NodeSnapFraction = 0.0;
      const DensityChoice same = ChooseDensity(*c.S, d, request);
      request.DistanceToSurface = true;
      const DensityChoice distance = ChooseDensity(*c.S, d, request);
      EXPECT_LE(double(distance.NU) * distance.NV, double(same.NU) * same.NV) << c.Name;
      if (c.S == &plane)
      {
        EXPECT_EQ(distance.NU * distance.NV, 1) << "at " << tolerance;
        EXPECT_GT(same.NU * same.NV, 4);
      }
      for (bool trimmed : { false, true })
      {
        const DeviationSummary measured = Measure(*c.S, d, distance.NU, distance.NV,
          trimmed ? EllipseIn(d) : std::vector<Loop>(), 0.0, true);
        EXPECT_GT(measured.Triangles, 0u);
        EXPECT_LE(measured.Max, tolerance) << c.Name << " at " << tolerance;
      }
    }
  }
}

// With SnapWithinSlack the lattice is the one chosen as if nodes never moved, and the snap
// fraction is what its slack under the tolerance allows: never a lattice line more than
// without snapping, the bound and the measured deviation (trimmed, snapped) within the
// tolerance; a face far within it (a plane, a small cap) keeps the whole fraction.
TEST(LatticeDensityDistanceToSurface, SnappingWithinTheSlackCostsNoLatticeLine)
{
  using lattice::AnalyticSurfaceData;
  using Kind = AnalyticSurfaceData::Kind;
  const AnalyticSurfaceData cases[] = {
    Analytic(Kind::Cylinder, 5.0, 0.0, 0.0, { 0, 2 * M_PI, -17, 17 }),
    Analytic(Kind::Sphere, 3.0, 0.0, 0.0, { 0, 2 * M_PI, -1.2, 1.2 }),
    Analytic(Kind::Torus, 3.0, 1.0, 0.0, { 0, M_PI, 0, 2 * M_PI }),
    Analytic(Kind::Torus, 1.8, 0.6, 0.0, { 0, M_PI / 2, 0, 2 * M_PI }), // a lead's bend
  };
  int snapping = 0, runs = 0;
  for (const AnalyticSurfaceData& data : cases)
  {
    const lattice::AnalyticSurface s(data);
    ASSERT_TRUE(s.Error().empty()) << s.Error();
    const char* name = lattice::AnalyticKindName(data.Type);
    for (double relative : { 1e-2, 3e-3, 1e-3, 1e-4 })
    {
      const double tolerance = relative * (data.Radius + data.MinorRadius);
      DensityRequest request;
      request.ChordalTolerance = tolerance;
      request.CellShape = DensityRequest::Shape::FewestCells;
      request.DistanceToSurface = true;
      request.NodeSnapFraction = 0.1;
      const DensityChoice snapped = ChooseDensity(s, data.Range, request);
      request.NodeSnapFraction = 0.0;
      const DensityChoice unsnapped = ChooseDensity(s, data.Range, request);
      request.NodeSnapFraction = 0.1;
      request.SnapWithinSlack = true;
      const DensityChoice slack = ChooseDensity(s, data.Range, request);
      EXPECT_EQ(slack.NU, unsnapped.NU) << name << " at " << relative;
      EXPECT_EQ(slack.NV, unsnapped.NV) << name << " at " << relative;
      EXPECT_LE(double(slack.NU) * slack.NV, double(snapped.NU) * snapped.NV) << name;
      EXPECT_GE(slack.NodeSnapFraction, 0.0);
      EXPECT_LE(slack.NodeSnapFraction, 0.1);
      EXPECT_LE(slack.DeviationBound, tolerance) << name << " at " << relative;
      const DeviationSummary measured =
        Measure(s, data.Range, slack.NU, slack.NV, EllipseIn(data.Range), slack.NodeSnapFraction);
      EXPECT_LE(measured.Max, tolerance) << name << " at " << relative;
      snapping += slack.NodeSnapFraction > 0.0 ? 1 : 0;
      ++runs;
    }
  }
  EXPECT_GE(snapping, 1) << "of " << runs << " runs, some have slack to snap with";
  EXPECT_LT(snapping, runs) << "a lattice at the tolerance has none";

  const PlaneSurface plane;
  DensityRequest request;
  request.ChordalTolerance = 1e-3;
  request.CellShape = DensityRequest::Shape::FewestCells;
  request.DistanceToSurface = true;
  request.NodeSnapFraction = 0.1;
  request.SnapWithinSlack = true;
  const DensityChoice flat = ChooseDensity(plane, Domain{ 0, 2, 0, 1 }, request);
  EXPECT_EQ(flat.NU * flat.NV, 1);
  EXPECT_EQ(flat.NodeSnapFraction, 0.1);
}
