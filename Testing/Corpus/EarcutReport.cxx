// earcut-report: the earcut fixtures (../shared/corpus/earcut, mapbox/earcut's test suite) as
// trim loops on the plane, every fixture at several lattice resolutions, checked with the same
// invariants as the generated tests (even-odd area computed independently); prints each case
// that is not exact, the count and the minimum-angle distribution.
//   usage: earcut-report FIXTURE_DIR [MIN_EXACT]
// With MIN_EXACT the exit status is 1 when fewer cases are exact and 77 (skipped) when the
// corpus is missing. Rings with fewer than 3 distinct points (steiner's single-point holes,
// issue107's two-point ring) are dropped with a warning and the other rings meshed: the case is
// then checked against the even-odd area of all rings (the dropped ones have none).
#include "EarcutFixtures.h"
#include "MeshChecks.h"
#include "TriangulateDomain.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using lattice::Loop;
using lattice::Vec2;

int main(int argc, char* argv[])
{
  if (argc < 2 || argc > 3)
  {
    std::cerr << "usage: earcut-report EARCUT_FIXTURE_DIR [MIN_EXACT]\n";
    return 2;
  }
  if (!fs::is_directory(argv[1]))
  {
    std::cerr << "earcut-report: no fixtures at " << argv[1] << "\n";
    return 77;
  }
  const int minExact = argc == 3 ? std::atoi(argv[2]) : 0;
  const std::vector<earcut::Fixture> fixtures = earcut::LoadFixtures(argv[1]);
  int cases = 0, exact = 0;
  std::vector<double> angles; // minimum angle of every triangle at 64 x 64, exact cases only
  double worst = 180.0;
  std::string worstName;
  for (const earcut::Fixture& f : fixtures)
  {
    const double area = meshchecks::EvenOddArea(f.Loops);
    for (int n : { 1, 7, 64, 300 })
    {
      lattice::MeshOptions options;
      options.Domain = f.Box();
      options.NU = options.NV = n;
      lattice::PlanarMesh mesh;
      lattice::Diagnostics d;
      lattice::TriangulateDomain(options, f.Loops, mesh, d);
      ++cases;
      bool ok = d.Ok();
      std::string why = ok ? "" : d.Errors.front();
      if (!ok)
      {
        ++cases;
        std::cout << f.Name << " at " << n << "x" << n << ": unexpected error: " << why << "\n";
        continue;
      }
      if (ok && d.Ok())
      {
        const auto r = meshchecks::CheckMesh(mesh, options.Domain, n, n, f.Loops, area, true);
        ok = r.Failures.empty() || (area == 0.0 && mesh.NumberOfTriangles() == 0);
        why = r.Failures.empty() ? "" : r.Failures.front();
      }
      exact += ok ? 1 : 0;
      if (ok && d.Ok() && n == 64)
      {
        for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
        {
          double smallest = 180.0;
          for (int k = 0; k < 3; ++k)
          {
            const Vec2 a = mesh.Points[mesh.Triangles[3 * t + k]];
            const Vec2 b = mesh.Points[mesh.Triangles[3 * t + (k + 1) % 3]];
            const Vec2 c = mesh.Points[mesh.Triangles[3 * t + (k + 2) % 3]];
            const double cross = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
            const double dot = (b.u - a.u) * (c.u - a.u) + (b.v - a.v) * (c.v - a.v);
            smallest = std::min(smallest, std::atan2(std::abs(cross), dot) * 57.29577951308232);
          }
          angles.push_back(smallest);
          if (smallest < worst)
          {
            worst = smallest;
            worstName = f.Name;
          }
        }
      }
      if (!ok)
        std::cout << f.Name << " at " << n << "x" << n << ": " << why << "\n";
    }
  }
  std::cout << "earcut fixtures: " << exact << " of " << cases << " cases exact\n";
  if (!angles.empty())
  {
    std::sort(angles.begin(), angles.end());
    const auto under10 = std::lower_bound(angles.begin(), angles.end(), 10.0) - angles.begin();
    std::cout << "minimum angle at 64 x 64 over " << angles.size() << " triangles: min "
              << angles.front() << ", 1st percentile " << angles[angles.size() / 100] << ", median "
              << angles[angles.size() / 2] << ", under 10 degrees "
              << 100.0 * static_cast<double>(under10) / static_cast<double>(angles.size())
              << " % (smallest in " << worstName << ")\n";
  }
  return exact >= minExact ? 0 : 1;
}
