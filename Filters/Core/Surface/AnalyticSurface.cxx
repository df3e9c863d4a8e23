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

namespace
{

// A surface of revolution S = O + rho(v) C(u) + z(v) Z at one v: the sizes the distance bound
// needs. Normal parts of S_uu and S_vv (L, N; S_uv has none, S_vv no tangential part),
// tangential parts (T) of S_uu and S_uv, the full sizes (F), how fast the unit normal turns
// along u and v, and |S_u|, |S_v|.
struct RevolutionFacts
{
  double L = 0.0, N = 0.0;
  double Tuu = 0.0, Tuv = 0.0;
  double Fuu = 0.0, Fuv = 0.0, Fvv = 0.0;
  double TurnU = 0.0, TurnV = 0.0;
  double Su = 0.0, Sv = 0.0;
  double Rho = 0.0;         // signed
  bool CrossesAxis = false; // rho changes sign (over an interval)
};

// Cylinder and cone: rho = R + v sin a, S_v = sin a C + cos a Z (unit), n = cos a C - sin a Z;
// S_uu = -rho C = -rho (cos a n + sin a S_v), S_uv = sin a C' (tangential), S_vv = 0.
// Sphere and torus (a sphere is a torus of major radius 0): rho = R + r cos v, n = cos v C +
// sin v Z; S_uu = -rho C = -rho (cos v n - sin v t), S_uv = -r sin v C' (tangential), S_vv =
// -r n.
RevolutionFacts FactsAt(const AnalyticSurfaceData& d, double v)
{
  RevolutionFacts f;
  if (d.Type == Kind::Cylinder || d.Type == Kind::Cone)
  {
    const double a = d.Type == Kind::Cone ? d.SemiAngle : 0.0;
    f.Rho = d.Radius + v * std::sin(a);
    const double rho = std::abs(f.Rho);
    f.L = rho * std::cos(a);
    f.Tuu = rho * std::abs(std::sin(a));
    f.Tuv = f.Fuv = std::abs(std::sin(a));
    f.Fuu = rho;
    f.TurnU = std::cos(a);
    f.Su = rho;
    f.Sv = 1.0;
    return f;
  }
  const double R = d.Type == Kind::Sphere ? 0.0 : d.Radius;
  const double r = d.Type == Kind::Sphere ? d.Radius : d.MinorRadius;
  f.Rho = R + r * std::cos(v);
  const double rho = std::abs(f.Rho);
  f.L = rho * std::abs(std::cos(v));
  f.Tuu = rho * std::abs(std::sin(v));
  f.Fuu = rho;
  f.Tuv = f.Fuv = r * std::abs(std::sin(v));
  f.N = f.Fvv = r;
  f.TurnU = std::abs(std::cos(v));
  f.TurnV = 1.0;
  f.Su = rho;
  f.Sv = r;
  return f;
}

// Maxima (minima for Su, Sv) over [v0, v1], sampled, with each quantity's Lipschitz constant
// times half the sample step added (subtracted): every quantity is a product of |R + r cos v|,
// |cos v|, |sin v| or linear in v.
RevolutionFacts FactsOver(const AnalyticSurfaceData& d, double v0, double v1)
{
  const int n = 16;
  RevolutionFacts m = FactsAt(d, v0);
  for (int k = 1; k <= n; ++k)
  {
    const RevolutionFacts f = FactsAt(d, v0 + (v1 - v0) * k / n);
    m.L = std::max(m.L, f.L);
    m.N = std::max(m.N, f.N);
    m.Tuu = std::max(m.Tuu, f.Tuu);
    m.Tuv = std::max(m.Tuv, f.Tuv);
    m.Fuu = std::max(m.Fuu, f.Fuu);
    m.Fuv = std::max(m.Fuv, f.Fuv);
    m.Fvv = std::max(m.Fvv, f.Fvv);
    m.TurnU = std::max(m.TurnU, f.TurnU);
    m.Su = std::min(m.Su, f.Su);
    m.Sv = std::min(m.Sv, f.Sv);
    m.CrossesAxis = m.CrossesAxis || (f.Rho < 0.0) != (m.Rho < 0.0) || f.Rho == 0.0;
  }
  const bool cone = d.Type == Kind::Cylinder || d.Type == Kind::Cone;
  const double r = d.Type == Kind::Sphere ? d.Radius : d.MinorRadius;
  const double R = d.Type == Kind::Torus ? std::abs(d.Radius) : 0.0;
  const double length = cone ? std::abs(std::sin(d.Type == Kind::Cone ? d.SemiAngle : 0.0))
                             : R + 2.0 * r; // of rho, rho cos v, rho sin v
  const double half = 0.5 * (v1 - v0) / n;
  m.L += length * half;
  m.Tuu += length * half;
  m.Fuu += length * half;
  m.Tuv += (cone ? 0.0 : r) * half;
  m.Fuv += (cone ? 0.0 : r) * half;
  m.TurnU += (cone ? 0.0 : 1.0) * half;
  m.Su = std::max(0.0, m.Su - length * half);
  return m;
}

double Form(const Surface::SecondDerivativeBound& b, double hu, double hv)
{
  return FlatCellDeviation(b.Muu, b.Muv, b.Mvv, hu, hv);
}

// F / S^2 with 0 / 0 = 0 (a term the surface does not have).
double Over(double f, double s2)
{
  return f == 0.0 ? 0.0 : f / s2;
}

} // namespace

bool AnalyticSurface::DistanceBounds(double hu, double hv, SecondDerivativeGrid& out) const
{
  if (!this->Message.empty())
    return false;
  const AnalyticSurfaceData& d = this->D;
  const Domain& r = d.Range;
  out.U = { r.u0, r.u1 };
  out.V.clear();
  out.M.clear();
  if (d.Type == Kind::Plane)
  {
    out.V = { r.v0, r.v1 };
    out.M.push_back({ 0.0, 0.0, 0.0 });
    return true;
  }
  const int pieces = d.Type == Kind::Cylinder ? 1 : 8;
  for (int k = 0; k <= pieces; ++k)
    out.V.push_back(k == pieces ? r.v1 : r.v0 + (r.v1 - r.v0) * k / pieces);
  for (int k = 0; k < pieces; ++k)
  {
    // Over the piece and what a cell touching it reaches, within the range and a tenth of it
    // (and of a cell) beyond: the lattice covers the face's range, snapped nodes reach a
    // little past it.
    const std::size_t kk = static_cast<std::size_t>(k);
    const double margin = 0.1 * (r.v1 - r.v0) + 0.1 * hv;
    const RevolutionFacts f = FactsOver(
      d, std::max(out.V[kk] - hv, r.v0 - margin), std::min(out.V[kk + 1] + hv, r.v1 + margin));
    const SecondDerivativeBound full{ f.Fuu, f.Fuv, f.Fvv };
    if (d.Type == Kind::Cone && (f.CrossesAxis || f.Su == 0.0))
    {
      // Past the apex the strip is two: the same-(u,v) bound.
      out.M.push_back({ f.Fuu * (1.0 + 1e-12), f.Fuv * (1.0 + 1e-12), 0.0 });
      continue;
    }
    if (d.Type == Kind::Cylinder || d.Type == Kind::Cone)
    {
      // A cell between two generators is a strip of a developable surface: its corners are
      // coplanar and any flat triangle through points of it lies in its convex hull, between
      // that plane and the surface, so within the sagitta rho cos a (1 - cos(hu / 2)) <= rho
      // cos a hu^2 / 8 at the cell's widest (the reach of snapped nodes included by the caller).
      out.M.push_back({ f.L * (1.0 + 1e-12), 0.0, 0.0 });
      continue;
    }
    // n(x) . S'' at another point of the cell: its normal part, and its tangential part times
    // how far the normal turned in between.
    const double turn = f.TurnU * hu + f.TurnV * hv;
    SecondDerivativeBound b{ f.L + turn * f.Tuu, turn * f.Tuv, f.N };
    if (hu > 0.0 || hv > 0.0)
    {
      // The flat point sits off S(u,v) by E = E_n n + E_t, |E| <= Form(full); S(u + a, v + b)
      // with S_u a + S_v b = E_t (S_u and S_v are orthogonal) is within Form(b) + (Fuu a^2 +
      // 2 Fuv |a b| + Fvv b^2) / 2 of it, <= k |E|^2 / 2; |E| <= Form(full, cell) and
      // Form(full, a smaller cell) bound it for smaller cells too.
      const double k2 =
        Over(f.Fuu, f.Su * f.Su) + 2.0 * Over(f.Fuv, f.Su * f.Sv) + Over(f.Fvv, f.Sv * f.Sv);
      const double slide = 0.5 * k2 * Form(full, hu, hv);
      b = { b.Muu + slide * full.Muu, b.Muv + slide * full.Muv, b.Mvv + slide * full.Mvv };
      if (!(Form(b, hu, hv) < Form(full, hu, hv)))
        b = full;
    }
    // A little over: the density rule must not be undone by rounding.
    out.M.push_back({ b.Muu * (1.0 + 1e-12), b.Muv * (1.0 + 1e-12), b.Mvv * (1.0 + 1e-12) });
  }
  return true;
}

bool AnalyticSurface::DistanceTo(const double p[3], double& distance) const
{
  if (!this->Message.empty())
    return false;
  const AnalyticSurfaceData& d = this->D;
  const V3 q{ { p[0] - d.Origin[0], p[1] - d.Origin[1], p[2] - d.Origin[2] } };
  const double x = Dot(q, d.XAxis), y = Dot(q, d.YAxis), z = Dot(q, d.ZAxis);
  const double rho = std::hypot(x, y);
  switch (d.Type)
  {
    case Kind::Plane:
      distance = std::abs(z);
      return true;
    case Kind::Cylinder:
      distance = std::abs(rho - d.Radius);
      return true;
    case Kind::Cone:
    {
      // Generator lines (R + t sin a, t cos a) and, for the other sheet, (-R - t sin a, t cos a)
      // in the half-plane through p.
      const double ca = std::cos(d.SemiAngle), sa = std::sin(d.SemiAngle);
      distance = std::min(
        std::abs((rho - d.Radius) * ca - z * sa), std::abs((rho + d.Radius) * ca + z * sa));
      return true;
    }
    case Kind::Sphere:
      distance = std::abs(std::sqrt(rho * rho + z * z) - d.Radius);
      return true;
    case Kind::Torus:
      distance = std::min(std::abs(std::hypot(rho - d.Radius, z) - d.MinorRadius),
        std::abs(std::hypot(rho + d.Radius, z) - d.MinorRadius));
      return true;
    case Kind::None:
      break;
  }
  return false;
}

int AnalyticSurface::SuggestedSamples(bool /*alongV*/) const
{
  return 16;
}

} // namespace lattice
