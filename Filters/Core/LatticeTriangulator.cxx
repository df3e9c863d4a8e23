#include "LatticeTriangulator.h"

#include "CellClipper.h"
#include "PolygonTriangulator.h"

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

bool ValidOptions(const TriangulationOptions& options, Diagnostics& diagnostics)
{
  const Domain& d = options.Domain;
  if (options.NU < 1 || options.NV < 1)
  {
    std::ostringstream msg;
    msg << "resolution must be at least 1 x 1 cells, got " << options.NU << " x " << options.NV;
    diagnostics.Errors.push_back(msg.str());
    return false;
  }
  if (!std::isfinite(d.u0) || !std::isfinite(d.u1) || !std::isfinite(d.v0) ||
    !std::isfinite(d.v1) || !(d.u1 > d.u0) || !(d.v1 > d.v0))
  {
    std::ostringstream msg;
    msg << "domain must be finite with u0 < u1 and v0 < v1, got [" << d.u0 << ", " << d.u1
        << "] x [" << d.v0 << ", " << d.v1 << "]";
    diagnostics.Errors.push_back(msg.str());
    return false;
  }

  if (!(options.LoopTolerance >= 0.0 && options.LoopTolerance < 0.01))
  {
    std::ostringstream msg;
    msg << "loop tolerance must be in [0, 0.01) of the domain size, got " << options.LoopTolerance;
    diagnostics.Errors.push_back(msg.str());
    return false;
  }
  if (!(options.NodeSnapFraction >= 0.0 && options.NodeSnapFraction < 0.5))
  {
    std::ostringstream msg;
    msg << "node snap fraction must be in [0, 0.5), got " << options.NodeSnapFraction;
    diagnostics.Errors.push_back(msg.str());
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

// Coarse progress reporting: about 100 calls over the rows, aborting when asked.
class ProgressReporter
{
public:
  ProgressReporter(const std::function<bool(double)>& callback, int rows)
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

private:
  const std::function<bool(double)>& Callback;
  int Step;
  int Rows;
};

}

std::uint64_t EstimateMemoryBytes(int nu, int nv)
{
  // Per cell: two triangles in the core (ids + cell index) and in the VTK output; per node:
  // (u,v), the compaction map, and position, normal and texture coordinates in the output.
  const double cells = static_cast<double>(nu) * static_cast<double>(nv);
  const double nodes = (static_cast<double>(nu) + 1.0) * (static_cast<double>(nv) + 1.0);
  const double bytes = cells * 2.0 * (32.0 + 40.0) + nodes * (25.0 + 60.0);
  return bytes > 1.8e19 ? std::uint64_t(-1) : static_cast<std::uint64_t>(bytes);
}

bool FitsInt32(int nu, int nv, Span<const Loop> loops)
{
  const double limit = 2147483647.0;
  double vertices = 0.0;
  for (const Loop& loop : loops)
  {
    vertices += static_cast<double>(loop.Points.size());
  }
  // Each segment crosses at most nu + nv lattice lines.
  const double points = (nu + 1.0) * (nv + 1.0) + vertices * (1.0 + nu + nv);
  // Triangles: 2 per cell plus, per cut cell polygon, at most its vertex count.
  const double triangles = 2.0 * nu * nv + 2.0 * points;
  return points < limit && 3.0 * triangles < limit;
}

namespace
{
template<typename Index>
void Triangulate(const TriangulationOptions& options, Span<const Loop> loops,
  BasicPlanarMesh<Index>& mesh, Diagnostics& diagnostics)
{
  mesh.Clear();
  if (!ValidOptions(options, diagnostics))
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

  if (sizeof(Index) < sizeof(std::int64_t) && !FitsInt32(options.NU, options.NV, loops))
  {
    diagnostics.Errors.push_back("the mesh is too large for 32-bit point ids");
    return;
  }
  const Lattice grid(options.Domain, options.NU, options.NV);
  const int nu = grid.NU();
  const int nv = grid.NV();
  const std::size_t cells = static_cast<std::size_t>(grid.NumberOfCells());
  const ProgressReporter progress(options.Progress, nv);
  mesh.TriangleCells.reserve(2 * cells);

  if (prepared.empty())
  {
    // The whole domain: every node is used, in row-major order, and every cell is 2 triangles.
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
        mesh.Clear();
        diagnostics.Errors.push_back("aborted");
        return;
      }
      for (int i = 0; i < nu; ++i)
      {
        const Index bl = static_cast<Index>(grid.NodeIndex(i, j));
        const Index tl = static_cast<Index>(bl + nu + 1);
        t[0] = bl;
        t[1] = bl + 1;
        t[2] = tl + 1;
        t[3] = bl;
        t[4] = tl + 1;
        t[5] = tl;
        t += 6;
        c[0] = c[1] = static_cast<Index>(grid.CellIndex(i, j));
        c += 2;
      }
    }
    if (options.Progress)
    {
      options.Progress(1.0);
    }
    return;
  }

  SnapToLatticeLines(grid, prepared);
  TracedLoops traced;
  TraceLoops(grid, prepared, traced);
  CellClipper clipper(grid, traced);
  clipper.SnapNodes(options.NodeSnapFraction, traced);
  PolygonTriangulator triangulator;
  CellPolygons polygons;
  const std::int64_t base = grid.NumberOfNodes();
  const std::int64_t totalIds = base + static_cast<std::int64_t>(traced.ExtraPoints.size());
  // Built with 64-bit ids (nodes and extra points are numbered sparsely), compacted below.
  Buffer<std::int64_t> triangles;
  triangles.reserve(6 * cells);

  std::size_t chain = 0;
  std::size_t hcross = 0;
  std::size_t edgeCell = 0;
  for (int j = 0; j < nv; ++j)
  {
    if (!progress.Row(j))
    {
      mesh.Clear();
      diagnostics.Errors.push_back("aborted");
      return;
    }
    // Even-odd status of node (i, j): parity of the crossings on line j in columns < i.
    while (
      hcross < traced.HorizontalCrossings.size() && traced.HorizontalCrossings[hcross].first < j)
    {
      ++hcross;
    }
    bool inside = false;
    for (int i = 0; i < nu; ++i)
    {
      while (hcross < traced.HorizontalCrossings.size() &&
        traced.HorizontalCrossings[hcross].first == j &&
        traced.HorizontalCrossings[hcross].second < i)
      {
        inside = !inside;
        ++hcross;
      }
      const std::int64_t cell = grid.CellIndex(i, j);
      std::size_t chainEnd = chain;
      while (chainEnd < traced.Chains.size() && traced.Chains[chainEnd].Cell == cell)
      {
        ++chainEnd;
      }
      while (
        edgeCell < traced.CellsWithEdgePoints.size() && traced.CellsWithEdgePoints[edgeCell] < cell)
      {
        ++edgeCell;
      }
      const bool hasEdgePoints = edgeCell < traced.CellsWithEdgePoints.size() &&
        traced.CellsWithEdgePoints[edgeCell] == cell;
      if (chainEnd == chain && (!hasEdgePoints || !inside))
      {
        if (inside)
        {
          const std::int64_t bl = grid.NodeIndex(i, j);
          const std::int64_t tl = bl + nu + 1;
          const std::int64_t quad[6] = { bl, bl + 1, tl + 1, bl, tl + 1, tl };
          triangles.Append(quad, 6);
          mesh.TriangleCells.push_back(static_cast<Index>(cell));
          mesh.TriangleCells.push_back(static_cast<Index>(cell));
        }
        continue;
      }
      clipper.Clip(i, j, chain, chainEnd, inside, polygons);
      chain = chainEnd;
      for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
      {
        const std::size_t added =
          triangulator.Triangulate(polygons.Outers[o], polygons.Holes[o], triangles);
        mesh.TriangleCells.Append(added, static_cast<Index>(cell));
      }
    }
  }
  if (options.Progress)
  {
    options.Progress(1.0);
  }

  // Keep only the points that triangles use; renumber in id order (nodes row-major first).
  std::vector<std::int64_t> remap(static_cast<std::size_t>(totalIds), -1);
  for (std::int64_t id : triangles)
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
      mesh.Points[static_cast<std::size_t>(r)] = clipper.Point(id);
    }
  }
  mesh.Triangles.resize(triangles.size());
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    mesh.Triangles[k] = static_cast<Index>(remap[static_cast<std::size_t>(triangles[k])]);
  }
}
}

void TriangulateDomain(const TriangulationOptions& options, Span<const Loop> loops,
  PlanarMesh& mesh, Diagnostics& diagnostics)
{
  Triangulate(options, loops, mesh, diagnostics);
}

void TriangulateDomain(const TriangulationOptions& options, Span<const Loop> loops,
  PlanarMesh32& mesh, Diagnostics& diagnostics)
{
  Triangulate(options, loops, mesh, diagnostics);
}

} // namespace lattice
