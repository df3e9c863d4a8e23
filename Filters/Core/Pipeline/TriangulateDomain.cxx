#include "TriangulateDomain.h"

#include "CellClipper.h"
#include "ConstrainedDelaunay.h"
#include "PolygonTriangulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace lattice
{

namespace
{

std::uint64_t PhysicalMemoryBytes()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && pageSize > 0)
  {
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
  }
#endif
  return std::uint64_t(16) << 30;
}

// Coarse progress reporting over the rows: about 100 calls, aborting when asked.
class RowProgress
{
public:
  RowProgress(const std::function<bool(double)>& callback, int rows)
    : Callback(callback)
    , Step(rows / 100 > 0 ? rows / 100 : 1)
    , Rows(rows)
  {
  }
  bool Row(int j) const
  {
    if (!this->Callback || j % this->Step != 0)
    {
      return true;
    }
    return this->Callback(static_cast<double>(j) / this->Rows);
  }
  // The last report; false when it asks to abort.
  bool Done() const { return !this->Callback || this->Callback(1.0); }

private:
  const std::function<bool(double)>& Callback;
  int Step;
  int Rows;
};

// The two triangles of cell (i, j), split along the lower-left to upper-right diagonal.
template<typename Id>
void FullCell(const Lattice& grid, int i, int j, Id* t)
{
  const Id bl = static_cast<Id>(grid.NodeIndex(i, j));
  const Id tl = static_cast<Id>(bl + grid.NU() + 1);
  t[0] = bl;
  t[1] = bl + 1;
  t[2] = tl + 1;
  t[3] = bl;
  t[4] = tl + 1;
  t[5] = tl;
}

} // namespace

std::uint64_t EstimateMemoryBytes(int nu, int nv)
{
  // Per cell: two triangles in the core (ids + cell index) and in the VTK output; per node:
  // (u,v), the compaction map, and position, normal and texture coordinates in the output.
  const double cells = static_cast<double>(nu) * static_cast<double>(nv);
  const double nodes = (static_cast<double>(nu) + 1.0) * (static_cast<double>(nv) + 1.0);
  const double bytes = cells * 2.0 * (32.0 + 40.0) + nodes * (25.0 + 60.0);
  return bytes > 1.8e19 ? std::uint64_t(-1) : static_cast<std::uint64_t>(bytes);
}

bool ValidateLattice(const MeshOptions& options, Diagnostics& diagnostics)
{
  if (!options.Validate(diagnostics))
  {
    return false;
  }
  const std::uint64_t need = EstimateMemoryBytes(options.NU, options.NV);
  const std::uint64_t limit =
    options.MemoryLimitBytes ? options.MemoryLimitBytes : PhysicalMemoryBytes();
  if (need > limit)
  {
    std::ostringstream msg;
    msg << "resolution " << options.NU << " x " << options.NV << " needs about " << (need >> 20)
        << " MiB, more than the " << (limit >> 20) << " MiB available; lower the resolution";
    diagnostics.Errors.push_back(msg.str());
    return false;
  }
  return true;
}

bool FitsInt32(
  int nu, int nv, Span<const Loop> loops, double steinerPerVertex, const Domain* domain)
{
  const double limit = 2147483647.0;
  double traced = 0.0; // loop vertices and crossings
  for (const Loop& loop : loops)
  {
    const std::size_t n = loop.Points.size();
    if (!domain)
    {
      // Each segment crosses at most nu + nv lattice lines.
      traced += static_cast<double>(n) * (1.0 + nu + nv);
      continue;
    }
    // Each segment crosses the lines between its ends' columns and rows, and no other.
    const double su = nu / (domain->u1 - domain->u0), sv = nv / (domain->v1 - domain->v0);
    for (std::size_t k = 0; k < n; ++k)
    {
      const Vec2& a = loop.Points[k];
      const Vec2& b = loop.Points[(k + 1) % n];
      // The vertex, the lines crossed, and 3 more for rounding at both ends.
      traced += 4.0 + std::floor(std::abs(b.u - a.u) * su) + std::floor(std::abs(b.v - a.v) * sv);
    }
  }
  // Every cut cell holds at least one traced point; its polygons at most 4 corners more, and
  // each of its sides at most 2^6 side points per piece (SplitCellSides).
  const double steiner =
    steinerPerVertex > 0.0 ? (steinerPerVertex * 5.0 + 8.0 + 4.0 * 64.0) * traced : 0.0;
  const double points = (nu + 1.0) * (nv + 1.0) + traced + steiner;
  // Triangles: 2 per cell plus, per cut cell polygon, at most its vertex count.
  const double triangles = 2.0 * nu * nv + 2.0 * points;
  return points < limit && 3.0 * triangles < limit;
}

template<typename Index>
bool MeshFullLattice(const Lattice& grid, const MeshOptions& options, BasicPlanarMesh<Index>& mesh)
{
  const int nu = grid.NU();
  const int nv = grid.NV();
  const std::size_t cells = static_cast<std::size_t>(grid.NumberOfCells());
  const RowProgress progress(options.Progress, nv);
  mesh.Points.resize(static_cast<std::size_t>(grid.NumberOfNodes()));
  for (int j = 0; j <= nv; ++j)
  {
    Vec2* row = mesh.Points.data() + grid.NodeIndex(0, j);
    for (int i = 0; i <= nu; ++i)
    {
      row[i] = grid.Node(i, j);
    }
  }
  mesh.Triangles.resize(6 * cells);
  mesh.TriangleCells.resize(2 * cells);
  Index* t = mesh.Triangles.data();
  Index* c = mesh.TriangleCells.data();
  for (int j = 0; j < nv; ++j)
  {
    if (!progress.Row(j))
    {
      return false;
    }
    for (int i = 0; i < nu; ++i, t += 6, c += 2)
    {
      FullCell(grid, i, j, t);
      c[0] = c[1] = static_cast<Index>(grid.CellIndex(i, j));
    }
  }
  return progress.Done();
}

template<typename Index>
bool ClipAndTriangulateCells(const TracedLoops& traced, const NodeAliases& nodes,
  const MeshOptions& options, CellTriangles<Index>& out, const SidePoints* sides)
{
  const Lattice& grid = traced.Grid();
  const RowProgress progress(options.Progress, grid.NV());
  CellClipper clipper(traced, nodes, sides);
  if (sides)
    out.SteinerPoints = sides->Positions; // their ids follow the traced ones
  PolygonTriangulator triangulator;
  ConstrainedDelaunay cdt;
  RefinementOptions refinement;
  refinement.MinimumAngle = options.CutCellMinimumAngle;
  refinement.PointsPerVertex = options.CutCellPointsPerVertex;
  refinement.SplitTrimSegments = options.SplitTrimSegments;
  // A snapped node leaves its lattice lines by up to the snap distance: the cell sides at it
  // are bent, and must still not be split (the neighbouring cell shares them).
  refinement.SideTolerance =
    options.NodeSnapFraction * std::max(grid.CellWidth(), grid.CellHeight());
  const bool useCdt = options.CutCellMinimumAngle > 0.0;
  RefinementOptions plain = refinement;
  plain.MinimumAngle = 0.0;
  const std::int64_t firstSteinerId = traced.NumberOfIds();
  std::vector<const Ring*> rings;
  std::vector<Ring> stretched;
  CellPolygons polygons;
  out.Triangles.reserve(6 * static_cast<std::size_t>(grid.NumberOfCells()));
  out.Cells.reserve(2 * static_cast<std::size_t>(grid.NumberOfCells()));
  for (int j = 0; j < grid.NV(); ++j)
  {
    if (!progress.Row(j))
    {
      return false;
    }
    // Even-odd status of node (i, j): parity of the crossings on line j in columns < i.
    const Span<const int> crossings = traced.CrossingColumns(j);
    std::size_t crossed = 0;
    const Span<const Chain> rowChains = traced.ChainsInRow(j);
    const Chain* chain = rowChains.begin();
    for (int i = 0; i < grid.NU(); ++i)
    {
      while (crossed < crossings.size() && crossings[crossed] < i)
      {
        ++crossed;
      }
      const bool inside = crossed % 2 == 1;
      const std::int64_t cell = grid.CellIndex(i, j);
      const Chain* chainEnd = chain;
      while (chainEnd != rowChains.end() && chainEnd->Cell == cell)
      {
        ++chainEnd;
      }
      const Span<const Chain> chains(chain, static_cast<std::size_t>(chainEnd - chain));
      chain = chainEnd;
      if (chains.empty() && (!inside || !(traced.HasEdgePoints(cell) || nodes.MovedCorner(cell))))
      {
        if (inside)
        {
          std::int64_t quad[6];
          FullCell(grid, i, j, quad);
          out.Triangles.Append(quad, 6);
          out.Cells.Append(2, static_cast<Index>(cell));
        }
        continue;
      }
      clipper.Clip(i, j, chains, inside, polygons);
      const Vec2 low = grid.Node(i, j);
      const Vec2 high = grid.Node(i + 1, j + 1);
      // Angles measured as on the surface: v scaled by a power of two (exactly).
      double stretch = 1.0;
      if (useCdt && options.Stretch)
      {
        const double s = options.Stretch({ 0.5 * (low.u + high.u), 0.5 * (low.v + high.v) });
        if (s > 0.0 && std::isfinite(s))
          stretch = std::ldexp(
            1.0, std::max(-30, std::min(30, static_cast<int>(std::lround(std::log2(s))))));
      }
      const CellBox box{ low.u, low.v * stretch, high.u, high.v * stretch };
      // A cell no loop passes through (clipped only for a point on a side or a moved corner)
      // is not refined: it keeps its fewest triangles, two for a square.
      RefinementOptions cellRefinement = chains.empty() ? plain : refinement;
      cellRefinement.SideTolerance *= std::max(1.0, stretch);
      for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
      {
        const std::size_t before = out.Triangles.size();
        bool done = false;
        if (useCdt)
        {
          rings.assign(1, &polygons.Outers[o]);
          for (const Ring& hole : polygons.Holes[o])
            rings.push_back(&hole);
          if (stretch != 1.0)
          {
            // Stretched copies of the rings (the clipper's stay as they are for the fallback).
            stretched.assign(rings.size(), Ring());
            for (std::size_t r = 0; r < rings.size(); ++r)
            {
              stretched[r] = *rings[r];
              for (RingVertex& x : stretched[r])
                x.P.v *= stretch;
              rings[r] = &stretched[r];
            }
          }
          const std::size_t first = out.SteinerPoints.size();
          done = cdt.Triangulate(rings, box, cellRefinement,
            firstSteinerId + static_cast<std::int64_t>(first), out.Triangles, out.SteinerPoints);
          for (std::size_t k = first; k < out.SteinerPoints.size(); ++k)
            out.SteinerPoints[k].v /= stretch;
        }
        if (!done)
          triangulator.Triangulate(polygons.Outers[o], polygons.Holes[o], out.Triangles);
        out.Cells.Append((out.Triangles.size() - before) / 3, static_cast<Index>(cell));
      }
    }
  }
  return progress.Done();
}

template<typename Index>
void CompactPoints(
  const TracedLoops& traced, CellTriangles<Index>& cells, BasicPlanarMesh<Index>& mesh)
{
  const std::int64_t tracedIds = traced.NumberOfIds();
  const std::int64_t totalIds = tracedIds + static_cast<std::int64_t>(cells.SteinerPoints.size());
  std::vector<std::int64_t> remap(static_cast<std::size_t>(totalIds), -1);
  for (std::int64_t id : cells.Triangles)
  {
    remap[static_cast<std::size_t>(id)] = 0;
  }
  std::int64_t next = 0;
  for (std::int64_t& r : remap)
  {
    if (r == 0)
    {
      r = next++;
    }
  }
  mesh.Points.resize(static_cast<std::size_t>(next));
  for (std::int64_t id = 0; id < totalIds; ++id)
  {
    const std::int64_t r = remap[static_cast<std::size_t>(id)];
    if (r >= 0)
    {
      mesh.Points[static_cast<std::size_t>(r)] = id < tracedIds
        ? traced.Point(id)
        : cells.SteinerPoints[static_cast<std::size_t>(id - tracedIds)];
    }
  }
  mesh.Triangles.resize(cells.Triangles.size());
  for (std::size_t k = 0; k < cells.Triangles.size(); ++k)
  {
    mesh.Triangles[k] = static_cast<Index>(remap[static_cast<std::size_t>(cells.Triangles[k])]);
  }
  mesh.TriangleCells.Swap(cells.Cells);
}

namespace
{
template<typename Index>
void Triangulate(const MeshOptions& options, Span<const Loop> loops, BasicPlanarMesh<Index>& mesh,
  Diagnostics& diagnostics)
{
  mesh.Clear();
  if (!ValidateLattice(options, diagnostics))
  {
    return;
  }
  std::vector<Loop> prepared;
  PrepareLoops(loops, options.Domain, prepared, diagnostics, options.LoopTolerance);
  if (!diagnostics.Ok())
  {
    return;
  }
  if (!loops.empty() && prepared.empty())
  {
    diagnostics.Warnings.push_back("the trimmed region has zero area: the mesh is empty");
    return;
  }
  if (sizeof(Index) < sizeof(std::int64_t) &&
    !FitsInt32(options.NU, options.NV, loops,
      options.CutCellMinimumAngle > 0.0 ? options.CutCellPointsPerVertex : 0.0, &options.Domain))
  {
    diagnostics.Errors.push_back("the mesh is too large for 32-bit point ids");
    return;
  }
  const Lattice grid(options.Domain, options.NU, options.NV);
  bool finished;
  if (prepared.empty())
  {
    finished = MeshFullLattice(grid, options, mesh);
  }
  else
  {
    SnapToLatticeLines(grid, prepared);
    const TracedLoops traced = TraceLoops(grid, prepared);
    const NodeAliases nodes = SnapNodes(traced, options.NodeSnapFraction);
    // Points on the sides of cut cells, for refinement (not for a model face: its lattice
    // lines at the domain border may be its edges, shared with other faces).
    const SidePoints sides = options.CutCellMinimumAngle > 0.0 && options.SplitTrimSegments
      ? SplitCellSides(traced, nodes, traced.NumberOfIds())
      : SidePoints();
    CellTriangles<Index> cells;
    finished = ClipAndTriangulateCells(traced, nodes, options, cells, &sides);
    if (finished)
    {
      CompactPoints(traced, cells, mesh);
    }
  }
  if (!finished)
  {
    mesh.Clear();
    diagnostics.Errors.push_back("aborted");
  }
}
} // namespace

void TriangulateDomain(
  const MeshOptions& options, Span<const Loop> loops, PlanarMesh& mesh, Diagnostics& diagnostics)
{
  Triangulate(options, loops, mesh, diagnostics);
}

void TriangulateDomain(
  const MeshOptions& options, Span<const Loop> loops, PlanarMesh32& mesh, Diagnostics& diagnostics)
{
  Triangulate(options, loops, mesh, diagnostics);
}

template bool MeshFullLattice(const Lattice&, const MeshOptions&, PlanarMesh&);
template bool MeshFullLattice(const Lattice&, const MeshOptions&, PlanarMesh32&);
template bool ClipAndTriangulateCells(const TracedLoops&, const NodeAliases&, const MeshOptions&,
  CellTriangles<std::int64_t>&, const SidePoints*);
template bool ClipAndTriangulateCells(const TracedLoops&, const NodeAliases&, const MeshOptions&,
  CellTriangles<std::int32_t>&, const SidePoints*);
template void CompactPoints(const TracedLoops&, CellTriangles<std::int64_t>&, PlanarMesh&);
template void CompactPoints(const TracedLoops&, CellTriangles<std::int32_t>&, PlanarMesh32&);

} // namespace lattice
