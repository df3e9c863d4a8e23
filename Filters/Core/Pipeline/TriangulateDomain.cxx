#include "TriangulateDomain.h"

#include "CellClipper.h"
#include "ConstrainedDelaunay.h"
#include "PolygonTriangulator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <sstream>
#include <tuple>
#include <type_traits>
#include <utility>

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
  // A report at row j whatever the step; false when it asks to abort.
  bool At(int j) const
  {
    return !this->Callback || this->Callback(static_cast<double>(j) / this->Rows);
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

// The two triangles of each cell i0 .. i1 - 1 of row j at t, ids less `firstNode`, and when c
// is not null each triangle's cell index; returns the ends of what was written.
template<typename Id, typename Index>
std::pair<Id*, Index*> FullCells(
  const Lattice& grid, int j, int i0, int i1, std::int64_t firstNode, Id* t, Index* c)
{
  for (int i = i0; i < i1; ++i, t += 6)
  {
    FullCell(grid, i, j, t);
    for (int k = 0; k < 6; ++k)
      t[k] = static_cast<Id>(t[k] - firstNode);
    if (c)
    {
      c[0] = c[1] = static_cast<Index>(grid.CellIndex(i, j));
      c += 2;
    }
  }
  return { t, c };
}

} // namespace

RowBand PieceRows(int piece, int pieces, int nv)
{
  const auto at = [&](int k)
  { return static_cast<int>(static_cast<std::int64_t>(nv) * k / pieces); };
  return { at(piece), at(piece + 1) };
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
  const RowBand band = PieceRows(options.Piece, options.NumberOfPieces, grid.NV());
  const RowProgress progress(options.Progress, grid.NV());
  if (band.End == band.Begin)
  {
    mesh.Clear();
    return progress.Done();
  }
  // Nodes of lines band.Begin .. band.End, cells of rows band.Begin .. band.End - 1; ids and
  // offsets relative to the band's first node and cell.
  const int nv = band.End - band.Begin;
  const std::int64_t firstNode = grid.NodeIndex(0, band.Begin);
  const std::size_t cells = static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv);
  // Faulted in row by row by the threads that write them.
  mesh.Points.resize(
    options.PlanarPoints ? static_cast<std::size_t>(nu + 1) * static_cast<std::size_t>(nv + 1) : 0,
    false);
  mesh.Triangles.resize(6 * cells, false);
  const bool withCells = options.TriangleCells;
  mesh.TriangleCells.resize(withCells ? 2 * cells : 0, false);
  // Rows in parallel, in about 10 waves so that progress is reported from the calling thread
  // (each parallel loop costs a little to start); every row writes its own ranges.
  const int wave = std::max(16, nv / 10);
  for (int j0 = 0; j0 <= nv; j0 += wave)
  {
    if (!progress.At(j0))
    {
      return false;
    }
    const int rows = std::min(wave, nv + 1 - j0);
    RunParallel(options.ParallelFor, static_cast<std::size_t>(rows), 16,
      [&](std::size_t begin, std::size_t end)
      {
        const std::size_t r0 = static_cast<std::size_t>(j0) + begin;
        const std::size_t r1 = static_cast<std::size_t>(j0) + end;
        const std::size_t lineNodes = static_cast<std::size_t>(nu + 1);
        if (options.PlanarPoints)
          memory::Populate(
            mesh.Points.data() + r0 * lineNodes, (r1 - r0) * lineNodes * sizeof(Vec2));
        // Cell rows r0 .. min(r1, nv) - 1.
        const std::size_t c0 = std::min(r0, static_cast<std::size_t>(nv));
        const std::size_t c1 = std::min(r1, static_cast<std::size_t>(nv));
        const std::size_t rowCells = static_cast<std::size_t>(nu);
        memory::Populate(
          mesh.Triangles.data() + 6 * c0 * rowCells, 6 * (c1 - c0) * rowCells * sizeof(Index));
        if (withCells)
          memory::Populate(mesh.TriangleCells.data() + 2 * c0 * rowCells,
            2 * (c1 - c0) * rowCells * sizeof(Index));
        for (int r = j0 + static_cast<int>(begin); r < j0 + static_cast<int>(end); ++r)
        {
          const int j = band.Begin + r;
          if (options.PlanarPoints)
          {
            Vec2* row = mesh.Points.data() + (grid.NodeIndex(0, j) - firstNode);
            for (int i = 0; i <= nu; ++i)
            {
              row[i] = grid.Node(i, j);
            }
          }
          if (r == nv)
          {
            continue; // the top line of nodes has no cells above it
          }
          const std::size_t cell = static_cast<std::size_t>(r) * nu;
          FullCells(grid, j, 0, nu, firstNode, mesh.Triangles.data() + 6 * cell,
            withCells ? mesh.TriangleCells.data() + 2 * cell : nullptr);
        }
      });
  }
  return progress.Done();
}

namespace
{
// A row's cut cells, triangles with 64-bit ids as the triangulators write them (converted to
// Index as the row is written into place).
template<typename Index>
struct RowCutCells
{
  Buffer<std::int64_t> Triangles;
  Buffer<Index> Cells;
  std::vector<Vec2> SteinerPoints;
};

// One row's triangles, in cell order: runs of full cells [Begin, End) (two triangles each,
// not expanded here) between the triangles of its cut cells.
template<typename Index>
struct RowTriangles
{
  struct FullRun
  {
    int Begin, End;
    std::size_t CutIdsBefore;   // the cut cells' ids before the run
    std::size_t CutCellsBefore; // and their Cells entries
  };
  RowCutCells<Index> CutCells;
  std::vector<FullRun> Runs;
  std::size_t FullCells = 0;
  void Clear()
  {
    this->CutCells.Triangles.clear();
    this->CutCells.Cells.clear();
    this->CutCells.SteinerPoints.clear();
    this->Runs.clear();
    this->FullCells = 0;
  }
  std::size_t NumberOfIds() const { return this->CutCells.Triangles.size() + 6 * this->FullCells; }
  std::size_t NumberOfCellEntries(bool withCells) const
  {
    return withCells ? this->CutCells.Cells.size() + 2 * this->FullCells : 0;
  }
};

// Writes row j's triangles at t (and its cells at c when not null), in cell order, the cut
// cells' Steiner ids (>= firstRowSteinerId) shifted by `shift`.
template<typename Index>
void WriteRow(const Lattice& grid, int j, const RowTriangles<Index>& row,
  std::int64_t firstRowSteinerId, std::int64_t shift, Index* t, Index* c)
{
  const Buffer<std::int64_t>& cut = row.CutCells.Triangles;
  const Buffer<Index>& cutCells = row.CutCells.Cells;
  std::size_t id = 0, entry = 0;
  auto copyCut = [&](std::size_t idEnd, std::size_t entryEnd)
  {
    for (; id < idEnd; ++id)
    {
      const std::int64_t v = cut[id];
      *t++ = static_cast<Index>(v >= firstRowSteinerId ? v + shift : v);
    }
    if (c)
      for (; entry < entryEnd; ++entry)
        *c++ = cutCells[entry];
  };
  for (const auto& run : row.Runs)
  {
    copyCut(run.CutIdsBefore, run.CutCellsBefore);
    std::tie(t, c) = FullCells(grid, j, run.Begin, run.End, 0, t, c);
  }
  copyCut(cut.size(), cutCells.size());
}

// Membership of increasing cell indices in a sorted list, by walking it once.
class SortedCursor
{
public:
  SortedCursor(Span<const std::int64_t> sorted, std::int64_t first)
    : At(std::lower_bound(sorted.begin(), sorted.end(), first))
    , End(sorted.end())
  {
  }
  // For cell indices given in increasing order.
  bool Contains(std::int64_t cell)
  {
    while (this->At != this->End && *this->At < cell)
      ++this->At;
    return this->At != this->End && *this->At == cell;
  }

private:
  const std::int64_t* At;
  const std::int64_t* End;
};

// One thread's tools for the cells of a row: the clipper, both triangulators and their buffers.
class RowMesher
{
public:
  RowMesher(const TracedLoops& traced, const NodeAliases& nodes, const MeshOptions& options,
    const SidePoints* sides)
    : Traced(traced)
    , Nodes(nodes)
    , Options(options)
    , Clipper(traced, nodes, sides)
    , UseCdt(options.CutCellMinimumAngle > 0.0 || options.DelaunayPlainCells)
  {
    const Lattice& grid = traced.Grid();
    this->Refinement.MinimumAngle = options.CutCellMinimumAngle;
    this->Refinement.PointsPerVertex = options.CutCellPointsPerVertex;
    this->Refinement.SplitTrimSegments = options.SplitTrimSegments;
    // A snapped node leaves its lattice lines by up to the snap distance: the cell sides at it
    // are bent, and must still not be split (the neighbouring cell shares them).
    this->Refinement.SideTolerance =
      options.NodeSnapFraction * std::max(grid.CellWidth(), grid.CellHeight());
    this->Plain = this->Refinement;
    this->Plain.MinimumAngle = 0.0;
  }

  // The triangles of row j, cells in order, into `out` (appended); Steiner points new to the row
  // are appended to out.SteinerPoints and numbered from firstRowSteinerId + their index there.
  template<typename Index>
  void Row(int j, std::int64_t firstRowSteinerId, RowTriangles<Index>& row)
  {
    auto& out = row.CutCells;
    const Lattice& grid = this->Traced.Grid();
    // Even-odd status of node (i, j): parity of the crossings on line j in columns < i.
    const Span<const int> crossings = this->Traced.CrossingColumns(j);
    std::size_t crossed = 0;
    const Span<const Chain> rowChains = this->Traced.ChainsInRow(j);
    const Chain* chain = rowChains.begin();
    // Cells with points on their sides or moved corners, walked along the row.
    SortedCursor edgePoints(this->Traced.CellsWithEdgePointsSorted(), grid.CellIndex(0, j));
    SortedCursor movedCorners(this->Nodes.CellsWithMovedCornersSorted(), grid.CellIndex(0, j));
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
      const bool clipped = edgePoints.Contains(cell) | movedCorners.Contains(cell);
      if (chains.empty() && (!inside || !clipped))
      {
        if (inside)
        {
          // Full cells are written straight into the mesh later (WriteRow), by runs.
          if (!row.Runs.empty() && row.Runs.back().End == i)
            ++row.Runs.back().End;
          else
            row.Runs.push_back({ i, i + 1, out.Triangles.size(), out.Cells.size() });
          row.FullCells += 1;
        }
        continue;
      }
      this->CutCell(i, j, chains, inside, firstRowSteinerId, out);
    }
  }

private:
  template<typename Index>
  void CutCell(int i, int j, Span<const Chain> chains, bool inside, std::int64_t firstRowSteinerId,
    RowCutCells<Index>& out)
  {
    const Lattice& grid = this->Traced.Grid();
    const std::int64_t cell = grid.CellIndex(i, j);
    this->Clipper.Clip(i, j, chains, inside, this->Polygons);
    const Vec2 low = grid.Node(i, j);
    const Vec2 high = grid.Node(i + 1, j + 1);
    // Angles measured as on the surface: v scaled by a power of two (exactly).
    double stretch = 1.0;
    if (this->UseCdt && this->Options.Stretch)
    {
      const double s = this->Options.Stretch({ 0.5 * (low.u + high.u), 0.5 * (low.v + high.v) });
      if (s > 0.0 && std::isfinite(s))
        stretch =
          std::ldexp(1.0, std::max(-30, std::min(30, static_cast<int>(std::lround(std::log2(s))))));
    }
    const CellBox box{ low.u, low.v * stretch, high.u, high.v * stretch };
    // A cell no loop passes through (clipped only for a point on a side or a moved corner)
    // is not refined: it keeps its fewest triangles, two for a square.
    RefinementOptions cellRefinement = chains.empty() ? this->Plain : this->Refinement;
    cellRefinement.SideTolerance *= std::max(1.0, stretch);
    const CellPolygons& polygons = this->Polygons;
    for (std::size_t o = 0; o < polygons.Outers.size(); ++o)
    {
      const std::size_t before = out.Triangles.size();
      bool done = false;
      if (this->UseCdt)
      {
        this->Rings.assign(1, &polygons.Outers[o]);
        for (const Ring& hole : polygons.Holes[o])
          this->Rings.push_back(&hole);
        if (stretch != 1.0)
        {
          // Stretched copies of the rings (the clipper's stay as they are for the fallback).
          this->Stretched.assign(this->Rings.size(), Ring());
          for (std::size_t r = 0; r < this->Rings.size(); ++r)
          {
            this->Stretched[r] = *this->Rings[r];
            for (RingVertex& x : this->Stretched[r])
              x.P.v *= stretch;
            this->Rings[r] = &this->Stretched[r];
          }
        }
        const std::size_t first = out.SteinerPoints.size();
        done = this->Cdt.Triangulate(this->Rings, box, cellRefinement,
          firstRowSteinerId + static_cast<std::int64_t>(first), out.Triangles, out.SteinerPoints);
        for (std::size_t k = first; k < out.SteinerPoints.size(); ++k)
          out.SteinerPoints[k].v /= stretch;
      }
      if (!done)
        this->Triangulator.Triangulate(polygons.Outers[o], polygons.Holes[o], out.Triangles);
      if (this->Options.TriangleCells)
        out.Cells.Append((out.Triangles.size() - before) / 3, static_cast<Index>(cell));
    }
  }

  const TracedLoops& Traced;
  const NodeAliases& Nodes;
  const MeshOptions& Options;
  CellClipper Clipper;
  PolygonTriangulator Triangulator;
  ConstrainedDelaunay Cdt;
  RefinementOptions Refinement, Plain;
  bool UseCdt;
  std::vector<const Ring*> Rings;
  std::vector<Ring> Stretched;
  CellPolygons Polygons;
};

// Row meshers handed from chunk to chunk: a chunk takes an idle one (or a new one) and gives
// it back. Their buffers are scratch (each row starts from empty ones), so which mesher a row
// gets does not change its triangles.
class MesherPool
{
public:
  MesherPool(const TracedLoops& traced, const NodeAliases& nodes, const MeshOptions& options,
    const SidePoints* sides)
    : Traced(traced)
    , Nodes(nodes)
    , Options(options)
    , Sides(sides)
  {
  }
  std::unique_ptr<RowMesher> Take()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      if (!this->Idle.empty())
      {
        std::unique_ptr<RowMesher> mesher = std::move(this->Idle.back());
        this->Idle.pop_back();
        return mesher;
      }
    }
    return std::make_unique<RowMesher>(this->Traced, this->Nodes, this->Options, this->Sides);
  }
  void Give(std::unique_ptr<RowMesher> mesher)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Idle.push_back(std::move(mesher));
  }

private:
  const TracedLoops& Traced;
  const NodeAliases& Nodes;
  const MeshOptions& Options;
  const SidePoints* Sides;
  std::mutex Mutex;
  std::vector<std::unique_ptr<RowMesher>> Idle;
};

// Rows are meshed in waves (about 8 per run), each wave in parallel; between waves the calling
// thread reports progress and places the rows' results in order. Few waves: a parallel loop
// through vtkSMPTools (STDThread) costs 0.12-0.17 ms to start here, and full cells are kept as
// runs until they are written, so a wave's results are small.
int RowsPerWave(int rows)
{
  return std::max(8, (rows + 7) / 8);
}
} // namespace

template<typename Index>
bool ClipAndTriangulateCells(const TracedLoops& traced, const NodeAliases& nodes,
  const MeshOptions& options, CellTriangles<Index>& out, const SidePoints* sides)
{
  const Lattice& grid = traced.Grid();
  const RowProgress progress(options.Progress, grid.NV());
  if (sides)
    out.SteinerPoints = sides->Positions; // their ids follow the traced ones
  // Ids of Steiner points refinement adds: after the traced points and the side points. Each
  // row numbers its own from there; appending a row shifts them past the rows before it, so the
  // result is the serial one whatever the thread count.
  const std::int64_t firstRowSteinerId =
    traced.NumberOfIds() + static_cast<std::int64_t>(out.SteinerPoints.size());
  const RowBand band = PieceRows(options.Piece, options.NumberOfPieces, grid.NV());
  const std::size_t bandCells =
    static_cast<std::size_t>(grid.NU()) * static_cast<std::size_t>(band.End - band.Begin);
  out.Triangles.reserve(6 * bandCells);
  if (options.TriangleCells)
    out.Cells.reserve(2 * bandCells);
  const int perWave = RowsPerWave(band.End - band.Begin);
  // Meshers (and their grown buffers) serve chunk after chunk: about one per thread, instead
  // of one per chunk of two rows.
  MesherPool meshers(traced, nodes, options, sides);
  std::vector<RowTriangles<Index>> rows(
    static_cast<std::size_t>(std::max(0, std::min(perWave, band.End - band.Begin))));
  // Where a row's results go in `out`.
  struct Placement
  {
    std::size_t Triangles, Cells;
    std::int64_t SteinerShift;
  };
  std::vector<Placement> placed(rows.size());
  for (int wave = band.Begin; wave < band.End; wave += perWave)
  {
    if (!progress.At(wave))
    {
      return false;
    }
    const int count = std::min(perWave, band.End - wave);
    RunParallel(options.ParallelFor, static_cast<std::size_t>(count), 2,
      [&](std::size_t begin, std::size_t end)
      {
        std::unique_ptr<RowMesher> mesher = meshers.Take();
        for (std::size_t r = begin; r < end; ++r)
        {
          rows[r].Clear();
          mesher->Row(wave + static_cast<int>(r), firstRowSteinerId, rows[r]);
        }
        meshers.Give(std::move(mesher));
      });
    // Where each row goes (its Steiner ids shifted past the rows before it), then the rows
    // written into place in parallel, each range faulted in by the thread that writes it.
    std::size_t ids = out.Triangles.size(), entries = out.Cells.size();
    std::size_t steiner = out.SteinerPoints.size();
    for (int r = 0; r < count; ++r)
    {
      const RowTriangles<Index>& row = rows[static_cast<std::size_t>(r)];
      placed[static_cast<std::size_t>(r)] = { ids, entries,
        traced.NumberOfIds() + static_cast<std::int64_t>(steiner) - firstRowSteinerId };
      ids += row.NumberOfIds();
      entries += row.NumberOfCellEntries(options.TriangleCells);
      steiner += row.CutCells.SteinerPoints.size();
    }
    out.Triangles.resize(ids, false);
    out.Cells.resize(entries, false);
    RunParallel(options.ParallelFor, static_cast<std::size_t>(count), 2,
      [&](std::size_t begin, std::size_t end)
      {
        for (std::size_t r = begin; r < end; ++r)
        {
          const RowTriangles<Index>& row = rows[r];
          Index* t = out.Triangles.data() + placed[r].Triangles;
          memory::Populate(t, row.NumberOfIds() * sizeof(Index));
          Index* c = nullptr;
          if (options.TriangleCells)
          {
            c = out.Cells.data() + placed[r].Cells;
            memory::Populate(c, row.NumberOfCellEntries(true) * sizeof(Index));
          }
          WriteRow(
            grid, wave + static_cast<int>(r), row, firstRowSteinerId, placed[r].SteinerShift, t, c);
        }
      });
    for (int r = 0; r < count; ++r)
    {
      const std::vector<Vec2>& points = rows[static_cast<std::size_t>(r)].CutCells.SteinerPoints;
      out.SteinerPoints.insert(out.SteinerPoints.end(), points.begin(), points.end());
    }
  }
  return progress.Done();
}

template<typename Index>
void CompactPoints(const TracedLoops& traced, CellTriangles<Index>& cells,
  BasicPlanarMesh<Index>& mesh, const ParallelFor& parallel)
{
  const std::int64_t tracedIds = traced.NumberOfIds();
  const std::size_t totalIds = static_cast<std::size_t>(tracedIds) + cells.SteinerPoints.size();
  // used[id]: whether a triangle uses point id, marked from every thread (relaxed stores of
  // the same value, hence atomics: std::atomic<uint8_t> is one byte, trivially constructible,
  // so zeroed bytes are such flags; once marked they are read as the bytes they are).
  using Flag = std::atomic<std::uint8_t>;
  static_assert(sizeof(Flag) == 1 && std::is_trivially_default_constructible<Flag>::value &&
      std::is_trivially_destructible<Flag>::value,
    "byte flags");
  Buffer<std::uint8_t> usedBytes;
  usedBytes.resize(totalIds, false);
  RunParallel(parallel, totalIds, 1 << 18,
    [&](std::size_t begin, std::size_t end)
    {
      memory::Populate(usedBytes.data() + begin, end - begin);
      std::memset(usedBytes.data() + begin, 0, end - begin);
    });
  Flag* used = reinterpret_cast<Flag*>(usedBytes.data());
  const Index* ids = cells.Triangles.data();
  RunParallel(parallel, cells.Triangles.size(), 1 << 16,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
        used[static_cast<std::size_t>(ids[k])].store(1, std::memory_order_relaxed);
    });
  const std::uint8_t* isUsed = usedBytes.data();
  // New ids in id order, by blocks: count each block's used points, scan the counts, then
  // number each block from its first new id and write its points there.
  const std::size_t block = std::size_t(1) << 16;
  const std::size_t blocks = (totalIds + block - 1) / block;
  auto blockEnd = [&](std::size_t b) { return std::min(totalIds, (b + 1) * block); };
  std::vector<Index> firstOfBlock(blocks + 1, 0);
  RunParallel(parallel, blocks, 1,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t b = begin; b < end; ++b)
      {
        Index count = 0;
        for (std::size_t id = b * block; id < blockEnd(b); ++id)
          count += isUsed[id];
        firstOfBlock[b + 1] = count;
      }
    });
  for (std::size_t b = 0; b < blocks; ++b)
    firstOfBlock[b + 1] += firstOfBlock[b];
  // remap[id]: 1 + the new id of a used point, 0 for an unused one.
  Buffer<Index> remap;
  remap.resize(totalIds, false); // every buffer here is faulted in by the threads writing it
  mesh.Points.resize(static_cast<std::size_t>(firstOfBlock[blocks]), false);
  const Lattice& grid = traced.Grid();
  const std::size_t nodes = static_cast<std::size_t>(grid.NumberOfNodes());
  const std::size_t stride = static_cast<std::size_t>(grid.NU()) + 1;
  RunParallel(parallel, blocks, 1,
    [&](std::size_t begin, std::size_t end)
    {
      const std::size_t first = begin * block, last = blockEnd(end - 1);
      memory::Populate(remap.data() + first, (last - first) * sizeof(Index));
      memory::Populate(mesh.Points.data() + firstOfBlock[begin],
        static_cast<std::size_t>(firstOfBlock[end] - firstOfBlock[begin]) * sizeof(Vec2));
      Index r = firstOfBlock[begin];
      // Lattice nodes row by row (id = j * stride + i), then traced and Steiner points.
      std::size_t id = first;
      while (id < std::min(last, nodes))
      {
        const std::size_t j = id / stride, rowEnd = std::min(last, (j + 1) * stride);
        const double v = grid.V(static_cast<int>(j));
        for (std::size_t i = id - j * stride; id < rowEnd; ++id, ++i)
        {
          if (isUsed[id])
            mesh.Points[static_cast<std::size_t>(r)] = { grid.U(static_cast<int>(i)), v };
          remap[id] = isUsed[id] ? ++r : Index(0);
        }
      }
      for (; id < last; ++id)
      {
        if (isUsed[id])
          mesh.Points[static_cast<std::size_t>(r)] = static_cast<std::int64_t>(id) < tracedIds
            ? traced.Point(static_cast<std::int64_t>(id))
            : cells.SteinerPoints[id - static_cast<std::size_t>(tracedIds)];
        remap[id] = isUsed[id] ? ++r : Index(0);
      }
    });
  usedBytes = Buffer<std::uint8_t>();
  // The triangles renumbered in place: they become the mesh's.
  Index* triangles = cells.Triangles.data();
  RunParallel(parallel, cells.Triangles.size(), 1 << 16,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
        triangles[k] = remap[static_cast<std::size_t>(triangles[k])] - 1;
    });
  mesh.Triangles.Swap(cells.Triangles);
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
    const NodeAliases nodes = SnapNodes(traced, options.NodeSnapFraction, options.ParallelFor);
    // Points on the sides of cut cells, for refinement (not for a model face: its lattice
    // lines at the domain border may be its edges, shared with other faces).
    const SidePoints sides = options.CutCellMinimumAngle > 0.0 && options.SplitTrimSegments
      ? SplitCellSides(traced, nodes, traced.NumberOfIds(), options.ParallelFor)
      : SidePoints();
    CellTriangles<Index> cells;
    finished = ClipAndTriangulateCells(traced, nodes, options, cells, &sides);
    if (finished)
    {
      CompactPoints(traced, cells, mesh, options.ParallelFor);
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
template void CompactPoints(
  const TracedLoops&, CellTriangles<std::int64_t>&, PlanarMesh&, const ParallelFor&);
template void CompactPoints(
  const TracedLoops&, CellTriangles<std::int32_t>&, PlanarMesh32&, const ParallelFor&);

} // namespace lattice
