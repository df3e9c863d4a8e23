#include "Predicates.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lattice
{

// Orientation of (a, b, c) with the exact sign: the floating-point Orient() when its error
// bound shows the sign is right, else the sign of the exact value (Shewchuk's orient2d
// filter, then an exact sum of the six products split by fma). Twice the signed area,
// approximately; exactly 0 only for exactly collinear points. Used where a wrong sign a few
// ulps from a line would join or bridge at the wrong corner or flip into a fold.
double RobustOrient(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double left = (a.u - c.u) * (b.v - c.v);
  const double right = (a.v - c.v) * (b.u - c.u);
  const double det = left - right;
  // Shewchuk's exits: the differences keep their signs under rounding (and are 0 only for
  // equal coordinates), so products of opposite signs or a zero one give det's sign exactly
  // (points on one lattice line, the common case, end here).
  if ((left > 0.0 && right <= 0.0) || (left < 0.0 && right >= 0.0) || left == 0.0)
  {
    return det;
  }
  const double eps = std::numeric_limits<double>::epsilon() * 0.5;
  const double bound = (3.0 + 16.0 * eps) * eps * (std::abs(left) + std::abs(right));
  if (det > bound || -det > bound)
  {
    return det;
  }
  // det = a.u b.v - a.u c.v - a.v b.u + a.v c.u + b.u c.v - b.v c.u, each product split into
  // its rounded value and error, summed exactly into a non-overlapping expansion (Shewchuk's
  // Grow-Expansion) whose largest component has the sign of the sum.
  const double factors[6][2] = { { a.u, b.v }, { -a.u, c.v }, { -a.v, b.u }, { a.v, c.u },
    { b.u, c.v }, { -b.v, c.u } };
  double expansion[12];
  int size = 0;
  auto grow = [&expansion, &size](double x)
  {
    double q = x;
    for (int i = 0; i < size; ++i)
    {
      const double sum = q + expansion[i];
      const double bVirtual = sum - q;
      const double aVirtual = sum - bVirtual;
      const double error = (q - aVirtual) + (expansion[i] - bVirtual);
      expansion[i] = error;
      q = sum;
    }
    expansion[size++] = q;
  };
  for (const auto& f : factors)
  {
    const double product = f[0] * f[1];
    grow(std::fma(f[0], f[1], -product));
    grow(product);
  }
  for (int i = size - 1; i >= 0; --i)
  {
    if (expansion[i] != 0.0)
    {
      return expansion[i];
    }
  }
  return 0.0;
}

// Side of c from the line (a, b), conservatively: +1 or -1 only where Orient(a, b, c) has that
// sign even after moving each coordinate by a few ulps, 0 (collinear) where it might not. Cell
// polygon vertices are mostly grid or lattice points whose collinear triples come out a few
// ulps off a line in doubles; the ear test treats them as collinear, as they are meant to be,
// instead of clipping an ear across a vertex that lies on its diagonal or a sliver too thin to
// write (either way the clipping later runs out of proper ears).
int ConservativeSide(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double left = (a.u - c.u) * (b.v - c.v);
  const double right = (a.v - c.v) * (b.u - c.u);
  const double det = left - right;
  const double eps = std::numeric_limits<double>::epsilon() * 0.5;
  const double size = std::max(
    { std::abs(a.u), std::abs(a.v), std::abs(b.u), std::abs(b.v), std::abs(c.u), std::abs(c.v) });
  const double span = std::max({ std::abs(a.u - c.u), std::abs(a.v - c.v), std::abs(b.u - c.u),
    std::abs(b.v - c.v), std::abs(a.u - b.u), std::abs(a.v - b.v) });
  const double tolerance =
    16.0 * eps * size * span + 4.0 * eps * (std::abs(left) + std::abs(right));
  return det > tolerance ? 1 : (det < -tolerance ? -1 : 0);
}

// Whether two segments cross or touch other than at a shared end point.
bool SegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  if (a == c || a == d || b == c || b == d)
  {
    return false;
  }
  const double d1 = Orient(c, d, a), d2 = Orient(c, d, b);
  const double d3 = Orient(a, b, c), d4 = Orient(a, b, d);
  return ((d1 >= 0.0) != (d2 >= 0.0) || d1 == 0.0 || d2 == 0.0) &&
    ((d3 >= 0.0) != (d4 >= 0.0) || d3 == 0.0 || d4 == 0.0) &&
    !(d1 == 0.0 && d2 == 0.0 && d3 == 0.0 && d4 == 0.0 &&
      (std::max(a.u, b.u) < std::min(c.u, d.u) || std::max(c.u, d.u) < std::min(a.u, b.u) ||
        std::max(a.v, b.v) < std::min(c.v, d.v) || std::max(c.v, d.v) < std::min(a.v, b.v)));
}

} // namespace lattice
