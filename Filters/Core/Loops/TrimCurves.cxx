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
  std::vector<double>& Params; // curve parameter of each sample of Out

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
      this->Params.push_back(b);
      return;
    }
    const double m = 0.5 * (a + b);
    const Vec2 cm = this->Curve.Evaluate(m);
    this->Segment(a, m, ca, cm, depth + 1);
    this->Segment(m, b, cm, cb, depth + 1);
  }

  // The parameter in (a, b) where coordinate `axis` of the curve equals `line`, given that
  // it lies on different sides there; bisection to the last bit.
  double Crossing(double a, double b, int axis, double line) const
  {
    auto side = [&](double t)
    {
      const Vec2 p = this->Curve.Evaluate(t);
      return (axis == 0 ? p.u : p.v) < line;
    };
    const bool atA = side(a);
    for (int k = 0; k < 80; ++k)
    {
      const double m = 0.5 * (a + b);
      if (!(m > a && m < b))
        break;
      (side(m) == atA ? a : b) = m;
    }
    return 0.5 * (a + b);
  }

  // Moves the samples first..last-2 (not the curve's ends, which join other curves) that lie
  // within LineSnapFraction of a cell of a lattice line onto the curve's crossing with it,
  // where both chords beside the moved sample still meet the tolerance.
  void MoveOntoLines(const Lattice& grid, std::size_t first, std::size_t last)
  {
    for (std::size_t k = first; k + 1 < last; ++k)
    {
      for (int axis = 0; axis < 2; ++axis)
      {
        const Vec2 p = this->Out[k];
        const double x = axis == 0 ? p.u : p.v;
        const double cell = axis == 0 ? grid.CellWidth() : grid.CellHeight();
        const int count = axis == 0 ? grid.NU() : grid.NV();
        const double origin = axis == 0 ? grid.GetDomain().u0 : grid.GetDomain().v0;
        const double nearest = std::round((x - origin) / cell);
        if (!(nearest >= 0.0 && nearest <= count))
          continue;
        const int near = static_cast<int>(nearest);
        const double line = axis == 0 ? grid.U(near) : grid.V(near);
        if (x == line || std::abs(x - line) > LineSnapFraction * cell)
          continue;
        const Vec2 before = this->Out[k - 1];
        const Vec2 after = this->Out[k + 1];
        const double xb = axis == 0 ? before.u : before.v;
        const double xa = axis == 0 ? after.u : after.v;
        const bool below = x < line;
        double a, b;
        if ((xb < line) != below && xb != line)
        {
          a = this->Params[k - 1];
          b = this->Params[k];
        }
        else if ((xa < line) != below && xa != line)
        {
          a = this->Params[k];
          b = this->Params[k + 1];
        }
        else
          continue; // the curve turns back before the line
        const double t = this->Crossing(a, b, axis, line);
        Vec2 q = this->Curve.Evaluate(t);
        (axis == 0 ? q.u : q.v) = line;
        if (q == before || q == after || !this->Close(this->Params[k - 1], t, before, q) ||
          !this->Close(t, this->Params[k + 1], q, after))
          continue;
        this->Out[k] = q;
        this->Params[k] = t;
      }
    }
  }
};

}

void SampleCurveLoops(const std::vector<CurveLoop>& loops, const Surface& surface,
  const Domain& domain, double tolerance, std::vector<Loop>& out, Diagnostics& diagnostics,
  const Lattice* grid)
{
  const double uvTolerance =
    tolerance::TrimCurveParametric * std::hypot(domain.u1 - domain.u0, domain.v1 - domain.v0);
  std::vector<Loop> sampled;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    Loop loop;
    std::vector<double> params;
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
      Sampler sampler{ curve, surface, domain, tolerance, uvTolerance, loop.Points, params };
      const BSplineBasis& b = loops[l].Curves[c].Basis;
      Vec2 previous = curve.Evaluate(curve.First());
      if (loop.Points.empty() || loop.Points.back() != previous)
      {
        loop.Points.push_back(previous);
        params.push_back(curve.First());
      }
      else
        params.back() = curve.First(); // the previous curve's end, as this curve's parameter
      const std::size_t first = loop.Points.size(); // the samples after the curve's start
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
      if (grid)
        sampler.MoveOntoLines(*grid, first, loop.Points.size());
    }
    if (ok)
      sampled.push_back(std::move(loop));
  }
  if (diagnostics.Ok())
    out.insert(out.end(), sampled.begin(), sampled.end());
}

} // namespace lattice
