#include "TrimLoops.h"

#include "LoopIntersections.h"
#include "Predicates.h"
#include "Tolerances.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lattice
{

namespace
{

std::string LoopName(std::size_t index)
{
  return "trim loop " + std::to_string(index);
}

// Number of loop edges (over all loops, except `skipLoop`'s edge `skipEdge`) crossed by the ray
// from `p` towards +u (RayCrossesEdge).
std::size_t RayCrossings(
  const Vec2& p, Span<const Loop> loops, std::size_t skipLoop, std::size_t skipEdge)
{
  std::size_t crossings = 0;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const std::vector<Vec2>& pts = loops[l].Points;
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!(l == skipLoop && i == skipEdge) && RayCrossesEdge(p, pts[i], pts[(i + 1) % n]))
      {
        ++crossings;
      }
    }
  }
  return crossings;
}

}

namespace
{
// Sutherland-Hodgman against the domain rectangle. For a loop crossing the border this leaves
// zero-width runs along it, which cancel in the even-odd treatment of overlapping loops.
std::vector<Vec2> ClipToDomain(const std::vector<Vec2>& pts, const Domain& d)
{
  std::vector<Vec2> cur = pts, next;
  for (int side = 0; side < 4; ++side)
  {
    auto inside = [&](const Vec2& p)
    {
      switch (side)
      {
        case 0:
          return p.u >= d.u0;
        case 1:
          return p.u <= d.u1;
        case 2:
          return p.v >= d.v0;
        default:
          return p.v <= d.v1;
      }
    };
    auto cut = [&](const Vec2& a, const Vec2& b)
    {
      if (side < 2)
      {
        const double x = side == 0 ? d.u0 : d.u1;
        return Vec2{ x, a.v + (x - a.u) * (b.v - a.v) / (b.u - a.u) };
      }
      const double y = side == 2 ? d.v0 : d.v1;
      return Vec2{ a.u + (y - a.v) * (b.u - a.u) / (b.v - a.v), y };
    };
    next.clear();
    for (std::size_t i = 0; i < cur.size(); ++i)
    {
      const Vec2& a = cur[i];
      const Vec2& b = cur[(i + 1) % cur.size()];
      if (inside(a))
      {
        next.push_back(a);
        if (!inside(b))
          next.push_back(cut(a, b));
      }
      else if (inside(b))
      {
        next.push_back(cut(a, b));
      }
    }
    cur.swap(next);
  }
  // Clamp rounding and drop repeats.
  std::vector<Vec2> out;
  for (Vec2 p : cur)
  {
    p.u = std::min(std::max(p.u, d.u0), d.u1);
    p.v = std::min(std::max(p.v, d.v0), d.v1);
    if (out.empty() || out.back() != p)
      out.push_back(p);
  }
  while (out.size() > 1 && out.back() == out.front())
    out.pop_back();
  return out;
}
}

namespace
{

// One input loop cleaned: repeats within `merge` dropped, closed where it ends that close to
// its start, clipped to the domain. Returns false when it is not kept (an error or a warning
// says why).
bool CleanLoop(const std::vector<Vec2>& pts, std::size_t index, const Domain& domain, double merge,
  Loop& cleaned, Diagnostics& diagnostics, std::vector<std::size_t>& degenerate)
{
  auto close = [merge](const Vec2& a, const Vec2& b)
  { return a == b || std::hypot(a.u - b.u, a.v - b.v) <= merge; };
  cleaned.Points.reserve(pts.size());
  bool inDomain = true;
  for (const Vec2& p : pts)
  {
    if (!std::isfinite(p.u) || !std::isfinite(p.v))
    {
      diagnostics.Errors.push_back(LoopName(index) + " has a NaN or infinite coordinate");
      return false;
    }
    if (p.u < domain.u0 || p.u > domain.u1 || p.v < domain.v0 || p.v > domain.v1)
    {
      inDomain = false;
    }
    if (cleaned.Points.empty() || !close(cleaned.Points.back(), p))
    {
      cleaned.Points.push_back(p);
    }
  }
  // A loop whose end comes back within the tolerance of its start is closed there.
  while (cleaned.Points.size() > 1 && close(cleaned.Points.back(), cleaned.Points.front()))
  {
    cleaned.Points.pop_back();
  }
  if (cleaned.Points.size() < 3)
  {
    degenerate.push_back(index); // dropped, reported with the others by PrepareLoops
    return false;
  }
  if (!inDomain)
  {
    std::ostringstream msg;
    msg << LoopName(index) << " leaves the domain [" << domain.u0 << ", " << domain.u1 << "] x ["
        << domain.v0 << ", " << domain.v1 << "]";
    cleaned.Points = ClipToDomain(cleaned.Points, domain);
    if (cleaned.Points.size() < 3 || SignedArea(cleaned.Points) == 0.0)
    {
      diagnostics.Warnings.push_back(msg.str() + " and lies outside it: ignored");
      return false;
    }
    diagnostics.Warnings.push_back(msg.str() + ": clipped to it");
  }
  return true;
}

// Orients every loop so that the even-odd region is on its left. Take the loop's steepest
// edge e and its midpoint m: the point just left of e is inside iff the number of other
// edges crossed by a ray from m, plus one when e points up (the ray from the left point
// then crosses e itself), is odd.
void OrientLoops(std::vector<Loop>& loops)
{
  std::vector<bool> reverse(loops.size(), false);
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const std::vector<Vec2>& pts = loops[l].Points;
    const std::size_t n = pts.size();
    std::size_t steepest = 0;
    double steepestDv = -1.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double dv = std::abs(pts[(i + 1) % n].v - pts[i].v);
      if (dv > steepestDv)
      {
        steepestDv = dv;
        steepest = i;
      }
    }
    const Vec2& a = pts[steepest];
    const Vec2& b = pts[(steepest + 1) % n];
    const Vec2 m{ 0.5 * (a.u + b.u), 0.5 * (a.v + b.v) };
    const std::size_t crossings = RayCrossings(m, loops, l, steepest) + (b.v > a.v ? 1 : 0);
    reverse[l] = (crossings % 2) == 0;
  }
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    if (reverse[l])
    {
      std::reverse(loops[l].Points.begin(), loops[l].Points.end());
    }
  }
}

} // namespace

void PrepareLoops(Span<const Loop> input, const Domain& domain, std::vector<Loop>& prepared,
  Diagnostics& diagnostics, double mergeTolerance)
{
  prepared.clear();
  std::vector<std::size_t> sourceIndex;
  std::vector<std::size_t> degenerate; // loops without area: fewer than 3 points, or area 0
  const double merge = mergeTolerance * std::hypot(domain.u1 - domain.u0, domain.v1 - domain.v0);
  for (std::size_t l = 0; l < input.size(); ++l)
  {
    Loop cleaned;
    if (CleanLoop(input[l].Points, l, domain, merge, cleaned, diagnostics, degenerate))
    {
      prepared.push_back(std::move(cleaned));
      sourceIndex.push_back(l);
    }
  }
  if (!diagnostics.Ok())
  {
    prepared.clear();
    return;
  }

  // Loops that cross, overlap or touch are re-formed into the even-odd region's boundary.
  // Vertices this close to a segment count as on it: the merge distance, but at least the
  // rounding level at which the lattice stages make computed points one.
  const double onSegment =
    std::max(merge, tolerance::DomainRounding(domain.u0, domain.u1, domain.v0, domain.v1));
  // One warning for every loop dropped for bounding nothing.
  auto reportDropped = [&]()
  {
    if (degenerate.empty())
      return;
    std::sort(degenerate.begin(), degenerate.end());
    std::ostringstream msg;
    msg << degenerate.size() << " of " << input.size()
        << " trim loops dropped (fewer than 3 distinct points, or no area): loop"
        << (degenerate.size() > 1 ? "s " : " ");
    for (std::size_t k = 0; k < degenerate.size() && k < 5; ++k)
      msg << (k ? ", " : "") << degenerate[k];
    if (degenerate.size() > 5)
      msg << " and " << degenerate.size() - 5 << " more";
    diagnostics.Warnings.push_back(msg.str());
  };
  // A loop with no signed area that bounds nothing even alone (a zero-width ring folding back
  // on itself) is dropped here too; one with lobes that cancel (a bowtie) is not.
  {
    std::vector<Loop> kept;
    std::vector<std::size_t> keptIndex;
    for (std::size_t l = 0; l < prepared.size(); ++l)
    {
      if (SignedArea(prepared[l].Points) == 0.0 &&
        EvenOddBoundary(Span<const Loop>(&prepared[l], 1), onSegment).empty())
      {
        degenerate.push_back(sourceIndex[l]);
        continue;
      }
      kept.push_back(std::move(prepared[l]));
      keptIndex.push_back(sourceIndex[l]);
    }
    prepared.swap(kept);
    sourceIndex.swap(keptIndex);
  }
  if (LoopsIntersect(prepared, onSegment))
  {
    reportDropped();
    diagnostics.Warnings.push_back(
      "trim loops cross, overlap or touch: meshing the region they bound under the even-odd rule");
    prepared = EvenOddBoundary(prepared, onSegment);
    return;
  }
  // Simple loops enclosing no area (zero-width rings, collapsed holes) bound nothing either.
  std::vector<Loop> nonDegenerate;
  for (std::size_t l = 0; l < prepared.size(); ++l)
  {
    if (SignedArea(prepared[l].Points) == 0.0)
    {
      degenerate.push_back(sourceIndex[l]);
      continue;
    }
    nonDegenerate.push_back(std::move(prepared[l]));
  }
  prepared.swap(nonDegenerate);
  reportDropped();
  OrientLoops(prepared);
}

} // namespace lattice
