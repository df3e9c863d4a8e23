#include "CellClipper.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace lattice
{

namespace
{

struct Crossing
{
  double T; // position along the segment, 0..1
  bool Vertical;
  int Line;
};

// Coordinate where segment (a, b) meets line u = x (resp. v = y), interpolated from the
// lexicographically smaller end point so that a segment shared by two loops, traversed in
// opposite directions, gives the same point.
double CrossVertical(const Vec2& a, const Vec2& b, double x)
{
  // An end point on the line is the crossing itself, exactly.
  if (x == a.u)
  {
    return a.v;
  }
  if (x == b.u)
  {
    return b.v;
  }
  const bool swap = (b.u < a.u) || (b.u == a.u && b.v < a.v);
  const Vec2& p = swap ? b : a;
  const Vec2& q = swap ? a : b;
  return p.v + (x - p.u) * ((q.v - p.v) / (q.u - p.u));
}
double CrossHorizontal(const Vec2& a, const Vec2& b, double y)
{
  if (y == a.v)
  {
    return a.u;
  }
  if (y == b.v)
  {
    return b.u;
  }
  const bool swap = (b.u < a.u) || (b.u == a.u && b.v < a.v);
  const Vec2& p = swap ? b : a;
  const Vec2& q = swap ? a : b;
  return p.u + (y - p.v) * ((q.u - p.u) / (q.v - p.v));
}

double Clamp(double x, double lo, double hi)
{
  return x < lo ? lo : (x > hi ? hi : x);
}

}

void RoundingLevel(const Lattice& grid, double& roundU, double& roundV)
{
  const Domain& dom = grid.GetDomain();
  roundU = 1e-12 * grid.CellWidth() + 1e-14 * (std::abs(dom.u0) + std::abs(dom.u1));
  roundV = 1e-12 * grid.CellHeight() + 1e-14 * (std::abs(dom.v0) + std::abs(dom.v1));
}

void SnapToLatticeLines(const Lattice& grid, std::vector<Loop>& loops)
{
  double roundU, roundV;
  RoundingLevel(grid, roundU, roundV);
  auto snap = [](double x, int line, int lines, double round, auto coordinate)
  {
    for (int k = std::max(0, line); k <= std::min(lines, line + 1); ++k)
      if (std::abs(coordinate(k) - x) <= round)
        return coordinate(k);
    return x;
  };
  std::vector<Loop> kept;
  for (Loop& loop : loops)
  {
    Loop out;
    for (Vec2 p : loop.Points)
    {
      p.u = snap(p.u, grid.Column(p.u), grid.NU(), roundU, [&grid](int i) { return grid.U(i); });
      p.v = snap(p.v, grid.Row(p.v), grid.NV(), roundV, [&grid](int j) { return grid.V(j); });
      if (out.Points.empty() || out.Points.back() != p)
        out.Points.push_back(p);
    }
    while (out.Points.size() > 1 && out.Points.back() == out.Points.front())
      out.Points.pop_back();
    if (out.Points.size() >= 3 && SignedArea(out.Points) != 0.0)
      kept.push_back(std::move(out));
  }
  loops.swap(kept);
}

void TraceLoops(const Lattice& grid, Span<const Loop> loops, TracedLoops& traced)
{
  traced = TracedLoops();
  const std::int64_t base = grid.NumberOfNodes();

  // One traced point: its id, the cell of the loop piece that follows it, and for crossings
  // the lattice line crossed (-1 for loop vertices).
  struct TracePoint
  {
    std::int64_t Id;
    std::int64_t Cell;
    std::int32_t Line;
    double Shift;
  };
  std::vector<TracePoint> trace;
  std::vector<Crossing> crossings;
  std::vector<std::int64_t> vertexIds;
  std::map<std::pair<double, double>, std::int64_t> vertexAt;
  struct PendingChain
  {
    std::int64_t Cell;
    std::vector<std::int64_t> Ids;
    bool Closed;
    std::int32_t EntryLine;
    std::int32_t ExitLine;
    double EntryShift;
    double ExitShift;
  };
  auto registerEdgePoint = [&traced, &grid](
                             bool vertical, int line, int index, double t, std::int64_t id)
  {
    if (line < 0 || index < 0 ||
      (vertical ? line > grid.NU() || index >= grid.NV() : line > grid.NV() || index >= grid.NU()))
    {
      return;
    }
    traced.EdgePoints.push_back({ TracedLoops::EdgeKey(vertical, line, index), t, id });
    if (vertical)
    {
      for (int c = line - 1; c <= line; ++c)
        if (c >= 0 && c < grid.NU())
          traced.CellsWithEdgePoints.push_back(grid.CellIndex(c, index));
    }
    else
    {
      for (int r = line - 1; r <= line; ++r)
        if (r >= 0 && r < grid.NV())
          traced.CellsWithEdgePoints.push_back(grid.CellIndex(index, r));
    }
  };
  std::vector<PendingChain> pending;

  auto newPoint = [&traced, base](const Vec2& p)
  {
    traced.ExtraPoints.push_back(p);
    return base + static_cast<std::int64_t>(traced.ExtraPoints.size()) - 1;
  };
  // The id of the lattice node at p, or -1; (c, r) is a cell whose closure holds p.
  // Rounding level of computed points: relative to the cell size and to the coordinates'
  // magnitude (interpolated crossings are off by a few ulps of the latter).
  double roundU, roundV;
  RoundingLevel(grid, roundU, roundV);
  // The id of the lattice node at p (to rounding), or -1; (c, r) is a cell whose closure
  // holds p.
  auto nodeAt = [&grid, roundU, roundV](const Vec2& p, int c, int r) -> std::int64_t
  {
    for (int ni = c; ni <= c + 1; ++ni)
    {
      for (int nj = r; nj <= r + 1; ++nj)
      {
        if (ni >= 0 && nj >= 0 && ni <= grid.NU() && nj <= grid.NV() &&
          std::abs(grid.U(ni) - p.u) <= roundU && std::abs(grid.V(nj) - p.v) <= roundV)
        {
          return grid.NodeIndex(ni, nj);
        }
      }
    }
    return -1;
  };

  // Column and row by the tie rule, a coordinate within rounding of a lattice line counting as
  // on it (so a vertex 1e-17 below a line is above it, like a vertex exactly on it).
  auto columnOf = [&grid, roundU](double u)
  {
    int c = grid.Column(u);
    if (c + 1 < grid.NU() && c + 1 >= 0 && u < grid.U(c + 1) && grid.U(c + 1) - u <= roundU)
      ++c;
    return c;
  };
  auto rowOf = [&grid, roundV](double v)
  {
    int r = grid.Row(v);
    if (r + 1 < grid.NV() && r + 1 >= 0 && v < grid.V(r + 1) && grid.V(r + 1) - v <= roundV)
      ++r;
    return r;
  };

  for (const Loop& loop : loops)
  {
    trace.clear();
    const std::vector<Vec2>& pts = loop.Points;
    const std::size_t n = pts.size();
    vertexIds.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const int c = columnOf(pts[k].u);
      const int r = rowOf(pts[k].v);
      const std::int64_t node = nodeAt(pts[k], c, r);
      // Loops touching each other or themselves share their coinciding vertices.
      auto known = vertexAt.find({ pts[k].u, pts[k].v });
      if (known != vertexAt.end())
      {
        vertexIds[k] = known->second;
        continue;
      }
      vertexIds[k] = node >= 0 ? node : newPoint(pts[k]);
      vertexAt.emplace(std::make_pair(pts[k].u, pts[k].v), vertexIds[k]);
      // A vertex on a lattice line (tie rule: it is on the left/bottom edge of its cell).
      if (node < 0 && c >= 0 && c <= grid.NU() &&
        std::abs(grid.U(std::min(c, grid.NU())) - pts[k].u) <= roundU)
      {
        registerEdgePoint(true, c, r, pts[k].v, vertexIds[k]);
      }
      if (node < 0 && r >= 0 && r <= grid.NV() &&
        std::abs(grid.V(std::min(r, grid.NV())) - pts[k].v) <= roundV)
      {
        registerEdgePoint(false, r, c, pts[k].u, vertexIds[k]);
      }
    }
    for (std::size_t k = 0; k < n; ++k)
    {
      const Vec2& a = pts[k];
      const Vec2& b = pts[(k + 1) % n];
      int c = columnOf(a.u);
      int r = rowOf(a.v);
      const int cb = columnOf(b.u);
      const int rb = rowOf(b.v);
      trace.push_back({ vertexIds[k], grid.CellIndex(c, r), -1, 0.0 });

      crossings.clear();
      const double du = b.u - a.u;
      const double dv = b.v - a.v;
      // Line k separates column k-1 from column k.
      for (int line = std::min(c, cb) + 1; line <= std::max(c, cb); ++line)
      {
        crossings.push_back({ (grid.U(line) - a.u) / du, true, line });
      }
      for (int line = std::min(r, rb) + 1; line <= std::max(r, rb); ++line)
      {
        crossings.push_back({ (grid.V(line) - a.v) / dv, false, line });
      }
      // Order along the segment. A vertical and a horizontal crossing at the same place
      // (the segment passes through a node) are ordered as if every line were shifted
      // towards -u/-v, the u-shift dominating: the vertical line comes first iff du > 0.
      std::sort(crossings.begin(), crossings.end(),
        [du](const Crossing& x, const Crossing& y)
        {
          if (x.T != y.T)
          {
            return x.T < y.T;
          }
          if (x.Vertical != y.Vertical)
          {
            return x.Vertical == (du > 0.0);
          }
          return false;
        });
      for (const Crossing& x : crossings)
      {
        Vec2 p;
        std::int32_t line;
        double shift;
        const int rowBefore = r;
        const int columnBefore = c;
        // Clamped to the edge the walk is on, so the point lies on the cell boundary the
        // topology says it does.
        if (x.Vertical)
        {
          p = { grid.U(x.Line),
            Clamp(CrossVertical(a, b, grid.U(x.Line)), grid.V(r), grid.V(r + 1)) };
          c = du > 0.0 ? x.Line : x.Line - 1;
          line = 2 * x.Line;
          shift = -dv / du;
        }
        else
        {
          p = { Clamp(CrossHorizontal(a, b, grid.V(x.Line)), grid.U(c), grid.U(c + 1)),
            grid.V(x.Line) };
          r = dv > 0.0 ? x.Line : x.Line - 1;
          line = 2 * x.Line + 1;
          shift = -du / dv;
          traced.HorizontalCrossings.emplace_back(x.Line, c);
        }
        // A crossing within rounding of a lattice node is that node: the segment passes
        // through it, and the vertical and horizontal crossings there must be one point.
        if (x.Vertical)
        {
          const double tol = roundV;
          if (std::abs(p.v - grid.V(r)) <= tol)
            p.v = grid.V(r);
          else if (std::abs(p.v - grid.V(r + 1)) <= tol)
            p.v = grid.V(r + 1);
        }
        else
        {
          const double tol = roundU;
          if (std::abs(p.u - grid.U(columnBefore)) <= tol)
            p.u = grid.U(columnBefore);
          else if (std::abs(p.u - grid.U(columnBefore + 1)) <= tol)
            p.u = grid.U(columnBefore + 1);
        }
        // A crossing within rounding of a segment end is that end (a loop vertex lying 1e-17
        // off a lattice line would otherwise leave a needle triangle next to it). The end is a
        // point of the trim, so the trim does not change.
        auto near = [roundU, roundV](const Vec2& q, const Vec2& w)
        { return std::abs(q.u - w.u) <= roundU && std::abs(q.v - w.v) <= roundV; };
        std::int64_t id;
        if (p == a || near(p, a))
        {
          id = vertexIds[k];
        }
        else if (p == b || near(p, b))
        {
          id = vertexIds[(k + 1) % n];
        }
        else
        {
          const std::int64_t node =
            nodeAt(p, std::min(c, grid.NU() - 1), std::min(r, grid.NV() - 1));
          id = node >= 0 ? node : newPoint(p);
        }
        if (!(id < base)) // not a node
        {
          if (x.Vertical)
            registerEdgePoint(true, x.Line, rowBefore, p.v, id);
          else
            registerEdgePoint(false, x.Line, columnBefore, p.u, id);
        }
        trace.push_back({ id, grid.CellIndex(c, r), line, shift });
      }
    }

    // Split the cyclic trace into chains at the crossings.
    std::size_t first = 0;
    while (first < trace.size() && trace[first].Line < 0)
    {
      ++first;
    }
    if (first == trace.size())
    {
      PendingChain chain{ trace.front().Cell, {}, true, -1, -1, 0.0, 0.0 };
      for (const TracePoint& t : trace)
      {
        chain.Ids.push_back(t.Id);
      }
      pending.push_back(std::move(chain));
      continue;
    }
    PendingChain chain{ trace[first].Cell, { trace[first].Id }, false, trace[first].Line, -1,
      trace[first].Shift, 0.0 };
    for (std::size_t s = 1; s <= trace.size(); ++s)
    {
      const TracePoint& t = trace[(first + s) % trace.size()];
      chain.Ids.push_back(t.Id);
      if (t.Line >= 0)
      {
        chain.ExitLine = t.Line;
        chain.ExitShift = t.Shift;
        pending.push_back(std::move(chain));
        chain = PendingChain{ t.Cell, { t.Id }, false, t.Line, -1, t.Shift, 0.0 };
      }
    }
  }

  // Group the chains by cell; stable, so chains keep their loop order within a cell.
  std::vector<std::size_t> order(pending.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    order[k] = k;
  }
  std::stable_sort(order.begin(), order.end(),
    [&pending](std::size_t x, std::size_t y) { return pending[x].Cell < pending[y].Cell; });
  traced.Chains.reserve(pending.size());
  for (std::size_t k : order)
  {
    Chain chain;
    chain.Cell = pending[k].Cell;
    chain.Closed = pending[k].Closed;
    chain.EntryLine = pending[k].EntryLine;
    chain.ExitLine = pending[k].ExitLine;
    chain.EntryShift = pending[k].EntryShift;
    chain.ExitShift = pending[k].ExitShift;
    chain.Begin = traced.ChainPoints.size();
    traced.ChainPoints.insert(
      traced.ChainPoints.end(), pending[k].Ids.begin(), pending[k].Ids.end());
    chain.End = traced.ChainPoints.size();
    traced.Chains.push_back(chain);
  }
  std::sort(traced.HorizontalCrossings.begin(), traced.HorizontalCrossings.end());
  std::sort(traced.EdgePoints.begin(), traced.EdgePoints.end());
  traced.EdgePoints.erase(
    std::unique(traced.EdgePoints.begin(), traced.EdgePoints.end(),
      [](const EdgePoint& a, const EdgePoint& b) { return a.Edge == b.Edge && a.Id == b.Id; }),
    traced.EdgePoints.end());
  std::sort(traced.CellsWithEdgePoints.begin(), traced.CellsWithEdgePoints.end());
  traced.CellsWithEdgePoints.erase(
    std::unique(traced.CellsWithEdgePoints.begin(), traced.CellsWithEdgePoints.end()),
    traced.CellsWithEdgePoints.end());
}

CellClipper::CellClipper(const Lattice& lattice, const TracedLoops& traced)
  : Grid(lattice)
  , Traced(traced)
{
}

Vec2 CellClipper::Point(std::int64_t id) const
{
  const std::int64_t nodes = this->Grid.NumberOfNodes();
  if (id >= nodes)
  {
    return this->Traced.ExtraPoints[static_cast<std::size_t>(id - nodes)];
  }
  const int stride = this->Grid.NU() + 1;
  return this->Grid.Node(static_cast<int>(id % stride), static_cast<int>(id / stride));
}

CellClipper::BoundaryEvent CellClipper::MakeEvent(int i, int j, std::int64_t id, std::int32_t line,
  double shift, bool entry, std::size_t chain) const
{
  const Vec2 p = this->Point(id);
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

void CellClipper::InsertEdgePoints(int i, int j, const std::int64_t (&corner)[4], Ring& ring) const
{
  const std::vector<EdgePoint>& points = this->Traced.EdgePoints;
  if (points.empty() || ring.size() < 2)
  {
    return;
  }
  const double x0 = this->Grid.U(i), x1 = this->Grid.U(i + 1);
  const double y0 = this->Grid.V(j), y1 = this->Grid.V(j + 1);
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
  Ring out;
  out.reserve(ring.size() + 4);
  for (std::size_t k = 0; k < ring.size(); ++k)
  {
    out.push_back(ring[k]);
    const RingVertex& next = ring[(k + 1) % ring.size()];
    const RingVertex a{ ring[k].Id, position(ring[k]) };
    const RingVertex b{ next.Id, position(next) };
    std::int64_t edge = -1;
    double ta = 0.0, tb = 0.0;
    const double ru = this->Traced.RoundU, rv = this->Traced.RoundV;
    auto on = [](double x, double line, double tol) { return std::abs(x - line) <= tol; };
    if ((on(a.P.u, x0, ru) && on(b.P.u, x0, ru)) || (on(a.P.u, x1, ru) && on(b.P.u, x1, ru)))
    {
      edge = TracedLoops::EdgeKey(true, on(a.P.u, x0, ru) ? i : i + 1, j);
      ta = a.P.v;
      tb = b.P.v;
    }
    else if ((on(a.P.v, y0, rv) && on(b.P.v, y0, rv)) || (on(a.P.v, y1, rv) && on(b.P.v, y1, rv)))
    {
      edge = TracedLoops::EdgeKey(false, on(a.P.v, y0, rv) ? j : j + 1, i);
      ta = a.P.u;
      tb = b.P.u;
    }
    if (edge < 0 || ta == tb)
    {
      continue;
    }
    // The edge's points strictly between a and b, in the direction of travel.
    const double lo = std::min(ta, tb), hi = std::max(ta, tb);
    auto first = std::lower_bound(points.begin(), points.end(), EdgePoint{ edge, lo, -1 });
    auto last = first;
    while (last != points.end() && last->Edge == edge && last->T < hi)
    {
      ++last;
    }
    const std::size_t before = out.size();
    for (auto it = first; it != last; ++it)
    {
      if (it->T > lo)
      {
        out.push_back({ it->Id, this->Point(it->Id) });
      }
    }
    if (ta > tb)
    {
      std::reverse(out.begin() + static_cast<std::ptrdiff_t>(before), out.end());
    }
  }
  ring.swap(out);
}

void CellClipper::Clip(
  int i, int j, std::size_t first, std::size_t last, bool cellInside, CellPolygons& polygons)
{
  polygons.Clear();
  const std::vector<Chain>& chains = this->Traced.Chains;
  const std::vector<std::int64_t>& ids = this->Traced.ChainPoints;
  const std::int64_t corner[4] = { this->Traced.Alias(this->Grid.NodeIndex(i, j)),
    this->Traced.Alias(this->Grid.NodeIndex(i + 1, j)),
    this->Traced.Alias(this->Grid.NodeIndex(i + 1, j + 1)),
    this->Traced.Alias(this->Grid.NodeIndex(i, j + 1)) };

  // Boundary events of the open chains, sorted counter-clockwise from the lower-left corner.
  this->Events.clear();
  std::vector<Ring> closedCcw;
  std::vector<Ring> closedCw;
  auto ringOf = [this, &ids](std::size_t begin, std::size_t end, Ring& ring)
  {
    for (std::size_t k = begin; k < end; ++k)
    {
      ring.push_back({ ids[k], this->Point(ids[k]) });
    }
  };
  for (std::size_t c = first; c < last; ++c)
  {
    const Chain& chain = chains[c];
    if (chain.Closed)
    {
      Ring ring;
      ringOf(chain.Begin, chain.End, ring);
      std::vector<Vec2> coords;
      coords.reserve(ring.size());
      for (const RingVertex& v : ring)
      {
        coords.push_back(v.P);
      }
      (SignedArea(coords) > 0.0 ? closedCcw : closedCw).push_back(std::move(ring));
      continue;
    }
    this->Events.push_back(
      this->MakeEvent(i, j, ids[chain.Begin], chain.EntryLine, chain.EntryShift, true, c));
    this->Events.push_back(
      this->MakeEvent(i, j, ids[chain.End - 1], chain.ExitLine, chain.ExitShift, false, c));
  }

  if (this->Events.empty())
  {
    if (cellInside)
    {
      polygons.Outers.push_back(
        { { corner[0], this->Point(corner[0]) }, { corner[1], this->Point(corner[1]) },
          { corner[2], this->Point(corner[2]) }, { corner[3], this->Point(corner[3]) } });
    }
  }
  else
  {
    std::sort(this->Events.begin(), this->Events.end(),
      [](const BoundaryEvent& a, const BoundaryEvent& b)
      {
        if (a.Side != b.Side)
          return a.Side < b.Side;
        if (a.Key != b.Key)
          return a.Key < b.Key;
        if (a.Key2 != b.Key2)
          return a.Key2 < b.Key2;
        // Exactly coinciding crossings (overlapping loop pieces): exit first, so that
        // the walk does not wrap around the cell.
        return !a.Entry && b.Entry;
      });
    // Walk: after a chain's exit, follow the cell boundary counter-clockwise (the region is
    // on the left, so that stretch is inside) to the next entry, taking the corners passed.
    const std::size_t ne = this->Events.size();
    std::vector<std::size_t> exitPos(last - first, 0);
    for (std::size_t e = 0; e < ne; ++e)
    {
      if (!this->Events[e].Entry)
      {
        exitPos[this->Events[e].ChainIndex - first] = e;
      }
    }
    this->Used.assign(last - first, 0);
    for (std::size_t c = first; c < last; ++c)
    {
      if (chains[c].Closed || this->Used[c - first])
      {
        continue;
      }
      Ring ring;
      std::size_t cur = c;
      // Bounded by the number of chains: inconsistent input cannot make this loop forever.
      for (std::size_t guard = 0; guard <= last - first; ++guard)
      {
        this->Used[cur - first] = 1;
        const Chain& chain = chains[cur];
        ringOf(chain.Begin, chain.End, ring);
        const std::size_t ex = exitPos[cur - first];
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
          ring.push_back({ node, this->Point(node) });
        }
        cur = in.ChainIndex;
        if (this->Used[cur - first])
        {
          break;
        }
      }
      polygons.Outers.push_back(std::move(ring));
    }
  }

  for (auto& ring : closedCcw)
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
  polygons.Holes.assign(polygons.Outers.size(), {});
  if (closedCw.empty())
  {
    return;
  }
  // Each hole goes to the smallest outer boundary that contains it.
  std::vector<std::vector<Vec2>> outerCoords(polygons.Outers.size());
  std::vector<double> outerArea(polygons.Outers.size());
  for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
  {
    for (const RingVertex& v : polygons.Outers[o])
    {
      outerCoords[o].push_back(v.P);
    }
    outerArea[o] = SignedArea(outerCoords[o]);
  }
  for (auto& hole : closedCw)
  {
    std::size_t best = polygons.Outers.size();
    for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
    {
      // Probe with a hole vertex that is not on this outer boundary (a touching hole shares
      // some); failing that, the midpoint of the hole's first edge.
      Vec2 probe{ 0.5 * (hole[0].P.u + hole[1 % hole.size()].P.u),
        0.5 * (hole[0].P.v + hole[1 % hole.size()].P.v) };
      for (const RingVertex& hv : hole)
      {
        if (std::find_if(polygons.Outers[o].begin(), polygons.Outers[o].end(),
              [&hv](const RingVertex& ov) { return ov.P == hv.P; }) == polygons.Outers[o].end())
        {
          probe = hv.P;
          break;
        }
      }
      if (PointInPolygon(probe, outerCoords[o]) &&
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

namespace lattice
{

namespace
{
// Whether two segments cross or touch other than at a shared end point.
bool SegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  if (a == c || a == d || b == c || b == d)
  {
    return false;
  }
  const double d1 = Orient(c, d, a), d2 = Orient(c, d, b);
  const double d3 = Orient(a, b, c), d4 = Orient(a, b, d);
  return ((d1 >= 0.0) != (d2 >= 0.0) || d1 == 0.0 || d2 == 0.0) &&
    ((d3 >= 0.0) != (d4 >= 0.0) || d3 == 0.0 || d4 == 0.0) &&
    !(d1 == 0.0 && d2 == 0.0 && d3 == 0.0 && d4 == 0.0 &&
      (std::max(a.u, b.u) < std::min(c.u, d.u) || std::max(c.u, d.u) < std::min(a.u, b.u) ||
        std::max(a.v, b.v) < std::min(c.v, d.v) || std::max(c.v, d.v) < std::min(a.v, b.v)));
}
}

bool CellClipper::CellStaysSimple(int i, int j, double& area)
{
  area = 0.0;
  const std::int64_t cell = this->Grid.CellIndex(i, j);
  const auto byCell = [](const Chain& c, std::int64_t v) { return c.Cell < v; };
  const std::vector<Chain>& chains = this->Traced.Chains;
  const std::size_t first = static_cast<std::size_t>(
    std::lower_bound(chains.begin(), chains.end(), cell, byCell) - chains.begin());
  std::size_t last = first;
  while (last < chains.size() && chains[last].Cell == cell)
  {
    ++last;
  }
  // A cell no loop passes through is inside or outside as a whole, like its lower left node
  // (the parity of the crossings left of it on its line); an outside one stays empty.
  bool inside = true;
  if (first == last)
  {
    const auto& crossings = this->Traced.HorizontalCrossings;
    const auto lo = std::lower_bound(crossings.begin(), crossings.end(), std::make_pair(j, -1));
    const auto hi = std::lower_bound(crossings.begin(), crossings.end(), std::make_pair(j, i));
    inside = (hi - lo) % 2 == 1;
    if (!inside)
      return true;
  }
  CellPolygons polygons;
  this->Clip(i, j, first, last, inside, polygons);
  // All rings of the cell, after dropping repeated points: no two edges may meet except at
  // shared end points, and outer rings keep a positive area.
  std::vector<std::pair<Vec2, Vec2>> edges;
  for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
  {
    std::vector<const Ring*> rings = { &polygons.Outers[o] };
    for (const Ring& h : polygons.Holes[o])
      rings.push_back(&h);
    double twice = 0.0;
    for (std::size_t k = 0; k < polygons.Outers[o].size(); ++k)
    {
      const Vec2& p = polygons.Outers[o][k].P;
      const Vec2& q = polygons.Outers[o][(k + 1) % polygons.Outers[o].size()].P;
      twice += p.u * q.v - q.u * p.v;
    }
    if (twice < 0.0)
    {
      return false;
    }
    area += 0.5 * twice;
    for (const Ring& h : polygons.Holes[o])
    {
      for (std::size_t k = 0; k < h.size(); ++k)
      {
        const Vec2& p = h[k].P;
        const Vec2& q = h[(k + 1) % h.size()].P;
        area += 0.5 * (p.u * q.v - q.u * p.v);
      }
    }
    for (const Ring* ring : rings)
      for (std::size_t k = 0; k < ring->size(); ++k)
      {
        const Vec2& p = (*ring)[k].P;
        const Vec2& q = (*ring)[(k + 1) % ring->size()].P;
        if (p != q)
          edges.emplace_back(p, q);
      }
  }
  for (std::size_t x = 0; x < edges.size(); ++x)
    for (std::size_t y = x + 1; y < edges.size(); ++y)
      if (SegmentsMeet(edges[x].first, edges[x].second, edges[y].first, edges[y].second))
        return false;
  return true;
}

void CellClipper::SnapNodes(double fraction, TracedLoops& traced)
{
  traced.NodeAlias.clear();
  if (!(fraction > 0.0) || traced.EdgePoints.empty())
  {
    return;
  }
  const Lattice& grid = this->Grid;
  std::vector<std::int64_t> onLoop;
  for (std::int64_t id : traced.ChainPoints)
  {
    if (id < grid.NumberOfNodes())
    {
      onLoop.push_back(id);
    }
  }
  std::sort(onLoop.begin(), onLoop.end());
  struct Candidate
  {
    std::int64_t Node;
    double Distance;
    std::int64_t Id;
    bool operator<(const Candidate& o) const
    {
      return Node != o.Node ? Node < o.Node
                            : (Distance != o.Distance ? Distance < o.Distance : Id < o.Id);
    }
  };
  std::vector<Candidate> candidates;
  for (const EdgePoint& e : traced.EdgePoints)
  {
    const bool vertical = (e.Edge & 1) == 0;
    const std::int64_t packed = e.Edge >> 1;
    const int line = static_cast<int>(packed >> 32);
    const int index = static_cast<int>(static_cast<std::uint32_t>(packed & 0xffffffff));
    const double lo = vertical ? grid.V(index) : grid.U(index);
    const double hi = vertical ? grid.V(index + 1) : grid.U(index + 1);
    const double toLo = e.T - lo, toHi = hi - e.T;
    if (!(std::min(toLo, toHi) < fraction * (hi - lo)))
    {
      continue;
    }
    const int end = toLo <= toHi ? index : index + 1;
    candidates.push_back({ vertical ? grid.NodeIndex(line, end) : grid.NodeIndex(end, line),
      std::min(toLo, toHi), e.Id });
  }
  std::sort(candidates.begin(), candidates.end());
  const int stride = grid.NU() + 1;
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    const Candidate& c = candidates[k];
    if ((k > 0 && candidates[k - 1].Node == c.Node) ||
      std::binary_search(onLoop.begin(), onLoop.end(), c.Node))
    {
      continue;
    }
    // Try the move; keep it only if the four cells around the node stay simple and cover the
    // same area together (a corner moved across a trim would cover some of it twice).
    const int ni = static_cast<int>(c.Node % stride);
    const int nj = static_cast<int>(c.Node / stride);
    auto fourCells = [&](double& total)
    {
      total = 0.0;
      for (int cj = nj - 1; cj <= nj; ++cj)
        for (int ci = ni - 1; ci <= ni; ++ci)
          if (ci >= 0 && cj >= 0 && ci < grid.NU() && cj < grid.NV())
          {
            double a = 0.0;
            if (!this->CellStaysSimple(ci, cj, a))
              return false;
            total += a;
          }
      return true;
    };
    double before = 0.0, after = 0.0;
    const bool wasSimple = fourCells(before);
    auto at = std::lower_bound(traced.NodeAlias.begin(), traced.NodeAlias.end(),
      std::pair<std::int64_t, std::int64_t>(c.Node, -1));
    at = traced.NodeAlias.insert(at, { c.Node, c.Id });
    const double cellArea = (grid.CellWidth() * grid.CellHeight());
    const bool simple =
      wasSimple && fourCells(after) && std::abs(after - before) <= 1e-9 * cellArea;
    if (!simple)
    {
      traced.NodeAlias.erase(at);
      continue;
    }
    for (int cj = nj - 1; cj <= nj; ++cj)
      for (int ci = ni - 1; ci <= ni; ++ci)
        if (ci >= 0 && cj >= 0 && ci < grid.NU() && cj < grid.NV())
          traced.CellsWithEdgePoints.push_back(grid.CellIndex(ci, cj));
  }
  std::sort(traced.CellsWithEdgePoints.begin(), traced.CellsWithEdgePoints.end());
  traced.CellsWithEdgePoints.erase(
    std::unique(traced.CellsWithEdgePoints.begin(), traced.CellsWithEdgePoints.end()),
    traced.CellsWithEdgePoints.end());
}

} // namespace lattice
