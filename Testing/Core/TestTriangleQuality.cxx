// The quality measure of TriangleQuality.h: triangles under 10 degrees and which of them the
// input forces. Hand-built cells where each clause (a) sharp polygon corner, (b) a vertex
// over a fixed edge (cell side piece; any trim edge with TrimEdgesFixed) or a polygon flat over
// a side piece, (c) cell aspect applies
// alone, and where none does (sliver fans, one on a dense trim); the thresholds; the 3D mode; a
// full lattice; a trimmed domain with a 5-degree spike; the pipeline's report.
#include "MeshTrimmedSurface.h"
#include "TriangleQuality.h"
#include "TriangulateDomain.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

using lattice::Lattice;
using lattice::PlanarMesh;
using lattice::QualityOptions;
using lattice::QualityReport;
using lattice::Vec2;

namespace
{

const double Pi = 3.14159265358979323846;
double Tan(double degrees)
{
  return std::tan(degrees * Pi / 180.0);
}
double Atan(double x)
{
  return std::atan(x) * 180.0 / Pi;
}

// A mesh of the given points and counter-clockwise triangles, all in cell `cell`.
PlanarMesh Mesh(const std::vector<Vec2>& points, const std::vector<std::array<int, 3>>& triangles,
  std::int64_t cell = 0)
{
  PlanarMesh mesh;
  for (const Vec2& p : points)
    mesh.Points.push_back(p);
  for (const auto& t : triangles)
  {
    for (int id : t)
      mesh.Triangles.push_back(id);
    mesh.TriangleCells.push_back(cell);
  }
  return mesh;
}

const Lattice UnitCell({ 0.0, 1.0, 0.0, 1.0 }, 1, 1);

// The unit cell as a fan from (0,0): to n + 1 points along the top side (u = k / n), then to
// the corner (1,1) and (1,0). Triangle k (k < n) has its smallest angle at (0,0):
// atan((k+1)/n) - atan(k/n), under 10 degrees for n >= 6; the last one has 45 degrees.
PlanarMesh TopFan(int n)
{
  std::vector<Vec2> points{ { 0.0, 0.0 }, { 1.0, 0.0 } };
  for (int k = 0; k <= n; ++k)
    points.push_back({ static_cast<double>(k) / n, 1.0 });
  std::vector<std::array<int, 3>> triangles;
  for (int k = 0; k < n; ++k)
    triangles.push_back({ 0, 3 + k, 2 + k }); // (0,0), (k+1)/n, k/n: counter-clockwise
  triangles.push_back({ 0, 1, 2 + n });       // (0,0), (1,0), (1,1)
  return Mesh(points, triangles);
}

QualityReport Measure(const PlanarMesh& mesh, const Lattice& grid,
  std::vector<unsigned char>& forced, const QualityOptions& options = QualityOptions())
{
  return lattice::MeasureQuality(mesh, grid, options, nullptr, {}, &forced);
}

// (b) with its 10-degree default: d < tan(10) * min(x, L - x) for a vertex at height d over a
// fixed edge, foot x and L - x from its ends.
const double Tan10 = Tan(10.0);

// A notch from the top side of the unit cell down to p = (x, y0 + d): the polygon (0, y0),
// (1, y0), (1, 1), p, (0, 1), meshed as the triangle under p, (1, y0), (1, 1), p and
// (0, y0), p, (0, 1). Its bottom edge is the cell's bottom side piece for y0 = 0, a trim edge
// for y0 > 0.
PlanarMesh Notch(double x, double d, double y0 = 0.0)
{
  return Mesh({ { 0.0, y0 }, { 1.0, y0 }, { 1.0, 1.0 }, { x, y0 + d }, { 0.0, 1.0 } },
    { { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 4 } });
}

// A strip y0 <= v <= y0 + H of the unit cell under a trim at v = y0 + H: n pieces of its bottom,
// B_k = (k / n, y0), under the trim's P_k = ((k + 0.5) / n, y0 + H) and its ends (0, y0 + H),
// (1, y0 + H). The triangles: U_k = (B_k, B_k+1, P_k) (k < n), D_k = (P_k, B_k+1, P_k+1)
// (k < n - 1), then the left end (B_0, P_0, (0, y0 + H)) and the right end
// (B_n, (1, y0 + H), P_n-1). With H = tan(5) / (2n) every triangle has 5 degrees (U_k and D_k at
// their base, the ends at P_0, P_n-1). The bottom is the cell's bottom side for y0 = 0, a trim
// above. `rows` strips at y0 = 0, 1 / rows, 2 / rows, ... (one cell polygon of `rows` parts).
PlanarMesh Strip(int n, int rows = 1)
{
  const double h = Tan(5.0) / (2.0 * n);
  std::vector<Vec2> points;
  std::vector<std::array<int, 3>> triangles;
  for (int row = 0; row < rows; ++row)
  {
    const double y0 = static_cast<double>(row) / rows;
    const int b = static_cast<int>(points.size()), p = b + n + 1;
    for (int k = 0; k <= n; ++k)
      points.push_back({ static_cast<double>(k) / n, y0 }); // B_k: b + k
    for (int k = 0; k < n; ++k)
      points.push_back({ (k + 0.5) / n, y0 + h }); // P_k: p + k
    points.push_back({ 0.0, y0 + h });             // p + n
    points.push_back({ 1.0, y0 + h });             // p + n + 1
    for (int k = 0; k < n; ++k)
      triangles.push_back({ b + k, b + k + 1, p + k });
    for (int k = 0; k + 1 < n; ++k)
      triangles.push_back({ p + k, b + k + 1, p + k + 1 });
    triangles.push_back({ b, p, p + n });
    triangles.push_back({ b + n, p + n + 1, p + n - 1 });
  }
  return Mesh(points, triangles);
}

// n points on the circle of radius r about (0.5, 0.5), counter-clockwise, meshed as a fan from
// the first: triangle k (k = 1 .. n - 2) is (0, k, k + 1), with pi / n (half the arc) at 0.
PlanarMesh CircleFan(int n, double r)
{
  std::vector<Vec2> points;
  for (int k = 0; k < n; ++k)
    points.push_back(
      { 0.5 + r * std::cos(2.0 * Pi * k / n), 0.5 + r * std::sin(2.0 * Pi * k / n) });
  std::vector<std::array<int, 3>> triangles;
  for (int k = 1; k + 1 < n; ++k)
    triangles.push_back({ 0, k, k + 1 });
  return Mesh(points, triangles);
}

QualityOptions TrimsFixed()
{
  QualityOptions options;
  options.TrimEdgesFixed = true;
  return options;
}

} // namespace

TEST(TriangleQuality, FullLatticeHasNoSmallTriangle)
{
  const Lattice grid({ 0.0, 2.0, 0.0, 2.0 }, 8, 8);
  PlanarMesh mesh;
  ASSERT_TRUE(lattice::MeshFullLattice(grid, lattice::MeshOptions(), mesh));
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, grid, forced);
  EXPECT_EQ(r.Triangles, 128u);
  EXPECT_EQ(r.Small, 0u);
  EXPECT_EQ(r.SmallForced, 0u);
  EXPECT_EQ(r.SmallNotForced(), 0u);
  EXPECT_EQ(r.ShareSmallNotForced(), 0.0);
  EXPECT_NEAR(r.Minimum, 45.0, 1e-9); // square cells
  EXPECT_NEAR(r.Percentile1, 45.0, 1e-9);
  EXPECT_NEAR(r.Median, 45.0, 1e-9);
  ASSERT_EQ(forced.size(), 128u);
  for (unsigned char f : forced)
    EXPECT_EQ(f, 0);
}

TEST(TriangleQuality, EmptyMesh)
{
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(PlanarMesh(), UnitCell, forced);
  EXPECT_EQ(r.Triangles, 0u);
  EXPECT_EQ(r.ShareSmallNotForced(), 0.0);
  EXPECT_TRUE(forced.empty());
}

// (c): 8 x 1 cells of the unit square, 0.125 x 1: the cell's own triangles have
// atan(1/8) = 7.125 degrees, so every triangle is small and forced by the aspect alone (the
// rectangle's corners are 90 degrees, its vertices a whole cell width apart).
TEST(TriangleQuality, CellAspectForces)
{
  const Lattice grid({ 0.0, 1.0, 0.0, 1.0 }, 8, 1);
  PlanarMesh mesh;
  ASSERT_TRUE(lattice::MeshFullLattice(grid, lattice::MeshOptions(), mesh));
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, grid, forced);
  EXPECT_EQ(r.Triangles, 16u);
  EXPECT_EQ(r.Small, 16u);
  EXPECT_EQ(r.SmallForced, 16u);
  EXPECT_EQ(r.ForcedByCellAspect, 16u);
  EXPECT_EQ(r.ForcedBySharpCorner, 0u);
  EXPECT_EQ(r.ForcedByNearVertex, 0u);
  EXPECT_EQ(r.SmallNotForced(), 0u);
  EXPECT_NEAR(r.Minimum, Atan(0.125), 1e-9);
  for (unsigned char f : forced)
    EXPECT_EQ(f, lattice::ForcedCellAspect);

  // The angle threshold is strict, on both the triangles and the cell.
  QualityOptions options;
  options.SmallAngle = Atan(0.125) - 1e-9;
  EXPECT_EQ(Measure(mesh, grid, forced, options).Small, 0u);
  options.SmallAngle = Atan(0.125) + 1e-9;
  const QualityReport above = Measure(mesh, grid, forced, options);
  EXPECT_EQ(above.Small, 16u);
  EXPECT_EQ(above.ForcedByCellAspect, 16u);
}

// (a): the polygon (0,0), (1,0), (1, 0.06), (1, 0.12) in the unit cell, split at (1, 0.06):
// the wedge at (0,0) is atan(0.12) = 6.84 degrees over two triangles, each of which is small;
// no vertex over a side piece (the feet of (0,0) and (1, 0.06), (1, 0.12) on the other sides
// lines are at their ends).
TEST(TriangleQuality, SharpWedgeForces)
{
  const PlanarMesh mesh = Mesh(
    { { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.06 }, { 1.0, 0.12 } }, { { 0, 1, 2 }, { 0, 2, 3 } });
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  EXPECT_EQ(r.Small, 2u);
  EXPECT_EQ(r.SmallForced, 2u);
  EXPECT_EQ(r.ForcedBySharpCorner, 2u);
  EXPECT_EQ(r.ForcedByNearVertex, 0u);
  EXPECT_EQ(r.ForcedByCellAspect, 0u);
  EXPECT_EQ(forced, std::vector<unsigned char>(2, lattice::ForcedSharpCorner));
  EXPECT_NEAR(r.Minimum, Atan(0.12) - Atan(0.06), 1e-9);
}

// None: the same polygon with a 12-degree wedge (two 6-degree triangles): small, not forced;
// it becomes forced when the threshold passes the wedge.
TEST(TriangleQuality, WedgeAboveThresholdDoesNotForce)
{
  const PlanarMesh mesh =
    Mesh({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, Tan(6.0) }, { 1.0, Tan(12.0) } },
      { { 0, 1, 2 }, { 0, 2, 3 } });
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  EXPECT_EQ(r.Small, 2u);
  EXPECT_EQ(r.SmallForced, 0u);
  EXPECT_EQ(r.ShareSmallNotForced(), 100.0);
  QualityOptions options;
  options.SmallAngle = 12.0 + 1e-9;
  EXPECT_EQ(Measure(mesh, UnitCell, forced, options).ForcedBySharpCorner, 2u);
  options.SmallAngle = 12.0 - 1e-9;
  EXPECT_EQ(Measure(mesh, UnitCell, forced, options).ForcedBySharpCorner, 0u);
}

// None: a sliver fan over a full square cell with 11 points along its top side, 0.1 apart:
// 10 triangles under 10 degrees (the largest has atan(0.1) = 5.7), none forced (every polygon
// angle is 90 or 180 degrees, the cell square, every vertex's foot on a side piece's line at an
// end of it or outside).
TEST(TriangleQuality, SliverFanIsNotForced)
{
  const PlanarMesh mesh = TopFan(10);
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  EXPECT_EQ(r.Triangles, 11u);
  EXPECT_EQ(r.Small, 10u);
  EXPECT_EQ(r.SmallForced, 0u);
  EXPECT_EQ(r.SmallNotForced(), 10u);
  EXPECT_DOUBLE_EQ(r.ShareSmallNotForced(), 1000.0 / 11.0);
  EXPECT_DOUBLE_EQ(r.ShareSmall(), 1000.0 / 11.0);
  EXPECT_NEAR(r.Minimum, 45.0 - Atan(0.9), 1e-9);
  for (unsigned char f : forced)
    EXPECT_EQ(f, 0);
}

// None, on a dense trim: a disk of 200 vertices (0.0094 apart) inside the unit cell, meshed as
// a fan from one vertex: 198 slivers of 0.9 degrees. Refinement can mesh it well, and (b)
// forces nothing (no fixed edge in the cell; with TrimEdgesFixed no vertex over an edge: on a
// convex loop the foot of every other vertex on a loop edge's line is outside it or, for the
// far side, 0.6 away); polygon angles 178.2 degrees, square cell.
TEST(TriangleQuality, DenseTrimFanIsNotForced)
{
  const PlanarMesh mesh = CircleFan(200, 0.3);
  for (const QualityOptions& options : { QualityOptions(), TrimsFixed() })
  {
    std::vector<unsigned char> forced;
    const QualityReport r = Measure(mesh, UnitCell, forced, options);
    EXPECT_EQ(r.Triangles, 198u);
    EXPECT_EQ(r.Small, 198u);
    EXPECT_EQ(r.SmallForced, 0u);
    EXPECT_NEAR(r.Minimum, 180.0 / 200.0, 1e-9);
    EXPECT_EQ(forced, std::vector<unsigned char>(198, 0));
  }
}

// (b) on a side piece: the notch tip p over the middle of the bottom side (L = 1) at
// d = 0.99 tan(10) / 2: the triangle under it (9.9 degrees at both ends) is forced, alone (the
// other two reach (1,1) and (0,1), farther than L from (0.5, 0), and are not small). The same
// on each side: the mesh turned by 0, 90, 180 and 270 degrees about the cell's centre.
TEST(TriangleQuality, VertexOverSidePieceForces)
{
  for (int turns = 0; turns < 4; ++turns)
  {
    PlanarMesh mesh = Notch(0.5, 0.99 * Tan10 / 2.0);
    for (Vec2& p : mesh.Points)
      for (int k = 0; k < turns; ++k)
        p = { 1.0 - p.v, p.u };
    std::vector<unsigned char> forced;
    const QualityReport r = Measure(mesh, UnitCell, forced);
    EXPECT_EQ(r.Small, 1u) << turns;
    EXPECT_EQ(r.SmallForced, 1u) << turns;
    EXPECT_EQ(r.ForcedByNearVertex, 1u) << turns;
    EXPECT_EQ(r.ForcedBySharpCorner, 0u) << turns;
    EXPECT_EQ(forced, (std::vector<unsigned char>{ lattice::ForcedNearVertex, 0, 0 })) << turns;
    EXPECT_NEAR(r.Minimum, Atan(0.99 * Tan10), 1e-9) << turns;
  }
  // At 1.01 tan(10) / 2 that triangle has 10.1 degrees: nothing small.
  std::vector<unsigned char> forced;
  EXPECT_EQ(Measure(Notch(0.5, 1.01 * Tan10 / 2.0), UnitCell, forced).Small, 0u);
}

// (b) on a flat polygon: the strip 0 <= v <= H of the unit cell under a trim at v = H, meshed
// as (0,0), (1,0), (1,H) and (0,0), (1,H), (0,H), both with atan(H) at (0,0) or (1,0). No vertex
// hovers over the bottom side (the top corners' feet are its ends), but for H < tan(10) / 2
// every vertex is lower than the apex of a triangle with 10-degree base angles on it: forced;
// just above, a point on the top trim over the side's middle gives the side such a triangle:
// not forced. In all four turns of the cell (the flat side on each axis and direction).
TEST(TriangleQuality, FlatPolygonOverSidePieceForces)
{
  for (int turns = 0; turns < 4; ++turns)
    for (const double factor : { 0.99, 1.01 })
    {
      const double h = factor * Tan10 / 2.0;
      PlanarMesh mesh =
        Mesh({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, h }, { 0.0, h } }, { { 0, 1, 2 }, { 0, 2, 3 } });
      for (Vec2& p : mesh.Points)
        for (int k = 0; k < turns; ++k)
          p = { 1.0 - p.v, p.u };
      std::vector<unsigned char> forced;
      const QualityReport r = Measure(mesh, UnitCell, forced);
      EXPECT_EQ(r.Small, 2u) << turns << " " << factor;
      EXPECT_NEAR(r.Minimum, Atan(h), 1e-9) << turns << " " << factor;
      const unsigned char clause = factor < 1.0 ? lattice::ForcedNearVertex : 0;
      EXPECT_EQ(forced, (std::vector<unsigned char>{ clause, clause })) << turns << " " << factor;
      EXPECT_EQ(r.ForcedByNearVertex, factor < 1.0 ? 2u : 0u) << turns << " " << factor;
    }
  // Not for a trim edge (it may be split: Steiner points on it): the strip lifted off the side.
  const double h = 0.99 * Tan10 / 2.0;
  const PlanarMesh lifted = Mesh({ { 0.0, 0.2 }, { 1.0, 0.2 }, { 1.0, 0.2 + h }, { 0.0, 0.2 + h } },
    { { 0, 1, 2 }, { 0, 2, 3 } });
  std::vector<unsigned char> forced;
  EXPECT_EQ(Measure(lifted, UnitCell, forced).SmallForced, 0u);
}

// (b) at its threshold, off the middle: p over x = 0.4 of the bottom side. The triangle under
// it is small either way (atan(d / 0.6) = 6.7 degrees at (1,0)); forced when
// d < tan(10) * 0.4 (so its angle at (0,0) is under 10 degrees too), not when just above: then
// a triangle on the side with 10.05 degrees at (0,0) and 10.5 at (1,0) leaves p outside.
TEST(TriangleQuality, VertexOverSidePieceThreshold)
{
  std::vector<unsigned char> forced;
  const QualityReport below = Measure(Notch(0.4, 0.99 * Tan10 * 0.4), UnitCell, forced);
  EXPECT_EQ(below.Small, 1u);
  EXPECT_EQ(below.ForcedByNearVertex, 1u);
  EXPECT_EQ(forced, (std::vector<unsigned char>{ lattice::ForcedNearVertex, 0, 0 }));
  const QualityReport above = Measure(Notch(0.4, 1.01 * Tan10 * 0.4), UnitCell, forced);
  EXPECT_EQ(above.Small, 1u);
  EXPECT_EQ(above.SmallForced, 0u);
  EXPECT_EQ(forced, (std::vector<unsigned char>{ 0, 0, 0 }));
  EXPECT_NEAR(above.Minimum, Atan(1.01 * Tan10 * 0.4 / 0.6), 1e-9);
  // SmallAngle moves the threshold: at 11 degrees, 1.01 tan(10) * 0.4 < tan(11) * 0.4.
  QualityOptions eleven;
  eleven.SmallAngle = 11.0;
  EXPECT_EQ(
    Measure(Notch(0.4, 1.01 * Tan10 * 0.4), UnitCell, forced, eleven).ForcedByNearVertex, 1u);
}

// (b) needs the foot inside the edge: the bottom side in two pieces at (0.5, 0) and the notch
// tip p = (0.49, 0.01), 0.01 before the second piece. The triangle on that piece,
// (0.5,0), (1,0), p, has 1.12 degrees at (1,0); the one on the first piece, (0,0), (0.5,0), p,
// 1.17 at (0,0), but p is 0.01 from that piece's end (tan(10) * 0.01 = 0.0018 < 0.01): neither is
// forced.
TEST(TriangleQuality, FootOutsidePieceDoesNotForce)
{
  const Vec2 p{ 0.49, 0.01 };
  const PlanarMesh mesh =
    Mesh({ { 0.0, 0.0 }, { 0.5, 0.0 }, { 1.0, 0.0 }, { 1.0, 1.0 }, p, { 0.0, 1.0 } },
      { { 0, 1, 4 }, { 1, 2, 4 }, { 2, 3, 4 }, { 0, 4, 5 } });
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  EXPECT_EQ(r.Small, 2u);
  EXPECT_EQ(r.SmallForced, 0u);
  EXPECT_EQ(forced, std::vector<unsigned char>(4, 0));
  EXPECT_NEAR(r.Minimum, Atan(0.01 / 0.51), 1e-9);
  // Moved over the middle of the second piece (0.01 < tan(10) * 0.25), p forces the triangle
  // on it; the first piece's triangle (0.76 degrees at (0,0)) has the corner p within L = 0.5 of
  // (0.75, 0), but also (0,0), 0.75 away: not forced.
  PlanarMesh over = mesh;
  over.Points[4] = { 0.75, 0.01 };
  const QualityReport o = Measure(over, UnitCell, forced);
  EXPECT_EQ(o.Small, 2u);
  EXPECT_EQ(forced, (std::vector<unsigned char>{ 0, lattice::ForcedNearVertex, 0, 0 }));
}

// (b) on a trim edge: the notch of VertexOverSidePieceForces lifted by 0.2, so that its bottom
// edge (0, 0.2)-(1, 0.2) is a trim, not a cell side: forced only when trims may not be split.
TEST(TriangleQuality, VertexOverTrimEdgeForcesOnlyWhenTrimsFixed)
{
  const PlanarMesh mesh = Notch(0.5, 0.99 * Tan10 / 2.0, 0.2);
  std::vector<unsigned char> forced;
  const QualityReport free = Measure(mesh, UnitCell, forced);
  EXPECT_EQ(free.Small, 1u);
  EXPECT_EQ(free.SmallForced, 0u);
  const QualityReport fixed = Measure(mesh, UnitCell, forced, TrimsFixed());
  EXPECT_EQ(fixed.Small, 1u);
  EXPECT_EQ(fixed.ForcedByNearVertex, 1u);
  EXPECT_EQ(forced, (std::vector<unsigned char>{ lattice::ForcedNearVertex, 0, 0 }));
}

// (b) with its tolerance, on Strip(4) (9 triangles of 5 degrees): P_k hovers over the bottom
// piece k (H = tan(5) / 8 < tan(10) / 8), forcing U_k, and each end triangle (its corners
// within L = 1/4 of the piece's midpoint, one of them B_0 or B_4, the piece's end); not D_k,
// whose P_k+1 is sqrt(1/16 + H^2) > L from the midpoint of piece k (and P_k as far from piece
// k + 1's). With TrimEdgesFixed, B_k+1 hovers over the trim edge (P_k, P_k+1): all 9 forced.
TEST(TriangleQuality, VertexOverEdgeTolerance)
{
  const PlanarMesh mesh = Strip(4);
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  const unsigned char b = lattice::ForcedNearVertex;
  EXPECT_EQ(r.Triangles, 9u);
  EXPECT_EQ(r.Small, 9u);
  EXPECT_EQ(r.SmallForced, 6u);
  EXPECT_EQ(r.ForcedByNearVertex, 6u);
  EXPECT_EQ(r.ForcedBySharpCorner, 0u);
  EXPECT_EQ(forced, (std::vector<unsigned char>{ b, b, b, b, 0, 0, 0, b, b }));
  EXPECT_NEAR(r.Minimum, 5.0, 1e-9);
  const QualityReport fixed = Measure(mesh, UnitCell, forced, TrimsFixed());
  EXPECT_EQ(fixed.SmallForced, 9u);
  EXPECT_EQ(forced, std::vector<unsigned char>(9, b));
}

// (b) forces the triangle on the edge however far its apex: the bottom side in pieces at
// (0.2, 0), the notch tip p = (0.1, 0.01) over the first (0.01 < tan(10) * 0.1), the interior
// point q = (0.9, 0.02) the apex of the triangle on that piece (1.27 degrees at (0,0); p above
// it), 0.8 from the piece's midpoint (L = 0.2). Small: that triangle (forced by (b)), the notch's
// (0,0), p, (0,1) (5.8 degrees at (0,1), its polygon angle: (a)), and three with q, not forced:
// (0.2,0), (1,0), q and (1,0), (1,1), q, and (0,0), q, p (0.56 degrees at q: p a corner, but q
// farther than L from the midpoint).
TEST(TriangleQuality, VertexOverEdgeForcesFarApex)
{
  const PlanarMesh mesh = Mesh({ { 0.0, 0.0 }, { 0.2, 0.0 }, { 1.0, 0.0 }, { 1.0, 1.0 },
                                 { 0.1, 0.01 }, { 0.0, 1.0 }, { 0.9, 0.02 } },
    { { 0, 1, 6 }, { 1, 2, 6 }, { 2, 3, 6 }, { 6, 3, 4 }, { 0, 6, 4 }, { 0, 4, 5 } });
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  EXPECT_EQ(r.Small, 5u);
  EXPECT_EQ(r.SmallForced, 2u);
  EXPECT_EQ(forced,
    (std::vector<unsigned char>{
      lattice::ForcedNearVertex, 0, 0, 0, 0, lattice::ForcedSharpCorner }));
}

// (b)'s tolerance at an end of the edge: VertexOverSidePieceForces' notch with the right side
// split at r = (1, 0.1) and an interior point s = (0.995, 0.05). Small: the triangle under p
// (9.9 degrees), (1,0), r, s (5.7 degrees at (1,0) and r; no corner p, but (1,0) is an end of
// the edge and all its corners are within L = 1 of (0.5, 0)), (1,0), s, p (5.6 degrees at p)
// forced; s, r, (1,1) (0.3 degrees at (1,1), 1.12 from (0.5, 0)) not.
TEST(TriangleQuality, VertexOverEdgeToleranceAtEnds)
{
  const double d = 0.99 * Tan10 / 2.0;
  const PlanarMesh mesh = Mesh({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 1.0 }, { 0.5, d }, { 0.0, 1.0 },
                                 { 1.0, 0.1 }, { 0.995, 0.05 } },
    { { 0, 1, 3 }, { 1, 5, 6 }, { 1, 6, 3 }, { 6, 5, 2 }, { 6, 2, 3 }, { 0, 3, 4 } });
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  const unsigned char b = lattice::ForcedNearVertex;
  EXPECT_EQ(r.Small, 4u);
  EXPECT_EQ(r.SmallForced, 3u);
  EXPECT_EQ(forced, (std::vector<unsigned char>{ b, b, b, 0, 0, 0 }));
}

// (b) only from the region's side: the unit cell around a thin hole (0.2, 0.5)-(0.8, 0.52) whose
// top edge has a vertex at (0.5, 0.52), 0.02 over the middle of the bottom edge (< tan(10) * 0.3)
// but across the hole. Three small triangles: (0.2,0.5), (1,0.49), (0.8,0.5) on the hole's
// bottom edge (0.72 degrees at (0.2,0.5)) and the slivers at the hole's ends to (0,1) and (1,1);
// no polygon angle under 10 degrees (90, 180 or 270), no vertex over a fixed edge: none forced,
// with or without TrimEdgesFixed.
TEST(TriangleQuality, VertexAcrossEdgeDoesNotForce)
{
  const PlanarMesh mesh =
    Mesh({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.49 }, { 1.0, 1.0 }, { 0.0, 1.0 }, { 0.2, 0.5 },
           { 0.2, 0.52 }, { 0.5, 0.52 }, { 0.8, 0.52 }, { 0.8, 0.5 } },
      { { 5, 2, 9 }, { 0, 1, 2 }, { 0, 2, 5 }, { 0, 5, 4 }, { 4, 5, 6 }, { 4, 6, 7 }, { 4, 7, 3 },
        { 7, 8, 3 }, { 8, 9, 3 }, { 9, 2, 3 } });
  for (const QualityOptions& options : { QualityOptions(), TrimsFixed() })
  {
    std::vector<unsigned char> forced;
    const QualityReport r = Measure(mesh, UnitCell, forced, options);
    EXPECT_EQ(r.Small, 3u);
    EXPECT_EQ(r.SmallForced, 0u);
    EXPECT_NEAR(r.Minimum, Atan(0.01 / 0.8), 1e-9);
  }
}

// (b) through the bucket grid: Strip(30, 30), 30 strips of 61 triangles, one above the other.
// Without TrimEdgesFixed only the bottom strip's n + 2 are forced (its bottom is the cell side;
// the others' bottoms are trims); with it all 1830. Each edge's u range holds about 3 vertices
// of every strip and its v range a whole strip: the buckets are the cheap way there.
TEST(TriangleQuality, ManyStripsThroughBuckets)
{
  const PlanarMesh mesh = Strip(30, 30);
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, UnitCell, forced);
  EXPECT_EQ(r.Triangles, 1830u);
  EXPECT_EQ(r.Small, 1830u);
  EXPECT_EQ(r.SmallForced, 32u);
  for (std::size_t t = 61; t < forced.size(); ++t)
    EXPECT_EQ(forced[t], 0) << t;
  const QualityReport fixed = Measure(mesh, UnitCell, forced, TrimsFixed());
  EXPECT_EQ(fixed.ForcedByNearVertex, 1830u);
  EXPECT_EQ(forced, std::vector<unsigned char>(1830, lattice::ForcedNearVertex));
}

// Triangles of several cells, not in cell order, and one of a cell outside the lattice
// (measured, never forced): on a 3 x 1 lattice over [0,3] x [0,1], the sharp wedge in cell 1,
// a fan of three triangles of 26.6, 18.4 and 45 degrees in cell 2 (its (2,0) a copy of the
// wedge's, which does not matter: each cell is measured alone), a 0.57-degree triangle in
// cell 7.
TEST(TriangleQuality, CellsInAnyOrder)
{
  const PlanarMesh mesh = []
  {
    PlanarMesh m =
      Mesh({ { 1.0, 0.0 }, { 2.0, 0.0 }, { 2.0, 0.06 }, { 2.0, 0.12 }, { 2.0, 0.0 }, { 3.0, 0.0 },
             { 2.0, 1.0 }, { 2.5, 1.0 }, { 3.0, 1.0 }, { 5.0, 0.0 }, { 6.0, 0.0 }, { 6.0, 0.01 } },
        { { 4, 7, 6 }, { 0, 1, 2 }, { 4, 8, 7 }, { 0, 2, 3 }, { 9, 10, 11 }, { 4, 5, 8 } });
    const std::int64_t cells[6] = { 2, 1, 2, 1, 7, 2 };
    for (std::size_t t = 0; t < 6; ++t)
      m.TriangleCells[t] = cells[t];
    return m;
  }();
  const Lattice grid({ 0.0, 3.0, 0.0, 1.0 }, 3, 1);
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, grid, forced);
  EXPECT_EQ(r.Triangles, 6u);
  EXPECT_EQ(r.Small, 3u);
  EXPECT_EQ(r.SmallForced, 2u);
  const unsigned char a = lattice::ForcedSharpCorner;
  EXPECT_EQ(forced, (std::vector<unsigned char>{ 0, a, 0, a, 0, 0 }));
  EXPECT_NEAR(r.Minimum, Atan(0.01), 1e-9);
}

// 3D: a 4 x 4 lattice of square (u,v) cells lifted to (u, v / 8, 0): every triangle has
// atan(1/8) degrees in 3D. With the cells' 3D corners, (c) forces them all; without, (c) is
// measured on the square (u,v) cells and forces none; in (u,v) nothing is small.
TEST(TriangleQuality, ThreeDimensional)
{
  const Lattice grid({ 0.0, 1.0, 0.0, 1.0 }, 4, 4);
  PlanarMesh mesh;
  ASSERT_TRUE(lattice::MeshFullLattice(grid, lattice::MeshOptions(), mesh));
  std::vector<double> xyz;
  std::vector<float> xyzf;
  for (const Vec2& p : mesh.Points)
    for (double c : { p.u, p.v / 8.0, 0.0 })
    {
      xyz.push_back(c);
      xyzf.push_back(static_cast<float>(c));
    }
  auto corners = [&grid](int i, int j)
  {
    std::array<std::array<double, 3>, 4> c;
    const int ci[4] = { i, i + 1, i + 1, i }, cj[4] = { j, j, j + 1, j + 1 };
    for (std::size_t k = 0; k < 4; ++k)
      c[k] = { grid.U(ci[k]), grid.V(cj[k]) / 8.0, 0.0 };
    return c;
  };
  const QualityOptions options;
  const QualityReport withCorners =
    lattice::MeasureQuality(mesh, grid, options, xyz.data(), corners);
  EXPECT_EQ(withCorners.Small, 32u);
  EXPECT_EQ(withCorners.ForcedByCellAspect, 32u);
  EXPECT_NEAR(withCorners.Median, Atan(0.125), 1e-9);
  const QualityReport withoutCorners = lattice::MeasureQuality(mesh, grid, options, xyz.data());
  EXPECT_EQ(withoutCorners.Small, 32u);
  EXPECT_EQ(withoutCorners.SmallForced, 0u);
  const QualityReport single = lattice::MeasureQuality(mesh, grid, options, xyzf.data(), corners);
  EXPECT_EQ(single.Small, 32u);
  EXPECT_EQ(single.ForcedByCellAspect, 32u);
  EXPECT_EQ(lattice::MeasureQuality(mesh, grid, options).Small, 0u);

  // (a) in 3D: the 12-degree wedge (not forced in (u,v)) squeezed to atan(tan(12) / 2) = 6.1
  // degrees by v -> v / 2.
  const PlanarMesh wedge =
    Mesh({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, Tan(6.0) }, { 1.0, Tan(12.0) } },
      { { 0, 1, 2 }, { 0, 2, 3 } });
  std::vector<double> squeezed;
  for (const Vec2& p : wedge.Points)
    for (double c : { p.u, p.v / 2.0, 0.0 })
      squeezed.push_back(c);
  std::vector<unsigned char> forced;
  const QualityReport w =
    lattice::MeasureQuality(wedge, UnitCell, options, squeezed.data(), {}, &forced);
  EXPECT_EQ(w.Small, 2u);
  EXPECT_EQ(w.ForcedBySharpCorner, 2u);
  EXPECT_EQ(forced, std::vector<unsigned char>(2, lattice::ForcedSharpCorner));
}

TEST(TriangleQuality, Merge)
{
  QualityOptions keep;
  keep.KeepAngles = true;
  const QualityReport fan = lattice::MeasureQuality(TopFan(10), UnitCell, keep);
  const QualityReport wedge =
    lattice::MeasureQuality(Mesh({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.06 }, { 1.0, 0.12 } },
                              { { 0, 1, 2 }, { 0, 2, 3 } }),
      UnitCell, keep);
  ASSERT_EQ(fan.Angles.size(), 11u);
  EXPECT_TRUE(std::is_sorted(fan.Angles.begin(), fan.Angles.end()));
  QualityReport all;
  lattice::Merge(all, fan);
  lattice::Merge(all, wedge);
  EXPECT_EQ(all.Triangles, 13u);
  EXPECT_EQ(all.Small, 12u);
  EXPECT_EQ(all.SmallForced, 2u);
  EXPECT_EQ(all.Minimum, fan.Minimum); // 45 - atan(0.9) = 3.01 < 3.41
  EXPECT_LT(fan.Minimum, wedge.Minimum);
  ASSERT_EQ(all.Angles.size(), 13u);
  EXPECT_TRUE(std::is_sorted(all.Angles.begin(), all.Angles.end()));
  EXPECT_EQ(all.Median, all.Angles[6]);
  EXPECT_EQ(all.Angles.back(), 45.0f);
  // Without the angles, the percentiles of a merge are unknown.
  QualityReport counts = lattice::MeasureQuality(TopFan(10), UnitCell, QualityOptions());
  lattice::Merge(counts, lattice::MeasureQuality(TopFan(10), UnitCell, QualityOptions()));
  EXPECT_EQ(counts.Triangles, 22u);
  EXPECT_TRUE(std::isnan(counts.Median));
}

// A trimmed domain: a square with a spike whose tip has 5 degrees, inside a cell of a
// 16 x 16 lattice. Every triangle at the tip has under 5 degrees there and is forced by (a);
// the counts agree with the angles measured here.
TEST(TriangleQuality, TrimmedDomainWithSpike)
{
  const double half = 0.2 * Tan(2.5);
  const Vec2 tip{ 0.1, 0.53 };
  const lattice::Loop loop{ { { 0.3, 0.3 }, { 0.8, 0.3 }, { 0.8, 0.8 }, { 0.3, 0.8 },
    { 0.3, 0.53 + half }, tip, { 0.3, 0.53 - half } } };
  lattice::MeshOptions options;
  options.NU = options.NV = 16;
  PlanarMesh mesh;
  lattice::Diagnostics diagnostics;
  lattice::TriangulateDomain(options, std::vector<lattice::Loop>{ loop }, mesh, diagnostics);
  ASSERT_TRUE(diagnostics.Ok());
  const Lattice grid(options.Domain, 16, 16);
  std::vector<unsigned char> forced;
  const QualityReport r = Measure(mesh, grid, forced);
  ASSERT_EQ(r.Triangles, mesh.NumberOfTriangles());
  std::size_t small = 0, atTip = 0;
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    double smallest = 180.0;
    bool tipCorner = false;
    for (int k = 0; k < 3; ++k)
    {
      const Vec2 a = mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + k])];
      const Vec2 b = mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + (k + 1) % 3])];
      const Vec2 c = mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + (k + 2) % 3])];
      const double cross = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
      const double dot = (b.u - a.u) * (c.u - a.u) + (b.v - a.v) * (c.v - a.v);
      smallest = std::min(smallest, std::atan2(std::abs(cross), dot) * 180.0 / Pi);
      tipCorner = tipCorner || a == tip;
    }
    small += smallest < 10.0 ? 1 : 0;
    if (!tipCorner)
    {
      if (smallest >= 10.0)
      {
        EXPECT_EQ(forced[t], 0);
      }
      continue;
    }
    ++atTip;
    EXPECT_LT(smallest, 5.0 + 1e-9);
    EXPECT_EQ(mesh.TriangleCells[t], 8 * 16 + 1); // cell (1, 8)
    EXPECT_TRUE(forced[t] & lattice::ForcedSharpCorner) << "triangle " << t;
  }
  EXPECT_GE(atTip, 1u);
  std::cout << "spike: " << r.Triangles << " triangles, " << r.Small << " small, " << atTip
            << " at the tip, " << r.SmallForced << " forced (" << r.ForcedBySharpCorner << " (a), "
            << r.ForcedByNearVertex << " (b), " << r.ForcedByCellAspect << " (c))\n";
  EXPECT_EQ(r.Small, small);
  EXPECT_GE(r.ForcedBySharpCorner, atTip);
  EXPECT_LE(r.SmallForced, r.Small);
}

// (b) stays fast on one cell with 10^5 polygon vertices: a fan to points 1e-5 apart along the
// top side (10^5 side pieces, each looked at; no vertex over one: nothing forced), the strip of
// 50000 pieces (forced: n + 2, all 2n + 1 with TrimEdgesFixed) and, with TrimEdgesFixed, the
// 10^5-vertex disk fan (every edge fixed, through the bucket grid; nothing forced).
TEST(TriangleQuality, LargeCellIsFast)
{
  const int n = 100000;
  const PlanarMesh fan = TopFan(n);
  const PlanarMesh strip = Strip(n / 2);
  const PlanarMesh disk = CircleFan(n, 0.3);
  const auto start = std::chrono::steady_clock::now();
  const QualityReport r = lattice::MeasureQuality(fan, UnitCell, QualityOptions());
  const QualityReport rFixed = lattice::MeasureQuality(fan, UnitCell, TrimsFixed());
  const QualityReport s = lattice::MeasureQuality(strip, UnitCell, QualityOptions());
  const QualityReport sFixed = lattice::MeasureQuality(strip, UnitCell, TrimsFixed());
  const QualityReport dFixed = lattice::MeasureQuality(disk, UnitCell, TrimsFixed());
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.Small, static_cast<std::size_t>(n));
  EXPECT_EQ(r.SmallForced, 0u);
  EXPECT_EQ(rFixed.SmallForced, 0u);
  EXPECT_EQ(s.Small, static_cast<std::size_t>(n + 1));
  EXPECT_EQ(s.ForcedByNearVertex, static_cast<std::size_t>(n / 2 + 2));
  EXPECT_EQ(sFixed.ForcedByNearVertex, static_cast<std::size_t>(n + 1));
  EXPECT_EQ(dFixed.Small, static_cast<std::size_t>(n - 2));
  EXPECT_EQ(dFixed.SmallForced, 0u);
  std::cout << "five measures of 10^5-vertex cells: " << seconds << " s\n";
  EXPECT_LT(seconds, 3.0); // about 0.3 s; generous for sanitizer builds
}

// The pipeline measures it, in 3D, with MinimumAngle: S = (u, v, 0) on a 10 x 80 lattice of
// the unit square (cells 0.1 x 0.0125: atan(1/8) degrees, all forced by (c)), then 10 x 10.
TEST(TriangleQuality, PipelineReport)
{
  const lattice::PlaneSurface plane;
  lattice::MeshOptions options;
  options.NU = 10;
  options.NV = 80;
  options.MinimumAngle = true;
  lattice::SurfaceMesh mesh;
  lattice::MeshReport report;
  ASSERT_TRUE(lattice::MeshTrimmedSurface(plane, lattice::TrimInput(), options, mesh, report));
  ASSERT_TRUE(report.QualityMeasured);
  EXPECT_EQ(report.Quality.Triangles, 1600u);
  EXPECT_EQ(report.Quality.Small, 1600u);
  EXPECT_EQ(report.Quality.ForcedByCellAspect, 1600u);
  EXPECT_EQ(report.Quality.ShareSmallNotForced(), 0.0);
  options.NV = 10;
  ASSERT_TRUE(lattice::MeshTrimmedSurface(plane, lattice::TrimInput(), options, mesh, report));
  EXPECT_EQ(report.Quality.Triangles, 200u);
  EXPECT_EQ(report.Quality.Small, 0u);
  options.MinimumAngle = false;
  ASSERT_TRUE(lattice::MeshTrimmedSurface(plane, lattice::TrimInput(), options, mesh, report));
  EXPECT_FALSE(report.QualityMeasured);
}
