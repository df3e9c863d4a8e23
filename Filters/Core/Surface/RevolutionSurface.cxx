#include "RevolutionSurface.h"

#include <cmath>

namespace lattice
{

RevolutionSurface::RevolutionSurface(Profile profile, double x, double y, double a, double b)
  : Kind(profile)
  , X(x)
  , Y(y)
  , A(a)
  , B(b)
{
}

RevolutionSurface RevolutionSurface::Torus(double ringRadius, double crossSectionRadius)
{
  return RevolutionSurface(Profile::Torus, 1.0, 1.0, ringRadius, crossSectionRadius);
}

RevolutionSurface RevolutionSurface::Ellipsoid(double x, double y, double z)
{
  return RevolutionSurface(Profile::Ellipsoid, x, y, z, 0.0);
}

void RevolutionSurface::ProfileAt(double v, double& f, double& df, double& g, double& dg) const
{
  const double cv = std::cos(v);
  const double sv = std::sin(v);
  if (this->Kind == Profile::Torus)
  {
    f = this->A + this->B * cv;
    df = -this->B * sv;
    g = this->B * sv;
    dg = this->B * cv;
  }
  else
  {
    f = sv;
    df = cv;
    g = this->A * cv;
    dg = -this->A * sv;
  }
}

void RevolutionSurface::Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const
{
  this->EvaluateRow(v, Span<const double>(&u, 1), p, du, dv);
}

void RevolutionSurface::EvaluateRow(
  double v, Span<const double> us, double* points, double* du, double* dv) const
{
  double f, df, g, dg;
  this->ProfileAt(v, f, df, g, dg);
  if (this->Kind == Profile::Torus)
  {
    // VTK's torus: (t sin u, t cos u, r sin v), t = R + r cos v.
    for (std::size_t i = 0; i < us.size(); ++i, points += 3, du += 3, dv += 3)
    {
      const double cu = std::cos(us[i]), su = std::sin(us[i]);
      points[0] = f * su;
      points[1] = f * cu;
      points[2] = g;
      du[0] = f * cu;
      du[1] = -f * su;
      du[2] = 0.0;
      dv[0] = df * su;
      dv[1] = df * cu;
      dv[2] = dg;
    }
    return;
  }
  // VTK's ellipsoid: (X sin v cos u, Y sin v sin u, Z cos v).
  const double xf = this->X * f, yf = this->Y * f, xdf = this->X * df, ydf = this->Y * df;
  for (std::size_t i = 0; i < us.size(); ++i, points += 3, du += 3, dv += 3)
  {
    const double cu = std::cos(us[i]), su = std::sin(us[i]);
    points[0] = xf * cu;
    points[1] = yf * su;
    points[2] = g;
    du[0] = -xf * su;
    du[1] = yf * cu;
    du[2] = 0.0;
    dv[0] = xdf * cu;
    dv[1] = ydf * su;
    dv[2] = dg;
  }
}

} // namespace lattice
