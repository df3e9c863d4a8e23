// NURBS trim curves: sampled points lie on the curve, every sampled segment's surface image
// stays within the tolerance of the curve's, and the sampling is not wastefully fine.
#include "NurbsShapes.h"
#include "Predicates.h"
#include "TriangulateDomain.h"
#include "TrimCurves.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace lattice;

namespace
{

// A circle of radius r about c in (u,v), as an exact rational quadratic curve.
NurbsCurveData UvCircle(Vec2 c, double r)
{
  const double center[3] = { c.u, c.v, 0 }, x[3] = { 1, 0, 0 }, y[3] = { 0, 1, 0 };
  const NurbsCurve3Data arc = CircularArc(center, x, y, r, 0.0, 2 * M_PI);
  NurbsCurveData d;
  d.Basis = arc.Basis;
  d.Weights = arc.Weights;
  for (std::size_t k = 0; k + 2 < arc.Points.size(); k += 3)
    d.Points.push_back({ arc.Points[k], arc.Points[k + 1] });
  return d;
}

double Distance3(const Surface& s, const Domain& d, const Vec2& a, const Vec2& b)
{
  double p[3], q[3], du[3], dv[3];
  SurfaceDerivatives(s, d, a.u, a.v, p, du, dv);
  SurfaceDerivatives(s, d, b.u, b.v, q, du, dv);
  return std::sqrt(
    (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

}

TEST(TrimCurves, CircleOnTorusFollowsTheCurveWithinTolerance)
{
  const NurbsSurface torus(NurbsTorus(1.0, 0.3));
  const Domain d = torus.ParameterDomain();
  const Vec2 c{ 0.5 * (d.u0 + d.u1), 0.5 * (d.v0 + d.v1) };
  const double r = 0.3 * (d.v1 - d.v0);
  std::vector<CurveLoop> loops(1);
  // The circle split into two curves: a chain.
  NurbsCurveData whole = UvCircle(c, r);
  loops[0].Curves.push_back(whole);
  std::size_t previousCount = 0;
  for (double tolerance : { 1e-2, 1e-3, 1e-4 })
  {
    std::vector<Loop> out;
    Diagnostics diagnostics;
    SampleCurveLoops(loops, torus, d, tolerance, out, diagnostics);
    ASSERT_TRUE(diagnostics.Ok());
    ASSERT_EQ(out.size(), 1u);
    const std::vector<Vec2>& p = out[0].Points;
    ASSERT_GE(p.size(), 8u);
    for (const Vec2& q : p)
      EXPECT_NEAR(std::hypot(q.u - c.u, q.v - c.v), r, 1e-12 * r);
    double worst = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
    {
      const Vec2 a = p[k], b = p[(k + 1) % p.size()];
      double ta = std::atan2(a.v - c.v, a.u - c.u), tb = std::atan2(b.v - c.v, b.u - c.u);
      if (tb < ta)
        tb += 2 * M_PI;
      // The distance from each point of the segment's image to the curve's image between
      // the two samples.
      for (int s = 1; s < 16; ++s)
      {
        const double f = s / 16.0;
        const Vec2 onChord{ a.u + f * (b.u - a.u), a.v + f * (b.v - a.v) };
        // The nearest of 64 points, then refined around it (the torus stretches u by 2 pi R).
        double nearest = 1e300, best = ta, step = (tb - ta) / 64.0;
        for (int level = 0; level < 4; ++level)
        {
          const double from = level == 0 ? ta : best - step, to = level == 0 ? tb : best + step;
          step = (to - from) / 64.0;
          for (int m = 0; m <= 64; ++m)
          {
            const double t = from + step * m;
            const double dist =
              Distance3(torus, d, { c.u + r * std::cos(t), c.v + r * std::sin(t) }, onChord);
            if (dist < nearest)
            {
              nearest = dist;
              best = t;
            }
          }
        }
        worst = std::max(worst, nearest);
      }
    }
    EXPECT_LE(worst, tolerance) << "at " << tolerance;
    // Finer tolerance, more samples; a chord error ~ h^2 means about sqrt(10) more per decade.
    EXPECT_GT(p.size(), previousCount);
    if (previousCount > 0)
    {
      EXPECT_LT(p.size(), 6 * previousCount);
    }
    previousCount = p.size();
  }
}

TEST(TrimCurves, ChainOfCurvesMakesOneLoopAndMeshesTheDisk)
{
  const PlaneSurface plane;
  const Domain d{ 0, 1, 0, 1 };
  // A square of four degree-1 curves plus a circular hole: area 0.64 - pi 0.2^2.
  std::vector<CurveLoop> loops(2);
  const Vec2 corners[] = { { 0.1, 0.1 }, { 0.9, 0.1 }, { 0.9, 0.9 }, { 0.1, 0.9 } };
  for (int k = 0; k < 4; ++k)
  {
    NurbsCurveData side;
    side.Basis.Degree = 1;
    side.Basis.Knots = { 0, 0, 1, 1 };
    side.Points = { corners[k], corners[(k + 1) % 4] };
    loops[0].Curves.push_back(side);
  }
  loops[1].Curves.push_back(UvCircle({ 0.5, 0.5 }, 0.2));
  std::vector<Loop> out;
  Diagnostics diagnostics;
  SampleCurveLoops(loops, plane, d, 1e-6, out, diagnostics);
  ASSERT_TRUE(diagnostics.Ok());
  ASSERT_EQ(out.size(), 2u);
  MeshOptions options;
  options.NU = options.NV = 16;
  PlanarMesh mesh;
  TriangulateDomain(options, out, mesh, diagnostics);
  ASSERT_TRUE(diagnostics.Ok());
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
    area += 0.5 *
      Orient(mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t])],
        mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + 1])],
        mesh.Points[static_cast<std::size_t>(mesh.Triangles[3 * t + 2])]);
  // The inscribed polygon's area falls short of the circle's by at most its chord error
  // times the perimeter.
  const double exact = 0.64 - M_PI * 0.04;
  EXPECT_NEAR(area, exact, 2 * M_PI * 0.2 * 1e-6 * 2);
  EXPECT_GE(area, exact);
}

TEST(TrimCurves, InvalidCurveIsAnErrorNamingIt)
{
  const PlaneSurface plane;
  std::vector<CurveLoop> loops(2);
  loops[0].Curves.push_back(UvCircle({ 0.5, 0.5 }, 0.2));
  NurbsCurveData bad;
  bad.Basis.Degree = 2;
  bad.Basis.Knots = { 0, 0, 1, 1 }; // too few for 3 points
  bad.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 } };
  loops[1].Curves.push_back(UvCircle({ 0.2, 0.2 }, 0.1));
  loops[1].Curves.push_back(bad);
  std::vector<Loop> out;
  Diagnostics diagnostics;
  SampleCurveLoops(loops, plane, Domain{ 0, 1, 0, 1 }, 1e-3, out, diagnostics);
  ASSERT_FALSE(diagnostics.Ok());
  EXPECT_NE(diagnostics.Errors[0].find("trim curve 1 of curve loop 1"), std::string::npos)
    << diagnostics.Errors[0];
  EXPECT_TRUE(out.empty());
}
