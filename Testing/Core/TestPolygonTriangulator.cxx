// Polygon triangulation of cell polygons: area kept, triangles counter-clockwise.
#include "MeshChecks.h"
#include "PolygonTriangulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using lattice::Vec2;

namespace
{
struct Result
{
  std::size_t Count = 0;
  double Area = 0.0;
  double MinArea = 1e300;
};

Result TriangulatePolygon(const std::vector<Vec2>& pts, const std::vector<std::int64_t>& outer,
  const std::vector<std::vector<std::int64_t>>& holes = {})
{
  auto ring = [&pts](const std::vector<std::int64_t>& ids)
  {
    lattice::Ring r;
    for (std::int64_t id : ids)
      r.push_back({ id, pts[static_cast<std::size_t>(id)] });
    return r;
  };
  std::vector<lattice::Ring> holeRings;
  for (const auto& h : holes)
    holeRings.push_back(ring(h));
  lattice::PolygonTriangulator tri;
  lattice::Buffer<std::int64_t> out;
  Result r;
  r.Count = tri.Triangulate(ring(outer), holeRings, out);
  EXPECT_EQ(out.size(), 3 * r.Count);
  for (std::size_t t = 0; t < r.Count; ++t)
  {
    const std::vector<Vec2> tri3 = { pts[out[3 * t]], pts[out[3 * t + 1]], pts[out[3 * t + 2]] };
    const double a = meshchecks::Shoelace(tri3);
    r.Area += a;
    r.MinArea = std::min(r.MinArea, a);
  }
  return r;
}

std::vector<std::int64_t> Range(std::int64_t from, std::int64_t to)
{
  std::vector<std::int64_t> ids(static_cast<std::size_t>(to - from));
  std::iota(ids.begin(), ids.end(), from);
  return ids;
}
}

TEST(PolygonTriangulator, ConvexPolygon)
{
  std::vector<Vec2> pts;
  for (int k = 0; k < 12; ++k)
    pts.push_back({ std::cos(k * 0.5235987755982988), std::sin(k * 0.5235987755982988) });
  const Result r = TriangulatePolygon(pts, Range(0, 12));
  EXPECT_EQ(r.Count, 10u);
  EXPECT_NEAR(r.Area, meshchecks::Shoelace(pts), 1e-14);
  EXPECT_GT(r.MinArea, 0.0);
}

TEST(PolygonTriangulator, ConcaveCombWithCollinearPoints)
{
  const std::vector<Vec2> pts = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 }, { 3, 2 }, { 2.5, 2 },
    { 2.5, 0.5 }, { 2, 0.5 }, { 2, 2 }, { 1, 2 }, { 1, 0.5 }, { 0.5, 0.5 }, { 0.5, 2 }, { 0, 2 },
    { 0, 1 } };
  const Result r = TriangulatePolygon(pts, Range(0, static_cast<std::int64_t>(pts.size())));
  EXPECT_NEAR(r.Area, meshchecks::Shoelace(pts), 1e-13);
  EXPECT_GT(r.MinArea, 0.0);
  EXPECT_EQ(r.Count, pts.size() - 2);
}

TEST(PolygonTriangulator, SquareWithTwoHoles)
{
  std::vector<Vec2> pts = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  // Clockwise holes.
  const std::vector<Vec2> h1 = { { 0.2, 0.25 }, { 0.2, 0.4 }, { 0.45, 0.4 }, { 0.4, 0.2 } };
  const std::vector<Vec2> h2 = { { 0.6, 0.55 }, { 0.65, 0.8 }, { 0.8, 0.7 } };
  pts.insert(pts.end(), h1.begin(), h1.end());
  pts.insert(pts.end(), h2.begin(), h2.end());
  const Result r = TriangulatePolygon(pts, Range(0, 4), { Range(4, 8), Range(8, 11) });
  EXPECT_NEAR(r.Area, 1.0 + meshchecks::Shoelace(h1) + meshchecks::Shoelace(h2), 1e-14);
  EXPECT_GT(r.MinArea, 0.0);
  // n + 2h - 2 triangles for n vertices and h holes.
  EXPECT_EQ(r.Count, 11u + 4u - 2u);
}

TEST(PolygonTriangulator, RepeatedVerticesAreIgnored)
{
  const std::vector<Vec2> pts = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  const Result r = TriangulatePolygon(pts, { 0, 1, 1, 2, 3, 3, 0 });
  EXPECT_EQ(r.Count, 2u);
  EXPECT_NEAR(r.Area, 1.0, 1e-15);
}
