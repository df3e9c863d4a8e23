#include "MeshMeasures.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lattice
{

namespace
{

// The squared distance from p to the surface near (u, v): Gauss-Newton steps on
// |S(u,v) - p|^2 within the domain, starting from d2 = |S(u,v) - p|^2; the smallest seen, or
// as soon as it is no more than `enough` (it cannot then raise the triangle's largest).
double FootDistance2(const Surface& surface, const Domain& domain, const double p[3], double u,
  double v, double d2, double enough)
{
  double best = d2;
  for (int step = 0; step < 16 && best > enough; ++step)
  {
    double s[3], su[3], sv[3];
    SurfaceDerivatives(surface, domain, u, v, s, su, sv);
    const double r[3] = { p[0] - s[0], p[1] - s[1], p[2] - s[2] };
    best = std::min(best, r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double e = su[0] * su[0] + su[1] * su[1] + su[2] * su[2];
    const double f = su[0] * sv[0] + su[1] * sv[1] + su[2] * sv[2];
    const double g = sv[0] * sv[0] + sv[1] * sv[1] + sv[2] * sv[2];
    const double ru = su[0] * r[0] + su[1] * r[1] + su[2] * r[2];
    const double rv = sv[0] * r[0] + sv[1] * r[1] + sv[2] * r[2];
    const double det = e * g - f * f;
    if (!(det > 1e-300) || !std::isfinite(det))
      break;
    const double du = (g * ru - f * rv) / det, dv = (e * rv - f * ru) / det;
    u = std::clamp(u + du, domain.u0, domain.u1);
    v = std::clamp(v + dv, domain.v0, domain.v1);
    if (std::abs(du) + std::abs(dv) <= 1e-14 * (1.0 + std::abs(u) + std::abs(v)))
      break;
  }
  return best;
}

template<typename Index>
void MeasureRange(const Surface& surface, const Domain& domain, const BasicPlanarMesh<Index>& mesh,
  std::size_t begin, std::size_t end, double* deviation, double* edge, bool toSurface)
{
  for (std::size_t t = begin; t < end; ++t)
  {
    Vec2 uv[3];
    double corner[3][3];
    for (int k = 0; k < 3; ++k)
    {
      uv[k] = mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + k])];
      double du[3], dv[3];
      SurfaceDerivatives(surface, domain, uv[k].u, uv[k].v, corner[k], du, dv);
    }
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double* a = corner[k];
      const double* b = corner[(k + 1) % 3];
      longest = std::max(longest,
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2])));
    }
    double worst = 0.0;
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; i + j <= 4; ++j)
      {
        const int k = 4 - i - j;
        if (i == 4 || j == 4 || k == 4)
          continue; // a corner: on the surface
        const double w[3] = { i / 4.0, j / 4.0, k / 4.0 };
        const double u = w[0] * uv[0].u + w[1] * uv[1].u + w[2] * uv[2].u;
        const double v = w[0] * uv[0].v + w[1] * uv[1].v + w[2] * uv[2].v;
        double flat[3];
        for (int c = 0; c < 3; ++c)
          flat[c] = w[0] * corner[0][c] + w[1] * corner[1][c] + w[2] * corner[2][c];
        double distance = 0.0;
        if (surface.DistanceTo(flat, distance))
        {
          worst = std::max(worst, distance * distance);
          continue;
        }
        double s[3], du[3], dv[3];
        SurfaceDerivatives(surface, domain, u, v, s, du, dv);
        double d2 = 0.0;
        for (int c = 0; c < 3; ++c)
          d2 += (flat[c] - s[c]) * (flat[c] - s[c]);
        if (toSurface && d2 > worst)
          d2 = FootDistance2(surface, domain, flat, u, v, d2, worst);
        worst = std::max(worst, d2);
      }
    deviation[t] = std::sqrt(worst);
    edge[t] = longest;
  }
}

}

template<typename Index>
DeviationSummary MeasureChordalDeviation(const Surface& surface, const Domain& domain,
  const BasicPlanarMesh<Index>& mesh, float* perTriangle, const ParallelFor& parallel,
  bool toSurface)
{
  const std::size_t n = mesh.NumberOfTriangles();
  std::vector<double> deviation(n), edge(n);
  const ParallelFor serial;
  RunParallel(surface.IsThreadSafe() ? parallel : serial, n, 1024,
    [&](std::size_t begin, std::size_t end)
    { MeasureRange(surface, domain, mesh, begin, end, deviation.data(), edge.data(), toSurface); });
  // Summed in triangle order, so that the mean does not depend on the thread count.
  DeviationSummary summary;
  summary.Triangles = n;
  double sum = 0.0;
  for (std::size_t t = 0; t < n; ++t)
  {
    summary.Max = std::max(summary.Max, deviation[t]);
    summary.MaxEdgeLength = std::max(summary.MaxEdgeLength, edge[t]);
    sum += deviation[t];
    if (perTriangle)
      perTriangle[t] = static_cast<float>(deviation[t]);
  }
  summary.Mean = n > 0 ? sum / static_cast<double>(n) : 0.0;
  return summary;
}

template DeviationSummary MeasureChordalDeviation<std::int32_t>(const Surface&, const Domain&,
  const BasicPlanarMesh<std::int32_t>&, float*, const ParallelFor&, bool);
template DeviationSummary MeasureChordalDeviation<std::int64_t>(const Surface&, const Domain&,
  const BasicPlanarMesh<std::int64_t>&, float*, const ParallelFor&, bool);

template<typename Real, typename Index>
void MeasureMinimumAngles(const Real* points, const Index* triangles, std::size_t count, float* out)
{
  const double toDegrees = 180.0 / 3.14159265358979323846;
  for (std::size_t t = 0; t < count; ++t)
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        p[k][c] =
          static_cast<double>(points[3 * static_cast<std::size_t>(triangles[3 * t + k]) + c]);
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k)
    {
      const double* a = p[k];
      const double* b = p[(k + 1) % 3];
      const double* c = p[(k + 2) % 3];
      const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
                   cz = e1[0] * e2[1] - e1[1] * e2[0];
      const double dot = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
      smallest =
        std::min(smallest, std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * toDegrees);
    }
    out[t] = static_cast<float>(smallest);
  }
}

template void MeasureMinimumAngles(const float*, const std::int32_t*, std::size_t, float*);
template void MeasureMinimumAngles(const float*, const std::int64_t*, std::size_t, float*);
template void MeasureMinimumAngles(const double*, const std::int32_t*, std::size_t, float*);
template void MeasureMinimumAngles(const double*, const std::int64_t*, std::size_t, float*);

} // namespace lattice
