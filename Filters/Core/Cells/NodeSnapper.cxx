#include "NodeSnapper.h"

#include "CellClipper.h"
#include "Predicates.h"
#include "Tolerances.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace lattice
{

std::int64_t NodeAliases::Of(std::int64_t node) const
{
  if (this->Moves.empty())
  {
    return node;
  }
  auto it = std::lower_bound(
    this->Moves.begin(), this->Moves.end(), std::pair<std::int64_t, std::int64_t>(node, -1));
  return it != this->Moves.end() && it->first == node ? it->second : node;
}

bool NodeAliases::MovedCorner(std::int64_t cell) const
{
  return std::binary_search(
    this->CellsWithMovedCorners.begin(), this->CellsWithMovedCorners.end(), cell);
}

void NodeAliases::Move(std::int64_t node, std::int64_t to)
{
  auto at = std::lower_bound(
    this->Moves.begin(), this->Moves.end(), std::pair<std::int64_t, std::int64_t>(node, -1));
  this->Moves.insert(at, { node, to });
}

void NodeAliases::Undo(std::int64_t node)
{
  auto at = std::lower_bound(
    this->Moves.begin(), this->Moves.end(), std::pair<std::int64_t, std::int64_t>(node, -1));
  if (at != this->Moves.end() && at->first == node)
  {
    this->Moves.erase(at);
  }
}

void NodeAliases::MarkCellsAround(const Lattice& grid, int i, int j)
{
  for (int cj = j - 1; cj <= j; ++cj)
    for (int ci = i - 1; ci <= i; ++ci)
      if (ci >= 0 && cj >= 0 && ci < grid.NU() && cj < grid.NV())
        this->CellsWithMovedCorners.push_back(grid.CellIndex(ci, cj));
}

void NodeAliases::FinishCells()
{
  std::vector<std::int64_t>& cells = this->CellsWithMovedCorners;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

namespace
{

// A lattice node and the trim point on one of its edges it might move to.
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

// Every (node, edge point) pair closer than `fraction` of the edge, nearest first per node.
std::vector<Candidate> Candidates(const TracedLoops& traced, double fraction)
{
  const Lattice& grid = traced.Grid();
  std::vector<Candidate> candidates;
  for (const EdgePoint& e : traced.AllEdgePoints())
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
  return candidates;
}

// What CellStaysSimple found for a cell (cached per cell between the moves of its corners).
struct CellState
{
  bool Simple = true;
  double Area = 0.0;
  std::vector<std::int64_t> Points; // loop points held by rings with area
};

// Buffers kept between CellStaysSimple calls.
struct SimpleScratch
{
  CellPolygons Polygons;
  std::vector<std::pair<Vec2, Vec2>> Edges;
};

// Whether the polygons of cell (i, j), clipped with the current node moves, are simple (no two
// edges meet except at shared end points) with outer rings of positive area; `area` is their
// area. A cell no loop passes through is inside or outside as a whole, like its lower left
// node; an outside one stays empty.
bool CellStaysSimple(const TracedLoops& traced, CellClipper& clipper, int i, int j, double& area,
  std::vector<std::int64_t>& loopPoints, SimpleScratch& scratch)
{
  area = 0.0;
  const Span<const Chain> chains = traced.ChainsInCell(traced.Grid().CellIndex(i, j));
  const bool inside = !chains.empty() || traced.NodeInside(i, j);
  if (!inside)
  {
    return true;
  }
  CellPolygons& polygons = scratch.Polygons;
  clipper.Clip(i, j, chains, inside, polygons);
  std::vector<std::pair<Vec2, Vec2>>& edges = scratch.Edges;
  edges.clear();
  const std::int64_t nodes = traced.Grid().NumberOfNodes();
  auto addEdges = [&edges, &loopPoints, nodes](const Ring& ring, bool holdsArea)
  {
    for (std::size_t k = 0; k < ring.size(); ++k)
    {
      if (holdsArea && ring[k].Id >= nodes)
        loopPoints.push_back(ring[k].Id);
      const Vec2& p = ring[k].P;
      const Vec2& q = ring[(k + 1) % ring.size()].P;
      if (p != q)
        edges.emplace_back(p, q);
    }
  };
  for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
  {
    const double outerArea = SignedArea(polygons.Outers[o]);
    if (outerArea < 0.0)
    {
      return false;
    }
    // The loop points of rings with no area (a strip between a loop and its lattice line,
    // flattened by a move) get no triangle: they do not count as held.
    const bool holdsArea = outerArea > 0.0;
    area += outerArea;
    addEdges(polygons.Outers[o], holdsArea);
    for (const Ring& h : polygons.Holes[o])
    {
      area += SignedArea(h);
      addEdges(h, holdsArea);
    }
  }
  for (std::size_t x = 0; x < edges.size(); ++x)
  {
    const Vec2 &a = edges[x].first, &b = edges[x].second;
    const double u0 = std::min(a.u, b.u), u1 = std::max(a.u, b.u);
    const double v0 = std::min(a.v, b.v), v1 = std::max(a.v, b.v);
    for (std::size_t y = x + 1; y < edges.size(); ++y)
    {
      const Vec2 &c = edges[y].first, &d = edges[y].second;
      // Boxes apart: the segments cannot meet (SegmentsMeet is exact but costlier).
      if (std::max(c.u, d.u) < u0 || std::min(c.u, d.u) > u1 || std::max(c.v, d.v) < v0 ||
        std::min(c.v, d.v) > v1)
        continue;
      if (SegmentsMeet(a, b, c, d))
        return false;
    }
  }
  return true;
}

} // namespace

namespace
{
// A tried move's verdict, and when kept the states of the cells around the node after it.
struct Verdict
{
  bool Keep = false;
  int Cells = 0;
  std::int64_t CellIds[4];
  CellState After[4];
};

// Judges moving candidate c's node: kept only if the four cells around it stay simple and
// cover the same area together (a corner moved across a trim would cover some of it twice),
// and keep every loop point they held (a node moved onto a trim point next to a loop running
// along its lattice line would drop the loop's vertices between them from both cells). The
// move is tried in `aliases` (seen by `clipper`) and undone. States before come from `cache`
// (a cell's state with the moves so far: memoised, filled as cells are first seen) when given,
// else are evaluated afresh.
class MoveJudge
{
public:
  MoveJudge(const TracedLoops& traced, NodeAliases& aliases)
    : Traced(traced)
    , Aliases(aliases)
    , Clipper(traced, aliases) // sees the moves as they are tried
  {
  }

  void Judge(const Candidate& c, std::unordered_map<std::int64_t, CellState>* cache, Verdict& v)
  {
    const Lattice& grid = this->Traced.Grid();
    const int stride = grid.NU() + 1;
    const int ni = static_cast<int>(c.Node % stride);
    const int nj = static_cast<int>(c.Node / stride);
    v.Keep = false;
    v.Cells = 0;
    for (int cj = nj - 1; cj <= nj; ++cj)
      for (int ci = ni - 1; ci <= ni; ++ci)
        if (ci >= 0 && cj >= 0 && ci < grid.NU() && cj < grid.NV())
          v.CellIds[v.Cells++] = grid.CellIndex(ci, cj);
    bool wasSimple = true;
    double before = 0.0;
    this->PointsBefore.clear();
    for (int k4 = 0; k4 < v.Cells; ++k4)
    {
      const CellState* state = &this->Fresh;
      if (cache)
      {
        auto it = cache->find(v.CellIds[k4]);
        if (it == cache->end())
        {
          it = cache->emplace(v.CellIds[k4], CellState()).first;
          this->Evaluate(v.CellIds[k4], it->second);
        }
        state = &it->second;
      }
      else
      {
        this->Evaluate(v.CellIds[k4], this->Fresh);
      }
      wasSimple = wasSimple && state->Simple;
      before += state->Area;
      this->PointsBefore.insert(
        this->PointsBefore.end(), state->Points.begin(), state->Points.end());
    }
    if (!wasSimple)
      return;
    this->Aliases.Move(c.Node, c.Id);
    bool isSimple = true;
    double after = 0.0;
    this->PointsAfter.clear();
    for (int k4 = 0; k4 < v.Cells && isSimple; ++k4)
    {
      this->Evaluate(v.CellIds[k4], v.After[k4]);
      isSimple = v.After[k4].Simple;
      after += v.After[k4].Area;
      this->PointsAfter.insert(
        this->PointsAfter.end(), v.After[k4].Points.begin(), v.After[k4].Points.end());
    }
    this->Aliases.Undo(c.Node);
    SortUnique(this->PointsBefore);
    SortUnique(this->PointsAfter);
    const double cellArea = grid.CellWidth() * grid.CellHeight();
    v.Keep = isSimple && std::abs(after - before) <= tolerance::SnapAreaCheck * cellArea &&
      std::includes(this->PointsAfter.begin(), this->PointsAfter.end(), this->PointsBefore.begin(),
        this->PointsBefore.end());
  }

private:
  static void SortUnique(std::vector<std::int64_t>& points)
  {
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
  }
  void Evaluate(std::int64_t cell, CellState& state)
  {
    const int nu = this->Traced.Grid().NU();
    state.Points.clear();
    state.Simple = CellStaysSimple(this->Traced, this->Clipper, static_cast<int>(cell % nu),
      static_cast<int>(cell / nu), state.Area, state.Points, this->Scratch);
  }

  const TracedLoops& Traced;
  NodeAliases& Aliases;
  CellClipper Clipper;
  SimpleScratch Scratch;
  CellState Fresh;
  std::vector<std::int64_t> PointsBefore, PointsAfter;
};

// Whether a node sharing a cell with node (i, j) has moved.
bool NeighbourMoved(const NodeAliases& aliases, const Lattice& grid, int i, int j)
{
  for (int nj = std::max(0, j - 1); nj <= std::min(grid.NV(), j + 1); ++nj)
    for (int ni = std::max(0, i - 1); ni <= std::min(grid.NU(), i + 1); ++ni)
      if ((ni != i || nj != j) && aliases.Of(grid.NodeIndex(ni, nj)) != grid.NodeIndex(ni, nj))
        return true;
  return false;
}
} // namespace

NodeAliases SnapNodes(const TracedLoops& traced, double fraction, const ParallelFor& parallel)
{
  NodeAliases aliases;
  if (!(fraction > 0.0) || traced.AllEdgePoints().empty())
  {
    return aliases;
  }
  const Lattice& grid = traced.Grid();
  std::vector<std::int64_t> onLoop;
  for (std::int64_t id : traced.AllChainPoints())
  {
    if (id < grid.NumberOfNodes())
    {
      onLoop.push_back(id);
    }
  }
  std::sort(onLoop.begin(), onLoop.end());
  const std::vector<Candidate> candidates = Candidates(traced, fraction);
  // The moves tried: each node's nearest candidate, unless the node is a loop point.
  std::vector<const Candidate*> tried;
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    const Candidate& c = candidates[k];
    if ((k == 0 || candidates[k - 1].Node != c.Node) &&
      !std::binary_search(onLoop.begin(), onLoop.end(), c.Node))
      tried.push_back(&c);
  }
  // Moves are decided in node order, each seeing the moves kept before it. A move whose
  // neighbouring nodes (those sharing a cell with it) stay put sees none of them: it is judged
  // alone, all such judgements in parallel; the rest again in order, with the moves so far.
  std::vector<Verdict> alone(tried.size());
  RunParallel(parallel, tried.size(), 64,
    [&](std::size_t begin, std::size_t end)
    {
      NodeAliases none;
      MoveJudge judge(traced, none);
      for (std::size_t t = begin; t < end; ++t)
        judge.Judge(*tried[t], nullptr, alone[t]);
    });
  MoveJudge judge(traced, aliases);
  std::unordered_map<std::int64_t, CellState> cache; // cell -> its state with the moves so far
  Verdict again;
  const int stride = grid.NU() + 1;
  for (std::size_t t = 0; t < tried.size(); ++t)
  {
    const Candidate& c = *tried[t];
    const int ni = static_cast<int>(c.Node % stride);
    const int nj = static_cast<int>(c.Node / stride);
    Verdict* verdict = &alone[t];
    if (NeighbourMoved(aliases, grid, ni, nj))
    {
      judge.Judge(c, &cache, again);
      verdict = &again;
    }
    if (!verdict->Keep)
      continue;
    aliases.Move(c.Node, c.Id);
    // The cache holds each cell's state with the moves so far (memoised as cells are first
    // looked up; the cells a kept move changes are set here).
    for (int k4 = 0; k4 < verdict->Cells; ++k4)
      std::swap(cache[verdict->CellIds[k4]], verdict->After[k4]);
    aliases.MarkCellsAround(grid, ni, nj);
  }
  aliases.FinishCells();
  return aliases;
}

} // namespace lattice
