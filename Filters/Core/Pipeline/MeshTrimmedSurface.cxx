#include "MeshTrimmedSurface.h"

#include "Tolerances.h"
#include "TriangulateDomain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace lattice
{

namespace
{

// Times the stages of one run into the report.
class StageClock
{
public:
  explicit StageClock(MeshReport& report)
    : Report(report)
    , Start(std::chrono::steady_clock::now())
  {
  }
  void Done(const char* stage)
  {
    const auto now = std::chrono::steady_clock::now();
    this->Report.StageSeconds.emplace_back(
      stage, std::chrono::duration<double>(now - this->Start).count());
    this->Start = now;
  }

private:
  MeshReport& Report;
  std::chrono::steady_clock::time_point Start;
};

// The options' progress callback, reporting [from, to] for a stage that reports [0, 1].
std::function<bool(double)> ProgressBetween(const MeshOptions& options, double from, double to)
{
  if (!options.Progress)
  {
    return {};
  }
  return [&options, from, to](double f) { return options.Progress(from + (to - from) * f); };
}

void CappedWarning(const MeshOptions& options, const DensityChoice& choice, Diagnostics& messages)
{
  std::ostringstream msg;
  if (!std::isfinite(choice.DeviationBound))
  {
    msg << "The surface's derivatives are not finite somewhere in the domain (a singular "
           "point), so no lattice can be bounded: capped at "
        << choice.NU << " x " << choice.NV << " (MaximumResolution " << options.MaximumResolution
        << "); the accuracy asked for is not guaranteed.";
  }
  else
  {
    msg << "The accuracy asked for (ChordalTolerance " << options.ChordalTolerance
        << ", MaximumEdgeLength " << options.MaximumEdgeLength
        << ") needs more than MaximumResolution = " << options.MaximumResolution
        << " cells per direction: capped at " << choice.NU << " x " << choice.NV
        << ", where the deviation bound is " << choice.DeviationBound
        << " and the edge-length bound " << choice.EdgeLengthBound << ".";
  }
  messages.Warnings.push_back(msg.str());
}

template<typename Index>
bool MeshWithIndex(const Surface& surface, const std::vector<Loop>& loops,
  const MeshOptions& options, const Lattice& grid, SurfaceMesh& mesh, MeshReport& report,
  StageClock& clock)
{
  MeshOptions lattice = options;
  lattice.NU = report.NU;
  lattice.NV = report.NV;
  lattice.Progress = ProgressBetween(options, 0.0, 0.7);
  // The quality measure of the angles needs each triangle's cell.
  lattice.TriangleCells = options.TriangleCells || options.MinimumAngle;
  // Untrimmed with no measure, the points are the lattice nodes: evaluated from the lattice.
  const bool latticeNodes =
    loops.empty() && !options.PlanarPoints && !options.ChordalDeviation && !options.MinimumAngle;
  lattice.PlanarPoints = !latticeNodes;
  // Cut cells ask the surface for their stretch, from every thread.
  if (!surface.IsThreadSafe())
    lattice.ParallelFor = ParallelFor();
  lattice.Stretch = [&surface, &options](const Vec2& uv)
  {
    double p[3], du[3], dv[3];
    SurfaceDerivatives(surface, options.Domain, uv.u, uv.v, p, du, dv);
    const double lu = std::sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]);
    const double lv = std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
    return lu > 0.0 && lv > 0.0 && std::isfinite(lu) && std::isfinite(lv) ? lv / lu : 1.0;
  };
  BasicPlanarMesh<Index>& planar = mesh.Planar.emplace<BasicPlanarMesh<Index>>();
  TriangulateDomain(lattice, loops, planar, report.Messages);
  clock.Done("triangulate domain");
  if (!report.Messages.Ok())
  {
    return false; // the caller empties the mesh
  }
  if (options.ChordalDeviation)
  {
    // Measured on the (u,v) mesh, from the surface itself.
    mesh.ChordalDeviation.resize(planar.NumberOfTriangles());
    report.Deviation = MeasureChordalDeviation(
      surface, options.Domain, planar, mesh.ChordalDeviation.data(), options.ParallelFor);
    report.DeviationMeasured = true;
    clock.Done("measure chordal deviation");
  }
  EvaluateSurface(surface, planar, options, mesh, latticeNodes ? &grid : nullptr);
  clock.Done("evaluate surface");
  if (options.Progress && !options.Progress(0.9))
  {
    report.Messages.Errors.push_back("aborted");
    return false;
  }
  if (options.MinimumAngle)
  {
    mesh.MinimumAngle.resize(planar.NumberOfTriangles());
    std::visit(
      [&](const auto& points)
      {
        MeasureMinimumAngles(points.data(), planar.Triangles.data(), planar.NumberOfTriangles(),
          mesh.MinimumAngle.data());
        // The share of those under 10 degrees that the input does not force, in 3D; the cell
        // aspect from the surface at the lattice nodes.
        auto corners = [&](int i, int j)
        {
          std::array<std::array<double, 3>, 4> c;
          const int ci[4] = { i, i + 1, i + 1, i };
          const int cj[4] = { j, j, j + 1, j + 1 };
          for (std::size_t k = 0; k < 4; ++k)
          {
            double du[3], dv[3];
            surface.Evaluate(grid.U(ci[k]), grid.V(cj[k]), c[k].data(), du, dv);
          }
          return c;
        };
        report.Quality = MeasureQuality(planar, grid, QualityOptions(), points.data(), corners);
        report.QualityMeasured = true;
      },
      mesh.Points);
    clock.Done("measure angles");
  }
  return true;
}

} // namespace

std::size_t SurfaceMesh::NumberOfTriangles() const
{
  return std::visit([](const auto& planar) { return planar.NumberOfTriangles(); }, this->Planar);
}

std::size_t SurfaceMesh::NumberOfPoints() const
{
  return std::visit([](const auto& points) { return points.size() / 3; }, this->Points);
}

bool SampleTrimCurves(const Surface& surface, const std::vector<CurveLoop>& curveLoops,
  const MeshOptions& options, std::vector<Loop>& loops, Diagnostics& diagnostics,
  const Lattice* grid)
{
  if (curveLoops.empty())
  {
    return true;
  }
  const double size = SurfaceSize(surface, options.Domain);
  const double tolerance = std::max(tolerance::TrimCurveFloor * size,
    options.ChordalTolerance > 0.0 ? options.ChordalTolerance : tolerance::TrimCurveDefault * size);
  SampleCurveLoops(curveLoops, surface, options.Domain, tolerance, loops, diagnostics,
    options.CutCellMinimumAngle > 0.0 ? grid : nullptr);
  return diagnostics.Ok();
}

void ChooseLattice(
  const Surface& surface, const MeshOptions& options, bool trimmed, MeshReport& report)
{
  report.NU = options.NU;
  report.NV = options.NV;
  report.LatticeChosen = options.ChordalTolerance > 0.0 || options.MaximumEdgeLength > 0.0;
  if (!report.LatticeChosen)
  {
    return;
  }
  DensityRequest request;
  request.ChordalTolerance = options.ChordalTolerance;
  request.MaximumEdgeLength = options.MaximumEdgeLength;
  // Without trims no node is snapped, and the bound need not allow for it.
  request.NodeSnapFraction = trimmed ? options.NodeSnapFraction : 0.0;
  request.Untrimmed = !trimmed;
  request.MaximumResolution = options.MaximumResolution;
  report.Density = ChooseDensity(surface, options.Domain, request);
  report.NU = report.Density.NU;
  report.NV = report.Density.NV;
  if (report.Density.Capped)
  {
    CappedWarning(options, report.Density, report.Messages);
  }
}

template<typename Index>
void EvaluateSurface(const Surface& surface, const BasicPlanarMesh<Index>& planar,
  const MeshOptions& options, SurfaceMesh& mesh, const Lattice* latticeNodes)
{
  // Without planar points: the nodes of the piece's lines of `latticeNodes`.
  const RowBand band =
    latticeNodes ? PieceRows(options.Piece, options.NumberOfPieces, latticeNodes->NV()) : RowBand();
  const std::size_t n = !latticeNodes ? planar.Points.size()
    : band.End == band.Begin          ? 0
                                      : static_cast<std::size_t>(latticeNodes->NU() + 1) *
      static_cast<std::size_t>(band.End - band.Begin + 1);
  const Span<const Vec2> uv(planar.Points.data(), planar.Points.size());
  if (options.Normals)
    mesh.Normals.resize(3 * n, false); // faulted in by the threads that write them
  if (options.TextureCoordinates)
    mesh.TCoords.resize(2 * n, false);
  auto assemble = [&](auto& points)
  {
    using Real = typename std::decay_t<decltype(points)>::value_type;
    points.resize(3 * n, false);
    SurfacePointBuffers<Real> out;
    out.Points = points.data();
    out.Normals = options.Normals ? mesh.Normals.data() : nullptr;
    out.TCoords = options.TextureCoordinates ? mesh.TCoords.data() : nullptr;
    if (latticeNodes && n > 0)
      AssembleLatticePoints(surface, *latticeNodes, band.Begin, band.End, out, options.ParallelFor);
    else if (!latticeNodes)
      AssembleSurfacePoints(surface, uv, options.Domain, out, options.ParallelFor);
  };
  if (options.SinglePrecisionPoints)
    assemble(mesh.Points.emplace<Buffer<float>>());
  else
    assemble(mesh.Points.emplace<Buffer<double>>());
}

bool MeshTrimmedSurface(const Surface& surface, const TrimInput& trims, const MeshOptions& options,
  SurfaceMesh& mesh, MeshReport& report)
{
  mesh = SurfaceMesh();
  report = MeshReport();
  StageClock clock(report);
  if (!options.Validate(report.Messages))
  {
    return false;
  }
  // The lattice first, so that trim curve samples can keep clear of its lines.
  ChooseLattice(surface, options, !trims.Loops.empty() || !trims.CurveLoops.empty(), report);
  clock.Done("choose lattice");
  std::vector<Loop> loops = trims.Loops;
  const Lattice grid(options.Domain, report.NU, report.NV);
  if (!SampleTrimCurves(surface, trims.CurveLoops, options, loops, report.Messages, &grid))
  {
    return false;
  }
  clock.Done("sample trim curves");
  // 32-bit ids and cell indices where they fit: half the memory, and faster.
  const bool ok =
    FitsInt32(report.NU, report.NV, loops,
      options.CutCellMinimumAngle > 0.0 ? options.CutCellPointsPerVertex : 0.0, &options.Domain)
    ? MeshWithIndex<std::int32_t>(surface, loops, options, grid, mesh, report, clock)
    : MeshWithIndex<std::int64_t>(surface, loops, options, grid, mesh, report, clock);
  if (!ok)
  {
    mesh = SurfaceMesh();
    return false;
  }
  if (options.Progress)
  {
    options.Progress(1.0);
  }
  return true;
}

template void EvaluateSurface(const Surface&, const BasicPlanarMesh<std::int32_t>&,
  const MeshOptions&, SurfaceMesh&, const Lattice*);
template void EvaluateSurface(const Surface&, const BasicPlanarMesh<std::int64_t>&,
  const MeshOptions&, SurfaceMesh&, const Lattice*);

} // namespace lattice
