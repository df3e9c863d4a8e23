#include "TriangleQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace lattice
{

namespace
{

constexpr double ToDegrees = 180.0 / 3.14159265358979323846;

using Corners3 = std::array<std::array<double, 3>, 4>;
using CornerFunction = std::function<Corners3(int, int)>;

// The angle at a between b and c, degrees (0 where an edge has no length).
double Angle(const double a[3], const double b[3], const double c[3])
{
  const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
               cz = e1[0] * e2[1] - e1[1] * e2[0];
  const double dot = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * ToDegrees;
}

// Smallest angle of the cell's own two triangles, split along (i,j)-(i+1,j+1).
double CellAspectAngle(const Corners3& c)
{
  const double* p[4] = { c[0].data(), c[1].data(), c[2].data(), c[3].data() };
  const int tris[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
  double smallest = 180.0;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k)
      smallest = std::min(smallest, Angle(p[t[k]], p[t[(k + 1) % 3]], p[t[(k + 2) % 3]]));
  return smallest;
}

double Distance2(const Vec2& a, const Vec2& b)
{
  return (a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v);
}

// The v extent of triangle `tri` within the slab s0 <= u <= s1 (false: they do not meet): the
// extremes of a convex polygon cut by a slab are at the ends of its edges clipped to the slab.
bool SlabRange(const Vec2 tri[3], double s0, double s1, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (int k = 0; k < 3; ++k)
  {
    const Vec2 p = tri[k], q = tri[(k + 1) % 3];
    const double du = q.u - p.u;
    double t0 = 0.0, t1 = 1.0;
    if (du == 0.0)
    {
      if (p.u < s0 || p.u > s1)
        continue;
    }
    else
    {
      double ta = (s0 - p.u) / du, tb = (s1 - p.u) / du;
      if (ta > tb)
        std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1)
        continue;
    }
    const double a = p.v + t0 * (q.v - p.v), b = p.v + t1 * (q.v - p.v);
    lo = std::min({ lo, a, b });
    hi = std::max({ hi, a, b });
  }
  return lo <= hi;
}

struct UnionFind
{
  std::vector<std::uint32_t> Parent;
  explicit UnionFind(std::size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0u);
  }
  std::uint32_t Find(std::uint32_t x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  void Join(std::uint32_t a, std::uint32_t b) { this->Parent[this->Find(a)] = this->Find(b); }
};

template<typename Index, typename Real>
class Measurer
{
public:
  Measurer(const BasicPlanarMesh<Index>& mesh, const Lattice& grid, const QualityOptions& options,
    const Real* points3, const CornerFunction& corners)
    : Mesh(mesh)
    , Grid(grid)
    , Options(options)
    , Points3(points3)
    , Corners(corners)
  {
  }

  QualityReport Run(std::vector<unsigned char>* forcedOut)
  {
    const std::size_t n = this->Mesh.NumberOfTriangles();
    QualityReport report;
    report.Triangles = n;
    this->Smallest.resize(n);
    this->Forced.assign(n, 0);
    for (std::size_t t = 0; t < n; ++t)
      this->Smallest[t] = this->SmallestAngle(t);
    this->Percentiles(report);

    // Triangles grouped by cell (the pipeline's meshes already are, cells in order; then the
    // cells' triangles are contiguous and no order is needed).
    const auto& cells = this->Mesh.TriangleCells;
    std::vector<std::size_t> order;
    if (!std::is_sorted(cells.begin(), cells.end()))
    {
      order.resize(n);
      std::iota(order.begin(), order.end(), std::size_t(0));
      std::stable_sort(order.begin(), order.end(),
        [&cells](std::size_t a, std::size_t b) { return cells[a] < cells[b]; });
    }
    std::vector<std::size_t> run; // the triangles of one cell, when order is the identity
    auto at = [&order](std::size_t k) { return order.empty() ? k : order[k]; };
    for (std::size_t begin = 0; begin < n;)
    {
      std::size_t end = begin + 1;
      while (end < n && cells[at(end)] == cells[at(begin)])
        ++end;
      bool small = false;
      for (std::size_t k = begin; k < end && !small; ++k)
        small = this->IsSmall(at(k));
      const std::int64_t cell = static_cast<std::int64_t>(cells[at(begin)]);
      if (small && cell >= 0 && cell < this->Grid.NumberOfCells())
      {
        const std::size_t* tris = order.empty() ? nullptr : order.data() + begin;
        if (!tris)
        {
          run.resize(end - begin);
          std::iota(run.begin(), run.end(), begin);
          tris = run.data();
        }
        this->Cell(cell, tris, end - begin);
      }
      begin = end;
    }
    for (std::size_t t = 0; t < n; ++t)
    {
      if (!this->IsSmall(t))
        continue;
      ++report.Small;
      const unsigned char f = this->Forced[t];
      report.SmallForced += f ? 1 : 0;
      report.ForcedBySharpCorner += (f & ForcedSharpCorner) ? 1 : 0;
      report.ForcedByNearVertex += (f & ForcedNearVertex) ? 1 : 0;
      report.ForcedByCellAspect += (f & ForcedCellAspect) ? 1 : 0;
    }
    if (forcedOut)
      forcedOut->swap(this->Forced);
    return report;
  }

private:
  bool IsSmall(std::size_t t) const { return this->Smallest[t] < this->Options.SmallAngle; }

  void Position(Index id, double p[3]) const
  {
    const std::size_t i = static_cast<std::size_t>(id);
    if (this->Points3)
    {
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<double>(this->Points3[3 * i + c]);
    }
    else
    {
      p[0] = this->Mesh.Points[i].u;
      p[1] = this->Mesh.Points[i].v;
      p[2] = 0.0;
    }
  }

  Index Id(std::size_t t, int k) const { return this->Mesh.Triangles[3 * t + k]; }

  // The angle opposite the shortest edge: the smallest (one arctangent instead of three).
  double SmallestAngle(std::size_t t) const
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      this->Position(this->Id(t, k), p[k]);
    double shortest = std::numeric_limits<double>::infinity();
    int corner = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double* a = p[(k + 1) % 3];
      const double* b = p[(k + 2) % 3];
      const double l = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]);
      if (l < shortest)
      {
        shortest = l;
        corner = k;
      }
    }
    return Angle(p[corner], p[(corner + 1) % 3], p[(corner + 2) % 3]);
  }

  void CornerAngles(std::size_t t, double a[3]) const
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      this->Position(this->Id(t, k), p[k]);
    for (int k = 0; k < 3; ++k)
      a[k] = Angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
  }

  void Percentiles(QualityReport& report) const
  {
    const std::size_t n = this->Smallest.size();
    if (n == 0)
      return;
    std::vector<double> a(this->Smallest);
    if (this->Options.KeepAngles)
    {
      std::sort(a.begin(), a.end());
      report.Angles.assign(a.begin(), a.end());
    }
    else
    {
      std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n / 2), a.end());
      std::nth_element(
        a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n / 100), a.begin() + (n / 2));
      std::nth_element(a.begin(), a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n / 100));
    }
    report.Minimum = a[0];
    report.Percentile1 = a[n / 100];
    report.Median = a[n / 2];
  }

  Corners3 CellCorners(int i, int j) const
  {
    if (this->Points3 && this->Corners)
      return this->Corners(i, j);
    const Vec2 c[4] = { this->Grid.Node(i, j), this->Grid.Node(i + 1, j),
      this->Grid.Node(i + 1, j + 1), this->Grid.Node(i, j + 1) };
    Corners3 out;
    for (int k = 0; k < 4; ++k)
      out[static_cast<std::size_t>(k)] = { c[k].u, c[k].v, 0.0 };
    return out;
  }

  struct PolygonEdge
  {
    Index A, B;
    std::uint32_t Triangle; // the local triangle using it
  };

  // The forced clauses of the small triangles of one cell (its k triangles at `tris`).
  void Cell(std::int64_t cell, const std::size_t* tris, std::size_t k)
  {
    const int i = static_cast<int>(cell % this->Grid.NU());
    const int j = static_cast<int>(cell / this->Grid.NU());
    const double small = this->Options.SmallAngle;
    unsigned char cellBits = 0;
    if (CellAspectAngle(this->CellCorners(i, j)) < small)
      cellBits |= ForcedCellAspect;

    // Edges of the cell's triangles, sorted: used once = polygon (boundary) edge, twice = the
    // two corners at each end are in one wedge.
    struct Edge
    {
      Index Lo, Hi;
      std::uint32_t Corner; // 3 * local triangle + edge number (corner k -> corner k+1)
    };
    std::vector<Edge> edges;
    edges.reserve(3 * k);
    for (std::size_t t = 0; t < k; ++t)
      for (int m = 0; m < 3; ++m)
      {
        const Index a = this->Id(tris[t], m), b = this->Id(tris[t], (m + 1) % 3);
        edges.push_back({ std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(3 * t + m) });
      }
    std::sort(edges.begin(), edges.end(),
      [](const Edge& a, const Edge& b)
      { return a.Lo != b.Lo ? a.Lo < b.Lo : (a.Hi != b.Hi ? a.Hi < b.Hi : a.Corner < b.Corner); });
    std::vector<unsigned char> boundary(3 * k, 0); // per edge slot
    std::vector<PolygonEdge> polygonEdges;
    UnionFind wedges(3 * k); // per corner slot
    auto cornerAt = [&](std::uint32_t slot, Index id) -> std::uint32_t
    {
      const std::uint32_t t = slot / 3;
      for (std::uint32_t m = 0; m < 3; ++m)
        if (this->Id(tris[t], static_cast<int>(m)) == id)
          return 3 * t + m;
      return slot; // not reached
    };
    for (std::size_t e = 0; e < edges.size();)
    {
      std::size_t f = e + 1;
      while (f < edges.size() && edges[f].Lo == edges[e].Lo && edges[f].Hi == edges[e].Hi)
        ++f;
      if (f - e == 1)
      {
        boundary[edges[e].Corner] = 1;
        polygonEdges.push_back({ edges[e].Lo, edges[e].Hi, edges[e].Corner / 3 });
      }
      else if (f - e == 2)
      {
        wedges.Join(
          cornerAt(edges[e].Corner, edges[e].Lo), cornerAt(edges[e + 1].Corner, edges[e].Lo));
        wedges.Join(
          cornerAt(edges[e].Corner, edges[e].Hi), cornerAt(edges[e + 1].Corner, edges[e].Hi));
      }
      e = f;
    }
    // (a): wedge sums at the polygon vertices (open wedges: bounded by polygon edges).
    std::vector<double> angle(3 * k), wedgeSum(3 * k, 0.0);
    std::vector<unsigned char> open(3 * k, 0);
    for (std::size_t t = 0; t < k; ++t)
    {
      this->CornerAngles(tris[t], &angle[3 * t]);
      for (std::size_t m = 0; m < 3; ++m)
      {
        const std::uint32_t root = wedges.Find(static_cast<std::uint32_t>(3 * t + m));
        wedgeSum[root] += angle[3 * t + m];
        if (boundary[3 * t + m] || boundary[3 * t + (m + 2) % 3])
          open[root] = 1;
      }
    }
    for (std::size_t t = 0; t < k; ++t)
    {
      if (!this->IsSmall(tris[t]))
        continue;
      unsigned char bits = cellBits;
      for (std::uint32_t m = 0; m < 3; ++m)
      {
        const std::uint32_t root = wedges.Find(static_cast<std::uint32_t>(3 * t + m));
        if (open[root] && wedgeSum[root] < small)
          bits |= ForcedSharpCorner;
      }
      this->Forced[tris[t]] = bits;
    }
    this->FixedEdges(i, j, tris, k, polygonEdges);
  }

  // (b): marks the small triangles at the fixed polygon edges of cell (i, j) that a polygon
  // vertex hovers over (see the header). Each fixed edge e = (a, b) looks at the polygon
  // vertices in the bounding box of its half rhombus (a, b, apex), the apex on the region's side
  // tan(SmallAngle) * L / 2 from e's midpoint, through the cheapest of: the vertices sorted by u
  // (the box's u range), by v (its v range), and, with TrimEdgesFixed, a sparse bucket grid (the
  // vertices sorted by bucket; per column of buckets the half rhombus crosses, one binary search
  // and the buckets of its v extent there).
  void FixedEdges(int i, int j, const std::size_t* tris, std::size_t k,
    const std::vector<PolygonEdge>& polygonEdges)
  {
    const double small = this->Options.SmallAngle;
    if (!(small > 0.0) || polygonEdges.empty())
      return;
    const double slope = small >= 90.0 ? 1e150 : std::tan(small / ToDegrees);
    const bool allFixed = this->Options.TrimEdgesFixed;
    const double u0 = this->Grid.U(i), u1 = this->Grid.U(i + 1);
    const double v0 = this->Grid.V(j), v1 = this->Grid.V(j + 1);
    auto point = [&](Index id) { return this->Mesh.Points[static_cast<std::size_t>(id)]; };
    auto onSide = [&](const Vec2& a, const Vec2& b) {
      return (a.u == b.u && (a.u == u0 || a.u == u1)) || (a.v == b.v && (a.v == v0 || a.v == v1));
    };
    std::vector<std::size_t> fixed;
    for (std::size_t e = 0; e < polygonEdges.size(); ++e)
      if (allFixed || onSide(point(polygonEdges[e].A), point(polygonEdges[e].B)))
        fixed.push_back(e);
    if (fixed.empty())
      return;

    // The polygon vertices, and their orders by (u, v) and by (v, u).
    std::vector<Index> vertices;
    vertices.reserve(2 * polygonEdges.size());
    for (const PolygonEdge& e : polygonEdges)
    {
      vertices.push_back(e.A);
      vertices.push_back(e.B);
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    const std::size_t nv = vertices.size();
    std::vector<Vec2> at(nv);
    for (std::size_t q = 0; q < nv; ++q)
      at[q] = point(vertices[q]);
    std::vector<std::uint32_t> byU(nv), byV(nv);
    std::iota(byU.begin(), byU.end(), 0u);
    std::iota(byV.begin(), byV.end(), 0u);
    std::sort(byU.begin(), byU.end(),
      [&at](std::uint32_t a, std::uint32_t b)
      { return at[a].u != at[b].u ? at[a].u < at[b].u : at[a].v < at[b].v; });
    std::sort(byV.begin(), byV.end(),
      [&at](std::uint32_t a, std::uint32_t b)
      { return at[a].v != at[b].v ? at[a].v < at[b].v : at[a].u < at[b].u; });
    std::vector<double> sortedU(nv), sortedV(nv);
    for (std::size_t q = 0; q < nv; ++q)
    {
      sortedU[q] = at[byU[q]].u;
      sortedV[q] = at[byV[q]].v;
    }
    auto range = [](const std::vector<double>& sorted, double lo, double hi)
    {
      return std::make_pair(std::lower_bound(sorted.begin(), sorted.end(), lo) - sorted.begin(),
        std::upper_bound(sorted.begin(), sorted.end(), hi) - sorted.begin());
    };

    // The bucket grid (TrimEdgesFixed only): buckets of the median polygon edge length, from the
    // vertices' lowest (u, v); the vertices sorted by (column, row).
    struct Bucketed
    {
      std::int64_t Bu, Bv;
      std::uint32_t Vertex;
      bool operator<(const Bucketed& o) const
      {
        return this->Bu != o.Bu ? this->Bu < o.Bu : this->Bv < o.Bv;
      }
    };
    std::vector<Bucketed> buckets;
    double size = 0.0;
    const double ou = sortedU.front(), ov = sortedV.front();
    if (allFixed)
    {
      std::vector<double> lengths;
      lengths.reserve(polygonEdges.size());
      for (const PolygonEdge& e : polygonEdges)
      {
        const double l = std::sqrt(Distance2(point(e.A), point(e.B)));
        if (l > 0.0)
          lengths.push_back(l);
      }
      if (!lengths.empty())
      {
        std::nth_element(lengths.begin(),
          lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
        const double extent = std::max(sortedU.back() - ou, sortedV.back() - ov);
        size = std::max(lengths[lengths.size() / 2], extent * 1e-12); // at most 10^12 a side
      }
      if (size > 0.0 && std::isfinite(size))
      {
        buckets.resize(nv);
        for (std::size_t q = 0; q < nv; ++q)
          buckets[q] = { static_cast<std::int64_t>(std::floor((at[q].u - ou) / size)),
            static_cast<std::int64_t>(std::floor((at[q].v - ov) / size)),
            static_cast<std::uint32_t>(q) };
        std::sort(buckets.begin(), buckets.end());
      }
    }
    const double logV = std::log2(static_cast<double>(nv) + 1.0) + 1.0;

    // Local triangles by corner vertex (for the tolerance), made on the first hovered edge.
    std::vector<std::pair<Index, std::uint32_t>> corners;
    auto mark = [&](std::uint32_t t)
    {
      if (this->IsSmall(tris[t]))
        this->Forced[tris[t]] |= ForcedNearVertex;
    };
    std::vector<std::uint32_t> candidates, hovering;
    for (std::size_t f : fixed)
    {
      const PolygonEdge& edge = polygonEdges[f];
      const Vec2 a = point(edge.A), b = point(edge.B);
      const double du = b.u - a.u, dv = b.v - a.v;
      const double l2 = du * du + dv * dv;
      // The region's side: that of the third corner of the cell's triangle on e.
      Index third = edge.A;
      for (int m = 0; m < 3; ++m)
      {
        const Index id = this->Id(tris[edge.Triangle], m);
        if (id != edge.A && id != edge.B)
          third = id;
      }
      const Vec2 c = point(third);
      const double side = du * (c.v - a.v) - dv * (c.u - a.u);
      if (!(l2 > 0.0) || side == 0.0)
        continue;
      const double sign = side > 0.0 ? 1.0 : -1.0;
      const double l = std::sqrt(l2);
      const double h = slope * l / 2.0;
      const Vec2 mid{ 0.5 * (a.u + b.u), 0.5 * (a.v + b.v) };
      const Vec2 apex{ mid.u - sign * dv / l * h, mid.v + sign * du / l * h };
      const Vec2 tri[3] = { a, b, apex };
      const double lou = std::min({ a.u, b.u, apex.u }), hiu = std::max({ a.u, b.u, apex.u });
      const double lov = std::min({ a.v, b.v, apex.v }), hiv = std::max({ a.v, b.v, apex.v });

      // Candidates: the cheapest way to the vertices of the box.
      const auto inU = range(sortedU, lou, hiu), inV = range(sortedV, lov, hiv);
      const double costU = static_cast<double>(inU.second - inU.first);
      const double costV = static_cast<double>(inV.second - inV.first);
      double costBuckets = std::numeric_limits<double>::infinity();
      std::int64_t firstColumn = 0, lastColumn = -1;
      if (!buckets.empty())
      {
        const double c0 = std::floor((lou - ou) / size), c1 = std::floor((hiu - ou) / size);
        if (c1 - c0 < 1e9)
        {
          firstColumn = static_cast<std::int64_t>(c0);
          lastColumn = static_cast<std::int64_t>(c1);
          costBuckets = (c1 - c0 + 1.0) * logV;
        }
      }
      candidates.clear();
      if (costBuckets < std::min(costU, costV))
      {
        for (std::int64_t column = firstColumn; column <= lastColumn; ++column)
        {
          double lo, hi;
          if (!SlabRange(tri, ou + static_cast<double>(column) * size,
                ou + static_cast<double>(column + 1) * size, lo, hi))
            continue;
          // One row more each way: rounding of the slab's ends.
          const std::int64_t r0 = static_cast<std::int64_t>(std::floor((lo - ov) / size)) - 1;
          const std::int64_t r1 = static_cast<std::int64_t>(std::floor((hi - ov) / size)) + 1;
          for (auto it =
                 std::lower_bound(buckets.begin(), buckets.end(), Bucketed{ column, r0, 0 });
               it != buckets.end() && it->Bu == column && it->Bv <= r1; ++it)
            candidates.push_back(it->Vertex);
        }
      }
      else if (costU <= costV)
        candidates.assign(byU.begin() + inU.first, byU.begin() + inU.second);
      else
        candidates.assign(byV.begin() + inV.first, byV.begin() + inV.second);

      // The exact test: strictly on the region's side, foot strictly inside e, and
      // d < slope * min(x, L - x), all times L: |cross| < slope * min(dot, L^2 - dot).
      hovering.clear();
      for (std::uint32_t q : candidates)
      {
        if (vertices[q] == edge.A || vertices[q] == edge.B)
          continue;
        const double wu = at[q].u - a.u, wv = at[q].v - a.v;
        const double cross = sign * (du * wv - dv * wu);
        const double dot = du * wu + dv * wv;
        if (cross > 0.0 && dot > 0.0 && dot < l2 && cross < slope * std::min(dot, l2 - dot))
          hovering.push_back(q);
      }
      // Or the polygon is flat over a cell side piece e: every vertex lower than the apex h
      // over e's line (the height is linear along the other axis: its extremes are at the
      // vertices of lowest and highest u, or v).
      bool flat = false;
      if (hovering.empty() && onSide(a, b))
      {
        auto height = [&](const Vec2& w)
        { return sign * (du * (w.v - a.v) - dv * (w.u - a.u)) / l; };
        const double highest = du == 0.0
          ? std::max(height(at[byU.front()]), height(at[byU.back()]))
          : std::max(height(at[byV.front()]), height(at[byV.back()]));
        flat = highest < h;
      }
      if (hovering.empty() && !flat)
        continue;

      mark(edge.Triangle);
      if (corners.empty())
      {
        corners.reserve(3 * k);
        for (std::size_t t = 0; t < k; ++t)
          for (int m = 0; m < 3; ++m)
            corners.emplace_back(this->Id(tris[t], m), static_cast<std::uint32_t>(t));
        std::sort(corners.begin(), corners.end());
      }
      auto around = [&](Index id)
      {
        for (auto it = std::lower_bound(
               corners.begin(), corners.end(), std::make_pair(id, std::uint32_t(0)));
             it != corners.end() && it->first == id; ++it)
        {
          bool within = true;
          for (int m = 0; m < 3 && within; ++m)
            within = Distance2(point(this->Id(tris[it->second], m)), mid) <= l2;
          if (within)
            mark(it->second);
        }
      };
      around(edge.A);
      around(edge.B);
      for (std::uint32_t q : hovering)
        around(vertices[q]);
    }
  }

  const BasicPlanarMesh<Index>& Mesh;
  const Lattice& Grid;
  const QualityOptions& Options;
  const Real* Points3;
  const CornerFunction& Corners;
  std::vector<double> Smallest;
  std::vector<unsigned char> Forced;
};

} // namespace

double QualityReport::ShareSmallNotForced() const
{
  return this->Triangles
    ? 100.0 * static_cast<double>(this->SmallNotForced()) / static_cast<double>(this->Triangles)
    : 0.0;
}

double QualityReport::ShareSmall() const
{
  return this->Triangles
    ? 100.0 * static_cast<double>(this->Small) / static_cast<double>(this->Triangles)
    : 0.0;
}

void Merge(QualityReport& a, const QualityReport& b)
{
  if (b.Triangles == 0)
    return;
  if (a.Triangles == 0)
  {
    a = b;
    return;
  }
  const bool angles = a.Angles.size() == a.Triangles && b.Angles.size() == b.Triangles;
  a.Triangles += b.Triangles;
  a.Small += b.Small;
  a.SmallForced += b.SmallForced;
  a.ForcedBySharpCorner += b.ForcedBySharpCorner;
  a.ForcedByNearVertex += b.ForcedByNearVertex;
  a.ForcedByCellAspect += b.ForcedByCellAspect;
  a.Minimum = std::min(a.Minimum, b.Minimum);
  if (angles)
  {
    std::vector<float> merged(a.Angles.size() + b.Angles.size());
    std::merge(a.Angles.begin(), a.Angles.end(), b.Angles.begin(), b.Angles.end(), merged.begin());
    a.Angles.swap(merged);
    a.Percentile1 = a.Angles[a.Angles.size() / 100];
    a.Median = a.Angles[a.Angles.size() / 2];
  }
  else
  {
    a.Angles.clear();
    a.Percentile1 = a.Median = std::numeric_limits<double>::quiet_NaN();
  }
}

template<typename Index>
QualityReport MeasureQuality(const BasicPlanarMesh<Index>& mesh, const Lattice& grid,
  const QualityOptions& options, const double* points3, const CornerFunction& cellCorners3,
  std::vector<unsigned char>* forced)
{
  return Measurer<Index, double>(mesh, grid, options, points3, cellCorners3).Run(forced);
}

template<typename Index>
QualityReport MeasureQuality(const BasicPlanarMesh<Index>& mesh, const Lattice& grid,
  const QualityOptions& options, const float* points3, const CornerFunction& cellCorners3,
  std::vector<unsigned char>* forced)
{
  return Measurer<Index, float>(mesh, grid, options, points3, cellCorners3).Run(forced);
}

template QualityReport MeasureQuality(const BasicPlanarMesh<std::int32_t>&, const Lattice&,
  const QualityOptions&, const double*, const CornerFunction&, std::vector<unsigned char>*);
template QualityReport MeasureQuality(const BasicPlanarMesh<std::int64_t>&, const Lattice&,
  const QualityOptions&, const double*, const CornerFunction&, std::vector<unsigned char>*);
template QualityReport MeasureQuality(const BasicPlanarMesh<std::int32_t>&, const Lattice&,
  const QualityOptions&, const float*, const CornerFunction&, std::vector<unsigned char>*);
template QualityReport MeasureQuality(const BasicPlanarMesh<std::int64_t>&, const Lattice&,
  const QualityOptions&, const float*, const CornerFunction&, std::vector<unsigned char>*);

} // namespace lattice
