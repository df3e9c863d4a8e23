#include "MeshModel.h"

#include "FaceSurface.h"
#include "Lattice.h"
#include "LatticeDensity.h"
#include "LoopIntersections.h"
#include "MeshTrimmedSurface.h"
#include "Nurbs.h"
#include "Predicates.h"
#include "Tolerances.h"
#include "TriangulateDomain.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace lattice
{

namespace
{

using Clock = std::chrono::steady_clock;

struct UseRef
{
  std::size_t Face;
  std::size_t Loop;
  std::size_t Use;
  bool operator==(const UseRef& o) const
  {
    return this->Face == o.Face && this->Loop == o.Loop && this->Use == o.Use;
  }
};

// A face ready to mesh: its evaluators, and what the stages decide for it.
struct FaceState
{
  const ModelFace* Face = nullptr;
  std::unique_ptr<lattice::Surface> Surface;   // analytic or NURBS (ModelFace::Analytic)
  const NurbsSurface* Nurbs = nullptr;         // Surface, when NURBS (its fast point evaluation)
  Domain Natural;                              // the surface's own parameter domain or range
  std::vector<std::vector<NurbsCurve>> Curves; // per loop, per use
  bool Ok = true;
  Domain Dom;
  double UvTolerance = 0.0;
  double MatchTolerance = 0.0; // (u,v) distance at which its loop stages make points one
  int NU = 1;
  int NV = 1;
  double NodeSnap = 0.0;          // the node snap fraction its lattice's slack allows
  Lattice Grid{ Domain{}, 1, 1 }; // Dom, NU x NV once chosen
  Diagnostics Messages;           // this face's, prefixed when merged into the report
};

// A point of an edge's discretisation: its parameter, and the exact (u,v) it has on the faces
// whose lattice lines it is a crossing of (so that it lies on those lines bitwise).
struct EdgeSample
{
  double T;
  bool Base; // a sample of the edge itself (else a lattice crossing)
  std::vector<std::pair<UseRef, Vec2>> OnLine;
};

struct EdgeState
{
  double T0 = 0.0;
  double T1 = 1.0;
  std::vector<UseRef> Uses;
  std::vector<double> BaseT;             // the edge's own samples
  std::vector<std::vector<Vec2>> BaseUV; // per use: the curve at BaseT
  std::vector<EdgeSample> Samples;       // base samples and every face's crossings, by T
  std::vector<EdgeSample> Undropped;     // Samples before DropUnneededSamples, if it dropped any
  std::int64_t FirstKey = 0;             // key of Samples[1]; Samples[0] and .back() are vertices
};

std::string FaceLabel(const ModelFace& face)
{
  std::string s = "face " + std::to_string(face.Id);
  if (!face.Name.empty())
    s += " (" + face.Name + ")";
  return s;
}

void SurfacePoint(const FaceState& fs, const Vec2& uv, double p[3])
{
  if (fs.Nurbs)
  {
    fs.Nurbs->Evaluate2(uv.u, uv.v, p, nullptr, nullptr, nullptr, nullptr, nullptr);
    return;
  }
  double du[3], dv[3];
  fs.Surface->Evaluate(uv.u, uv.v, p, du, dv);
}

Vec2 CurvePoint(const NurbsCurve& c, double t)
{
  return c.Evaluate(std::min(std::max(t, c.First()), c.Last()));
}

double Distance3(const double a[3], const double b[3])
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Stage "check the model": evaluators for every face; faces with invalid surfaces, curves or
// edge references are reported and left out. Fills each edge's uses, in face order.
void CheckModel(const Model& model, std::vector<FaceState>& faces, std::vector<EdgeState>& edges,
  Diagnostics& messages)
{
  faces.resize(model.Faces.size());
  edges.resize(model.Edges.size());
  for (std::size_t f = 0; f < model.Faces.size(); ++f)
  {
    FaceState& fs = faces[f];
    fs.Face = &model.Faces[f];
    FaceSurface surface = MakeFaceSurface(*fs.Face);
    std::string why = surface.Error;
    fs.Natural = surface.Natural;
    fs.Nurbs = surface.Nurbs;
    fs.Surface = std::move(surface.Surface);
    for (std::size_t l = 0; l < fs.Face->Loops.size() && why.empty(); ++l)
    {
      fs.Curves.emplace_back();
      for (std::size_t u = 0; u < fs.Face->Loops[l].Uses.size() && why.empty(); ++u)
      {
        const EdgeUse& use = fs.Face->Loops[l].Uses[u];
        const int nv = static_cast<int>(model.Vertices.size());
        if (use.Edge < 1 || use.Edge > static_cast<int>(model.Edges.size()))
          why = "trim curve " + std::to_string(u) + " of loop " + std::to_string(l) +
            " refers to edge " + std::to_string(use.Edge) + ", which does not exist";
        else if (const ModelEdge& e = model.Edges[static_cast<std::size_t>(use.Edge - 1)];
                 e.StartVertex < 1 || e.StartVertex > nv || e.EndVertex < 1 || e.EndVertex > nv)
          why = "edge " + std::to_string(use.Edge) + " refers to a vertex that does not exist";
        fs.Curves.back().emplace_back(use.Curve);
        if (why.empty() && !fs.Curves.back().back().Error().empty())
          why = "trim curve " + std::to_string(u) + " of loop " + std::to_string(l) + ": " +
            fs.Curves.back().back().Error();
      }
    }
    if (!why.empty())
    {
      fs.Ok = false;
      messages.Warnings.push_back(FaceLabel(*fs.Face) + " is left out: " + why);
      continue;
    }
    for (std::size_t l = 0; l < fs.Face->Loops.size(); ++l)
      for (std::size_t u = 0; u < fs.Face->Loops[l].Uses.size(); ++u)
        edges[static_cast<std::size_t>(fs.Face->Loops[l].Uses[u].Edge - 1)].Uses.push_back(
          { f, l, u });
  }
  for (std::size_t e = 0; e < model.Edges.size(); ++e)
  {
    const ModelEdge& me = model.Edges[e];
    EdgeState& es = edges[e];
    es.T0 = me.T0;
    es.T1 = me.T1;
    if (!(std::isfinite(me.T0) && std::isfinite(me.T1) && me.T1 > me.T0) && !es.Uses.empty())
    {
      // A bad range: the first curve's own.
      const UseRef& r = es.Uses.front();
      const NurbsCurve& c = faces[r.Face].Curves[r.Loop][r.Use];
      es.T0 = c.First();
      es.T1 = c.Last();
    }
  }
}

// The model's bounding-box diagonal, from its vertices and its faces' boundaries.
double ModelDiagonal(const Model& model, const std::vector<FaceState>& faces)
{
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  auto add = [&](const double p[3])
  {
    for (int c = 0; c < 3; ++c)
      if (std::isfinite(p[c]))
      {
        lo[c] = std::min(lo[c], p[c]);
        hi[c] = std::max(hi[c], p[c]);
      }
  };
  for (const auto& v : model.Vertices)
    add(v.data());
  for (const FaceState& fs : faces)
  {
    if (!fs.Ok)
      continue;
    // The boundary, and the face inside it (a sphere bulges past its seam): a 9 x 9 grid over
    // the boundary's (u,v) box, the points inside the loops by the even-odd rule.
    std::vector<std::vector<Vec2>> loops;
    Domain box{ std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
      std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() };
    for (const auto& loop : fs.Curves)
    {
      loops.emplace_back();
      for (const NurbsCurve& c : loop)
        for (int k = 0; k < 16; ++k)
        {
          const Vec2 uv = CurvePoint(c, c.First() + (c.Last() - c.First()) * k / 16.0);
          double p[3];
          SurfacePoint(fs, uv, p);
          add(p);
          loops.back().push_back(uv);
          box = { std::min(box.u0, uv.u), std::max(box.u1, uv.u), std::min(box.v0, uv.v),
            std::max(box.v1, uv.v) };
        }
    }
    for (int j = 0; j < 9 && !loops.empty(); ++j)
      for (int i = 0; i < 9; ++i)
      {
        const Vec2 x{ box.u0 + (box.u1 - box.u0) * (i + 0.5) / 9.0,
          box.v0 + (box.v1 - box.v0) * (j + 0.5) / 9.0 };
        bool inside = false;
        for (const auto& ring : loops)
          for (std::size_t k = 0, n = ring.size(); k < n; ++k)
          {
            const Vec2& a = ring[k];
            const Vec2& b = ring[(k + 1) % n];
            if ((a.v > x.v) != (b.v > x.v) && x.u < a.u + (x.v - a.v) / (b.v - a.v) * (b.u - a.u))
              inside = !inside;
          }
        if (inside)
        {
          double p[3];
          SurfacePoint(fs, x, p);
          add(p);
        }
      }
  }
  const double d = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return std::isfinite(d) && d > 0.0 ? d : 1.0;
}

// Whether the step from a to b (the curve's points at ta and tb, or where a face has them)
// follows curve c between ta and tb on face fs: at the (parts - 1) inner fractions the curve
// is within `tol` in 3D of the straight segment between the step's surface points (the
// mesh's edge there, which on a surface whose parametrisation is not affine is not the image
// of the (u,v) step) and within uvTol in (u,v) of the step; and the segment is no longer than
// maxLength.
bool ChordFollowsCurve(const FaceState& fs, const NurbsCurve& c, double ta, double tb, Vec2 a,
  Vec2 b, double tol, double uvTol, double maxLength, int parts)
{
  double pa[3], pb[3];
  SurfacePoint(fs, a, pa);
  SurfacePoint(fs, b, pb);
  if (maxLength > 0.0 && Distance3(pa, pb) > maxLength)
    return false;
  const double d[3] = { pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2] };
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  for (int k = 1; k < parts; ++k)
  {
    const double s = static_cast<double>(k) / parts;
    const Vec2 onCurve = CurvePoint(c, ta + s * (tb - ta));
    const Vec2 onChord{ a.u + s * (b.u - a.u), a.v + s * (b.v - a.v) };
    if (std::hypot(onCurve.u - onChord.u, onCurve.v - onChord.v) > uvTol)
      return false;
    double p[3];
    SurfacePoint(fs, onCurve, p);
    const double along = dd > 0.0
      ? std::clamp(
          ((p[0] - pa[0]) * d[0] + (p[1] - pa[1]) * d[1] + (p[2] - pa[2]) * d[2]) / dd, 0.0, 1.0)
      : 0.0;
    const double q[3] = { pa[0] + along * d[0], pa[1] + along * d[1], pa[2] + along * d[2] };
    if (!(Distance3(p, q) <= tol))
      return false;
  }
  return true;
}

// Stage "sample edges": the parameters of an edge's own samples, such that on every face
// along it the straight (u,v) segments stay within the tolerance of the curve on the surface
// (and within the face's (u,v) tolerance), and no segment is longer than maxLength in 3D.
void SampleEdge(EdgeState& es, const std::vector<FaceState>& faces, double tol, double maxLength)
{
  es.BaseT.clear();
  es.BaseUV.assign(es.Uses.size(), {});
  if (es.Uses.empty())
    return;
  auto close = [&](double a, double b)
  {
    for (const UseRef& r : es.Uses)
    {
      const FaceState& fs = faces[r.Face];
      const NurbsCurve& c = fs.Curves[r.Loop][r.Use];
      if (!ChordFollowsCurve(
            fs, c, a, b, CurvePoint(c, a), CurvePoint(c, b), tol, fs.UvTolerance, maxLength, 4))
        return false;
    }
    return true;
  };
  // One initial piece per knot span of the most detailed use (two for a curved span, so
  // that the midpoint tests see an S-shaped span), then halved until within the tolerance:
  // a straight edge on planes keeps its two ends. 2^14 segments per piece at the most.
  int pieces = 1;
  for (const UseRef& r : es.Uses)
  {
    const BSplineBasis& basis = faces[r.Face].Curves[r.Loop][r.Use].Data().Basis;
    const int spans = std::max(1, basis.NumberOfControlPoints() - basis.Degree);
    pieces = std::max(pieces, basis.Degree > 1 ? std::max(2, spans) : spans);
  }
  pieces = std::min(4096, pieces);
  es.BaseT.push_back(es.T0);
  for (int k = 0; k < pieces; ++k)
  {
    const double a = es.T0 + (es.T1 - es.T0) * k / pieces;
    const double b = k + 1 == pieces ? es.T1 : es.T0 + (es.T1 - es.T0) * (k + 1) / pieces;
    // Depth-first, left to right, so that samples come out in order.
    struct Piece
    {
      double A, B;
      int Depth;
    };
    std::vector<Piece> todo{ { a, b, 0 } };
    while (!todo.empty())
    {
      const Piece p = todo.back();
      todo.pop_back();
      if (p.Depth >= 14 || close(p.A, p.B))
      {
        es.BaseT.push_back(p.B);
        continue;
      }
      const double m = 0.5 * (p.A + p.B);
      todo.push_back({ m, p.B, p.Depth + 1 });
      todo.push_back({ p.A, m, p.Depth + 1 });
    }
  }
  for (std::size_t r = 0; r < es.Uses.size(); ++r)
  {
    const UseRef& ref = es.Uses[r];
    const NurbsCurve& c = faces[ref.Face].Curves[ref.Loop][ref.Use];
    es.BaseUV[r].reserve(es.BaseT.size());
    for (double t : es.BaseT)
      es.BaseUV[r].push_back(CurvePoint(c, t));
  }
}

// The (u,v) of an edge parameter t on use r: linear along the use's sampled polyline, so that
// inserting it changes neither the polyline nor its lattice crossings.
Vec2 InterpolateUV(const EdgeState& es, std::size_t r, double t)
{
  const auto it = std::upper_bound(es.BaseT.begin(), es.BaseT.end(), t);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - es.BaseT.begin()));
  k = std::min(k, es.BaseT.size() - 1);
  const double a = es.BaseT[k - 1];
  const double b = es.BaseT[k];
  const double s = b > a ? (t - a) / (b - a) : 0.0;
  const Vec2& p = es.BaseUV[r][k - 1];
  const Vec2& q = es.BaseUV[r][k];
  return { p.u + s * (q.u - p.u), p.v + s * (q.v - p.v) };
}

// The (u,v) of sample x on use r, on face fs: its lattice crossing's; else the curve's own
// point where it lies in the same cell of the face's lattice as the polyline's point, both
// clear of the cell's sides (so that the face's crossings stay as they are), else the
// polyline's. A circle between a cylinder and a plane so keeps the cylinder's crossings on
// the plane's circle, not on the chords of the edge's own samples, which would cut inside
// by the chords' sagitta and ask for those samples to stay.
Vec2 SampleUV(const EdgeState& es, const EdgeSample& x, std::size_t r, const FaceState& fs)
{
  for (const auto& o : x.OnLine)
    if (o.first == es.Uses[r])
      return o.second;
  const Vec2 p = InterpolateUV(es, r, x.T);
  if (!fs.Ok || fs.Dom.u1 <= fs.Dom.u0 || fs.Dom.v1 <= fs.Dom.v0)
    return p;
  const UseRef& ref = es.Uses[r];
  const Vec2 q = CurvePoint(fs.Curves[ref.Loop][ref.Use], x.T);
  const Lattice& grid = fs.Grid;
  const double m = fs.MatchTolerance;
  const int i = grid.Column(p.u), j = grid.Row(p.v);
  if (i < 0 || j < 0 || i >= grid.NU() || j >= grid.NV())
    return p;
  auto clear = [&](const Vec2& a)
  {
    return a.u > grid.U(i) + m && a.u < grid.U(i + 1) - m && a.v > grid.V(j) + m &&
      a.v < grid.V(j + 1) - m;
  };
  return clear(p) && clear(q) ? q : p;
}

// Whether a lattice line (vertical lines when `alongU`) lies within `tol` of x: `at`, its
// coordinate.
bool LineNear(const Lattice& grid, bool alongU, double x, double tol, double& at)
{
  const int n = alongU ? grid.NU() : grid.NV();
  const int k = alongU ? grid.Column(x) : grid.Row(x);
  for (int line : { k, k + 1 })
  {
    if (line < 0 || line > n)
      continue;
    at = alongU ? grid.U(line) : grid.V(line);
    if (std::abs(x - at) <= tol)
      return true;
  }
  return false;
}

// An edge's own sample goes where, on every face along it, the straight (u,v) step between the
// samples either side still follows the curve within the tolerances (checked at eighths, as
// the mesh will have it: from their (u,v) on that face) and is no longer than maxLength: a
// circle between a cylinder and a plane keeps the cylinder's crossings alone where they are
// close enough. Vertices, crossings and samples on a lattice line (where the crossing is the
// sample itself) stay, so the step lies inside one cell of every face's lattice (none crosses
// it) and no triangle leaves its cell.
void DropUnneededSamples(
  EdgeState& es, const std::vector<FaceState>& faces, double tol, double maxLength)
{
  if (es.Samples.size() < 3)
    return;
  // A sample near a lattice line stays where the edge passes the line there (its neighbours
  // on opposite sides); where it runs along the line or touches it, the step between its
  // neighbours stays on their side.
  auto onLine = [&](const EdgeSample& x, const EdgeSample& before, const EdgeSample& after)
  {
    for (std::size_t r = 0; r < es.Uses.size(); ++r)
    {
      const FaceState& fs = faces[es.Uses[r].Face];
      if (!fs.Ok)
        continue;
      const Vec2 uv = SampleUV(es, x, r, fs);
      const Vec2 a = SampleUV(es, before, r, fs);
      const Vec2 b = SampleUV(es, after, r, fs);
      const double m = fs.MatchTolerance;
      for (bool alongU : { true, false })
      {
        double at;
        const auto coord = [&](const Vec2& p) { return alongU ? p.u : p.v; };
        if (LineNear(fs.Grid, alongU, coord(uv), m, at) &&
          !((coord(a) >= at - m && coord(b) >= at - m) ||
            (coord(a) <= at + m && coord(b) <= at + m)))
          return true;
      }
    }
    return false;
  };
  // The 3D tolerance alone: a model's contract is in 3D, and a step between crossings lies in
  // one cell of every face's lattice (a plane's circle would otherwise keep samples for its
  // (u,v) tolerance, a fraction of the face's own size, where the model's tolerance is met).
  constexpr double kAnyUv = std::numeric_limits<double>::infinity();
  auto follows = [&](const EdgeSample& from, const EdgeSample& to)
  {
    for (std::size_t r = 0; r < es.Uses.size(); ++r)
    {
      const UseRef& ref = es.Uses[r];
      const FaceState& fs = faces[ref.Face];
      if (!fs.Ok)
        continue;
      const NurbsCurve& c = fs.Curves[ref.Loop][ref.Use];
      if (!ChordFollowsCurve(fs, c, from.T, to.T, SampleUV(es, from, r, fs),
            SampleUV(es, to, r, fs), tol, kAnyUv, maxLength, 8))
        return false;
    }
    return true;
  };
  // At least two inner samples stay where there were two (a closed edge, or two arcs around
  // a small face, must not shrink to a point or a line): if fewer are left, those nearest a
  // third and two thirds along stay too.
  const std::size_t n = es.Samples.size();
  std::vector<char> keep(n, 0);
  auto pass = [&]()
  {
    std::vector<std::size_t> kept{ 0 };
    for (std::size_t k = 1; k + 1 < n; ++k)
      if (keep[k] || !es.Samples[k].Base ||
        onLine(es.Samples[k], es.Samples[kept.back()], es.Samples[k + 1]) ||
        !follows(es.Samples[kept.back()], es.Samples[k + 1]))
        kept.push_back(k);
    kept.push_back(n - 1);
    return kept;
  };
  std::vector<std::size_t> kept = pass();
  if (kept.size() < 4)
  {
    for (double at : { 1.0 / 3.0, 2.0 / 3.0 })
      keep[std::min(n - 2,
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(at * double(n - 1)))))] = 1;
    kept = pass();
  }
  if (kept.size() == n)
    return;
  std::vector<EdgeSample> samples;
  samples.reserve(kept.size());
  for (std::size_t k : kept)
    samples.push_back(es.Samples[k]);
  es.Undropped = std::move(es.Samples);
  es.Samples = std::move(samples);
}

// Stage "cross edges with the lattices": every crossing of each use's polyline with its
// face's lattice lines becomes a sample of the edge, so that both faces carry it. Samples
// closer than a rounding-level step in t to a crossing give way to it; the edge's own samples
// that the crossings make unnecessary go (DropUnneededSamples).
void CrossEdge(EdgeState& es, const std::vector<FaceState>& faces, double tol, double maxLength)
{
  std::vector<EdgeSample> all;
  for (double t : es.BaseT)
    all.push_back({ t, true, {} });
  for (std::size_t r = 0; r < es.Uses.size(); ++r)
  {
    const FaceState& fs = faces[es.Uses[r].Face];
    if (!fs.Ok)
      continue;
    const Lattice& grid = fs.Grid;
    const std::vector<Vec2>& uv = es.BaseUV[r];
    for (std::size_t k = 0; k + 1 < uv.size(); ++k)
    {
      const Vec2 a = uv[k];
      const Vec2 b = uv[k + 1];
      const double ta = es.BaseT[k];
      const double tb = es.BaseT[k + 1];
      const double ulo = std::min(a.u, b.u), uhi = std::max(a.u, b.u);
      for (int i = std::max(0, grid.Column(ulo) + 1); i <= grid.NU() && grid.U(i) < uhi; ++i)
      {
        if (!(grid.U(i) > ulo))
          continue;
        const double s = (grid.U(i) - a.u) / (b.u - a.u);
        all.push_back(
          { ta + s * (tb - ta), false, { { es.Uses[r], { grid.U(i), a.v + s * (b.v - a.v) } } } });
      }
      const double vlo = std::min(a.v, b.v), vhi = std::max(a.v, b.v);
      for (int j = std::max(0, grid.Row(vlo) + 1); j <= grid.NV() && grid.V(j) < vhi; ++j)
      {
        if (!(grid.V(j) > vlo))
          continue;
        const double s = (grid.V(j) - a.v) / (b.v - a.v);
        all.push_back(
          { ta + s * (tb - ta), false, { { es.Uses[r], { a.u + s * (b.u - a.u), grid.V(j) } } } });
      }
    }
  }
  std::stable_sort(
    all.begin(), all.end(), [](const EdgeSample& x, const EdgeSample& y) { return x.T < y.T; });
  // Samples that some face along the edge would take as one point (closer in its (u,v) than
  // it merges loop points) are one sample: the vertex where one is an end, else the crossing
  // (crossings of different faces at one place combine, each exact on its own lattice line).
  auto oneForSomeFace = [&](const EdgeSample& x, const EdgeSample& y)
  {
    for (std::size_t r = 0; r < es.Uses.size(); ++r)
    {
      const FaceState& fs = faces[es.Uses[r].Face];
      const Vec2 a = SampleUV(es, x, r, fs), b = SampleUV(es, y, r, fs);
      if (fs.Ok && std::max(std::abs(a.u - b.u), std::abs(a.v - b.v)) <= fs.MatchTolerance)
        return true;
    }
    return false;
  };
  es.Samples.clear();
  for (std::size_t k = 0; k < all.size(); ++k)
  {
    EdgeSample& x = all[k];
    const bool lastEnd = k + 1 == all.size();
    if (es.Samples.empty() || !oneForSomeFace(es.Samples.back(), x))
    {
      es.Samples.push_back(std::move(x));
      continue;
    }
    EdgeSample& last = es.Samples.back();
    const bool firstEnd = es.Samples.size() == 1;
    if (firstEnd && lastEnd)
      es.Samples.push_back(std::move(x)); // a closed or tiny edge keeps both ends
    else if (lastEnd)
      last = std::move(x);
    else if (firstEnd || x.Base)
      continue;
    else if (last.Base)
      last = std::move(x);
    else
      for (const auto& o : x.OnLine)
        if (std::none_of(last.OnLine.begin(), last.OnLine.end(),
              [&](const std::pair<UseRef, Vec2>& p) { return p.first == o.first; }))
          last.OnLine.push_back(o);
  }
  DropUnneededSamples(es, faces, tol, maxLength);
}

// The mesh of one face, in its own points: the key of each (an edge point or vertex, shared
// with the other faces along it; -1 for the face's own points).
struct FaceResult
{
  std::vector<double> Points;
  std::vector<float> Normals;
  std::vector<float> TCoords;
  std::vector<std::int64_t> Keys;
  std::vector<std::int64_t> Triangles;
  std::vector<float> Deviation;
  double MaxDeviation = 0.0;
  PlanarMesh Planar;             // kept for measuring the deviation, then released
  std::vector<std::size_t> Kept; // the planar triangle of each output triangle
  std::size_t UnsharedBoundaryPoints = 0;
  std::size_t LostEdgePoints = 0;
  QualityReport Quality; // with MinimumAngle
};

struct KeyedPoint
{
  Vec2 UV;
  std::int64_t Key;
};

// x, or the lattice line within `tol` of it (vertical lines when `alongU`).
double SnapToLine(const Lattice& grid, bool alongU, double x, double tol)
{
  double at = x;
  return LineNear(grid, alongU, x, tol, at) ? at : x;
}

// Whether the lifted triangle (a, b, c) faces along the surface normals at its corners.
bool FacesOutward(const FaceResult& out, std::int64_t a, std::int64_t b, std::int64_t c)
{
  const double* pa = &out.Points[3 * static_cast<std::size_t>(a)];
  const double* pb = &out.Points[3 * static_cast<std::size_t>(b)];
  const double* pc = &out.Points[3 * static_cast<std::size_t>(c)];
  double e1[3], e2[3], nsum[3];
  for (int k = 0; k < 3; ++k)
  {
    e1[k] = pb[k] - pa[k];
    e2[k] = pc[k] - pa[k];
    nsum[k] = out.Normals[3 * static_cast<std::size_t>(a) + k] +
      out.Normals[3 * static_cast<std::size_t>(b) + k] +
      out.Normals[3 * static_cast<std::size_t>(c) + k];
  }
  const double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] };
  return n[0] * nsum[0] + n[1] * nsum[1] + n[2] * nsum[2] > 0.0;
}

// Stage "unfold", one face: a triangle valid in (u,v) can still turn against the surface in
// 3D, where it is thin and the surface bends across it (three consecutive points of a curved
// edge, with no lattice node near). Such a triangle's diagonal with its neighbour in the same
// lattice cell is flipped when both new triangles are valid in (u,v) and face outwards in 3D:
// the pair covers the same part of the cell, so the mesh stays exact and within its cells.
// `reversed`: the output triangles run clockwise in (u,v) (their corners b, c swapped).
void UnfoldTriangles(
  const std::vector<std::int64_t>& local, bool reversed, PlanarMesh& planar, FaceResult& out)
{
  const std::size_t nt = out.Kept.size();
  auto side = [](std::int64_t x, std::int64_t y)
  { return std::make_pair(std::min(x, y), std::max(x, y)); };
  std::vector<std::size_t> inward;
  for (std::size_t t = 0; t < nt; ++t)
    if (!FacesOutward(
          out, out.Triangles[3 * t], out.Triangles[3 * t + 1], out.Triangles[3 * t + 2]))
      inward.push_back(t);
  if (inward.empty())
    return;
  // Output triangles by their sides (planar point ids: seams keep their two sides apart).
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> bySide;
  auto link = [&](std::size_t t, bool add)
  {
    const std::size_t q = out.Kept[t];
    for (int k = 0; k < 3; ++k)
    {
      auto& list = bySide[side(planar.Triangles[3 * q + k], planar.Triangles[3 * q + (k + 1) % 3])];
      if (add)
        list.push_back(t);
      else
        list.erase(std::remove(list.begin(), list.end(), t), list.end());
    }
  };
  for (std::size_t t = 0; t < nt; ++t)
    link(t, true);
  for (std::size_t t : inward)
  {
    if (FacesOutward(out, out.Triangles[3 * t], out.Triangles[3 * t + 1], out.Triangles[3 * t + 2]))
      continue; // unfolded as the neighbour of an earlier one
    const std::size_t q = out.Kept[t];
    for (int k = 0; k < 3; ++k)
    {
      // Planar triangle (a, b, c) counter-clockwise, side (a, b) shared with (b, a, d).
      const std::int64_t a = planar.Triangles[3 * q + k], b = planar.Triangles[3 * q + (k + 1) % 3],
                         c = planar.Triangles[3 * q + (k + 2) % 3];
      const auto& across = bySide[side(a, b)];
      if (across.size() != 2)
        continue;
      const std::size_t u = across[0] == t ? across[1] : across[0];
      const std::size_t r = out.Kept[u];
      if (planar.TriangleCells[q] != planar.TriangleCells[r])
        continue;
      std::int64_t d = -1;
      for (int m = 0; m < 3; ++m)
      {
        const std::int64_t x = planar.Triangles[3 * r + m];
        if (x != a && x != b)
          d = x;
      }
      // The new pair (c, a, d) and (d, b, c): both counter-clockwise in (u,v), both outward.
      const Vec2 &pa = planar.Points[static_cast<std::size_t>(a)],
                 &pb = planar.Points[static_cast<std::size_t>(b)],
                 &pc = planar.Points[static_cast<std::size_t>(c)],
                 &pd = planar.Points[static_cast<std::size_t>(d)];
      if (d < 0 || !(RobustOrient(pc, pa, pd) > 0.0) || !(RobustOrient(pd, pb, pc) > 0.0))
        continue;
      auto lifted = [&](std::int64_t x, std::int64_t y, std::int64_t z)
      {
        std::array<std::int64_t, 3> l{ local[static_cast<std::size_t>(x)],
          local[static_cast<std::size_t>(y)], local[static_cast<std::size_t>(z)] };
        if (reversed)
          std::swap(l[1], l[2]);
        return l;
      };
      const auto first = lifted(c, a, d), second = lifted(d, b, c);
      if (!FacesOutward(out, first[0], first[1], first[2]) ||
        !FacesOutward(out, second[0], second[1], second[2]))
        continue;
      const std::int64_t planarNew[2][3] = { { c, a, d }, { d, b, c } };
      const std::size_t where[2] = { t, u };
      link(t, false);
      link(u, false);
      for (int w = 0; w < 2; ++w)
      {
        const std::size_t pq = out.Kept[where[w]];
        const auto& l = w == 0 ? first : second;
        for (int m = 0; m < 3; ++m)
        {
          planar.Triangles[3 * pq + m] = planarNew[w][m];
          out.Triangles[3 * where[w] + m] = l[static_cast<std::size_t>(m)];
        }
      }
      link(t, true);
      link(u, true);
      break;
    }
  }
}

// The loops of face f in its (u,v), from the shared edge samples (`undropped`: those an edge
// had before DropUnneededSamples, where it dropped any), and the key of each point.
void FaceLoops(const Model& model, std::size_t f, const FaceState& fs,
  const std::vector<EdgeState>& edges, bool undropped, std::vector<Loop>& loops,
  std::vector<KeyedPoint>& keyed)
{
  const ModelFace& face = *fs.Face;
  const Lattice& grid = fs.Grid;
  loops.clear();
  keyed.clear();
  for (std::size_t l = 0; l < face.Loops.size(); ++l)
  {
    Loop loop;
    for (std::size_t u = 0; u < face.Loops[l].Uses.size(); ++u)
    {
      const EdgeUse& use = face.Loops[l].Uses[u];
      const std::size_t e = static_cast<std::size_t>(use.Edge - 1);
      const EdgeState& es = edges[e];
      const ModelEdge& me = model.Edges[e];
      const UseRef self{ f, l, u };
      const std::size_t r =
        static_cast<std::size_t>(std::find(es.Uses.begin(), es.Uses.end(), self) - es.Uses.begin());
      const std::vector<EdgeSample>& samples =
        undropped && !es.Undropped.empty() ? es.Undropped : es.Samples;
      const std::size_t n = samples.size();
      for (std::size_t q = 0; q + 1 < n; ++q)
      {
        const std::size_t k = use.Reversed ? n - 1 - q : q;
        Vec2 uv = SampleUV(es, samples[k], r, fs);
        std::int64_t key;
        if (me.Degenerated || k == 0)
          key = me.StartVertex - 1;
        else if (k == n - 1)
          key = me.EndVertex - 1;
        else
          key = es.FirstKey + static_cast<std::int64_t>(k) - 1;
        // Points within rounding of a lattice line lie on it: CAD edges along a parameter line
        // come with noise, and a loop zigzagging a few ulps about a line makes slivers that
        // the cell stages resolve differently in the two faces along the edge.
        uv = { SnapToLine(grid, true, uv.u, fs.MatchTolerance),
          SnapToLine(grid, false, uv.v, fs.MatchTolerance) };
        loop.Points.push_back(uv);
        keyed.push_back({ uv, key });
      }
    }
    loops.push_back(std::move(loop));
  }
}

// Stage "keep loops apart": where the samples DropUnneededSamples left make a face's loops
// cross or touch (two circles closer than their chords' sagitta) and the edges' own samples
// did not, the edges of that face get their samples back (on every face along them); where
// those cross too and the curves do not, the face's edges get denser.
void KeepLoopsApart(const Model& model, const std::vector<FaceState>& faces,
  std::vector<EdgeState>& edges, const std::vector<std::ptrdiff_t>& protoOf,
  const ParallelFor& parallel)
{
  // The meshed faces (placed copies take their prototype's) for which `judge` says yes, judged
  // in parallel; judge(f, loops) may use `loops` as scratch.
  auto facesWhere = [&](auto judge)
  {
    std::vector<char> marked(faces.size(), 0);
    RunParallel(parallel, faces.size(), 4,
      [&](std::size_t b, std::size_t e)
      {
        std::vector<Loop> loops;
        for (std::size_t f = b; f < e; ++f)
          if (faces[f].Ok && protoOf[f] < 0)
            marked[f] = judge(f, loops) ? 1 : 0;
      });
    return marked;
  };
  // Whether face f's loops cross or touch, from its edges' samples (or those they had before
  // DropUnneededSamples).
  auto cross = [&](std::size_t f, bool undropped, std::vector<Loop>& loops)
  {
    std::vector<KeyedPoint> keyed;
    FaceLoops(model, f, faces[f], edges, undropped, loops, keyed);
    return LoopsIntersect(loops, faces[f].MatchTolerance);
  };
  auto edgesOf = [&](std::size_t f, auto&& visit)
  {
    for (const auto& loop : faces[f].Face->Loops)
      for (const EdgeUse& use : loop.Uses)
        visit(edges[static_cast<std::size_t>(use.Edge - 1)]);
  };

  const std::vector<char> restore = facesWhere(
    [&](std::size_t f, std::vector<Loop>& loops)
    {
      bool dropped = false;
      edgesOf(f, [&](const EdgeState& es) { dropped = dropped || !es.Undropped.empty(); });
      return dropped && cross(f, false, loops) && !cross(f, true, loops);
    });
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (restore[f])
      edgesOf(f,
        [](EdgeState& es)
        {
          if (!es.Undropped.empty())
            es.Samples = std::move(es.Undropped);
        });
  for (EdgeState& es : edges)
    es.Undropped = std::vector<EdgeSample>();

  // Loops that cross even with the edges' own samples (a wall thinner than their sagitta at
  // the tolerance) while their curves, 256 points each, do not: every edge of the face gets a
  // sample halfway between each two, up to 5 times (32 times as many points).
  for (int round = 0; round < 5; ++round)
  {
    const std::vector<char> denser = facesWhere(
      [&](std::size_t f, std::vector<Loop>& loops)
      {
        if (!cross(f, false, loops))
          return false;
        const FaceState& fs = faces[f];
        std::vector<Loop> curves(fs.Face->Loops.size());
        for (std::size_t l = 0; l < fs.Face->Loops.size(); ++l)
          for (std::size_t u = 0; u < fs.Face->Loops[l].Uses.size(); ++u)
          {
            const NurbsCurve& c = fs.Curves[l][u];
            const bool reversed = fs.Face->Loops[l].Uses[u].Reversed;
            for (int k = 0; k < 256; ++k)
            {
              const double t = (reversed ? 256 - k : k) / 256.0;
              curves[l].Points.push_back(CurvePoint(c, c.First() + t * (c.Last() - c.First())));
            }
          }
        return !LoopsIntersect(curves, fs.MatchTolerance);
      });
    std::vector<char> edge(edges.size(), 0);
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (denser[f])
        edgesOf(
          f, [&](const EdgeState& es) { edge[static_cast<std::size_t>(&es - edges.data())] = 1; });
    if (std::find(edge.begin(), edge.end(), 1) == edge.end())
      break;
    for (std::size_t k = 0; k < edges.size(); ++k)
    {
      EdgeState& es = edges[k];
      if (!edge[k] || es.Samples.size() < 2)
        continue;
      std::vector<EdgeSample> samples;
      samples.reserve(2 * es.Samples.size());
      for (std::size_t q = 0; q + 1 < es.Samples.size(); ++q)
      {
        samples.push_back(es.Samples[q]);
        samples.push_back({ 0.5 * (es.Samples[q].T + es.Samples[q + 1].T), true, {} });
      }
      samples.push_back(es.Samples.back());
      es.Samples = std::move(samples);
    }
  }
}

// Stage "mesh faces", one face: its loops from the shared edge samples, the planar stages,
// the edge points recognised in the result, lifted through the surface.
bool MeshFaceOnce(const Model& model, std::size_t f, FaceState& fs,
  const std::vector<EdgeState>& edges, const std::vector<std::array<double, 3>>& keyPositions,
  const MeshOptions& base, FaceResult& out)
{
  const ModelFace& face = *fs.Face;
  const Lattice& grid = fs.Grid;
  std::vector<Loop> loops;
  std::vector<KeyedPoint> keyed;
  FaceLoops(model, f, fs, edges, false, loops, keyed);

  MeshOptions options = base;
  options.Domain = fs.Dom;
  options.NU = fs.NU;
  options.NV = fs.NV;
  options.NodeSnapFraction = fs.NodeSnap;
  options.ChordalTolerance = 0.0;
  options.MaximumEdgeLength = 0.0;
  options.ParallelFor = ParallelFor();
  options.Progress = {};
  options.Piece = 0; // a model's pieces are shares of its faces, each face whole
  options.NumberOfPieces = 1;
  // Unfolding and the quality measure read each triangle's cell; points are matched by (u,v).
  options.TriangleCells = true;
  // Unrefined cut cells too (CutCellMinimumAngle 0): no zero-area triangle where a face's edge
  // points run along a straight cell side.
  options.DelaunayPlainCells = true;
  options.PlanarPoints = true;
  // The face's boundary is shared with its neighbours: refinement must not add points to it.
  options.SplitTrimSegments = false;
  // Which planar points are edge points: equal (up to the rounding by which the loop stages
  // may move a point onto a lattice line) to a loop point.
  std::sort(keyed.begin(), keyed.end(),
    [](const KeyedPoint& a, const KeyedPoint& b) { return a.UV.u < b.UV.u; });
  std::vector<std::int64_t> expected;
  for (const KeyedPoint& k : keyed)
    expected.push_back(k.Key);
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  const double eps = fs.MatchTolerance;
  PlanarMesh planar;
  std::vector<std::int64_t> planarKey;
  // Node snapping can still lose a loop point where loops run within rounding of lattice
  // lines; the face is then meshed again without it, so that its edges stay shared.
  for (const double snap : { options.NodeSnapFraction, 0.0 })
  {
    options.NodeSnapFraction = snap;
    Diagnostics messages;
    TriangulateDomain(options, loops, planar, messages);
    if (!messages.Ok())
    {
      fs.Messages.Errors.insert(
        fs.Messages.Errors.end(), messages.Errors.begin(), messages.Errors.end());
      return false;
    }
    const std::size_t np = planar.Points.size();
    planarKey.assign(np, -1);
    for (std::size_t p = 0; p < np; ++p)
    {
      const Vec2 x = planar.Points[p];
      auto it = std::lower_bound(keyed.begin(), keyed.end(), x.u - eps,
        [](const KeyedPoint& a, double u) { return a.UV.u < u; });
      double best = eps;
      for (; it != keyed.end() && it->UV.u <= x.u + eps; ++it)
      {
        const double d = std::max(std::abs(it->UV.u - x.u), std::abs(it->UV.v - x.v));
        if (d <= best)
        {
          best = d;
          planarKey[p] = it->Key;
        }
      }
    }
    std::vector<std::int64_t> found;
    for (std::int64_t k : planarKey)
      if (k >= 0)
        found.push_back(k);
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    out.LostEdgePoints = expected.size() - found.size();
    if (std::getenv("LT_DEBUG_MODEL") && out.LostEdgePoints > 0)
      for (const KeyedPoint& k : keyed)
        if (!std::binary_search(found.begin(), found.end(), k.Key))
          std::fprintf(stderr, "face %d (node snap %g) lost key %lld at (%.17g, %.17g)\n", face.Id,
            snap, static_cast<long long>(k.Key), k.UV.u, k.UV.v);
    if (out.LostEdgePoints == 0 || snap == 0.0)
    {
      fs.Messages.Warnings.insert(
        fs.Messages.Warnings.end(), messages.Warnings.begin(), messages.Warnings.end());
      break;
    }
  }
  const std::size_t np = planar.Points.size();

  // Cracks: points on the face's boundary that are no edge point.
  {
    std::vector<std::pair<std::int64_t, std::int64_t>> sides;
    const std::size_t nt = planar.NumberOfTriangles();
    sides.reserve(3 * nt);
    for (std::size_t t = 0; t < nt; ++t)
      for (int c = 0; c < 3; ++c)
      {
        const std::int64_t a = planar.Triangles[3 * t + c];
        const std::int64_t b = planar.Triangles[3 * t + (c + 1) % 3];
        sides.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(sides.begin(), sides.end());
    std::vector<char> flagged(np, 0);
    for (std::size_t s = 0; s < sides.size();)
    {
      std::size_t e = s + 1;
      while (e < sides.size() && sides[e] == sides[s])
        ++e;
      if (e - s == 1)
        for (std::int64_t p : { sides[s].first, sides[s].second })
          if (planarKey[static_cast<std::size_t>(p)] < 0 && !flagged[static_cast<std::size_t>(p)])
          {
            flagged[static_cast<std::size_t>(p)] = 1;
            ++out.UnsharedBoundaryPoints;
          }
      s = e;
    }
  }

  // One face point per key (seams and poles collapse), triangles that collapse dropped.
  std::vector<std::int64_t> local(np);
  std::unordered_map<std::int64_t, std::int64_t> byKey;
  std::vector<Vec2> uv;
  for (std::size_t p = 0; p < np; ++p)
  {
    const std::int64_t key = planarKey[p];
    if (key >= 0)
    {
      auto ins = byKey.emplace(key, static_cast<std::int64_t>(uv.size()));
      if (ins.second)
      {
        uv.push_back(planar.Points[p]);
        out.Keys.push_back(key);
      }
      local[p] = ins.first->second;
    }
    else
    {
      local[p] = static_cast<std::int64_t>(uv.size());
      uv.push_back(planar.Points[p]);
      out.Keys.push_back(-1);
    }
  }
  for (std::size_t t = 0; t < planar.NumberOfTriangles(); ++t)
  {
    std::int64_t a = local[static_cast<std::size_t>(planar.Triangles[3 * t])];
    std::int64_t b = local[static_cast<std::size_t>(planar.Triangles[3 * t + 1])];
    std::int64_t c = local[static_cast<std::size_t>(planar.Triangles[3 * t + 2])];
    if (a == b || b == c || a == c)
      continue;
    if (face.Reversed)
      std::swap(b, c);
    out.Triangles.insert(out.Triangles.end(), { a, b, c });
    out.Kept.push_back(t);
  }

  const std::size_t n = uv.size();
  out.Points.resize(3 * n);
  out.Normals.resize(3 * n);
  out.TCoords.resize(2 * n);
  SurfacePointBuffers<double> buffers;
  buffers.Points = out.Points.data();
  buffers.Normals = out.Normals.data();
  buffers.TCoords = out.TCoords.data();
  AssembleSurfacePoints(
    *fs.Surface, Span<const Vec2>(uv.data(), n), fs.Dom, buffers, ParallelFor());
  for (std::size_t p = 0; p < n; ++p)
  {
    if (out.Keys[p] >= 0)
    {
      const auto& x = keyPositions[static_cast<std::size_t>(out.Keys[p])];
      std::copy(x.begin(), x.end(), out.Points.begin() + static_cast<std::ptrdiff_t>(3 * p));
    }
    if (face.Reversed)
      for (int c = 0; c < 3; ++c)
        out.Normals[3 * p + c] = -out.Normals[3 * p + c];
  }
  UnfoldTriangles(local, face.Reversed, planar, out);
  if (base.MinimumAngle)
  {
    // In 3D, over the face's own (u,v) mesh; its trims are shared edges, never split.
    std::vector<double> at(3 * np);
    for (std::size_t p = 0; p < np; ++p)
      for (int c = 0; c < 3; ++c)
        at[3 * p + static_cast<std::size_t>(c)] =
          out.Points[3 * static_cast<std::size_t>(local[p]) + static_cast<std::size_t>(c)];
    QualityOptions quality;
    quality.TrimEdgesFixed = true;
    quality.KeepAngles = true;
    out.Quality = MeasureQuality(planar, grid, quality, at.data());
  }
  if (base.ChordalDeviation)
    out.Planar = std::move(planar);
  return true;
}

// Whether a triangle of the lifted face turns against the surface normals at its corners.
bool HasInwardTriangle(const FaceResult& out)
{
  for (std::size_t t = 0; 3 * t + 2 < out.Triangles.size(); ++t)
  {
    const std::size_t a = static_cast<std::size_t>(out.Triangles[3 * t]);
    const std::size_t b = static_cast<std::size_t>(out.Triangles[3 * t + 1]);
    const std::size_t c = static_cast<std::size_t>(out.Triangles[3 * t + 2]);
    double e1[3], e2[3], nsum[3];
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = out.Points[3 * b + k] - out.Points[3 * a + k];
      e2[k] = out.Points[3 * c + k] - out.Points[3 * a + k];
      nsum[k] = out.Normals[3 * a + k] + out.Normals[3 * b + k] + out.Normals[3 * c + k];
    }
    const double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    if (n[0] * nsum[0] + n[1] * nsum[1] + n[2] * nsum[2] < 0.0)
      return true;
  }
  return false;
}

// A face whose refined cut cells give a triangle turned against the surface in 3D (thin
// triangles at the face boundary, where edge points take their edge's 3D position) is meshed
// again without refinement, as before it existed.
bool MeshFace(const Model& model, std::size_t f, FaceState& fs, const std::vector<EdgeState>& edges,
  const std::vector<std::array<double, 3>>& keyPositions, const MeshOptions& base, FaceResult& out)
{
  const Diagnostics messages = fs.Messages;
  const bool ok = MeshFaceOnce(model, f, fs, edges, keyPositions, base, out);
  if (!ok || !(base.CutCellMinimumAngle > 0.0) || !HasInwardTriangle(out))
    return ok;
  fs.Messages = messages;
  out = FaceResult();
  MeshOptions plain = base;
  plain.CutCellMinimumAngle = 0.0;
  return MeshFaceOnce(model, f, fs, edges, keyPositions, plain, out);
}

// Stage "measure chordal deviation", one face: each output triangle's, on its (u,v) triangle.
void MeasureFaceDeviation(const FaceState& fs, FaceResult& out)
{
  std::vector<float> deviation(out.Planar.NumberOfTriangles());
  out.MaxDeviation =
    MeasureChordalDeviation(*fs.Surface, fs.Dom, out.Planar, deviation.data(), ParallelFor(), true)
      .Max;
  out.Deviation.clear();
  for (std::size_t t : out.Kept)
    out.Deviation.push_back(deviation[t]);
  out.Planar.Clear();
}

// Where two faces meet tangentially, both may close the sliver between three consecutive
// points of their shared edge with the same triangle: a fold, which makes the edge
// non-manifold. Each such pair (same three edge points, twice) is left out; the rest stays
// closed.
void DropFoldedPairs(
  ModelMesh& mesh, const std::vector<std::int64_t>& sharedId, std::int64_t nkeys, bool deviation)
{
  struct Triple
  {
    std::array<std::int64_t, 3> Ids;
    std::size_t Triangle;
    bool operator<(const Triple& o) const { return this->Ids < o.Ids; }
  };
  std::vector<Triple> onEdges;
  const std::size_t nt = mesh.NumberOfTriangles();
  for (std::size_t t = 0; t < nt; ++t)
  {
    Triple x{ {}, t };
    bool all = true;
    for (int c = 0; c < 3 && all; ++c)
    {
      x.Ids[static_cast<std::size_t>(c)] =
        sharedId[static_cast<std::size_t>(mesh.Triangles[3 * t + static_cast<std::size_t>(c)])];
      all = x.Ids[static_cast<std::size_t>(c)] < nkeys;
    }
    if (all)
    {
      std::sort(x.Ids.begin(), x.Ids.end());
      onEdges.push_back(x);
    }
  }
  std::sort(onEdges.begin(), onEdges.end());
  std::vector<char> drop(nt, 0);
  bool any = false;
  for (std::size_t k = 0; k + 1 < onEdges.size(); ++k)
    if (onEdges[k].Ids == onEdges[k + 1].Ids &&
      (k + 2 == onEdges.size() || onEdges[k + 2].Ids != onEdges[k].Ids))
    {
      drop[onEdges[k].Triangle] = drop[onEdges[k + 1].Triangle] = 1;
      any = true;
      ++k;
    }
  if (!any)
    return;
  std::size_t kept = 0;
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (drop[t])
      continue;
    for (int c = 0; c < 3; ++c)
      mesh.Triangles[3 * kept + static_cast<std::size_t>(c)] =
        mesh.Triangles[3 * t + static_cast<std::size_t>(c)];
    mesh.TriangleFaces[kept] = mesh.TriangleFaces[t];
    if (deviation)
      mesh.ChordalDeviation[kept] = mesh.ChordalDeviation[t];
    ++kept;
  }
  mesh.Triangles.resize(3 * kept);
  mesh.TriangleFaces.resize(kept);
  if (deviation)
    mesh.ChordalDeviation.resize(kept);
}

void CountOpenEdges(
  const ModelMesh& mesh, const std::vector<std::int64_t>& sharedId, ModelReport& report)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> sides;
  sides.reserve(mesh.Triangles.size());
  for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
    for (int c = 0; c < 3; ++c)
    {
      const std::int64_t a = sharedId[static_cast<std::size_t>(mesh.Triangles[3 * t + c])];
      const std::int64_t b =
        sharedId[static_cast<std::size_t>(mesh.Triangles[3 * t + (c + 1) % 3])];
      sides.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(sides.begin(), sides.end());
  for (std::size_t s = 0; s < sides.size();)
  {
    std::size_t e = s + 1;
    while (e < sides.size() && sides[e] == sides[s])
      ++e;
    report.BoundaryEdges += e - s == 1 ? 1 : 0;
    report.NonManifoldEdges += e - s > 2 ? 1 : 0;
    s = e;
  }
}

// Assemblies placing one part several times: faces that are placed copies of an earlier
// face (same loops, over edges that are copies of its edges, whose every use is in such a
// copy with the same placement) are not meshed but take their prototype's mesh, placed.
// protoOf[f] / edgeProto[e]: the index of the prototype, or -1.
void FindPlacedCopies(const Model& model, const std::vector<FaceState>& faces,
  const std::vector<EdgeState>& edges, std::vector<std::ptrdiff_t>& protoOf,
  std::vector<std::ptrdiff_t>& edgeProto)
{
  protoOf.assign(faces.size(), -1);
  edgeProto.assign(edges.size(), -1);
  std::unordered_map<int, std::size_t> byId;
  for (std::size_t f = 0; f < model.Faces.size(); ++f)
    byId.emplace(model.Faces[f].Id, f);
  for (std::size_t f = 0; f < model.Faces.size(); ++f)
  {
    const ModelFace& copy = model.Faces[f];
    const auto found = copy.Prototype > 0 ? byId.find(copy.Prototype) : byId.end();
    if (found == byId.end() || found->second >= f || !faces[f].Ok || !faces[found->second].Ok ||
      model.Faces[found->second].Prototype != 0)
      continue;
    const ModelFace& proto = model.Faces[found->second];
    bool same = copy.Loops.size() == proto.Loops.size();
    for (std::size_t l = 0; same && l < copy.Loops.size(); ++l)
    {
      same = copy.Loops[l].Uses.size() == proto.Loops[l].Uses.size();
      for (std::size_t u = 0; same && u < copy.Loops[l].Uses.size(); ++u)
      {
        const EdgeUse& a = copy.Loops[l].Uses[u];
        const EdgeUse& b = proto.Loops[l].Uses[u];
        same = a.Reversed == b.Reversed &&
          model.Edges[static_cast<std::size_t>(a.Edge - 1)].Prototype == b.Edge;
      }
    }
    if (same)
      protoOf[f] = static_cast<std::ptrdiff_t>(found->second);
  }
  // Edges of copies, until every copy's edges are copies with all their uses in like copies.
  for (bool changed = true; changed;)
  {
    changed = false;
    std::fill(edgeProto.begin(), edgeProto.end(), -1);
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
      const int p = model.Edges[e].Prototype;
      const EdgeState& es = edges[e];
      if (p < 1 || p > static_cast<int>(edges.size()) || es.Uses.empty())
        continue;
      const EdgeState& ps = edges[static_cast<std::size_t>(p - 1)];
      bool ok = ps.Uses.size() == es.Uses.size();
      for (std::size_t r = 0; ok && r < es.Uses.size(); ++r)
      {
        const UseRef& c = es.Uses[r];
        ok = protoOf[c.Face] >= 0 &&
          model.Faces[c.Face].Placement == model.Faces[es.Uses[0].Face].Placement &&
          std::find(ps.Uses.begin(), ps.Uses.end(),
            UseRef{ static_cast<std::size_t>(protoOf[c.Face]), c.Loop, c.Use }) != ps.Uses.end();
      }
      if (ok)
        edgeProto[e] = p - 1;
    }
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (protoOf[f] < 0)
        continue;
      for (const ModelLoop& loop : model.Faces[f].Loops)
        for (const EdgeUse& use : loop.Uses)
          if (edgeProto[static_cast<std::size_t>(use.Edge - 1)] < 0 && protoOf[f] >= 0)
          {
            protoOf[f] = -1;
            changed = true;
          }
    }
  }
}

void Place(const Placement& t, const double x[3], double out[3], bool rotateOnly)
{
  for (int r = 0; r < 3; ++r)
    out[r] = t[static_cast<std::size_t>(4 * r)] * x[0] +
      t[static_cast<std::size_t>(4 * r + 1)] * x[1] +
      t[static_cast<std::size_t>(4 * r + 2)] * x[2] +
      (rotateOnly ? 0.0 : t[static_cast<std::size_t>(4 * r + 3)]);
}

// The mesh of placed copy f from its prototype p's: points placed, edge points those of f's own
// edges, triangles and normals turned as the placement and the orientations ask.
void PlaceCopy(const Model& model, std::size_t f, std::size_t p,
  const std::vector<EdgeState>& edges, const std::vector<std::array<double, 3>>& keyPositions,
  const FaceResult& proto, FaceResult& out)
{
  const ModelFace& fc = model.Faces[f];
  const ModelFace& fp = model.Faces[p];
  std::unordered_map<std::int64_t, std::int64_t> keyMap;
  for (std::size_t l = 0; l < fc.Loops.size(); ++l)
    for (std::size_t u = 0; u < fc.Loops[l].Uses.size(); ++u)
    {
      const std::size_t ec = static_cast<std::size_t>(fc.Loops[l].Uses[u].Edge - 1);
      const std::size_t ep = static_cast<std::size_t>(fp.Loops[l].Uses[u].Edge - 1);
      keyMap[model.Edges[ep].StartVertex - 1] = model.Edges[ec].StartVertex - 1;
      keyMap[model.Edges[ep].EndVertex - 1] = model.Edges[ec].EndVertex - 1;
      for (std::size_t k = 1; k + 1 < edges[ep].Samples.size(); ++k)
        keyMap[edges[ep].FirstKey + static_cast<std::int64_t>(k) - 1] =
          edges[ec].FirstKey + static_cast<std::int64_t>(k) - 1;
    }
  const Placement& t = fc.Placement;
  const double det = t[0] * (t[5] * t[10] - t[6] * t[9]) - t[1] * (t[4] * t[10] - t[6] * t[8]) +
    t[2] * (t[4] * t[9] - t[5] * t[8]);
  const bool turned = fc.Reversed != fp.Reversed;
  const bool flip = (det < 0.0) != turned;
  out = FaceResult();
  out.Keys.resize(proto.Keys.size());
  out.Points.resize(proto.Points.size());
  out.Normals.resize(proto.Normals.size());
  out.TCoords = proto.TCoords;
  for (std::size_t q = 0; q < proto.Keys.size(); ++q)
  {
    const auto mapped = proto.Keys[q] >= 0 ? keyMap.find(proto.Keys[q]) : keyMap.end();
    out.Keys[q] = mapped != keyMap.end() ? mapped->second : -1;
    if (mapped != keyMap.end())
      std::copy_n(
        keyPositions[static_cast<std::size_t>(mapped->second)].begin(), 3, &out.Points[3 * q]);
    else
      Place(t, &proto.Points[3 * q], &out.Points[3 * q], false);
    const double n[3] = { proto.Normals[3 * q], proto.Normals[3 * q + 1],
      proto.Normals[3 * q + 2] };
    double m[3];
    Place(t, n, m, true);
    const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    for (int c = 0; c < 3; ++c)
      out.Normals[3 * q + static_cast<std::size_t>(c)] =
        static_cast<float>(len > 0.0 ? (turned ? -m[c] : m[c]) / len : 0.0);
  }
  out.Triangles = proto.Triangles;
  if (flip)
    for (std::size_t k = 0; k + 2 < out.Triangles.size(); k += 3)
      std::swap(out.Triangles[k + 1], out.Triangles[k + 2]);
  out.Deviation = proto.Deviation;
  out.MaxDeviation = proto.MaxDeviation;
}

} // namespace

bool MeshModel(
  const Model& model, const ModelMeshOptions& options, ModelMesh& mesh, ModelReport& report)
{
  mesh = ModelMesh();
  report = ModelReport();
  auto start = Clock::now();
  auto stage = [&](const char* name)
  {
    const auto now = Clock::now();
    report.StageSeconds.emplace_back(name, std::chrono::duration<double>(now - start).count());
    start = now;
  };
  const MeshOptions& base = options.Face;
  {
    MeshOptions check = base;
    check.Domain = Domain();
    if (!check.Validate(report.Messages))
      return false;
    if (!(options.RelativeTolerance >= 0.0 && options.RelativeTolerance <= 1.0))
    {
      report.Messages.Errors.push_back(
        "relative tolerance must be in [0, 1], got " + std::to_string(options.RelativeTolerance));
      return false;
    }
  }
  if (model.Faces.empty())
  {
    report.Messages.Errors.push_back("the model has no faces");
    return false;
  }
  std::vector<FaceState> faces;
  std::vector<EdgeState> edges;
  CheckModel(model, faces, edges, report.Messages);
  report.Diagonal = ModelDiagonal(model, faces);
  double tol = base.ChordalTolerance;
  if (options.RelativeTolerance > 0.0)
    tol = options.RelativeTolerance * report.Diagonal;
  else if (tol <= 0.0 && base.MaximumEdgeLength <= 0.0)
    tol = ModelMeshOptions::DefaultRelativeTolerance * report.Diagonal;
  report.Tolerance = tol;
  // Trim curves are followed to the tolerance, or (edge length alone) to the default share.
  const double curveTol = tol > 0.0 ? tol : tolerance::TrimCurveDefault * report.Diagonal;
  for (FaceState& fs : faces)
  {
    if (!fs.Ok)
      continue;
    const Domain d = fs.Natural;
    fs.UvTolerance = tolerance::TrimCurveParametric * std::hypot(d.u1 - d.u0, d.v1 - d.v0);
  }
  std::vector<std::ptrdiff_t> protoOf, edgeProto;
  FindPlacedCopies(model, faces, edges, protoOf, edgeProto);
  for (std::ptrdiff_t p : protoOf)
    report.PlacedCopies += p >= 0 ? 1 : 0;
  stage("check model");

  const ParallelFor& parallel = base.ParallelFor;
  RunParallel(parallel, edges.size(), 16,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t k = b; k < e; ++k)
        if (edgeProto[k] < 0)
          SampleEdge(edges[k], faces, curveTol, base.MaximumEdgeLength);
    });
  stage("sample edges");

  // Each face's domain is its boundary's (u,v) box (one pass over the edges); its lattice
  // follows from its surface.
  std::vector<Domain> boxes(faces.size(),
    Domain{ std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
      std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() });
  for (const EdgeState& es : edges)
    for (std::size_t r = 0; r < es.BaseUV.size(); ++r) // none for placed copies' edges
      for (const Vec2& p : es.BaseUV[r])
      {
        Domain& box = boxes[es.Uses[r].Face];
        box = { std::min(box.u0, p.u), std::max(box.u1, p.u), std::min(box.v0, p.v),
          std::max(box.v1, p.v) };
      }
  RunParallel(parallel, faces.size(), 1,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t f = b; f < e; ++f)
      {
        FaceState& fs = faces[f];
        if (!fs.Ok || protoOf[f] >= 0)
          continue;
        fs.Dom = fs.Face->Loops.empty() ? fs.Natural : boxes[f];
        if (!(fs.Dom.u1 > fs.Dom.u0 && fs.Dom.v1 > fs.Dom.v0 &&
              std::isfinite(fs.Dom.u1 - fs.Dom.u0) && std::isfinite(fs.Dom.v1 - fs.Dom.v0)))
        {
          fs.Ok = false;
          fs.Messages.Errors.push_back("its boundary encloses no area in (u,v)");
          continue;
        }
        fs.MatchTolerance = 2.0 *
          (tolerance::DomainRounding(fs.Dom.u0, fs.Dom.u1, fs.Dom.v0, fs.Dom.v1) +
            base.LoopTolerance * std::hypot(fs.Dom.u1 - fs.Dom.u0, fs.Dom.v1 - fs.Dom.v0));
        DensityRequest request;
        request.ChordalTolerance = tol;
        request.MaximumEdgeLength = base.MaximumEdgeLength;
        request.NodeSnapFraction = base.NodeSnapFraction;
        request.MaximumResolution = base.MaximumResolution;
        // CAD faces are many, small and simple: 8 samples per knot span, at least 16, and the
        // cell height to 0.1 % (the height found is on the safe side either way).
        request.MinimumSamples = 16;
        request.HeightPrecision = 1e-3;
        // Each direction as coarse as the tolerance allows (a planar face needs no lattice
        // line inside it, a cylinder none along its axis): the large cut cells that gives are
        // meshed by the constrained Delaunay triangulation (DelaunayPlainCells), refined or not.
        request.CellShape = DensityRequest::Shape::FewestCells;
        // The tolerance is a distance to the face, as BRepMesh's deflection and the checkers
        // measure it (MeasureChordalDeviation then measures that too, where it can).
        request.DistanceToSurface = true;
        // Snapping never costs a lattice line: it reaches only as far as the slack allows.
        request.SnapWithinSlack = true;
        const DensityChoice choice = ChooseDensity(*fs.Surface, fs.Dom, request);
        fs.NU = choice.NU;
        fs.NV = choice.NV;
        fs.NodeSnap = choice.NodeSnapFraction;
        if (choice.Capped)
        {
          // The tolerance is out of reach: keep the face's work bounded too (a broken file's
          // surface thrown 1e13 away asks for 16384 x 16384 cells): at most
          // 4 sqrt(MaximumResolution) cells per direction (512 for 16384).
          DensityRequest capped = request;
          capped.MaximumResolution = std::min(base.MaximumResolution,
            4 * static_cast<int>(std::ceil(std::sqrt(base.MaximumResolution))));
          const DensityChoice bounded = ChooseDensity(*fs.Surface, fs.Dom, capped);
          fs.NU = bounded.NU;
          fs.NV = bounded.NV;
          fs.NodeSnap = bounded.NodeSnapFraction;
          std::ostringstream msg;
          msg << "the tolerance needs more than MaximumResolution = " << base.MaximumResolution
              << " cells per direction: capped at " << fs.NU << " x " << fs.NV
              << " (a face the tolerance is out of reach for gets at most 4 sqrt("
                 "MaximumResolution) per direction), where the deviation bound is "
              << bounded.DeviationBound;
          fs.Messages.Warnings.push_back(msg.str());
        }
        fs.Grid = Lattice(fs.Dom, fs.NU, fs.NV);
      }
    });
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (protoOf[f] >= 0)
    {
      const FaceState& p = faces[static_cast<std::size_t>(protoOf[f])];
      FaceState& fs = faces[f];
      fs.Ok = p.Ok;
      fs.Dom = p.Dom;
      fs.NU = p.NU;
      fs.NV = p.NV;
      fs.NodeSnap = p.NodeSnap;
      fs.Grid = p.Grid;
      fs.MatchTolerance = p.MatchTolerance;
      if (!p.Ok)
        fs.Messages.Errors.push_back("its prototype could not be meshed");
    }
  stage("choose face lattices");

  RunParallel(parallel, edges.size(), 16,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t k = b; k < e; ++k)
        if (edgeProto[k] < 0)
          CrossEdge(edges[k], faces, curveTol, base.MaximumEdgeLength);
    });
  KeepLoopsApart(model, faces, edges, protoOf, parallel);
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (edgeProto[e] >= 0)
    {
      edges[e].Samples = edges[static_cast<std::size_t>(edgeProto[e])].Samples;
      for (EdgeSample& x : edges[e].Samples)
        x.OnLine.clear();
    }
  // Keys: vertices first, then each edge's inner samples, in edge order. Edge points lie on
  // the edge's curve as the lowest-numbered face along the edge gives it (at the sample's t:
  // a lattice crossing lies on its face's polyline in (u,v), whose chords cut inside a
  // curved edge by up to the tolerance; its neighbours' triangles must not add to that).
  std::vector<std::array<double, 3>> keyPositions(model.Vertices.begin(), model.Vertices.end());
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    EdgeState& es = edges[e];
    es.FirstKey = static_cast<std::int64_t>(keyPositions.size());
    if (model.Edges[e].Degenerated || es.Samples.size() < 2)
      continue;
    if (edgeProto[e] >= 0)
    {
      const EdgeState& ps = edges[static_cast<std::size_t>(edgeProto[e])];
      const Placement& t = model.Faces[es.Uses[0].Face].Placement;
      for (std::size_t k = 1; k + 1 < es.Samples.size(); ++k)
      {
        std::array<double, 3> q;
        Place(
          t, keyPositions[static_cast<std::size_t>(ps.FirstKey) + k - 1].data(), q.data(), false);
        keyPositions.push_back(q);
      }
      continue;
    }
    const std::size_t r = 0;
    const FaceState& fs = faces[es.Uses[r].Face];
    for (std::size_t k = 1; k + 1 < es.Samples.size(); ++k)
    {
      const EdgeSample& s = es.Samples[k];
      const UseRef& use = es.Uses[r];
      const Vec2 uv = CurvePoint(fs.Curves[use.Loop][use.Use], s.T);
      std::array<double, 3> p;
      SurfacePoint(fs, uv, p.data());
      keyPositions.push_back(p);
    }
  }
  report.EdgePoints = keyPositions.size();
  stage("place edge points");

  // Piece Piece of NumberOfPieces: an equal share of the faces in order, each face whole (its
  // edges are placed as in the whole model, so the pieces together are the whole mesh). A
  // placed copy in the piece needs its prototype meshed, inside the piece or not.
  const auto inPiece = [&](std::size_t f)
  {
    const auto at = [&](int k)
    {
      return static_cast<std::size_t>(
        faces.size() * static_cast<std::size_t>(k) / base.NumberOfPieces);
    };
    return f >= at(base.Piece) && f < at(base.Piece + 1);
  };
  std::vector<char> needed(faces.size(), 0);
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (inPiece(f))
      needed[protoOf[f] >= 0 ? static_cast<std::size_t>(protoOf[f]) : f] = 1;
  // Faces in batches, so that progress and abort are handled on the calling thread.
  std::vector<FaceResult> results(faces.size());
  const std::size_t batch = std::max<std::size_t>(1, faces.size() / 20);
  for (std::size_t b0 = 0; b0 < faces.size(); b0 += batch)
  {
    const std::size_t b1 = std::min(faces.size(), b0 + batch);
    RunParallel(parallel, b1 - b0, 1,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t f = b0 + b; f < b0 + e; ++f)
          if (faces[f].Ok && protoOf[f] < 0 && needed[f])
            faces[f].Ok = MeshFace(model, f, faces[f], edges, keyPositions, base, results[f]);
      });
    if (base.Progress && !base.Progress(0.05 + 0.85 * static_cast<double>(b1) / faces.size()))
    {
      report.Messages.Errors.push_back("aborted");
      return false;
    }
  }
  stage("mesh faces");
  if (base.ChordalDeviation)
  {
    RunParallel(parallel, faces.size(), 1,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t f = b; f < e; ++f)
          if (faces[f].Ok && protoOf[f] < 0 && needed[f])
            MeasureFaceDeviation(faces[f], results[f]);
      });
    stage("measure chordal deviation");
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (protoOf[f] >= 0 && inPiece(f))
    {
      const std::size_t p = static_cast<std::size_t>(protoOf[f]);
      faces[f].Ok = faces[p].Ok;
      if (faces[p].Ok)
        PlaceCopy(model, f, p, edges, keyPositions, results[p], results[f]);
    }
  // Faces of other pieces (prototypes meshed for a copy here included) give nothing here.
  std::size_t facesInPiece = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (inPiece(f))
    {
      ++facesInPiece;
      continue;
    }
    results[f] = FaceResult();
    faces[f].Messages = Diagnostics();
  }

  // Assembly, in face order.
  report.Faces.resize(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    FaceMeshReport& fr = report.Faces[f];
    fr.Id = model.Faces[f].Id;
    fr.Meshed = faces[f].Ok && inPiece(f);
    fr.NU = faces[f].NU;
    fr.NV = faces[f].NV;
    fr.Triangles = results[f].Triangles.size() / 3;
    fr.MaxDeviation = results[f].MaxDeviation;
    fr.UnsharedBoundaryPoints = results[f].UnsharedBoundaryPoints;
    fr.LostEdgePoints = results[f].LostEdgePoints;
    if (base.MinimumAngle && fr.Meshed)
    {
      Merge(report.Quality, results[f].Quality);
      report.QualityMeasured = true;
    }
    if (fr.LostEdgePoints > 0)
      report.Messages.Warnings.push_back(FaceLabel(model.Faces[f]) + ": its mesh lacks " +
        std::to_string(fr.LostEdgePoints) + " points of its edges (the mesh may crack there)");
    report.FacesMeshed += fr.Meshed ? 1 : 0;
    if (fr.UnsharedBoundaryPoints > 0)
      report.Messages.Warnings.push_back(FaceLabel(model.Faces[f]) + ": " +
        std::to_string(fr.UnsharedBoundaryPoints) +
        " points on its mesh boundary are not on its edges (the mesh may crack there)");
    for (const std::string& w : faces[f].Messages.Warnings)
      report.Messages.Warnings.push_back(FaceLabel(model.Faces[f]) + ": " + w);
    if (inPiece(f) && !faces[f].Ok && !faces[f].Messages.Errors.empty())
      report.Messages.Warnings.push_back(
        FaceLabel(model.Faces[f]) + " is not meshed: " + faces[f].Messages.Errors.front());
  }
  if (facesInPiece == 0)
  {
    // More pieces than faces: this one is empty.
    if (base.Progress)
      base.Progress(1.0);
    return true;
  }
  if (report.FacesMeshed == 0)
  {
    report.Messages.Errors.push_back("no face of the model could be meshed");
    return false;
  }

  const std::size_t nkeys = keyPositions.size();
  std::vector<std::int64_t> keyPoint(nkeys, -1); // global point of a key (first face's copy)
  std::vector<std::int64_t> sharedId;            // per global point: one id per location
  std::int64_t nextShared = static_cast<std::int64_t>(nkeys);
  std::size_t points = 0, triangles = 0;
  for (const FaceResult& r : results)
  {
    points += r.Keys.size();
    triangles += r.Triangles.size() / 3;
  }
  if (options.SharedPoints)
  {
    std::vector<char> used(nkeys, 0);
    for (const FaceResult& r : results)
      for (std::int64_t k : r.Keys)
        if (k >= 0)
          used[static_cast<std::size_t>(k)] = 1;
    std::int64_t next = 0;
    for (std::size_t k = 0; k < nkeys; ++k)
      if (used[k])
        keyPoint[k] = next++;
    points = static_cast<std::size_t>(next);
    for (const FaceResult& r : results)
      for (std::int64_t k : r.Keys)
        points += k < 0 ? 1 : 0;
  }
  mesh.Points.resize(3 * points);
  if (base.Normals)
    mesh.Normals.resize(3 * points);
  if (base.TextureCoordinates)
    mesh.TCoords.resize(2 * points);
  mesh.Triangles.resize(3 * triangles);
  mesh.TriangleFaces.resize(triangles);
  if (base.ChordalDeviation)
    mesh.ChordalDeviation.resize(triangles);
  sharedId.resize(points);
  std::int64_t nextPoint =
    options.SharedPoints ? *std::max_element(keyPoint.begin(), keyPoint.end()) + 1 : 0;
  if (nextPoint < 0)
    nextPoint = 0;
  std::vector<char> written(options.SharedPoints ? static_cast<std::size_t>(nextPoint) : 0, 0);
  std::size_t tri = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const FaceResult& r = results[f];
    std::vector<std::int64_t> global(r.Keys.size());
    for (std::size_t p = 0; p < r.Keys.size(); ++p)
    {
      const std::int64_t key = r.Keys[p];
      std::int64_t g;
      bool write = true;
      if (options.SharedPoints && key >= 0)
      {
        g = keyPoint[static_cast<std::size_t>(key)];
        write = !written[static_cast<std::size_t>(g)];
        written[static_cast<std::size_t>(g)] = 1;
      }
      else
      {
        g = nextPoint++;
        if (key >= 0 && keyPoint[static_cast<std::size_t>(key)] < 0)
          keyPoint[static_cast<std::size_t>(key)] = g;
      }
      global[p] = g;
      const std::size_t gi = static_cast<std::size_t>(g);
      sharedId[gi] = key >= 0 ? key : nextShared++;
      if (!write)
        continue;
      std::copy_n(r.Points.begin() + static_cast<std::ptrdiff_t>(3 * p), 3,
        mesh.Points.begin() + static_cast<std::ptrdiff_t>(3 * gi));
      if (base.Normals)
        std::copy_n(r.Normals.begin() + static_cast<std::ptrdiff_t>(3 * p), 3,
          mesh.Normals.begin() + static_cast<std::ptrdiff_t>(3 * gi));
      if (base.TextureCoordinates)
        std::copy_n(r.TCoords.begin() + static_cast<std::ptrdiff_t>(2 * p), 2,
          mesh.TCoords.begin() + static_cast<std::ptrdiff_t>(2 * gi));
    }
    for (std::size_t t = 0; t < r.Triangles.size() / 3; ++t, ++tri)
    {
      for (int c = 0; c < 3; ++c)
        mesh.Triangles[3 * tri + c] = global[static_cast<std::size_t>(r.Triangles[3 * t + c])];
      mesh.TriangleFaces[tri] = static_cast<std::int32_t>(f);
      if (base.ChordalDeviation)
        mesh.ChordalDeviation[tri] = r.Deviation[t];
    }
  }
  DropFoldedPairs(mesh, sharedId, static_cast<std::int64_t>(nkeys), base.ChordalDeviation);
  CountOpenEdges(mesh, sharedId, report);

  if (base.ChordalDeviation)
  {
    report.DeviationMeasured = true;
    report.Deviation.Triangles = triangles;
    double sum = 0.0;
    for (std::size_t t = 0; t < triangles; ++t)
    {
      report.Deviation.Max = std::max(report.Deviation.Max, double(mesh.ChordalDeviation[t]));
      sum += mesh.ChordalDeviation[t];
    }
    report.Deviation.Mean = triangles ? sum / triangles : 0.0;
  }
  for (std::size_t t = 0; t < triangles; ++t)
    for (int c = 0; c < 3; ++c)
    {
      const double* a = &mesh.Points[3 * static_cast<std::size_t>(mesh.Triangles[3 * t + c])];
      const double* b =
        &mesh.Points[3 * static_cast<std::size_t>(mesh.Triangles[3 * t + (c + 1) % 3])];
      report.Deviation.MaxEdgeLength = std::max(report.Deviation.MaxEdgeLength, Distance3(a, b));
    }
  if (base.MinimumAngle)
  {
    mesh.MinimumAngle.resize(triangles);
    MeasureMinimumAngles(
      mesh.Points.data(), mesh.Triangles.data(), triangles, mesh.MinimumAngle.data());
  }

  if (options.FeatureEdges)
  {
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
      const EdgeState& es = edges[e];
      const ModelEdge& me = model.Edges[e];
      const bool seam = es.Uses.size() == 2 && es.Uses[0].Face == es.Uses[1].Face;
      if (me.Degenerated || seam || es.Samples.size() < 2)
        continue;
      std::vector<std::int64_t> line;
      for (std::size_t k = 0; k < es.Samples.size(); ++k)
      {
        const std::int64_t key = k == 0 ? me.StartVertex - 1
          : k + 1 == es.Samples.size()  ? me.EndVertex - 1
                                        : es.FirstKey + static_cast<std::int64_t>(k) - 1;
        const std::int64_t g = keyPoint[static_cast<std::size_t>(key)];
        if (g < 0)
        {
          line.clear();
          break;
        }
        line.push_back(g);
      }
      if (line.size() >= 2)
      {
        mesh.EdgeLines.push_back(std::move(line));
        mesh.EdgeLineIds.push_back(static_cast<int>(e) + 1);
      }
    }
  }
  stage("assemble");
  if (base.Progress)
    base.Progress(1.0);
  return true;
}

} // namespace lattice
