#include "CellSides.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lattice
{

Span<const EdgePoint> SidePoints::OnEdge(std::int64_t edgeKey) const
{
  auto lo = std::lower_bound(this->Points.begin(), this->Points.end(), edgeKey,
    [](const EdgePoint& e, std::int64_t key) { return e.Edge < key; });
  auto hi = std::upper_bound(lo, this->Points.end(), edgeKey,
    [](std::int64_t key, const EdgePoint& e) { return key < e.Edge; });
  return Span<const EdgePoint>(
    this->Points.data() + (lo - this->Points.begin()), static_cast<std::size_t>(hi - lo));
}

namespace
{

// The loop points of cell `cell` (chain points, crossings included).
void CellLoopPoints(const TracedLoops& traced, std::int64_t cell, std::vector<Vec2>& out)
{
  for (const Chain& chain : traced.ChainsInCell(cell))
    for (const std::int64_t id : traced.PointsOf(chain))
      out.push_back(traced.Point(id));
}

// Distance from the point at `t` of the edge along `vertical` line `x` to the nearest of
// `features` other than itself.
double FeatureDistance(bool vertical, double x, double t, const std::vector<Vec2>& features)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& q : features)
  {
    const double across = vertical ? q.u - x : q.v - x;
    const double along = (vertical ? q.v : q.u) - t;
    const double d2 = across * across + along * along;
    if (d2 > 0.0 && d2 < best)
      best = d2;
  }
  return std::sqrt(best);
}

// Bisects the piece [t0, t1] of an edge along `vertical` line `x` (ends at distances f0, f1
// from the nearest other loop point) while a point of `features` lies strictly inside its
// diametral circle, or the piece is longer than Grading times the nearer of those distances
// (so that the pieces grow gradually away from a small feature at an end), appending the cuts.
void Bisect(bool vertical, double x, double t0, double t1, double f0, double f1,
  const std::vector<Vec2>& features, int depth, std::vector<double>& cuts)
{
  constexpr double Grading = 3.0;
  if (depth <= 0)
    return;
  const double c = 0.5 * (t0 + t1);
  if (!(c > t0 && c < t1))
    return;
  bool encroached = t1 - t0 > Grading * std::min(f0, f1);
  const double r2 = 0.25 * (t1 - t0) * (t1 - t0);
  for (std::size_t k = 0; k < features.size() && !encroached; ++k)
  {
    const Vec2& q = features[k];
    const double across = vertical ? q.u - x : q.v - x;
    const double along = (vertical ? q.v : q.u) - c;
    encroached = across != 0.0 && across * across + along * along < r2;
  }
  if (!encroached)
    return;
  const double fc = FeatureDistance(vertical, x, c, features);
  Bisect(vertical, x, t0, c, f0, fc, features, depth - 1, cuts);
  cuts.push_back(c);
  Bisect(vertical, x, c, t1, fc, f1, features, depth - 1, cuts);
}

} // namespace

SidePoints SplitCellSides(const TracedLoops& traced, const NodeAliases& nodes, std::int64_t firstId,
  const ParallelFor& parallel, int maxDepth)
{
  SidePoints sides;
  sides.FirstId = firstId;
  const Lattice& grid = traced.Grid();
  const int nu = grid.NU(), nv = grid.NV();
  auto hasChains = [&](int i, int j)
  {
    return i >= 0 && j >= 0 && i < nu && j < nv &&
      !traced.ChainsInCell(grid.CellIndex(i, j)).empty();
  };
  auto moved = [&](int i, int j)
  {
    const std::int64_t node = grid.NodeIndex(i, j);
    return nodes.Of(node) != node;
  };
  // One band of rows' points: EdgePoint ids index the band's Positions until placed.
  struct Band
  {
    std::vector<EdgePoint> Points;
    std::vector<Vec2> Positions;
    std::vector<Vec2> Features;
    std::vector<double> Cuts, Ends;
  };
  // Edge (vertical, line, index) between the cells (a) and (b), either of which may be off the
  // lattice; split when every cell on the lattice beside it has chains.
  auto split = [&](Band& band, bool vertical, int line, int index, int ai, int aj, int bi, int bj)
  {
    const bool aOn = ai >= 0 && aj >= 0 && ai < nu && aj < nv;
    const bool bOn = bi >= 0 && bj >= 0 && bi < nu && bj < nv;
    if ((aOn && !hasChains(ai, aj)) || (bOn && !hasChains(bi, bj)) || (!aOn && !bOn))
      return;
    const int n0i = vertical ? line : index, n0j = vertical ? index : line;
    const int n1i = vertical ? line : index + 1, n1j = vertical ? index + 1 : line;
    // A piece ending at a node that snapping moved is bent (the node left this line, or slid
    // along it): it stays whole; the edge's other pieces lie on the line.
    const bool firstBent = moved(n0i, n0j), lastBent = moved(n1i, n1j);
    std::vector<Vec2>& features = band.Features;
    features.clear();
    if (aOn)
      CellLoopPoints(traced, grid.CellIndex(ai, aj), features);
    if (bOn)
      CellLoopPoints(traced, grid.CellIndex(bi, bj), features);
    const std::int64_t key = EdgeKey(vertical, line, index);
    const double x = vertical ? grid.U(line) : grid.V(line);
    std::vector<double>& ends = band.Ends;
    ends.clear();
    const double t0 = vertical ? grid.V(index) : grid.U(index);
    const double t1 = vertical ? grid.V(index + 1) : grid.U(index + 1);
    ends.push_back(t0);
    for (const EdgePoint& e : traced.PointsOnEdge(key))
      ends.push_back(e.T);
    // Loop points on the edge that are no edge point of it (on the domain border) end
    // pieces too: no side point may fall on one.
    for (const Vec2& q : features)
    {
      const double along = vertical ? q.v : q.u;
      if ((vertical ? q.u : q.v) == x && along > t0 && along < t1)
        ends.push_back(along);
    }
    ends.push_back(t1);
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    for (std::size_t k = 0; k + 1 < ends.size(); ++k)
    {
      if ((k == 0 && firstBent) || (k + 2 == ends.size() && lastBent))
        continue;
      band.Cuts.clear();
      Bisect(vertical, x, ends[k], ends[k + 1], FeatureDistance(vertical, x, ends[k], features),
        FeatureDistance(vertical, x, ends[k + 1], features), features, maxDepth, band.Cuts);
      for (const double t : band.Cuts)
      {
        band.Points.push_back({ key, t, static_cast<std::int64_t>(band.Positions.size()) });
        band.Positions.push_back(vertical ? Vec2{ x, t } : Vec2{ t, x });
      }
    }
  };
  // Only the cells with chains, row by row and in order: each edge once, as the bottom or
  // left side of the cell above or right of it, or the top or right side of a cell on the
  // domain border (an inner top or right side is split only if the cell beyond has chains,
  // which then takes it as its bottom or left side). Bands of rows in parallel, placed in
  // order: the ids are the serial ones.
  constexpr int bandRows = 32;
  std::vector<Band> bands(static_cast<std::size_t>((nv + bandRows - 1) / bandRows));
  RunParallel(parallel, bands.size(), 1,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t b = begin; b < end; ++b)
      {
        Band& band = bands[b];
        const int j0 = static_cast<int>(b) * bandRows;
        for (int j = j0; j < std::min(nv, j0 + bandRows); ++j)
        {
          std::int64_t previous = -1;
          for (const Chain& chain : traced.ChainsInRow(j))
          {
            if (chain.Cell == previous)
              continue;
            previous = chain.Cell;
            const int i = static_cast<int>(chain.Cell - grid.CellIndex(0, j));
            split(band, false, j, i, i, j - 1, i, j);
            split(band, true, i, j, i - 1, j, i, j);
            if (j + 1 == nv)
              split(band, false, j + 1, i, i, j, i, j + 1);
            if (i + 1 == nu)
              split(band, true, i + 1, j, i, j, i + 1, j);
          }
        }
      }
    });
  for (Band& band : bands)
  {
    const std::int64_t first = firstId + static_cast<std::int64_t>(sides.Positions.size());
    for (EdgePoint& e : band.Points)
      e.Id += first;
    sides.Points.insert(sides.Points.end(), band.Points.begin(), band.Points.end());
    sides.Positions.insert(sides.Positions.end(), band.Positions.begin(), band.Positions.end());
  }
  std::sort(sides.Points.begin(), sides.Points.end());
  return sides;
}

} // namespace lattice
