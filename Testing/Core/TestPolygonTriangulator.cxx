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

std::vector<std::pair<std::int64_t, std::int64_t>> RingEdges(const std::vector<std::int64_t>& ring)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  for (std::size_t k = 0; k < ring.size(); ++k)
    edges.emplace_back(ring[k], ring[(k + 1) % ring.size()]);
  return edges;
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
      auto edges = RingEdges(outerIds);
      for (const auto& e : RingEdges(holeIds))
        edges.push_back(e);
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
