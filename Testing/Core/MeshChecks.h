// Invariant checks for a triangulated (u,v) domain, written independently of the core's own
// geometry code so that a bug there cannot hide itself here.
#ifndef LatticeTriangulation_MeshChecks_h
#define LatticeTriangulation_MeshChecks_h

#include "TriangulateDomain.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace meshchecks
{
using lattice::Vec2;

inline double Shoelace(const std::vector<Vec2>& p)
{
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    s += a.u * b.v - b.u * a.v;
  }
  return 0.5 * s;
}

inline bool EvenOddInside(const Vec2& q, const std::vector<lattice::Loop>& loops)
{
  bool inside = false;
  for (const auto& loop : loops)
  {
    const auto& p = loop.Points;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    {
      if ((p[i].v > q.v) != (p[j].v > q.v) &&
        q.u < (p[j].u - p[i].u) * (q.v - p[i].v) / (p[j].v - p[i].v) + p[i].u)
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

inline double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b)
{
  const double dx = b.u - a.u, dy = b.v - a.v;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.u - a.u) * dx + (p.v - a.v) * dy) / len2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  const double ex = a.u + t * dx - p.u, ey = a.v + t * dy - p.v;
  return std::sqrt(ex * ex + ey * ey);
}

// Whether segment (a,b) meets the open rectangle (x0,x1) x (y0,y1) or its boundary.
inline bool SegmentTouchesRect(Vec2 a, Vec2 b, double x0, double x1, double y0, double y1)
{
  // Liang-Barsky clipping against the closed rectangle.
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.u - a.u, dy = b.v - a.v;
  const double p[4] = { -dx, dx, -dy, dy };
  const double q[4] = { a.u - x0, x1 - a.u, a.v - y0, y1 - a.v };
  for (int k = 0; k < 4; ++k)
  {
    if (p[k] == 0.0)
    {
      if (q[k] < 0.0)
        return false;
    }
    else
    {
      const double r = q[k] / p[k];
      if (p[k] < 0.0)
        t0 = std::max(t0, r);
      else
        t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

/// Area of the even-odd region of `loops`, by vertical slabs between all vertex and crossing
/// abscissae (brute force, independent of the library's own intersection code).
inline double EvenOddArea(const std::vector<lattice::Loop>& loops)
{
  struct Seg
  {
    Vec2 A, B;
  };
  std::vector<Seg> segs;
  std::vector<double> xs;
  for (const auto& loop : loops)
  {
    for (std::size_t i = 0; i < loop.Points.size(); ++i)
    {
      const Vec2 a = loop.Points[i], b = loop.Points[(i + 1) % loop.Points.size()];
      xs.push_back(a.u);
      if (a.u != b.u)
        segs.push_back(a.u < b.u ? Seg{ a, b } : Seg{ b, a });
    }
  }
  for (std::size_t i = 0; i < segs.size(); ++i)
  {
    for (std::size_t j = i + 1; j < segs.size(); ++j)
    {
      const Seg &p = segs[i], &q = segs[j];
      const double r = (p.B.u - p.A.u) * (q.B.v - q.A.v) - (p.B.v - p.A.v) * (q.B.u - q.A.u);
      if (r == 0.0)
        continue;
      const double t = ((q.A.u - p.A.u) * (q.B.v - q.A.v) - (q.A.v - p.A.v) * (q.B.u - q.A.u)) / r;
      const double s = ((q.A.u - p.A.u) * (p.B.v - p.A.v) - (q.A.v - p.A.v) * (p.B.u - p.A.u)) / r;
      if (t > 0 && t < 1 && s > 0 && s < 1)
        xs.push_back(p.A.u + t * (p.B.u - p.A.u));
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  auto yAt = [](const Seg& s, double x)
  { return s.A.v + (x - s.A.u) * (s.B.v - s.A.v) / (s.B.u - s.A.u); };
  double area = 0.0;
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k)
  {
    const double x0 = xs[k], x1 = xs[k + 1], xm = 0.5 * (x0 + x1);
    order.clear();
    for (std::size_t i = 0; i < segs.size(); ++i)
      if (segs[i].A.u <= x0 && segs[i].B.u >= x1)
        order.emplace_back(yAt(segs[i], xm), i);
    std::sort(order.begin(), order.end());
    for (std::size_t m = 0; m + 1 < order.size(); m += 2)
    {
      const Seg &lo = segs[order[m].second], &hi = segs[order[m + 1].second];
      area += (x1 - x0) * 0.5 * ((yAt(hi, x0) + yAt(hi, x1)) - (yAt(lo, x0) + yAt(lo, x1)));
    }
  }
  return area;
}

struct Report
{
  std::vector<std::string> Failures;
  double Area = 0.0;
  double MinTriangleArea = 0.0;
  std::size_t BoundaryEdges = 0;
  void Fail(const std::string& s)
  {
    if (this->Failures.size() < 20)
      this->Failures.push_back(s);
  }
  std::string Text() const
  {
    std::string t;
    for (const auto& f : this->Failures)
      t += f + "\n";
    return t;
  }
};

// What the triangle pass collects for the later checks.
struct Edges
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> Directed; // use count per directed edge
  std::vector<int> PerCell;                                      // triangles per lattice cell
};

// Per triangle: valid ids, counter-clockwise with positive area, inside its lattice cell (up to
// node snapping), centroid in the region, no directed edge twice; then the total area.
inline void CheckTriangles(const lattice::PlanarMesh& mesh, const lattice::Domain& d, int nu,
  int nv, const std::vector<lattice::Loop>& loops, double expectedArea, bool overlapping,
  double snapFraction, Edges& edges, Report& r)
{
  const double du = (d.u1 - d.u0) / nu, dv = (d.v1 - d.v0) / nv;
  const double tol = 1e-12 * std::max(d.u1 - d.u0, d.v1 - d.v0);
  const std::size_t nt = mesh.NumberOfTriangles();
  std::map<std::pair<std::int64_t, std::int64_t>, int>& directed = edges.Directed;
  std::vector<int>& perCell = edges.PerCell;
  perCell.assign(static_cast<std::size_t>(nu) * nv, 0);
  // Neumaier-compensated sum: a plain sum over 10^5 triangles loses ~1e-12 by itself.
  double area = 0.0, compensation = 0.0;
  r.MinTriangleArea = 1e300;
  for (std::size_t t = 0; t < nt; ++t)
  {
    const std::int64_t* ids = &mesh.Triangles[3 * t];
    bool badId = false;
    for (int k = 0; k < 3; ++k)
      badId |= ids[k] < 0 || ids[k] >= static_cast<std::int64_t>(mesh.Points.size());
    if (badId)
    {
      r.Fail("triangle " + std::to_string(t) + " has an invalid point id");
      continue;
    }
    const Vec2 a = mesh.Points[ids[0]], b = mesh.Points[ids[1]], c = mesh.Points[ids[2]];
    const double ta = 0.5 * ((b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u));
    const double sum = area + ta;
    compensation += std::abs(area) >= std::abs(ta) ? (area - sum) + ta : (ta - sum) + area;
    area = sum;
    r.MinTriangleArea = std::min(r.MinTriangleArea, ta);
    if (!(ta > 0.0))
    {
      std::ostringstream s;
      s << "triangle " << t << " is not counter-clockwise with positive area (" << ta << ")";
      r.Fail(s.str());
    }
    const std::int64_t cell = mesh.TriangleCells[t];
    if (cell < 0 || cell >= static_cast<std::int64_t>(nu) * nv)
    {
      r.Fail("triangle " + std::to_string(t) + " has an invalid LatticeCell");
      continue;
    }
    ++perCell[static_cast<std::size_t>(cell)];
    const int ci = static_cast<int>(cell % nu), cj = static_cast<int>(cell / nu);
    const double x0 = d.u0 + ci * du, x1 = d.u0 + (ci + 1) * du;
    const double y0 = d.v0 + cj * dv, y1 = d.v0 + (cj + 1) * dv;
    const double su = snapFraction * du + tol, sv = snapFraction * dv + tol;
    for (const Vec2& p : { a, b, c })
    {
      const bool inCell = p.u >= x0 - tol && p.u <= x1 + tol && p.v >= y0 - tol && p.v <= y1 + tol;
      // A snapped corner: on a vertical cell line just above or below the cell, or on a
      // horizontal one just left or right of it.
      const bool onVertical = (std::abs(p.u - x0) <= tol || std::abs(p.u - x1) <= tol) &&
        p.v >= y0 - sv && p.v <= y1 + sv;
      const bool onHorizontal = (std::abs(p.v - y0) <= tol || std::abs(p.v - y1) <= tol) &&
        p.u >= x0 - su && p.u <= x1 + su;
      if (!inCell && !onVertical && !onHorizontal)
      {
        r.Fail("triangle " + std::to_string(t) + " leaves its lattice cell");
        break;
      }
    }
    // The centroid, unless it lies on a cancelled overlap (where the even-odd test is a coin
    // toss): then the triangle is outside only if three other interior points are too.
    const Vec2 centroid{ (a.u + b.u + c.u) / 3.0, (a.v + b.v + c.v) / 3.0 };
    auto outside = [&](double wa, double wb, double wc)
    {
      return !EvenOddInside(
        { wa * a.u + wb * b.u + wc * c.u, wa * a.v + wb * b.v + wc * c.v }, loops);
    };
    if (!loops.empty() && !EvenOddInside(centroid, loops) &&
      (!overlapping ||
        (outside(0.5, 0.25, 0.25) && outside(0.25, 0.5, 0.25) && outside(0.25, 0.25, 0.5))))
    {
      std::ostringstream m;
      m << "triangle " << t << " in cell " << cell << " has its centroid outside the region: ("
        << a.u << "," << a.v << ") (" << b.u << "," << b.v << ") (" << c.u << "," << c.v << ")";
      r.Fail(m.str());
    }
    for (int k = 0; k < 3; ++k)
    {
      if (++directed[{ ids[k], ids[(k + 1) % 3] }] > 1)
        r.Fail("directed edge used twice (overlap or flipped triangle) near triangle " +
          std::to_string(t));
    }
  }
  area += compensation;
  r.Area = area;
  if (std::abs(area - expectedArea) > 1e-12 * std::max(std::abs(expectedArea), 1e-300))
  {
    std::ostringstream s;
    s.precision(17);
    s << "area " << area << " != expected " << expectedArea << " (relative error "
      << std::abs(area - expectedArea) / std::abs(expectedArea) << ")";
    r.Fail(s.str());
  }
}

// The boundary (directed edges without their reverse) lies on the loops and is as long as they
// are (with overlapping loops: no longer).
inline void CheckBoundary(const lattice::PlanarMesh& mesh, const lattice::Domain& d,
  const std::vector<lattice::Loop>& loops, bool overlapping, const Edges& edges, Report& r)
{
  const double scale = std::max(d.u1 - d.u0, d.v1 - d.v0);
  const std::map<std::pair<std::int64_t, std::int64_t>, int>& directed = edges.Directed;
  double boundaryLength = 0.0;
  for (const auto& e : directed)
  {
    if (directed.count({ e.first.second, e.first.first }))
      continue;
    ++r.BoundaryEdges;
    const Vec2 a = mesh.Points[e.first.first], b = mesh.Points[e.first.second];
    boundaryLength += std::hypot(b.u - a.u, b.v - a.v);
    const Vec2 mid{ 0.5 * (a.u + b.u), 0.5 * (a.v + b.v) };
    double best = 1e300;
    if (loops.empty())
    {
      best = std::min({ std::abs(mid.u - d.u0), std::abs(mid.u - d.u1), std::abs(mid.v - d.v0),
        std::abs(mid.v - d.v1) });
    }
    for (const auto& loop : loops)
    {
      for (std::size_t i = 0; i < loop.Points.size(); ++i)
      {
        best = std::min(
          best, DistanceToSegment(mid, loop.Points[i], loop.Points[(i + 1) % loop.Points.size()]));
      }
    }
    if (best > 1e-9 * scale)
    {
      std::ostringstream s;
      s << "boundary edge (" << a.u << "," << a.v << ")-(" << b.u << "," << b.v
        << ") is not on a trim loop (distance " << best << ")";
      r.Fail(s.str());
    }
  }
  double perimeter = 0.0;
  if (loops.empty())
  {
    perimeter = 2.0 * ((d.u1 - d.u0) + (d.v1 - d.v0));
  }
  for (const auto& loop : loops)
  {
    for (std::size_t i = 0; i < loop.Points.size(); ++i)
    {
      const Vec2 a = loop.Points[i], b = loop.Points[(i + 1) % loop.Points.size()];
      perimeter += std::hypot(b.u - a.u, b.v - a.v);
    }
  }
  if (overlapping ? boundaryLength > perimeter * (1 + 1e-9)
                  : std::abs(boundaryLength - perimeter) > 1e-9 * perimeter)
  {
    std::ostringstream s;
    s.precision(17);
    s << "boundary length " << boundaryLength << " != trim perimeter " << perimeter;
    r.Fail(s.str());
  }
}

// Every loop vertex is a mesh vertex (up to rounding; folded-back tips and vertices on
// cancelled overlaps excepted).
inline void CheckLoopVertices(const lattice::PlanarMesh& mesh, const lattice::Domain& d,
  const std::vector<lattice::Loop>& loops, bool overlapping, Report& r)
{
  const double scale = std::max(d.u1 - d.u0, d.v1 - d.v0);
  std::map<std::pair<double, double>, int> vertexSet;
  for (const Vec2& p : mesh.Points)
    vertexSet[{ p.u, p.v }] = 1;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const auto& pts = loops[l].Points;
    for (std::size_t k = 0; k < pts.size(); ++k)
    {
      const Vec2& p = pts[k];
      const Vec2& prev = pts[(k + pts.size() - 1) % pts.size()];
      const Vec2& next = pts[(k + 1) % pts.size()];
      // With overlapping loops, the tip of a zero-width spike (the loop folds back on itself,
      // up to rounding) is cancelled with the spike.
      const double cross = (prev.u - p.u) * (next.v - p.v) - (prev.v - p.v) * (next.u - p.u);
      const bool foldsBack = std::abs(cross) <=
          1e-12 * std::hypot(prev.u - p.u, prev.v - p.v) * std::hypot(next.u - p.u, next.v - p.v) &&
        (prev.u - p.u) * (next.u - p.u) + (prev.v - p.v) * (next.v - p.v) >= 0.0;
      if (overlapping && foldsBack)
        continue;
      // Likewise a vertex on another, non-adjacent loop segment may lie in a cancelled overlap.
      bool onOther = false;
      for (std::size_t m = 0; overlapping && m < loops.size() && !onOther; ++m)
      {
        const auto& q = loops[m].Points;
        for (std::size_t e = 0; e < q.size() && !onOther; ++e)
        {
          if (m == l && (e == k || (e + 1) % q.size() == k))
            continue;
          onOther = DistanceToSegment(p, q[e], q[(e + 1) % q.size()]) <= 1e-13 * scale;
        }
      }
      if (onOther)
        continue;
      // Up to rounding: a vertex within a few ulps of a lattice node is meshed as the node.
      auto nearest = vertexSet.lower_bound({ p.u - 1e-13 * scale, -1e300 });
      bool found = false;
      for (; nearest != vertexSet.end() && nearest->first.first <= p.u + 1e-13 * scale; ++nearest)
        found = found || std::abs(nearest->first.second - p.v) <= 1e-13 * scale;
      if (!found)
      {
        std::ostringstream s;
        s << "loop " << l << " vertex (" << p.u << "," << p.v << ") is not a mesh vertex";
        r.Fail(s.str());
      }
    }
  }
}

// Cells no loop touches: 2 triangles inside the region, none outside.
inline void CheckUncutCells(const lattice::Domain& d, int nu, int nv,
  const std::vector<lattice::Loop>& loops, const Edges& edges, Report& r)
{
  const double du = (d.u1 - d.u0) / nu, dv = (d.v1 - d.v0) / nv;
  const double tol = 1e-12 * std::max(d.u1 - d.u0, d.v1 - d.v0);
  const std::vector<int>& perCell = edges.PerCell;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double x0 = d.u0 + i * du, x1 = x0 + du, y0 = d.v0 + j * dv, y1 = y0 + dv;
      bool cut = false;
      for (const auto& loop : loops)
      {
        for (std::size_t k = 0; k < loop.Points.size() && !cut; ++k)
        {
          cut = SegmentTouchesRect(loop.Points[k], loop.Points[(k + 1) % loop.Points.size()],
            x0 - tol, x1 + tol, y0 - tol, y1 + tol);
        }
      }
      if (cut)
        continue;
      const bool inside =
        loops.empty() || EvenOddInside({ 0.5 * (x0 + x1), 0.5 * (y0 + y1) }, loops);
      const int expected = inside ? 2 : 0;
      const int got = perCell[static_cast<std::size_t>(j) * nu + i];
      if (got != expected)
      {
        std::ostringstream s;
        s << "uncut cell (" << i << "," << j << ") has " << got << " triangles, expected "
          << expected;
        r.Fail(s.str());
      }
    }
  }
}

/// Checks: area == expectedArea (relative 1e-12); triangles CCW with positive area, inside
/// their LatticeCell, centroid in the region; the boundary edges lie on the loops and their
/// total length equals the loops' perimeter; every loop vertex is a mesh vertex; edges are
/// manifold and consistently oriented; uncut cells give 2 triangles (inside) or 0 (outside).
/// With `overlapping`, loops may overlap along segments, which then cancel: the boundary may
/// be shorter than the loops' total length (but never longer). `snapFraction` is the node
/// snapping the mesh was made with: a triangle may reach that fraction of a cell past its cell,
/// along a lattice line, where a node was moved onto a trim point.
inline Report CheckMesh(const lattice::PlanarMesh& mesh, const lattice::Domain& d, int nu, int nv,
  const std::vector<lattice::Loop>& loops, double expectedArea, bool overlapping = false,
  double snapFraction = 0.1)
{
  Report r;
  if (mesh.Triangles.size() % 3 != 0 || mesh.TriangleCells.size() != mesh.NumberOfTriangles())
  {
    r.Fail("Triangles and TriangleCells sizes disagree");
    return r;
  }
  Edges edges;
  CheckTriangles(mesh, d, nu, nv, loops, expectedArea, overlapping, snapFraction, edges, r);
  CheckBoundary(mesh, d, loops, overlapping, edges, r);
  CheckLoopVertices(mesh, d, loops, overlapping, r);
  CheckUncutCells(d, nu, nv, loops, edges, r);
  return r;
}

} // namespace meshchecks

#endif
