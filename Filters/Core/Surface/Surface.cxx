#include "Surface.h"

#include "Memory.h"
#include "Tolerances.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lattice
{

void PlaneSurface::Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const
{
  p[0] = u;
  p[1] = v;
  p[2] = 0.0;
  du[0] = 1.0;
  du[1] = 0.0;
  du[2] = 0.0;
  dv[0] = 0.0;
  dv[1] = 1.0;
  dv[2] = 0.0;
}

void SurfaceDerivatives(
  const Surface& s, const Domain& d, double u, double v, double p[3], double du[3], double dv[3])
{
  s.Evaluate(u, v, p, du, dv);
  if (s.HasDerivatives())
  {
    return;
  }
  // Central differences, one-sided at the domain border.
  const double hu = tolerance::FirstDerivativeStep * (d.u1 - d.u0);
  const double hv = tolerance::FirstDerivativeStep * (d.v1 - d.v0);
  double a[3], b[3], scratch0[3], scratch1[3];
  const double ua = std::max(d.u0, u - hu), ub = std::min(d.u1, u + hu);
  s.Evaluate(ua, v, a, scratch0, scratch1);
  s.Evaluate(ub, v, b, scratch0, scratch1);
  for (int k = 0; k < 3; ++k)
  {
    du[k] = (b[k] - a[k]) / (ub - ua);
  }
  const double va = std::max(d.v0, v - hv), vb = std::min(d.v1, v + hv);
  s.Evaluate(u, va, a, scratch0, scratch1);
  s.Evaluate(u, vb, b, scratch0, scratch1);
  for (int k = 0; k < 3; ++k)
  {
    dv[k] = (b[k] - a[k]) / (vb - va);
  }
}

void SurfaceSecondDerivatives(const Surface& s, const Domain& d, double u, double v, double duu[3],
  double duv[3], double dvv[3])
{
  if (s.HasSecondDerivatives())
  {
    s.EvaluateSecond(u, v, duu, duv, dvv);
    return;
  }
  // Differences of first derivatives; steps of 1e-4 of the domain balance truncation against
  // the rounding of first derivatives that are themselves differences.
  const double hu = tolerance::SecondDerivativeStep * (d.u1 - d.u0);
  const double hv = tolerance::SecondDerivativeStep * (d.v1 - d.v0);
  double p[3], du0[3], dv0[3], du1[3], dv1[3];
  const double ua = std::max(d.u0, u - hu), ub = std::min(d.u1, u + hu);
  SurfaceDerivatives(s, d, ua, v, p, du0, dv0);
  SurfaceDerivatives(s, d, ub, v, p, du1, dv1);
  for (int k = 0; k < 3; ++k)
  {
    duu[k] = (du1[k] - du0[k]) / (ub - ua);
    duv[k] = 0.5 * (dv1[k] - dv0[k]) / (ub - ua);
  }
  const double va = std::max(d.v0, v - hv), vb = std::min(d.v1, v + hv);
  SurfaceDerivatives(s, d, u, va, p, du0, dv0);
  SurfaceDerivatives(s, d, u, vb, p, du1, dv1);
  for (int k = 0; k < 3; ++k)
  {
    dvv[k] = (dv1[k] - dv0[k]) / (vb - va);
    duv[k] += 0.5 * (du1[k] - du0[k]) / (vb - va);
  }
}

namespace
{

// Unit S_u x S_v; false when it vanishes relative to the derivatives' size.
bool UnitNormal(const double du[3], const double dv[3], double n[3])
{
  n[0] = du[1] * dv[2] - du[2] * dv[1];
  n[1] = du[2] * dv[0] - du[0] * dv[2];
  n[2] = du[0] * dv[1] - du[1] * dv[0];
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double scale = std::sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]) *
    std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
  if (!(len > tolerance::DegenerateNormal * scale) || len == 0.0)
  {
    return false;
  }
  n[0] /= len;
  n[1] /= len;
  n[2] /= len;
  return true;
}

// Points, normals, texture coordinates and (u,v) of point k from its position and derivatives.
template<typename Real>
void AssemblePoint(const Surface& surface, Vec2 uv, const Domain& d,
  const SurfacePointBuffers<Real>& out, std::size_t k, const double p[3], double du[3],
  double dv[3])
{
  if (out.Points)
  {
    for (int c = 0; c < 3; ++c)
    {
      out.Points[3 * k + c] = static_cast<Real>(p[c]);
    }
  }
  if (out.Normals)
  {
    // At a pole the normal is the limit from inside the domain: step towards the centre.
    const double cu = 0.5 * (d.u0 + d.u1);
    const double cv = 0.5 * (d.v0 + d.v1);
    double n[3];
    for (double t = 1e-7; !UnitNormal(du, dv, n); t *= 10.0)
    {
      if (t > 1e-2)
      {
        n[0] = 0.0;
        n[1] = 0.0;
        n[2] = 1.0;
        break;
      }
      double q[3];
      SurfaceDerivatives(surface, d, uv.u + t * (cu - uv.u), uv.v + t * (cv - uv.v), q, du, dv);
    }
    for (int c = 0; c < 3; ++c)
    {
      out.Normals[3 * k + c] = static_cast<float>(n[c]);
    }
  }
  if (out.TCoords)
  {
    const double su = 1.0 / (d.u1 - d.u0), sv = 1.0 / (d.v1 - d.v0);
    out.TCoords[2 * k] = static_cast<float>((uv.u - d.u0) * su);
    out.TCoords[2 * k + 1] = static_cast<float>((uv.v - d.v0) * sv);
  }
  if (out.UV)
  {
    out.UV[2 * k] = uv.u;
    out.UV[2 * k + 1] = uv.v;
  }
}

// Faults in points [begin, end) of every output, from the thread that writes them: the kernel
// then zeroes the pages in parallel too.
template<typename Real>
void PopulateRange(const SurfacePointBuffers<Real>& out, std::size_t begin, std::size_t end)
{
  const std::size_t n = end - begin;
  if (out.Points)
    memory::Populate(out.Points + 3 * begin, 3 * n * sizeof(Real));
  if (out.Normals)
    memory::Populate(out.Normals + 3 * begin, 3 * n * sizeof(float));
  if (out.TCoords)
    memory::Populate(out.TCoords + 2 * begin, 2 * n * sizeof(float));
  if (out.UV)
    memory::Populate(out.UV + 2 * begin, 2 * n * sizeof(double));
}

// At most this many points of one line (same v) are evaluated together, in scratch on the
// stack (no allocation in the workers).
constexpr std::size_t RunLength = 256;

// Points k0 .. k0 + n - 1 (n <= RunLength), at (us[r], v): through EvaluateRow when that is
// faster, else point by point.
template<typename Real>
void AssembleRun(const Surface& surface, const Domain& d, double v, const double* us, std::size_t n,
  const SurfacePointBuffers<Real>& out, std::size_t k0)
{
  double p[3 * RunLength], du[3 * RunLength], dv[3 * RunLength];
  if (surface.HasFastRows())
    surface.EvaluateRow(v, Span<const double>(us, n), p, du, dv);
  else
    for (std::size_t r = 0; r < n; ++r)
      SurfaceDerivatives(surface, d, us[r], v, p + 3 * r, du + 3 * r, dv + 3 * r);
  for (std::size_t r = 0; r < n; ++r)
    AssemblePoint(surface, Vec2{ us[r], v }, d, out, k0 + r, p + 3 * r, du + 3 * r, dv + 3 * r);
}

// Points [begin, end) of the list, in runs of equal v.
template<typename Real>
void AssembleRange(const Surface& surface, Span<const Vec2> points, const Domain& d,
  const SurfacePointBuffers<Real>& out, std::size_t begin, std::size_t end)
{
  PopulateRange(out, begin, end);
  double us[RunLength];
  for (std::size_t k = begin; k < end;)
  {
    const double v = points[k].v;
    std::size_t n = 0;
    while (k + n < end && n < RunLength && points[k + n].v == v)
    {
      us[n] = points[k + n].u;
      ++n;
    }
    AssembleRun(surface, d, v, us, n, out, k);
    k += n;
  }
}

}

double SurfaceSize(const Surface& surface, const Domain& d)
{
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (int j = 0; j <= 16; ++j)
    for (int i = 0; i <= 16; ++i)
    {
      double p[3], du[3], dv[3];
      SurfaceDerivatives(
        surface, d, d.u0 + (d.u1 - d.u0) * i / 16.0, d.v0 + (d.v1 - d.v0) * j / 16.0, p, du, dv);
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], p[c]);
        hi[c] = std::max(hi[c], p[c]);
      }
    }
  const double size = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return size > 0.0 && std::isfinite(size) ? size : 1.0;
}

template<typename Real>
void AssembleSurfacePoints(const Surface& surface, Span<const Vec2> points, const Domain& domain,
  const SurfacePointBuffers<Real>& out, const ParallelFor& parallel)
{
  const ParallelFor serial;
  RunParallel(surface.IsThreadSafe() ? parallel : serial, points.size(), 16384,
    [&](std::size_t begin, std::size_t end)
    { AssembleRange(surface, points, domain, out, begin, end); });
}

template<typename Real>
void AssembleLatticePoints(const Surface& surface, const Lattice& grid, int firstLine, int lastLine,
  const SurfacePointBuffers<Real>& out, const ParallelFor& parallel)
{
  const ParallelFor serial;
  const int nu = grid.NU();
  const Domain& d = grid.GetDomain();
  const std::size_t lines = static_cast<std::size_t>(lastLine - firstLine + 1);
  RunParallel(surface.IsThreadSafe() ? parallel : serial, lines, 16,
    [&](std::size_t begin, std::size_t end)
    {
      PopulateRange(
        out, begin * static_cast<std::size_t>(nu + 1), end * static_cast<std::size_t>(nu + 1));
      double us[RunLength];
      for (std::size_t l = begin; l < end; ++l)
      {
        const double v = grid.V(firstLine + static_cast<int>(l));
        const std::size_t first = l * static_cast<std::size_t>(nu + 1);
        for (std::size_t i0 = 0; i0 <= static_cast<std::size_t>(nu); i0 += RunLength)
        {
          const std::size_t n = std::min(RunLength, static_cast<std::size_t>(nu) + 1 - i0);
          for (std::size_t r = 0; r < n; ++r)
            us[r] = grid.U(static_cast<int>(i0 + r));
          AssembleRun(surface, d, v, us, n, out, first + i0);
        }
      }
    });
}

template void AssembleLatticePoints<float>(
  const Surface&, const Lattice&, int, int, const SurfacePointBuffers<float>&, const ParallelFor&);
template void AssembleLatticePoints<double>(
  const Surface&, const Lattice&, int, int, const SurfacePointBuffers<double>&, const ParallelFor&);
template void AssembleSurfacePoints<float>(const Surface&, Span<const Vec2>, const Domain&,
  const SurfacePointBuffers<float>&, const ParallelFor&);
template void AssembleSurfacePoints<double>(const Surface&, Span<const Vec2>, const Domain&,
  const SurfacePointBuffers<double>&, const ParallelFor&);

} // namespace lattice
