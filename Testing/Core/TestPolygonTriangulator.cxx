// Polygon triangulation of cell polygons: area kept, triangles counter-clockwise.
#include "MeshChecks.h"
#include "PolygonTriangulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>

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

namespace
{
// Checks a triangulation of the polygon whose directed edges are `polygonEdges` and whose
// area is `expected`: triangles counter-clockwise, no directed edge used twice, every edge
// without its reverse one of the polygon's own, centroids inside (`inside`), area to 1e-12
// relative. Returns a description of the first failure, empty when it is fine.
template<typename Inside>
std::string CheckCover(const std::vector<Vec2>& pts, const lattice::Buffer<std::int64_t>& out,
  std::size_t count, std::vector<std::pair<std::int64_t, std::int64_t>> polygonEdges,
  double expected, const Inside& inside)
{
  if (out.size() != 3 * count)
    return "count differs from the ids written";
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  double area = 0.0;
  for (std::size_t t = 0; t < count; ++t)
  {
    const Vec2 &a = pts[static_cast<std::size_t>(out[3 * t])],
               &b = pts[static_cast<std::size_t>(out[3 * t + 1])],
               &c = pts[static_cast<std::size_t>(out[3 * t + 2])];
    const double twice = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
    if (!(twice > 0.0))
      return "triangle " + std::to_string(t) + " is not counter-clockwise";
    if (!inside(Vec2{ (a.u + b.u + c.u) / 3, (a.v + b.v + c.v) / 3 }))
      return "triangle " + std::to_string(t) + " lies outside the polygon";
    area += 0.5 * twice;
    for (int e = 0; e < 3; ++e)
      edges.emplace_back(out[3 * t + e], out[3 * t + (e + 1) % 3]);
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end())
    return "a directed edge is used twice";
  std::sort(polygonEdges.begin(), polygonEdges.end());
  for (const auto& e : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first)) &&
      !std::binary_search(polygonEdges.begin(), polygonEdges.end(), e))
      return "boundary edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
        " is not the polygon's";
  if (!(std::abs(area - expected) <= 1e-12 * std::abs(expected)))
    return "area " + std::to_string(area) + " instead of " + std::to_string(expected);
  return {};
}

bool InsideRings(
  const std::vector<Vec2>& pts, const std::vector<std::vector<std::int64_t>>& rings, const Vec2& q)
{
  bool in = false;
  for (const auto& ring : rings)
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    {
      const Vec2& a = pts[static_cast<std::size_t>(ring[i])];
      const Vec2& b = pts[static_cast<std::size_t>(ring[j])];
      if ((a.v > q.v) != (b.v > q.v) && q.u < (b.u - a.u) * (q.v - a.v) / (b.v - a.v) + a.u)
        in = !in;
    }
  return in;
}

// The directed edges of every ring, ring after ring.
std::vector<std::pair<std::int64_t, std::int64_t>> RingEdges(
  const std::vector<std::vector<std::int64_t>>& rings)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  for (const std::vector<std::int64_t>& ring : rings)
    for (std::size_t k = 0; k < ring.size(); ++k)
      edges.emplace_back(ring[k], ring[(k + 1) % ring.size()]);
  return edges;
}
std::vector<std::pair<std::int64_t, std::int64_t>> RingEdges(const std::vector<std::int64_t>& ring)
{
  return RingEdges(std::vector<std::vector<std::int64_t>>{ ring });
}
}

// A ring touching itself once, at vertex 7, around a clockwise hole, from the fuzz input
// Testing/Fuzz/corpus/crash-hole-touching-once. Hole vertex 8 lies on the line through outer
// vertices 5 and 7 (v = u - 0.16) but, in doubles, a few 1e-18 on the side of 6: a
// floating-point ear test clipped (5, 6, 7) across it, ran out of ears and forced overlapping
// triangles.
TEST(PolygonTriangulator, HoleTouchingOnceWithCollinearVertex)
{
  std::vector<Vec2> pts(16);
  pts[0] = { 0, 0 };
  pts[4] = { 0.04, 0.84 };
  pts[5] = { 0.16, 0 };
  pts[6] = { 0.8, 0.24 };
  pts[7] = { 16.0 / 27, 0.4325925925925927 };
  pts[8] = { 0.24, 0.08 };
  pts[9] = { 0.2, 0.08 };
  pts[10] = { 0.24, 0.48 };
  pts[11] = { 0.28, 0.24 };
  pts[12] = { 0.24, 0.76 };
  pts[13] = { 0.96, 0.8 };
  pts[14] = { 0.96, 0.84 };
  pts[15] = { 0.76, 0.96 };
  const std::vector<std::int64_t> ring = { 4, 0, 5, 6, 7, 8, 9, 10, 11, 12, 7, 13, 14, 15 };
  const std::vector<std::int64_t> outer = { 4, 0, 5, 6, 7, 13, 14, 15 };
  const std::vector<std::int64_t> hole = { 7, 8, 9, 10, 11, 12 };
  const auto inside = [&](const Vec2& q) { return InsideRings(pts, { outer, hole }, q); };
  auto toRing = [&pts](const std::vector<std::int64_t>& ids)
  {
    lattice::Ring r;
    for (std::int64_t id : ids)
      r.push_back({ id, pts[static_cast<std::size_t>(id)] });
    return r;
  };
  auto edges = RingEdges(ring);
  std::vector<Vec2> outerPts, holePts;
  for (auto id : outer)
    outerPts.push_back(pts[static_cast<std::size_t>(id)]);
  for (auto id : hole)
    holePts.push_back(pts[static_cast<std::size_t>(id)]);
  const double expected = meshchecks::Shoelace(outerPts) + meshchecks::Shoelace(holePts);
  EXPECT_NEAR(expected, 0.48903703703703699, 1e-15);
  {
    lattice::PolygonTriangulator tri;
    lattice::Buffer<std::int64_t> out;
    const std::size_t count = tri.Triangulate(toRing(ring), {}, out);
    EXPECT_EQ(CheckCover(pts, out, count, edges, expected, inside), "");
    // Every vertex is used: 14 ring vertices, one of them twice, around one hole.
    EXPECT_EQ(count, 12u);
  }
  {
    // The same region as an outer ring and a hole touching it at 7.
    lattice::PolygonTriangulator tri;
    lattice::Buffer<std::int64_t> out;
    const std::size_t count = tri.Triangulate(toRing(outer), { toRing(hole) }, out);
    EXPECT_EQ(CheckCover(pts, out, count, edges, expected, inside), "");
  }
}

namespace
{
using IPoint = std::pair<std::int64_t, std::int64_t>;

std::int64_t Cross(const IPoint& a, const IPoint& b, const IPoint& c)
{
  return (b.first - a.first) * (c.second - a.second) - (b.second - a.second) * (c.first - a.first);
}

bool OnSegment(const IPoint& a, const IPoint& b, const IPoint& p)
{
  return Cross(a, b, p) == 0 && std::min(a.first, b.first) <= p.first &&
    p.first <= std::max(a.first, b.first) && std::min(a.second, b.second) <= p.second &&
    p.second <= std::max(a.second, b.second);
}

// Whether closed segments (a, b) and (c, d) meet.
bool SegmentsMeet(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d)
{
  const std::int64_t d1 = Cross(c, d, a), d2 = Cross(c, d, b), d3 = Cross(a, b, c),
                     d4 = Cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return OnSegment(c, d, a) || OnSegment(c, d, b) || OnSegment(a, b, c) || OnSegment(a, b, d);
}

std::int64_t TwiceArea(const std::vector<IPoint>& p)
{
  std::int64_t s = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    s += p[i].first * p[(i + 1) % p.size()].second - p[(i + 1) % p.size()].first * p[i].second;
  return s;
}

bool Simple(const std::vector<IPoint>& p)
{
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent)
      {
        // Adjacent edges meet only at their shared vertex: not folded back on each other.
        const std::size_t shared = j == i + 1 ? j : i;
        const IPoint& o = p[shared];
        const IPoint& x = p[(shared + n - 1) % n];
        const IPoint& y = p[(shared + 1) % n];
        if (Cross(x, o, y) == 0 && (OnSegment(o, x, y) || OnSegment(o, y, x)))
          return false;
        continue;
      }
      if (SegmentsMeet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
        return false;
    }
  return n >= 3;
}

// Strictly inside (not on the boundary of) the simple polygon p.
bool StrictlyInside(const std::vector<IPoint>& p, const IPoint& q)
{
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
  {
    if (OnSegment(p[i], p[j], q))
      return false;
    if ((p[i].second > q.second) != (p[j].second > q.second))
    {
      // q.u < crossing u, in integers: sign depends on the edge direction.
      const std::int64_t lhs = (q.first - p[i].first) * (p[j].second - p[i].second);
      const std::int64_t rhs = (p[j].first - p[i].first) * (q.second - p[i].second);
      if (p[j].second > p[i].second ? lhs < rhs : lhs > rhs)
        in = !in;
    }
  }
  return in;
}

// A random simple counter-clockwise polygon on the grid [0, 24]^2 (star-shaped around the
// middle) and a clockwise hole inside it that touches it at exactly one of its vertices; hole
// vertices are often put on a lattice point of a diagonal from the touching vertex, so that
// they are collinear with two outer vertices. Returns false when the draw is rejected.
template<typename Rng>
bool RandomTouchingHole(Rng& rng, std::vector<IPoint>& outer, std::vector<IPoint>& hole,
  std::size_t& touch, bool& collinear)
{
  auto uniform = [&rng](int lo, int hi) { return lo + static_cast<int>(rng() % (hi - lo + 1)); };
  const int n = uniform(4, 11);
  std::vector<double> angles;
  for (int k = 0; k < n; ++k)
    angles.push_back(6.283185307179586 * static_cast<double>(rng() % 100000) / 100000.0);
  std::sort(angles.begin(), angles.end());
  outer.clear();
  for (double t : angles)
  {
    const double r = uniform(4, 12);
    const IPoint p{ std::llround(12 + r * std::cos(t)), std::llround(12 + r * std::sin(t)) };
    if (outer.empty() || outer.back() != p)
      outer.push_back(p);
  }
  while (outer.size() > 1 && outer.back() == outer.front())
    outer.pop_back();
  if (!Simple(outer) || TwiceArea(outer) <= 0)
    return false;
  touch = static_cast<std::size_t>(uniform(0, static_cast<int>(outer.size()) - 1));
  const IPoint P = outer[touch];
  std::vector<IPoint> inner;
  collinear = false;
  const int m = uniform(2, 6);
  for (int tries = 0; tries < 200 && static_cast<int>(inner.size()) < m; ++tries)
  {
    IPoint q{ uniform(0, 24), uniform(0, 24) };
    if (rng() % 2 == 0)
    {
      // A lattice point strictly between P and another outer vertex.
      const IPoint& o = outer[rng() % outer.size()];
      const std::int64_t dx = o.first - P.first, dy = o.second - P.second;
      std::int64_t g = std::abs(dx), h = std::abs(dy);
      while (h != 0)
      {
        const std::int64_t r = g % h;
        g = h;
        h = r;
      }
      if (g < 2)
        continue;
      const std::int64_t k = 1 + static_cast<std::int64_t>(rng() % static_cast<unsigned>(g - 1));
      q = { P.first + k * dx / g, P.second + k * dy / g };
    }
    if (StrictlyInside(outer, q) && std::find(inner.begin(), inner.end(), q) == inner.end())
      inner.push_back(q);
  }
  if (inner.size() < 2)
    return false;
  // Order P and the inner points by angle around their mean: a star-shaped hole.
  inner.push_back(P);
  double cu = 0, cv = 0;
  for (const IPoint& q : inner)
  {
    cu += static_cast<double>(q.first) / static_cast<double>(inner.size());
    cv += static_cast<double>(q.second) / static_cast<double>(inner.size());
  }
  std::sort(inner.begin(), inner.end(),
    [cu, cv](const IPoint& x, const IPoint& y)
    {
      return std::atan2(static_cast<double>(x.second) - cv, static_cast<double>(x.first) - cu) >
        std::atan2(static_cast<double>(y.second) - cv, static_cast<double>(y.first) - cu);
    });
  const auto at = std::find(inner.begin(), inner.end(), P);
  std::rotate(inner.begin(), at, inner.end());
  hole = inner;
  if (!Simple(hole) || TwiceArea(hole) >= 0)
    return false;
  // The hole meets the outer ring at P only.
  for (std::size_t i = 0; i < hole.size(); ++i)
    for (std::size_t j = 0; j < outer.size(); ++j)
    {
      const IPoint &a = hole[i], &b = hole[(i + 1) % hole.size()];
      const IPoint &c = outer[j], &d = outer[(j + 1) % outer.size()];
      const bool atP = (a == P || b == P) && (c == P || d == P);
      if (atP)
      {
        // Both edges leave P: they may only share P, not run along each other.
        const IPoint& x = a == P ? b : a;
        const IPoint& y = c == P ? d : c;
        if (Cross(P, x, y) == 0 && (OnSegment(P, x, y) || OnSegment(P, y, x)))
          return false;
        continue;
      }
      if (SegmentsMeet(a, b, c, d))
        return false;
    }
  // Whether a hole vertex lies on the line through two outer vertices.
  for (std::size_t i = 1; i < hole.size(); ++i)
    for (std::size_t j = 0; j < outer.size(); ++j)
      for (std::size_t k = j + 1; k < outer.size(); ++k)
        collinear = collinear || Cross(outer[j], outer[k], hole[i]) == 0;
  return true;
}
}

// Random polygons with a hole touching the outer ring at one vertex, given both as one ring
// touching itself and as an outer ring with a hole, at scales that keep grid points exact in
// binary (1, 1/32) and at one that does not (1/25, as in the fuzz target).
TEST(PolygonTriangulator, RandomHolesTouchingOnce)
{
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  auto rng = [&state]()
  {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  int cases = 0, collinearCases = 0;
  for (int draw = 0; draw < 200000 && cases < 3000; ++draw)
  {
    std::vector<IPoint> outer, hole;
    std::size_t touch = 0;
    bool collinear = false;
    if (!RandomTouchingHole(rng, outer, hole, touch, collinear))
      continue;
    ++cases;
    collinearCases += collinear ? 1 : 0;
    const double expectedTwice = static_cast<double>(TwiceArea(outer) + TwiceArea(hole));
    for (const double grid : { 1.0, 32.0, 25.0 })
    {
      // Ids: outer vertices 0..n-1, hole vertices (but P, hole[0]) n, n+1, ...
      std::vector<Vec2> pts;
      for (const IPoint& p : outer)
        pts.push_back(
          { static_cast<double>(p.first) / grid, static_cast<double>(p.second) / grid });
      std::vector<std::int64_t> outerIds, holeIds;
      for (std::size_t k = 0; k < outer.size(); ++k)
        outerIds.push_back(static_cast<std::int64_t>(k));
      holeIds.push_back(static_cast<std::int64_t>(touch));
      for (std::size_t k = 1; k < hole.size(); ++k)
      {
        holeIds.push_back(static_cast<std::int64_t>(pts.size()));
        pts.push_back({ static_cast<double>(hole[k].first) / grid,
          static_cast<double>(hole[k].second) / grid });
      }
      // One ring: the outer ring from a random start, the hole spliced in at P.
      std::vector<std::int64_t> pinched;
      const std::size_t start = rng() % outer.size();
      for (std::size_t k = 0; k < outer.size(); ++k)
      {
        const std::size_t i = (start + k) % outer.size();
        pinched.push_back(static_cast<std::int64_t>(i));
        if (i == touch)
          for (std::size_t h = 1; h < holeIds.size(); ++h)
            pinched.push_back(holeIds[h]);
        if (i == touch)
          pinched.push_back(static_cast<std::int64_t>(touch));
      }
      auto toRing = [&pts](const std::vector<std::int64_t>& ids)
      {
        lattice::Ring r;
        for (std::int64_t id : ids)
          r.push_back({ id, pts[static_cast<std::size_t>(id)] });
        return r;
      };
      const auto edges = RingEdges({ outerIds, holeIds });
      const double expected = 0.5 * expectedTwice / (grid * grid);
      const auto inside = [&](const Vec2& q) { return InsideRings(pts, { outerIds, holeIds }, q); };
      std::ostringstream what;
      what << "draw " << draw << " grid " << grid << " outer";
      for (const IPoint& p : outer)
        what << " (" << p.first << "," << p.second << ")";
      what << " hole";
      for (const IPoint& p : hole)
        what << " (" << p.first << "," << p.second << ")";
      {
        lattice::PolygonTriangulator tri;
        lattice::Buffer<std::int64_t> out;
        const std::size_t count = tri.Triangulate(toRing(pinched), {}, out);
        ASSERT_EQ(CheckCover(pts, out, count, edges, expected, inside), "")
          << "pinched ring, " << what.str();
      }
      {
        lattice::PolygonTriangulator tri;
        lattice::Buffer<std::int64_t> out;
        const std::size_t count = tri.Triangulate(toRing(outerIds), { toRing(holeIds) }, out);
        ASSERT_EQ(CheckCover(pts, out, count, edges, expected, inside), "")
          << "outer and hole, " << what.str();
      }
    }
  }
  EXPECT_EQ(cases, 3000);
  EXPECT_GT(collinearCases, 300);
}

// The polygon of cell (1, 0) from the fuzz input Testing/Fuzz/corpus/crash-nested-pinches: one
// outer ring touching itself at three points, 11, 13 and 15, the pinch at 13 nested in the
// one at 15 and interleaved with the one at 11. Split at its repeats in the order of a stack
// (13 first), it became an outer piece with two clockwise triangles (13, 14, 15) and (11, 12,
// 13) touching each other and it, and the triangles covered 0.34375 instead of 0.3125. Only the
// touch at 15 separates the region (two wedges of it meet there); at 11 and 13 the ring's own
// pairing of its edges is the region's.
TEST(PolygonTriangulator, NestedPinches)
{
  std::vector<Vec2> pts(18);
  pts[4] = { 0.5, 1 };
  pts[8] = { 0.75, 0 };
  pts[9] = { 1, 0.5 };
  pts[10] = { 0.75, 1 };
  pts[11] = { 0.58333333333333337, 0.75 };
  pts[12] = { 0.75, 0.75 };
  pts[13] = { 0.625, 0.625 };
  pts[14] = { 0.75, 0.25 };
  pts[15] = { 0.5, 0.5 };
  pts[16] = { 0.5, 1.0 / 12.0 };
  pts[17] = { 0.5, 0.75 };
  const std::vector<std::int64_t> ring = { 16, 8, 9, 10, 4, 11, 12, 13, 14, 15, 13, 11, 17, 15 };
  std::vector<Vec2> ringPts;
  for (auto id : ring)
    ringPts.push_back(pts[static_cast<std::size_t>(id)]);
  const double expected = meshchecks::Shoelace(ringPts);
  EXPECT_NEAR(expected, 0.3125, 1e-15);
  const auto inside = [&](const Vec2& q) { return InsideRings(pts, { ring }, q); };
  // From every start along the ring, and with the closing point repeated.
  for (std::size_t start = 0; start < ring.size(); ++start)
    for (const bool closed : { false, true })
    {
      lattice::Ring r;
      for (std::size_t k = 0; k <= ring.size(); ++k)
        if (k < ring.size() || closed)
        {
          const std::int64_t id = ring[(start + k) % ring.size()];
          r.push_back({ id, pts[static_cast<std::size_t>(id)] });
        }
      lattice::PolygonTriangulator tri;
      lattice::Buffer<std::int64_t> out;
      const std::size_t count = tri.Triangulate(r, {}, out);
      EXPECT_EQ(CheckCover(pts, out, count, RingEdges(ring), expected, inside), "")
        << "start " << start << (closed ? ", closed" : "");
    }
}

// A cell polygon from the fuzz input Testing/Fuzz/corpus/crash-spike-twisted-by-ulps: the ring
// leaves its region at 274 along a spike out and back (274 -> 287 -> 273 -> 274) whose two
// sides, meant to lie on one line, cross by a few ulps, so that at 274 its arriving edge comes
// before its leaving one counter-clockwise (exactly, not by rounding). Ends along one
// direction up to rounding are ordered as the region needs: the spike is cut off there.
TEST(PolygonTriangulator, SpikeTwistedByUlps)
{
  std::vector<Vec2> pts(330);
  pts[287] = { 0.071428571428571425, 0.068681318681318673 };
  pts[273] = { 0.046712802768166084, 0.064878892733564009 };
  pts[274] = { 0.03125, 0.0625 };
  pts[275] = { 0.047739852398523984, 0.066305350553505532 };
  pts[288] = { 0.071428571428571425, 0.071771978021978017 };
  pts[31] = { 0.071428571428571425, 0.125 };
  pts[325] = { 0.01, 0.125 };
  pts[326] = { 0.0049999999999999992, 0.0625 };
  const std::vector<std::int64_t> ring = { 287, 273, 274, 275, 288, 31, 325, 326, 326, 274, 287 };
  const std::vector<std::int64_t> region = { 274, 275, 288, 31, 325, 326 };
  std::vector<Vec2> regionPts;
  for (auto id : region)
    regionPts.push_back(pts[static_cast<std::size_t>(id)]);
  const double expected = meshchecks::Shoelace(regionPts);
  const auto inside = [&](const Vec2& q) { return InsideRings(pts, { region }, q); };
  lattice::Ring r;
  for (auto id : ring)
    r.push_back({ id, pts[static_cast<std::size_t>(id)] });
  lattice::PolygonTriangulator tri;
  lattice::Buffer<std::int64_t> out;
  const std::size_t count = tri.Triangulate(r, {}, out);
  EXPECT_EQ(CheckCover(pts, out, count, RingEdges(region), expected, inside), "");
}

namespace
{
// A region of cells of an n x n grid, the even-odd union of random squares, bounded by
// rings over its boundary edges (counter-clockwise around the region). Where two cells touch
// diagonally only, two boundary passes meet at the corner; the passes are paired there at
// random, merging the rings they belong to when different (and now and then splitting one),
// so rings touch themselves and each other in nested and interleaved orders. Returns the
// rings as grid point ids (i * (n + 1) + j for point (i, j)) and the number of cells.
template<typename Rng>
std::vector<std::vector<std::int64_t>> RandomCellRegion(Rng& rng, int n, int& cellCount)
{
  std::vector<char> cells(static_cast<std::size_t>(n * n), 0);
  auto cell = [&cells, n](int i, int j)
  { return i >= 0 && j >= 0 && i < n && j < n && cells[static_cast<std::size_t>(i * n + j)]; };
  const int squares = 2 + static_cast<int>(rng() % 7);
  for (int s = 0; s < squares; ++s)
  {
    const int size = 1 + static_cast<int>(rng() % 3);
    const int i0 = static_cast<int>(rng() % static_cast<unsigned>(n - size + 1));
    const int j0 = static_cast<int>(rng() % static_cast<unsigned>(n - size + 1));
    for (int i = i0; i < i0 + size; ++i)
      for (int j = j0; j < j0 + size; ++j)
        cells[static_cast<std::size_t>(i * n + j)] ^= 1;
  }
  cellCount = static_cast<int>(std::count(cells.begin(), cells.end(), 1));
  auto id = [n](int i, int j) { return static_cast<std::int64_t>(i * (n + 1) + j); };
  // Boundary edges, counter-clockwise around each cell, those between two cells left out.
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  std::vector<int> owner; // the cell of each edge
  auto add = [&edges, &owner](std::int64_t a, std::int64_t b, int c)
  {
    edges.emplace_back(a, b);
    owner.push_back(c);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
    {
      if (!cell(i, j))
        continue;
      const int c = i * n + j;
      if (!cell(i, j - 1))
        add(id(i, j), id(i + 1, j), c);
      if (!cell(i + 1, j))
        add(id(i + 1, j), id(i + 1, j + 1), c);
      if (!cell(i, j + 1))
        add(id(i + 1, j + 1), id(i, j + 1), c);
      if (!cell(i - 1, j))
        add(id(i, j + 1), id(i, j), c);
    }
  // next[e]: the edge after e; at first the edge leaving e's end along the same cell, which
  // bounds the cell's corner there: the faces of the region.
  std::vector<std::size_t> next(edges.size());
  std::vector<std::size_t> pinches; // edges arriving at a corner where two passes meet
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    std::vector<std::size_t> leaving;
    for (std::size_t f = 0; f < edges.size(); ++f)
      if (edges[f].first == edges[e].second)
        leaving.push_back(f);
    next[e] = leaving.front();
    if (leaving.size() == 2)
    {
      for (std::size_t f : leaving)
        if (owner[f] == owner[e])
          next[e] = f;
      pinches.push_back(e);
    }
  }
  auto labels = [&]()
  {
    std::vector<int> label(edges.size(), -1);
    int count = 0;
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (label[e] < 0)
      {
        for (std::size_t f = e; label[f] < 0; f = next[f])
          label[f] = count;
        ++count;
      }
    return label;
  };
  // Pair the passes at the pinches in random order.
  for (std::size_t k = pinches.size(); k > 1; --k)
    std::swap(pinches[k - 1], pinches[rng() % k]);
  for (const std::size_t e : pinches)
  {
    std::size_t other = e;
    for (std::size_t f = 0; f < edges.size(); ++f)
      if (f != e && edges[f].second == edges[e].second)
        other = f;
    if (other < e)
      continue; // each corner once
    const std::vector<int> label = labels();
    if (label[e] != label[other] || rng() % 4 == 0)
      std::swap(next[e], next[other]);
  }
  std::vector<std::vector<std::int64_t>> rings;
  std::vector<char> used(edges.size(), 0);
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (used[e])
      continue;
    std::vector<std::int64_t> ring;
    for (std::size_t f = e; !used[f]; f = next[f])
    {
      used[f] = 1;
      ring.push_back(edges[f].first);
    }
    // A random start along it.
    std::rotate(
      ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(rng() % ring.size()), ring.end());
    rings.push_back(ring);
  }
  return rings;
}
}

// Regions of grid cells bounded by one ring touching itself at nested and interleaved corners,
// or by a counter-clockwise ring and clockwise holes touching it and each other at several
// corners, on grids whose points are exact in binary (1, 1/4) and not (1/12, 1/10): the
// triangles cover the region exactly once (area to 1e-12, counter-clockwise, no directed edge
// twice, no boundary edge but the rings').
TEST(PolygonTriangulator, RandomNestedPinches)
{
  std::uint64_t state = 0x2545f4914f6cdd1dull;
  auto rng = [&state]()
  {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  int singles = 0, withHoles = 0, pinchedSingles = 0;
  for (int draw = 0; draw < 8000; ++draw)
  {
    const int n = 3 + static_cast<int>(rng() % 5);
    int cellCount = 0;
    const auto rings = RandomCellRegion(rng, n, cellCount);
    if (rings.empty())
      continue;
    // One counter-clockwise ring, the others clockwise (holes): what Triangulate takes.
    auto twice = [n](const std::vector<std::int64_t>& ring)
    {
      std::int64_t s = 0;
      for (std::size_t k = 0; k < ring.size(); ++k)
      {
        const std::int64_t a = ring[k], b = ring[(k + 1) % ring.size()];
        s += (a / (n + 1)) * (b % (n + 1)) - (b / (n + 1)) * (a % (n + 1));
      }
      return s;
    };
    std::size_t outerIndex = rings.size();
    bool representable = true;
    for (std::size_t r = 0; r < rings.size(); ++r)
      if (twice(rings[r]) > 0)
      {
        representable = representable && outerIndex == rings.size();
        outerIndex = r;
      }
    if (!representable || outerIndex == rings.size())
      continue;
    std::vector<std::int64_t> sorted = rings[outerIndex];
    std::sort(sorted.begin(), sorted.end());
    const bool pinched = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    if (rings.size() == 1)
    {
      ++singles;
      pinchedSingles += pinched ? 1 : 0;
    }
    else
      ++withHoles;
    const auto edges = RingEdges(rings);
    for (const double grid : { 1.0, 4.0, 12.0, 10.0 })
    {
      std::vector<Vec2> pts;
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
          pts.push_back({ i / grid, j / grid });
      auto toRing = [&pts](const std::vector<std::int64_t>& ids)
      {
        lattice::Ring r;
        for (std::int64_t id : ids)
          r.push_back({ id, pts[static_cast<std::size_t>(id)] });
        return r;
      };
      std::vector<lattice::Ring> holes;
      for (std::size_t r = 0; r < rings.size(); ++r)
        if (r != outerIndex)
          holes.push_back(toRing(rings[r]));
      const double expected = cellCount / (grid * grid);
      const auto inside = [&](const Vec2& q) { return InsideRings(pts, rings, q); };
      lattice::PolygonTriangulator tri;
      lattice::Buffer<std::int64_t> out;
      const std::size_t count = tri.Triangulate(toRing(rings[outerIndex]), holes, out);
      std::ostringstream what;
      what << "draw " << draw << " grid " << grid << " n " << n << " rings";
      for (const auto& ring : rings)
      {
        what << " [";
        for (const std::int64_t p : ring)
          what << " (" << p / (n + 1) << "," << p % (n + 1) << ")";
        what << " ]";
      }
      ASSERT_EQ(CheckCover(pts, out, count, edges, expected, inside), "") << what.str();
    }
  }
  EXPECT_GT(singles, 2000);
  EXPECT_GT(pinchedSingles, 500);
  EXPECT_GT(withHoles, 300) << singles << " single rings, " << pinchedSingles << " pinched";
}

namespace
{
// One Triangulate call with a strategy, on rings of ids into `pts`, and what it did.
struct StrategyRun
{
  lattice::Buffer<std::int64_t> Out;
  std::size_t Count = 0;
  lattice::TriangulationStats Stats;
};

StrategyRun RunStrategy(const std::vector<Vec2>& pts, const std::vector<std::int64_t>& outer,
  const std::vector<std::vector<std::int64_t>>& holes,
  const lattice::TriangulationStrategy& strategy = {})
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
  StrategyRun run;
  run.Count = tri.Triangulate(ring(outer), holeRings, run.Out, strategy);
  run.Stats = tri.LastStats();
  return run;
}

// The signed area of the rings (holes clockwise): what the triangles must cover.
double RingsArea(const std::vector<Vec2>& pts, const std::vector<std::vector<std::int64_t>>& rings)
{
  double area = 0.0;
  for (const auto& ring : rings)
  {
    std::vector<Vec2> p;
    for (auto id : ring)
      p.push_back(pts[static_cast<std::size_t>(id)]);
    area += meshchecks::Shoelace(p);
  }
  return area;
}

// CheckCover without the tests that need simple rings (boundary edges the rings' own,
// centroids inside by even-odd): triangles counter-clockwise, no directed edge twice, area
// that of the rings.
std::string CheckTriangles(const std::vector<Vec2>& pts, const StrategyRun& run, double expected)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> own; // every edge passes as the rings'
  for (std::size_t k = 0; k + 2 < run.Out.size(); k += 3)
    for (std::size_t e = 0; e < 3; ++e)
      own.emplace_back(run.Out[k + e], run.Out[k + (e + 1) % 3]);
  return CheckCover(pts, run.Out, run.Count, own, expected, [](const Vec2&) { return true; });
}

std::size_t Removed(const lattice::TriangulationStats& stats)
{
  std::size_t total = 0;
  for (std::size_t n : stats.Rungs.Removed)
    total += n;
  return total;
}

using lattice::EarRung;
using lattice::HolePlacement;
}

// The ear ladder, rung by rung. On weakly simple rings (all the pipeline produces) only
// ProperEar and, for degenerate leftovers, FlatAfterLap are reached: over the polygons of the
// earcut fixtures, the fuzz corpus and the other core tests, RepeatedVertex, ForcedConvex,
// AnyAfterThreeLaps and the joins of touching holes never act (a hole touching its face at a
// point is merged into the face's boundary walk first). They exist for rings that cross
// themselves or each other, so they are tested on such rings (found by a search over small
// grid polygons), with the strategy parameter showing that the rung is what does the work.

// A convex polygon: every vertex goes as a proper ear, no fallback, no retry.
TEST(PolygonTriangulator, EarLadderConvexPolygonUsesProperEarsOnly)
{
  std::vector<Vec2> pts;
  for (int k = 0; k < 12; ++k)
    pts.push_back({ std::cos(k * 0.5235987755982988), std::sin(k * 0.5235987755982988) });
  const auto outer = Range(0, 12);
  const StrategyRun run = RunStrategy(pts, outer, {});
  EXPECT_EQ(CheckCover(pts, run.Out, run.Count, RingEdges(outer), RingsArea(pts, { outer }),
              [&](const Vec2& q) { return InsideRings(pts, { outer }, q); }),
    "");
  EXPECT_EQ(run.Count, 10u);
  EXPECT_EQ(run.Stats.Rungs[EarRung::ProperEar], 10u);
  EXPECT_EQ(Removed(run.Stats), 10u);
  EXPECT_EQ(run.Stats.PlacementsTried, 1u);
}

// Repeated consecutive input vertices are dropped when the ring is linked, before the ladder:
// RepeatedVertex is for the copies of a point that joining a hole puts next to each other.
TEST(PolygonTriangulator, EarLadderRepeatedInputVerticesAreDroppedFirst)
{
  const std::vector<Vec2> pts = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  const StrategyRun run = RunStrategy(pts, { 0, 1, 1, 2, 3, 3, 0 }, {});
  EXPECT_EQ(CheckCover(pts, run.Out, run.Count, RingEdges({ 0, 1, 2, 3 }), 1.0,
              [](const Vec2&) { return true; }),
    "");
  EXPECT_EQ(run.Stats.Rungs[EarRung::ProperEar], 2u);
  EXPECT_EQ(run.Stats.Rungs[EarRung::RepeatedVertex], 0u);
}

// A zero-width spike up from (2, 2) to (2, 4) and back to (2, 3) on the same line: the spike
// encloses nothing and is never an ear; after a lap without a clip it is dropped, without a
// triangle. Capped at ProperEar the triangles are the same but the spike is left over.
TEST(PolygonTriangulator, EarLadderFlatAfterLapDropsCollinearSpike)
{
  const std::vector<Vec2> pts = { { 0, 0 }, { 4, 0 }, { 4, 2 }, { 2, 2 }, { 2, 4 }, { 2, 3 },
    { 0, 2 } };
  const auto outer = Range(0, 7);
  const double expected = RingsArea(pts, { outer });
  EXPECT_EQ(expected, 9.0);
  const StrategyRun run = RunStrategy(pts, outer, {});
  EXPECT_EQ(CheckTriangles(pts, run, expected), "");
  EXPECT_GT(run.Stats.Rungs[EarRung::FlatAfterLap], 0u);
  EXPECT_EQ(Removed(run.Stats), outer.size() - 2);
  EXPECT_EQ(run.Stats.Rungs[EarRung::ForcedConvex] + run.Stats.Rungs[EarRung::AnyAfterThreeLaps] +
      run.Stats.Rungs[EarRung::RepeatedVertex],
    0u);
  lattice::TriangulationStrategy earsOnly;
  earsOnly.LastRung = EarRung::ProperEar;
  const StrategyRun capped = RunStrategy(pts, outer, {}, earsOnly);
  EXPECT_EQ(std::vector<std::int64_t>(capped.Out.begin(), capped.Out.end()),
    std::vector<std::int64_t>(run.Out.begin(), run.Out.end()));
  EXPECT_LT(Removed(capped.Stats), outer.size() - 2);
}

// Three points on one line up to rounding (from the earcut fixtures): no corner is convex
// beyond rounding, so there is no ear; the sliver is dropped after a lap, without a triangle
// that would read as flat or clockwise.
TEST(PolygonTriangulator, EarLadderFlatAfterLapDropsSliver)
{
  const std::vector<Vec2> pts = { { 0.66666666666666663, 0.5 },
    { 0.69696969696969691, 0.48484848484848486 }, { 0.75, 0.45833333333333331 } };
  const StrategyRun run = RunStrategy(pts, { 0, 1, 2, 2 }, {});
  EXPECT_EQ(run.Count, 0u);
  EXPECT_EQ(run.Stats.Rungs[EarRung::FlatAfterLap], 1u);
  EXPECT_EQ(Removed(run.Stats), 1u);
}

// A ring winding twice around its first vertex (2, 2), crossing itself: a fan of four
// triangles over one and a half turns. Every corner's triangle has another vertex on its
// boundary, so there is no proper ear; after two laps the convex corner (4, 4) is clipped
// anyway, which opens the rest to ears, and the fan covers the ring's signed area (twice where
// it winds twice). Without ForcedConvex nothing at all is written.
TEST(PolygonTriangulator, EarLadderForcedConvexOpensRingWindingTwice)
{
  const std::vector<Vec2> pts = { { 2, 2 }, { 4, 4 }, { 1, 3 }, { 2, 0 }, { 3, 3 }, { 0, 4 } };
  const auto outer = Range(0, 6);
  const double expected = RingsArea(pts, { outer });
  EXPECT_EQ(expected, 6.0);
  const StrategyRun run = RunStrategy(pts, outer, {});
  EXPECT_EQ(CheckCover(pts, run.Out, run.Count, RingEdges(outer), expected,
              [](const Vec2&) { return true; }),
    "");
  EXPECT_EQ(run.Count, 4u);
  EXPECT_EQ(run.Stats.Rungs[EarRung::ForcedConvex], 1u);
  EXPECT_EQ(run.Stats.Rungs[EarRung::ProperEar], 3u);
  lattice::TriangulationStrategy upToFlat;
  upToFlat.LastRung = EarRung::FlatAfterLap;
  const StrategyRun capped = RunStrategy(pts, outer, {}, upToFlat);
  EXPECT_EQ(capped.Count, 0u);
  EXPECT_EQ(Removed(capped.Stats), 0u);
}

// An outer ring given clockwise encloses nothing the clipper can cover: no corner is convex or
// flat, and only the last rung, dropping a vertex after three laps, ends the loop. Nothing is
// written (any triangle would be clockwise); capped below it, the loop gives up instead.
TEST(PolygonTriangulator, EarLadderAnyAfterThreeLapsEndsClockwiseRing)
{
  const std::vector<Vec2> pts = { { 0, 0 }, { 1, 3 }, { 3, 1 } };
  const StrategyRun run = RunStrategy(pts, { 0, 1, 2 }, {});
  EXPECT_EQ(run.Count, 0u);
  EXPECT_EQ(run.Stats.Rungs[EarRung::AnyAfterThreeLaps], 1u);
  EXPECT_EQ(Removed(run.Stats), 1u);
  lattice::TriangulationStrategy upToConvex;
  upToConvex.LastRung = EarRung::ForcedConvex;
  const StrategyRun capped = RunStrategy(pts, { 0, 1, 2 }, {}, upToConvex);
  EXPECT_EQ(capped.Count, 0u);
  EXPECT_EQ(Removed(capped.Stats), 0u);
}

// A hole touching the outer ring at its corner (0, 0): the face's boundary walk takes it in,
// so nothing is left to join or bridge, and the first placement passes the check.
TEST(PolygonTriangulator, HolePlacementTouchingHoleNeedsNoRetry)
{
  const std::vector<Vec2> pts = { { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 3 }, { 3, 3 },
    { 3, 1 } };
  const std::vector<std::int64_t> outer = { 0, 1, 2, 3 }, hole = { 0, 4, 5, 6 };
  const double expected = RingsArea(pts, { outer, hole });
  EXPECT_EQ(expected, 10.0);
  const auto edges = RingEdges({ outer, hole });
  const StrategyRun run = RunStrategy(pts, outer, { hole });
  EXPECT_EQ(CheckCover(pts, run.Out, run.Count, edges, expected,
              [&](const Vec2& q) {
                return InsideRings(pts, { outer, hole }, q);
              }),
    "");
  EXPECT_EQ(run.Stats.PlacementsTried, 1u);
  EXPECT_EQ(run.Stats.Placement, HolePlacement::JoinWhereTouching);
  EXPECT_EQ(run.Stats.JoinedHoles + run.Stats.BridgedHoles, 0u);
  EXPECT_EQ(run.Stats.Rungs[EarRung::ProperEar], run.Count);
}

// A hole crossing itself and leaving the outer triangle through its corner (3, 3): at that
// point the rings keep their own pairing, the hole stays a hole touching the boundary, and it
// is joined there. The two copies of (3, 3) then meet and go as RepeatedVertex. The result
// passes the check at once; bridging the hole instead would cover the wrong area.
TEST(PolygonTriangulator, HolePlacementJoinWhereTouchingCrossingHole)
{
  const std::vector<Vec2> pts = { { 0, 4 }, { 2, 0 }, { 3, 3 }, { 1, 3 }, { 3, 4 }, { 2, 2 } };
  const std::vector<std::int64_t> outer = { 0, 1, 2 }, hole = { 3, 2, 4, 5 };
  const double expected = RingsArea(pts, { outer, hole });
  EXPECT_EQ(expected, 4.5);
  const auto edges = RingEdges({ outer, hole });
  const StrategyRun run = RunStrategy(pts, outer, { hole });
  EXPECT_EQ(
    CheckCover(pts, run.Out, run.Count, edges, expected, [](const Vec2&) { return true; }), "");
  EXPECT_EQ(run.Stats.PlacementsTried, 1u);
  EXPECT_EQ(run.Stats.Placement, HolePlacement::JoinWhereTouching);
  EXPECT_EQ(run.Stats.JoinedHoles, 1u);
  EXPECT_GT(run.Stats.Rungs[EarRung::RepeatedVertex], 0u);
  lattice::TriangulationStrategy bridgeOnly;
  bridgeOnly.Holes = { HolePlacement::BridgeAlways };
  const StrategyRun bridged = RunStrategy(pts, outer, { hole }, bridgeOnly);
  EXPECT_EQ(bridged.Stats.BridgedHoles, 1u);
  EXPECT_NE(CheckTriangles(pts, bridged, expected), "");
}

// A hole crossing itself, touching the outer ring at its corner (0, 4) and running along its
// top edge: joined there, the result fails the check (too much area); bridged, it passes, so
// the default strategy tries both and keeps the bridged one, which takes ForcedConvex and
// FlatAfterLap too.
TEST(PolygonTriangulator, HolePlacementBridgeAlwaysWinsForCrossingRings)
{
  const std::vector<Vec2> pts = { { 4, 1 }, { 3, 4 }, { 0, 4 }, { 0, 0 }, { 2, 3 }, { 1, 1 },
    { 1, 4 } };
  const std::vector<std::int64_t> outer = { 0, 1, 2, 3 }, hole = { 2, 4, 5, 6 };
  const double expected = RingsArea(pts, { outer, hole });
  EXPECT_EQ(expected, 11.5);
  const auto edges = RingEdges({ outer, hole });
  const StrategyRun run = RunStrategy(pts, outer, { hole });
  EXPECT_EQ(
    CheckCover(pts, run.Out, run.Count, edges, expected, [](const Vec2&) { return true; }), "");
  EXPECT_EQ(run.Stats.PlacementsTried, 2u);
  EXPECT_EQ(run.Stats.Placement, HolePlacement::BridgeAlways);
  EXPECT_EQ(run.Stats.BridgedHoles, 1u);
  EXPECT_GT(run.Stats.Rungs[EarRung::ForcedConvex], 0u);
  EXPECT_GT(run.Stats.Rungs[EarRung::FlatAfterLap], 0u);
  lattice::TriangulationStrategy joinOnly;
  joinOnly.Holes = { HolePlacement::JoinWhereTouching };
  const StrategyRun joined = RunStrategy(pts, outer, { hole }, joinOnly);
  EXPECT_EQ(joined.Stats.JoinedHoles, 1u);
  EXPECT_NE(CheckTriangles(pts, joined, expected), "");
  // The strategy list in the other order stops at the bridged result, which passes.
  lattice::TriangulationStrategy bridgeFirst;
  bridgeFirst.Holes = { HolePlacement::BridgeAlways, HolePlacement::JoinWhereTouching };
  const StrategyRun first = RunStrategy(pts, outer, { hole }, bridgeFirst);
  EXPECT_EQ(first.Stats.PlacementsTried, 1u);
  EXPECT_EQ(std::vector<std::int64_t>(first.Out.begin(), first.Out.end()),
    std::vector<std::int64_t>(run.Out.begin(), run.Out.end()));
  // The default overload is the default strategy.
  lattice::PolygonTriangulator tri;
  lattice::Buffer<std::int64_t> out;
  lattice::Ring outerRing, holeRing;
  for (auto id : outer)
    outerRing.push_back({ id, pts[static_cast<std::size_t>(id)] });
  for (auto id : hole)
    holeRing.push_back({ id, pts[static_cast<std::size_t>(id)] });
  EXPECT_EQ(tri.Triangulate(outerRing, { holeRing }, out), run.Count);
  EXPECT_EQ(std::vector<std::int64_t>(out.begin(), out.end()),
    std::vector<std::int64_t>(run.Out.begin(), run.Out.end()));
}
