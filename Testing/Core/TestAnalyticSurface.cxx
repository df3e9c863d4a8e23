// The analytic surfaces of CAD faces: positions on the shape they name (distance to the axis,
// to the centre), derivatives against central differences, second-derivative bounds above
// the sampled values, and invalid data named.
#include "AnalyticSurface.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace
{

using lattice::AnalyticSurface;
using lattice::AnalyticSurfaceData;
using lattice::Domain;
using Kind = AnalyticSurfaceData::Kind;
using V3 = std::array<double, 3>;

V3 Cross(const V3& a, const V3& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}

double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Norm(const double* a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// A random frame (left-handed half the time), radii and range.
AnalyticSurfaceData RandomSurface(Kind kind, std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.2, 3.0);
  AnalyticSurfaceData d;
  d.Type = kind;
  V3 x{ { unit(rng), unit(rng), unit(rng) } }, t{ { unit(rng), unit(rng), unit(rng) } };
  const double nx = std::sqrt(Dot(x, x));
  for (double& c : x)
    c /= nx;
  V3 z = Cross(x, t);
  const double nz = std::sqrt(Dot(z, z));
  for (double& c : z)
    c /= nz;
  V3 y = Cross(z, x);
  if (rng() % 2)
    for (double& c : y)
      c = -c;
  d.Origin = { { 5 * unit(rng), 5 * unit(rng), 5 * unit(rng) } };
  d.XAxis = x;
  d.YAxis = y;
  d.ZAxis = z;
  d.Radius = positive(rng);
  d.MinorRadius = 0.5 * d.Radius * std::uniform_real_distribution<double>(0.1, 0.9)(rng);
  d.SemiAngle = std::uniform_real_distribution<double>(-1.2, 1.2)(rng);
  const double u0 = 4 * unit(rng), v0 = kind == Kind::Sphere ? -1.5 : 2 * unit(rng);
  d.Range = { u0, u0 + positive(rng) * 2, v0, kind == Kind::Sphere ? 1.5 : v0 + positive(rng) };
  return d;
}

// The shape's own equation at p: 0 on the surface.
double OffShape(const AnalyticSurfaceData& d, const double p[3])
{
  const V3 q{ { p[0] - d.Origin[0], p[1] - d.Origin[1], p[2] - d.Origin[2] } };
  const double x = Dot(q, d.XAxis), y = Dot(q, d.YAxis), z = Dot(q, d.ZAxis);
  const double rho = std::hypot(x, y);
  switch (d.Type)
  {
    case Kind::Plane:
      return z;
    case Kind::Cylinder:
      return rho - d.Radius;
    case Kind::Cone:
      // rho = R + v sin a with z = v cos a.
      return rho - std::abs(d.Radius + z * std::tan(d.SemiAngle));
    case Kind::Sphere:
      return std::sqrt(rho * rho + z * z) - d.Radius;
    case Kind::Torus:
      return std::hypot(rho - d.Radius, z) - d.MinorRadius;
    case Kind::None:
      break;
  }
  return 1.0;
}

const Kind Kinds[] = { Kind::Plane, Kind::Cylinder, Kind::Cone, Kind::Sphere, Kind::Torus };

} // namespace

TEST(AnalyticSurface, PointsLieOnTheirShape)
{
  std::mt19937 rng(7);
  for (Kind kind : Kinds)
    for (int c = 0; c < 40; ++c)
    {
      const AnalyticSurfaceData d = RandomSurface(kind, rng);
      const AnalyticSurface s(d);
      ASSERT_TRUE(s.Error().empty()) << lattice::AnalyticKindName(kind) << ": " << s.Error();
      for (int k = 0; k < 25; ++k)
      {
        const double u = d.Range.u0 + (d.Range.u1 - d.Range.u0) * (k % 5) / 4.0;
        const double v = d.Range.v0 + (d.Range.v1 - d.Range.v0) * (k / 5) / 4.0;
        double p[3], du[3], dv[3];
        s.Evaluate(u, v, p, du, dv);
        EXPECT_NEAR(OffShape(d, p), 0.0, 1e-12 * (10 + d.Radius))
          << lattice::AnalyticKindName(kind) << " case " << c << " at " << u << ", " << v;
      }
    }
}

TEST(AnalyticSurface, DerivativesAreThoseOfThePositions)
{
  std::mt19937 rng(11);
  const double h = 1e-5;
  for (Kind kind : Kinds)
    for (int c = 0; c < 40; ++c)
    {
      const AnalyticSurfaceData d = RandomSurface(kind, rng);
      const AnalyticSurface s(d);
      const double u = 0.5 * (d.Range.u0 + d.Range.u1) + 0.1 * c, v = d.Range.v0 + 0.3;
      double p[3], du[3], dv[3], duu[3], duv[3], dvv[3];
      s.Evaluate(u, v, p, du, dv);
      s.EvaluateSecond(u, v, duu, duv, dvv);
      double pu[2][3], pv[2][3], dus[2][3], dvs[2][3], x[3];
      s.Evaluate(u + h, v, pu[0], dus[0], x);
      s.Evaluate(u - h, v, pu[1], dus[1], x);
      s.Evaluate(u, v + h, pv[0], x, dvs[0]);
      s.Evaluate(u, v - h, pv[1], x, dvs[1]);
      double duOfV[2][3];
      s.Evaluate(u, v + h, x, duOfV[0], x);
      s.Evaluate(u, v - h, x, duOfV[1], x);
      for (int k = 0; k < 3; ++k)
      {
        const char* name = lattice::AnalyticKindName(kind);
        EXPECT_NEAR(du[k], (pu[0][k] - pu[1][k]) / (2 * h), 1e-6) << name << " S_u";
        EXPECT_NEAR(dv[k], (pv[0][k] - pv[1][k]) / (2 * h), 1e-6) << name << " S_v";
        EXPECT_NEAR(duu[k], (dus[0][k] - dus[1][k]) / (2 * h), 1e-6) << name << " S_uu";
        EXPECT_NEAR(dvv[k], (dvs[0][k] - dvs[1][k]) / (2 * h), 1e-6) << name << " S_vv";
        EXPECT_NEAR(duv[k], (duOfV[0][k] - duOfV[1][k]) / (2 * h), 1e-6) << name << " S_uv";
      }
    }
}

TEST(AnalyticSurface, SecondDerivativeBoundsHoldOverTheRange)
{
  std::mt19937 rng(13);
  for (Kind kind : Kinds)
    for (int c = 0; c < 40; ++c)
    {
      const AnalyticSurfaceData d = RandomSurface(kind, rng);
      const AnalyticSurface s(d);
      lattice::Surface::SecondDerivativeGrid g;
      ASSERT_TRUE(s.SecondDerivativeBounds(g));
      ASSERT_EQ(g.M.size(), 1u);
      double largest[3] = { 0.0, 0.0, 0.0 };
      for (int j = 0; j <= 20; ++j)
        for (int i = 0; i <= 20; ++i)
        {
          const double u = d.Range.u0 + (d.Range.u1 - d.Range.u0) * i / 20.0;
          const double v = d.Range.v0 + (d.Range.v1 - d.Range.v0) * j / 20.0;
          double duu[3], duv[3], dvv[3];
          s.EvaluateSecond(u, v, duu, duv, dvv);
          largest[0] = std::max(largest[0], Norm(duu));
          largest[1] = std::max(largest[1], Norm(duv));
          largest[2] = std::max(largest[2], Norm(dvv));
        }
      const char* name = lattice::AnalyticKindName(kind);
      EXPECT_GE(g.M[0].Muu, largest[0]) << name;
      EXPECT_GE(g.M[0].Muv, largest[1]) << name;
      EXPECT_GE(g.M[0].Mvv, largest[2]) << name;
      // Exact where the curvature is constant: the density the bounds give is what the
      // tolerance needs.
      if (kind == Kind::Plane || kind == Kind::Cylinder || kind == Kind::Sphere)
      {
        EXPECT_LE(g.M[0].Muu, (1.0 + 1e-9) * largest[0]) << name;
      }
    }
}

TEST(AnalyticSurface, InvalidDataIsNamed)
{
  std::mt19937 rng(17);
  AnalyticSurfaceData good = RandomSurface(Kind::Torus, rng);
  ASSERT_TRUE(AnalyticSurface(good).Error().empty());
  struct Case
  {
    const char* Name;
    void (*Break)(AnalyticSurfaceData&);
  };
  const Case cases[] = {
    { "no kind", [](AnalyticSurfaceData& d) { d.Type = Kind::None; } },
    { "NaN origin", [](AnalyticSurfaceData& d) { d.Origin[1] = std::nan(""); } },
    { "axis not unit", [](AnalyticSurfaceData& d) { d.XAxis[0] *= 2; } },
    { "axes not orthogonal", [](AnalyticSurfaceData& d) { d.YAxis = d.XAxis; } },
    { "zero radius", [](AnalyticSurfaceData& d) { d.Radius = 0.0; } },
    { "zero minor radius", [](AnalyticSurfaceData& d) { d.MinorRadius = 0.0; } },
    { "empty range", [](AnalyticSurfaceData& d) { d.Range.u1 = d.Range.u0; } },
    { "infinite range", [](AnalyticSurfaceData& d) { d.Range.v1 = INFINITY; } },
  };
  for (const Case& c : cases)
  {
    AnalyticSurfaceData d = good;
    c.Break(d);
    const AnalyticSurface s(d);
    EXPECT_FALSE(s.Error().empty()) << c.Name;
    double p[3], du[3], dv[3];
    s.Evaluate(0.3, 0.2, p, du, dv);
    EXPECT_TRUE(std::isfinite(p[0]) && std::isfinite(du[0]) && std::isfinite(dv[0])) << c.Name;
  }
  AnalyticSurfaceData cone = RandomSurface(Kind::Cone, rng);
  cone.SemiAngle = 2.0;
  EXPECT_FALSE(AnalyticSurface(cone).Error().empty());
  for (Kind kind : Kinds)
    EXPECT_EQ(lattice::AnalyticKindFromName(lattice::AnalyticKindName(kind)), kind);
  EXPECT_EQ(lattice::AnalyticKindFromName("Klein"), Kind::None);
}

namespace
{

// The unit normal at (u,v).
V3 UnitNormal(const AnalyticSurface& s, double u, double v)
{
  double p[3], du[3], dv[3];
  s.Evaluate(u, v, p, du, dv);
  V3 n = Cross({ { du[0], du[1], du[2] } }, { { dv[0], dv[1], dv[2] } });
  const double length = std::sqrt(Dot(n, n));
  for (double& c : n)
    c /= length;
  return n;
}

// Random surfaces of every kind, and the ones whose surface crosses its axis: a spindle torus
// (minor radius over major) and a cone over both sheets.
std::vector<AnalyticSurfaceData> DistanceCases(std::mt19937& rng)
{
  std::vector<AnalyticSurfaceData> cases;
  for (Kind kind : Kinds)
    for (int c = 0; c < 12; ++c)
      cases.push_back(RandomSurface(kind, rng));
  AnalyticSurfaceData spindle = RandomSurface(Kind::Torus, rng);
  spindle.Radius = 8.25;
  spindle.MinorRadius = 54.87;
  spindle.Range = { 0.0, 1.45, 4.37, 4.54 }; // past the axis: R + r cos v < 0
  cases.push_back(spindle);
  AnalyticSurfaceData cone = RandomSurface(Kind::Cone, rng);
  cone.Radius = 7.5;
  cone.SemiAngle = 0.785;
  cone.Range = { 0.0, 6.28, -24.7, -17.7 }; // rho = R + v sin a < 0
  cases.push_back(cone);
  return cases;
}

} // namespace

TEST(AnalyticSurface, DistanceToIsTheDistanceAlongTheNormal)
{
  std::mt19937 rng(17);
  for (const AnalyticSurfaceData& d : DistanceCases(rng))
  {
    const AnalyticSurface s(d);
    const double size = 1.0 + std::abs(d.Radius) + d.MinorRadius;
    std::uniform_real_distribution<double> u(d.Range.u0, d.Range.u1), v(d.Range.v0, d.Range.v1),
      offset(-1e-3 * size, 1e-3 * size);
    for (int k = 0; k < 50; ++k)
    {
      const double uk = u(rng), vk = v(rng), t = k == 0 ? 0.0 : offset(rng);
      double p[3], du[3], dv[3];
      s.Evaluate(uk, vk, p, du, dv);
      const V3 n = UnitNormal(s, uk, vk);
      const double q[3] = { p[0] + t * n[0], p[1] + t * n[1], p[2] + t * n[2] };
      double distance = -1.0;
      ASSERT_TRUE(s.DistanceTo(q, distance));
      EXPECT_NEAR(distance, std::abs(t), 1e-9 * size)
        << lattice::AnalyticKindName(d.Type) << " R " << d.Radius << " r " << d.MinorRadius
        << " at " << uk << ", " << vk;
    }
  }
}

// Every flat triangle through three surface points of a cell of at most hu x hv stays within
// the bound DistanceBounds gives for that size (the largest over the pieces the cell
// touches), measured against the surface by DistanceTo on a fine barycentric grid; and on a
// cylinder the bound is the sagitta: a cell's own triangles reach it.
TEST(AnalyticSurface, DistanceBoundsHoldForFlatTrianglesInACell)
{
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (const AnalyticSurfaceData& d : DistanceCases(rng))
  {
    const AnalyticSurface s(d);
    const Domain& r = d.Range;
    for (int c = 0; c < 20; ++c)
    {
      // Cells from a tenth of the range to all of it, each direction on its own.
      const double hu = (r.u1 - r.u0) * std::pow(10.0, -unit(rng)) * (c % 4 == 0 ? 1.0 : 0.3);
      const double hv = (r.v1 - r.v0) * std::pow(10.0, -unit(rng)) * (c % 3 == 0 ? 1.0 : 0.3);
      lattice::Surface::SecondDerivativeGrid g;
      ASSERT_TRUE(s.DistanceBounds(hu, hv, g));
      const double u0 = r.u0 + (r.u1 - r.u0 - std::min(hu, r.u1 - r.u0)) * unit(rng);
      const double v0 = r.v0 + (r.v1 - r.v0 - std::min(hv, r.v1 - r.v0)) * unit(rng);
      double bound = 0.0;
      for (std::size_t k = 0; k + 1 < g.V.size(); ++k)
        if (g.V[k] < v0 + hv && g.V[k + 1] > v0)
        {
          const auto& m = g.M[k];
          bound = std::max(bound, (m.Muu * hu * hu + 2 * m.Muv * hu * hv + m.Mvv * hv * hv) / 8);
        }
      double ownTriangles = 0.0;
      for (int t = 0; t < 12; ++t)
      {
        // The cell's own two triangles first, then random ones in it.
        double uv[3][2];
        for (int k = 0; k < 3; ++k)
        {
          const bool own = t < 2;
          const int corner = own ? (t == 0 ? (int[]){ 0, 1, 3 }[k] : (int[]){ 0, 3, 2 }[k]) : 0;
          uv[k][0] = u0 + hu * (own ? corner % 2 : unit(rng));
          uv[k][1] = v0 + hv * (own ? corner / 2 : unit(rng));
        }
        double p[3][3], du[3], dv[3];
        for (int k = 0; k < 3; ++k)
          s.Evaluate(uv[k][0], uv[k][1], p[k], du, dv);
        double worst = 0.0;
        const int m = 12;
        for (int i = 0; i <= m; ++i)
          for (int j = 0; i + j <= m; ++j)
          {
            const double w[3] = { double(i) / m, double(j) / m, double(m - i - j) / m };
            double x[3];
            for (int k = 0; k < 3; ++k)
              x[k] = w[0] * p[0][k] + w[1] * p[1][k] + w[2] * p[2][k];
            double distance = 0.0;
            s.DistanceTo(x, distance);
            worst = std::max(worst, distance);
          }
        if (t < 2)
          ownTriangles = std::max(ownTriangles, worst);
        EXPECT_LE(worst, bound * (1.0 + 1e-9) + 1e-12 * (1.0 + d.Radius))
          << lattice::AnalyticKindName(d.Type) << " R " << d.Radius << " r " << d.MinorRadius
          << " a " << d.SemiAngle << " cell " << u0 << " " << v0 << " " << hu << " x " << hv;
        ++checked;
      }
      // The cell's own widest sagitta against the bound (which takes the widest radius over
      // the pieces and a cell beyond): all of it on a cylinder.
      if (d.Type == Kind::Cylinder && hu < 1.0)
      {
        EXPECT_GE(ownTriangles, 0.9 * bound) << "cylinder R " << d.Radius << " hu " << hu;
      }
    }
  }
  EXPECT_GT(checked, 10000);
}
