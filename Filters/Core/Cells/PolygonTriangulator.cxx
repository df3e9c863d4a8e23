#include "PolygonTriangulator.h"

#include "Predicates.h"
#include "Tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace lattice
{

namespace
{
// Inclusive test, exact: p inside or on the boundary of the counter-clockwise triangle (a, b, c).
bool InTriangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p)
{
  return RobustOrient(a, b, p) >= 0.0 && RobustOrient(b, c, p) >= 0.0 &&
    RobustOrient(c, a, p) >= 0.0;
}

// Whether the segment from corner x towards w (w != x) starts inside the open angle of the
// counter-clockwise triangle (x, y, z) at x.
bool IntoCorner(const Vec2& x, const Vec2& y, const Vec2& z, const Vec2& w)
{
  return RobustOrient(x, y, w) > 0.0 && RobustOrient(x, w, z) > 0.0;
}

}

int PolygonTriangulator::AppendRing(const Ring& ring)
{
  // Links the ring as a circular list, skipping repeated consecutive points.
  int first = -1;
  int last = -1;
  for (const RingVertex& vertex : ring)
  {
    const std::int64_t id = vertex.Id;
    const Vec2 p = vertex.P;
    if (last >= 0 && this->Nodes[static_cast<std::size_t>(last)].P == p)
    {
      continue;
    }
    const int n = static_cast<int>(this->Nodes.size());
    this->Nodes.push_back({ id, p, last, -1 });
    if (last >= 0)
    {
      this->Nodes[static_cast<std::size_t>(last)].Next = n;
    }
    else
    {
      first = n;
    }
    last = n;
  }
  if (first < 0)
  {
    return -1;
  }
  if (last != first &&
    this->Nodes[static_cast<std::size_t>(last)].P == this->Nodes[static_cast<std::size_t>(first)].P)
  {
    const int beforeLast = this->Nodes[static_cast<std::size_t>(last)].Prev;
    this->Nodes.pop_back();
    last = beforeLast;
  }
  this->Nodes[static_cast<std::size_t>(last)].Next = first;
  this->Nodes[static_cast<std::size_t>(first)].Prev = last;
  return first;
}

void PolygonTriangulator::Remove(int n)
{
  Node& node = this->Nodes[static_cast<std::size_t>(n)];
  this->Nodes[static_cast<std::size_t>(node.Prev)].Next = node.Next;
  this->Nodes[static_cast<std::size_t>(node.Next)].Prev = node.Prev;
}

int PolygonTriangulator::Split(int a, int b)
{
  // Connects a and b with a doubled edge: a -> b ... and b' -> a' closing the other side.
  const int a2 = static_cast<int>(this->Nodes.size());
  this->Nodes.push_back(this->Nodes[static_cast<std::size_t>(a)]);
  const int b2 = static_cast<int>(this->Nodes.size());
  this->Nodes.push_back(this->Nodes[static_cast<std::size_t>(b)]);
  const int an = this->Nodes[static_cast<std::size_t>(a)].Next;
  const int bp = this->Nodes[static_cast<std::size_t>(b)].Prev;
  this->Nodes[static_cast<std::size_t>(a)].Next = b;
  this->Nodes[static_cast<std::size_t>(b)].Prev = a;
  this->Nodes[static_cast<std::size_t>(a2)].Next = an;
  this->Nodes[static_cast<std::size_t>(an)].Prev = a2;
  this->Nodes[static_cast<std::size_t>(b2)].Next = a2;
  this->Nodes[static_cast<std::size_t>(a2)].Prev = b2;
  this->Nodes[static_cast<std::size_t>(bp)].Next = b2;
  this->Nodes[static_cast<std::size_t>(b2)].Prev = bp;
  return b2;
}

bool PolygonTriangulator::LocallyInside(int a, const Vec2& b) const
{
  // Whether the diagonal from node a towards b starts inside the polygon at a.
  const Node& n = this->Nodes[static_cast<std::size_t>(a)];
  const Vec2& prev = this->Nodes[static_cast<std::size_t>(n.Prev)].P;
  const Vec2& next = this->Nodes[static_cast<std::size_t>(n.Next)].P;
  if (RobustOrient(prev, n.P, next) >= 0.0) // convex corner
  {
    return RobustOrient(n.P, next, b) >= 0.0 && RobustOrient(prev, n.P, b) >= 0.0;
  }
  return RobustOrient(n.P, next, b) >= 0.0 || RobustOrient(prev, n.P, b) >= 0.0;
}

int PolygonTriangulator::FindBridge(int hole, int outerStart) const
{
  // David Eberly's hole bridging (as in earcut): cast a ray from the hole's leftmost vertex
  // towards -u, take the nearest outer edge it hits, then the visible vertex of least angle.
  const Vec2 h = this->Nodes[static_cast<std::size_t>(hole)].P;
  int p = outerStart;
  double qx = -std::numeric_limits<double>::infinity();
  int m = -1;
  do
  {
    const Node& a = this->Nodes[static_cast<std::size_t>(p)];
    const Node& b = this->Nodes[static_cast<std::size_t>(a.Next)];
    if (h.v <= a.P.v && h.v >= b.P.v && b.P.v != a.P.v)
    {
      const double x = a.P.u + (h.v - a.P.v) * (b.P.u - a.P.u) / (b.P.v - a.P.v);
      if (x <= h.u && x > qx)
      {
        qx = x;
        m = a.P.u < b.P.u ? p : a.Next;
        if (x == h.u)
        {
          return m;
        }
      }
    }
    p = a.Next;
  } while (p != outerStart);
  if (m < 0)
  {
    return -1;
  }
  const int stop = m;
  const Vec2 mp = this->Nodes[static_cast<std::size_t>(m)].P;
  double tanMin = std::numeric_limits<double>::infinity();
  p = m;
  do
  {
    const Vec2& pp = this->Nodes[static_cast<std::size_t>(p)].P;
    if (h.u >= pp.u && pp.u >= mp.u && h.u != pp.u)
    {
      const Vec2 t0{ h.v < mp.v ? h.u : qx, h.v };
      const Vec2 t2{ h.v < mp.v ? qx : h.u, h.v };
      // Triangle (t0, mp, t2) in either orientation.
      const bool inside =
        RobustOrient(t0, mp, t2) >= 0.0 ? InTriangle(t0, mp, t2, pp) : InTriangle(t0, t2, mp, pp);
      if (inside)
      {
        const double tanAngle = std::abs(h.v - pp.v) / (h.u - pp.u);
        const Vec2 cur = this->Nodes[static_cast<std::size_t>(m)].P;
        if (this->LocallyInside(p, h) &&
          (tanAngle < tanMin || (tanAngle == tanMin && pp.u > cur.u)))
        {
          m = p;
          tanMin = tanAngle;
        }
      }
    }
    p = this->Nodes[static_cast<std::size_t>(p)].Next;
  } while (p != stop);
  return m;
}

bool PolygonTriangulator::BridgeHole(int outerStart, int hole)
{
  const int bridge = this->FindBridge(hole, outerStart);
  if (bridge < 0)
  {
    return false;
  }
  this->Split(bridge, hole);
  return true;
}

bool PolygonTriangulator::IsRepeated(int n) const
{
  const Node& b = this->Nodes[static_cast<std::size_t>(n)];
  return b.P == this->Nodes[static_cast<std::size_t>(b.Prev)].P ||
    b.P == this->Nodes[static_cast<std::size_t>(b.Next)].P;
}

bool PolygonTriangulator::IsEar(int ear) const
{
  const Node& b = this->Nodes[static_cast<std::size_t>(ear)];
  const Vec2& a = this->Nodes[static_cast<std::size_t>(b.Prev)].P;
  const Vec2& c = this->Nodes[static_cast<std::size_t>(b.Next)].P;
  // Convex beyond rounding (then also exactly, and in Orient() when written); a corner that
  // is flat up to rounding waits until clipping a neighbour opens it.
  if (ConservativeSide(a, b.P, c) <= 0)
  {
    return false;
  }
  // No other vertex may lie inside or on the candidate triangle. A vertex at one of its
  // corners (the other copy of a bridge end or of a point where the ring touches itself) is
  // no obstacle itself, but the boundary leaving it must not enter the triangle's angle there
  // (the triangle would overlap the polygon's other side at that point with no vertex inside
  // to show it). In a weakly simple ring that cannot happen; it guards rings joined at the
  // wrong pass of a point, where clipping such an ear would overlap.
  for (int p = this->Nodes[static_cast<std::size_t>(b.Next)].Next; p != b.Prev;
       p = this->Nodes[static_cast<std::size_t>(p)].Next)
  {
    const Node& q = this->Nodes[static_cast<std::size_t>(p)];
    const Vec2* corner[3][3] = { { &a, &b.P, &c }, { &b.P, &c, &a }, { &c, &a, &b.P } };
    bool atCorner = false;
    for (const auto& x : corner)
    {
      if (!(q.P == *x[0]))
      {
        continue;
      }
      atCorner = true;
      for (const int w : { q.Prev, q.Next })
      {
        const Vec2& wp = this->Nodes[static_cast<std::size_t>(w)].P;
        if (wp != q.P && IntoCorner(*x[0], *x[1], *x[2], wp))
        {
          return false;
        }
      }
    }
    // Inside or on the triangle, or within rounding of it.
    if (!atCorner && ConservativeSide(a, b.P, q.P) >= 0 && ConservativeSide(b.P, c, q.P) >= 0 &&
      ConservativeSide(c, a, q.P) >= 0)
    {
      return false;
    }
  }
  return true;
}

namespace
{
// The ring without consecutive repeats of a point, nor the closing repeat of its first one.
Ring Cleaned(const Ring& ring)
{
  Ring clean;
  clean.reserve(ring.size());
  for (const RingVertex& v : ring)
    if (clean.empty() || clean.back().P != v.P)
      clean.push_back(v);
  while (clean.size() > 1 && clean.back().P == clean.front().P)
    clean.pop_back();
  return clean;
}

// Whether any point is visited twice by the (cleaned) rings: then they touch themselves or
// each other.
bool HasRepeatedPoint(const std::vector<Ring>& rings)
{
  std::vector<Vec2> points;
  for (const Ring& ring : rings)
    for (const RingVertex& v : ring)
      points.push_back(v.P);
  std::sort(points.begin(), points.end(), PointLess);
  return std::adjacent_find(points.begin(), points.end()) != points.end();
}

// The closed walk without its spikes (a point between two visits of one other point: an edge
// followed by its reverse), which enclose nothing.
Ring WithoutSpikes(const Ring& walk)
{
  Ring kept;
  kept.reserve(walk.size());
  for (const RingVertex& v : walk)
  {
    if (!kept.empty() && kept.back().P == v.P)
      continue;
    if (kept.size() >= 2 && kept[kept.size() - 2].P == v.P)
    {
      kept.pop_back();
      continue;
    }
    kept.push_back(v);
  }
  for (bool changed = true; changed && kept.size() >= 2;)
  {
    const std::size_t n = kept.size();
    changed = true;
    if (kept[n - 1].P == kept[0].P)
      kept.pop_back();
    else if (n >= 3 && kept[n - 2].P == kept[0].P)
      kept.resize(n - 2);
    else if (n >= 3 && kept[n - 1].P == kept[1].P)
      kept.erase(kept.begin(), kept.begin() + 2);
    else
      changed = false;
  }
  return kept;
}

// An edge end at a point: the edge, whether it arrives there or leaves, its other end.
struct End
{
  Vec2 At;
  Vec2 Other;
  std::size_t Edge;
  bool Arriving;
};

// Whether two ends at one point leave it along the same direction, up to rounding (as for
// a spike of two edges a few ulps apart).
bool SameDirection(const End& x, const End& y)
{
  const Vec2& o = x.At;
  const double dot = (x.Other.u - o.u) * (y.Other.u - o.u) + (x.Other.v - o.v) * (y.Other.v - o.v);
  return dot > 0.0 && ConservativeSide(o, x.Other, y.Other) == 0;
}

// Orders the ends at one point, sorted counter-clockwise, so that arriving and leaving ones
// alternate, reordering only ends along the same direction (an edge and its reverse: a spike
// out of the region, whose leaving end must come first, or a slit into it, whose arriving end
// must): returns false when no such order exists.
bool AlternateAround(std::vector<End>& around)
{
  // Start between two directions, then groups of ends along one direction, in order.
  std::size_t begin = 0;
  while (begin < around.size() &&
    SameDirection(around[(begin + around.size() - 1) % around.size()], around[begin]))
    ++begin;
  if (begin == around.size())
    begin = 0; // all along one direction
  std::rotate(around.begin(), around.begin() + static_cast<std::ptrdiff_t>(begin), around.end());
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < around.size(); ++k)
    if (k == 0 || !SameDirection(around[k - 1], around[k]))
      starts.push_back(k);
  const std::size_t groups = starts.size();
  starts.push_back(around.size());
  // Start after a group of one end (whose kind is fixed) or try both kinds at the first.
  std::size_t anchor = 0;
  for (std::size_t g = 0; g < groups; ++g)
    if (starts[g + 1] - starts[g] == 1)
    {
      anchor = g;
      break;
    }
  const std::vector<End> sorted = around;
  const bool fixed = starts[anchor + 1] - starts[anchor] == 1;
  for (const bool firstArriving : { fixed ? sorted[starts[anchor]].Arriving : true, false })
  {
    bool ok = true;
    bool previous = !firstArriving; // kind of the end placed last
    for (std::size_t i = 0; i < groups && ok; ++i)
    {
      const std::size_t g = (anchor + i) % groups;
      std::vector<End> in, out;
      for (std::size_t k = starts[g]; k < starts[g + 1]; ++k)
        (sorted[k].Arriving ? in : out).push_back(sorted[k]);
      // Alternate from the kind after `previous`; that kind must not be the smaller one.
      bool kind = !previous;
      const std::size_t now = kind ? in.size() : out.size();
      const std::size_t other = kind ? out.size() : in.size();
      if (!(now == other || now == other + 1))
      {
        ok = false;
        break;
      }
      std::size_t k = starts[g], a = 0, b = 0;
      for (; k < starts[g + 1]; ++k, kind = !kind)
        around[k] = kind ? in[a++] : out[b++];
      previous = !kind;
    }
    if (ok && previous != around[starts[anchor]].Arriving)
      return true;
    if (fixed)
      break; // the anchor's kind is fixed
  }
  return false;
}

// Edge ends by point, then counter-clockwise around it from direction +u (exactly; ends along
// one direction are ordered by AlternateAround).
bool AroundLess(const End& x, const End& y)
{
  if (x.At != y.At)
    return PointLess(x.At, y.At);
  const Vec2& o = x.At;
  const bool xUpper = x.Other.v > o.v || (x.Other.v == o.v && x.Other.u > o.u);
  const bool yUpper = y.Other.v > o.v || (y.Other.v == o.v && y.Other.u > o.u);
  if (xUpper != yUpper)
    return xUpper;
  const double turn = RobustOrient(o, x.Other, y.Other);
  if (turn != 0.0)
    return turn > 0.0;
  if (x.Arriving != y.Arriving)
    return x.Arriving;
  return x.Edge < y.Edge;
}

// The boundary walks of the faces of the region bounded by `rings` (weakly simple together:
// they may touch themselves and each other at vertices, the region lies on the left of every
// edge), as closed walks over the rings' directed edges. At a point visited several times the
// edges are re-paired by their angular order: an edge arriving at the point goes on along the
// first leaving edge clockwise from its own reverse, which closes the wedge of the region
// between them with no other edge inside it. So each walk is the whole boundary of one face
// (counter-clockwise) or one boundary component of it that meets the rest nowhere (a clockwise
// hole); a walk revisits a point only where its face touches itself there, in separate wedges,
// and pieces never cross each other nor overlap, whatever the order or nesting of the touches
// in the rings. Ends along one direction up to rounding (spikes, slits) are ordered as the
// alternation needs. A repeated point whose edges do not alternate arriving / leaving in
// angular order even so (a ring crossing itself or another there) keeps the rings' own pairing.
void FaceWalks(const std::vector<Ring>& rings, std::vector<Ring>& walks)
{
  struct Edge
  {
    RingVertex From;
    Vec2 To;
    std::size_t RingNext; // the edge after this one in its ring
  };
  std::vector<Edge> edges;
  for (const Ring& ring : rings)
  {
    const std::size_t base = edges.size();
    for (std::size_t k = 0; k < ring.size(); ++k)
      edges.push_back({ ring[k], ring[(k + 1) % ring.size()].P, base + (k + 1) % ring.size() });
  }
  std::vector<std::size_t> next(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
    next[e] = edges[e].RingNext;
  std::vector<End> ends;
  ends.reserve(2 * edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    ends.push_back({ edges[e].From.P, edges[e].To, e, false });
    ends.push_back({ edges[e].To, edges[e].From.P, e, true });
  }
  std::sort(ends.begin(), ends.end(), AroundLess);
  for (std::size_t first = 0; first < ends.size();)
  {
    std::size_t last = first + 1;
    while (last < ends.size() && ends[last].At == ends[first].At)
      ++last;
    const std::size_t count = last - first;
    if (count > 2)
    {
      std::vector<End> around(ends.begin() + static_cast<std::ptrdiff_t>(first),
        ends.begin() + static_cast<std::ptrdiff_t>(last));
      if (AlternateAround(around))
      {
        // The first leaving edge clockwise from an arriving one is the one before it in this
        // counter-clockwise order; alternation makes that a one-to-one pairing.
        for (std::size_t k = 0; k < count; ++k)
          if (around[k].Arriving)
            next[around[k].Edge] = around[(k + count - 1) % count].Edge;
      }
    }
    first = last;
  }
  std::vector<char> used(edges.size(), 0);
  for (std::size_t start = 0; start < edges.size(); ++start)
  {
    if (used[start])
      continue;
    Ring walk;
    for (std::size_t e = start; !used[e]; e = next[e])
    {
      used[e] = 1;
      walk.push_back(edges[e].From);
    }
    walks.push_back(std::move(walk));
  }
}

// Whether `hole` lies inside `outer`, decided at a point of the hole not on the outer ring:
// one of its vertices not shared with it, or else (a hole whose vertices all lie on the outer
// ring, e.g. a triangle with an edge on a cell side) a point just inside its lowest corner.
bool HoleInside(const Ring& outer, const Ring& hole)
{
  for (const RingVertex& v : hole)
  {
    bool shared = false;
    for (const RingVertex& o : outer)
    {
      shared = shared || o.P == v.P;
    }
    if (!shared)
    {
      return PointInPolygon(v.P, outer);
    }
  }
  if (hole.size() < 3)
    return false;
  std::size_t low = 0;
  for (std::size_t k = 1; k < hole.size(); ++k)
    if (hole[k].P.v < hole[low].P.v ||
      (hole[k].P.v == hole[low].P.v && hole[k].P.u < hole[low].P.u))
      low = k;
  const Vec2& a = hole[(low + hole.size() - 1) % hole.size()].P;
  const Vec2& b = hole[low].P;
  const Vec2& c = hole[(low + 1) % hole.size()].P;
  // The lowest vertex is a convex corner: a point near it inside the corner's triangle.
  const Vec2 inside{ b.u + 0.01 * ((a.u - b.u) + (c.u - b.u)),
    b.v + 0.01 * ((a.v - b.v) + (c.v - b.v)) };
  return PointInPolygon(inside, outer);
}
}

std::size_t PolygonTriangulator::TriangulateFaces(const Ring& outer, const std::vector<Ring>& holes,
  Buffer<std::int64_t>& triangles, Attempt& attempt)
{
  std::vector<Ring> rings;
  rings.push_back(Cleaned(outer));
  if (rings.front().size() < 3)
    return 0;
  for (const Ring& h : holes)
    rings.push_back(Cleaned(h));
  rings.erase(
    std::remove_if(rings.begin(), rings.end(), [](const Ring& r) { return r.size() < 3; }),
    rings.end());
  if (!HasRepeatedPoint(rings))
    return this->TriangulateSimple(
      rings.front(), std::vector<Ring>(rings.begin() + 1, rings.end()), triangles, attempt);
  std::vector<Ring> walks;
  FaceWalks(rings, walks);
  std::vector<Ring> outers, inner;
  for (Ring& face : walks)
  {
    Ring walk = WithoutSpikes(face);
    if (walk.size() < 3)
      continue;
    const double area = SignedArea(walk);
    if (area > 0.0)
      outers.push_back(std::move(walk));
    else if (area < 0.0)
      inner.push_back(std::move(walk));
  }
  // A clockwise walk is a hole of the smallest face around it (an island in a hole is a face
  // of its own, around the holes inside it).
  std::vector<std::vector<Ring>> mine(outers.size());
  std::vector<double> areas(outers.size());
  for (std::size_t o = 0; o < outers.size(); ++o)
    areas[o] = SignedArea(outers[o]);
  for (Ring& h : inner)
  {
    std::size_t best = outers.size();
    for (std::size_t o = 0; o < outers.size(); ++o)
      if ((best == outers.size() || areas[o] < areas[best]) && HoleInside(outers[o], h))
        best = o;
    if (best < outers.size())
      mine[best].push_back(std::move(h));
  }
  std::size_t written = 0;
  for (std::size_t o = 0; o < outers.size(); ++o)
    written += this->TriangulateSimple(outers[o], mine[o], triangles, attempt);
  return written;
}

namespace
{
using KnownPoints = std::vector<std::pair<std::int64_t, Vec2>>;

bool IdLess(const std::pair<std::int64_t, Vec2>& x, const std::pair<std::int64_t, Vec2>& y)
{
  return x.first < y.first;
}

// The coordinates of polygon point `id`, from `known` sorted by id.
Vec2 Lookup(const KnownPoints& known, std::int64_t id)
{
  auto it = std::lower_bound(known.begin(), known.end(), std::make_pair(id, Vec2{}), IdLess);
  return it->second;
}

// Whether the polygon has holes or its outer ring visits a point twice (other than by closing
// on its first one): then the rings are split into faces first and the result is checked.
// A simple outer ring without holes cannot go wrong and is clipped as it is.
bool NeedsFaces(const Ring& outer, const std::vector<Ring>& holes)
{
  bool pinched = !holes.empty();
  for (std::size_t a = 0; a < outer.size() && !pinched; ++a)
    for (std::size_t b = a + 2; b < outer.size() && !pinched; ++b)
      pinched = outer[a].P == outer[b].P && !(a == 0 && b + 1 == outer.size());
  return pinched;
}

// The check of a triangulation of the polygon: its area against the polygon's, overlaps (a
// directed edge used twice) and gaps (a boundary edge that is not one of the polygon's own).
class ResultCheck
{
public:
  ResultCheck(const Ring& outer, const std::vector<Ring>& holes, const KnownPoints& known)
    : Known(known)
  {
    this->Expected = SignedArea(outer);
    this->Scale = std::abs(this->Expected);
    for (const Ring& h : holes)
    {
      this->Expected += SignedArea(h);
      this->Scale += std::abs(SignedArea(h));
    }
    this->AddRing(outer);
    for (const Ring& h : holes)
      this->AddRing(h);
    std::sort(this->RingEdges.begin(), this->RingEdges.end());
  }

  // 1e300 where the triangles from `first` on overlap or leave a gap, else how far their area
  // is from the polygon's.
  double Error(const Buffer<std::int64_t>& triangles, std::size_t first) const
  {
    return this->Overlaps(triangles, first)
      ? 1e300
      : std::abs(this->Covered(triangles, first) - this->Expected);
  }

  // Whether an error is within the rounding of the polygon's area.
  bool Accepts(double error) const { return error <= tolerance::PolygonAreaCheck * this->Scale; }

private:
  // The ring's directed edges between distinct points, repeats of a point skipped.
  void AddRing(const Ring& ring)
  {
    std::vector<std::int64_t> ids;
    for (const RingVertex& v : ring)
      if (ids.empty() || Lookup(this->Known, ids.back()) != v.P)
        ids.push_back(v.Id);
    while (ids.size() > 1 && Lookup(this->Known, ids.back()) == Lookup(this->Known, ids.front()))
      ids.pop_back();
    for (std::size_t k = 0; ids.size() > 2 && k < ids.size(); ++k)
      this->RingEdges.emplace_back(ids[k], ids[(k + 1) % ids.size()]);
  }

  bool Overlaps(const Buffer<std::int64_t>& triangles, std::size_t first) const
  {
    std::vector<std::pair<std::int64_t, std::int64_t>> edges;
    for (std::size_t k = first; k + 2 < triangles.size(); k += 3)
      for (int e = 0; e < 3; ++e)
        edges.emplace_back(triangles[k + e], triangles[k + (e + 1) % 3]);
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end())
      return true;
    for (const auto& e : edges)
    {
      const bool boundary =
        !std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first));
      if (boundary && !std::binary_search(this->RingEdges.begin(), this->RingEdges.end(), e))
        return true;
    }
    return false;
  }

  double Covered(const Buffer<std::int64_t>& triangles, std::size_t first) const
  {
    double area = 0.0;
    for (std::size_t k = first; k + 2 < triangles.size(); k += 3)
    {
      area += 0.5 *
        Orient(Lookup(this->Known, triangles[k]), Lookup(this->Known, triangles[k + 1]),
          Lookup(this->Known, triangles[k + 2]));
    }
    return area;
  }

  const KnownPoints& Known;
  double Expected = 0.0; // signed area of the polygon
  double Scale = 0.0;    // the sum of its rings' absolute areas
  std::vector<std::pair<std::int64_t, std::int64_t>> RingEdges;
};
}

std::size_t PolygonTriangulator::Triangulate(
  const Ring& outer, const std::vector<Ring>& holes, Buffer<std::int64_t>& triangles)
{
  static const TriangulationStrategy production;
  return this->Triangulate(outer, holes, triangles, production);
}

std::size_t PolygonTriangulator::Triangulate(const Ring& outer, const std::vector<Ring>& holes,
  Buffer<std::int64_t>& triangles, const TriangulationStrategy& strategy)
{
  this->IndexCoordinates(outer, holes);
  const std::size_t first = triangles.size();
  const std::size_t tries = std::max<std::size_t>(strategy.Holes.size(), 1);
  auto attempt = [&strategy](std::size_t k)
  {
    const HolePlacement placement =
      k < strategy.Holes.size() ? strategy.Holes[k] : HolePlacement::JoinWhereTouching;
    Attempt a{ placement, strategy.LastRung, {} };
    a.Stats.Placement = placement;
    return a;
  };
  if (!NeedsFaces(outer, holes))
  {
    Attempt only = attempt(0);
    const std::size_t written = this->TriangulateSimple(outer, {}, triangles, only);
    this->Stats = only.Stats;
    this->Stats.PlacementsTried = 1;
    return written;
  }
  // Rings touching themselves or each other are split into the boundaries of their faces
  // first (TriangulateFaces), and the result is checked. Rings that are not weakly simple
  // (crossing themselves or each other at a shared point) keep their own pairing of the edges
  // there, and a hole may then touch its face where joining it goes wrong: so the placements
  // are tried in order while the best result so far fails the check, and the best is kept.
  const ResultCheck check(outer, holes, this->Known);
  Buffer<std::int64_t> best; // the best result's triangles while another placement is tried
  double bestError = 0.0;
  std::size_t bestWritten = 0;
  for (std::size_t k = 0; k < tries; ++k)
  {
    Attempt current = attempt(k);
    const std::size_t written = this->TriangulateFaces(outer, holes, triangles, current);
    const double error = check.Error(triangles, first);
    const bool better = k == 0 || error < bestError;
    if (better)
    {
      bestError = error;
      bestWritten = written;
      this->Stats = current.Stats;
    }
    const bool done = check.Accepts(bestError) || k + 1 == tries;
    this->Stats.PlacementsTried = k + 1;
    if (better && done)
      return written;
    if (better)
    {
      best.resize(0);
      best.Append(triangles.data() + first, triangles.size() - first);
    }
    triangles.resize(first);
    if (done)
      break;
  }
  triangles.Append(best.data(), best.size());
  return bestWritten;
}

void PolygonTriangulator::IndexCoordinates(const Ring& outer, const std::vector<Ring>& holes)
{
  this->Known.clear();
  for (const Ring* ring : { &outer })
    for (const RingVertex& v : *ring)
      this->Known.emplace_back(v.Id, v.P);
  for (const Ring& h : holes)
    for (const RingVertex& v : h)
      this->Known.emplace_back(v.Id, v.P);
  std::sort(this->Known.begin(), this->Known.end(), IdLess);
}

Vec2 PolygonTriangulator::Coordinates(std::int64_t id) const
{
  return Lookup(this->Known, id);
}

namespace
{
// Smallest angle of triangle (a, b, c), in radians.
double MinAngle(const Vec2& a, const Vec2& b, const Vec2& c)
{
  auto angle = [](const Vec2& o, const Vec2& p, const Vec2& q)
  {
    const double ux = p.u - o.u, uy = p.v - o.v, vx = q.u - o.u, vy = q.v - o.v;
    return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  };
  return std::min({ angle(a, b, c), angle(b, c, a), angle(c, a, b) });
}

// An undirected edge: its ends in increasing order.
std::pair<std::int64_t, std::int64_t> EdgeKey(std::int64_t a, std::int64_t b)
{
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

// The polygon's own edges as sorted EdgeKeys.
std::vector<std::pair<std::int64_t, std::int64_t>> PolygonEdgeKeys(
  const Ring& outer, const std::vector<Ring>& holes)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> keys;
  for (const Ring* ring : { &outer })
    for (std::size_t k = 0; k < ring->size(); ++k)
      keys.push_back(EdgeKey((*ring)[k].Id, (*ring)[(k + 1) % ring->size()].Id));
  for (const Ring& ring : holes)
    for (std::size_t k = 0; k < ring.size(); ++k)
      keys.push_back(EdgeKey(ring[k].Id, ring[(k + 1) % ring.size()].Id));
  std::sort(keys.begin(), keys.end());
  return keys;
}
}

void PolygonTriangulator::ImproveByFlips(const Ring& outer, const std::vector<Ring>& holes,
  Buffer<std::int64_t>& triangles, std::size_t first) const
{
  const std::size_t count = (triangles.size() - first) / 3;
  if (count < 2)
  {
    return;
  }
  // The polygon's own edges must stay; coordinates come from Coordinates(), filled by
  // Triangulate.
  auto at = [this](std::int64_t id) { return this->Coordinates(id); };
  const std::vector<std::pair<std::int64_t, std::int64_t>> fixed = PolygonEdgeKeys(outer, holes);
  std::int64_t* t = triangles.data() + first;
  // Lawson flips towards the largest smallest angle: a shared edge (a, b) of triangles
  // (a, b, c) and (b, a, d) becomes (c, d) when the quad is convex and that is better.
  // Every flip raises the pair's smallest angle by a margin, so the work list empties; the
  // cap is a safeguard against rounding.
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> owner; // directed edge -> tri
  for (std::size_t x = 0; x < count; ++x)
    for (int e = 0; e < 3; ++e)
      owner[{ t[3 * x + e], t[3 * x + (e + 1) % 3] }] = x;
  std::vector<std::pair<std::int64_t, std::int64_t>> work;
  for (const auto& entry : owner)
    if (entry.first.first < entry.first.second)
      work.push_back(entry.first);
  std::size_t budget = 50 * count + 100;
  while (!work.empty() && budget-- > 0)
  {
    const auto edge = work.back();
    work.pop_back();
    const std::int64_t a = edge.first, b = edge.second;
    if (a == b || std::binary_search(fixed.begin(), fixed.end(), EdgeKey(a, b)))
      continue;
    const auto ix = owner.find({ a, b });
    const auto iy = owner.find({ b, a });
    if (ix == owner.end() || iy == owner.end())
      continue;
    const std::size_t x = ix->second, y = iy->second;
    auto third = [t](std::size_t tri, std::int64_t p, std::int64_t q)
    {
      for (int k = 0; k < 3; ++k)
        if (t[3 * tri + k] != p && t[3 * tri + k] != q)
          return t[3 * tri + k];
      return p;
    };
    const std::int64_t c = third(x, a, b), d = third(y, a, b);
    const Vec2 pa = at(a), pb = at(b), pc = at(c), pd = at(d);
    if (!(RobustOrient(pa, pd, pc) > 0.0 && RobustOrient(pd, pb, pc) > 0.0 &&
          Orient(pa, pd, pc) > 0.0 && Orient(pd, pb, pc) > 0.0))
      continue; // not convex (or too nearly flat to tell in floating point): the edge stays
    const double before = std::min(MinAngle(pa, pb, pc), MinAngle(pb, pa, pd));
    const double after = std::min(MinAngle(pa, pd, pc), MinAngle(pd, pb, pc));
    if (!(after > before + tolerance::FlipAngleMargin))
      continue;
    for (const auto& gone : { std::make_pair(a, b), std::make_pair(b, c), std::make_pair(c, a),
           std::make_pair(b, a), std::make_pair(a, d), std::make_pair(d, b) })
      owner.erase(gone);
    t[3 * x] = a;
    t[3 * x + 1] = d;
    t[3 * x + 2] = c;
    t[3 * y] = d;
    t[3 * y + 1] = b;
    t[3 * y + 2] = c;
    for (std::size_t tri : { x, y })
      for (int e = 0; e < 3; ++e)
        owner[{ t[3 * tri + e], t[3 * tri + (e + 1) % 3] }] = tri;
    for (const auto& around : { EdgeKey(a, d), EdgeKey(d, b), EdgeKey(b, c), EdgeKey(c, a) })
      work.push_back(around);
  }
}

std::size_t PolygonTriangulator::TriangulateSimple(const Ring& outer,
  const std::vector<Ring>& holes, Buffer<std::int64_t>& triangles, Attempt& attempt)
{
  const std::size_t first = triangles.size();
  this->Nodes.clear();
  const int start = this->AppendRing(outer);
  if (start < 0)
  {
    return 0;
  }
  this->PlaceHoles(start, holes, attempt);
  const std::size_t written =
    this->ClipEars(start, attempt.LastRung, triangles, attempt.Stats.Rungs);
  this->ImproveByFlips(outer, holes, triangles, first);
  return written;
}

void PolygonTriangulator::PlaceHoles(int start, const std::vector<Ring>& holes, Attempt& attempt)
{
  // Holes go in the order of their leftmost vertices, from the left, so that later bridges
  // never cross earlier ones.
  std::vector<int> holeStarts;
  for (const auto& hole : holes)
  {
    int h = this->AppendRing(hole);
    if (h < 0)
    {
      continue;
    }
    int leftmost = h;
    for (int p = this->Nodes[static_cast<std::size_t>(h)].Next; p != h;
         p = this->Nodes[static_cast<std::size_t>(p)].Next)
    {
      const Vec2& q = this->Nodes[static_cast<std::size_t>(p)].P;
      const Vec2& l = this->Nodes[static_cast<std::size_t>(leftmost)].P;
      if (PointLess(q, l))
      {
        leftmost = p;
      }
    }
    holeStarts.push_back(leftmost);
  }
  std::sort(holeStarts.begin(), holeStarts.end(),
    [this](int a, int b)
    {
      const Vec2& pa = this->Nodes[static_cast<std::size_t>(a)].P;
      const Vec2& pb = this->Nodes[static_cast<std::size_t>(b)].P;
      return PointLess(pa, pb);
    });
  // JoinWhereTouching: a hole touching the boundary built so far is joined where it touches
  // (a bridge of zero length), and such holes go first: bridging one elsewhere would leave the
  // polygon touching itself. The others (all of them with BridgeAlways) are bridged in order.
  const bool join = attempt.Holes == HolePlacement::JoinWhereTouching;
  while (!holeStarts.empty())
  {
    std::size_t pick = 0;
    int atOuter = -1, atHole = -1;
    for (std::size_t k = 0; k < holeStarts.size() && join; ++k)
    {
      if (this->FindTouch(start, holeStarts[k], atOuter, atHole))
      {
        pick = k;
        break;
      }
    }
    if (atOuter >= 0)
    {
      this->Split(atOuter, atHole);
      ++attempt.Stats.JoinedHoles;
    }
    else if (this->BridgeHole(start, holeStarts[pick]))
    {
      ++attempt.Stats.BridgedHoles;
    }
    holeStarts.erase(holeStarts.begin() + static_cast<std::ptrdiff_t>(pick));
  }
}

bool PolygonTriangulator::FindTouch(int start, int hole, int& atOuter, int& atHole) const
{
  // The first vertex of the hole that the boundary from `start` passes too; where it passes
  // the point more than once, join at the pass whose corner holds the hole's edges there, else
  // the ring overlaps itself at that point.
  int q = hole;
  do
  {
    const Node& hn = this->Nodes[static_cast<std::size_t>(q)];
    const Vec2& before = this->Nodes[static_cast<std::size_t>(hn.Prev)].P;
    const Vec2& after = this->Nodes[static_cast<std::size_t>(hn.Next)].P;
    int p = start;
    do
    {
      if (this->Nodes[static_cast<std::size_t>(p)].P == hn.P)
      {
        const bool fits = this->LocallyInside(p, before) && this->LocallyInside(p, after);
        if (atOuter < 0 || fits)
        {
          atOuter = p;
          atHole = q;
        }
        if (fits)
          return true;
      }
      p = this->Nodes[static_cast<std::size_t>(p)].Next;
    } while (p != start);
    if (atOuter >= 0)
      return true;
    q = this->Nodes[static_cast<std::size_t>(q)].Next;
  } while (q != hole);
  return false;
}

namespace
{
// Laps of the ring without a clip after which each rung of the ear ladder opens (indexed by
// EarRung): each fallback waits until those below it have found nothing for a whole lap.
// Within a run of fruitless steps the ring does not change, so when a rung opens the rungs
// below it apply at no vertex: the rungs never compete, and no earlier rung is ever skipped.
constexpr int LapsBefore[EarRungCount] = { 0, 0, 1, 2, 3 };

int Laps(EarRung rung)
{
  return LapsBefore[static_cast<std::size_t>(rung)];
}

// Whether `rung` is open after `fruitless` steps without a clip around `remaining` vertices.
bool RungOpen(EarRung rung, int fruitless, int remaining)
{
  return Laps(rung) == 0 || fruitless > Laps(rung) * remaining;
}
}

bool PolygonTriangulator::RungApplies(EarRung rung, int ear, bool& write) const
{
  const Node& n = this->Nodes[static_cast<std::size_t>(ear)];
  const Vec2& a = this->Nodes[static_cast<std::size_t>(n.Prev)].P;
  const Vec2& c = this->Nodes[static_cast<std::size_t>(n.Next)].P;
  write = false;
  switch (rung)
  {
    case EarRung::RepeatedVertex:
      // The two copies of a joined or bridged point next to each other: dropping one leaves
      // the same polygon.
      return this->IsRepeated(ear);
    case EarRung::ProperEar:
      write = true;
      return this->IsEar(ear);
    case EarRung::FlatAfterLap:
      // Degenerate leftovers (flat spikes), which enclose nothing.
      return ConservativeSide(a, n.P, c) == 0;
    case EarRung::ForcedConvex:
      // A ring that crosses itself may have no ear. A forced sliver whose area is positive but
      // below the rounding of Orient() is clipped without a triangle: written, it would read
      // as flat or clockwise.
      write = Orient(a, n.P, c) > 0.0;
      return RobustOrient(a, n.P, c) > 0.0;
    case EarRung::AnyAfterThreeLaps:
      // So that the loop terminates.
      return true;
  }
  return false;
}

PolygonTriangulator::EarChoice PolygonTriangulator::ChooseRung(
  int ear, int fruitless, int remaining, EarRung lastRung) const
{
  for (int r = 0; r <= static_cast<int>(lastRung); ++r)
  {
    const EarRung rung = static_cast<EarRung>(r);
    if (!RungOpen(rung, fruitless, remaining))
    {
      break; // the thresholds rise along the ladder
    }
    bool write = false;
    if (this->RungApplies(rung, ear, write))
    {
      return { true, rung, write };
    }
  }
  return {};
}

std::size_t PolygonTriangulator::ClipEars(
  int start, EarRung lastRung, Buffer<std::int64_t>& triangles, RungCounts& rungs)
{
  // A weakly simple polygon always has an ear that IsEar accepts (up to rounding, its tests
  // are those of the polygon with its nearly collinear triples made collinear), so the
  // fallback rungs only act on degenerate leftovers or rings that cross themselves.
  std::size_t written = 0;
  int remaining = 1;
  for (int p = this->Nodes[static_cast<std::size_t>(start)].Next; p != start;
       p = this->Nodes[static_cast<std::size_t>(p)].Next)
  {
    ++remaining;
  }
  int ear = start;
  int fruitless = 0; // steps since the last clip
  while (remaining > 2)
  {
    const Node& n = this->Nodes[static_cast<std::size_t>(ear)];
    const int prev = n.Prev;
    const int next = n.Next;
    const EarChoice choice = this->ChooseRung(ear, fruitless, remaining, lastRung);
    if (!choice.Clip)
    {
      // A whole lap with every allowed rung open and none applying: nothing changes any more
      // (never with AnyAfterThreeLaps allowed, which always applies).
      if (fruitless > (Laps(lastRung) + 1) * remaining)
      {
        break;
      }
      ear = next;
      ++fruitless;
      continue;
    }
    if (choice.Write)
    {
      triangles.push_back(this->Nodes[static_cast<std::size_t>(prev)].Id);
      triangles.push_back(n.Id);
      triangles.push_back(this->Nodes[static_cast<std::size_t>(next)].Id);
      ++written;
    }
    ++rungs[choice.Rung];
    this->Remove(ear);
    --remaining;
    ear = next;
    fruitless = 0;
  }
  return written;
}

} // namespace lattice
