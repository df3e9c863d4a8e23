#include "LoopTracer.h"

#include "Predicates.h"
#include "Tolerances.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace lattice
{

namespace
{

// Coordinate where segment (a, b) meets line u = x (resp. v = y), interpolated from the
// smaller end point (PointLess) so that a segment shared by two loops, traversed in opposite
// directions, gives the same point. An end point on the line is the crossing itself, exactly.
double CrossVertical(const Vec2& a, const Vec2& b, double x)
{
  if (x == a.u)
    return a.v;
  if (x == b.u)
    return b.v;
  const bool swap = PointLess(b, a);
  const Vec2& p = swap ? b : a;
  const Vec2& q = swap ? a : b;
  return p.v + (x - p.u) * ((q.v - p.v) / (q.u - p.u));
}
double CrossHorizontal(const Vec2& a, const Vec2& b, double y)
{
  if (y == a.v)
    return a.u;
  if (y == b.v)
    return b.u;
  const bool swap = PointLess(b, a);
  const Vec2& p = swap ? b : a;
  const Vec2& q = swap ? a : b;
  return p.u + (y - p.v) * ((q.u - p.u) / (q.v - p.v));
}

double Clamp(double x, double lo, double hi)
{
  return x < lo ? lo : (x > hi ? hi : x);
}

// A loop/lattice-line crossing of one segment, before it becomes a point.
struct Crossing
{
  double T; // position along the segment, 0..1
  bool Vertical;
  int Line;
};

// One traced point of a loop: its id, the cell of the loop piece that follows it, and for
// crossings the lattice line crossed (-1 for loop vertices) and its shift (see Chain).
struct TracePoint
{
  std::int64_t Id;
  std::int64_t Cell;
  std::int32_t Line;
  double Shift;
};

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

template<typename T>
void SortUnique(std::vector<T>& v)
{
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

} // namespace

// Builds a TracedLoops loop by loop: vertex ids, then each segment's crossings in order along
// it, then the cyclic trace split into chains at the crossings; finally chains grouped by cell
// and the per-row and per-line indexes.
class LoopTracer
{
public:
  explicit LoopTracer(const Lattice& grid)
    : Grid(grid)
    , Traced(grid)
    , RoundU(tolerance::LatticeRounding(grid.CellWidth(), grid.GetDomain().u0, grid.GetDomain().u1))
    , RoundV(
        tolerance::LatticeRounding(grid.CellHeight(), grid.GetDomain().v0, grid.GetDomain().v1))
  {
  }

  void Trace(const Loop& loop)
  {
    this->AssignVertexIds(loop.Points);
    this->Points.clear();
    const std::size_t n = loop.Points.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      this->TraceSegment(loop.Points, k);
    }
    this->SplitIntoChains();
  }

  TracedLoops Finish();

private:
  // Column and row by the tie rule, a coordinate within rounding of a lattice line counting as
  // on it (so a vertex 1e-17 below a line is above it, like a vertex exactly on it).
  int ColumnOf(double u) const
  {
    int c = this->Grid.Column(u);
    if (c + 1 < this->Grid.NU() && c + 1 >= 0 && u < this->Grid.U(c + 1) &&
      this->Grid.U(c + 1) - u <= this->RoundU)
      ++c;
    return c;
  }
  int RowOf(double v) const
  {
    int r = this->Grid.Row(v);
    if (r + 1 < this->Grid.NV() && r + 1 >= 0 && v < this->Grid.V(r + 1) &&
      this->Grid.V(r + 1) - v <= this->RoundV)
      ++r;
    return r;
  }

  // The id of the lattice node at p (to rounding), or -1; (c, r) is a cell whose closure
  // holds p.
  std::int64_t NodeAt(const Vec2& p, int c, int r) const
  {
    for (int ni = c; ni <= c + 1; ++ni)
      for (int nj = r; nj <= r + 1; ++nj)
        if (ni >= 0 && nj >= 0 && ni <= this->Grid.NU() && nj <= this->Grid.NV() &&
          std::abs(this->Grid.U(ni) - p.u) <= this->RoundU &&
          std::abs(this->Grid.V(nj) - p.v) <= this->RoundV)
          return this->Grid.NodeIndex(ni, nj);
    return -1;
  }

  bool Near(const Vec2& q, const Vec2& w) const
  {
    return std::abs(q.u - w.u) <= this->RoundU && std::abs(q.v - w.v) <= this->RoundV;
  }

  std::int64_t NewPoint(const Vec2& p)
  {
    this->Traced.ExtraPoints.push_back(p);
    return this->Grid.NumberOfNodes() + static_cast<std::int64_t>(this->Traced.ExtraPoints.size()) -
      1;
  }

  void RegisterEdgePoint(bool vertical, int line, int index, double t, std::int64_t id);
  void AssignVertexIds(const std::vector<Vec2>& pts);
  void TraceSegment(const std::vector<Vec2>& pts, std::size_t k);
  // The crossings of segment (a, b), from cell (c, r) to cell (cb, rb), in order along it.
  void SortCrossings(const Vec2& a, const Vec2& b, int c, int r, int cb, int rb);
  // Where crossing x of segment (a, b) is, walking from cell (c, r).
  Vec2 CrossingPoint(const Crossing& x, const Vec2& a, const Vec2& b, int c, int r) const;
  void SplitIntoChains();

  const Lattice& Grid;
  TracedLoops Traced;
  const double RoundU;
  const double RoundV;
  std::map<std::pair<double, double>, std::int64_t> VertexAt; // over all loops
  std::vector<std::int64_t> VertexIds;                        // of the current loop
  std::vector<TracePoint> Points;                             // of the current loop
  std::vector<Crossing> Crossings;                            // of the current segment
  std::vector<PendingChain> Pending;
  std::vector<std::pair<int, int>> HorizontalCrossings; // (line, column)
};

void LoopTracer::RegisterEdgePoint(bool vertical, int line, int index, double t, std::int64_t id)
{
  const Lattice& grid = this->Grid;
  if (line < 0 || index < 0 ||
    (vertical ? line > grid.NU() || index >= grid.NV() : line > grid.NV() || index >= grid.NU()))
  {
    return;
  }
  this->Traced.EdgePoints.push_back({ EdgeKey(vertical, line, index), t, id });
  std::vector<std::int64_t>& cells = this->Traced.CellsWithEdgePoints;
  if (vertical)
  {
    for (int c = line - 1; c <= line; ++c)
      if (c >= 0 && c < grid.NU())
        cells.push_back(grid.CellIndex(c, index));
  }
  else
  {
    for (int r = line - 1; r <= line; ++r)
      if (r >= 0 && r < grid.NV())
        cells.push_back(grid.CellIndex(index, r));
  }
}

void LoopTracer::AssignVertexIds(const std::vector<Vec2>& pts)
{
  const Lattice& grid = this->Grid;
  this->VertexIds.resize(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k)
  {
    const int c = this->ColumnOf(pts[k].u);
    const int r = this->RowOf(pts[k].v);
    const std::int64_t node = this->NodeAt(pts[k], c, r);
    // Loops touching each other or themselves share their coinciding vertices.
    auto known = this->VertexAt.find({ pts[k].u, pts[k].v });
    if (known != this->VertexAt.end())
    {
      this->VertexIds[k] = known->second;
      continue;
    }
    this->VertexIds[k] = node >= 0 ? node : this->NewPoint(pts[k]);
    this->VertexAt.emplace(std::make_pair(pts[k].u, pts[k].v), this->VertexIds[k]);
    // A vertex on a lattice line (tie rule: it is on the left/bottom edge of its cell).
    if (node < 0 && c >= 0 && c <= grid.NU() &&
      std::abs(grid.U(std::min(c, grid.NU())) - pts[k].u) <= this->RoundU)
    {
      this->RegisterEdgePoint(true, c, r, pts[k].v, this->VertexIds[k]);
    }
    if (node < 0 && r >= 0 && r <= grid.NV() &&
      std::abs(grid.V(std::min(r, grid.NV())) - pts[k].v) <= this->RoundV)
    {
      this->RegisterEdgePoint(false, r, c, pts[k].u, this->VertexIds[k]);
    }
  }
}

void LoopTracer::SortCrossings(const Vec2& a, const Vec2& b, int c, int r, int cb, int rb)
{
  const Lattice& grid = this->Grid;
  this->Crossings.clear();
  const double du = b.u - a.u;
  const double dv = b.v - a.v;
  // Line k separates column k-1 from column k.
  for (int line = std::min(c, cb) + 1; line <= std::max(c, cb); ++line)
    this->Crossings.push_back({ (grid.U(line) - a.u) / du, true, line });
  for (int line = std::min(r, rb) + 1; line <= std::max(r, rb); ++line)
    this->Crossings.push_back({ (grid.V(line) - a.v) / dv, false, line });
  // Order along the segment. A vertical and a horizontal crossing at the same place (the
  // segment passes through a node) are ordered as if every line were shifted towards -u/-v,
  // the u-shift dominating: the vertical line comes first iff du > 0.
  std::sort(this->Crossings.begin(), this->Crossings.end(),
    [du](const Crossing& x, const Crossing& y)
    {
      if (x.T != y.T)
        return x.T < y.T;
      if (x.Vertical != y.Vertical)
        return x.Vertical == (du > 0.0);
      return false;
    });
}

Vec2 LoopTracer::CrossingPoint(const Crossing& x, const Vec2& a, const Vec2& b, int c, int r) const
{
  const Lattice& grid = this->Grid;
  // Clamped to the edge the walk is on, so the point lies on the cell boundary the topology
  // says it does. A crossing within rounding of a lattice node is that node: the segment
  // passes through it, and the vertical and horizontal crossings there must be one point.
  if (x.Vertical)
  {
    Vec2 p{ grid.U(x.Line), Clamp(CrossVertical(a, b, grid.U(x.Line)), grid.V(r), grid.V(r + 1)) };
    if (std::abs(p.v - grid.V(r)) <= this->RoundV)
      p.v = grid.V(r);
    else if (std::abs(p.v - grid.V(r + 1)) <= this->RoundV)
      p.v = grid.V(r + 1);
    return p;
  }
  Vec2 p{ Clamp(CrossHorizontal(a, b, grid.V(x.Line)), grid.U(c), grid.U(c + 1)), grid.V(x.Line) };
  if (std::abs(p.u - grid.U(c)) <= this->RoundU)
    p.u = grid.U(c);
  else if (std::abs(p.u - grid.U(c + 1)) <= this->RoundU)
    p.u = grid.U(c + 1);
  return p;
}

void LoopTracer::TraceSegment(const std::vector<Vec2>& pts, std::size_t k)
{
  const Lattice& grid = this->Grid;
  const std::size_t n = pts.size();
  const Vec2& a = pts[k];
  const Vec2& b = pts[(k + 1) % n];
  int c = this->ColumnOf(a.u);
  int r = this->RowOf(a.v);
  this->Points.push_back({ this->VertexIds[k], grid.CellIndex(c, r), -1, 0.0 });
  this->SortCrossings(a, b, c, r, this->ColumnOf(b.u), this->RowOf(b.v));
  const double du = b.u - a.u;
  const double dv = b.v - a.v;
  for (const Crossing& x : this->Crossings)
  {
    // (c, r) is the cell before the crossing, then the cell after it.
    const Vec2 p = this->CrossingPoint(x, a, b, c, r);
    const int rowBefore = r;
    const int columnBefore = c;
    std::int32_t line;
    double shift;
    if (x.Vertical)
    {
      c = du > 0.0 ? x.Line : x.Line - 1;
      line = 2 * x.Line;
      shift = -dv / du;
    }
    else
    {
      r = dv > 0.0 ? x.Line : x.Line - 1;
      line = 2 * x.Line + 1;
      shift = -du / dv;
      this->HorizontalCrossings.emplace_back(x.Line, c);
    }
    // A crossing within rounding of a segment end is that end (a loop vertex lying 1e-17 off
    // a lattice line would otherwise leave a needle triangle next to it). The end is a point
    // of the trim, so the trim does not change.
    std::int64_t id;
    if (p == a || this->Near(p, a))
      id = this->VertexIds[k];
    else if (p == b || this->Near(p, b))
      id = this->VertexIds[(k + 1) % n];
    else
    {
      const std::int64_t node =
        this->NodeAt(p, std::min(c, grid.NU() - 1), std::min(r, grid.NV() - 1));
      id = node >= 0 ? node : this->NewPoint(p);
    }
    if (!(id < grid.NumberOfNodes())) // not a node
    {
      if (x.Vertical)
        this->RegisterEdgePoint(true, x.Line, rowBefore, p.v, id);
      else
        this->RegisterEdgePoint(false, x.Line, columnBefore, p.u, id);
    }
    this->Points.push_back({ id, grid.CellIndex(c, r), line, shift });
  }
}

void LoopTracer::SplitIntoChains()
{
  const std::vector<TracePoint>& trace = this->Points;
  std::size_t first = 0;
  while (first < trace.size() && trace[first].Line < 0)
    ++first;
  if (first == trace.size())
  {
    PendingChain chain{ trace.front().Cell, {}, true, -1, -1, 0.0, 0.0 };
    for (const TracePoint& t : trace)
      chain.Ids.push_back(t.Id);
    this->Pending.push_back(std::move(chain));
    return;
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
      this->Pending.push_back(std::move(chain));
      chain = PendingChain{ t.Cell, { t.Id }, false, t.Line, -1, t.Shift, 0.0 };
    }
  }
}

TracedLoops LoopTracer::Finish()
{
  TracedLoops& traced = this->Traced;
  const Lattice& grid = this->Grid;
  // Group the chains by cell; stable, so chains keep their loop order within a cell.
  std::vector<std::size_t> order(this->Pending.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = k;
  std::stable_sort(order.begin(), order.end(),
    [this](std::size_t x, std::size_t y) { return this->Pending[x].Cell < this->Pending[y].Cell; });
  traced.Chains.reserve(this->Pending.size());
  for (std::size_t k : order)
  {
    const PendingChain& p = this->Pending[k];
    Chain chain;
    chain.Cell = p.Cell;
    chain.Closed = p.Closed;
    chain.EntryLine = p.EntryLine;
    chain.ExitLine = p.ExitLine;
    chain.EntryShift = p.EntryShift;
    chain.ExitShift = p.ExitShift;
    chain.Begin = traced.ChainPoints.size();
    traced.ChainPoints.insert(traced.ChainPoints.end(), p.Ids.begin(), p.Ids.end());
    chain.End = traced.ChainPoints.size();
    traced.Chains.push_back(chain);
  }
  traced.RowChainOffsets.resize(static_cast<std::size_t>(grid.NV()) + 1);
  for (int j = 0; j <= grid.NV(); ++j)
  {
    const std::int64_t rowStart = grid.CellIndex(0, j);
    traced.RowChainOffsets[static_cast<std::size_t>(j)] = static_cast<std::size_t>(
      std::lower_bound(traced.Chains.begin(), traced.Chains.end(), rowStart,
        [](const Chain& c, std::int64_t cell) { return c.Cell < cell; }) -
      traced.Chains.begin());
  }

  std::sort(this->HorizontalCrossings.begin(), this->HorizontalCrossings.end());
  traced.LineCrossingOffsets.assign(static_cast<std::size_t>(grid.NV()) + 2, 0);
  traced.Crossings.reserve(this->HorizontalCrossings.size());
  for (const auto& crossing : this->HorizontalCrossings)
  {
    traced.Crossings.push_back(crossing.second);
    ++traced.LineCrossingOffsets[static_cast<std::size_t>(crossing.first) + 1];
  }
  for (std::size_t line = 1; line < traced.LineCrossingOffsets.size(); ++line)
    traced.LineCrossingOffsets[line] += traced.LineCrossingOffsets[line - 1];

  std::sort(traced.EdgePoints.begin(), traced.EdgePoints.end());
  traced.EdgePoints.erase(
    std::unique(traced.EdgePoints.begin(), traced.EdgePoints.end(),
      [](const EdgePoint& a, const EdgePoint& b) { return a.Edge == b.Edge && a.Id == b.Id; }),
    traced.EdgePoints.end());
  SortUnique(traced.CellsWithEdgePoints);
  return std::move(this->Traced);
}

TracedLoops::TracedLoops(const Lattice& lattice)
  : Lat(&lattice)
{
}

Vec2 TracedLoops::Point(std::int64_t id) const
{
  const std::int64_t nodes = this->Lat->NumberOfNodes();
  if (id >= nodes)
  {
    return this->ExtraPoints[static_cast<std::size_t>(id - nodes)];
  }
  const int stride = this->Lat->NU() + 1;
  return this->Lat->Node(static_cast<int>(id % stride), static_cast<int>(id / stride));
}

std::int64_t TracedLoops::NumberOfIds() const
{
  return this->Lat->NumberOfNodes() + static_cast<std::int64_t>(this->ExtraPoints.size());
}

Span<const Chain> TracedLoops::ChainsInRow(int j) const
{
  if (this->RowChainOffsets.empty() || j < 0 || j >= this->Lat->NV())
    return {};
  const std::size_t begin = this->RowChainOffsets[static_cast<std::size_t>(j)];
  const std::size_t end = this->RowChainOffsets[static_cast<std::size_t>(j) + 1];
  return { this->Chains.data() + begin, end - begin };
}

Span<const Chain> TracedLoops::ChainsInCell(std::int64_t cell) const
{
  const Span<const Chain> row = this->ChainsInRow(static_cast<int>(cell / this->Lat->NU()));
  const Chain* first = std::lower_bound(
    row.begin(), row.end(), cell, [](const Chain& c, std::int64_t v) { return c.Cell < v; });
  const Chain* last = first;
  while (last != row.end() && last->Cell == cell)
    ++last;
  return { first, static_cast<std::size_t>(last - first) };
}

Span<const std::int64_t> TracedLoops::PointsOf(const Chain& chain) const
{
  return { this->ChainPoints.data() + chain.Begin, chain.End - chain.Begin };
}

Span<const int> TracedLoops::CrossingColumns(int j) const
{
  if (j < 0 || static_cast<std::size_t>(j) + 1 >= this->LineCrossingOffsets.size())
    return {};
  const std::size_t begin = this->LineCrossingOffsets[static_cast<std::size_t>(j)];
  const std::size_t end = this->LineCrossingOffsets[static_cast<std::size_t>(j) + 1];
  return { this->Crossings.data() + begin, end - begin };
}

bool TracedLoops::NodeInside(int i, int j) const
{
  const Span<const int> columns = this->CrossingColumns(j);
  return (std::lower_bound(columns.begin(), columns.end(), i) - columns.begin()) % 2 == 1;
}

Span<const EdgePoint> TracedLoops::PointsOnEdge(std::int64_t edgeKey) const
{
  auto byEdge = [](const EdgePoint& p, std::int64_t key) { return p.Edge < key; };
  const EdgePoint* first = std::lower_bound(
    this->EdgePoints.data(), this->EdgePoints.data() + this->EdgePoints.size(), edgeKey, byEdge);
  const EdgePoint* last = first;
  const EdgePoint* end = this->EdgePoints.data() + this->EdgePoints.size();
  while (last != end && last->Edge == edgeKey)
    ++last;
  return { first, static_cast<std::size_t>(last - first) };
}

void SnapToLatticeLines(const Lattice& grid, std::vector<Loop>& loops)
{
  const Domain& dom = grid.GetDomain();
  const double roundU = tolerance::LatticeRounding(grid.CellWidth(), dom.u0, dom.u1);
  const double roundV = tolerance::LatticeRounding(grid.CellHeight(), dom.v0, dom.v1);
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

TracedLoops TraceLoops(const Lattice& lattice, Span<const Loop> loops)
{
  LoopTracer tracer(lattice);
  for (const Loop& loop : loops)
  {
    tracer.Trace(loop);
  }
  return tracer.Finish();
}

} // namespace lattice
