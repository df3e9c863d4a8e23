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
  const std::uint64_t need = EstimateMemoryBytes(options.NU, options.NV);
  const std::uint64_t limit =
    options.MemoryLimitBytes ? options.MemoryLimitBytes : PhysicalMemoryBytes();
  if (need > limit)
  {
    std::ostringstream msg;
    msg << "resolution " << options.NU << " x " << options.NV << " needs about "
        << (need >> 20) << " MiB, more than the " << (limit >> 20)
        << " MiB available; lower the resolution";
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

void TriangulateDomain(const TriangulationOptions& options, Span<const Loop> loops,
  PlanarMesh& mesh, Diagnostics& diagnostics)
{
  mesh.Clear();
  if (!ValidOptions(options, diagnostics))
  {
    return;
  }
  std::vector<Loop> prepared;
  PrepareLoops(loops, options.Domain, prepared, diagnostics);
  if (!diagnostics.Ok())
  {
    return;
  }
  if (!loops.empty() && prepared.empty())
  {
    diagnostics.Warnings.push_back("the trimmed region has zero area: the mesh is empty");
    return;
  }

  const Lattice grid(options.Domain, options.NU, options.NV);
  const int nu = grid.NU();
  const int nv = grid.NV();
  const bool trimmed = !prepared.empty();
  TracedLoops traced;
  if (trimmed)
  {
    TraceLoops(grid, prepared, traced);
  }
  CellClipper clipper(grid, traced);
  PolygonTriangulator triangulator;
  CellPolygons polygons;
  const std::int64_t base = grid.NumberOfNodes();
  const std::int64_t totalIds = base + static_cast<std::int64_t>(traced.ExtraPoints.size());

  // Coordinates of every id; nodes are cheap to store and keep the triangulator simple.
  std::vector<Vec2> coords(static_cast<std::size_t>(totalIds));
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      coords[static_cast<std::size_t>(grid.NodeIndex(i, j))] = grid.Node(i, j);
    }
  }
  for (std::size_t k = 0; k < traced.ExtraPoints.size(); ++k)
  {
    coords[static_cast<std::size_t>(base) + k] = traced.ExtraPoints[k];
  }

  if (!trimmed)
  {
    mesh.Triangles.reserve(static_cast<std::size_t>(grid.NumberOfCells()) * 6);
    mesh.TriangleCells.reserve(static_cast<std::size_t>(grid.NumberOfCells()) * 2);
  }
  const ProgressReporter progress(options.Progress, nv);
  std::size_t chain = 0;
  std::size_t hcross = 0;
  for (int j = 0; j < nv; ++j)
  {
    if (!progress.Row(j))
    {
      mesh.Clear();
      diagnostics.Errors.push_back("aborted");
      return;
    }
    // Even-odd status of node (i, j): parity of the crossings on line j in columns < i.
    while (hcross < traced.HorizontalCrossings.size() &&
      traced.HorizontalCrossings[hcross].first < j)
    {
      ++hcross;
    }
    bool inside = !trimmed;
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
      if (chainEnd == chain)
      {
        if (inside)
        {
          const std::int64_t bl = grid.NodeIndex(i, j);
          const std::int64_t br = bl + 1;
          const std::int64_t tl = bl + nu + 1;
          const std::int64_t tr = tl + 1;
          mesh.Triangles.insert(mesh.Triangles.end(), { bl, br, tr, bl, tr, tl });
          mesh.TriangleCells.push_back(cell);
          mesh.TriangleCells.push_back(cell);
        }
        continue;
      }
      clipper.Clip(i, j, chain, chainEnd, inside, polygons);
      chain = chainEnd;
      for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
      {
        const std::size_t added =
          triangulator.Triangulate(coords.data(), polygons.Outers[o], polygons.Holes[o], mesh.Triangles);
        mesh.TriangleCells.insert(mesh.TriangleCells.end(), added, cell);
      }
    }
  }
  if (options.Progress)
  {
    options.Progress(1.0);
  }

  // Keep only the points that triangles use; renumber in id order (nodes row-major first).
  std::vector<std::int64_t> remap(static_cast<std::size_t>(totalIds), -1);
  for (std::int64_t id : mesh.Triangles)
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
  if (next == totalIds)
  {
    mesh.Points = std::move(coords);
    return;
  }
  mesh.Points.resize(static_cast<std::size_t>(next));
  for (std::int64_t id = 0; id < totalIds; ++id)
  {
    const std::int64_t r = remap[static_cast<std::size_t>(id)];
    if (r >= 0)
    {
      mesh.Points[static_cast<std::size_t>(r)] = coords[static_cast<std::size_t>(id)];
    }
  }
  for (std::int64_t& id : mesh.Triangles)
  {
    id = remap[static_cast<std::size_t>(id)];
  }
}

} // namespace lattice
