// earcut-report: the earcut fixtures (../shared/corpus/earcut, mapbox/earcut's test suite) as
// trim loops on the plane, every fixture at several lattice resolutions (1, 7, 16, 64 and 300
// cells a side, and 97 x 61), checked with the same invariants as the generated tests (even-odd
// area computed independently); prints each case that is not exact, the count, and a quality
// table at 16 x 16, 64 x 64 and 97 x 61 (TriangleQuality.h): triangles, % under 10 degrees,
// % under 10 degrees not forced by the input, 1st percentile and median of the smallest angle,
// the worst input by % not forced, and the wall time of meshing every fixture at that lattice;
// then the share of triangles each forcing clause applies to.
//   usage: earcut-report FIXTURE_DIR [MIN_EXACT] [--cut-cell-angle A] [--max-not-forced P]
//                        [--repeat N]
// With MIN_EXACT the exit status is 1 when fewer cases are exact, and 77 (skipped) when the
// corpus is missing. --cut-cell-angle sets MeshOptions::CutCellMinimumAngle (0 = refinement
// off), to compare before and after in one session. With --max-not-forced the exit status is
// also 1 when any input at the three quality lattices has more than P % of its triangles under
// 10 degrees and not forced, and each such input is listed. --repeat N meshes every case N
// times and takes the fastest (machines with noisy neighbours). Rings with fewer than 3 distinct
// points (steiner's single-point holes, issue107's two-point ring) are dropped with a warning and
// the other rings meshed: the case is then checked against the even-odd area of all rings (the
// dropped ones have none).
#include "EarcutFixtures.h"
#include "MeshChecks.h"
#include "TriangleQuality.h"
#include "TriangulateDomain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

struct Resolution
{
  int NU, NV;
  bool Quality; // in the quality table
};

struct QualityRow
{
  lattice::QualityReport All; // with the angles, for the percentiles
  double Seconds = 0.0;       // meshing only
  double WorstShare = -1.0;
  std::string WorstName;
};

int Usage()
{
  std::cerr << "usage: earcut-report FIXTURE_DIR [MIN_EXACT] [--cut-cell-angle A] "
               "[--max-not-forced P] [--repeat N]\n";
  return 2;
}

bool ReadNumber(const char* text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

} // namespace

int main(int argc, char* argv[])
{
  std::string dir;
  int minExact = 0;
  double cutCellAngle = -1.0; // < 0: the options' default
  double maxNotForced = -1.0; // < 0: no limit
  bool haveMin = false;
  int repeat = 1;
  for (int a = 1; a < argc; ++a)
  {
    const bool angle = std::strcmp(argv[a], "--cut-cell-angle") == 0;
    const bool limit = std::strcmp(argv[a], "--max-not-forced") == 0;
    if (std::strcmp(argv[a], "--repeat") == 0)
    {
      double r = 0.0;
      if (a + 1 >= argc || !ReadNumber(argv[a + 1], r) || r < 1.0 || r > 1000.0 ||
        r != std::floor(r))
        return Usage();
      repeat = static_cast<int>(r);
      ++a;
    }
    else if (angle || limit)
    {
      if (a + 1 >= argc || !ReadNumber(argv[a + 1], angle ? cutCellAngle : maxNotForced) ||
        (angle ? cutCellAngle : maxNotForced) < 0.0)
        return Usage();
      ++a;
    }
    else if (dir.empty())
      dir = argv[a];
    else if (!haveMin)
    {
      double m = 0.0;
      if (!ReadNumber(argv[a], m))
        return Usage();
      minExact = static_cast<int>(m);
      haveMin = true;
    }
    else
      return Usage();
  }
  if (dir.empty())
    return Usage();
  if (!fs::is_directory(dir))
  {
    std::cerr << "earcut-report: no fixtures at " << dir << "\n";
    return 77;
  }
  const std::vector<earcut::Fixture> fixtures = earcut::LoadFixtures(dir);
  const Resolution resolutions[] = { { 1, 1, false }, { 7, 7, false }, { 16, 16, true },
    { 64, 64, true }, { 97, 61, true }, { 300, 300, false } };
  std::vector<QualityRow> rows(std::size(resolutions));
  lattice::QualityOptions quality;
  quality.KeepAngles = true;
  int cases = 0, exact = 0;
  std::ostringstream overLimit; // inputs above --max-not-forced
  for (const earcut::Fixture& f : fixtures)
  {
    const double area = meshchecks::EvenOddArea(f.Loops);
    for (std::size_t r = 0; r < std::size(resolutions); ++r)
    {
      const Resolution& res = resolutions[r];
      lattice::MeshOptions options;
      options.Domain = f.Box();
      options.NU = res.NU;
      options.NV = res.NV;
      if (cutCellAngle >= 0.0)
        options.CutCellMinimumAngle = cutCellAngle;
      lattice::PlanarMesh mesh;
      lattice::Diagnostics d;
      double fastest = 0.0;
      for (int k = 0; k < repeat; ++k)
      {
        mesh = lattice::PlanarMesh();
        d = lattice::Diagnostics();
        const auto start = std::chrono::steady_clock::now();
        lattice::TriangulateDomain(options, f.Loops, mesh, d);
        const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        fastest = k == 0 ? seconds : std::min(fastest, seconds);
      }
      rows[r].Seconds += fastest;
      ++cases;
      const std::string at =
        f.Name + " at " + std::to_string(res.NU) + "x" + std::to_string(res.NV);
      if (!d.Ok())
      {
        std::cout << at << ": unexpected error: " << d.Errors.front() << "\n";
        continue;
      }
      const auto check =
        meshchecks::CheckMesh(mesh, options.Domain, res.NU, res.NV, f.Loops, area, true);
      const bool ok = check.Failures.empty() || (area == 0.0 && mesh.NumberOfTriangles() == 0);
      exact += ok ? 1 : 0;
      if (!ok)
        std::cout << at << ": " << check.Failures.front() << "\n";
      if (res.Quality)
      {
        const lattice::Lattice grid(options.Domain, res.NU, res.NV);
        const lattice::QualityReport q = lattice::MeasureQuality(mesh, grid, quality);
        if (maxNotForced >= 0.0 && q.ShareSmallNotForced() > maxNotForced)
          overLimit << "  " << at << ": " << std::fixed << std::setprecision(3)
                    << q.ShareSmallNotForced() << " % not forced\n"
                    << std::defaultfloat;
        if (q.ShareSmallNotForced() > rows[r].WorstShare)
        {
          rows[r].WorstShare = q.ShareSmallNotForced();
          rows[r].WorstName = f.Name;
        }
        lattice::Merge(rows[r].All, q);
      }
    }
  }
  std::cout << "earcut fixtures: " << exact << " of " << cases << " cases exact\n";
  lattice::MeshOptions defaults;
  std::cout << "quality (CutCellMinimumAngle "
            << (cutCellAngle >= 0.0 ? cutCellAngle : defaults.CutCellMinimumAngle)
            << "; every fixture meshed without error; smallest angles in degrees; time: meshing "
               "all fixtures, s)\n";
  std::cout << std::left << std::setw(8) << "lattice" << std::right << std::setw(10) << "triangles"
            << std::setw(10) << "% <10" << std::setw(18) << "% <10 not forced" << std::setw(9)
            << "1st pct" << std::setw(9) << "median" << std::setw(9) << "time"
            << "  worst input (% not forced)\n";
  bool withinLimit = true;
  for (std::size_t r = 0; r < std::size(resolutions); ++r)
  {
    if (!resolutions[r].Quality)
      continue;
    const QualityRow& row = rows[r];
    const lattice::QualityReport& q = row.All;
    std::ostringstream name;
    name << resolutions[r].NU << "x" << resolutions[r].NV;
    std::cout << std::left << std::setw(8) << name.str() << std::right << std::setw(10)
              << q.Triangles << std::fixed << std::setprecision(3) << std::setw(10)
              << q.ShareSmall() << std::setw(18) << q.ShareSmallNotForced() << std::setprecision(2)
              << std::setw(9) << q.Percentile1 << std::setw(9) << q.Median << std::setw(9)
              << row.Seconds << "  " << row.WorstName << " (" << std::setprecision(3)
              << row.WorstShare << ")\n"
              << std::defaultfloat;
    if (maxNotForced >= 0.0 && row.WorstShare > maxNotForced)
      withinLimit = false;
  }
  std::cout << "forced small triangles by clause, % of all triangles:";
  for (std::size_t r = 0; r < std::size(resolutions); ++r)
  {
    const lattice::QualityReport& q = rows[r].All;
    if (!resolutions[r].Quality || q.Triangles == 0)
      continue;
    const double all = static_cast<double>(q.Triangles) / 100.0;
    std::cout << "  " << resolutions[r].NU << "x" << resolutions[r].NV << ": (a) sharp "
              << static_cast<double>(q.ForcedBySharpCorner) / all << ", (b) near "
              << static_cast<double>(q.ForcedByNearVertex) / all << ", (c) aspect "
              << static_cast<double>(q.ForcedByCellAspect) / all << ";";
  }
  std::cout << "\n";
  if (!withinLimit)
    std::cout << "inputs with more than " << maxNotForced
              << " % of their triangles under 10 degrees and not forced:\n"
              << overLimit.str();
  return exact >= minExact && withinLimit ? 0 : 1;
}
