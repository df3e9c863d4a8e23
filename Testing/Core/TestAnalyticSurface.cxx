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
