#include "Geometry.h"

namespace lattice
{

double SignedArea(Span<const Vec2> polygon)
{
  const std::size_t n = polygon.size();
  if (n < 3)
  {
    return 0.0;
  }
  // Summed relative to the first vertex to keep the products small (less cancellation).
  const Vec2 o = polygon[0];
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    twice += Orient(o, polygon[i], polygon[i + 1]);
  }
  return 0.5 * twice;
}

bool PointInPolygon(const Vec2& p, Span<const Vec2> polygon)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const Vec2& a = polygon[j];
    const Vec2& b = polygon[i];
    if ((a.v > p.v) != (b.v > p.v))
    {
      const double x = a.u + (p.v - a.v) * (b.u - a.u) / (b.v - a.v);
      if (p.u < x)
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

} // namespace lattice
