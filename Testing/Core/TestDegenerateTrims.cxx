// Trims in degenerate positions: vertices on lattice lines and nodes, edges along lattice
// lines, tangencies, loops on the domain border. Same invariants as the generic tests.
#include "MeshChecks.h"
#include "Predicates.h"
#include "TriangulateDomain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>

using lattice::Domain;
using lattice::Loop;
using lattice::Vec2;

namespace
{
double NestedArea(const std::vector<Loop>& loops)
{
  double area = 0.0;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    // Depth from a point just inside loop l: the centroid of its first ear-free triangle is
    // not needed for convex loops, which is all this file uses.
    Vec2 c{ 0, 0 };
    for (const Vec2& p : loops[l].Points)
    {
      c.u += p.u / loops[l].Points.size();
      c.v += p.v / loops[l].Points.size();
    }
    int depth = 0;
    for (std::size_t m = 0; m < loops.size(); ++m)
      if (m != l && meshchecks::EvenOddInside(c, { loops[m] }))
        ++depth;
    const double a = std::abs(meshchecks::Shoelace(loops[l].Points));
    area += depth % 2 == 0 ? a : -a;
  }
  return area;
}

int Cases = 0;
int Exact = 0;

void Check(const Domain& d, int nu, int nv, const std::vector<Loop>& loops, double area,
  const std::string& what)
{
  lattice::MeshOptions options;
  options.Domain = d;
  options.NU = nu;
  options.NV = nv;
  lattice::PlanarMesh mesh;
  lattice::Diagnostics diagnostics;
  lattice::TriangulateDomain(options, loops, mesh, diagnostics);
  ASSERT_TRUE(diagnostics.Ok()) << what << ": " << diagnostics.Errors.front();
  const auto report = meshchecks::CheckMesh(mesh, d, nu, nv, loops, area);
  ++Cases;
  Exact += report.Failures.empty() ? 1 : 0;
  EXPECT_TRUE(report.Failures.empty()) << what << " at " << nu << "x" << nv << ":\n"
                                       << report.Text();
}

Loop Poly(std::initializer_list<Vec2> pts)
{
  return Loop{ std::vector<Vec2>(pts) };
}

// Convex hull (counter-clockwise, no collinear points) of points.
Loop Hull(std::vector<Vec2> p)
{
  std::sort(p.begin(), p.end(),
    [](const Vec2& a, const Vec2& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b)
  { return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u); };
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;)
  {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  h.resize(k > 0 ? k - 1 : 0);
  return Loop{ h };
}
}

TEST(DegenerateTrims, SquareAlongLatticeLines)
{
  const Domain d{ 0, 1, 0, 1 };
  const std::vector<Loop> loops = { Poly(
    { { 0.25, 0.25 }, { 0.75, 0.25 }, { 0.75, 0.75 }, { 0.25, 0.75 } }) };
  for (int n : { 1, 2, 3, 4, 8, 16 })
    Check(d, n, n, loops, 0.25, "square on lattice lines");
}

TEST(DegenerateTrims, LoopIsTheDomainBorder)
{
  const Domain d{ -1, 2, 0, 1 };
  // The outer loop is the domain border; a hole touches it at one vertex.
  const std::vector<Loop> loops = { Poly({ { -1, 0 }, { 2, 0 }, { 2, 1 }, { -1, 1 } }),
    Poly({ { -1, 0.5 }, { 0.5, 0.25 }, { 0.5, 0.75 } }) };
  for (int n : { 1, 2, 6, 8, 9 })
    Check(d, n, n, loops, 3.0 - 0.375, "domain border with a touching hole");
}

TEST(DegenerateTrims, DiamondThroughNodes)
{
  const Domain d{ 0, 1, 0, 1 };
  const std::vector<Loop> loops = { Poly({ { 0.5, 0 }, { 1, 0.5 }, { 0.5, 1 }, { 0, 0.5 } }),
    Poly({ { 0.5, 0.25 }, { 0.75, 0.5 }, { 0.5, 0.75 }, { 0.25, 0.5 } }) };
  // With n = 12 the rounded nodes k/12 miss the diagonals by 1e-17: the crossings there must
  // still become the nodes, or needle triangles appear.
  for (int n : { 1, 2, 4, 8, 12, 16 })
    Check(d, n, n, loops, 0.5 - 0.125, "diamond through nodes");
}

TEST(DegenerateTrims, VertexTouchesLatticeLine)
{
  // Triangles whose apex touches a lattice line from either side, as outer loop and as hole.
  const Domain d{ 0, 1, 0, 1 };
  const Loop apexRight = Poly({ { 0.1, 0.3 }, { 0.5, 0.4 }, { 0.1, 0.45 } }); // touches u=0.5
  const Loop apexLeft = Poly({ { 0.9, 0.6 }, { 0.5, 0.7 }, { 0.9, 0.8 } });   // touches u=0.5
  const Loop apexUp = Poly({ { 0.6, 0.1 }, { 0.8, 0.1 }, { 0.7, 0.25 } });    // touches v=0.25
  const Loop outer = Poly({ { 0.05, 0.05 }, { 0.95, 0.05 }, { 0.95, 0.95 }, { 0.05, 0.95 } });
  for (int n : { 2, 4 })
  {
    Check(d, n, n, { apexRight }, NestedArea({ apexRight }), "apex touching from the left");
    Check(d, n, n, { apexLeft }, NestedArea({ apexLeft }), "apex touching from the right");
    Check(d, n, n, { apexUp }, NestedArea({ apexUp }), "apex touching from below");
    const std::vector<Loop> holes = { outer, apexRight, apexLeft, apexUp };
    Check(d, n, n, holes, NestedArea(holes), "holes touching lattice lines");
  }
}

TEST(DegenerateTrims, HoleTouchingOuterLoopAtAVertex)
{
  const Domain d{ 0, 1, 0, 1 };
  const std::vector<Loop> loops = { Poly(
                                      { { 0.1, 0.1 }, { 0.9, 0.1 }, { 0.9, 0.9 }, { 0.1, 0.9 } }),
    Poly({ { 0.1, 0.5 }, { 0.4, 0.3 }, { 0.4, 0.7 } }) };
  for (int n : { 1, 3, 7 })
    Check(d, n, n, loops, NestedArea(loops), "hole touching the outer loop");
}

TEST(DegenerateTrims, RandomConvexLoopsSnappedToTheLattice)
{
  // Vertices on a grid twice as fine as the lattice: half of them lie on lattice lines, a
  // quarter on nodes, and hull edges often run along lattice lines or through nodes.
  std::mt19937_64 rng(38);
  const int sizes[] = { 1, 2, 4, 8, 16 };
  Cases = Exact = 0;
  for (int c = 0; c < 2000; ++c)
  {
    const int n = sizes[c % 5];
    const int grid = 2 * n;
    std::uniform_int_distribution<int> coord(0, grid);
    const Domain d{ 0, 1, 0, 1 };
    auto snapped = [&](int lo, int hi)
    {
      std::uniform_int_distribution<int> k(lo, hi);
      return static_cast<double>(k(rng)) / grid;
    };
    std::vector<Vec2> pts;
    for (int k = 0; k < 3 + c % 7; ++k)
      pts.push_back({ snapped(0, grid), snapped(0, grid) });
    Loop outer = Hull(pts);
    if (outer.Points.size() < 3)
      continue;
    std::vector<Loop> loops = { outer };
    double area = std::abs(meshchecks::Shoelace(outer.Points));
    // An optional hole: a hull of points strictly inside the outer hull's bounding box,
    // kept only when all its vertices are strictly inside the outer loop.
    if (c % 3 == 0 && grid >= 4)
    {
      std::vector<Vec2> hp;
      for (int k = 0; k < 4; ++k)
        hp.push_back({ snapped(1, grid - 1), snapped(1, grid - 1) });
      Loop hole = Hull(hp);
      bool inside = hole.Points.size() >= 3;
      for (const Vec2& p : hole.Points)
      {
        // Strictly inside a convex CCW loop: positive orientation against every edge.
        for (std::size_t e = 0; e < outer.Points.size() && inside; ++e)
        {
          const Vec2& a = outer.Points[e];
          const Vec2& b = outer.Points[(e + 1) % outer.Points.size()];
          inside = (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u) > 0;
        }
      }
      if (inside)
      {
        std::reverse(hole.Points.begin(), hole.Points.end());
        loops.push_back(hole);
        area -= std::abs(meshchecks::Shoelace(hole.Points));
      }
    }
    if (std::getenv("LT_DUMP_CASE") && std::atoi(std::getenv("LT_DUMP_CASE")) == c)
    {
      for (const Loop& l : loops)
      {
        std::cout << "loop:";
        for (const Vec2& p : l.Points)
          std::cout << " (" << p.u << "," << p.v << ")";
        std::cout << "\n";
      }
    }
    Check(d, n, n, loops, area, "snapped case " + std::to_string(c));
  }
  std::cout << "snapped convex loops: " << Exact << " of " << Cases << " exact\n";
  EXPECT_EQ(Exact, Cases);
}

TEST(DegenerateTrims, CrossingAndOverlappingLoopsUseEvenOdd)
{
  const Domain d{ 0, 1, 0, 1 };
  // A bowtie, two overlapping squares (their intersection is outside), a square with an
  // edge folded back (zero-width spike) and two holes sharing an edge.
  const std::vector<std::vector<Loop>> sets = {
    { Poly({ { 0.1, 0.1 }, { 0.9, 0.9 }, { 0.9, 0.1 }, { 0.1, 0.9 } }) },
    { Poly({ { 0.1, 0.1 }, { 0.6, 0.1 }, { 0.6, 0.6 }, { 0.1, 0.6 } }),
      Poly({ { 0.4, 0.4 }, { 0.9, 0.4 }, { 0.9, 0.9 }, { 0.4, 0.9 } }) },
    { Poly({ { 0.1, 0.1 }, { 0.9, 0.1 }, { 0.9, 0.5 }, { 0.3, 0.5 }, { 0.9, 0.5 }, { 0.9, 0.9 },
      { 0.1, 0.9 } }) },
    { Poly({ { 0.05, 0.05 }, { 0.95, 0.05 }, { 0.95, 0.95 }, { 0.05, 0.95 } }),
      Poly({ { 0.2, 0.2 }, { 0.5, 0.2 }, { 0.5, 0.7 }, { 0.2, 0.7 } }),
      Poly({ { 0.5, 0.3 }, { 0.8, 0.3 }, { 0.8, 0.6 }, { 0.5, 0.6 } }) },
    // Found by the fuzzer: folds along v = 1/3 and crossings computed 6e-17 off the lines.
    { Poly({ { 1, 2 / 3.0 }, { 1, 1 }, { 0, 0 }, { 1, 1 / 3.0 }, { 0, 1 / 3.0 },
      { 1 / 3.0, 2 / 3.0 }, { 0, 1 / 3.0 } }) },
    { Poly({ { 1, 2 / 3.0 }, { 1, 1 }, { 0, 1 / 3.0 }, { 1, 1 / 3.0 }, { 0, 1 / 3.0 },
      { 1 / 3.0, 2 / 3.0 }, { 2 / 3.0, 0 } }) },
    // Folds along lines that are straight only to rounding (u + v = 4/3 and u + v = 1 with
    // thirds in doubles), and crossings of one line with both sides of a fold.
    { Poly({ { 2 / 3.0, 0 }, { 1 / 3.0, 1 / 3.0 }, { 1, 1 / 3.0 }, { 1 / 3.0, 1 },
      { 2 / 3.0, 2 / 3.0 }, { 0, 1 }, { 0, 1 / 3.0 }, { 0, 0 } }) },
    { Poly({ { 0, 1 / 3.0 }, { 2 / 3.0, 1 / 3.0 }, { 2 / 3.0, 1 }, { 1 / 3.0, 2 / 3.0 },
      { 2 / 3.0, 1 / 3.0 }, { 0, 1 }, { 2 / 3.0, 2 / 3.0 }, { 1, 2 / 3.0 } }) },
  };
  const std::pair<int, int> resolutions[] = { { 1, 1 }, { 1, 2 }, { 2, 2 }, { 3, 3 }, { 5, 5 },
    { 8, 8 }, { 13, 13 } }; // 1 x 2 is where the fuzzer found its cases
  for (const auto& loops : sets)
    for (const auto& res : resolutions)
    {
      lattice::MeshOptions options;
      options.NU = res.first;
      options.NV = res.second;
      lattice::PlanarMesh mesh;
      lattice::Diagnostics diagnostics;
      lattice::TriangulateDomain(options, loops, mesh, diagnostics);
      ASSERT_TRUE(diagnostics.Ok());
      const auto report = meshchecks::CheckMesh(
        mesh, d, res.first, res.second, loops, meshchecks::EvenOddArea(loops), true);
      EXPECT_TRUE(report.Failures.empty()) << res.first << "x" << res.second << ":\n"
                                           << report.Text();
    }
}

TEST(DegenerateTrims, RandomPolygonsOnARoundedGrid)
{
  // Vertices on multiples of 1/6 and 1/9 (not representable in binary): collinear triples,
  // folds and coinciding crossings are frequent but hold only up to rounding.
  std::mt19937_64 rng(2718);
  int cases = 0, exact = 0;
  for (int c = 0; c < 1500; ++c)
  {
    const int grid = c % 2 == 0 ? 6 : 9;
    std::uniform_int_distribution<int> coordinate(0, grid);
    Loop loop;
    for (int k = 0; k < 4 + c % 8; ++k)
      loop.Points.push_back({ coordinate(rng) / static_cast<double>(grid),
        coordinate(rng) / static_cast<double>(grid) });
    const std::vector<Loop> loops = { loop };
    const int nu = 1 + c % 7, nv = 1 + (c / 7) % 5;
    if (std::getenv("LT_DUMP_CASE") && std::atoi(std::getenv("LT_DUMP_CASE")) == c)
    {
      for (const Vec2& p : loop.Points)
        std::cout << "{" << std::lround(p.u * grid) << "," << std::lround(p.v * grid) << "},";
      std::cout << " / " << grid << "\n";
    }
    lattice::MeshOptions options;
    options.NU = nu;
    options.NV = nv;
    lattice::PlanarMesh mesh;
    lattice::Diagnostics diagnostics;
    lattice::TriangulateDomain(options, loops, mesh, diagnostics);
    if (!diagnostics.Ok())
    {
      EXPECT_EQ(mesh.NumberOfTriangles(), 0u);
      continue; // fewer than 3 distinct points
    }
    const auto report = meshchecks::CheckMesh(
      mesh, { 0, 1, 0, 1 }, nu, nv, loops, meshchecks::EvenOddArea(loops), true);
    ++cases;
    exact += report.Failures.empty() ? 1 : 0;
    EXPECT_TRUE(report.Failures.empty()) << "case " << c << " at " << nu << "x" << nv << ":\n"
                                         << report.Text();
  }
  EXPECT_GT(cases, 1000);
  std::cout << "random polygons on a rounded grid: " << exact << " of " << cases << " exact\n";
}

TEST(DegenerateTrims, RandomSelfIntersectingPolygons)
{
  // Polygons through random points in random order cross themselves many times.
  std::mt19937_64 rng(1134);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  int cases = 0, exact = 0;
  for (int c = 0; c < 300; ++c)
  {
    Loop loop;
    for (int k = 0; k < 4 + c % 9; ++k)
      loop.Points.push_back({ unit(rng), unit(rng) });
    const std::vector<Loop> loops = { loop };
    const int n = 1 + c % 23;
    if (std::getenv("LT_DUMP_CASE") && std::atoi(std::getenv("LT_DUMP_CASE")) == c)
    {
      std::cout.precision(17);
      for (const Vec2& p : loop.Points)
        std::cout << "{" << p.u << "," << p.v << "},";
      std::cout << "\n";
    }
    lattice::MeshOptions options;
    options.NU = options.NV = n;
    lattice::PlanarMesh mesh;
    lattice::Diagnostics diagnostics;
    lattice::TriangulateDomain(options, loops, mesh, diagnostics);
    ASSERT_TRUE(diagnostics.Ok());
    const auto report = meshchecks::CheckMesh(
      mesh, { 0, 1, 0, 1 }, n, n, loops, meshchecks::EvenOddArea(loops), true);
    ++cases;
    exact += report.Failures.empty() ? 1 : 0;
    EXPECT_TRUE(report.Failures.empty()) << "case " << c << " at " << n << "x" << n << ":\n"
                                         << report.Text();
  }
  std::cout << "random self-intersecting polygons: " << exact << " of " << cases << " exact\n";
}

TEST(DegenerateTrims, LoopsLeavingTheDomainAreClipped)
{
  struct Case
  {
    std::vector<Loop> Loops;
    double Area;
  };
  const std::vector<Case> cases = {
    { { Poly({ { -0.5, -0.5 }, { 0.5, -0.5 }, { 0.5, 0.5 }, { -0.5, 0.5 } }) }, 0.25 },
    { { Poly({ { -1, 0.25 }, { 2, 0.25 }, { 2, 0.5 }, { -1, 0.5 } }) }, 0.25 }, // a band
    { { Poly({ { -1, -1 }, { 2, -1 }, { 2, 2 }, { -1, 2 } }),                   // all of it
        Poly({ { 0.2, 0.2 }, { 0.4, 0.2 }, { 0.4, 0.4 }, { 0.2, 0.4 } }) },
      1.0 - 0.04 },
    { { Poly({ { 0.5, -0.3 }, { 1.3, 0.5 }, { 0.5, 1.3 }, { -0.3, 0.5 } }) }, 1.0 - 4 * 0.02 },
  };
  for (const Case& c : cases)
  {
    for (int n : { 1, 3, 8 })
    {
      lattice::MeshOptions options;
      options.NU = options.NV = n;
      lattice::PlanarMesh mesh;
      lattice::Diagnostics diagnostics;
      lattice::TriangulateDomain(options, c.Loops, mesh, diagnostics);
      ASSERT_TRUE(diagnostics.Ok());
      ASSERT_FALSE(diagnostics.Warnings.empty());
      EXPECT_NE(diagnostics.Warnings.front().find("clipped"), std::string::npos);
      double area = 0.0;
      for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
        area += 0.5 *
          lattice::Orient(mesh.Points[mesh.Triangles[3 * t]],
            mesh.Points[mesh.Triangles[3 * t + 1]], mesh.Points[mesh.Triangles[3 * t + 2]]);
      EXPECT_NEAR(area, c.Area, 1e-12) << n;
      for (const Vec2& p : mesh.Points)
        EXPECT_TRUE(p.u >= 0 && p.u <= 1 && p.v >= 0 && p.v <= 1);
    }
  }
  // Entirely outside: ignored with a warning, empty mesh.
  lattice::MeshOptions options;
  lattice::PlanarMesh mesh;
  lattice::Diagnostics diagnostics;
  const std::vector<Loop> outside = { Poly({ { 2, 2 }, { 3, 2 }, { 3, 3 } }) };
  lattice::TriangulateDomain(options, outside, mesh, diagnostics);
  EXPECT_TRUE(diagnostics.Ok());
  EXPECT_EQ(mesh.NumberOfTriangles(), 0u);
  EXPECT_NE(diagnostics.Warnings.front().find("outside"), std::string::npos);
}

TEST(DegenerateTrims, NearlyClosedLoopsAreClosed)
{
  // The last point misses the first by 1e-11: with the default tolerance it is the same loop
  // as the closed one; with none, that point stays a vertex of the mesh.
  const Loop closed = Poly({ { 0.2, 0.2 }, { 0.8, 0.2 }, { 0.8, 0.8 }, { 0.2, 0.8 } });
  Loop open = closed;
  open.Points.push_back({ 0.2 + 1e-11, 0.2 });
  lattice::MeshOptions options;
  options.NU = options.NV = 5;
  lattice::PlanarMesh a, b, c;
  lattice::Diagnostics da, db, dc;
  const std::vector<Loop> closedSet = { closed }, openSet = { open };
  lattice::TriangulateDomain(options, closedSet, a, da);
  lattice::TriangulateDomain(options, openSet, b, db);
  EXPECT_TRUE(a.Points == b.Points);
  EXPECT_TRUE(a.Triangles == b.Triangles);
  options.LoopTolerance = 0.0;
  lattice::TriangulateDomain(options, openSet, c, dc);
  const Vec2 stray{ 0.2 + 1e-11, 0.2 };
  EXPECT_EQ(std::count(a.Points.begin(), a.Points.end(), stray), 0);
  EXPECT_EQ(std::count(c.Points.begin(), c.Points.end(), stray), 1);
  options.LoopTolerance = 0.5;
  lattice::TriangulateDomain(options, openSet, c, dc);
  EXPECT_FALSE(dc.Ok());
  EXPECT_NE(dc.Errors.front().find("loop tolerance"), std::string::npos);
}

TEST(DegenerateTrims, NodeSnappingRemovesNearNodePairsAndKeepsTheMeshExact)
{
  // Random convex loops: with snapping, the mesh stays exact, and pairs of a lattice node and
  // a mesh point on the same lattice line closer than the snap distance (the source of
  // slivers) all but disappear.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double snap = 0.2;
  int closeWithout = 0, closeWith = 0;
  for (int c = 0; c < 200; ++c)
  {
    const int n = 3 + c % 29;
    std::vector<Vec2> pts;
    for (int k = 0; k < 12; ++k)
      pts.push_back({ 0.05 + 0.9 * unit(rng), 0.05 + 0.9 * unit(rng) });
    const std::vector<Loop> loops = { Hull(pts) };
    for (double fraction : { 0.0, snap })
    {
      lattice::MeshOptions options;
      options.NU = options.NV = n;
      options.NodeSnapFraction = fraction;
      lattice::PlanarMesh mesh;
      lattice::Diagnostics diagnostics;
      lattice::TriangulateDomain(options, loops, mesh, diagnostics);
      ASSERT_TRUE(diagnostics.Ok());
      const auto report = meshchecks::CheckMesh(mesh, { 0, 1, 0, 1 }, n, n, loops,
        std::abs(meshchecks::Shoelace(loops[0].Points)), false, fraction);
      EXPECT_TRUE(report.Failures.empty()) << "case " << c << " snap " << fraction << ":\n"
                                           << report.Text();
      const double h = 1.0 / n;
      int close = 0;
      for (const Vec2& p : mesh.Points)
      {
        const double i = std::round(p.u * n), j = std::round(p.v * n);
        if (std::abs(p.u - i * h) > 1e-15 || std::abs(p.v - j * h) > 1e-15)
          continue; // not a lattice node
        for (const Vec2& q : mesh.Points)
        {
          const double d = std::hypot(q.u - p.u, q.v - p.v);
          close += (q.u == p.u || q.v == p.v) && d > 0 && d < snap * h * 0.999 ? 1 : 0;
        }
      }
      (fraction == 0.0 ? closeWithout : closeWith) += close;
    }
  }
  std::cout << "node/trim pairs closer than " << snap << " cell: " << closeWithout
            << " without snapping, " << closeWith << " with\n";
  EXPECT_GT(closeWithout, 50);
  EXPECT_LT(closeWith * 10, closeWithout);
}
