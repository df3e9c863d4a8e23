// The pipeline's stages alone and together: each stage's output checked on its own, the
// stages composed by hand equal to TriangulateDomain, MeshTrimmedSurface's report; the shared
// kernel (predicates, tolerances, parallel loop, options).
#include "CellClipper.h"
#include "Memory.h"
#include "MeshTrimmedSurface.h"
#include "Parallel.h"
#include "Predicates.h"
#include "Tolerances.h"
#include "TriangulateDomain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

using lattice::Domain;
using lattice::Loop;
using lattice::Vec2;

namespace
{
Loop Square(double u0, double v0, double u1, double v1)
{
  return Loop{ { { u0, v0 }, { u1, v0 }, { u1, v1 }, { u0, v1 } } };
}

double PlanarArea(const lattice::PlanarMesh& mesh)
{
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
    area += 0.5 *
      lattice::Orient(mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t])],
        mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + 1])],
        mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + 2])]);
  return area;
}
}

TEST(Pipeline, TracingGivesChainsPerCellAndCrossingsPerLine)
{
  // A square from (0.1, 0.1) to (0.6, 0.6) on a 4 x 4 lattice of the unit square: it crosses
  // u = 0.25, 0.5 and v = 0.25, 0.5 twice each.
  const lattice::Lattice grid(Domain{ 0, 1, 0, 1 }, 4, 4);
  const std::vector<Loop> loops = { Square(0.1, 0.1, 0.6, 0.6) };
  const lattice::TracedLoops traced = lattice::TraceLoops(grid, loops);
  // Horizontal lines 1 and 2 are crossed in columns 0 and 2 (left and right side).
  for (int j : { 1, 2 })
  {
    const lattice::Span<const int> columns = traced.CrossingColumns(j);
    ASSERT_EQ(columns.size(), 2u) << j;
    EXPECT_EQ(columns[0], 0);
    EXPECT_EQ(columns[1], 2);
    EXPECT_FALSE(traced.NodeInside(0, j));
    EXPECT_TRUE(traced.NodeInside(1, j));
    EXPECT_TRUE(traced.NodeInside(2, j));
    EXPECT_FALSE(traced.NodeInside(3, j));
  }
  EXPECT_TRUE(traced.CrossingColumns(0).empty());
  EXPECT_TRUE(traced.CrossingColumns(3).empty());
  // Corner cells hold one chain, the middle cell (1, 1) none; the loop visits 8 cells.
  std::size_t chains = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
    {
      const auto inCell = traced.ChainsInCell(grid.CellIndex(i, j));
      chains += inCell.size();
      const bool ring = i <= 2 && j <= 2 && !(i == 1 && j == 1);
      EXPECT_EQ(inCell.size(), ring ? 1u : 0u) << i << " " << j;
      for (const lattice::Chain& c : inCell)
      {
        EXPECT_EQ(c.Cell, grid.CellIndex(i, j));
        EXPECT_FALSE(c.Closed);
        EXPECT_GE(traced.PointsOf(c).size(), 2u);
      }
    }
  EXPECT_EQ(chains, 8u);
  // 4 vertices and 8 crossings, each a point of its own on a lattice edge or inside a cell.
  EXPECT_EQ(traced.NumberOfExtraPoints(), 12u);
  EXPECT_EQ(traced.AllEdgePoints().size(), 8u);
}

// Node snapping judges the moves no earlier move can affect in parallel and the rest in order:
// the result must not depend on the threads. Loops with many vertices close to lattice nodes
// (so that neighbouring nodes move, and later moves see earlier ones). That it is the old
// all-in-order choice the mesh fingerprints check (judging every move alone changes 22 of them).
TEST(Pipeline, NodeSnappingInParallelIsTheSerialChoice)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const lattice::ParallelFor threads = lattice::ThreadParallelFor(3);
  int neighbourMoves = 0, moves = 0;
  for (int seed = 0; seed < 40; ++seed)
  {
    const int n = 24 + seed % 7;
    const lattice::Lattice grid(Domain{ 0, 1, 0, 1 }, n, n);
    Loop loop;
    const int vertices = 40 + 3 * seed;
    for (int k = 0; k < vertices; ++k)
    {
      const double a = 2.0 * 3.14159265358979323846 * (k + 0.5 * unit(random)) / vertices;
      const double r = 0.2 + 0.25 * unit(random);
      Vec2 p{ 0.5 + r * std::cos(a), 0.5 + r * std::sin(a) };
      if (k % 2 == 0) // next to the nearest node, within 0.08 of a cell
      {
        const double i = std::round(p.u * n), j = std::round(p.v * n);
        p = { (i + 0.08 * (2.0 * unit(random) - 1.0)) / n,
          (j + 0.08 * (2.0 * unit(random) - 1.0)) / n };
      }
      loop.Points.push_back(p);
    }
    const std::vector<Loop> loops = { loop };
    std::vector<Loop> prepared;
    lattice::Diagnostics diagnostics;
    lattice::PrepareLoops(loops, Domain{ 0, 1, 0, 1 }, prepared, diagnostics, 1e-10);
    ASSERT_TRUE(diagnostics.Ok()) << seed;
    lattice::SnapToLatticeLines(grid, prepared);
    const lattice::TracedLoops traced = lattice::TraceLoops(grid, prepared);
    const lattice::NodeAliases serial = lattice::SnapNodes(traced, 0.2);
    const lattice::NodeAliases parallel = lattice::SnapNodes(traced, 0.2, threads);
    ASSERT_EQ(serial.NumberOfMoves(), parallel.NumberOfMoves()) << seed;
    moves += static_cast<int>(serial.NumberOfMoves());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        const std::int64_t node = grid.NodeIndex(i, j);
        ASSERT_EQ(serial.Of(node), parallel.Of(node)) << seed << " node " << i << " " << j;
        if (serial.Of(node) != node && i + 1 <= n &&
          serial.Of(grid.NodeIndex(i + 1, j)) != grid.NodeIndex(i + 1, j))
          ++neighbourMoves;
      }
    const auto a = serial.CellsWithMovedCornersSorted();
    const auto b = parallel.CellsWithMovedCornersSorted();
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << seed;
  }
  EXPECT_GT(moves, 200);
  EXPECT_GT(neighbourMoves, 5); // moves next to moves: the in-order path was taken
}

TEST(Pipeline, NodeSnappingMovesOnlyNearNodesAndReturnsItsResult)
{
  const lattice::Lattice grid(Domain{ 0, 1, 0, 1 }, 4, 4);
  // Crossings at u = 0.26 on line v = 0.25 (near node (1, 1)) and far from every node.
  const std::vector<Loop> near = { Square(0.26, 0.1, 0.6, 0.6) };
  const lattice::TracedLoops traced = lattice::TraceLoops(grid, near);
  const lattice::NodeAliases none = lattice::SnapNodes(traced, 0.0);
  EXPECT_TRUE(none.Empty());
  const lattice::NodeAliases moved = lattice::SnapNodes(traced, 0.1);
  EXPECT_GE(moved.NumberOfMoves(), 1u);
  const std::int64_t node = grid.NodeIndex(1, 1);
  EXPECT_NE(moved.Of(node), node);
  EXPECT_EQ(moved.Of(grid.NodeIndex(3, 3)), grid.NodeIndex(3, 3));
  EXPECT_TRUE(moved.MovedCorner(grid.CellIndex(0, 0)));
  EXPECT_TRUE(moved.MovedCorner(grid.CellIndex(1, 1)));
  EXPECT_FALSE(moved.MovedCorner(grid.CellIndex(3, 3)));
  // The moved node sits on the trim point it was moved to.
  EXPECT_EQ(traced.Point(moved.Of(node)).v, grid.V(1));
  EXPECT_NEAR(traced.Point(moved.Of(node)).u, 0.26, 1e-15);
}

TEST(Pipeline, StagesComposedByHandEqualTriangulateDomain)
{
  const std::vector<Loop> loops = { Square(0.05, 0.05, 0.95, 0.9), Square(0.26, 0.3, 0.61, 0.52) };
  lattice::MeshOptions options;
  options.NU = 9;
  options.NV = 7;
  lattice::PlanarMesh whole;
  lattice::Diagnostics diagnostics;
  lattice::TriangulateDomain(options, loops, whole, diagnostics);
  ASSERT_TRUE(diagnostics.Ok());

  std::vector<Loop> prepared;
  lattice::PrepareLoops(loops, options.Domain, prepared, diagnostics, options.LoopTolerance);
  const lattice::Lattice grid(options.Domain, options.NU, options.NV);
  lattice::SnapToLatticeLines(grid, prepared);
  const lattice::TracedLoops traced = lattice::TraceLoops(grid, prepared);
  const lattice::NodeAliases nodes = lattice::SnapNodes(traced, options.NodeSnapFraction);
  const lattice::SidePoints sides = lattice::SplitCellSides(traced, nodes, traced.NumberOfIds());
  lattice::CellTriangles<std::int64_t> cells;
  ASSERT_TRUE(lattice::ClipAndTriangulateCells(traced, nodes, options, cells, &sides));
  lattice::PlanarMesh byHand;
  lattice::CompactPoints(traced, cells, byHand);
  EXPECT_TRUE(byHand.Points == whole.Points);
  EXPECT_TRUE(byHand.Triangles == whole.Triangles);
  EXPECT_TRUE(byHand.TriangleCells == whole.TriangleCells);
  EXPECT_NEAR(PlanarArea(byHand), 0.9 * 0.85 - 0.35 * 0.22, 1e-14);
}

TEST(Pipeline, CellClipperGivesTheCellPolygonWithItsHole)
{
  // A hole inside one cell: the cell's polygon is its four corners with the hole.
  const lattice::Lattice grid(Domain{ 0, 1, 0, 1 }, 2, 2);
  std::vector<Loop> loops = { Square(0, 0, 1, 1), Square(0.1, 0.1, 0.2, 0.3) };
  std::vector<Loop> prepared;
  lattice::Diagnostics d;
  lattice::PrepareLoops(loops, grid.GetDomain(), prepared, d);
  const lattice::TracedLoops traced = lattice::TraceLoops(grid, prepared);
  const lattice::NodeAliases nodes;
  lattice::CellClipper clipper(traced, nodes);
  lattice::CellPolygons polygons;
  clipper.Clip(0, 0, traced.ChainsInCell(grid.CellIndex(0, 0)), true, polygons);
  ASSERT_EQ(polygons.Outers.size(), 1u);
  ASSERT_EQ(polygons.Holes[0].size(), 1u);
  EXPECT_NEAR(lattice::SignedArea(polygons.Outers[0]), 0.25, 1e-15);
  EXPECT_NEAR(lattice::SignedArea(polygons.Holes[0][0]), -0.02, 1e-15);
}

TEST(Pipeline, MeshTrimmedSurfaceRunsEveryStageAndReports)
{
  const lattice::PlaneSurface plane;
  lattice::TrimInput trims;
  trims.Loops = { Square(0.1, 0.2, 0.7, 0.9) };
  lattice::MeshOptions options;
  options.NU = 10;
  options.NV = 10;
  options.ChordalDeviation = true;
  options.MinimumAngle = true;
  options.SinglePrecisionPoints = true;
  std::vector<double> progress;
  options.Progress = [&progress](double f)
  {
    progress.push_back(f);
    return true;
  };
  lattice::SurfaceMesh mesh;
  lattice::MeshReport report;
  ASSERT_TRUE(lattice::MeshTrimmedSurface(plane, trims, options, mesh, report));
  EXPECT_EQ(report.NU, 10);
  EXPECT_FALSE(report.LatticeChosen);
  ASSERT_TRUE(report.DeviationMeasured);
  EXPECT_EQ(report.Deviation.Max, 0.0); // a plane
  std::vector<std::string> stages;
  for (const auto& s : report.StageSeconds)
    stages.push_back(s.first);
  // The lattice is chosen first, so that trim curve samples keep clear of its lines.
  const std::vector<std::string> expected = { "choose lattice", "sample trim curves",
    "triangulate domain", "measure chordal deviation", "evaluate surface", "measure angles" };
  EXPECT_EQ(stages, expected);
  const std::size_t n = mesh.NumberOfTriangles();
  EXPECT_GT(n, 0u);
  EXPECT_EQ(mesh.ChordalDeviation.size(), n);
  EXPECT_EQ(mesh.MinimumAngle.size(), n);
  ASSERT_TRUE(std::holds_alternative<lattice::Buffer<float>>(mesh.Points));
  EXPECT_EQ(std::get<lattice::Buffer<float>>(mesh.Points).size(), 3 * mesh.NumberOfPoints());
  EXPECT_EQ(mesh.Normals.size(), 3 * mesh.NumberOfPoints());
  EXPECT_EQ(mesh.TCoords.size(), 2 * mesh.NumberOfPoints());
  ASSERT_TRUE(std::holds_alternative<lattice::PlanarMesh32>(mesh.Planar));
  for (float a : mesh.MinimumAngle)
    EXPECT_GT(a, 0.0f);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
}

TEST(Pipeline, BadOptionsAreErrorsNamingTheOption)
{
  struct Case
  {
    void (*Set)(lattice::MeshOptions&);
    const char* Message;
  };
  const Case cases[] = {
    { [](lattice::MeshOptions& o) { o.LoopTolerance = 0.5; }, "loop tolerance" },
    { [](lattice::MeshOptions& o) { o.LoopTolerance = std::nan(""); }, "loop tolerance" },
    { [](lattice::MeshOptions& o) { o.NodeSnapFraction = 0.46; }, "node snap fraction" },
    { [](lattice::MeshOptions& o) { o.ChordalTolerance = -1; }, "chordal tolerance" },
    { [](lattice::MeshOptions& o) { o.MaximumEdgeLength = -1; }, "maximum edge length" },
    { [](lattice::MeshOptions& o) { o.MaximumResolution = 0; }, "maximum resolution" },
    { [](lattice::MeshOptions& o) { o.NU = 0; }, "resolution must be at least 1 x 1" },
    { [](lattice::MeshOptions& o) { o.Domain.v1 = o.Domain.v0; }, "domain must be finite" },
  };
  for (const Case& c : cases)
  {
    lattice::MeshOptions options;
    c.Set(options);
    lattice::Diagnostics d;
    EXPECT_FALSE(options.Validate(d)) << c.Message;
    ASSERT_FALSE(d.Errors.empty()) << c.Message;
    EXPECT_NE(d.Errors.front().find(c.Message), std::string::npos) << d.Errors.front();
    const lattice::PlaneSurface plane;
    lattice::SurfaceMesh mesh;
    lattice::MeshReport report;
    EXPECT_FALSE(lattice::MeshTrimmedSurface(plane, {}, options, mesh, report));
    EXPECT_EQ(mesh.NumberOfTriangles(), 0u);
  }
  // An accuracy limit chooses the resolution: NU is not checked then.
  lattice::MeshOptions chosen;
  chosen.NU = 0;
  chosen.ChordalTolerance = 0.1;
  lattice::Diagnostics d;
  EXPECT_TRUE(chosen.Validate(d));
}

TEST(Kernel, ParallelForCoversTheRangeOnce)
{
  for (int threads : { 0, 1, 2, 3, 7 })
    for (std::size_t n : { 0u, 1u, 5u, 1000u, 100003u })
    {
      std::vector<std::atomic<int>> hits(n);
      lattice::RunParallel(lattice::ThreadParallelFor(threads), n, 16,
        [&hits](std::size_t begin, std::size_t end)
        {
          for (std::size_t k = begin; k < end; ++k)
            ++hits[k];
        });
      for (std::size_t k = 0; k < n; ++k)
        ASSERT_EQ(hits[k].load(), 1) << threads << " " << n << " " << k;
    }
  std::size_t calls = 0;
  lattice::RunParallel({}, 10, 1,
    [&calls](std::size_t begin, std::size_t end) { calls += (begin == 0 && end == 10) ? 1 : 100; });
  EXPECT_EQ(calls, 1u); // no ParallelFor: one serial call
}

TEST(Kernel, LoopPreparationRoundingCoversEveryLattice)
{
  // What loop preparation treats as one point must cover what the lattice stages do, on the
  // coarsest lattice (the domain itself as one cell) in both directions.
  const Domain domains[] = { { 0, 1, 0, 1 }, { -1e6, 1e6, 5, 6 }, { 1e-9, 2e-9, -3, 40 } };
  for (const Domain& d : domains)
  {
    const double loops = lattice::tolerance::DomainRounding(d.u0, d.u1, d.v0, d.v1);
    EXPECT_GE(loops, lattice::tolerance::LatticeRounding(d.u1 - d.u0, d.u0, d.u1));
    EXPECT_GE(loops, lattice::tolerance::LatticeRounding(d.v1 - d.v0, d.v0, d.v1));
  }
}

TEST(Kernel, PredicatesAgreeOnPointsAndRings)
{
  const std::vector<Vec2> square = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 0, 1 } };
  lattice::Ring ring;
  for (std::size_t k = 0; k < square.size(); ++k)
    ring.push_back({ static_cast<std::int64_t>(k), square[k] });
  EXPECT_EQ(lattice::SignedArea(square), 2.0);
  EXPECT_EQ(lattice::SignedArea(ring), 2.0);
  EXPECT_TRUE(lattice::PointInPolygon(Vec2{ 1, 0.5 }, square));
  EXPECT_TRUE(lattice::PointInPolygon(Vec2{ 1, 0.5 }, ring));
  EXPECT_FALSE(lattice::PointInPolygon(Vec2{ 3, 0.5 }, ring));
  // Half-open rule: a point on the shared edge of two squares is in exactly one of them.
  const std::vector<Vec2> right = { { 2, 0 }, { 4, 0 }, { 4, 1 }, { 2, 1 } };
  const Vec2 onEdge{ 2, 0.5 };
  EXPECT_NE(lattice::PointInPolygon(onEdge, square), lattice::PointInPolygon(onEdge, right));
  // Exact sign a hair off a line, where the fast orientation rounds to 0 or the wrong sign.
  const Vec2 a{ 0.1, 0.1 }, b{ 0.3, 0.3 };
  const Vec2 off{ 0.2, std::nextafter(0.2, 1.0) };
  EXPECT_GT(lattice::RobustOrient(a, b, off), 0.0);
  EXPECT_EQ(lattice::RobustOrient(Vec2{ 0, 0 }, Vec2{ 2, 2 }, Vec2{ 1, 1 }), 0.0);
  EXPECT_EQ(lattice::ConservativeSide(a, b, off), 0); // within rounding: collinear
  EXPECT_EQ(lattice::ConservativeSide(a, b, Vec2{ 0.2, 0.25 }), 1);
  EXPECT_TRUE(lattice::PointLess(Vec2{ 0, 5 }, Vec2{ 1, 0 }));
  EXPECT_TRUE(lattice::PointLess(Vec2{ 1, 0 }, Vec2{ 1, 2 }));
  EXPECT_FALSE(lattice::PointLess(Vec2{ 1, 2 }, Vec2{ 1, 2 }));
  EXPECT_TRUE(lattice::SegmentsMeet({ 0, 0 }, { 2, 2 }, { 0, 2 }, { 2, 0 }));
  EXPECT_FALSE(lattice::SegmentsMeet({ 0, 0 }, { 1, 1 }, { 1, 1 }, { 2, 0 })); // shared end
  EXPECT_TRUE(lattice::SegmentsMeet({ 0, 0 }, { 2, 0 }, { 1, 0 }, { 3, 0 }));  // overlap
  EXPECT_FALSE(lattice::SegmentsMeet({ 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 })); // apart
  EXPECT_EQ(lattice::OrientWithin(a, b, off, 1e-12), 0.0);
  EXPECT_NE(lattice::OrientWithin(a, b, Vec2{ 0.2, 0.25 }, 1e-12), 0.0);
}

TEST(Pipeline, AbortIsHonouredBetweenStages)
{
  // Abort at each point the pipeline reports progress: the run fails with "aborted" and the
  // mesh is empty, whichever stage it was in.
  const lattice::PlaneSurface plane;
  lattice::TrimInput trims;
  trims.Loops = { Square(0.1, 0.2, 0.7, 0.9) };
  for (double stopAt : { 0.0, 0.5, 0.7, 0.9 })
  {
    lattice::MeshOptions options;
    options.NU = options.NV = 200;
    options.ChordalDeviation = true;
    options.Progress = [stopAt](double f) { return f < stopAt; };
    lattice::SurfaceMesh mesh;
    lattice::MeshReport report;
    EXPECT_FALSE(lattice::MeshTrimmedSurface(plane, trims, options, mesh, report)) << stopAt;
    ASSERT_FALSE(report.Messages.Errors.empty()) << stopAt;
    EXPECT_EQ(report.Messages.Errors.back(), "aborted") << stopAt;
    EXPECT_EQ(mesh.NumberOfTriangles(), 0u) << stopAt;
  }
}

// Stage "split cell sides": points only on lattice edges between two cells that loops pass
// through (or on the domain border), strictly inside the edge and exactly on its line; each is
// a vertex of the mesh used by the triangles of every cell beside it (the mesh stays
// conforming), and a trim vertex hovering over the middle of a long edge gets points there.
namespace
{
// The planar stages up to "split cell sides", as TriangulateDomain runs them.
std::vector<Loop> PreparedLoops(
  const lattice::Lattice& grid, const lattice::MeshOptions& options, const std::vector<Loop>& loops)
{
  std::vector<Loop> prepared;
  lattice::Diagnostics diagnostics;
  lattice::PrepareLoops(loops, options.Domain, prepared, diagnostics, options.LoopTolerance);
  lattice::SnapToLatticeLines(grid, prepared);
  return prepared;
}

struct SplitSides
{
  SplitSides(const lattice::MeshOptions& options, const std::vector<Loop>& loops)
    : Grid(options.Domain, options.NU, options.NV)
    , Traced(lattice::TraceLoops(this->Grid, PreparedLoops(this->Grid, options, loops)))
    , Nodes(lattice::SnapNodes(this->Traced, options.NodeSnapFraction))
    , Sides(lattice::SplitCellSides(this->Traced, this->Nodes, this->Traced.NumberOfIds()))
  {
  }
  SplitSides(const SplitSides&) = delete; // Traced refers to Grid
  const lattice::Lattice Grid;
  const lattice::TracedLoops Traced;
  const lattice::NodeAliases Nodes;
  const lattice::SidePoints Sides;
};
} // namespace

TEST(Pipeline, SidePointsLieBetweenCutCellsAndBothCellsUseThem)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t checked = 0;
  for (int c = 0; c < 40; ++c)
  {
    Loop star;
    const int n = 8 + static_cast<int>(unit(rng) * 60);
    for (int k = 0; k < n; ++k)
    {
      const double a = 2.0 * 3.14159265358979 * (k + 0.4 * unit(rng)) / n;
      const double r = 0.2 + 0.25 * unit(rng);
      star.Points.push_back({ 0.5 + r * std::cos(a), 0.5 + r * std::sin(a) });
    }
    lattice::MeshOptions options;
    options.NU = 3 + c % 11;
    options.NV = 2 + c % 7;
    const std::vector<Loop> loops = { star };
    const SplitSides split(options, loops);
    const lattice::Lattice& grid = split.Grid;
    const lattice::TracedLoops& traced = split.Traced;
    const lattice::SidePoints& sides = split.Sides;
    lattice::Diagnostics diagnostics;
    lattice::PlanarMesh mesh;
    lattice::TriangulateDomain(options, loops, mesh, diagnostics);
    ASSERT_TRUE(diagnostics.Ok());
    for (const lattice::EdgePoint& e : sides.Points)
    {
      const bool vertical = (e.Edge & 1) == 0;
      const std::int64_t packed = e.Edge >> 1;
      const int line = static_cast<int>(packed >> 32);
      const int index = static_cast<int>(packed & 0xffffffff);
      const Vec2 p = sides.Positions[static_cast<std::size_t>(e.Id - sides.FirstId)];
      EXPECT_EQ(vertical ? p.u : p.v, vertical ? grid.U(line) : grid.V(line));
      const double lo = vertical ? grid.V(index) : grid.U(index);
      const double hi = vertical ? grid.V(index + 1) : grid.U(index + 1);
      EXPECT_TRUE(e.T > lo && e.T < hi);
      // The cells beside the edge: both on the lattice have chains and triangles at p.
      const int ai = vertical ? line - 1 : index, aj = vertical ? index : line - 1;
      const int bi = vertical ? line : index, bj = vertical ? index : line;
      const auto at = std::find(mesh.Points.begin(), mesh.Points.end(), p);
      const bool used = at != mesh.Points.end();
      for (const auto& [ci, cj] : { std::make_pair(ai, aj), std::make_pair(bi, bj) })
      {
        if (ci < 0 || cj < 0 || ci >= grid.NU() || cj >= grid.NV())
          continue;
        const std::int64_t cell = grid.CellIndex(ci, cj);
        EXPECT_FALSE(traced.ChainsInCell(cell).empty());
        if (!used)
          continue; // a piece outside the region: no polygon holds it
        const std::int64_t id = at - mesh.Points.begin();
        bool inCell = false;
        for (std::size_t t = 0; t < mesh.NumberOfTriangles() && !inCell; ++t)
          inCell = mesh.TriangleCells[t] == cell &&
            (mesh.Triangles[3 * t] == id || mesh.Triangles[3 * t + 1] == id ||
              mesh.Triangles[3 * t + 2] == id);
        EXPECT_TRUE(inCell) << "side point (" << p.u << ", " << p.v << ") unused by cell " << ci
                            << ", " << cj;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50u);

  // A trim vertex 0.02 above the middle of the edge v = 0.5 between cells (0,0) and (0,1) of a
  // 1 x 2 lattice, the loop crossing that edge near its ends.
  const std::vector<Loop> hover = { Loop{
    { { 0.02, 0.2 }, { 0.98, 0.2 }, { 0.98, 0.8 }, { 0.97, 0.8 }, { 0.97, 0.45 }, { 0.5, 0.52 },
      { 0.03, 0.45 }, { 0.03, 0.8 }, { 0.02, 0.8 } } } };
  lattice::MeshOptions options;
  options.NU = 1;
  options.NV = 2;
  const SplitSides split(options, hover);
  const auto onMiddleEdge = split.Sides.OnEdge(lattice::EdgeKey(false, 1, 0));
  EXPECT_GE(onMiddleEdge.size(), 1u);
}

// Buffers past Memory.h's large-block size take the huge-page path and are faulted in a chunk at
// a time: every way of growing (push_back, Append, resize, reserve then Append) must keep the
// values, across the small-to-large switch and across chunk boundaries, and the memory must go
// back through memory::Release (as VTK does with adopted arrays).
TEST(Pipeline, LargeBuffersKeepTheirValuesAcrossGrowth)
{
  const std::size_t large = 3 * lattice::memory::LargeBlockBytes / sizeof(std::int32_t);
  lattice::Buffer<std::int32_t> pushed;
  for (std::size_t k = 0; k < large; ++k)
    pushed.push_back(static_cast<std::int32_t>(k * 2654435761u));
  lattice::Buffer<std::int32_t> appended;
  std::vector<std::int32_t> block(12345);
  while (appended.size() < large)
  {
    for (std::size_t k = 0; k < block.size(); ++k)
      block[k] = static_cast<std::int32_t>((appended.size() + k) * 2654435761u);
    appended.Append(block.data(), block.size());
  }
  lattice::Buffer<std::int32_t> sized;
  sized.resize(large);
  for (std::size_t k = 0; k < large; ++k)
    sized[k] = static_cast<std::int32_t>(k * 2654435761u);
  lattice::Buffer<std::int32_t> reserved;
  reserved.reserve(large);
  reserved.Append(large, 0);
  for (std::size_t k = 0; k < large; ++k)
    reserved[k] = static_cast<std::int32_t>(k * 2654435761u);
  for (const lattice::Buffer<std::int32_t>* b : { &pushed, &appended, &sized, &reserved })
  {
    ASSERT_GE(b->size(), large);
    for (std::size_t k = 0; k < b->size(); ++k)
      ASSERT_EQ((*b)[k], static_cast<std::int32_t>(k * 2654435761u)) << k;
  }
  // Copies and moves keep them too; released memory goes back through memory::Release.
  lattice::Buffer<std::int32_t> copy = pushed;
  EXPECT_TRUE(copy == pushed);
  lattice::Buffer<std::int32_t> moved = std::move(copy);
  EXPECT_TRUE(moved == pushed);
  lattice::memory::Release(moved.Release());
  EXPECT_TRUE(moved.empty());
  moved.push_back(5);
  EXPECT_EQ(moved[0], 5);
}

namespace
{
std::size_t WholePages(std::size_t bytes)
{
  return (bytes + lattice::memory::SmallPageBytes - 1) / lattice::memory::SmallPageBytes *
    lattice::memory::SmallPageBytes;
}

void Fill(void* block, std::size_t bytes, unsigned char value)
{
  std::memset(block, value, bytes);
}

// Restores the idle limit and empties the idle blocks, whatever the test did.
struct IdleLimitGuard
{
  std::size_t Saved = lattice::memory::GetIdleLimit();
  ~IdleLimitGuard()
  {
    lattice::memory::SetIdleLimit(this->Saved);
    lattice::memory::ReleaseIdle();
  }
};
} // namespace

// Released large blocks are reused by the next allocation of about their size, and never raise
// the peak: an allocation that no idle block fits frees them all first; the idle bytes stay
// within the limit; small blocks and null pass straight through.
TEST(Memory, IdleBlocksAreReusedWithinTheirLimit)
{
  if (!lattice::memory::HugePagesAvailable())
    GTEST_SKIP() << "no transparent huge pages here: large blocks are plain malloc";
  namespace memory = lattice::memory;
  IdleLimitGuard guard;
  memory::ReleaseIdle();
  memory::SetIdleLimit(std::size_t(64) << 20);
  const std::size_t live = memory::GetUsage().Live;
  auto withinPeak = [&]
  {
    const memory::Usage usage = memory::GetUsage();
    EXPECT_LE(usage.Live + usage.Idle, usage.LivePeak);
  };
  const std::size_t three = (std::size_t(3) << 20) + 5;
  void* a = memory::Allocate(three);
  ASSERT_NE(a, nullptr);
  Fill(a, three, 1);
  EXPECT_EQ(memory::GetUsage().Live, live + WholePages(three));
  memory::Release(a);
  EXPECT_EQ(memory::IdleBytes(), WholePages(three));
  withinPeak();
  // About the same size: the same block, resident already.
  void* b = memory::Allocate(std::size_t(3) << 20);
  EXPECT_EQ(b, a);
  EXPECT_EQ(memory::IdleBytes(), 0u);
  Fill(b, std::size_t(3) << 20, 2);
  memory::Release(b, std::size_t(3) << 20);
  // Much larger: a new block, and the idle one is freed, which would otherwise take the
  // total past the peak (the most live so far: this new block).
  void* c = memory::Allocate(std::size_t(20) << 20);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(memory::IdleBytes(), 0u);
  EXPECT_EQ(memory::GetUsage().LivePeak, live + WholePages(std::size_t(20) << 20));
  withinPeak();
  Fill(c, std::size_t(20) << 20, 3);
  memory::Release(c);
  EXPECT_EQ(memory::IdleBytes(), WholePages(std::size_t(20) << 20));
  // Much smaller: a new block; the idle 20 MB stay within the peak alongside it only in
  // part, so it is freed (the one block covering the excess).
  void* d = memory::Allocate(std::size_t(2) << 20);
  EXPECT_NE(d, c);
  EXPECT_EQ(memory::IdleBytes(), 0u);
  withinPeak();
  memory::Release(d);
  // Idle blocks of 16 and 8 MB, the peak forgotten before them (so it is their 24 MB).
  auto idle16And8 = [&]
  {
    memory::ReleaseIdle();
    void* sixteen = memory::Allocate(std::size_t(16) << 20);
    void* eight = memory::Allocate(std::size_t(8) << 20);
    memory::Release(sixteen);
    memory::Release(eight);
    EXPECT_EQ(memory::IdleBytes(), WholePages(std::size_t(24) << 20));
  };
  // An allocation past the peak by more than either: both go.
  idle16And8();
  void* other = memory::Allocate(std::size_t(28) << 20); // 4 MB past the 24 MB peak
  EXPECT_EQ(memory::IdleBytes(), 0u);                    // both had to go: 24 + 28 > 28
  memory::Release(other);
  void* small4 = memory::Allocate(std::size_t(4) << 20);
  withinPeak();
  memory::Release(small4);
  // One past the peak by less than the smaller: the smaller, which covers the excess, goes.
  idle16And8();
  void* fourMore = memory::Allocate(std::size_t(4) << 20);           // 24 idle + 4 live > 24 peak
  EXPECT_EQ(memory::IdleBytes(), WholePages(std::size_t(16) << 20)); // the 8 MB block went
  withinPeak();
  memory::Release(fourMore);
  // A lower limit frees idle blocks down to it; a block over the limit is freed at once.
  memory::SetIdleLimit(std::size_t(1) << 20);
  EXPECT_EQ(memory::IdleBytes(), 0u);
  void* e = memory::Allocate(std::size_t(2) << 20);
  memory::Release(e);
  EXPECT_EQ(memory::IdleBytes(), 0u);
  // Limit 0: no reuse at all.
  memory::SetIdleLimit(0);
  void* f = memory::Allocate(std::size_t(4) << 20);
  memory::Release(f);
  EXPECT_EQ(memory::IdleBytes(), 0u);
  EXPECT_EQ(memory::GetIdleLimit(), 0u);
  // Small blocks and null.
  memory::SetIdleLimit(std::size_t(64) << 20);
  void* small = memory::Allocate(100);
  ASSERT_NE(small, nullptr);
  Fill(small, 100, 4);
  memory::Release(small);
  memory::Release(nullptr);
  memory::Release(nullptr, 0);
  EXPECT_EQ(memory::IdleBytes(), 0u);
}

// Threads allocating, writing and releasing blocks of many sizes at once: every block is
// whole and private while held (a block handed out twice would show the other thread's
// bytes), and the idle bytes end within the limit.
TEST(Memory, IdleBlocksAreSafeAcrossThreads)
{
  namespace memory = lattice::memory;
  IdleLimitGuard guard;
  memory::SetIdleLimit(std::size_t(48) << 20);
  std::vector<std::thread> threads;
  std::atomic<int> failures(0);
  for (int t = 0; t < 4; ++t)
  {
    threads.emplace_back(
      [t, &failures]
      {
        std::mt19937 random(static_cast<unsigned>(t + 1));
        std::uniform_int_distribution<std::size_t> size(std::size_t(1) << 20, std::size_t(9) << 20);
        for (int k = 0; k < 40; ++k)
        {
          const std::size_t bytes = size(random);
          auto* block = static_cast<unsigned char*>(memory::Allocate(bytes));
          if (!block)
          {
            ++failures;
            continue;
          }
          const unsigned char mark = static_cast<unsigned char>(16 * t + k % 16);
          Fill(block, bytes, mark);
          std::this_thread::yield();
          for (std::size_t at : { std::size_t(0), bytes / 2, bytes - 1 })
            if (block[at] != mark)
              ++failures;
          memory::Release(block, bytes);
        }
      });
  }
  for (std::thread& thread : threads)
    thread.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_LE(memory::IdleBytes(), std::size_t(48) << 20);
}

namespace
{
Loop PieceCircle(double cu, double cv, double r, int n, double phase = 0.0)
{
  Loop loop;
  for (int k = 0; k < n; ++k)
  {
    const double a = phase + 2.0 * 3.14159265358979323846 * k / n;
    loop.Points.push_back({ cu + r * std::cos(a), cv + r * std::sin(a) });
  }
  return loop;
}

// Each triangle as its three (u,v) points, rotated to start at the smallest (orientation kept).
using UvTriangle = std::array<std::pair<double, double>, 3>;
std::vector<UvTriangle> UvTriangles(const lattice::PlanarMesh& mesh)
{
  std::vector<UvTriangle> out;
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    UvTriangle tri;
    for (std::size_t k = 0; k < 3; ++k)
    {
      const Vec2 p = mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + k])];
      tri[k] = { p.u, p.v };
    }
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}
}

// Pieces (MeshOptions::Piece of NumberOfPieces) are bands of lattice rows: together they are the
// whole mesh, bitwise: the same triangles with the same (u,v) points, none twice; more pieces
// than rows leave some empty. Untrimmed, trimmed, refined (Steiner and side points) or not.
TEST(Pipeline, PiecesTogetherAreTheWholeMesh)
{
  const std::vector<Loop> trimmed = { PieceCircle(0.5, 0.5, 0.41, 97, 0.1),
    PieceCircle(0.35, 0.55, 0.1, 31), Square(0.62, 0.3, 0.71, 0.38) };
  int cases = 0;
  for (const auto& loops : { std::vector<Loop>{}, trimmed })
    for (const double angle : { 0.0, 20.0 })
    {
      lattice::MeshOptions options;
      options.NU = 23;
      options.NV = 19;
      options.CutCellMinimumAngle = angle;
      lattice::PlanarMesh whole;
      lattice::Diagnostics d;
      lattice::TriangulateDomain(options, loops, whole, d);
      ASSERT_TRUE(d.Ok());
      const std::vector<UvTriangle> expected = UvTriangles(whole);
      ASSERT_GT(expected.size(), 100u);
      for (const int pieces : { 1, 2, 3, 7, 19, 25 })
      {
        std::vector<UvTriangle> together;
        int empty = 0;
        for (int piece = 0; piece < pieces; ++piece)
        {
          options.Piece = piece;
          options.NumberOfPieces = pieces;
          options.ParallelFor = lattice::ThreadParallelFor(piece % 2 + 1);
          lattice::PlanarMesh part;
          lattice::TriangulateDomain(options, loops, part, d);
          ASSERT_TRUE(d.Ok());
          const std::vector<UvTriangle> mine = UvTriangles(part);
          empty += mine.empty() ? 1 : 0;
          // Only points its triangles use.
          std::vector<bool> used(part.Points.size(), false);
          for (auto id : part.Triangles)
            used[static_cast<std::size_t>(id)] = true;
          EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
          together.insert(together.end(), mine.begin(), mine.end());
        }
        std::sort(together.begin(), together.end());
        EXPECT_EQ(together, expected) << pieces << " pieces, angle " << angle;
        // Bands of no rows are empty; trimmed, so are bands outside the region.
        if (loops.empty())
          EXPECT_EQ(empty, std::max(0, pieces - options.NV));
        else
          EXPECT_GE(empty, std::max(0, pieces - options.NV));
        ++cases;
      }
      options.Piece = 0;
      options.NumberOfPieces = 1;
    }
  EXPECT_EQ(cases, 24);
  // A piece outside [0, pieces) is refused with a message.
  lattice::MeshOptions bad;
  bad.Piece = 3;
  bad.NumberOfPieces = 3;
  lattice::PlanarMesh mesh;
  lattice::Diagnostics d;
  lattice::TriangulateDomain(bad, {}, mesh, d);
  ASSERT_FALSE(d.Ok());
  EXPECT_NE(d.Errors[0].find("piece"), std::string::npos);
}
