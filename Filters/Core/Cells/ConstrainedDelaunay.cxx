#include "ConstrainedDelaunay.h"

#include "Predicates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lattice
{

namespace
{
constexpr std::uint8_t kConstrained = 1; // a constraint edge
constexpr std::uint8_t kParity = 2;      // odd boundary multiplicity: a region boundary
constexpr std::uint8_t kSplittable = 4;  // may get a Steiner point

// sin^2 of the smallest angle of triangle (a, b, c) (0 when degenerate).
double MinAngleSin2(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double la = (b.u - c.u) * (b.u - c.u) + (b.v - c.v) * (b.v - c.v);
  const double lb = (c.u - a.u) * (c.u - a.u) + (c.v - a.v) * (c.v - a.v);
  const double lc = (a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v);
  const double cross = Orient(a, b, c);
  // The smallest angle is opposite the shortest edge: sin = cross / (product of the others).
  const double product = la <= lb && la <= lc ? lb * lc : (lb <= lc ? la * lc : la * lb);
  return product > 0.0 ? cross * cross / product : 0.0;
}

inline int Next(int h)
{
  return h % 3 == 2 ? h - 2 : h + 1;
}
inline int Prev(int h)
{
  return h % 3 == 0 ? h + 2 : h - 1;
}

// Shewchuk's Grow-Expansion with zero elimination: adds x to the non-overlapping expansion
// e[0..n) (increasing magnitude), in place.
inline void Grow(double* e, int& n, double x)
{
  double q = x;
  int k = 0;
  for (int i = 0; i < n; ++i)
  {
    const double sum = q + e[i];
    const double bVirtual = sum - q;
    const double aVirtual = sum - bVirtual;
    const double error = (q - aVirtual) + (e[i] - bVirtual);
    if (error != 0.0)
    {
      e[k++] = error;
    }
    q = sum;
  }
  if (q != 0.0)
  {
    e[k++] = q;
  }
  n = k;
}

// Exact a - b as an expansion of up to two components.
inline int TwoDiff(double a, double b, double* out)
{
  const double x = a - b;
  const double bVirtual = a - x;
  const double aVirtual = x + bVirtual;
  const double error = (a - aVirtual) + (bVirtual - b);
  int n = 0;
  if (error != 0.0)
  {
    out[n++] = error;
  }
  if (x != 0.0)
  {
    out[n++] = x;
  }
  return n;
}

// Adds sign * (e * f) exactly into the accumulator acc.
inline void AddProduct(
  const double* e, int ne, const double* f, int nf, double sign, double* acc, int& nacc)
{
  for (int i = 0; i < ne; ++i)
  {
    for (int j = 0; j < nf; ++j)
    {
      const double a = sign * e[i];
      const double p = a * f[j];
      Grow(acc, nacc, std::fma(a, f[j], -p));
      Grow(acc, nacc, p);
    }
  }
}

double ExactInCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  double adx[2], ady[2], bdx[2], bdy[2], cdx[2], cdy[2];
  const int nadx = TwoDiff(a.u, d.u, adx), nady = TwoDiff(a.v, d.v, ady);
  const int nbdx = TwoDiff(b.u, d.u, bdx), nbdy = TwoDiff(b.v, d.v, bdy);
  const int ncdx = TwoDiff(c.u, d.u, cdx), ncdy = TwoDiff(c.v, d.v, cdy);
  // lifts and 2x2 minors: at most 16 components each
  double alift[16], blift[16], clift[16], abc[16], bca[16], cab[16];
  int na = 0, nb = 0, nc = 0, n1 = 0, n2 = 0, n3 = 0;
  AddProduct(adx, nadx, adx, nadx, 1.0, alift, na);
  AddProduct(ady, nady, ady, nady, 1.0, alift, na);
  AddProduct(bdx, nbdx, bdx, nbdx, 1.0, blift, nb);
  AddProduct(bdy, nbdy, bdy, nbdy, 1.0, blift, nb);
  AddProduct(cdx, ncdx, cdx, ncdx, 1.0, clift, nc);
  AddProduct(cdy, ncdy, cdy, ncdy, 1.0, clift, nc);
  AddProduct(bdx, nbdx, cdy, ncdy, 1.0, abc, n1); // bdx cdy - cdx bdy
  AddProduct(cdx, ncdx, bdy, nbdy, -1.0, abc, n1);
  AddProduct(cdx, ncdx, ady, nady, 1.0, bca, n2); // cdx ady - adx cdy
  AddProduct(adx, nadx, cdy, ncdy, -1.0, bca, n2);
  AddProduct(adx, nadx, bdy, nbdy, 1.0, cab, n3); // adx bdy - bdx ady
  AddProduct(bdx, nbdx, ady, nady, -1.0, cab, n3);
  double det[1536];
  int n = 0;
  AddProduct(alift, na, abc, n1, 1.0, det, n);
  AddProduct(blift, nb, bca, n2, 1.0, det, n);
  AddProduct(clift, nc, cab, n3, 1.0, det, n);
  return n ? det[n - 1] : 0.0;
}

// Hilbert index of (x, y) on a 2^16 grid.
std::uint64_t HilbertIndex(std::uint32_t x, std::uint32_t y)
{
  const std::uint32_t n = 1u << 16;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2)
  {
    const std::uint32_t rx = (x & s) ? 1u : 0u;
    const std::uint32_t ry = (y & s) ? 1u : 0u;
    d += static_cast<std::uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0)
    {
      if (rx == 1)
      {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

inline bool Finite(const Vec2& p)
{
  return std::isfinite(p.u) && std::isfinite(p.v);
}

// The ring's vertices without consecutive repeats (nor a last one repeating the first) into
// `v`; false when there are more than `max` of them or a coordinate is not finite.
bool DistinctRingVertices(const Ring& ring, std::size_t max, std::vector<const RingVertex*>& v)
{
  v.clear();
  for (const RingVertex& x : ring)
  {
    if (!Finite(x.P))
      return false;
    if (!v.empty() && x.P == v.back()->P)
      continue;
    if (v.size() == max)
      return false;
    v.push_back(&x);
  }
  while (!v.empty() && v.back()->P == v.front()->P)
    v.pop_back();
  return true;
}
} // namespace

double RobustInCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  const double adx = a.u - d.u, ady = a.v - d.v;
  const double bdx = b.u - d.u, bdy = b.v - d.v;
  const double cdx = c.u - d.u, cdy = c.v - d.v;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
    alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * alift +
    (std::abs(cdxady) + std::abs(adxcdy)) * blift + (std::abs(adxbdy) + std::abs(bdxady)) * clift;
  const double eps = std::numeric_limits<double>::epsilon() * 0.5;
  const double bound = (10.0 + 96.0 * eps) * eps * permanent;
  if (det > bound || -det > bound)
  {
    return det;
  }
  return ExactInCircle(a, b, c, d);
}

bool ConstrainedDelaunay::Triangulate(const std::vector<const Ring*>& rings, const CellBox& box,
  const RefinementOptions& options, std::int64_t firstNewId, Buffer<std::int64_t>& triangles,
  std::vector<Vec2>& newPoints)
{
  this->Stats = CdtStats();
  if (this->TriangulateSmall(rings, options, triangles))
    return true;
  bool ok = false;
  try
  {
    // The general path also takes a ring whose ear-clipped start fails.
    ok = this->EarClipRing(rings) && this->RunFromRing(box, options);
    if (!ok)
    {
      this->Stats = CdtStats();
      ok = this->Run(rings, box, options);
    }
  }
  catch (...)
  {
    ok = false;
  }
  if (!ok)
  {
    this->Stats = CdtStats();
    return false;
  }
  // Check everything written before appending anything.
  const std::size_t ntri = this->Alive.size();
  std::size_t count = 0;
  for (std::size_t t = 0; t < ntri; ++t)
  {
    if (!this->Alive[t] || !this->Region[t])
    {
      continue;
    }
    const int a = this->V[3 * t], b = this->V[3 * t + 1], c = this->V[3 * t + 2];
    if (a < 3 || b < 3 || c < 3 || RobustOrient(this->P[a], this->P[b], this->P[c]) <= 0.0)
    {
      this->Stats = CdtStats();
      return false;
    }
    ++count;
  }
  const std::size_t first = triangles.size();
  triangles.resize(first + 3 * count);
  std::int64_t* out = triangles.data() + first;
  for (std::size_t k = this->FirstSteiner; k < this->P.size(); ++k)
  {
    this->Ids[k] = firstNewId + static_cast<std::int64_t>(k - this->FirstSteiner);
  }
  for (std::size_t t = 0; t < ntri; ++t)
  {
    if (this->Alive[t] && this->Region[t])
    {
      *out++ = this->Ids[this->V[3 * t]];
      *out++ = this->Ids[this->V[3 * t + 1]];
      *out++ = this->Ids[this->V[3 * t + 2]];
    }
  }
  newPoints.insert(newPoints.end(),
    this->P.begin() + static_cast<std::ptrdiff_t>(this->FirstSteiner), this->P.end());
  this->Stats.Triangles = count;
  return true;
}

bool ConstrainedDelaunay::TriangulateSmall(const std::vector<const Ring*>& rings,
  const RefinementOptions& options, Buffer<std::int64_t>& triangles)
{
  // Most cut cells are one convex triangle or quadrilateral whose Delaunay triangulation is
  // already good: written directly, it is the result the general path would give.
  if (rings.size() != 1)
    return false;
  std::vector<const RingVertex*>& v = this->RingV;
  if (!DistinctRingVertices(*rings[0], 4, v) || v.size() < 3)
    return false;
  const int n = static_cast<int>(v.size());
  for (int k = 0; k < n; ++k)
    if (RobustOrient(v[k]->P, v[(k + 1) % n]->P, v[(k + 2) % n]->P) <= 0.0)
      return false; // not strictly convex
  int t[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
  if (n == 4 && RobustInCircle(v[0]->P, v[1]->P, v[2]->P, v[3]->P) > 0.0)
  {
    // The other diagonal is the Delaunay one.
    t[0][0] = 1, t[0][1] = 2, t[0][2] = 3;
    t[1][0] = 1, t[1][1] = 3, t[1][2] = 0;
  }
  const int count = n == 4 ? 2 : 1;
  const double pi = 3.14159265358979323846;
  const double target = std::sin(std::min(options.MinimumAngle, 60.0) * pi / 180.0);
  for (int k = 0; k < count; ++k)
    if (options.MinimumAngle > 0.0 &&
      MinAngleSin2(v[t[k][0]]->P, v[t[k][1]]->P, v[t[k][2]]->P) < target * target)
      return false; // to be refined
  for (int k = 0; k < count; ++k)
    for (int c = 0; c < 3; ++c)
      triangles.push_back(v[t[k][c]]->Id);
  this->Stats.Triangles = static_cast<std::size_t>(count);
  return true;
}

void ConstrainedDelaunay::SetUp(const CellBox& box, const RefinementOptions& options)
{
  this->Box = box;
  this->SplitTrim = options.SplitTrimSegments;
  // a few ulps of slack: points a few ulps off a lattice line still count as on it
  const double scale = std::max({ std::abs(box.u0), std::abs(box.u1), std::abs(box.v0),
    std::abs(box.v1), box.u1 - box.u0, box.v1 - box.v0 });
  this->SideTolerance =
    std::max(0.0, options.SideTolerance) + 8.0 * std::numeric_limits<double>::epsilon() * scale;
  this->V.clear();
  this->Twin.clear();
  this->Flag.clear();
  this->Alive.clear();
  this->Region.clear();
  this->Mark.clear();
  this->InCav.clear();
  this->FreeTris.clear();
  this->Stamp = 0;
}

void ConstrainedDelaunay::RefineWithin(const CellBox& box, const RefinementOptions& options)
{
  if (options.MinimumAngle > 0.0)
  {
    const double cap =
      std::max(0.0, options.PointsPerVertex) * static_cast<double>(this->RingVertexCount) + 8.0;
    this->Refine(box, options, static_cast<std::size_t>(cap));
  }
}

bool ConstrainedDelaunay::EarClipRing(const std::vector<const Ring*>& rings)
{
  // One simple counter-clockwise ring of a few vertices (most cut cells): ear clipping gives a
  // triangulation of it in O(n^2) for tiny n, without the general path's super-triangle, whose
  // huge circumcircles make every early insertion's cavity hold nearly every triangle.
  constexpr std::size_t kMax = 24;
  if (rings.size() != 1 || !rings[0] || rings[0]->size() > 2 * kMax)
    return false;
  this->RingVertexCount = rings[0]->size();
  std::vector<const RingVertex*>& v = this->RingV;
  if (!DistinctRingVertices(*rings[0], kMax, v))
    return false;
  const int n = static_cast<int>(v.size());
  if (n < 3)
    return false;
  // Simple and counter-clockwise: no vertex repeated, no spike, no two edges meeting other
  // than consecutive ones at their shared end, positive area.
  double area2 = 0.0;
  for (int k = 0; k < n; ++k)
  {
    const Vec2& a = v[k]->P;
    const Vec2& b = v[(k + 1) % n]->P;
    const Vec2& c = v[(k + 2) % n]->P;
    area2 += (a.u - v[0]->P.u) * (b.v - v[0]->P.v) - (a.v - v[0]->P.v) * (b.u - v[0]->P.u);
    if (RobustOrient(a, b, c) == 0.0 &&
      (b.u - a.u) * (c.u - b.u) + (b.v - a.v) * (c.v - b.v) <= 0.0)
      return false;
    const double u0 = std::min(a.u, b.u), u1 = std::max(a.u, b.u);
    const double v0 = std::min(a.v, b.v), v1 = std::max(a.v, b.v);
    for (int m = k + 1; m < n; ++m)
    {
      const Vec2& c0 = v[m]->P;
      if (c0 == a)
        return false;
      if (m == k + 1 || (k == 0 && m == n - 1))
        continue; // consecutive edges
      const Vec2& c1 = v[(m + 1) % n]->P;
      if (std::max(c0.u, c1.u) < u0 || std::min(c0.u, c1.u) > u1 || std::max(c0.v, c1.v) < v0 ||
        std::min(c0.v, c1.v) > v1)
        continue;
      if (SegmentsMeet(a, b, c0, c1))
        return false;
    }
  }
  if (!(area2 > 0.0))
    return false;
  // Ear clipping: the first vertex (in ring order) turning left with no other remaining
  // vertex in or on its triangle.
  std::vector<std::array<int, 3>>& tri = this->RingTri;
  tri.clear();
  int rest[kMax];
  for (int k = 0; k < n; ++k)
    rest[k] = k;
  int m = n;
  while (m > 3)
  {
    int ear = -1;
    for (int k = 0; k < m && ear < 0; ++k)
    {
      const Vec2& a = v[rest[(k + m - 1) % m]]->P;
      const Vec2& b = v[rest[k]]->P;
      const Vec2& c = v[rest[(k + 1) % m]]->P;
      if (RobustOrient(a, b, c) <= 0.0)
        continue;
      bool empty = true;
      for (int r = 0; r < m && empty; ++r)
      {
        if (r == k || r == (k + m - 1) % m || r == (k + 1) % m)
          continue;
        const Vec2& q = v[rest[r]]->P;
        empty = !(RobustOrient(a, b, q) >= 0.0 && RobustOrient(b, c, q) >= 0.0 &&
          RobustOrient(c, a, q) >= 0.0);
      }
      if (empty)
        ear = k;
    }
    if (ear < 0)
      return false;
    tri.push_back({ rest[(ear + m - 1) % m], rest[ear], rest[(ear + 1) % m] });
    for (int r = ear; r + 1 < m; ++r)
      rest[r] = rest[r + 1];
    --m;
  }
  if (RobustOrient(v[rest[0]]->P, v[rest[1]]->P, v[rest[2]]->P) <= 0.0)
    return false;
  tri.push_back({ rest[0], rest[1], rest[2] });
  return true;
}

bool ConstrainedDelaunay::RunFromRing(const CellBox& box, const RefinementOptions& options)
{
  // The ear clipping of EarClipRing as half-edges (ring segments constrained, with no triangle
  // outside: refinement never crosses a constraint, and splits them without one), flipped to
  // the constrained Delaunay triangulation, then refined like the general path's.
  this->SetUp(box, options);
  const std::vector<const RingVertex*>& v = this->RingV;
  const int n = static_cast<int>(v.size());
  this->P.assign(3, Vec2());
  this->Ids.assign(3, -1);
  for (const RingVertex* x : v)
  {
    this->P.push_back(x->P);
    this->Ids.push_back(x->Id);
  }
  this->FirstSteiner = this->P.size();
  this->VertEdge.assign(this->P.size(), -1);
  this->Scratch.assign(this->P.size(), -1);
  for (const std::array<int, 3>& t3 : this->RingTri)
  {
    const int t = this->NewTriangle();
    for (int i = 0; i < 3; ++i)
    {
      this->V[3 * t + i] = 3 + t3[i];
      this->VertEdge[3 + t3[i]] = 3 * t + i;
    }
    this->Alive[t] = 1;
    this->Region[t] = 1;
  }
  // Twins: half-edges (a, b) and (b, a), found through a sorted list of keys.
  const std::size_t nh = this->V.size();
  this->Keys.resize(nh);
  const std::uint64_t stride = static_cast<std::uint64_t>(n) + 3;
  for (std::size_t h = 0; h < nh; ++h)
    this->Keys[h] = (static_cast<std::uint64_t>(this->V[h]) * stride +
                      static_cast<std::uint64_t>(this->V[Next(static_cast<int>(h))]))
        << 16 |
      h;
  std::sort(this->Keys.begin(), this->Keys.end());
  this->LawsonStack.clear();
  for (std::size_t h = 0; h < nh; ++h)
  {
    const int a = this->V[h], b = this->V[Next(static_cast<int>(h))];
    const std::uint64_t want =
      static_cast<std::uint64_t>(b) * stride + static_cast<std::uint64_t>(a);
    auto it = std::lower_bound(this->Keys.begin(), this->Keys.end(), want << 16);
    if (it != this->Keys.end() && (*it >> 16) == want)
    {
      this->Twin[h] = static_cast<int>(*it & 0xffff);
      if (a < b)
      {
        this->LawsonStack.push_back(a);
        this->LawsonStack.push_back(b);
      }
    }
    else
    {
      // A ring segment (it has no triangle on its other side).
      this->Flag[h] = static_cast<std::uint8_t>(
        kConstrained | kParity | (this->Splittable(a, b) ? kSplittable : 0));
    }
  }
  this->LastTri = 0;
  if (!this->RestoreDelaunay())
    return false;
  this->RefineWithin(box, options);
  return true;
}

bool ConstrainedDelaunay::Run(
  const std::vector<const Ring*>& rings, const CellBox& box, const RefinementOptions& options)
{
  this->SetUp(box, options);
  if (!this->CollectInput(rings))
  {
    return false;
  }
  this->FirstSteiner = this->P.size();
  if (this->P.size() < 6) // fewer than three distinct points: an empty region
  {
    return true;
  }
  if (!this->BuildDelaunay() || !this->InsertSegments(box, options.SplitTrimSegments) ||
    !this->MarkRegion())
  {
    return false;
  }
  this->RefineWithin(box, options);
  return true;
}

// Ring vertices without consecutive repeats; points deduplicated by exact coordinates (the
// first id in ring order is kept). Vertices 0..2 are the super-triangle's.
bool ConstrainedDelaunay::CollectInput(const std::vector<const Ring*>& rings)
{
  this->RingStart.clear();
  this->FlatP.clear();
  this->FlatId.clear();
  this->RingVertexCount = 0;
  for (const Ring* ring : rings)
  {
    if (!ring)
    {
      continue;
    }
    this->RingVertexCount += ring->size();
    const std::size_t start = this->FlatP.size();
    for (const RingVertex& rv : *ring)
    {
      if (!Finite(rv.P))
      {
        return false;
      }
      if (this->FlatP.size() > start && this->FlatP.back() == rv.P)
      {
        continue;
      }
      this->FlatP.push_back(rv.P);
      this->FlatId.push_back(rv.Id);
    }
    while (this->FlatP.size() > start + 1 && this->FlatP.back() == this->FlatP[start])
    {
      this->FlatP.pop_back();
      this->FlatId.pop_back();
    }
    if (this->FlatP.size() - start < 2)
    {
      this->FlatP.resize(start);
      this->FlatId.resize(start);
      continue;
    }
    this->RingStart.push_back(static_cast<int>(start));
  }
  this->RingStart.push_back(static_cast<int>(this->FlatP.size()));
  const std::size_t n = this->FlatP.size();
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max() / 8))
  {
    return false;
  }
  this->Order.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    this->Order[i] = static_cast<int>(i);
  }
  const std::vector<Vec2>& fp = this->FlatP;
  std::sort(this->Order.begin(), this->Order.end(),
    [&fp](int a, int b)
    {
      const Vec2& pa = fp[a];
      const Vec2& pb = fp[b];
      if (pa.u != pb.u)
        return pa.u < pb.u;
      if (pa.v != pb.v)
        return pa.v < pb.v;
      return a < b;
    });
  // FlatVertex[i]: first the representative flat index, then the vertex index.
  this->FlatVertex.resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const int i = this->Order[k];
    this->FlatVertex[i] =
      (k > 0 && fp[this->Order[k - 1]] == fp[i]) ? this->FlatVertex[this->Order[k - 1]] : i;
  }
  this->P.assign(3, Vec2());
  this->Ids.assign(3, -1);
  for (std::size_t i = 0; i < n; ++i)
  {
    const int rep = this->FlatVertex[i];
    if (rep == static_cast<int>(i))
    {
      this->FlatVertex[i] = static_cast<int>(this->P.size());
      this->P.push_back(fp[i]);
      this->Ids.push_back(this->FlatId[i]);
    }
    else
    {
      this->FlatVertex[i] = this->FlatVertex[rep]; // rep < i: already a vertex index
    }
  }
  return true;
}

int ConstrainedDelaunay::NewTriangle()
{
  if (!this->FreeTris.empty())
  {
    const int t = this->FreeTris.back();
    this->FreeTris.pop_back();
    return t;
  }
  const int t = static_cast<int>(this->Alive.size());
  for (int k = 0; k < 3; ++k)
  {
    this->V.push_back(0);
    this->Twin.push_back(-1);
    this->Flag.push_back(0);
  }
  this->Alive.push_back(0);
  this->Region.push_back(0);
  this->Mark.push_back(0);
  this->InCav.push_back(0);
  return t;
}

bool ConstrainedDelaunay::BuildDelaunay()
{
  const std::size_t n = this->P.size();
  double u0 = this->P[3].u, u1 = u0, v0 = this->P[3].v, v1 = v0;
  for (std::size_t i = 4; i < n; ++i)
  {
    u0 = std::min(u0, this->P[i].u);
    u1 = std::max(u1, this->P[i].u);
    v0 = std::min(v0, this->P[i].v);
    v1 = std::max(v1, this->P[i].v);
  }
  double d = std::max(u1 - u0, v1 - v0);
  if (!(d > 0.0) || !std::isfinite(d))
  {
    return false;
  }
  const double cu = 0.5 * (u0 + u1), cv = 0.5 * (v0 + v1);
  this->P[0] = { cu - 40.0 * d, cv - 30.0 * d };
  this->P[1] = { cu + 40.0 * d, cv - 30.0 * d };
  this->P[2] = { cu, cv + 50.0 * d };
  this->VertEdge.assign(n, -1);
  this->Scratch.assign(n, -1);
  const int t0 = this->NewTriangle();
  for (int i = 0; i < 3; ++i)
  {
    this->V[3 * t0 + i] = i;
    this->Twin[3 * t0 + i] = -1;
    this->Flag[3 * t0 + i] = 0;
    this->VertEdge[i] = 3 * t0 + i;
  }
  this->Alive[t0] = 1;
  this->LastTri = t0;
  // Hilbert order.
  this->Keys.resize(n - 3);
  const double su = u1 > u0 ? 65535.0 / (u1 - u0) : 0.0;
  const double sv = v1 > v0 ? 65535.0 / (v1 - v0) : 0.0;
  for (std::size_t i = 3; i < n; ++i)
  {
    const auto x = static_cast<std::uint32_t>((this->P[i].u - u0) * su);
    const auto y = static_cast<std::uint32_t>((this->P[i].v - v0) * sv);
    this->Keys[i - 3] = (HilbertIndex(std::min(x, 65535u), std::min(y, 65535u)) << 32) | i;
  }
  std::sort(this->Keys.begin(), this->Keys.end());
  for (std::uint64_t key : this->Keys)
  {
    const int p = static_cast<int>(key & 0xffffffffu);
    int blocked = -1;
    const int t = this->LocateFrom(this->LastTri, this->P[p], blocked);
    int encroached = -1;
    if (t < 0 || !this->BuildCavity(p, t, -1, -1, false, encroached))
    {
      return false;
    }
    this->CommitCavity(p, -1, -1, 0);
  }
  return true;
}

// Visibility walk towards p, never across a constraint. Returns the triangle containing p
// (closed), or -1 with `blocked` the constraint half-edge in the way (or -1 on failure).
int ConstrainedDelaunay::LocateFrom(int t, const Vec2& p, int& blocked) const
{
  blocked = -1;
  const std::size_t limit = 4 * this->Alive.size() + 64;
  for (std::size_t step = 0; step < limit; ++step)
  {
    int cross = -1, constrained = -1;
    for (int k = 0; k < 3; ++k)
    {
      const int he = 3 * t + static_cast<int>((static_cast<std::size_t>(k) + step) % 3);
      if (RobustOrient(this->P[this->V[he]], this->P[this->V[Next(he)]], p) < 0.0)
      {
        if (this->Flag[he] & kConstrained)
        {
          if (constrained < 0)
            constrained = he;
        }
        else
        {
          cross = he;
          break;
        }
      }
    }
    if (cross >= 0)
    {
      const int tw = this->Twin[cross];
      if (tw < 0)
      {
        return -1;
      }
      t = tw / 3;
      continue;
    }
    if (constrained >= 0)
    {
      blocked = constrained;
      return -1;
    }
    return t;
  }
  return -1;
}

// Bowyer-Watson cavity of point p: triangles whose circumcircle holds p strictly, connected to
// the seeds without crossing a constraint (freeEdge, being split, excepted). Checks that the
// cavity is a disk seen strictly from p (so the new triangles are counter-clockwise) and, with
// checkEncroach, reports the first constraint on its boundary whose diametral circle holds p.
bool ConstrainedDelaunay::BuildCavity(
  int p, int seed0, int seed1, int freeEdge, bool checkEncroach, int& encroached)
{
  encroached = -1;
  ++this->Stamp;
  this->CavTris.clear();
  this->CavBoundary.clear();
  this->Stack.clear();
  const Vec2 x = this->P[p];
  auto take = [this](int t)
  {
    this->Mark[t] = this->Stamp;
    this->InCav[t] = 1;
    this->CavTris.push_back(t);
    this->Stack.push_back(t);
  };
  take(seed0);
  if (seed1 >= 0 && seed1 != seed0)
  {
    take(seed1);
  }
  const int freeTwin = freeEdge >= 0 ? this->Twin[freeEdge] : -1;
  while (!this->Stack.empty())
  {
    const int t = this->Stack.back();
    this->Stack.pop_back();
    for (int i = 0; i < 3; ++i)
    {
      const int he = 3 * t + i;
      const int tw = this->Twin[he];
      if (he == freeEdge && tw < 0)
        continue; // a ring segment with nothing outside, being split: its halves replace it
      if (tw < 0 || ((this->Flag[he] & kConstrained) && he != freeEdge && he != freeTwin))
      {
        this->CavBoundary.push_back(he);
        continue;
      }
      const int nt = tw / 3;
      if (this->Mark[nt] == this->Stamp)
      {
        if (!this->InCav[nt])
          this->CavBoundary.push_back(he);
        continue;
      }
      this->Mark[nt] = this->Stamp;
      if (RobustInCircle(this->P[this->V[3 * nt]], this->P[this->V[3 * nt + 1]],
            this->P[this->V[3 * nt + 2]], x) > 0.0)
      {
        take(nt);
      }
      else
      {
        this->CavBoundary.push_back(he);
      }
    }
  }
  for (int t : this->CavTris)
  {
    this->InCav[t] = 0;
  }
  // A disk's boundary has two edges more than its triangles; one fewer when the split
  // segment, with no triangle outside, left it open.
  const bool open = freeEdge >= 0 && freeTwin < 0;
  bool ok = this->CavBoundary.size() == this->CavTris.size() + (open ? 1 : 2);
  for (std::size_t k = 0; ok && k < this->CavBoundary.size(); ++k)
  {
    const int he = this->CavBoundary[k];
    const int a = this->V[he], b = this->V[Next(he)];
    if (this->Scratch[a] != -1 || RobustOrient(this->P[a], this->P[b], x) <= 0.0)
    {
      ok = false;
      break;
    }
    this->Scratch[a] = 0;
    if (checkEncroach && encroached < 0 && (this->Flag[he] & kConstrained))
    {
      const Vec2& pa = this->P[a];
      const Vec2& pb = this->P[b];
      if (this->Flag[he] & kSplittable)
      {
        // Ruppert: inside the diametral circle of a segment that may be split.
        if ((pa.u - x.u) * (pb.u - x.u) + (pa.v - x.v) * (pb.v - x.v) <= 0.0)
          encroached = he;
      }
      else
      {
        // A segment that stays whole gets x as the apex of its triangle: refused when that
        // triangle would have a base angle under the target (x over the segment, lower than
        // tan(target) times the distance to the nearer end) and be worse than the one it
        // replaces.
        const double eu = pb.u - pa.u, ev = pb.v - pa.v;
        const double l2 = eu * eu + ev * ev;
        const double along = ((x.u - pa.u) * eu + (x.v - pa.v) * ev) / l2;
        const double height = std::abs(eu * (x.v - pa.v) - ev * (x.u - pa.u)) / l2;
        if (along > 0.0 && along < 1.0 && height < this->TanTarget * std::min(along, 1.0 - along) &&
          MinAngleSin2(pa, pb, x) < MinAngleSin2(pa, pb, this->P[this->V[Prev(he)]]))
          encroached = he;
      }
    }
  }
  for (int he : this->CavBoundary)
  {
    this->Scratch[this->V[he]] = -1;
  }
  return ok;
}

// Replaces the cavity by the fan of triangles (boundary edge, p). With splitA/splitB (a
// segment split at p), the spokes to them become constraints with splitFlags.
void ConstrainedDelaunay::CommitCavity(int p, int splitA, int splitB, std::uint8_t splitFlags)
{
  const std::size_t nb = this->CavBoundary.size();
  this->BoundaryTwin.resize(nb);
  this->BoundaryFlag.resize(nb);
  this->BoundaryRegion.resize(nb);
  this->BoundaryX.resize(nb);
  this->BoundaryY.resize(nb);
  for (std::size_t k = 0; k < nb; ++k)
  {
    const int he = this->CavBoundary[k];
    this->BoundaryTwin[k] = this->Twin[he];
    this->BoundaryFlag[k] = this->Flag[he];
    this->BoundaryRegion[k] = this->Region[he / 3];
    this->BoundaryX[k] = this->V[he];
    this->BoundaryY[k] = this->V[Next(he)];
  }
  this->NewTris.assign(this->CavTris.begin(), this->CavTris.end());
  while (this->NewTris.size() < nb)
  {
    this->NewTris.push_back(this->NewTriangle());
  }
  for (std::size_t k = 0; k < nb; ++k)
  {
    const int t = this->NewTris[k];
    const int x = this->BoundaryX[k];
    this->V[3 * t] = x;
    this->V[3 * t + 1] = this->BoundaryY[k];
    this->V[3 * t + 2] = p;
    const int ot = this->BoundaryTwin[k];
    this->Twin[3 * t] = ot;
    if (ot >= 0)
    {
      this->Twin[ot] = 3 * t;
    }
    this->Flag[3 * t] = this->BoundaryFlag[k];
    // The spoke back to x: linked below, unless x ends an open boundary (the split segment's
    // half from p, on the hull).
    this->Twin[3 * t + 2] = -1;
    this->Flag[3 * t + 2] = (x == splitA || x == splitB) ? splitFlags : std::uint8_t(0);
    this->Region[t] = this->BoundaryRegion[k];
    this->Alive[t] = 1;
    this->Scratch[x] = t;
    this->VertEdge[x] = 3 * t;
  }
  for (std::size_t k = 0; k < nb; ++k)
  {
    const int t = this->NewTris[k];
    const int y = this->V[3 * t + 1];
    const int t2 = this->Scratch[y];
    const std::uint8_t f = (y == splitA || y == splitB) ? splitFlags : std::uint8_t(0);
    this->Flag[3 * t + 1] = f;
    if (t2 < 0)
    {
      // y ends an open boundary: its edge to p is the split segment's half (and y starts no
      // boundary edge, so its VertEdge is set here).
      this->Twin[3 * t + 1] = -1;
      this->VertEdge[y] = 3 * t + 1;
      continue;
    }
    this->Twin[3 * t + 1] = 3 * t2 + 2;
    this->Twin[3 * t2 + 2] = 3 * t + 1;
    this->Flag[3 * t2 + 2] = f;
  }
  for (std::size_t k = 0; k < nb; ++k)
  {
    this->Scratch[this->BoundaryX[k]] = -1;
  }
  this->VertEdge[p] = 3 * this->NewTris[0] + 2;
  this->LastTri = this->NewTris[0];
}

// The half-edge from u to w, or -1.
int ConstrainedDelaunay::FindEdge(int u, int w) const
{
  const int start = this->VertEdge[u];
  if (start < 0)
  {
    return -1;
  }
  int he = start;
  std::size_t guard = 0;
  const std::size_t limit = this->Alive.size() + 8;
  do
  {
    if (this->V[Next(he)] == w)
    {
      return he;
    }
    const int tw = this->Twin[Prev(he)];
    if (tw < 0)
    {
      // on the hull: turn the other way from the start
      he = start;
      for (;;)
      {
        const int t2 = this->Twin[he];
        if (t2 < 0 || ++guard > limit)
        {
          return -1;
        }
        he = Next(t2);
        if (this->V[Next(he)] == w)
        {
          return he;
        }
      }
    }
    he = tw;
  } while (he != start && ++guard < limit);
  return -1;
}

// Flips the edge of half-edge he (both triangles must exist); returns the new diagonal's
// half-edge.
int ConstrainedDelaunay::Flip(int he)
{
  const int tw = this->Twin[he];
  const int t1 = he / 3, t2 = tw / 3;
  const int u = this->V[he], w = this->V[Next(he)], x = this->V[Prev(he)];
  const int y = this->V[Prev(tw)];
  const int e1 = Next(he), e2 = Prev(he), f1 = Next(tw), f2 = Prev(tw);
  const int oe1 = this->Twin[e1], oe2 = this->Twin[e2], of1 = this->Twin[f1], of2 = this->Twin[f2];
  const std::uint8_t fe1 = this->Flag[e1], fe2 = this->Flag[e2], ff1 = this->Flag[f1],
                     ff2 = this->Flag[f2];
  auto link = [this](int h, int o, std::uint8_t f)
  {
    this->Twin[h] = o;
    this->Flag[h] = f;
    if (o >= 0)
    {
      this->Twin[o] = h;
    }
  };
  this->V[3 * t1] = x;
  this->V[3 * t1 + 1] = u;
  this->V[3 * t1 + 2] = y;
  this->V[3 * t2] = y;
  this->V[3 * t2 + 1] = w;
  this->V[3 * t2 + 2] = x;
  link(3 * t1, oe2, fe2);
  link(3 * t1 + 1, of1, ff1);
  link(3 * t2, of2, ff2);
  link(3 * t2 + 1, oe1, fe1);
  this->Twin[3 * t1 + 2] = 3 * t2 + 2;
  this->Twin[3 * t2 + 2] = 3 * t1 + 2;
  this->Flag[3 * t1 + 2] = 0;
  this->Flag[3 * t2 + 2] = 0;
  this->VertEdge[x] = 3 * t1;
  this->VertEdge[u] = 3 * t1 + 1;
  this->VertEdge[y] = 3 * t2;
  this->VertEdge[w] = 3 * t2 + 1;
  return 3 * t1 + 2;
}

bool ConstrainedDelaunay::Splittable(int a, int b) const
{
  if (!this->SplitTrim)
  {
    return false;
  }
  const Vec2& pa = this->P[a];
  const Vec2& pb = this->P[b];
  const CellBox& x = this->Box;
  const double t = this->SideTolerance;
  auto near = [t](double x0, double x1, double line)
  { return std::abs(x0 - line) <= t && std::abs(x1 - line) <= t; };
  return !(near(pa.u, pb.u, x.u0) || near(pa.u, pb.u, x.u1) || near(pa.v, pb.v, x.v0) ||
    near(pa.v, pb.v, x.v1));
}

// One more use of the edge of half-edge he as a ring segment.
void ConstrainedDelaunay::Toggle(int he)
{
  const int tw = this->Twin[he];
  std::uint8_t f = static_cast<std::uint8_t>((this->Flag[he] | kConstrained) ^ kParity);
  f = static_cast<std::uint8_t>(f & ~kSplittable);
  if (this->Splittable(this->V[he], this->V[Next(he)]))
  {
    f |= kSplittable;
  }
  this->Flag[he] = f;
  if (tw >= 0)
  {
    this->Flag[tw] = f;
  }
}

bool ConstrainedDelaunay::InsertSegments(const CellBox& box, bool splitTrim)
{
  this->Box = box;
  this->SplitTrim = splitTrim;
  for (std::size_t r = 0; r + 1 < this->RingStart.size(); ++r)
  {
    const int s = this->RingStart[r], e = this->RingStart[r + 1];
    for (int i = s; i < e; ++i)
    {
      const int a = this->FlatVertex[i];
      const int b = this->FlatVertex[i + 1 < e ? i + 1 : s];
      if (a != b && !this->InsertSegment(a, b))
      {
        return false;
      }
    }
  }
  // Segments used an even number of times bound nothing: no longer constraints.
  this->LawsonStack.clear();
  for (std::size_t h = 0; h < this->Flag.size(); ++h)
  {
    if (this->Alive[h / 3] && (this->Flag[h] & kConstrained) && !(this->Flag[h] & kParity))
    {
      this->Flag[h] = 0;
      this->LawsonStack.push_back(this->V[h]);
      this->LawsonStack.push_back(this->V[Next(static_cast<int>(h))]);
    }
  }
  return this->RestoreDelaunay();
}

// Inserts the ring segment (a, b) as a constraint, split at the vertices lying on it.
bool ConstrainedDelaunay::InsertSegment(int a, int b)
{
  const std::size_t limit = 4 * this->Alive.size() + 64;
  std::size_t pieces = 0;
  while (a != b)
  {
    if (++pieces > this->P.size())
    {
      return false;
    }
    const Vec2 A = this->P[a];
    const Vec2 B = this->P[b];
    const int start = this->VertEdge[a];
    int he = start;
    int crossing = -1, next = -1;
    for (std::size_t guard = 0;; ++guard)
    {
      if (guard > limit)
      {
        return false;
      }
      const int v1 = this->V[Next(he)], v2 = this->V[Prev(he)];
      if (v1 == b)
      {
        next = b;
        break;
      }
      const double o1 = RobustOrient(A, B, this->P[v1]);
      if (o1 == 0.0 &&
        (this->P[v1].u - A.u) * (B.u - A.u) + (this->P[v1].v - A.v) * (B.v - A.v) > 0.0)
      {
        next = v1; // a vertex on the segment: split it there
        break;
      }
      if (o1 < 0.0 && RobustOrient(A, B, this->P[v2]) > 0.0)
      {
        crossing = Next(he);
        break;
      }
      const int tw = this->Twin[Prev(he)];
      if (tw < 0)
      {
        return false;
      }
      he = tw;
      if (he == start)
      {
        return false;
      }
    }
    if (crossing < 0)
    {
      this->Toggle(he);
      a = next;
      continue;
    }
    // Walk along (a, b) collecting the crossed edges (right, left) up to b or a vertex on it.
    this->Crossing.clear();
    int e = crossing;
    int end = -1;
    for (std::size_t guard = 0;; ++guard)
    {
      if (guard > limit || (this->Flag[e] & kConstrained))
      {
        return false; // loops, or constraints crossing properly
      }
      const int r = this->V[e], l = this->V[Next(e)];
      this->Crossing.push_back(r);
      this->Crossing.push_back(l);
      const int tw = this->Twin[e];
      if (tw < 0)
      {
        return false;
      }
      const int w = this->V[Prev(tw)];
      if (w == b)
      {
        end = b;
        break;
      }
      const double s = RobustOrient(A, B, this->P[w]);
      if (s == 0.0)
      {
        end = w;
        break;
      }
      e = s > 0.0 ? Next(tw) : Prev(tw);
    }
    // Sloan: flip crossed edges of convex quadrilaterals until none crosses (a, end).
    const Vec2 E = this->P[end];
    this->LawsonStack.clear();
    std::size_t head = 0;
    const std::size_t k = this->Crossing.size() / 2;
    const std::size_t flipLimit = 64 * (k + 2) * (k + 2) + 1024;
    for (std::size_t guard = 0; head < this->Crossing.size(); ++guard)
    {
      if (guard > flipLimit)
      {
        return false;
      }
      const int r = this->Crossing[head], l = this->Crossing[head + 1];
      head += 2;
      const int h = this->FindEdge(r, l);
      if (h < 0 || this->Twin[h] < 0)
      {
        return false;
      }
      const int x = this->V[Prev(h)], y = this->V[Prev(this->Twin[h])];
      const double sr = RobustOrient(this->P[x], this->P[y], this->P[r]);
      const double sl = RobustOrient(this->P[x], this->P[y], this->P[l]);
      if (!((sr > 0.0 && sl < 0.0) || (sr < 0.0 && sl > 0.0)))
      {
        this->Crossing.push_back(r);
        this->Crossing.push_back(l);
        continue;
      }
      this->Flip(h);
      const double sx = RobustOrient(A, E, this->P[x]);
      const double sy = RobustOrient(A, E, this->P[y]);
      if ((sx < 0.0 && sy > 0.0) || (sx > 0.0 && sy < 0.0))
      {
        this->Crossing.push_back(sx < 0.0 ? x : y);
        this->Crossing.push_back(sx < 0.0 ? y : x);
      }
      else
      {
        const int quad[10] = { x, y, x, r, r, y, y, l, l, x };
        this->LawsonStack.insert(this->LawsonStack.end(), quad, quad + 10);
      }
    }
    const int h = this->FindEdge(a, end);
    if (h < 0)
    {
      return false;
    }
    this->Toggle(h);
    if (!this->RestoreDelaunay())
    {
      return false;
    }
    a = end;
  }
  return true;
}

// Lawson flips over the edges on LawsonStack (vertex pairs) and those they uncover.
bool ConstrainedDelaunay::RestoreDelaunay()
{
  std::size_t guard = 0;
  const std::size_t limit = 64 * (this->LawsonStack.size() + this->Alive.size()) + 1024;
  while (!this->LawsonStack.empty())
  {
    if (++guard > limit)
    {
      return false;
    }
    const int w = this->LawsonStack.back();
    this->LawsonStack.pop_back();
    const int u = this->LawsonStack.back();
    this->LawsonStack.pop_back();
    const int he = this->FindEdge(u, w);
    if (he < 0 || (this->Flag[he] & kConstrained) || this->Twin[he] < 0)
    {
      continue;
    }
    const int x = this->V[Prev(he)], y = this->V[Prev(this->Twin[he])];
    if (RobustInCircle(this->P[u], this->P[w], this->P[x], this->P[y]) > 0.0)
    {
      this->Flip(he);
      const int quad[8] = { x, u, u, y, y, w, w, x };
      this->LawsonStack.insert(this->LawsonStack.end(), quad, quad + 8);
    }
  }
  return true;
}

// Even-odd parity flood fill from the super-triangle's corner.
bool ConstrainedDelaunay::MarkRegion()
{
  const std::size_t nt = this->Alive.size();
  this->Parity.assign(nt, -1);
  this->Stack.clear();
  const int start = this->VertEdge[0] / 3;
  this->Parity[start] = 0;
  this->Stack.push_back(start);
  while (!this->Stack.empty())
  {
    const int t = this->Stack.back();
    this->Stack.pop_back();
    for (int i = 0; i < 3; ++i)
    {
      const int he = 3 * t + i;
      const int tw = this->Twin[he];
      if (tw < 0)
      {
        continue;
      }
      const int n = tw / 3;
      const int par = this->Parity[t] ^ ((this->Flag[he] & kParity) ? 1 : 0);
      if (this->Parity[n] < 0)
      {
        this->Parity[n] = par;
        this->Stack.push_back(n);
      }
      else if (this->Parity[n] != par)
      {
        return false;
      }
    }
  }
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (!this->Alive[t])
    {
      continue;
    }
    if (this->Parity[t] < 0)
    {
      return false;
    }
    this->Region[t] = static_cast<std::uint8_t>(this->Parity[t]);
    if (this->Region[t] && (this->V[3 * t] < 3 || this->V[3 * t + 1] < 3 || this->V[3 * t + 2] < 3))
    {
      return false;
    }
  }
  return true;
}

// sin^2 of the smallest angle of triangle t; smallVertex gets its local index (0..2).
double ConstrainedDelaunay::BadKey(int t, int& smallVertex) const
{
  const Vec2& a = this->P[this->V[3 * t]];
  const Vec2& b = this->P[this->V[3 * t + 1]];
  const Vec2& c = this->P[this->V[3 * t + 2]];
  const double la = (b.u - c.u) * (b.u - c.u) + (b.v - c.v) * (b.v - c.v);
  const double lb = (c.u - a.u) * (c.u - a.u) + (c.v - a.v) * (c.v - a.v);
  const double lc = (a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v);
  const double cross = Orient(a, b, c);
  double product;
  if (la <= lb && la <= lc)
  {
    smallVertex = 0;
    product = lb * lc;
  }
  else if (lb <= lc)
  {
    smallVertex = 1;
    product = la * lc;
  }
  else
  {
    smallVertex = 2;
    product = la * lb;
  }
  return product > 0.0 ? cross * cross / product : 0.0;
}

void ConstrainedDelaunay::PushIfBad(int t)
{
  if (!this->Alive[t] || !this->Region[t])
  {
    return;
  }
  int sv;
  const double key = this->BadKey(t, sv);
  if (key >= this->Sin2Target)
  {
    return;
  }
  int v[3] = { this->V[3 * t], this->V[3 * t + 1], this->V[3 * t + 2] };
  std::sort(v, v + 3);
  this->Heap.push_back({ key, v[0], v[1], v[2], t });
  std::push_heap(this->Heap.begin(), this->Heap.end(),
    [](const BadItem& x, const BadItem& y)
    {
      if (x.Key != y.Key)
        return x.Key > y.Key;
      if (x.A != y.A)
        return x.A > y.A;
      if (x.B != y.B)
        return x.B > y.B;
      return x.C > y.C;
    });
}

// Splits the constraint of half-edge he at its midpoint; false (and the segment is no longer
// splittable) when that would not keep every triangle counter-clockwise.
bool ConstrainedDelaunay::SplitSegment(int he, const CellBox& box)
{
  const int a = this->V[he], b = this->V[Next(he)];
  const int tw = this->Twin[he];
  const Vec2 A = this->P[a], B = this->P[b];
  const Vec2 m{ 0.5 * A.u + 0.5 * B.u, 0.5 * A.v + 0.5 * B.v };
  const double size = std::max(box.u1 - box.u0, box.v1 - box.v0);
  const double len2 = (B.u - A.u) * (B.u - A.u) + (B.v - A.v) * (B.v - A.v);
  bool ok = m != A && m != B && m.u > box.u0 && m.u < box.u1 && m.v > box.v0 && m.v < box.v1 &&
    len2 > 1e-20 * size * size;
  if (ok)
  {
    const int p = static_cast<int>(this->P.size());
    this->P.push_back(m);
    this->Ids.push_back(-1);
    this->VertEdge.push_back(-1);
    this->Scratch.push_back(-1);
    int encroached = -1;
    ok = this->BuildCavity(p, he / 3, tw >= 0 ? tw / 3 : -1, he, false, encroached);
    if (ok)
    {
      this->CommitCavity(p, a, b, this->Flag[he]);
      return true;
    }
    this->P.pop_back();
    this->Ids.pop_back();
    this->VertEdge.pop_back();
    this->Scratch.pop_back();
  }
  this->Flag[he] = static_cast<std::uint8_t>(this->Flag[he] & ~kSplittable);
  if (tw >= 0)
  {
    this->Flag[tw] = this->Flag[he];
  }
  return false;
}

void ConstrainedDelaunay::Refine(
  const CellBox& box, const RefinementOptions& options, std::size_t cap)
{
  const double pi = 3.14159265358979323846;
  const double target = std::min(options.MinimumAngle, 60.0) * pi / 180.0;
  this->Sin2Target = std::sin(target) * std::sin(target);
  // Off-centres make the new triangle on the shortest edge a little better than the target.
  this->TanHalf = std::tan(0.5 * std::min(1.1 * target, pi / 3.0));
  this->TanTarget = std::tan(target);
  this->Heap.clear();
  for (std::size_t t = 0; t < this->Alive.size(); ++t)
  {
    this->PushIfBad(static_cast<int>(t));
  }
  auto greater = [](const BadItem& x, const BadItem& y)
  {
    if (x.Key != y.Key)
      return x.Key > y.Key;
    if (x.A != y.A)
      return x.A > y.A;
    if (x.B != y.B)
      return x.B > y.B;
    return x.C > y.C;
  };
  auto same = [this](int t, const BadItem& item)
  {
    if (!this->Alive[t] || !this->Region[t])
      return false;
    int v[3] = { this->V[3 * t], this->V[3 * t + 1], this->V[3 * t + 2] };
    std::sort(v, v + 3);
    return v[0] == item.A && v[1] == item.B && v[2] == item.C;
  };
  while (!this->Heap.empty())
  {
    std::pop_heap(this->Heap.begin(), this->Heap.end(), greater);
    const BadItem item = this->Heap.back();
    this->Heap.pop_back();
    const int t = item.T;
    if (!same(t, item))
    {
      continue;
    }
    if (this->Stats.SteinerPoints >= cap)
    {
      this->Stats.CapReached = true;
      break;
    }
    int sv;
    this->BadKey(t, sv);
    const int hs = 3 * t + sv;
    if ((this->Flag[hs] & kConstrained) && (this->Flag[Prev(hs)] & kConstrained))
    {
      ++this->Stats.Skipped; // a small input angle: leave it
      continue;
    }
    // Off-centre on the bisector of the shortest edge (opposite the small angle).
    const Vec2 pa = this->P[this->V[Next(hs)]];
    const Vec2 pb = this->P[this->V[Prev(hs)]];
    const Vec2 pc = this->P[this->V[hs]];
    const double bu = pb.u - pa.u, bv = pb.v - pa.v;
    const double cu = pc.u - pa.u, cv = pc.v - pa.v;
    const double d = 2.0 * (bu * cv - bv * cu);
    const double b2 = bu * bu + bv * bv, c2 = cu * cu + cv * cv;
    Vec2 x{ pa.u + (cv * b2 - bv * c2) / d, pa.v + (bu * c2 - cu * b2) / d };
    const Vec2 mid{ pa.u + 0.5 * bu, pa.v + 0.5 * bv };
    const double l = std::sqrt(b2);
    const double h = 0.5 * l / this->TanHalf;
    const double dcm = std::hypot(x.u - mid.u, x.v - mid.v);
    if (dcm > h)
    {
      x = { mid.u + (x.u - mid.u) * (h / dcm), mid.v + (x.v - mid.v) * (h / dcm) };
    }
    if (!Finite(x))
    {
      ++this->Stats.Rejected;
      continue;
    }
    // Insert the point, or split the segment it encroaches where that is allowed; a point
    // beyond or too near a segment that stays whole is given up.
    enum class Outcome
    {
      Inserted,
      Encroaches,
      Rejected
    };
    int encroached = -1;
    auto attempt = [&](const Vec2& at) -> Outcome
    {
      int blocked = -1;
      encroached = -1;
      const int tc = this->LocateFrom(t, at, blocked);
      if (tc < 0)
      {
        encroached = blocked;
        return blocked < 0 ? Outcome::Rejected : Outcome::Encroaches;
      }
      if (!(at.u > box.u0 && at.u < box.u1 && at.v > box.v0 && at.v < box.v1))
        return Outcome::Rejected;
      const double tiny2 = 1e-8 * b2;
      for (int i = 0; i < 3; ++i)
      {
        const Vec2& q = this->P[this->V[3 * tc + i]];
        if ((q.u - at.u) * (q.u - at.u) + (q.v - at.v) * (q.v - at.v) <= tiny2)
          return Outcome::Rejected;
      }
      const int p = static_cast<int>(this->P.size());
      this->P.push_back(at);
      this->Ids.push_back(-1);
      this->VertEdge.push_back(-1);
      this->Scratch.push_back(-1);
      const bool ok = this->BuildCavity(p, tc, -1, -1, true, encroached);
      if (ok && encroached < 0)
      {
        this->CommitCavity(p, -1, -1, 0);
        return Outcome::Inserted;
      }
      this->P.pop_back();
      this->Ids.pop_back();
      this->VertEdge.pop_back();
      this->Scratch.pop_back();
      return ok ? Outcome::Encroaches : Outcome::Rejected;
    };
    auto requeue = [&]()
    {
      for (std::size_t k = 0; k < this->NewTris.size(); ++k)
        this->PushIfBad(this->NewTris[k]);
      if (same(t, item))
        this->PushIfBad(t);
    };
    bool done = false;
    const Outcome outcome = attempt(x);
    if (outcome == Outcome::Inserted)
    {
      ++this->Stats.SteinerPoints;
      requeue();
      done = true;
    }
    else if (outcome == Outcome::Encroaches && (this->Flag[encroached] & kSplittable) &&
      this->SplitSegment(encroached, box))
    {
      // Ruppert: split the encroached segment instead.
      ++this->Stats.SteinerPoints;
      ++this->Stats.SegmentSplits;
      requeue();
      done = true;
    }
    if (!done)
      ++this->Stats.Rejected;
  }
}

} // namespace lattice
