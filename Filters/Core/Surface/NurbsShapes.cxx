#include "NurbsShapes.h"

#include <algorithm>
#include <cmath>

namespace lattice
{

namespace
{
const double Pi = 3.14159265358979323846;
}

std::vector<double> ClampedUniformKnots(int count, int degree)
{
  std::vector<double> knots;
  const int spans = count - degree;
  for (int k = 0; k <= degree; ++k)
    knots.push_back(0.0);
  for (int k = 1; k < spans; ++k)
    knots.push_back(static_cast<double>(k) / spans);
  for (int k = 0; k <= degree; ++k)
    knots.push_back(1.0);
  return knots;
}

NurbsSurfaceData NurbsSphere(double r)
{
  const double center[3] = { 0, 0, 0 }, x[3] = { 1, 0, 0 }, z[3] = { 0, 0, 1 };
  const double origin[3] = { 0, 0, 0 };
  return Revolve(CircularArc(center, x, z, r, -Pi / 2, Pi / 2), origin, z, 0.0, 2 * Pi);
}

NurbsSurfaceData NurbsTorus(double R, double r)
{
  const double center[3] = { R, 0, 0 }, x[3] = { 1, 0, 0 }, z[3] = { 0, 0, 1 };
  const double origin[3] = { 0, 0, 0 };
  return Revolve(CircularArc(center, x, z, r, 0.0, 2 * Pi), origin, z, 0.0, 2 * Pi);
}

NurbsSurfaceData NurbsCylinder(double r, double h)
{
  NurbsCurve3Data line;
  line.Basis.Degree = 1;
  line.Basis.Knots = { 0, 0, 1, 1 };
  line.Points = { r, 0, 0, r, 0, h };
  const double origin[3] = { 0, 0, 0 }, z[3] = { 0, 0, 1 };
  return Revolve(line, origin, z, 0.0, 2 * Pi);
}

NurbsSurfaceData NurbsRevolution(const std::vector<double>& xz, double angle)
{
  NurbsCurve3Data profile;
  const int count = static_cast<int>(xz.size() / 2);
  profile.Basis.Degree = std::max(1, std::min(3, count - 1));
  profile.Basis.Knots = ClampedUniformKnots(count, profile.Basis.Degree);
  for (int k = 0; k < count; ++k)
  {
    profile.Points.push_back(xz[static_cast<std::size_t>(2 * k)]);
    profile.Points.push_back(0.0);
    profile.Points.push_back(xz[static_cast<std::size_t>(2 * k + 1)]);
  }
  const double origin[3] = { 0, 0, 0 }, z[3] = { 0, 0, 1 };
  return Revolve(profile, origin, z, 0.0, angle);
}

NurbsSurfaceData NurbsBicubicPatch()
{
  NurbsSurfaceData d;
  const int n = 7;
  d.U.Degree = d.V.Degree = 3;
  d.U.Knots = d.V.Knots = ClampedUniformKnots(n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double x = static_cast<double>(i) / (n - 1), y = static_cast<double>(j) / (n - 1);
      const double z = 0.35 * std::sin(2.5 * x + 0.5) * std::cos(3.0 * y - 0.4) +
        0.2 * std::exp(-12.0 * ((x - 0.6) * (x - 0.6) + (y - 0.3) * (y - 0.3)));
      d.Points.insert(d.Points.end(), { x, y, z });
    }
  return d;
}

} // namespace lattice
