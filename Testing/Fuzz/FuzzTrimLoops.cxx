// Fuzz target over the loop input of the lattice triangulation. Bytes become a lattice
// resolution and loops whose coordinates lie on a coarse grid (so that vertices on lattice
// lines, shared points, overlaps and crossings are frequent). The run must not crash, hang or
// trip a sanitizer, and the mesh must be sane: valid ids, positive-area counter-clockwise
// triangles whose total area is the loops' even-odd area (computed independently, by slabs).
#include "MeshChecks.h"
#include "Predicates.h"
#include "TriangulateDomain.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 3)
  {
    return 0;
  }
  lattice::MeshOptions options;
  options.NU = 1 + data[0] % 24;
  options.NV = 1 + data[1] % 24;
  const int grid = 1 + data[2] % 32; // coordinates are multiples of 1/grid
  std::vector<lattice::Loop> loops(1);
  for (std::size_t k = 3; k + 1 < size; k += 2)
  {
    if (data[k] == 0xff && data[k + 1] == 0xff)
    {
      loops.emplace_back(); // next loop
      continue;
    }
    const double u = static_cast<double>(data[k] % (grid + 1)) / grid;
    const double v = static_cast<double>(data[k + 1] % (grid + 1)) / grid;
    loops.back().Points.push_back({ u, v });
  }
  lattice::PlanarMesh mesh;
  lattice::Diagnostics diagnostics;
  lattice::TriangulateDomain(options, loops, mesh, diagnostics);
  if (!diagnostics.Ok())
  {
    if (mesh.NumberOfTriangles() != 0)
    {
      std::fprintf(stderr, "error with a non-empty mesh\n");
      std::abort();
    }
    return 0;
  }
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    lattice::Vec2 p[3];
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t id = mesh.Triangles[3 * t + k];
      if (id < 0 || static_cast<std::size_t>(id) >= mesh.Points.size())
      {
        std::fprintf(stderr, "invalid point id\n");
        std::abort();
      }
      p[k] = mesh.Points[static_cast<std::size_t>(id)];
    }
    const double a = 0.5 * lattice::Orient(p[0], p[1], p[2]);
    if (!(a > 0.0))
    {
      std::fprintf(stderr, "triangle %zu has area %g\n", t, a);
      std::abort();
    }
    area += a;
  }
  // Distinct coordinates differ by at least 1/32, so no point merging changes the region.
  const double expected = std::abs(meshchecks::EvenOddArea(loops));
  if (std::abs(area - expected) > 1e-9)
  {
    std::fprintf(stderr, "mesh area %.17g, even-odd area of the loops %.17g\n", area, expected);
    std::abort();
  }
  return 0;
}
