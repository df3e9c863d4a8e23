// Constrained Delaunay triangulation with refinement of cell polygons: exact area, boundary
// and orientation, the Delaunay property, quality, the Steiner point cap, determinism, the
// fallback on crossing rings and the O(n log n) scaling.
#include "ConstrainedDelaunay.h"
#include "Predicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

using lattice::CdtStats;
using lattice::CellBox;
using lattice::ConstrainedDelaunay;
using lattice::RefinementOptions;
using lattice::Ring;
using lattice::Vec2;

namespace
{
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define LT_CDT_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LT_CDT_SANITIZED 1
#endif

const double Pi = 3.14159265358979323846;

struct Case
{
  std::vector<Ring> Rings;
  CellBox Box{ 0.0, 0.0, 1.0, 1.0 };
  std::int64_t NextId = 0;

  void Add(const std::vector<Vec2>& pts)
  {
    Ring r;
    for (const Vec2& p : pts)
      r.push_back({ this->NextId++, p });
    this->Rings.push_back(r);
  }
  std::size_t Vertices() const
  {
    std::size_t n = 0;
    for (const Ring& r : this->Rings)
      n += r.size();
    return n;
  }
};

struct Output
{
  bool Ok = false;
  lattice::Buffer<std::int64_t> Triangles;
  std::vector<Vec2> NewPoints;
  CdtStats Stats;
};

const std::int64_t FirstNew = 1000000000;

Output RunCdt(ConstrainedDelaunay& cdt, const Case& c, const RefinementOptions& o)
{
  std::vector<const Ring*> rings;
  for (const Ring& r : c.Rings)
    rings.push_back(&r);
  Output out;
  out.Ok = cdt.Triangulate(rings, c.Box, o, FirstNew, out.Triangles, out.NewPoints);
  out.Stats = cdt.LastStats();
  return out;
}

Output RunCdt(const Case& c, const RefinementOptions& o)
{
  ConstrainedDelaunay cdt;
  return RunCdt(cdt, c, o);
}

RefinementOptions Plain()
{
  RefinementOptions o;
  o.MinimumAngle = 0.0;
  return o;
}

double MinAngleDegrees(const Vec2& a, const Vec2& b, const Vec2& c)
{
  auto angle = [](const Vec2& p, const Vec2& q, const Vec2& r)
  {
    const double x1 = q.u - p.u, y1 = q.v - p.v, x2 = r.u - p.u, y2 = r.v - p.v;
    return std::atan2(std::abs(x1 * y2 - y1 * x2), x1 * x2 + y1 * y2) * 180.0 / Pi;
  };
  return std::min({ angle(a, b, c), angle(b, c, a), angle(c, a, b) });
}

using Key = std::pair<std::pair<double, double>, std::pair<double, double>>;
Key EdgeKey(const Vec2& a, const Vec2& b)
{
  return { { a.u, a.v }, { b.u, b.v } };
}

struct Summary
{
  std::size_t Triangles = 0;
  std::size_t UnderTarget = 0;
  std::size_t Under10 = 0;
  std::size_t Under10OffSides = 0; // under 10 degrees without an edge on a box side
  double Area = 0.0;
};

// Checks every invariant of an output independently of the implementation.
Summary Check(const Case& c, const Output& out, const RefinementOptions& o)
{
  Summary s;
  EXPECT_TRUE(out.Ok);
  if (!out.Ok)
    return s;
  std::unordered_map<std::int64_t, Vec2> coords;
  for (const Ring& r : c.Rings)
    for (const auto& v : r)
      coords[v.Id] = v.P;
  EXPECT_EQ(out.NewPoints.size(), out.Stats.SteinerPoints);
  for (std::size_t k = 0; k < out.NewPoints.size(); ++k)
  {
    const Vec2& p = out.NewPoints[k];
    coords[FirstNew + static_cast<std::int64_t>(k)] = p;
    // strictly inside the box: never on a box side
    EXPECT_TRUE(p.u > c.Box.u0 && p.u < c.Box.u1 && p.v > c.Box.v0 && p.v < c.Box.v1)
      << p.u << " " << p.v;
  }
  const std::size_t cap =
    static_cast<std::size_t>(o.PointsPerVertex * static_cast<double>(c.Vertices()) + 8.0);
  if (o.MinimumAngle <= 0.0)
  {
    EXPECT_EQ(out.Stats.SteinerPoints, 0u);
  }
  EXPECT_LE(out.Stats.SteinerPoints, cap);
  if (!o.SplitTrimSegments)
  {
    EXPECT_EQ(out.Stats.SegmentSplits, 0u);
  }

  // Even-odd expected area (rings are consistently oriented) and elementary ring segments:
  // each segment split at every ring point lying on it, with its multiplicity.
  double expected = 0.0;
  std::vector<Vec2> points;
  for (const Ring& r : c.Rings)
  {
    expected += lattice::SignedArea(r);
    for (const auto& v : r)
      points.push_back(v.P);
  }
  std::sort(points.begin(), points.end(), lattice::PointLess);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::map<Key, int> multiplicity; // canonical (PointLess) order
  std::map<Key, int> direction;    // +1 per use in canonical direction, -1 otherwise
  for (const Ring& r : c.Rings)
  {
    for (std::size_t i = 0; i < r.size(); ++i)
    {
      const Vec2 a = r[i].P, b = r[(i + 1) % r.size()].P;
      if (a == b)
        continue;
      std::vector<std::pair<double, Vec2>> on{ { 0.0, a }, { 1.0, b } };
      for (const Vec2& p : points)
      {
        if (p == a || p == b || lattice::RobustOrient(a, b, p) != 0.0)
          continue;
        const double t = ((p.u - a.u) * (b.u - a.u) + (p.v - a.v) * (b.v - a.v)) /
          ((b.u - a.u) * (b.u - a.u) + (b.v - a.v) * (b.v - a.v));
        if (t > 0.0 && t < 1.0)
          on.push_back({ t, p });
      }
      std::sort(on.begin(), on.end(),
        [](const std::pair<double, Vec2>& x, const std::pair<double, Vec2>& y)
        { return x.first < y.first; });
      for (std::size_t k = 0; k + 1 < on.size(); ++k)
      {
        const Vec2 p = on[k].second, q = on[k + 1].second;
        const bool canonical = lattice::PointLess(p, q);
        const Key key = canonical ? EdgeKey(p, q) : EdgeKey(q, p);
        ++multiplicity[key];
        direction[key] += canonical ? 1 : -1;
      }
    }
  }
  double oddLength = 0.0;
  std::vector<std::pair<Vec2, Vec2>> odd;
  for (const auto& m : multiplicity)
  {
    if (m.second % 2 == 1)
    {
      const Vec2 a{ m.first.first.first, m.first.first.second };
      const Vec2 b{ m.first.second.first, m.first.second.second };
      oddLength += std::hypot(b.u - a.u, b.v - a.v);
      odd.push_back({ a, b });
    }
  }

  // Triangles: counter-clockwise (exact), inside the box, area, quality; directed edges.
  std::map<Key, std::int64_t> edges; // directed edge -> opposite vertex id
  for (std::size_t t = 0; t + 2 < out.Triangles.size(); t += 3)
  {
    Vec2 p[3];
    for (int i = 0; i < 3; ++i)
    {
      const auto it = coords.find(out.Triangles[t + i]);
      EXPECT_TRUE(it != coords.end());
      if (it == coords.end())
        return s;
      p[i] = it->second;
      EXPECT_TRUE(
        p[i].u >= c.Box.u0 && p[i].u <= c.Box.u1 && p[i].v >= c.Box.v0 && p[i].v <= c.Box.v1);
    }
    EXPECT_GT(lattice::RobustOrient(p[0], p[1], p[2]), 0.0);
    s.Area += 0.5 * lattice::Orient(p[0], p[1], p[2]);
    const double angle = MinAngleDegrees(p[0], p[1], p[2]);
    if (angle < o.MinimumAngle - 1e-9)
      ++s.UnderTarget;
    if (angle < 10.0)
    {
      ++s.Under10;
      bool onSide = false;
      for (int i = 0; i < 3; ++i)
      {
        const Vec2 a = p[i], b = p[(i + 1) % 3];
        onSide = onSide || (a.u == c.Box.u0 && b.u == c.Box.u0) ||
          (a.u == c.Box.u1 && b.u == c.Box.u1) || (a.v == c.Box.v0 && b.v == c.Box.v0) ||
          (a.v == c.Box.v1 && b.v == c.Box.v1);
      }
      s.Under10OffSides += onSide ? 0 : 1;
    }
    for (int i = 0; i < 3; ++i)
    {
      const bool fresh =
        edges.emplace(EdgeKey(p[i], p[(i + 1) % 3]), out.Triangles[t + (i + 2) % 3]).second;
      EXPECT_TRUE(fresh) << "edge used twice in one direction";
    }
    ++s.Triangles;
  }
  EXPECT_NEAR(s.Area, expected, 1e-12 * std::max(1.0, std::abs(expected)));
  EXPECT_EQ(s.Triangles, out.Stats.Triangles);

  // Boundary edges (no reverse) lie on odd elementary segments, with the region on their left,
  // and add up to their length; exactly equal to them when no segment was split.
  double boundaryLength = 0.0;
  std::size_t boundaryEdges = 0;
  for (const auto& e : edges)
  {
    const Vec2 a{ e.first.first.first, e.first.first.second };
    const Vec2 b{ e.first.second.first, e.first.second.second };
    const auto reverse = edges.find(EdgeKey(b, a));
    if (reverse != edges.end())
    {
      // interior edge: Delaunay unless it is a constraint (odd elementary segment)
      if (o.MinimumAngle <= 0.0 && lattice::PointLess(a, b) &&
        multiplicity.count(EdgeKey(a, b)) == 0)
      {
        const Vec2 x = coords[e.second], y = coords[reverse->second];
        EXPECT_LE(lattice::RobustInCircle(a, b, x, y), 0.0)
          << "edge not locally Delaunay " << a.u << "," << a.v << " " << b.u << "," << b.v;
      }
      else if (o.MinimumAngle <= 0.0 && lattice::PointLess(a, b))
      {
        const int m = multiplicity[EdgeKey(a, b)];
        if (m % 2 == 0)
        {
          const Vec2 x = coords[e.second], y = coords[reverse->second];
          EXPECT_LE(lattice::RobustInCircle(a, b, x, y), 0.0);
        }
      }
      continue;
    }
    ++boundaryEdges;
    boundaryLength += std::hypot(b.u - a.u, b.v - a.v);
    const bool canonical = lattice::PointLess(a, b);
    const Key key = canonical ? EdgeKey(a, b) : EdgeKey(b, a);
    const auto m = multiplicity.find(key);
    if (m != multiplicity.end())
    {
      EXPECT_EQ(m->second % 2, 1);
      if (m->second == 1)
      {
        EXPECT_EQ(direction[key], canonical ? 1 : -1) << "region not on the left";
      }
      continue;
    }
    // a piece of a split segment
    EXPECT_GT(out.Stats.SegmentSplits, 0u);
    bool found = false;
    for (const auto& seg : odd)
    {
      const Vec2 p = seg.first, q = seg.second;
      const double len = std::hypot(q.u - p.u, q.v - p.v);
      auto onSeg = [&](const Vec2& x)
      {
        const double t = ((x.u - p.u) * (q.u - p.u) + (x.v - p.v) * (q.v - p.v)) / (len * len);
        return std::abs(lattice::Orient(p, q, x)) <= 1e-13 * len && t >= -1e-13 && t <= 1.0 + 1e-13;
      };
      if (onSeg(a) && onSeg(b))
      {
        found = true;
        break;
      }
    }
    EXPECT_TRUE(found) << "boundary edge on no ring segment " << a.u << "," << a.v << " " << b.u
                       << "," << b.v;
  }
  EXPECT_NEAR(boundaryLength, oddLength, 1e-12 * std::max(1.0, oddLength));
  if (out.Stats.SegmentSplits == 0)
  {
    EXPECT_EQ(boundaryEdges, odd.size());
  }
  // Quality: every triangle left under the target was given up on (counted).
  if (o.MinimumAngle > 0.0 && !out.Stats.CapReached)
  {
    EXPECT_LE(s.UnderTarget, out.Stats.Rejected + out.Stats.Skipped);
  }
  return s;
}

// A star-shaped polygon of n vertices with small disjoint holes, in the box.
Case StarWithHoles(std::mt19937& rng, int n, int holes, CellBox box)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Case c;
  c.Box = box;
  const double w = box.u1 - box.u0, h = box.v1 - box.v0;
  auto map = [&](double x, double y) { return Vec2{ box.u0 + x * w, box.v0 + y * h }; };
  std::vector<Vec2> outer;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * Pi * (k + 0.8 * (unit(rng) - 0.5)) / n;
    const double r = 0.3 + 0.15 * unit(rng);
    outer.push_back(map(0.5 + r * std::cos(a), 0.5 + r * std::sin(a)));
  }
  c.Add(outer);
  std::vector<std::pair<Vec2, double>> placed;
  for (int k = 0, tries = 0; k < holes && tries < 50 * holes; ++tries)
  {
    const double a = 2 * Pi * unit(rng), d = 0.2 * std::sqrt(unit(rng));
    const Vec2 center{ 0.5 + d * std::cos(a), 0.5 + d * std::sin(a) };
    const double r = 0.01 + 0.02 * unit(rng);
    // inside the outer ring, clear of its edges (unit-square coordinates)
    bool free = true;
    std::vector<Vec2> unitOuter;
    for (const Vec2& p : outer)
      unitOuter.push_back({ (p.u - box.u0) / w, (p.v - box.v0) / h });
    free = lattice::PointInPolygon(center, unitOuter);
    for (std::size_t e = 0; free && e < unitOuter.size(); ++e)
    {
      const Vec2 p = unitOuter[e], q = unitOuter[(e + 1) % unitOuter.size()];
      const double len2 = (q.u - p.u) * (q.u - p.u) + (q.v - p.v) * (q.v - p.v);
      const double t = std::clamp(
        ((center.u - p.u) * (q.u - p.u) + (center.v - p.v) * (q.v - p.v)) / len2, 0.0, 1.0);
      free =
        std::hypot(p.u + t * (q.u - p.u) - center.u, p.v + t * (q.v - p.v) - center.v) > r + 0.005;
    }
    for (const auto& q : placed)
      free = free && std::hypot(q.first.u - center.u, q.first.v - center.v) > q.second + r + 0.004;
    if (!free)
      continue;
    placed.push_back({ center, r });
    const int m = 3 + static_cast<int>(unit(rng) * 8);
    std::vector<Vec2> hole;
    for (int j = 0; j < m; ++j)
    {
      const double b = -2 * Pi * (j + 0.3 * (unit(rng) - 0.5)) / m;
      hole.push_back(map(center.u + r * std::cos(b), center.v + r * std::sin(b)));
    }
    c.Add(hole);
    ++k;
  }
  return c;
}

// Selected cells of a k x k grid over the box, each its own ring or four quarter rings: slits
// between neighbours, T-junctions, rings touching at corners, segments on the box sides,
// collinear runs, spikes and holes touching their outer ring at a vertex.
Case CellGrid(std::mt19937& rng, int k)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Case c;
  // coordinates in units of 1 / (20 k), each computed by one division: shared points are equal
  const double n = 20.0 * k;
  auto at = [n](int x, int y) { return Vec2{ x / n, y / n }; };
  for (int i = 0; i < k; ++i)
  {
    for (int j = 0; j < k; ++j)
    {
      if (unit(rng) < 0.35)
        continue;
      const int u = 20 * i, v = 20 * j;
      if (unit(rng) < 0.3)
      {
        for (int q = 0; q < 4; ++q)
        {
          const int uu = u + (q % 2) * 10, vv = v + (q / 2) * 10;
          c.Add({ at(uu, vv), at(uu + 10, vv), at(uu + 10, vv + 10), at(uu, vv + 10) });
        }
        continue;
      }
      std::vector<Vec2> r{ at(u, v) };
      if (unit(rng) < 0.4)
        r.push_back(at(u + 5, v)); // collinear run
      if (unit(rng) < 0.4)
        r.push_back(at(u + 10, v));
      r.push_back(at(u + 20, v));
      r.push_back(at(u + 20, v + 20));
      if (unit(rng) < 0.3)
      {
        r.push_back(at(u + 12, v + 11)); // spike into the cell
        r.push_back(at(u + 20, v + 20));
      }
      if (unit(rng) < 0.2)
        r.push_back(at(u + 20, v + 20)); // repeated point
      r.push_back(at(u, v + 20));
      c.Add(r);
      if (unit(rng) < 0.4) // a hole touching the outer ring at its corner (u, v)
        c.Add({ at(u, v), at(u + 2, v + 6), at(u + 6, v + 2) });
      else if (unit(rng) < 0.3) // a hole with a vertex on the ring's bottom side (T-junction)
        c.Add({ at(u + 14, v), at(u + 12, v + 4), at(u + 16, v + 4) });
    }
  }
  return c;
}

Case RegularPolygon(std::mt19937& rng, int n, double jitter)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Case c;
  std::vector<Vec2> r;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * Pi * (k + jitter * (unit(rng) - 0.5)) / n;
    r.push_back({ 0.5 + 0.4 * std::cos(a), 0.5 + 0.4 * std::sin(a) });
  }
  c.Add(r);
  return c;
}

// 1000 circles of 10 vertices inside a square whose bottom, left and right sides lie on the box.
Case ManyCircles(int circles)
{
  Case c;
  // sides on the box carry vertices every 1/32 (as crossings would): they cannot be split
  std::vector<Vec2> outer;
  for (int k = 0; k < 32; ++k)
    outer.push_back({ k / 32.0, 0.0 });
  for (int k = 0; k < 30; ++k)
    outer.push_back({ 1.0, k / 32.0 });
  outer.push_back({ 1.0, 0.95 });
  outer.push_back({ 0.0, 0.95 });
  for (int k = 30; k > 0; --k)
    outer.push_back({ 0.0, k / 32.0 });
  c.Add(outer);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(circles))));
  const double step = 0.9 / side;
  int made = 0;
  for (int i = 0; i < side && made < circles; ++i)
    for (int j = 0; j < side && made < circles; ++j, ++made)
    {
      std::vector<Vec2> r;
      for (int k = 0; k < 10; ++k)
      {
        const double a = -2 * Pi * k / 10;
        r.push_back({ 0.05 + (i + 0.5) * step + 0.3 * step * std::cos(a),
          0.03 + (j + 0.5) * step + 0.3 * step * std::sin(a) });
      }
      c.Add(r);
    }
  return c;
}

__int128 IntInCircle(
  const std::int64_t* a, const std::int64_t* b, const std::int64_t* c, const std::int64_t* d)
{
  const __int128 adx = a[0] - d[0], ady = a[1] - d[1], bdx = b[0] - d[0], bdy = b[1] - d[1];
  const __int128 cdx = c[0] - d[0], cdy = c[1] - d[1];
  return (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
    (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
    (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
}
} // namespace

TEST(ConstrainedDelaunay, RobustInCircleHasTheExactSign)
{
  EXPECT_EQ(lattice::RobustInCircle({ 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }), 0.0);
  EXPECT_GT(lattice::RobustInCircle({ 0, 0 }, { 1, 0 }, { 0, 1 }, { 0.5, 0.5 }), 0.0);
  EXPECT_LT(lattice::RobustInCircle({ 0, 0 }, { 1, 0 }, { 0, 1 }, { 2, 2 }), 0.0);
  // Near-cocircular rectangles with a corner moved by one unit, scaled and translated exactly:
  // the float filter cannot decide these, the exact fallback must.
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int64_t> coord(-(1 << 24), 1 << 24);
  std::uniform_int_distribution<int> nudge(-1, 1);
  int decided = 0;
  for (int k = 0; k < 20000; ++k)
  {
    const std::int64_t x0 = coord(rng), y0 = coord(rng), x1 = coord(rng), y1 = coord(rng);
    std::int64_t p[4][2] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
    p[3][0] += nudge(rng);
    p[3][1] += nudge(rng);
    const int rot = k % 4;
    const std::int64_t* a = p[rot];
    const std::int64_t* b = p[(rot + 1) % 4];
    const std::int64_t* c = p[(rot + 2) % 4];
    const std::int64_t* d = p[(rot + 3) % 4];
    const __int128 exact = IntInCircle(a, b, c, d);
    const double scale = std::ldexp(1.0, -30), offset = 1024.0 * (k % 3);
    auto v = [&](const std::int64_t* q) {
      return Vec2{ offset + static_cast<double>(q[0]) * scale, static_cast<double>(q[1]) * scale };
    };
    const double r = lattice::RobustInCircle(v(a), v(b), v(c), v(d));
    const int want = exact > 0 ? 1 : (exact < 0 ? -1 : 0);
    const int got = r > 0 ? 1 : (r < 0 ? -1 : 0);
    // with the offset, the translated coordinates stay exact only when they fit 53 bits
    ASSERT_EQ(got, want) << k;
    decided += want != 0;
  }
  EXPECT_GT(decided, 1000);
}

TEST(ConstrainedDelaunay, StarPolygonsWithHolesKeepEveryInvariant)
{
  std::mt19937 rng(12345);
  const int sizes[] = { 3, 4, 5, 6, 8, 13, 40, 200, 2000 };
  const CellBox boxes[] = { { 0.0, 0.0, 1.0, 1.0 }, { 3.25, -7.5, 3.5, -7.0 } };
  ConstrainedDelaunay cdt; // reused, as in the pipeline
  int cases = 0;
  for (int n : sizes)
  {
    for (int rep = 0; rep < (n < 100 ? 12 : 2); ++rep)
    {
      const int holes = rep % 3 == 0 ? 0 : (n < 100 ? 1 + rep % 4 : 30);
      const Case c = StarWithHoles(rng, n, holes, boxes[rep % 2]);
      for (double angle : { 0.0, 20.0, 28.0 })
      {
        RefinementOptions o;
        o.MinimumAngle = angle;
        const Output out = RunCdt(cdt, c, o);
        SCOPED_TRACE(testing::Message() << "n " << n << " rep " << rep << " angle " << angle);
        const Summary s = Check(c, out, o);
        EXPECT_GT(s.Triangles, 0u);
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 200);
}

TEST(ConstrainedDelaunay, CellGridsWithSlitsSpikesAndTJunctions)
{
  std::mt19937 rng(99);
  ConstrainedDelaunay cdt;
  std::size_t rejectedOnSides = 0;
  for (int rep = 0; rep < 120; ++rep)
  {
    const Case c = CellGrid(rng, 1 + rep % 6);
    for (double angle : { 0.0, 20.0 })
    {
      for (bool split : { true, false })
      {
        RefinementOptions o;
        o.MinimumAngle = angle;
        o.SplitTrimSegments = split;
        SCOPED_TRACE(
          testing::Message() << "rep " << rep << " angle " << angle << " split " << split);
        const Output out = RunCdt(cdt, c, o);
        Check(c, out, o);
        rejectedOnSides += out.Stats.Rejected;
      }
    }
  }
  (void)rejectedOnSides;
}

TEST(ConstrainedDelaunay, PlainTriangulationAddsNoPointsAndTriangulatesSimplePolygonsMinimally)
{
  std::mt19937 rng(5);
  for (int n = 3; n < 60; ++n)
  {
    const Case c = RegularPolygon(rng, n, 0.9);
    const Output out = RunCdt(c, Plain());
    const Summary s = Check(c, out, Plain());
    EXPECT_EQ(s.Triangles, static_cast<std::size_t>(n - 2));
    EXPECT_TRUE(out.NewPoints.empty());
  }
}

TEST(ConstrainedDelaunay, RefinementReachesTheTargetOnConvexPolygons)
{
  std::mt19937 rng(2024);
  for (int rep = 0; rep < 60; ++rep)
  {
    const Case c = RegularPolygon(rng, 5 + rep % 40, 0.6);
    for (double angle : { 20.0, 25.0, 30.0 })
    {
      RefinementOptions o;
      o.MinimumAngle = angle;
      o.PointsPerVertex = 50.0;
      SCOPED_TRACE(testing::Message() << "rep " << rep << " angle " << angle);
      const Output out = RunCdt(c, o);
      const Summary s = Check(c, out, o);
      EXPECT_FALSE(out.Stats.CapReached);
      EXPECT_EQ(s.UnderTarget, 0u);
      EXPECT_EQ(s.Under10, 0u);
    }
  }
}

// One simple ring (most cut cells) starts from an ear clipping flipped to Delaunay, without the
// super-triangle, and its ring segments are split with no triangle outside them. The same ring
// with a second ring repeating one of its segments (odd multiplicity: still a boundary, no new
// point) takes the general path: both give the same triangles and Steiner points, exact, for
// random star polygons (no four points cocircular) with and without refinement, on a box whose
// bottom side the ring's bottom lies on (never split) or not.
TEST(ConstrainedDelaunay, SingleRingStartMatchesTheGeneralPath)
{
  std::mt19937 rng(5);
  std::size_t splits = 0;
  for (int rep = 0; rep < 120; ++rep)
  {
    Case single = StarWithHoles(rng, 4 + rep % 20, 0, { 0.0, 0.0, 1.0, 1.0 });
    if (rep % 3 == 0)
    {
      // its lowest vertices onto the box's bottom side
      for (lattice::RingVertex& v : single.Rings[0])
        v.P.v = std::max(v.P.v, 0.2);
      single.Box.v0 = 0.2;
    }
    Case both = single;
    both.Rings.push_back({ single.Rings[0][0], single.Rings[0][1] });
    for (const RefinementOptions& o : { Plain(), RefinementOptions() })
    {
      SCOPED_TRACE(testing::Message() << "rep " << rep << " angle " << o.MinimumAngle);
      const Output a = RunCdt(single, o), b = RunCdt(both, o);
      ASSERT_TRUE(a.Ok);
      ASSERT_TRUE(b.Ok);
      Check(single, a, o);
      auto sorted = [](const Output& out)
      {
        std::vector<std::array<std::int64_t, 3>> t;
        for (std::size_t k = 0; k + 2 < out.Triangles.size(); k += 3)
        {
          std::array<std::int64_t, 3> x{ out.Triangles[k], out.Triangles[k + 1],
            out.Triangles[k + 2] };
          std::rotate(x.begin(), std::min_element(x.begin(), x.end()), x.end());
          t.push_back(x);
        }
        std::sort(t.begin(), t.end());
        return t;
      };
      EXPECT_EQ(sorted(a), sorted(b));
      ASSERT_EQ(a.NewPoints.size(), b.NewPoints.size());
      for (std::size_t k = 0; k < a.NewPoints.size(); ++k)
        EXPECT_TRUE(a.NewPoints[k] == b.NewPoints[k]) << k;
      splits += a.Stats.SegmentSplits;
    }
  }
  EXPECT_GT(splits, 0u); // ring segments were split without a triangle outside them
}

TEST(ConstrainedDelaunay, FewerBadTrianglesAfterRefinement)
{
  std::mt19937 rng(77);
  std::size_t before = 0, after = 0;
  for (int rep = 0; rep < 20; ++rep)
  {
    const Case c = StarWithHoles(rng, 60, 4, { 0.0, 0.0, 1.0, 1.0 });
    RefinementOptions o;
    const Summary plain = Check(c, RunCdt(c, Plain()), Plain());
    const Output out = RunCdt(c, o);
    const Summary refined = Check(c, out, o);
    before += plain.Under10;
    after += refined.Under10;
  }
  EXPECT_GT(before, 0u);
  EXPECT_LT(after, before / 4 + 1);
}

TEST(ConstrainedDelaunay, NoSplitsOfFixedSegmentsOrBoxSides)
{
  // A thin region along the bottom side of the box: its long side may not be split.
  Case c;
  c.Add({ { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.05 }, { 0.0, 0.04 } });
  RefinementOptions o;
  o.MinimumAngle = 25.0;
  const Output out = RunCdt(c, o);
  Check(c, out, o);
  for (const Vec2& p : out.NewPoints)
    EXPECT_GT(p.v, 0.0);
  o.SplitTrimSegments = false;
  const Output fixed = RunCdt(c, o);
  Check(c, fixed, o);
  EXPECT_EQ(fixed.Stats.SegmentSplits, 0u);
}

TEST(ConstrainedDelaunay, SteinerPointCapIsRespected)
{
  std::mt19937 rng(3);
  const Case c = StarWithHoles(rng, 200, 10, { 0.0, 0.0, 1.0, 1.0 });
  RefinementOptions o;
  o.MinimumAngle = 33.0;
  o.PointsPerVertex = 0.25;
  const Output out = RunCdt(c, o);
  Check(c, out, o);
  EXPECT_TRUE(out.Stats.CapReached);
  EXPECT_LE(out.Stats.SteinerPoints, static_cast<std::size_t>(0.25 * c.Vertices() + 8));
  o.PointsPerVertex = 0.0;
  const Output none = RunCdt(c, o);
  Check(c, none, o);
  EXPECT_LE(none.Stats.SteinerPoints, 8u);
}

TEST(ConstrainedDelaunay, IsDeterministic)
{
  std::mt19937 rng(11);
  ConstrainedDelaunay reused;
  for (int rep = 0; rep < 10; ++rep)
  {
    Case c = rep % 2 ? StarWithHoles(rng, 100, 6, { 0.0, 0.0, 1.0, 1.0 }) : CellGrid(rng, 4);
    RefinementOptions o;
    const Output a = RunCdt(reused, c, o);
    const Output b = RunCdt(c, o);
    const Output again = RunCdt(reused, c, o);
    EXPECT_TRUE(a.Ok && b.Ok);
    EXPECT_TRUE(a.Triangles == b.Triangles);
    EXPECT_TRUE(a.Triangles == again.Triangles);
    ASSERT_EQ(a.NewPoints.size(), b.NewPoints.size());
    for (std::size_t k = 0; k < a.NewPoints.size(); ++k)
      EXPECT_TRUE(a.NewPoints[k] == b.NewPoints[k]);
    // the same region with the rings in another order and rotated
    Case d = c;
    std::reverse(d.Rings.begin(), d.Rings.end());
    for (Ring& r : d.Rings)
      std::rotate(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
    const Summary sc = Check(c, a, o);
    const Summary sd = Check(d, RunCdt(d, o), o);
    EXPECT_NEAR(sc.Area, sd.Area, 1e-12);
  }
}

TEST(ConstrainedDelaunay, CrossingRingsFallBackWithOutputsUnchanged)
{
  const std::vector<Case> bad = []
  {
    std::vector<Case> cases(3);
    cases[0].Add({ { 0.1, 0.1 }, { 0.9, 0.9 }, { 0.9, 0.1 }, { 0.1, 0.9 } }); // bow tie
    cases[1].Add({ { 0.1, 0.1 }, { 0.6, 0.1 }, { 0.6, 0.6 }, { 0.1, 0.6 } });
    cases[1].Add({ { 0.4, 0.4 }, { 0.9, 0.4 }, { 0.9, 0.9 }, { 0.4, 0.9 } }); // overlapping
    std::mt19937 rng(1);
    cases[2] = StarWithHoles(rng, 50, 0, { 0.0, 0.0, 1.0, 1.0 });
    cases[2].Add({ { 0.5, 0.5 }, { 0.99, 0.5 }, { 0.99, 0.52 } }); // pokes out of the star
    return cases;
  }();
  for (const Case& c : bad)
  {
    ConstrainedDelaunay cdt;
    std::vector<const Ring*> rings;
    for (const Ring& r : c.Rings)
      rings.push_back(&r);
    lattice::Buffer<std::int64_t> tris;
    tris.push_back(42);
    std::vector<Vec2> pts{ { 7.0, 7.0 } };
    EXPECT_FALSE(cdt.Triangulate(rings, c.Box, RefinementOptions(), 100, tris, pts));
    ASSERT_EQ(tris.size(), 1u);
    EXPECT_EQ(tris[0], 42);
    ASSERT_EQ(pts.size(), 1u);
    EXPECT_EQ(pts[0].u, 7.0);
    // and it recovers on the next call
    Case good;
    good.Add({ { 0.1, 0.1 }, { 0.9, 0.1 }, { 0.5, 0.8 } });
    const Output out = RunCdt(cdt, good, RefinementOptions());
    Check(good, out, RefinementOptions());
  }
}

TEST(ConstrainedDelaunay, DegenerateInputs)
{
  ConstrainedDelaunay cdt;
  lattice::Buffer<std::int64_t> tris;
  std::vector<Vec2> pts;
  const CellBox box{ 0, 0, 1, 1 };
  EXPECT_TRUE(cdt.Triangulate({}, box, RefinementOptions(), 0, tris, pts));
  EXPECT_TRUE(tris.empty());
  const Ring point{ { 1, { 0.5, 0.5 } }, { 2, { 0.5, 0.5 } } };
  const Ring flat{ { 1, { 0.1, 0.5 } }, { 2, { 0.5, 0.5 } }, { 3, { 0.9, 0.5 } } };
  EXPECT_TRUE(cdt.Triangulate({ &point }, box, RefinementOptions(), 0, tris, pts));
  EXPECT_TRUE(cdt.Triangulate({ &flat }, box, RefinementOptions(), 0, tris, pts));
  EXPECT_TRUE(tris.empty());
  EXPECT_TRUE(pts.empty());
  const Ring nan{ { 1, { 0.1, 0.1 } }, { 2, { NAN, 0.5 } }, { 3, { 0.9, 0.5 } } };
  EXPECT_FALSE(cdt.Triangulate({ &nan }, box, RefinementOptions(), 0, tris, pts));
  // the same point under two ids, and the closing point repeated: the first id is kept
  const Ring twice{ { 5, { 0, 0 } }, { 6, { 1, 0 } }, { 7, { 1, 1 } }, { 8, { 0, 0 } } };
  EXPECT_TRUE(cdt.Triangulate({ &twice }, box, RefinementOptions(), 0, tris, pts));
  ASSERT_EQ(tris.size(), 3u);
  EXPECT_EQ(std::count(tris.begin(), tris.end(), 8), 0);
}

TEST(ConstrainedDelaunay, SmallGoodCellPolygonsGetNoSteinerPoints)
{
  // typical cut cells: a corner cut off, a trapezoid, a pentagon
  const std::vector<std::vector<Vec2>> polygons = {
    { { 0, 0 }, { 1, 0 }, { 1, 0.6 }, { 0.7, 1 }, { 0, 1 } },
    { { 0, 0 }, { 1, 0 }, { 1, 0.4 }, { 0, 0.7 } },
    { { 0, 0.3 }, { 0.4, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } },
  };
  for (const auto& poly : polygons)
  {
    Case c;
    c.Add(poly);
    const Output out = RunCdt(c, RefinementOptions());
    Check(c, out, RefinementOptions());
    EXPECT_EQ(out.Stats.SteinerPoints, 0u);
    EXPECT_EQ(out.Stats.Triangles, poly.size() - 2);
  }
}

TEST(ConstrainedDelaunay, TenThousandVerticesInAThousandRingsIsFast)
{
  const Case c = ManyCircles(1000);
  ASSERT_EQ(c.Vertices(), 10094u);
  ConstrainedDelaunay cdt;
  RefinementOptions o;
  RunCdt(cdt, c, o); // warm up the buffers
  const auto start = std::chrono::steady_clock::now();
  const Output out = RunCdt(cdt, c, o);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Summary s = Check(c, out, o);
  EXPECT_GT(s.Triangles, 10000u);
  // the box sides cannot be split: only triangles on them may stay thin
  EXPECT_EQ(s.Under10OffSides, 0u);
  EXPECT_FALSE(out.Stats.CapReached);
  std::printf("10^4 vertices, 10^3 rings: %.4f s, %zu triangles, %zu Steiner points\n", seconds,
    s.Triangles, out.Stats.SteinerPoints);
#ifndef LT_CDT_SANITIZED
#ifdef NDEBUG
  EXPECT_LT(seconds, 1.0);
#endif
#endif
}

TEST(ConstrainedDelaunay, UlpsOffLinesStayExact)
{
  const double in = std::nextafter(0.8, 0.0);
  Case c;
  c.Add({ { 0.2, 0.2 }, { 0.8, 0.2 }, { in, 0.5 }, { 0.8, 0.8 }, { 0.2, 0.8 } });
  c.Add({ { 0.8, 0.3 }, { 0.9, 0.3 }, { 0.9, 0.7 }, { 0.8, 0.7 } });
  // a vertex a few ulps above the bottom side, and one exactly on it
  c.Add({ { 0.0, 0.0 }, { 0.3, 0.0 }, { 0.5, 4e-17 }, { 0.7, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.1 },
    { 0.0, 0.1 } });
  for (double angle : { 0.0, 20.0 })
  {
    RefinementOptions o;
    o.MinimumAngle = angle;
    SCOPED_TRACE(angle);
    Check(c, RunCdt(c, o), o);
  }
}

TEST(ConstrainedDelaunay, RandomRingsAreExactWhenAcceptedAndNeverCrash)
{
  std::mt19937 rng(31337);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ConstrainedDelaunay cdt;
  int accepted = 0, refused = 0;
  for (int rep = 0; rep < 400; ++rep)
  {
    Case c;
    const bool snap = rep % 2 == 0; // on a coarse grid: duplicates, collinear, overlaps
    const int rings = 1 + rep % 3;
    for (int r = 0; r < rings; ++r)
    {
      std::vector<Vec2> pts;
      const int n = 3 + static_cast<int>(unit(rng) * 8);
      for (int k = 0; k < n; ++k)
      {
        Vec2 p{ unit(rng), unit(rng) };
        if (snap)
          p = { std::floor(p.u * 4) / 4, std::floor(p.v * 4) / 4 };
        pts.push_back(p);
      }
      c.Add(pts);
    }
    std::vector<const Ring*> pointers;
    for (const Ring& r : c.Rings)
      pointers.push_back(&r);
    RefinementOptions o;
    o.MinimumAngle = rep % 4 < 2 ? 0.0 : 25.0;
    lattice::Buffer<std::int64_t> tris;
    std::vector<Vec2> pts;
    if (!cdt.Triangulate(pointers, c.Box, o, FirstNew, tris, pts))
    {
      EXPECT_TRUE(tris.empty() && pts.empty());
      ++refused;
      continue;
    }
    ++accepted;
    std::unordered_map<std::int64_t, Vec2> coords;
    for (const Ring& r : c.Rings)
      for (const auto& v : r)
        coords[v.Id] = v.P;
    for (std::size_t k = 0; k < pts.size(); ++k)
      coords[FirstNew + static_cast<std::int64_t>(k)] = pts[k];
    std::vector<std::array<Vec2, 3>> triangles;
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
    {
      const std::array<Vec2, 3> p{ coords.at(tris[t]), coords.at(tris[t + 1]),
        coords.at(tris[t + 2]) };
      ASSERT_GT(lattice::RobustOrient(p[0], p[1], p[2]), 0.0);
      triangles.push_back(p);
    }
    // even-odd membership of sample points equals coverage by the triangles
    auto inRegion = [&c](const Vec2& x)
    {
      bool inside = false;
      for (const Ring& r : c.Rings)
        inside = inside != lattice::PointInPolygon(x, r);
      return inside;
    };
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j)
      {
        const Vec2 x{ (i + 0.3183) / 40.0, (j + 0.2718) / 40.0 };
        int covered = 0;
        for (const auto& p : triangles)
          covered += lattice::Orient(p[0], p[1], x) > 0 && lattice::Orient(p[1], p[2], x) > 0 &&
            lattice::Orient(p[2], p[0], x) > 0;
        ASSERT_LE(covered, 1) << "overlap, rep " << rep;
        ASSERT_EQ(covered == 1, inRegion(x)) << "rep " << rep << " at " << x.u << " " << x.v;
      }
  }
  EXPECT_GT(accepted, 40);
  EXPECT_GT(refused, 50);
}

TEST(ConstrainedDelaunay, SidesBentBySnappingAreNotSplitWithinTheSideTolerance)
{
  // the top side's left node was snapped 0.003 down onto a loop: the neighbouring cell shares
  // that segment, so it must stay whole
  Case c;
  c.Add({ { 0.0, 0.9 }, { 1.0, 0.9 }, { 1.0, 1.0 }, { 0.0, 0.997 } });
  RefinementOptions o;
  o.MinimumAngle = 30.0;
  o.SideTolerance = 0.005;
  const Output out = RunCdt(c, o);
  Check(c, out, o);
  auto onTop = [](const Vec2& p) {
    return std::abs(lattice::Orient({ 1.0, 1.0 }, { 0.0, 0.997 }, p)) < 1e-12;
  };
  EXPECT_GT(out.Stats.SteinerPoints, 0u);
  for (const Vec2& p : out.NewPoints)
    EXPECT_FALSE(onTop(p)) << p.u << " " << p.v;
  // without the tolerance it is a trim segment like any other, and gets split
  o.SideTolerance = 0.0;
  const Output split = RunCdt(c, o);
  Check(c, split, o);
  EXPECT_TRUE(std::any_of(split.NewPoints.begin(), split.NewPoints.end(), onTop));
}
