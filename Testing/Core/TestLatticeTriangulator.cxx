// Core tests: the lattice triangulation of trimmed domains, checked by invariants over many
// generated loop sets (see MeshChecks.h).
#include "MeshChecks.h"
#include "TriangleQuality.h"
#include "TriangulateDomain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

using lattice::Domain;
using lattice::Loop;
using lattice::Vec2;

namespace
{
const double Pi = 3.14159265358979323846;

Loop Circle(double cu, double cv, double r, int n, double phase = 0.0)
{
  Loop loop;
  for (int k = 0; k < n; ++k)
  {
    const double a = phase + 2.0 * Pi * k / n;
    loop.Points.push_back({ cu + r * std::cos(a), cv + r * std::sin(a) });
  }
  return loop;
}

Loop Reversed(Loop loop)
{
  std::reverse(loop.Points.begin(), loop.Points.end());
  return loop;
}

// Area of nested, non-touching loops under the even-odd rule: each loop's area counts with
// the sign given by its nesting depth.
double NestedArea(const std::vector<Loop>& loops)
{
  double area = 0.0;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    int depth = 0;
    for (std::size_t m = 0; m < loops.size(); ++m)
    {
      if (m != l && meshchecks::EvenOddInside(loops[l].Points[0], { loops[m] }))
        ++depth;
    }
    const double a = std::abs(meshchecks::Shoelace(loops[l].Points));
    area += (depth % 2 == 0) ? a : -a;
  }
  return area;
}

struct TriangulationRun
{
  lattice::PlanarMesh Mesh;
  lattice::Diagnostics Diagnostics;
};

TriangulationRun Triangulate(const Domain& d, int nu, int nv, const std::vector<Loop>& loops,
  double cutCellAngle = lattice::parameters::CutCellMinimumAngle.Default)
{
  TriangulationRun run;
  lattice::MeshOptions options;
  options.Domain = d;
  options.NU = nu;
  options.NV = nv;
  options.CutCellMinimumAngle = cutCellAngle;
  lattice::TriangulateDomain(options, loops, run.Mesh, run.Diagnostics);
  return run;
}

// Largest relative area error seen by ExpectValid in this test, printed by the tests that
// report it (the figure quoted in the README).
double MaxRelativeAreaError = 0.0;
int CasesChecked = 0;

void ExpectValid(const Domain& d, int nu, int nv, const std::vector<Loop>& loops,
  double expectedArea, const std::string& what)
{
  const TriangulationRun run = Triangulate(d, nu, nv, loops);
  ASSERT_TRUE(run.Diagnostics.Ok()) << what << ": " << run.Diagnostics.Errors.front();
  const meshchecks::Report report = meshchecks::CheckMesh(run.Mesh, d, nu, nv, loops, expectedArea);
  MaxRelativeAreaError =
    std::max(MaxRelativeAreaError, std::abs(report.Area - expectedArea) / std::abs(expectedArea));
  ++CasesChecked;
  EXPECT_TRUE(report.Failures.empty()) << what << " at " << nu << "x" << nv << ":\n"
                                       << report.Text();
}

// A random star-shaped polygon around (cu, cv) with radii in [rmin, rmax].
Loop RandomStar(std::mt19937_64& rng, double cu, double cv, double rmin, double rmax, int n)
{
  std::uniform_real_distribution<double> radius(rmin, rmax);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  Loop loop;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2.0 * Pi * (k + jitter(rng)) / n;
    const double r = radius(rng);
    loop.Points.push_back({ cu + r * std::cos(a), cv + r * std::sin(a) });
  }
  return loop;
}
}

TEST(LatticeTriangulator, UntrimmedDomainIsTwoTrianglesPerCell)
{
  const Domain d{ -1.0, 2.0, 0.5, 1.5 };
  for (int n : { 1, 2, 7, 64 })
  {
    const TriangulationRun run = Triangulate(d, n, n + 3, {});
    ASSERT_TRUE(run.Diagnostics.Ok());
    EXPECT_EQ(run.Mesh.NumberOfTriangles(), static_cast<std::size_t>(2 * n * (n + 3)));
    EXPECT_EQ(run.Mesh.Points.size(), static_cast<std::size_t>((n + 1) * (n + 4)));
    const auto report = meshchecks::CheckMesh(run.Mesh, d, n, n + 3, {}, 3.0 * 1.0);
    EXPECT_TRUE(report.Failures.empty()) << report.Text();
  }
}

TEST(LatticeTriangulator, DiskWithHolesAtManyResolutions)
{
  const Domain d{ 0.0, 1.0, 0.0, 1.0 };
  const std::vector<Loop> loops = { Circle(0.5, 0.5, 0.41, 97, 0.1), Circle(0.35, 0.55, 0.1, 31),
    Reversed(Circle(0.65, 0.4, 0.12, 40)), Circle(0.6, 0.7, 0.004, 9) };
  const double area = NestedArea(loops);
  for (int n : { 1, 2, 3, 5, 8, 17, 64, 301 })
  {
    ExpectValid(d, n, n, loops, area, "disk with holes");
  }
  ExpectValid(d, 3, 40, loops, area, "disk with holes, anisotropic");
  std::cout << "disk with holes: " << CasesChecked << " resolutions, max relative area error "
            << MaxRelativeAreaError << "\n";
}

TEST(LatticeTriangulator, HoleInsideOneCell)
{
  // A hole far smaller than a cell: the cell becomes a square with a hole.
  const Domain d{ 0.0, 1.0, 0.0, 1.0 };
  const std::vector<Loop> loops = { Circle(0.5, 0.5, 0.45, 64), Circle(0.53, 0.47, 0.01, 12) };
  const double area = NestedArea(loops);
  ExpectValid(d, 10, 10, loops, area, "hole in one cell");
  // The cell (5,4) holding the hole: 4 corners + 12 hole vertices -> 16 triangles without
  // refinement; each Steiner point inside the cell adds 2 (Euler), and they raise the cell's
  // smallest angle.
  const std::int64_t cell = 4 * 10 + 5;
  double smallest[2] = { 0.0, 0.0 };
  for (const double angle : { 0.0, 20.0 })
  {
    const TriangulationRun run = Triangulate(d, 10, 10, loops, angle);
    ASSERT_TRUE(run.Diagnostics.Ok());
    const lattice::PlanarMesh& mesh = run.Mesh;
    const auto count = std::count(mesh.TriangleCells.begin(), mesh.TriangleCells.end(), cell);
    if (angle == 0.0)
      EXPECT_EQ(count, 16);
    else
      EXPECT_TRUE(count > 16 && count % 2 == 0) << count;
    double& s = smallest[angle > 0.0 ? 1 : 0];
    s = 180.0;
    for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
      if (mesh.TriangleCells[t] == cell)
      {
        const lattice::Vec2* p[3];
        for (int k = 0; k < 3; ++k)
          p[k] = &mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + k])];
        for (int k = 0; k < 3; ++k)
        {
          const lattice::Vec2 &a = *p[k], &b = *p[(k + 1) % 3], &c = *p[(k + 2) % 3];
          const double ux = b.u - a.u, uy = b.v - a.v, vx = c.u - a.u, vy = c.v - a.v;
          s = std::min(s, std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / Pi);
        }
      }
  }
  EXPECT_GT(smallest[1], smallest[0]);
}

TEST(LatticeTriangulator, IslandInsideHoleInsideOneCell)
{
  const Domain d{ 0.0, 1.0, 0.0, 1.0 };
  const std::vector<Loop> loops = { Circle(0.5, 0.5, 0.45, 64), Circle(0.54, 0.46, 0.03, 12),
    Circle(0.541, 0.459, 0.01, 7) };
  ExpectValid(d, 10, 10, loops, NestedArea(loops), "island in a hole in one cell");
}

TEST(LatticeTriangulator, SeveralPiecesInOneCell)
{
  // A comb whose teeth cross a single coarse cell several times.
  Loop comb;
  comb.Points.push_back({ 0.05, 0.05 });
  comb.Points.push_back({ 0.95, 0.05 });
  for (int t = 0; t < 6; ++t)
  {
    const double x1 = 0.95 - t * 0.15;
    comb.Points.push_back({ x1, 0.93 });
    comb.Points.push_back({ x1 - 0.07, 0.93 });
    comb.Points.push_back({ x1 - 0.07, 0.2 });
    comb.Points.push_back({ x1 - 0.15, 0.2 });
  }
  comb.Points.back() = { 0.05, 0.2 };
  const std::vector<Loop> loops = { comb };
  const double area = NestedArea(loops);
  for (int n : { 1, 2, 3, 4, 9, 33 })
  {
    ExpectValid({ 0.0, 1.0, 0.0, 1.0 }, n, n, loops, area, "comb");
  }
}

TEST(LatticeTriangulator, OrientationOfInputDoesNotMatter)
{
  const Domain d{ 0.0, 1.0, 0.0, 1.0 };
  const std::vector<Loop> a = { Circle(0.5, 0.5, 0.4, 50), Circle(0.5, 0.5, 0.2, 30) };
  const std::vector<Loop> b = { Reversed(a[0]), a[1] };
  const std::vector<Loop> c = { a[0], Reversed(a[1]) };
  const double area = NestedArea(a);
  for (const auto& loops : { a, b, c })
  {
    ExpectValid(d, 12, 12, loops, area, "orientation variant");
  }
}

TEST(LatticeTriangulator, RandomPolygonsWithHoles)
{
  std::mt19937_64 rng(20061134);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> resolution(1, 40);
  int cases = 0;
  for (int c = 0; c < 300; ++c)
  {
    const Domain d{ -1.0 + unit(rng), 1.0 + unit(rng), -2.0 + unit(rng), 0.5 + unit(rng) };
    const double cu = 0.5 * (d.u0 + d.u1), cv = 0.5 * (d.v0 + d.v1);
    const double size = 0.5 * std::min(d.u1 - d.u0, d.v1 - d.v0);
    std::vector<Loop> loops = { RandomStar(
      rng, cu, cv, 0.6 * size, 0.98 * size, 12 + static_cast<int>(unit(rng) * 60)) };
    // Holes: small stars in disjoint slots around the centre, all inside the outer star
    // (with at least 12 outer vertices its edges stay farther than 0.53 size from the centre).
    const int holes = static_cast<int>(unit(rng) * 4);
    for (int h = 0; h < holes; ++h)
    {
      const double a = 2.0 * Pi * h / 4.0;
      loops.push_back(RandomStar(rng, cu + 0.3 * size * std::cos(a), cv + 0.3 * size * std::sin(a),
        0.02 * size, 0.2 * size, 3 + static_cast<int>(unit(rng) * 20)));
    }
    const int nu = resolution(rng), nv = resolution(rng);
    ExpectValid(d, nu, nv, loops, NestedArea(loops), "random case " + std::to_string(c));
    ++cases;
  }
  EXPECT_EQ(cases, 300);
  std::cout << "random polygons with holes: " << CasesChecked << " cases, max relative area error "
            << MaxRelativeAreaError << "\n";
}

TEST(LatticeTriangulator, SameInputSameMesh)
{
  const std::vector<Loop> loops = { Circle(0.5, 0.5, 0.41, 97, 0.1), Circle(0.35, 0.55, 0.1, 31) };
  const TriangulationRun a = Triangulate({ 0, 1, 0, 1 }, 37, 23, loops);
  const TriangulationRun b = Triangulate({ 0, 1, 0, 1 }, 37, 23, loops);
  ASSERT_EQ(a.Mesh.Points.size(), b.Mesh.Points.size());
  EXPECT_EQ(a.Mesh.Triangles, b.Mesh.Triangles);
  EXPECT_EQ(a.Mesh.TriangleCells, b.Mesh.TriangleCells);
  for (std::size_t k = 0; k < a.Mesh.Points.size(); ++k)
  {
    EXPECT_EQ(a.Mesh.Points[k], b.Mesh.Points[k]);
  }
}

TEST(LatticeTriangulator, BadInputIsRefusedWithAMessage)
{
  const Domain d{ 0, 1, 0, 1 };
  const double nan = std::nan("");
  struct Case
  {
    std::vector<Loop> Loops;
    int NU, NV;
    Domain D;
    std::string Expect;
  };
  const Loop good = Circle(0.5, 0.5, 0.3, 8);
  const std::vector<Case> cases = {
    { { good, Loop{ { { 0.1, 0.1 }, { nan, 0.2 }, { 0.3, 0.1 } } } }, 8, 8, d,
      "trim loop 1 has a NaN" },
    { { good }, 0, 8, d, "resolution must be at least 1 x 1" },
    { { good }, 8, -3, d, "resolution must be at least 1 x 1" },
    { { good }, 8, 8, Domain{ 1, 0, 0, 1 }, "domain must be finite" },
    { { good }, 8, 8, Domain{ 0, std::numeric_limits<double>::infinity(), 0, 1 },
      "domain must be finite" },
    { {}, 2000000000, 2000000000, d, "needs about" },
  };
  for (const Case& c : cases)
  {
    const TriangulationRun run = Triangulate(c.D, c.NU, c.NV, c.Loops);
    ASSERT_FALSE(run.Diagnostics.Ok()) << c.Expect;
    EXPECT_NE(run.Diagnostics.Errors.front().find(c.Expect), std::string::npos)
      << run.Diagnostics.Errors.front();
    EXPECT_EQ(run.Mesh.NumberOfTriangles(), 0u);
    EXPECT_TRUE(run.Mesh.Points.empty());
  }
}

TEST(LatticeTriangulator, DegenerateLoopsAreDroppedAndTheRestMeshed)
{
  const Domain d{ 0, 1, 0, 1 };
  auto square = [](double a, double b) {
    return Loop{ { { a, a }, { b, a }, { b, b }, { a, b } } };
  };
  const Loop outer = square(0.1, 0.9);
  const Loop hole = square(0.4, 0.6);
  // The mesh of the valid loops: checked against them alone (boundary, containment, area).
  auto validArea = [&](const TriangulationRun& r, const std::vector<Loop>& valid, double area)
  {
    const meshchecks::Report report = meshchecks::CheckMesh(r.Mesh, d, 8, 8, valid, area);
    EXPECT_TRUE(report.Failures.empty()) << report.Text();
    return report.Area;
  };
  const Loop twoPoints{ { { 0.2, 0.2 }, { 0.3, 0.3 }, { 0.2, 0.2 } } };
  const Loop repeated{ { { 0.7, 0.7 }, { 0.7, 0.7 }, { 0.7, 0.7 }, { 0.7, 0.7 } } };
  const Loop zeroWidth{ { { 0.2, 0.8 }, { 0.3, 0.8 }, { 0.35, 0.8 } } }; // collinear: no area
  // Every kind among valid loops: the valid part is meshed, one warning names them.
  const TriangulationRun run =
    Triangulate(d, 8, 8, { twoPoints, outer, repeated, hole, zeroWidth });
  ASSERT_TRUE(run.Diagnostics.Ok()) << run.Diagnostics.Errors.front();
  EXPECT_NEAR(validArea(run, { outer, hole }, 0.6), 0.6, 1e-12);
  std::size_t dropped = 0;
  for (const std::string& w : run.Diagnostics.Warnings)
    if (w.find("trim loops dropped") != std::string::npos)
    {
      ++dropped;
      EXPECT_NE(w.find("3 of 5 trim loops dropped"), std::string::npos) << w;
      EXPECT_NE(w.find("loops 0, 2, 4"), std::string::npos) << w;
    }
  EXPECT_EQ(dropped, 1u);
  // Many: the first five are named.
  std::vector<Loop> many{ outer };
  for (int k = 0; k < 7; ++k)
    many.push_back(twoPoints);
  const TriangulationRun manyRun = Triangulate(d, 8, 8, many);
  ASSERT_TRUE(manyRun.Diagnostics.Ok());
  EXPECT_NEAR(validArea(manyRun, { outer }, 0.64), 0.64, 1e-12);
  ASSERT_FALSE(manyRun.Diagnostics.Warnings.empty());
  EXPECT_NE(
    manyRun.Diagnostics.Warnings.front().find("loops 1, 2, 3, 4, 5 and 2 more"), std::string::npos)
    << manyRun.Diagnostics.Warnings.front();
  // All dropped: an empty mesh (not the whole domain), with a warning.
  const TriangulationRun none = Triangulate(d, 8, 8, { twoPoints, repeated });
  EXPECT_TRUE(none.Diagnostics.Ok());
  EXPECT_EQ(none.Mesh.NumberOfTriangles(), 0u);
  EXPECT_GE(none.Diagnostics.Warnings.size(), 2u);
}

TEST(LatticeTriangulator, ZeroAreaLoopGivesEmptyMeshAndWarning)
{
  const std::vector<Loop> loops = { Loop{ { { 0.1, 0.1 }, { 0.5, 0.5 }, { 0.9, 0.9 } } } };
  const TriangulationRun run = Triangulate({ 0, 1, 0, 1 }, 8, 8, loops);
  EXPECT_TRUE(run.Diagnostics.Ok());
  EXPECT_FALSE(run.Diagnostics.Warnings.empty());
  EXPECT_EQ(run.Mesh.NumberOfTriangles(), 0u);
}

TEST(LatticeTriangulator, ProgressIsReportedAndCanAbort)
{
  lattice::MeshOptions options;
  options.NU = 300;
  options.NV = 300;
  int calls = 0;
  double last = -1.0;
  bool monotone = true;
  options.Progress = [&](double f)
  {
    monotone = monotone && f >= last;
    last = f;
    ++calls;
    return true;
  };
  lattice::PlanarMesh mesh;
  lattice::Diagnostics diagnostics;
  lattice::TriangulateDomain(options, {}, mesh, diagnostics);
  EXPECT_TRUE(diagnostics.Ok());
  EXPECT_GE(calls, 10);
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 1.0);

  options.Progress = [](double f) { return f < 0.5; };
  lattice::TriangulateDomain(options, {}, mesh, diagnostics);
  EXPECT_FALSE(diagnostics.Ok());
  EXPECT_EQ(mesh.NumberOfTriangles(), 0u);
}

TEST(LatticeTriangulator, ThirtyTwoBitIdsGiveTheSameMesh)
{
  const std::vector<Loop> loops = { Circle(0.5, 0.5, 0.41, 97, 0.1), Circle(0.35, 0.55, 0.1, 31) };
  for (const auto& l : { loops, std::vector<Loop>{} })
  {
    lattice::MeshOptions options;
    options.NU = 29;
    options.NV = 31;
    lattice::PlanarMesh wide;
    lattice::PlanarMesh32 narrow;
    lattice::Diagnostics d64, d32;
    lattice::TriangulateDomain(options, l, wide, d64);
    lattice::TriangulateDomain(options, l, narrow, d32);
    ASSERT_TRUE(d64.Ok() && d32.Ok());
    EXPECT_TRUE(lattice::FitsInt32(29, 31, l));
    EXPECT_TRUE(wide.Points == narrow.Points);
    ASSERT_EQ(wide.Triangles.size(), narrow.Triangles.size());
    for (std::size_t k = 0; k < wide.Triangles.size(); ++k)
      ASSERT_EQ(wide.Triangles[k], narrow.Triangles[k]);
    for (std::size_t k = 0; k < wide.TriangleCells.size(); ++k)
      ASSERT_EQ(wide.TriangleCells[k], narrow.TriangleCells[k]);
  }
  EXPECT_FALSE(lattice::FitsInt32(60000, 60000, {}));
}

// Issue 10: one cell holding 10^4 loop vertices in 10^3 rings (a plate with a thousand holes:
// a planar CAD face gets a 1 x 1 lattice) is triangulated in n log n, exactly. The limit is
// generous (the benchmark CellCDT measures the time); sanitizer builds are only checked for
// exactness.
TEST(LatticeTriangulator, ThousandHolesInOneCellAreFastAndExact)
{
  std::vector<Loop> loops;
  Loop outer;
  outer.Points = { { 0.01, 0.01 }, { 0.99, 0.01 }, { 0.99, 0.99 }, { 0.01, 0.99 } };
  loops.push_back(outer);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);
  for (int a = 0; a < 32; ++a)
    for (int b = 0; b < 32 && loops.size() < 1001; ++b)
      loops.push_back(Circle(0.03 + 0.03 * a + jitter(rng), 0.03 + 0.03 * b + jitter(rng), 0.01, 10,
        jitter(rng) * 100.0));
  ASSERT_EQ(loops.size(), 1001u);
  const Domain d{ 0.0, 1.0, 0.0, 1.0 };
  const auto start = std::chrono::steady_clock::now();
  const TriangulationRun run = Triangulate(d, 1, 1, loops);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(run.Diagnostics.Ok());
  const double area = 0.98 * 0.98 - 1000.0 * std::abs(meshchecks::Shoelace(loops[1].Points));
  const meshchecks::Report report =
    meshchecks::CheckMesh(run.Mesh, d, 1, 1, loops, meshchecks::EvenOddArea(loops));
  EXPECT_TRUE(report.Failures.empty()) << report.Text();
  EXPECT_NEAR(report.Area, area, 1e-3 * area);
  std::cout << "1000 holes in one cell: " << run.Mesh.NumberOfTriangles() << " triangles in "
            << seconds << " s\n";
#if !defined(__SANITIZE_ADDRESS__) && !defined(__OPTIMIZE__)
  GTEST_SKIP() << "timing is only checked in optimised builds";
#elif !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(seconds, 1.0);
#endif
}

// Issue 10: refinement of the cut cells leaves fewer than half as many triangles under 10
// degrees that the input does not force (TriangleQuality.h) as ear clipping, over many random
// polygons with holes and dense trims at coarse and fine lattices, and the meshes stay exact.
// (The goal, at most 0.5 % on every input, is not reached: what is left lies on cell
// sides, which refinement may not split; the figures are printed.)
TEST(LatticeTriangulator, RefinementRemovesSliversThatTheInputDoesNotForce)
{
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0, worstOff = 0.0;
  std::size_t smallOn = 0, smallOff = 0;
  for (int c = 0; c < 60; ++c)
  {
    const Domain d{ 0.0, 1.0, 0.0, 1.0 };
    std::vector<Loop> loops = { RandomStar(rng, 0.5, 0.5, 0.3, 0.49, 50 + c * 20) };
    for (int h = 0; h < 4; ++h)
    {
      const double a = 2.0 * Pi * h / 4.0;
      loops.push_back(RandomStar(rng, 0.5 + 0.12 * std::cos(a), 0.5 + 0.12 * std::sin(a), 0.005,
        0.05, 5 + static_cast<int>(unit(rng) * 30)));
    }
    const int n = c % 3 == 0 ? 16 : c % 3 == 1 ? 64 : 97;
    const int nv = c % 3 == 2 ? 61 : n;
    for (const double angle : { 0.0, 20.0 })
    {
      const TriangulationRun run = Triangulate(d, n, nv, loops, angle);
      ASSERT_TRUE(run.Diagnostics.Ok());
      const lattice::PlanarMesh& mesh = run.Mesh;
      const meshchecks::Report check =
        meshchecks::CheckMesh(mesh, d, n, nv, loops, NestedArea(loops));
      EXPECT_TRUE(check.Failures.empty()) << "case " << c << " angle " << angle << check.Text();
      const lattice::QualityReport q =
        lattice::MeasureQuality(mesh, lattice::Lattice(d, n, nv), lattice::QualityOptions());
      (angle > 0.0 ? smallOn : smallOff) += q.SmallNotForced();
      double& w = angle > 0.0 ? worst : worstOff;
      w = std::max(w, q.ShareSmallNotForced());
    }
  }
  std::cout << "small triangles not forced: " << smallOff << " by ear clipping (worst input "
            << worstOff << " %), " << smallOn << " refined (worst " << worst << " %)\n";
  EXPECT_LT(2 * smallOn, smallOff);
}
