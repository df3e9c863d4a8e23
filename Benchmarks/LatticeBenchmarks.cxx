// Triangles per second: vtkTrimmedSurfaceTriangulator against vtkParametricFunctionSource on
// the same untrimmed torus, and the planar core alone on a trimmed domain.
//   ./bin/LatticeBenchmarks --benchmark_filter=Torus
#include "TriangulateDomain.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "Nurbs.h"
#include "NurbsShapes.h"
#include "vtkParametricNURBSSurface.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace
{
// The torus at state.range(0)^2 cells on state.range(1) threads, trimmed by `trims` when given.
void MeshTorus(benchmark::State& state, vtkPolyData* trims)
{
  const int n = static_cast<int>(state.range(0));
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(torus);
  if (trims)
  {
    f->SetInputData(trims);
    f->SetTrimCoordinatesToNormalized();
  }
  f->SetResolution(n, n);
  f->SetNumberOfThreads(static_cast<int>(state.range(1)));
  vtkIdType triangles = 0;
  for (auto _ : state)
  {
    f->Modified();
    f->Update();
    triangles = f->GetOutput()->GetNumberOfCells();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles/s"] = benchmark::Counter(
    static_cast<double>(triangles) * state.iterations(), benchmark::Counter::kIsRate);
}

void TorusLattice(benchmark::State& state)
{
  MeshTorus(state, nullptr);
}

// The torus trimmed by a disk with two holes (normalised coordinates), as in
// Benchmarks/scaling.py's trimmed rows: cut cells, clipping and refinement on top of the lattice.
vtkSmartPointer<vtkPolyData> DiskWithHoles()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  auto circle = [&](double cu, double cv, double r, int n, bool clockwise)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    lines->InsertNextCell(n + 1);
    for (int k = 0; k < n; ++k)
    {
      const double a = (clockwise ? -2.0 : 2.0) * 3.14159265358979323846 * k / n;
      lines->InsertCellPoint(
        points->InsertNextPoint(cu + r * std::cos(a), cv + r * std::sin(a), 0));
    }
    lines->InsertCellPoint(first);
  };
  circle(0.5, 0.5, 0.45, 400, false);
  circle(0.35, 0.55, 0.12, 120, true);
  circle(0.65, 0.4, 0.08, 90, true);
  auto loops = vtkSmartPointer<vtkPolyData>::New();
  loops->SetPoints(points);
  loops->SetLines(lines);
  return loops;
}

void TrimmedTorusLattice(benchmark::State& state)
{
  MeshTorus(state, DiskWithHoles());
}

void TorusParametricFunctionSource(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(n);
  source->SetVResolution(n);
  vtkIdType triangles = 0;
  for (auto _ : state)
  {
    source->Modified();
    source->Update();
    triangles = source->GetOutput()->GetNumberOfCells();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles/s"] = benchmark::Counter(
    static_cast<double>(triangles) * state.iterations(), benchmark::Counter::kIsRate);
}

void PlanarTrimmedCore(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  std::vector<lattice::Loop> loops(2);
  for (int k = 0; k < 400; ++k)
  {
    const double a = 2 * 3.14159265358979 * k / 400;
    loops[0].Points.push_back({ 0.5 + 0.45 * std::cos(a), 0.5 + 0.45 * std::sin(a) });
    loops[1].Points.push_back({ 0.4 + 0.2 * std::cos(-a), 0.45 + 0.2 * std::sin(-a) });
  }
  lattice::MeshOptions options;
  options.NU = n;
  options.NV = n;
  lattice::PlanarMesh mesh;
  for (auto _ : state)
  {
    lattice::Diagnostics d;
    lattice::TriangulateDomain(options, loops, mesh, d);
    benchmark::DoNotOptimize(mesh.Triangles.data());
  }
  state.counters["triangles/s"] =
    benchmark::Counter(static_cast<double>(mesh.NumberOfTriangles()) * state.iterations(),
      benchmark::Counter::kIsRate);
}
}

// NURBS surface points: the lattice's tensor-product grid evaluation against one general
// evaluation per point (what vtkParametricFunctionSource does through Evaluate).
void NurbsGridEvaluation(benchmark::State& state)
{
  const lattice::NurbsSurface s(
    state.range(1) ? lattice::NurbsTorus(1.0, 0.3) : lattice::NurbsBicubicPatch());
  const int n = static_cast<int>(state.range(0));
  std::vector<double> us(static_cast<std::size_t>(n) + 1), vs(us.size());
  for (int k = 0; k <= n; ++k)
    us[static_cast<std::size_t>(k)] = vs[static_cast<std::size_t>(k)] = static_cast<double>(k) / n;
  std::vector<double> p(3 * us.size() * vs.size()), du(p.size()), dv(p.size());
  for (auto _ : state)
  {
    s.EvaluateGrid(us, vs, p.data(), du.data(), dv.data());
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["points/s"] = benchmark::Counter(
    static_cast<double>(us.size() * vs.size()) * state.iterations(), benchmark::Counter::kIsRate);
}

void NurbsPointEvaluation(benchmark::State& state)
{
  const lattice::NurbsSurface s(
    state.range(1) ? lattice::NurbsTorus(1.0, 0.3) : lattice::NurbsBicubicPatch());
  const int n = static_cast<int>(state.range(0));
  std::vector<double> p(3 * static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n + 1));
  std::vector<double> du(p.size()), dv(p.size());
  for (auto _ : state)
  {
    std::size_t k = 0;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i, k += 3)
        s.Evaluate(static_cast<double>(i) / n, static_cast<double>(j) / n, &p[k], &du[k], &dv[k]);
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["points/s"] = benchmark::Counter(
    static_cast<double>(p.size() / 3) * state.iterations(), benchmark::Counter::kIsRate);
}

// The whole filter on a NURBS torus against vtkParametricFunctionSource on the same function.
void NurbsTorusLattice(benchmark::State& state)
{
  vtkNew<vtkParametricNURBSSurface> torus;
  torus->SetToTorus(1.0, 0.3);
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(torus);
  f->SetResolution(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)));
  vtkIdType triangles = 0;
  for (auto _ : state)
  {
    f->Modified();
    f->Update();
    triangles = f->GetOutput()->GetNumberOfCells();
  }
  state.counters["triangles/s"] = benchmark::Counter(
    static_cast<double>(triangles) * state.iterations(), benchmark::Counter::kIsRate);
}

void NurbsTorusParametricFunctionSource(benchmark::State& state)
{
  vtkNew<vtkParametricNURBSSurface> torus;
  torus->SetToTorus(1.0, 0.3);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(static_cast<int>(state.range(0)));
  source->SetVResolution(static_cast<int>(state.range(0)));
  vtkIdType triangles = 0;
  for (auto _ : state)
  {
    source->Modified();
    source->Update();
    triangles = source->GetOutput()->GetNumberOfCells();
  }
  state.counters["triangles/s"] = benchmark::Counter(
    static_cast<double>(triangles) * state.iterations(), benchmark::Counter::kIsRate);
}

BENCHMARK(NurbsGridEvaluation)->Args({ 1000, 0 })->Args({ 1000, 1 })->Unit(benchmark::kMillisecond);
BENCHMARK(NurbsPointEvaluation)
  ->Args({ 1000, 0 })
  ->Args({ 1000, 1 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(NurbsTorusLattice)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(NurbsTorusParametricFunctionSource)->Arg(1000)->Unit(benchmark::kMillisecond);
// The scaling table's cases (Benchmarks/scaling.py runs them through the CLI with memory too):
// 250^2 to 4000^2 cells, 1 and 2 threads, untrimmed and trimmed, against VTK's source.
BENCHMARK(TorusLattice)
  ->ArgsProduct({ { 250, 1000, 2000, 4000 }, { 1, 2 } })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(TrimmedTorusLattice)
  ->ArgsProduct({ { 250, 1000, 2000, 4000 }, { 1, 2 } })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(TorusParametricFunctionSource)
  ->Arg(250)
  ->Arg(1000)
  ->Arg(2000)
  ->Arg(4000)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(PlanarTrimmedCore)->Arg(64)->Arg(1000)->Unit(benchmark::kMillisecond);
// Constrained Delaunay triangulation of one cell with n vertices: n/10 rings of 10 vertices
// (clockwise circles) inside a square whose bottom, left and right sides lie on the cell,
// plain and refined to 20 degrees; the growth is fitted to n log n.
//   ./bin/LatticeBenchmarks --benchmark_filter=CellCDT
#include "ConstrainedDelaunay.h"

namespace
{
void CellCDT(benchmark::State& state, bool refine)
{
  const int n = static_cast<int>(state.range(0));
  const int circles = n / 10;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(circles))));
  std::vector<lattice::Ring> rings(1);
  std::int64_t id = 0;
  auto add = [&id](lattice::Ring& r, double u, double v) { r.push_back({ id++, { u, v } }); };
  for (int k = 0; k < side; ++k)
    add(rings[0], static_cast<double>(k) / side, 0.0);
  for (int k = 0; k < side; ++k)
    add(rings[0], 1.0, 0.95 * k / side);
  add(rings[0], 1.0, 0.95);
  add(rings[0], 0.0, 0.95);
  for (int k = side - 1; k > 0; --k)
    add(rings[0], 0.0, 0.95 * k / side);
  const double step = 0.9 / side;
  for (int c = 0; c < circles; ++c)
  {
    lattice::Ring r;
    const int i = c / side, j = c % side;
    for (int k = 0; k < 10; ++k)
    {
      const double a = -2 * 3.14159265358979 * k / 10;
      add(r, 0.05 + (i + 0.5) * step + 0.3 * step * std::cos(a),
        0.03 + (j + 0.5) * step + 0.3 * step * std::sin(a));
    }
    rings.push_back(r);
  }
  std::vector<const lattice::Ring*> pointers;
  for (const auto& r : rings)
    pointers.push_back(&r);
  lattice::RefinementOptions options;
  options.MinimumAngle = refine ? 20.0 : 0.0;
  lattice::ConstrainedDelaunay cdt;
  lattice::Buffer<std::int64_t> triangles;
  std::vector<lattice::Vec2> points;
  bool ok = true;
  for (auto _ : state)
  {
    triangles.clear();
    points.clear();
    ok = cdt.Triangulate(pointers, { 0.0, 0.0, 1.0, 1.0 }, options, id, triangles, points) && ok;
    benchmark::DoNotOptimize(triangles.data());
  }
  if (!ok)
    state.SkipWithError("triangulation failed");
  state.SetComplexityN(n);
  state.counters["triangles"] = static_cast<double>(triangles.size() / 3);
  state.counters["steiner"] = static_cast<double>(points.size());
}
}
BENCHMARK_CAPTURE(CellCDT, plain, false)
  ->RangeMultiplier(10)
  ->Range(1000, 100000)
  ->Unit(benchmark::kMillisecond)
  ->Complexity(benchmark::oNLogN);
BENCHMARK_CAPTURE(CellCDT, refined, true)
  ->RangeMultiplier(10)
  ->Range(1000, 100000)
  ->Unit(benchmark::kMillisecond)
  ->Complexity(benchmark::oNLogN);
BENCHMARK_MAIN();
