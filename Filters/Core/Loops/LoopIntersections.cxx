#include "LoopIntersections.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lattice
{

namespace
{

struct Segment
{
  Vec2 A;
  Vec2 B;
  std::size_t Loop;
  std::size_t Index; // position in the loop
  std::size_t LoopSize;
};

std::vector<Segment> Segments(Span<const Loop> loops)
{
  std::vector<Segment> segments;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const std::vector<Vec2>& p = loops[l].Points;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      segments.push_back({ p[i], p[(i + 1) % p.size()], l, i, p.size() });
    }
  }
  return segments;
}

// Pairs of segments whose bounding boxes share a cell of a uniform grid over all segments:
// every intersecting pair is among them. The grid's cells are about the median segment's box
// (a loop's segments then share cells only with their neighbours: O(n) pairs, where a grid of
// sqrt(n) x sqrt(n) cells over a curve holds sqrt(n) segments per cell and O(n^1.5) pairs),
// coarsened while long segments would enter more than a few cells each on average.
std::vector<std::pair<std::size_t, std::size_t>> CandidatePairs(
  const std::vector<Segment>& s, double tolerance)
{
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  if (s.size() < 2)
  {
    return pairs;
  }
  double u0 = s[0].A.u, u1 = u0, v0 = s[0].A.v, v1 = v0;
  std::vector<double> sizes;
  sizes.reserve(s.size());
  for (const Segment& g : s)
  {
    for (const Vec2& p : { g.A, g.B })
    {
      u0 = std::min(u0, p.u);
      u1 = std::max(u1, p.u);
      v0 = std::min(v0, p.v);
      v1 = std::max(v1, p.v);
    }
    sizes.push_back(std::max(std::abs(g.B.u - g.A.u), std::abs(g.B.v - g.A.v)) + 2.0 * tolerance);
  }
  const double extent = std::max(u1 - u0, v1 - v0);
  std::nth_element(
    sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
  const double median = sizes[sizes.size() / 2];
  constexpr int kMaxCells = 1 << 20; // per side; keys stay within 64 bits
  int n = median > 0.0 && extent > 0.0
    ? static_cast<int>(std::min<double>(kMaxCells, std::max(1.0, 0.5 * extent / median)))
    : 1;
  n = std::max(
    n, std::max(1, std::min(512, static_cast<int>(std::sqrt(static_cast<double>(s.size()))))));
  auto cellOf = [](double x, double origin, double scale, int cells)
  {
    const double c = (x - origin) * scale;
    return c < 0.0 ? 0 : (c >= cells ? cells - 1 : static_cast<int>(c));
  };
  // The grid cells [ia, ib] x [ja, jb] of a segment's box grown by the tolerance (segments that
  // only come within it of each other meet too), on the grid of n x n cells.
  auto cells = [&](const Segment& g, int& ia, int& ib, int& ja, int& jb)
  {
    const double su = u1 > u0 ? n / (u1 - u0) : 0.0;
    const double sv = v1 > v0 ? n / (v1 - v0) : 0.0;
    ia = cellOf(std::min(g.A.u, g.B.u) - tolerance, u0, su, n);
    ib = cellOf(std::max(g.A.u, g.B.u) + tolerance, u0, su, n);
    ja = cellOf(std::min(g.A.v, g.B.v) - tolerance, v0, sv, n);
    jb = cellOf(std::max(g.A.v, g.B.v) + tolerance, v0, sv, n);
  };
  for (;;)
  {
    double entries = 0.0;
    for (const Segment& g : s)
    {
      int ia, ib, ja, jb;
      cells(g, ia, ib, ja, jb);
      entries += static_cast<double>(ib - ia + 1) * static_cast<double>(jb - ja + 1);
    }
    if (n == 1 || entries <= 8.0 * static_cast<double>(s.size()))
      break;
    n = std::max(1, n / 2);
  }
  std::vector<std::pair<std::int64_t, std::size_t>> entries; // (grid cell, segment)
  for (std::size_t k = 0; k < s.size(); ++k)
  {
    int ia, ib, ja, jb;
    cells(s[k], ia, ib, ja, jb);
    for (int j = ja; j <= jb; ++j)
      for (int i = ia; i <= ib; ++i)
        entries.emplace_back(static_cast<std::int64_t>(j) * n + i, k);
  }
  std::sort(entries.begin(), entries.end());
  for (std::size_t a = 0; a < entries.size();)
  {
    std::size_t b = a;
    while (b < entries.size() && entries[b].first == entries[a].first)
    {
      ++b;
    }
    for (std::size_t x = a; x < b; ++x)
      for (std::size_t y = x + 1; y < b; ++y)
        pairs.emplace_back(entries[x].second, entries[y].second);
    a = b;
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// Parameter of x on segment (a, b), for x known to lie on its line.
double Param(const Vec2& a, const Vec2& b, const Vec2& x)
{
  const double du = b.u - a.u, dv = b.v - a.v;
  return std::abs(du) >= std::abs(dv) ? (x.u - a.u) / du : (x.v - a.v) / dv;
}

struct SplitPoint
{
  double T;
  Vec2 P;
};

// Records where segments p and q meet (other than at shared end points). Returns whether they
// meet at all in a way that needs the even-odd treatment.
bool Meet(const Segment& p, const Segment& q, double tolerance, std::vector<SplitPoint>* splitP,
  std::vector<SplitPoint>* splitQ)
{
  const Vec2 &a = p.A, &b = p.B, &c = q.A, &d = q.B;
  const double d1 = OrientWithin(c, d, a, tolerance), d2 = OrientWithin(c, d, b, tolerance);
  const double d3 = OrientWithin(a, b, c, tolerance), d4 = OrientWithin(a, b, d, tolerance);
  bool met = false;
  auto splitAt = [&met](const Vec2& x, const Vec2& s0, const Vec2& s1, std::vector<SplitPoint>* out)
  {
    const double t = Param(s0, s1, x);
    if (t > 0.0 && t < 1.0 && x != s0 && x != s1)
    {
      met = true;
      if (out)
        out->push_back({ t, x });
    }
  };
  if (d1 == 0.0 && d2 == 0.0 && d3 == 0.0 && d4 == 0.0)
  {
    // Collinear: each is split at the other's end points inside it; identical or touching
    // collinear segments also count as meeting (they overlap or fold back).
    splitAt(c, a, b, splitP);
    splitAt(d, a, b, splitP);
    splitAt(a, c, d, splitQ);
    splitAt(b, c, d, splitQ);
    const bool same = (a == c && b == d) || (a == d && b == c);
    return met || same;
  }
  const bool crossP = (d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0);
  const bool crossQ = (d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0);
  if (crossP && crossQ)
  {
    // The crossing point from a canonical form of the pair (each segment from its smaller end,
    // the smaller segment first), so that the same two segments, in either direction or
    // repeated in another loop, give the very same point and their pieces can cancel.
    Vec2 p0 = a, p1 = b, q0 = c, q1 = d;
    if (PointLess(p1, p0))
      std::swap(p0, p1);
    if (PointLess(q1, q0))
      std::swap(q0, q1);
    if (PointLess(q0, p0) || (q0 == p0 && PointLess(q1, p1)))
    {
      std::swap(p0, q0);
      std::swap(p1, q1);
    }
    const double e1 = Orient(q0, q1, p0), e2 = Orient(q0, q1, p1);
    const double r = e1 / (e1 - e2);
    const Vec2 x{ p0.u + r * (p1.u - p0.u), p0.v + r * (p1.v - p0.v) };
    const double t = d1 / (d1 - d2);
    const double s = d3 / (d3 - d4);
    if (splitP)
      splitP->push_back({ t, x });
    if (splitQ)
      splitQ->push_back({ s, x });
    return true;
  }
  if (d3 == 0.0)
    splitAt(c, a, b, splitP);
  if (d4 == 0.0)
    splitAt(d, a, b, splitP);
  if (d1 == 0.0)
    splitAt(a, c, d, splitQ);
  if (d2 == 0.0)
    splitAt(b, c, d, splitQ);
  return met;
}

bool Consecutive(const Segment& p, const Segment& q)
{
  return p.Loop == q.Loop &&
    ((p.Index + 1) % p.LoopSize == q.Index || (q.Index + 1) % q.LoopSize == p.Index);
}

bool SharesEndPoint(const Segment& p, const Segment& q, double tolerance)
{
  auto near = [tolerance](const Vec2& x, const Vec2& y)
  { return x == y || std::hypot(x.u - y.u, x.v - y.v) <= tolerance; };
  return near(p.A, q.A) || near(p.A, q.B) || near(p.B, q.A) || near(p.B, q.B);
}

// One point for every cluster of points within `tolerance` of each other (transitively):
// crossings of one line with two segments that are collinear only to rounding, or a vertex
// and a crossing a rounding error apart, must become the same point for pieces to cancel and
// loops to link. Loop vertices are preferred as representatives over computed points, then
// the lexicographically smallest, so the result does not depend on the input order.
std::vector<Vec2> ClusterPoints(
  const std::vector<Vec2>& points, std::size_t firstComputed, double tolerance)
{
  const std::size_t n = points.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i)
    parent[i] = i;
  auto find = [&parent](std::size_t i)
  {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
    [&points](std::size_t x, std::size_t y) { return PointLess(points[x], points[y]); });
  for (std::size_t a = 0; a < n; ++a)
  {
    const Vec2& p = points[order[a]];
    for (std::size_t b = a + 1; b < n && points[order[b]].u - p.u <= tolerance; ++b)
    {
      const Vec2& q = points[order[b]];
      if (p == q || std::hypot(q.u - p.u, q.v - p.v) <= tolerance)
        parent[find(order[b])] = find(order[a]);
    }
  }
  auto better = [&](std::size_t x, std::size_t y)
  {
    const bool vx = x < firstComputed, vy = y < firstComputed;
    if (vx != vy)
      return vx;
    return PointLess(points[x], points[y]);
  };
  std::vector<std::size_t> best(n, static_cast<std::size_t>(-1));
  for (std::size_t i = 0; i < n; ++i)
  {
    std::size_t& r = best[find(i)];
    if (r == static_cast<std::size_t>(-1) || better(i, r))
      r = i;
  }
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = points[best[find(i)]];
  return out;
}

struct Edge
{
  Vec2 From;
  Vec2 To;
};

// Edges bucketed by slabs along one axis, for ray casting.
class Slabs
{
public:
  Slabs(const std::vector<Edge>& edges, bool alongV)
    : AlongV(alongV)
  {
    this->N = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::sqrt(static_cast<double>(edges.size()))));
    double lo = 1e300, hi = -1e300;
    for (const Edge& e : edges)
    {
      lo = std::min({ lo, this->Coord(e.From), this->Coord(e.To) });
      hi = std::max({ hi, this->Coord(e.From), this->Coord(e.To) });
    }
    this->Lo = lo;
    this->Scale = hi > lo ? static_cast<double>(this->N) / (hi - lo) : 0.0;
    this->Buckets.assign(this->N, {});
    for (std::size_t k = 0; k < edges.size(); ++k)
    {
      const std::size_t a =
        this->Slab(std::min(this->Coord(edges[k].From), this->Coord(edges[k].To)));
      const std::size_t b =
        this->Slab(std::max(this->Coord(edges[k].From), this->Coord(edges[k].To)));
      for (std::size_t s = a; s <= b; ++s)
        this->Buckets[s].push_back(k);
    }
  }
  const std::vector<std::size_t>& At(double x) const { return this->Buckets[this->Slab(x)]; }

private:
  double Coord(const Vec2& p) const { return this->AlongV ? p.v : p.u; }
  std::size_t Slab(double x) const
  {
    const double s = (x - this->Lo) * this->Scale;
    return s <= 0.0 ? 0 : std::min(this->N - 1, static_cast<std::size_t>(s));
  }
  bool AlongV;
  std::size_t N = 1;
  double Lo = 0.0;
  double Scale = 0.0;
  std::vector<std::vector<std::size_t>> Buckets;
};

}

bool LoopsIntersect(Span<const Loop> loops, double tolerance)
{
  const std::vector<Segment> segments = Segments(loops);
  for (const auto& pq : CandidatePairs(segments, tolerance))
  {
    const Segment& p = segments[pq.first];
    const Segment& q = segments[pq.second];
    if (Meet(p, q, tolerance, nullptr, nullptr))
    {
      return true;
    }
    // Loops touching each other or themselves at a vertex also need the even-odd linking.
    if (!Consecutive(p, q) && SharesEndPoint(p, q, tolerance))
    {
      return true;
    }
  }
  return false;
}

namespace
{
// A piece of a loop segment between split points, by its end points in lexicographic order.
struct Piece
{
  Vec2 Lo;
  Vec2 Hi;
};

// Every segment split at every point where it meets another (crossing, touching, overlap),
// the points made one within `tolerance`.
std::vector<Piece> SplitSegments(Span<const Loop> loops, double tolerance)
{
  const std::vector<Segment> segments = Segments(loops);
  std::vector<std::vector<SplitPoint>> splits(segments.size());
  for (const auto& pq : CandidatePairs(segments, tolerance))
  {
    Meet(segments[pq.first], segments[pq.second], tolerance, &splits[pq.first], &splits[pq.second]);
  }

  // Every point involved (loop vertices first, then split points in segment order), made one
  // where they are within the tolerance.
  std::vector<Vec2> points;
  std::vector<std::size_t> splitBegin(segments.size() + 1);
  for (const Segment& g : segments)
    points.push_back(g.A);
  const std::size_t firstComputed = points.size();
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    std::vector<SplitPoint>& sp = splits[k];
    std::sort(
      sp.begin(), sp.end(), [](const SplitPoint& x, const SplitPoint& y) { return x.T < y.T; });
    splitBegin[k] = points.size();
    for (const SplitPoint& x : sp)
      points.push_back(x.P);
  }
  splitBegin[segments.size()] = points.size();
  const std::vector<Vec2> snapped = ClusterPoints(points, firstComputed, tolerance);

  // Pieces between split points, keyed by their end points in lexicographic order.
  std::vector<Piece> pieces;
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    const Segment& g = segments[k];
    // The segment's end is the next segment's start in its loop.
    const std::size_t endIndex = g.Index + 1 == g.LoopSize ? k + 1 - g.LoopSize : k + 1;
    Vec2 from = snapped[k];
    auto add = [&pieces, &from](const Vec2& to)
    {
      if (to != from)
      {
        pieces.push_back(PointLess(from, to) ? Piece{ from, to } : Piece{ to, from });
        from = to;
      }
    };
    for (std::size_t i = splitBegin[k]; i < splitBegin[k + 1]; ++i)
      add(snapped[i]);
    add(snapped[endIndex]);
  }
  return pieces;
}

// The pieces covered an odd number of times: those covered an even number of times separate
// nothing under the even-odd rule.
std::vector<Edge> OddPieces(std::vector<Piece>& pieces)
{
  auto pieceLess = [](const Piece& x, const Piece& y)
  { return PointLess(x.Lo, y.Lo) || (x.Lo == y.Lo && PointLess(x.Hi, y.Hi)); };
  std::sort(pieces.begin(), pieces.end(), pieceLess);
  std::vector<Edge> edges;
  for (std::size_t a = 0; a < pieces.size();)
  {
    std::size_t b = a;
    while (b < pieces.size() && pieces[b].Lo == pieces[a].Lo && pieces[b].Hi == pieces[a].Hi)
    {
      ++b;
    }
    if ((b - a) % 2 == 1)
    {
      edges.push_back({ pieces[a].Lo, pieces[a].Hi });
    }
    a = b;
  }

  return edges;
}

// Orients each edge so that the region is on its left.
void OrientEdges(std::vector<Edge>& edges)
{
  // Orient each edge so that the region is on its left: the parity just left of its midpoint,
  // by a ray along +u (or +v for horizontal edges) with the half-open rule.
  const Slabs byV(edges, true), byU(edges, false);
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    Edge& e = edges[k];
    const Vec2 m{ 0.5 * (e.From.u + e.To.u), 0.5 * (e.From.v + e.To.v) };
    const bool horizontalRay = std::abs(e.To.v - e.From.v) >= std::abs(e.To.u - e.From.u);
    std::size_t crossings = 0;
    for (std::size_t f : (horizontalRay ? byV.At(m.v) : byU.At(m.u)))
    {
      if (f == k)
        continue;
      const Vec2& a = edges[f].From;
      const Vec2& b = edges[f].To;
      // A vertical ray is a horizontal one with u and v swapped.
      if (horizontalRay ? RayCrossesEdge(m, a, b)
                        : RayCrossesEdge({ m.v, m.u }, { a.v, a.u }, { b.v, b.u }))
        ++crossings;
    }
    // The point just left of e is on the ray's far side of e when e runs up (horizontal ray)
    // or towards -u (vertical ray): then its ray also crosses e.
    const bool crossesSelf = horizontalRay ? e.To.v > e.From.v : e.To.u < e.From.u;
    const bool insideOnLeft = ((crossings + (crossesSelf ? 1 : 0)) % 2) == 1;
    if (!insideOnLeft)
    {
      std::swap(e.From, e.To);
    }
  }
}

// Links the oriented edges into loops; zero-area loops vanish.
std::vector<Loop> LinkEdges(const std::vector<Edge>& edges)
{
  // Link the edges into loops. Around a vertex the incident edges alternate out, in, out, ...
  // counter-clockwise, each inside sector lying between an outgoing edge and the next incoming
  // one; an incoming edge continues with the outgoing edge that opens its sector.
  struct Incidence
  {
    Vec2 V;
    double Angle;
    bool Out;
    std::size_t Edge;
  };
  std::vector<Incidence> inc;
  inc.reserve(2 * edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    const Edge& e = edges[k];
    inc.push_back({ e.From, std::atan2(e.To.v - e.From.v, e.To.u - e.From.u), true, k });
    inc.push_back({ e.To, std::atan2(e.From.v - e.To.v, e.From.u - e.To.u), false, k });
  }
  std::sort(inc.begin(), inc.end(),
    [](const Incidence& x, const Incidence& y)
    {
      if (x.V != y.V)
        return PointLess(x.V, y.V);
      return x.Angle < y.Angle;
    });
  std::vector<std::size_t> next(edges.size(), static_cast<std::size_t>(-1));
  std::vector<char> outTaken(edges.size(), 0);
  for (std::size_t a = 0; a < inc.size();)
  {
    std::size_t b = a;
    while (b < inc.size() && inc[b].V == inc[a].V)
    {
      ++b;
    }
    const std::size_t n = b - a;
    for (std::size_t k = 0; k < n; ++k)
    {
      if (inc[a + k].Out)
        continue;
      // Clockwise from the incoming edge: the first outgoing edge not taken yet.
      for (std::size_t step = 1; step <= n; ++step)
      {
        const Incidence& c = inc[a + (k + n - step) % n];
        if (c.Out && !outTaken[c.Edge])
        {
          outTaken[c.Edge] = 1;
          next[inc[a + k].Edge] = c.Edge;
          break;
        }
      }
    }
    a = b;
  }
  std::vector<Loop> out;
  std::vector<char> used(edges.size(), 0);
  for (std::size_t start = 0; start < edges.size(); ++start)
  {
    if (used[start])
      continue;
    Loop loop;
    std::size_t e = start;
    while (e < edges.size() && !used[e])
    {
      used[e] = 1;
      loop.Points.push_back(edges[e].From);
      e = next[e];
    }
    if (loop.Points.size() >= 3 && SignedArea(loop.Points) != 0.0)
    {
      out.push_back(std::move(loop));
    }
  }
  return out;
}
} // namespace

std::vector<Loop> EvenOddBoundary(Span<const Loop> loops, double tolerance)
{
  std::vector<Piece> pieces = SplitSegments(loops, tolerance);
  std::vector<Edge> edges = OddPieces(pieces);
  OrientEdges(edges);
  return LinkEdges(edges);
}

} // namespace lattice
