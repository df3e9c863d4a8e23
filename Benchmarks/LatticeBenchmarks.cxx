// Triangles per second: vtkTrimmedSurfaceTriangulator against vtkParametricFunctionSource on
// the same untrimmed torus, and the planar core alone on a trimmed domain.
//   ./bin/LatticeBenchmarks --benchmark_filter=Torus
#include "LatticeTriangulator.h"
#include "vtkTrimmedSurfaceTriangulator.h"

#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyData.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace
{
void TorusLattice(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> f;
  f->SetParametricFunction(torus);
  f->SetResolution(n, n);
  f->SetNumberOfThreads(threads);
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
  lattice::TriangulationOptions options;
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

BENCHMARK(TorusLattice)
  ->Args({ 500, 1 })
  ->Args({ 2000, 1 })
  ->Args({ 2000, 0 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(TorusParametricFunctionSource)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(PlanarTrimmedCore)->Arg(64)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
