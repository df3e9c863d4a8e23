#include "CellClipper.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace lattice
{

CellClipper::CellClipper(
  const TracedLoops& traced, const NodeAliases& nodes, const SidePoints* sides)
  : Traced(traced)
  , Nodes(nodes)
  , Sides(sides && !sides->Empty() ? sides : nullptr)
{
}

CellClipper::BoundaryEvent CellClipper::MakeEvent(int i, int j, std::int64_t id, std::int32_t line,
  double shift, bool entry, std::size_t chain) const
{
  const Vec2 p = this->Traced.Point(id);
  const int index = line / 2;
  BoundaryEvent e{ 0, 0.0, 0.0, entry, chain };
  if (line % 2 == 0) // vertical line: left (traversed downwards) or right side
  {
    const bool left = index == i;
    e.Side = left ? 3 : 1;
    e.Key = left ? -p.v : p.v;
    e.Key2 = left ? -shift : shift;
  }
  else // horizontal line: bottom or top (traversed leftwards)
  {
    const bool bottom = index == j;
    e.Side = bottom ? 0 : 2;
    e.Key = bottom ? p.u : -p.u;
    e.Key2 = bottom ? shift : -shift;
  }
  return e;
}

void CellClipper::AppendChain(const Chain& chain, Ring& ring) const
{
  for (std::int64_t id : this->Traced.PointsOf(chain))
  {
    ring.push_back({ id, this->Traced.Point(id) });
  }
}

void CellClipper::InsertEdgePoints(int i, int j, const std::int64_t (&corner)[4], Ring& ring) const
{
  if ((this->Traced.AllEdgePoints().empty() && !this->Sides) || ring.size() < 2)
  {
    return;
  }
  const Lattice& grid = this->Traced.Grid();
  const double x0 = grid.U(i), x1 = grid.U(i + 1);
  const double y0 = grid.V(j), y1 = grid.V(j + 1);
  // Snapped corners count at their lattice position when deciding which side an edge is on.
  const Vec2 nominal[4] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  auto position = [&](const RingVertex& v)
  {
    for (int c = 0; c < 4; ++c)
    {
      if (v.Id == corner[c])
      {
        return nominal[c];
      }
    }
    return v.P;
  };
  // The ring with its edge points, built in a buffer kept between calls (no allocation per ring).
  Ring& out = this->Inserted;
  out.clear();
  out.reserve(ring.size() + 4);
  for (std::size_t k = 0; k < ring.size(); ++k)
  {
    out.push_back(ring[k]);
    const Vec2 a = position(ring[k]);
    const Vec2 b = position(ring[(k + 1) % ring.size()]);
    // Points on lattice lines lie exactly on them (the tracer puts them there).
    std::int64_t edge = -1;
    double ta = 0.0, tb = 0.0;
    if ((a.u == x0 && b.u == x0) || (a.u == x1 && b.u == x1))
    {
      edge = EdgeKey(true, a.u == x0 ? i : i + 1, j);
      ta = a.v;
      tb = b.v;
    }
    else if ((a.v == y0 && b.v == y0) || (a.v == y1 && b.v == y1))
    {
      edge = EdgeKey(false, a.v == y0 ? j : j + 1, i);
      ta = a.u;
      tb = b.u;
    }
    if (edge < 0 || ta == tb)
    {
      continue;
    }
    // The edge's points strictly between a and b, in the direction of travel.
    const double lo = std::min(ta, tb), hi = std::max(ta, tb);
    const std::size_t before = out.size();
    for (const EdgePoint& e : this->Traced.PointsOnEdge(edge))
    {
      if (e.T > lo && e.T < hi)
      {
        out.push_back({ e.Id, this->Traced.Point(e.Id) });
      }
    }
    if (this->Sides)
    {
      const std::size_t traced = out.size();
      for (const EdgePoint& e : this->Sides->OnEdge(edge))
        if (e.T > lo && e.T < hi)
          out.push_back({ e.Id,
            this->Sides->Positions[static_cast<std::size_t>(e.Id - this->Sides->FirstId)] });
      if (out.size() > traced && traced > before)
      {
        // Both kinds of points, in order along the edge (side points never coincide with
        // traced ones: they split the pieces between them).
        const bool vertical = (edge & 1) == 0;
        std::sort(out.begin() + static_cast<std::ptrdiff_t>(before), out.end(),
          [vertical](const RingVertex& x, const RingVertex& y)
          { return vertical ? x.P.v < y.P.v : x.P.u < y.P.u; });
      }
    }
    if (ta > tb)
    {
      std::reverse(out.begin() + static_cast<std::ptrdiff_t>(before), out.end());
    }
  }
  ring.swap(out);
}

void CellClipper::CollectChains(
  int i, int j, Span<const Chain> chains, std::vector<Ring>& closedCcw, std::vector<Ring>& closedCw)
{
  this->Events.clear();
  for (std::size_t c = 0; c < chains.size(); ++c)
  {
    const Chain& chain = chains[c];
    if (chain.Closed)
    {
      Ring ring;
      this->AppendChain(chain, ring);
      (SignedArea(ring) > 0.0 ? closedCcw : closedCw).push_back(std::move(ring));
      continue;
    }
    const Span<const std::int64_t> ids = this->Traced.PointsOf(chain);
    this->Events.push_back(
      this->MakeEvent(i, j, ids[0], chain.EntryLine, chain.EntryShift, true, c));
    this->Events.push_back(
      this->MakeEvent(i, j, ids[ids.size() - 1], chain.ExitLine, chain.ExitShift, false, c));
  }
  // Sorted counter-clockwise from the lower-left corner.
  std::sort(this->Events.begin(), this->Events.end(),
    [](const BoundaryEvent& a, const BoundaryEvent& b)
    {
      if (a.Side != b.Side)
        return a.Side < b.Side;
      if (a.Key != b.Key)
        return a.Key < b.Key;
      if (a.Key2 != b.Key2)
        return a.Key2 < b.Key2;
      // Exactly coinciding crossings (overlapping loop pieces): exit first, so that the walk
      // does not wrap around the cell.
      return !a.Entry && b.Entry;
    });
}

void CellClipper::WalkBoundary(
  Span<const Chain> chains, const std::int64_t (&corner)[4], std::vector<Ring>& outers)
{
  // After a chain's exit, follow the cell boundary counter-clockwise (the region is on the
  // left, so that stretch is inside) to the next entry, taking the corners passed.
  const std::size_t ne = this->Events.size();
  std::vector<std::size_t>& exitPos = this->ExitPos;
  exitPos.assign(chains.size(), 0);
  std::size_t points = 4; // every chain's points and the corners: one allocation per ring
  for (const Chain& chain : chains)
    points += this->Traced.PointsOf(chain).size();
  for (std::size_t e = 0; e < ne; ++e)
  {
    if (!this->Events[e].Entry)
    {
      exitPos[this->Events[e].ChainIndex] = e;
    }
  }
  this->Used.assign(chains.size(), 0);
  for (std::size_t c = 0; c < chains.size(); ++c)
  {
    if (chains[c].Closed || this->Used[c])
    {
      continue;
    }
    Ring ring;
    ring.reserve(points);
    std::size_t cur = c;
    // Bounded by the number of chains: inconsistent input cannot make this loop forever.
    for (std::size_t guard = 0; guard <= chains.size(); ++guard)
    {
      this->Used[cur] = 1;
      this->AppendChain(chains[cur], ring);
      const std::size_t ex = exitPos[cur];
      std::size_t en = (ex + 1) % ne;
      while (!this->Events[en].Entry && en != ex)
      {
        en = (en + 1) % ne;
      }
      const BoundaryEvent& out = this->Events[ex];
      const BoundaryEvent& in = this->Events[en];
      // Corners passed on the way: corner s starts side s.
      int passed = (in.Side - out.Side + 4) % 4;
      if (passed == 0 && en < ex) // the next entry lies behind: a full turn
      {
        passed = 4;
      }
      for (int s = 1; s <= passed; ++s)
      {
        const std::int64_t node = corner[(out.Side + s) % 4];
        ring.push_back({ node, this->Traced.Point(node) });
      }
      cur = in.ChainIndex;
      if (this->Used[cur])
      {
        break;
      }
    }
    outers.push_back(std::move(ring));
  }
}

void CellClipper::Clip(
  int i, int j, Span<const Chain> chains, bool cellInside, CellPolygons& polygons)
{
  polygons.Clear();
  const Lattice& grid = this->Traced.Grid();
  const std::int64_t corner[4] = { this->Nodes.Of(grid.NodeIndex(i, j)),
    this->Nodes.Of(grid.NodeIndex(i + 1, j)), this->Nodes.Of(grid.NodeIndex(i + 1, j + 1)),
    this->Nodes.Of(grid.NodeIndex(i, j + 1)) };

  std::vector<Ring> closedCcw, closedCw;
  this->CollectChains(i, j, chains, closedCcw, closedCw);
  if (!this->Events.empty())
  {
    this->WalkBoundary(chains, corner, polygons.Outers);
  }
  else if (cellInside)
  {
    Ring whole;
    for (std::int64_t id : corner)
    {
      whole.push_back({ id, this->Traced.Point(id) });
    }
    polygons.Outers.push_back(std::move(whole));
  }
  for (Ring& ring : closedCcw)
  {
    polygons.Outers.push_back(std::move(ring));
  }
  for (Ring& ring : polygons.Outers)
  {
    this->InsertEdgePoints(i, j, corner, ring);
  }
  for (Ring& ring : closedCw)
  {
    this->InsertEdgePoints(i, j, corner, ring);
  }
  AssignHoles(closedCw, polygons);
}

void AssignHoles(std::vector<Ring>& holes, CellPolygons& polygons)
{
  polygons.Holes.assign(polygons.Outers.size(), {});
  if (holes.empty())
  {
    return;
  }
  std::vector<double> outerArea(polygons.Outers.size());
  for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
  {
    outerArea[o] = SignedArea(polygons.Outers[o]);
  }
  for (Ring& hole : holes)
  {
    std::size_t best = polygons.Outers.size();
    for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
    {
      const Ring& outer = polygons.Outers[o];
      // Probe with a hole vertex that is not on this outer boundary (a touching hole shares
      // some); failing that, the midpoint of the hole's first edge.
      Vec2 probe{ 0.5 * (hole[0].P.u + hole[1 % hole.size()].P.u),
        0.5 * (hole[0].P.v + hole[1 % hole.size()].P.v) };
      for (const RingVertex& hv : hole)
      {
        if (std::find_if(outer.begin(), outer.end(),
              [&hv](const RingVertex& ov) { return ov.P == hv.P; }) == outer.end())
        {
          probe = hv.P;
          break;
        }
      }
      if (PointInPolygon(probe, outer) &&
        (best == polygons.Outers.size() || outerArea[o] < outerArea[best]))
      {
        best = o;
      }
    }
    if (best < polygons.Outers.size())
    {
      polygons.Holes[best].push_back(std::move(hole));
    }
  }
}

} // namespace lattice
