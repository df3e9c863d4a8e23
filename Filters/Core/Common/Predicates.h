// The geometric predicates of the core, each written once: orientation (fast, exact-sign and
// tolerant variants), signed area, point in polygon, point order and segment meeting. They work
// on spans of Vec2 and on rings (RingVertex) alike, through PointOf().
#ifndef LatticeTriangulation_Predicates_h
#define LatticeTriangulation_Predicates_h

#include "Geometry.h"

#include <cmath>

namespace lattice
{

inline const Vec2& PointOf(const Vec2& p)
{
  return p;
}
inline const Vec2& PointOf(const RingVertex& v)
{
  return v.P;
}

/// Twice the signed area of triangle (a, b, c): > 0 when counter-clockwise. Floating point:
/// the sign may be wrong within a few ulps of collinear.
inline double Orient(const Vec2& a, const Vec2& b, const Vec2& c)
{
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

/// Orientation with the exact sign: Orient's value where its error bound shows the sign is
/// right, else the sign of the exact value (Shewchuk's orient2d filter, then an exact sum of
/// the six products split by fma). Exactly 0 only for exactly collinear points.
double RobustOrient(const Vec2& a, const Vec2& b, const Vec2& c);

/// Side of c from the line (a, b), conservatively: +1 or -1 only where Orient(a, b, c) keeps
/// that sign after moving each coordinate by a few ulps, 0 (collinear) where it might not.
/// For points meant to be collinear that come out a few ulps off a line in doubles.
int ConservativeSide(const Vec2& a, const Vec2& b, const Vec2& c);

/// Orient(a, b, x), or 0 when x is within the distance `tolerance` of the line through a
/// and b.
inline double OrientWithin(const Vec2& a, const Vec2& b, const Vec2& x, double tolerance)
{
  const double o = Orient(a, b, x);
  return std::abs(o) <= tolerance * std::hypot(b.u - a.u, b.v - a.v) ? 0.0 : o;
}

/// Lexicographic order of points, u first: the canonical order wherever a computation must
/// not depend on the direction a segment is given in.
inline bool PointLess(const Vec2& a, const Vec2& b)
{
  return a.u < b.u || (a.u == b.u && a.v < b.v);
}

/// Signed area of a closed polygon (fan from the first vertex, which keeps the products small);
/// positive when counter-clockwise. Points are Vec2 or RingVertex.
template<typename Points>
double SignedArea(const Points& polygon)
{
  const std::size_t n = polygon.size();
  if (n < 3)
  {
    return 0.0;
  }
  const Vec2 o = PointOf(polygon[0]);
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    twice += Orient(o, PointOf(polygon[i]), PointOf(polygon[i + 1]));
  }
  return 0.5 * twice;
}

/// Whether the ray from p towards +u crosses edge (a, b), with the half-open rule on the
/// edge's v-range (a point on an upward edge counts as left of it), so that a point is never
/// counted inside two polygons that share an edge.
inline bool RayCrossesEdge(const Vec2& p, const Vec2& a, const Vec2& b)
{
  return (a.v > p.v) != (b.v > p.v) && p.u < a.u + (p.v - a.v) * (b.u - a.u) / (b.v - a.v);
}

/// Even-odd point in polygon (RayCrossesEdge over its edges). Points are Vec2 or RingVertex.
template<typename Points>
bool PointInPolygon(const Vec2& p, const Points& polygon)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    if (RayCrossesEdge(p, PointOf(polygon[j]), PointOf(polygon[i])))
    {
      inside = !inside;
    }
  }
  return inside;
}

/// Whether segments (a, b) and (c, d) cross or touch other than at a shared end point
/// (collinear segments count when they overlap or touch).
bool SegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

} // namespace lattice

#endif
