#include "TrimCurves.h"

#include "Tolerances.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lattice
{

namespace
{

struct Sampler
{
  const NurbsCurve& Curve;
  const Surface& S;
  const Domain& D;
  double Tolerance;
  double UvTolerance;
  std::vector<Vec2>& Out;

  void Position(const Vec2& uv, double p[3]) const
  {
    double du[3], dv[3];
    SurfaceDerivatives(this->S, this->D, uv.u, uv.v, p, du, dv);
  }

  bool Close(double a, double b, const Vec2& ca, const Vec2& cb) const
  {
    for (double s : { 0.25, 0.5, 0.75 })
    {
      const Vec2 onCurve = this->Curve.Evaluate(a + s * (b - a));
      const Vec2 onChord{ ca.u + s * (cb.u - ca.u), ca.v + s * (cb.v - ca.v) };
      if (std::hypot(onCurve.u - onChord.u, onCurve.v - onChord.v) > this->UvTolerance)
        return false;
      double p[3], q[3];
      this->Position(onCurve, p);
      this->Position(onChord, q);
      if (std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
            (p[2] - q[2]) * (p[2] - q[2])) > this->Tolerance)
        return false;
    }
    return true;
  }

  // Appends the samples of (a, b], the start being already out.
  void Segment(double a, double b, const Vec2& ca, const Vec2& cb, int depth)
  {
    // 4 x 2^16 segments per knot span at the most, whatever the tolerance.
    if (depth >= 16 || this->Close(a, b, ca, cb))
    {
      this->Out.push_back(cb);
      return;
    }
    const double m = 0.5 * (a + b);
    const Vec2 cm = this->Curve.Evaluate(m);
    this->Segment(a, m, ca, cm, depth + 1);
    this->Segment(m, b, cm, cb, depth + 1);
  }
};

}

void SampleCurveLoops(const std::vector<CurveLoop>& loops, const Surface& surface,
  const Domain& domain, double tolerance, std::vector<Loop>& out, Diagnostics& diagnostics)
{
  const double uvTolerance =
    tolerance::TrimCurveParametric * std::hypot(domain.u1 - domain.u0, domain.v1 - domain.v0);
  std::vector<Loop> sampled;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    Loop loop;
    bool ok = true;
    for (std::size_t c = 0; c < loops[l].Curves.size() && ok; ++c)
    {
      const NurbsCurve curve(loops[l].Curves[c]);
      if (!curve.Error().empty())
      {
        std::ostringstream m;
        m << "trim curve " << c << " of curve loop " << l << ": " << curve.Error();
        diagnostics.Errors.push_back(m.str());
        ok = false;
        break;
      }
      Sampler sampler{ curve, surface, domain, tolerance, uvTolerance, loop.Points };
      const BSplineBasis& b = loops[l].Curves[c].Basis;
      Vec2 previous = curve.Evaluate(curve.First());
      if (loop.Points.empty() || loop.Points.back() != previous)
        loop.Points.push_back(previous);
      for (int k = b.Degree; k < b.NumberOfControlPoints(); ++k)
      {
        const double t0 = b.Knots[static_cast<std::size_t>(k)];
        const double t1 = b.Knots[static_cast<std::size_t>(k + 1)];
        if (!(t1 > t0))
          continue;
        for (int q = 0; q < 4; ++q)
        {
          const double a = t0 + (t1 - t0) * q / 4.0;
          const double e = q == 3 ? t1 : t0 + (t1 - t0) * (q + 1) / 4.0;
          const Vec2 ce = curve.Evaluate(e);
          sampler.Segment(a, e, previous, ce, 0);
          previous = ce;
        }
      }
    }
    if (ok)
      sampled.push_back(std::move(loop));
  }
  if (diagnostics.Ok())
    out.insert(out.end(), sampled.begin(), sampled.end());
}

} // namespace lattice
