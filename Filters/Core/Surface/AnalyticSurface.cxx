#include "AnalyticSurface.h"

#include <algorithm>
#include <cmath>

namespace lattice
{

namespace
{

using Kind = AnalyticSurfaceData::Kind;
using V3 = std::array<double, 3>;

double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool Finite(const V3& a)
{
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

// out = a * x + b * y + c * z (a, b, c scalars; x, y, z vectors).
void Combine(double a, const V3& x, double b, const V3& y, double c, const V3& z, double out[3])
{
  for (int k = 0; k < 3; ++k)
    out[k] = a * x[static_cast<std::size_t>(k)] + b * y[static_cast<std::size_t>(k)] +
      c * z[static_cast<std::size_t>(k)];
}

std::string Validate(const AnalyticSurfaceData& d)
{
  if (d.Type == Kind::None)
    return "no analytic surface kind";
  if (!Finite(d.Origin) || !Finite(d.XAxis) || !Finite(d.YAxis) || !Finite(d.ZAxis))
    return "the frame is not finite";
  const double eps = 1e-9;
  for (const V3* a : { &d.XAxis, &d.YAxis, &d.ZAxis })
    if (std::abs(Dot(*a, *a) - 1.0) > eps)
      return "the frame's axes are not unit vectors";
  if (std::abs(Dot(d.XAxis, d.YAxis)) > eps || std::abs(Dot(d.XAxis, d.ZAxis)) > eps ||
    std::abs(Dot(d.YAxis, d.ZAxis)) > eps)
    return "the frame's axes are not orthogonal";
  if (!std::isfinite(d.Radius) || !std::isfinite(d.MinorRadius) || !std::isfinite(d.SemiAngle))
    return "radius, minor radius or semi-angle not finite";
  if ((d.Type == Kind::Cylinder || d.Type == Kind::Sphere || d.Type == Kind::Torus) &&
    !(d.Radius > 0.0))
    return "the radius must be positive";
  if (d.Type == Kind::Cone && (d.Radius < 0.0 || !(std::abs(d.SemiAngle) < 0.5 * M_PI)))
    return "a cone needs a radius >= 0 and a semi-angle in (-pi/2, pi/2)";
  if (d.Type == Kind::Torus && !(d.MinorRadius > 0.0))
    return "the minor radius must be positive";
  const Domain& r = d.Range;
  if (!std::isfinite(r.u0) || !std::isfinite(r.u1) || !std::isfinite(r.v0) ||
    !std::isfinite(r.v1) || !(r.u1 > r.u0) || !(r.v1 > r.v0))
    return "the (u,v) range must be finite and not empty";
  return std::string();
}

} // namespace

const char* AnalyticKindName(AnalyticSurfaceData::Kind kind)
{
  switch (kind)
  {
    case Kind::Plane:
      return "Plane";
    case Kind::Cylinder:
      return "Cylinder";
    case Kind::Cone:
      return "Cone";
    case Kind::Sphere:
      return "Sphere";
    case Kind::Torus:
      return "Torus";
    case Kind::None:
      break;
  }
  return "None";
}

AnalyticSurfaceData::Kind AnalyticKindFromName(const std::string& name)
{
  for (Kind k : { Kind::Plane, Kind::Cylinder, Kind::Cone, Kind::Sphere, Kind::Torus })
    if (name == AnalyticKindName(k))
      return k;
  return Kind::None;
}

AnalyticSurface::AnalyticSurface(const AnalyticSurfaceData& data)
  : D(data)
  , Message(Validate(data))
{
}

void AnalyticSurface::Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const
{
  const AnalyticSurfaceData& d = this->D;
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  double radial = 0.0, axial = 0.0; // S = O + radial C(u) + axial Z (not the plane)
  double dRadial = 0.0, dAxial = 0.0;
  switch (this->Message.empty() ? d.Type : Kind::None)
  {
    case Kind::Plane:
      Combine(u, d.XAxis, v, d.YAxis, 1.0, d.Origin, p);
      Combine(1.0, d.XAxis, 0.0, d.YAxis, 0.0, d.ZAxis, du);
      Combine(0.0, d.XAxis, 1.0, d.YAxis, 0.0, d.ZAxis, dv);
      return;
    case Kind::Cylinder:
      radial = d.Radius;
      axial = v;
      dAxial = 1.0;
      break;
    case Kind::Cone:
      radial = d.Radius + v * std::sin(d.SemiAngle);
      axial = v * std::cos(d.SemiAngle);
      dRadial = std::sin(d.SemiAngle);
      dAxial = std::cos(d.SemiAngle);
      break;
    case Kind::Sphere:
      radial = d.Radius * cv;
      axial = d.Radius * sv;
      dRadial = -d.Radius * sv;
      dAxial = d.Radius * cv;
      break;
    case Kind::Torus:
      radial = d.Radius + d.MinorRadius * cv;
      axial = d.MinorRadius * sv;
      dRadial = -d.MinorRadius * sv;
      dAxial = d.MinorRadius * cv;
      break;
    case Kind::None:
      for (int k = 0; k < 3; ++k)
        p[k] = du[k] = dv[k] = 0.0;
      return;
  }
  double o[3];
  Combine(radial * cu, d.XAxis, radial * su, d.YAxis, axial, d.ZAxis, o);
  for (int k = 0; k < 3; ++k)
    p[k] = o[k] + d.Origin[static_cast<std::size_t>(k)];
  Combine(-radial * su, d.XAxis, radial * cu, d.YAxis, 0.0, d.ZAxis, du);
  Combine(dRadial * cu, d.XAxis, dRadial * su, d.YAxis, dAxial, d.ZAxis, dv);
}

void AnalyticSurface::EvaluateSecond(
  double u, double v, double duu[3], double duv[3], double dvv[3]) const
{
  const AnalyticSurfaceData& d = this->D;
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  // S = O + radial(v) C(u) + axial(v) Z: S_uu = -radial C, S_uv = radial' C', S_vv = radial''
  // C + axial'' Z.
  double radial = 0.0, dRadial = 0.0, ddRadial = 0.0, ddAxial = 0.0;
  switch (this->Message.empty() ? d.Type : Kind::None)
  {
    case Kind::Cylinder:
      radial = d.Radius;
      break;
    case Kind::Cone:
      radial = d.Radius + v * std::sin(d.SemiAngle);
      dRadial = std::sin(d.SemiAngle);
      break;
    case Kind::Sphere:
      radial = d.Radius * cv;
      dRadial = -d.Radius * sv;
      ddRadial = -d.Radius * cv;
      ddAxial = -d.Radius * sv;
      break;
    case Kind::Torus:
      radial = d.Radius + d.MinorRadius * cv;
      dRadial = -d.MinorRadius * sv;
      ddRadial = -d.MinorRadius * cv;
      ddAxial = -d.MinorRadius * sv;
      break;
    case Kind::Plane:
    case Kind::None:
      break;
  }
  Combine(-radial * cu, d.XAxis, -radial * su, d.YAxis, 0.0, d.ZAxis, duu);
  Combine(-dRadial * su, d.XAxis, dRadial * cu, d.YAxis, 0.0, d.ZAxis, duv);
  Combine(ddRadial * cu, d.XAxis, ddRadial * su, d.YAxis, ddAxial, d.ZAxis, dvv);
}

bool AnalyticSurface::SecondDerivativeBounds(SecondDerivativeGrid& out) const
{
  if (!this->Message.empty())
    return false;
  const AnalyticSurfaceData& d = this->D;
  const Domain& r = d.Range;
  SecondDerivativeBound b{ 0.0, 0.0, 0.0 };
  switch (d.Type)
  {
    case Kind::Cylinder:
      b.Muu = d.Radius;
      break;
    case Kind::Cone:
    {
      // Over the range and a tenth of it beyond (a lattice may reach a little past it).
      const double s = std::sin(d.SemiAngle), margin = 0.1 * (r.v1 - r.v0);
      b.Muu = std::max(
        std::abs(d.Radius + (r.v0 - margin) * s), std::abs(d.Radius + (r.v1 + margin) * s));
      b.Muv = std::abs(s);
      break;
    }
    case Kind::Sphere:
      b.Muu = b.Muv = b.Mvv = d.Radius;
      break;
    case Kind::Torus:
      b.Muu = std::abs(d.Radius) + d.MinorRadius;
      b.Muv = b.Mvv = d.MinorRadius;
      break;
    case Kind::Plane:
    case Kind::None:
      break;
  }
  // A little over the exact bounds: the density rule must not be undone by rounding.
  b.Muu *= 1.0 + 1e-12;
  b.Muv *= 1.0 + 1e-12;
  b.Mvv *= 1.0 + 1e-12;
  out.U = { r.u0, r.u1 };
  out.V = { r.v0, r.v1 };
  out.M = { b };
  return true;
}

int AnalyticSurface::SuggestedSamples(bool /*alongV*/) const
{
  return 16;
}

} // namespace lattice
