#include "LatticeDensity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace lattice
{

namespace
{

double Norm(const double x[3])
{
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

struct FirstDerivativeSample
{
  double Su2, Sv2, SuSv; // |S_u|^2, |S_v|^2, |S_u . S_v|
};

struct Sampled
{
  std::vector<FirstDerivativeSample> First;
  Surface::SecondDerivativeGrid Second; // guaranteed, or per sample cell with a margin
  bool Guaranteed = false;
  double MaxSu = 0.0;
  double MaxSv = 0.0;
  double JumpU = 0.0; // of S_u across creases at fixed u (Surface::DerivativeJumps)
  double JumpV = 0.0;
};

// Non-finite samples (singular points) count as unbounded.
double Finite(double x)
{
  return std::isfinite(x) ? x : std::numeric_limits<double>::infinity();
}

// What a flat triangle within the (widened) cell may stray across a crease.
double Kink(const Sampled& s, double hu, double hv, double snap)
{
  const double g = 1.0 + 2.0 * snap;
  return (s.JumpU == 0.0 ? 0.0 : s.JumpU * g * hu / 4.0) +
    (s.JumpV == 0.0 ? 0.0 : s.JumpV * g * hv / 4.0);
}

Sampled Sample(const Surface& surface, const Domain& d, int minimum)
{
  const int su = std::min(512, std::max(minimum, surface.SuggestedSamples(false)));
  const int sv = std::min(512, std::max(minimum, surface.SuggestedSamples(true)));
  Sampled s;
  std::vector<Surface::SecondDerivativeBound> atPoint;
  s.Guaranteed = surface.SecondDerivativeBounds(s.Second) && !s.Second.M.empty() &&
    s.Second.M.size() == (s.Second.U.size() - 1) * (s.Second.V.size() - 1);
  if (!s.Guaranteed)
  {
    s.Second = Surface::SecondDerivativeGrid();
    atPoint.reserve(static_cast<std::size_t>((su + 1) * (sv + 1)));
  }
  surface.DerivativeJumps(s.JumpU, s.JumpV);
  s.JumpU = Finite(s.JumpU);
  s.JumpV = Finite(s.JumpV);
  s.Guaranteed = s.Guaranteed && s.JumpU == 0.0 && s.JumpV == 0.0;
  s.First.reserve(static_cast<std::size_t>((su + 1) * (sv + 1)));
  std::vector<double> us(static_cast<std::size_t>(su) + 1), vs(static_cast<std::size_t>(sv) + 1);
  for (int i = 0; i <= su; ++i)
    us[static_cast<std::size_t>(i)] = i == su ? d.u1 : d.u0 + (d.u1 - d.u0) * i / su;
  for (int j = 0; j <= sv; ++j)
    vs[static_cast<std::size_t>(j)] = j == sv ? d.v1 : d.v0 + (d.v1 - d.v0) * j / sv;
  for (int j = 0; j <= sv; ++j)
  {
    const double v = vs[static_cast<std::size_t>(j)];
    for (int i = 0; i <= su; ++i)
    {
      const double u = us[static_cast<std::size_t>(i)];
      double p[3], du[3], dv[3];
      SurfaceDerivatives(surface, d, u, v, p, du, dv);
      const FirstDerivativeSample f{ Finite(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]),
        Finite(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]),
        Finite(std::abs(du[0] * dv[0] + du[1] * dv[1] + du[2] * dv[2])) };
      s.First.push_back(f);
      s.MaxSu = std::max(s.MaxSu, std::sqrt(f.Su2));
      s.MaxSv = std::max(s.MaxSv, std::sqrt(f.Sv2));
      if (!s.Guaranteed)
      {
        double duu[3], duv[3], dvv[3];
        SurfaceSecondDerivatives(surface, d, u, v, duu, duv, dvv);
        atPoint.push_back({ Finite(Norm(duu)), Finite(Norm(duv)), Finite(Norm(dvv)) });
      }
    }
  }
  if (!s.Guaranteed)
  {
    // Each sample cell bounded by its corners' maxima, with a margin for what lies between.
    const double margin = 1.1;
    s.Second.U = us;
    s.Second.V = vs;
    for (int j = 0; j < sv; ++j)
      for (int i = 0; i < su; ++i)
      {
        Surface::SecondDerivativeBound b{ 0.0, 0.0, 0.0 };
        for (int c = 0; c < 4; ++c)
        {
          const auto& q = atPoint[static_cast<std::size_t>((j + c / 2) * (su + 1) + i + c % 2)];
          b.Muu = std::max(b.Muu, margin * q.Muu);
          b.Muv = std::max(b.Muv, margin * q.Muv);
          b.Mvv = std::max(b.Mvv, margin * q.Mvv);
        }
        s.Second.M.push_back(b);
      }
  }
  return s;
}

// y[i] = max of x over the window of cells within `reach` of cell i ([b[i], b[i+1]] the
// breakpoints): the cells that a lattice cell of that size touching cell i may also touch.
void SlidingMax(
  const std::vector<double>& b, double reach, const double* x, std::size_t stride, double* y)
{
  const std::size_t n = b.size() - 1;
  std::vector<std::size_t> window; // a deque of indices with decreasing values
  std::size_t head = 0, next = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    while (next < n && b[next] < b[i + 1] + reach)
    {
      while (window.size() > head && x[window.back() * stride] <= x[next * stride])
        window.pop_back();
      window.push_back(next++);
      head = std::min(head, window.size() - 1);
    }
    while (first < n && b[first + 1] <= b[i] - reach)
      ++first;
    while (head < window.size() && window[head] < first)
      ++head;
    y[i * stride] = head < window.size() ? x[window[head] * stride] : x[i * stride];
  }
}

// Deviation bound / hv^2 for cells of aspect rho = hu / hv and height hv: the largest over the
// grid cells of (Muu hu^2 + 2 Muv hu hv + Mvv hv^2) / 8, each M the maximum over the grid cells
// that a triangle touching that one may also reach (it lies in a lattice cell, or f past it),
// the cross term split evenly between the u and v parts, and the part along which a snapped
// node reaches past the cell widened by (1 + 2 f)^2.
double DeviationPerHv2(const Sampled& s, double rho, double hv, double snap)
{
  const auto& g = s.Second;
  const std::size_t nu = g.U.size() - 1, nv = g.V.size() - 1;
  const double reachU = (1.0 + snap) * rho * hv, reachV = (1.0 + snap) * hv;
  std::vector<double> m(3 * nu * nv), tmp(3 * nu * nv);
  for (std::size_t k = 0; k < nu * nv; ++k)
  {
    m[3 * k] = g.M[k].Muu;
    m[3 * k + 1] = g.M[k].Muv;
    m[3 * k + 2] = g.M[k].Mvv;
  }
  for (std::size_t j = 0; j < nv; ++j)
    for (int c = 0; c < 3; ++c)
      SlidingMax(g.U, reachU, &m[3 * j * nu + c], 3, &tmp[3 * j * nu + c]);
  for (std::size_t i = 0; i < nu; ++i)
    for (int c = 0; c < 3; ++c)
      SlidingMax(g.V, reachV, &tmp[3 * i + c], 3 * nu, &m[3 * i + c]);
  const double g2 = (1.0 + 2.0 * snap) * (1.0 + 2.0 * snap);
  double worst = 0.0;
  for (std::size_t k = 0; k < nu * nv; ++k)
    worst = std::max(worst, FlatCellDeviation(m[3 * k], m[3 * k + 1], m[3 * k + 2], rho, 1.0, g2));
  return worst;
}

// The deviation bound of the nu x nv lattice over `d`, cell by cell: each lattice cell, grown
// by the snap reach, takes the maxima over the grid pieces it overlaps. Tighter than
// DeviationPerHv2 (which allows for every position of a cell), so it can only coarsen.
double LatticeBound(const Sampled& s, const Domain& d, int nu, int nv, double snap)
{
  const auto& g = s.Second;
  if (static_cast<double>(nu) * nv > 4e6)
  {
    // Cell by cell costs too much here: the bound for any cell position.
    const double hvk = (d.v1 - d.v0) / nv, huk = (d.u1 - d.u0) / nu;
    return DeviationPerHv2(s, huk / hvk, hvk, snap) * hvk * hvk + Kink(s, huk, hvk, snap);
  }
  const std::size_t pu = g.U.size() - 1, pv = g.V.size() - 1;
  const double hu = (d.u1 - d.u0) / nu, hv = (d.v1 - d.v0) / nv;
  auto range = [](const std::vector<double>& b, double x0, double x1)
  {
    // Pieces k with b[k] < x1 and b[k + 1] > x0.
    const std::size_t n = b.size() - 1;
    std::size_t lo = static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), x0) - b.begin());
    lo = lo > 0 ? lo - 1 : 0;
    std::size_t hi = static_cast<std::size_t>(std::lower_bound(b.begin(), b.end(), x1) - b.begin());
    hi = std::min(n, std::max(hi, lo + 1));
    return std::make_pair(std::min(lo, n - 1), hi);
  };
  // Maxima over each lattice column's pieces, per piece row; then over each lattice row's.
  std::vector<double> columns(3 * pv * static_cast<std::size_t>(nu));
  for (int i = 0; i < nu; ++i)
  {
    const double x0 = d.u0 + i * hu;
    const auto r = range(g.U, x0 - snap * hu, x0 + (1.0 + snap) * hu);
    for (std::size_t l = 0; l < pv; ++l)
    {
      double m[3] = { 0.0, 0.0, 0.0 };
      for (std::size_t k = r.first; k < r.second; ++k)
      {
        const auto& b = g.M[l * pu + k];
        m[0] = std::max(m[0], b.Muu);
        m[1] = std::max(m[1], b.Muv);
        m[2] = std::max(m[2], b.Mvv);
      }
      std::copy(m, m + 3, &columns[3 * (l * static_cast<std::size_t>(nu) + i)]);
    }
  }
  const double g2 = (1.0 + 2.0 * snap) * (1.0 + 2.0 * snap);
  double worst = 0.0;
  for (int j = 0; j < nv; ++j)
  {
    const double y0 = d.v0 + j * hv;
    const auto r = range(g.V, y0 - snap * hv, y0 + (1.0 + snap) * hv);
    for (int i = 0; i < nu; ++i)
    {
      double m[3] = { 0.0, 0.0, 0.0 };
      for (std::size_t l = r.first; l < r.second; ++l)
        for (int c = 0; c < 3; ++c)
          m[c] = std::max(m[c], columns[3 * (l * static_cast<std::size_t>(nu) + i) + c]);
      worst = std::max(worst, FlatCellDeviation(m[0], m[1], m[2], hu, hv, g2));
    }
  }
  return worst + Kink(s, hu, hv, snap);
}

// A-posteriori bound for the untrimmed nu x nv lattice: per triangle, the largest distance
// |S(x) - L(x)| (L the flat triangle through S at the corners) on a barycentric grid of m
// subdivisions, plus 2 G r, where G bounds |S(x) - S(y)| / |x - y| (and so the slope of L) and r
// = half the sub-triangles' hypotenuse is the farthest any point is from a sample. m is chosen
// so that the remainder is 10 % of `tolerance`; +inf when that would take more than `budget`
// evaluations.
double SampledLatticeBound(const Surface& surface, const Domain& d, int nu, int nv, double G,
  double tolerance, double budget)
{
  const double hu = (d.u1 - d.u0) / nu, hv = (d.v1 - d.v0) / nv;
  const double diagonal = std::hypot(hu, hv);
  const double m = std::max(2.0, std::ceil(2.0 * G * 0.5 * diagonal / (0.1 * tolerance)));
  if (!(m * m * nu * nv <= budget))
    return 1e300;
  const int steps = static_cast<int>(m);
  // S on the whole sample grid: the lattice nodes are on it, so the corners come from it too.
  const int gu = nu * steps, gv = nv * steps;
  std::vector<double> S(3 * static_cast<std::size_t>(gu + 1) * static_cast<std::size_t>(gv + 1));
  // Positions only; rows through EvaluateRow where that is faster.
  std::vector<double> us(static_cast<std::size_t>(gu) + 1), du(3 * us.size()), dv(3 * us.size());
  for (int i = 0; i <= gu; ++i)
    us[static_cast<std::size_t>(i)] = d.u0 + (d.u1 - d.u0) * i / gu;
  for (int j = 0; j <= gv; ++j)
  {
    const double v = d.v0 + (d.v1 - d.v0) * j / gv;
    double* row = &S[3 * static_cast<std::size_t>(j) * (gu + 1)];
    if (surface.HasFastRows())
      surface.EvaluateRow(v, us, row, du.data(), dv.data());
    else
      for (int i = 0; i <= gu; ++i)
        surface.Evaluate(us[static_cast<std::size_t>(i)], v, row + 3 * i, du.data(), dv.data());
  }
  auto at = [&](int i, int j) { return &S[3 * (static_cast<std::size_t>(j) * (gu + 1) + i)]; };
  double worst = 0.0;
  for (int cj = 0; cj < nv; ++cj)
    for (int ci = 0; ci < nu; ++ci)
    {
      const int i0 = ci * steps, j0 = cj * steps;
      const double* bl = at(i0, j0);
      const double* br = at(i0 + steps, j0);
      const double* tl = at(i0, j0 + steps);
      const double* tr = at(i0 + steps, j0 + steps);
      // Sample (a, b) of the cell, 0 <= a, b <= steps: below the diagonal (a >= b) it lies in
      // triangle (bl, br, tr), above it in (bl, tr, tl); both contain the diagonal.
      for (int b = 0; b <= steps; ++b)
        for (int a = 0; a <= steps; ++a)
        {
          const double x = static_cast<double>(a) / steps, y = static_cast<double>(b) / steps;
          const double* s = at(i0 + a, j0 + b);
          double e2 = 0.0;
          for (int c = 0; c < 3; ++c)
          {
            const double flat = a >= b ? bl[c] + x * (br[c] - bl[c]) + y * (tr[c] - br[c])
                                       : bl[c] + y * (tl[c] - bl[c]) + x * (tr[c] - tl[c]);
            e2 += (flat - s[c]) * (flat - s[c]);
          }
          worst = std::max(worst, e2);
        }
    }
  return std::sqrt(worst) + 2.0 * G * 0.5 * diagonal / m;
}

// Longest triangle edge / hv: the cell diagonal's image (first order, either diagonal), a
// snapped node lengthening it by up to f, and a 5 % margin for the sampling.
double EdgePerHv(const Sampled& s, double rho, double snap)
{
  double worst = 0.0;
  for (const auto& f : s.First)
  {
    worst = std::max(worst, f.Su2 * rho * rho + 2.0 * f.SuSv * rho + f.Sv2);
  }
  return 1.05 * (1.0 + snap) * std::sqrt(worst);
}

// Cell aspect hu / hv for square cells in 3D where the surface is stretched most
// (MaxSu hu = MaxSv hv); the domain's own aspect where that tells nothing (a singular point).
double CellAspect(const Sampled& s, double width, double height)
{
  double rho = s.MaxSu > 0.0 && s.MaxSv > 0.0 ? s.MaxSv / s.MaxSu : width / height;
  if (!std::isfinite(rho) || !(rho > 0.0))
    rho = width / height;
  return rho;
}

// The largest cell height hv (aspect rho) meeting both limits, at most `height` (one row).
double LargestCellHeight(const Sampled& s, double rho, double height, const DensityRequest& request)
{
  double hv = height;
  if (request.MaximumEdgeLength > 0.0)
  {
    const double e = EdgePerHv(s, rho, request.NodeSnapFraction);
    if (e > 0.0)
      hv = std::min(hv, request.MaximumEdgeLength / e);
  }
  if (request.ChordalTolerance > 0.0)
  {
    // The bound c(hv) hv^2 grows with hv (c does, through the reach of a cell): the largest hv
    // within the tolerance, by bisection between the global bound (every M at its maximum
    // everywhere: always within) and hv itself.
    const double tol = request.ChordalTolerance;
    const double snap = request.NodeSnapFraction;
    auto bound = [&](double h)
    { return DeviationPerHv2(s, rho, h, snap) * h * h + Kink(s, rho * h, h, snap); };
    if (bound(hv) > tol)
    {
      // Within the tolerance for sure: every M at its maximum everywhere, c h^2 + k h <= tol.
      const double c = DeviationPerHv2(s, rho, 1e300, snap);
      const double kink = Kink(s, rho, 1.0, snap);
      double safe =
        c > 0.0 ? (std::sqrt(kink * kink + 4.0 * c * tol) - kink) / (2.0 * c) : tol / kink;
      if (!std::isfinite(safe))
        safe = 0.0;
      double lo = std::min(hv, safe), hi = hv;
      for (int k = 0; k < 40 && hi - lo > request.HeightPrecision * hi; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        (bound(mid) <= tol ? lo : hi) = mid;
      }
      hv = lo;
    }
  }
  return hv;
}

// The bound of an nu x nv lattice: cell by cell, and where that misses the tolerance on an
// untrimmed lattice, also a-posteriori (|S(x) - S(y)| <= G |x - y| and the flat triangles'
// slopes too, G from the sampled first derivatives with a 10 % margin). Remembered, since the
// coarsening search and the final report ask for the same lattices.
class LatticeBounds
{
public:
  LatticeBounds(
    const Surface& surface, const Domain& domain, const Sampled& s, const DensityRequest& request)
    : Surf(surface)
    , Dom(domain)
    , S(s)
    , Request(request)
    , Gradient(1.1 * std::hypot(s.MaxSu, s.MaxSv))
  {
  }
  double operator()(int nuCells, int nvCells)
  {
    const auto known = this->Known.find({ nuCells, nvCells });
    if (known != this->Known.end())
      return known->second;
    double b = LatticeBound(this->S, this->Dom, nuCells, nvCells, this->Request.NodeSnapFraction);
    if (this->Request.Untrimmed && this->Request.ChordalTolerance > 0.0 &&
      b > this->Request.ChordalTolerance)
      b = std::min(b,
        SampledLatticeBound(this->Surf, this->Dom, nuCells, nvCells, this->Gradient,
          this->Request.ChordalTolerance, 1e6));
    this->Known[{ nuCells, nvCells }] = b;
    return b;
  }

private:
  const Surface& Surf;
  const Domain& Dom;
  const Sampled& S;
  const DensityRequest& Request;
  const double Gradient;
  std::map<std::pair<int, int>, double> Known;
};

// Coarser lattices of the same aspect whose own bound still meets the tolerance (the bound of
// LargestCellHeight allows for any cell position; coarse lattices gain most): the coarsest,
// by bisection on the number of rows.
void Coarsen(const Sampled& s, const Domain& domain, const DensityRequest& request,
  LatticeBounds& bound, DensityChoice& choice)
{
  const double width = domain.u1 - domain.u0;
  const double height = domain.v1 - domain.v0;
  const int nu0 = choice.NU, nv0 = choice.NV;
  auto lattice = [nu0, nv0](int k)
  { return std::max(1, static_cast<int>(std::ceil(static_cast<double>(nu0) * k / nv0 - 1e-9))); };
  auto meets = [&](int k)
  {
    const int kuCells = lattice(k);
    const double hvk = height / k, huk = width / kuCells;
    if (request.MaximumEdgeLength > 0.0 &&
      EdgePerHv(s, huk / hvk, request.NodeSnapFraction) * hvk > request.MaximumEdgeLength)
      return false;
    return bound(kuCells, k) <= request.ChordalTolerance;
  };
  int lo = 0, hi = nv0; // hi meets it (the bound above is no tighter)
  while (hi - lo > 1)
  {
    const int mid = (lo + hi) / 2;
    (meets(mid) ? hi : lo) = mid;
  }
  choice.NV = hi;
  choice.NU = lattice(hi);
}

// The lattice with the fewest cells (DensityRequest::Shape::FewestCells) on a surface that
// one cell spans within the tolerance along a direction at least (planes, cylinders, cones,
// extrusions, gently curved patches). Every column count
// nu (each up to 64, then 3 % apart) takes the fewest rows nv that meet the limits with every
// bound at its face-wide maximum (cheap, so all of them can be tried); the pair with the fewest
// cells (then the squarest in 3D) is coarsened along each direction by the cell-by-cell bound.
// False when the surface is curved both ways, or no lattice within MaximumResolution meets
// the limits.
bool ChooseFewestCells(const Sampled& s, const Domain& d, const DensityRequest& request,
  LatticeBounds& bound, DensityChoice& choice)
{
  Surface::SecondDerivativeBound m{ 0.0, 0.0, 0.0 };
  for (const auto& b : s.Second.M)
    m = { std::max(m.Muu, b.Muu), std::max(m.Muv, b.Muv), std::max(m.Mvv, b.Mvv) };
  double su2 = 0.0, sv2 = 0.0, suv = 0.0;
  for (const auto& f : s.First)
  {
    su2 = std::max(su2, f.Su2);
    sv2 = std::max(sv2, f.Sv2);
    suv = std::max(suv, f.SuSv);
  }
  const double snap = request.NodeSnapFraction;
  const double g2 = (1.0 + 2.0 * snap) * (1.0 + 2.0 * snap);
  const double edgeMargin = 1.05 * (1.0 + snap);
  const double width = d.u1 - d.u0, height = d.v1 - d.v0;
  const int maxRes = std::max(1, request.MaximumResolution);
  auto chordal = [&](double hu, double hv)
  { return FlatCellDeviation(m.Muu, m.Muv, m.Mvv, hu, hv, g2) + Kink(s, hu, hv, snap); };
  // Surfaces curved both ways (neither direction within the tolerance as one cell) keep
  // square cells: the large thin triangles fewer cells give there can turn against the
  // surface (seen on B-spline faces near collapsed sides).
  if (request.ChordalTolerance > 0.0 && chordal(width, 1e-9 * height) > request.ChordalTolerance &&
    chordal(1e-9 * width, height) > request.ChordalTolerance)
    return false;
  auto meetsGlobal = [&](double hu, double hv)
  {
    if (request.MaximumEdgeLength > 0.0 &&
      edgeMargin * std::sqrt(su2 * hu * hu + 2.0 * suv * hu * hv + sv2 * hv * hv) >
        request.MaximumEdgeLength)
      return false;
    return request.ChordalTolerance <= 0.0 || chordal(hu, hv) <= request.ChordalTolerance;
  };
  double bestCells = std::numeric_limits<double>::infinity(), bestSkew = 0.0;
  int bestU = 0, bestV = 0;
  for (int nu = 1; nu <= maxRes; nu = nu < 64 ? nu + 1 : static_cast<int>(std::ceil(nu * 1.03)))
  {
    const double hu = width / nu;
    if (!meetsGlobal(hu, height / maxRes))
      continue;
    int lo = 0, hi = maxRes; // hi meets the limits, lo does not (or is 0)
    while (hi - lo > 1)
    {
      const int mid = lo + (hi - lo) / 2;
      (meetsGlobal(hu, height / mid) ? hi : lo) = mid;
    }
    const double cells = static_cast<double>(nu) * hi;
    const double skew = std::abs(std::log(
      std::max(1e-300, std::sqrt(su2) * hu) / std::max(1e-300, std::sqrt(sv2) * height / hi)));

    if (cells < bestCells || (cells == bestCells && skew < bestSkew))
    {
      bestCells = cells;
      bestSkew = skew;
      bestU = nu;
      bestV = hi;
    }
    if (hi == 1)
      break; // more columns cannot mean fewer cells
  }
  if (bestU == 0)
    return false;
  choice.NU = bestU;
  choice.NV = bestV;
  if (request.ChordalTolerance > 0.0 && bestCells <= 4e6)
  {
    auto meets = [&](int nuCells, int nvCells)
    {
      const double hu = width / nuCells, hv = height / nvCells;
      if (request.MaximumEdgeLength > 0.0 &&
        EdgePerHv(s, hu / hv, snap) * hv > request.MaximumEdgeLength)
        return false;
      return bound(nuCells, nvCells) <= request.ChordalTolerance;
    };
    for (int axis = 0; axis < 2; ++axis)
    {
      int& n = axis == 0 ? choice.NV : choice.NU;
      int lo = 0, hi = n;
      while (hi - lo > 1)
      {
        const int mid = lo + (hi - lo) / 2;
        (axis == 0 ? meets(choice.NU, mid) : meets(mid, choice.NV)) ? hi = mid : lo = mid;
      }
      n = hi;
    }
  }
  choice.CellAspect = (width / choice.NU) / (height / choice.NV);
  return true;
}

// ChooseDensity with the second-derivative bounds of `s`.
DensityChoice ChooseWith(
  const Surface& surface, const Domain& domain, const DensityRequest& request, const Sampled& s)
{
  DensityChoice choice;
  const double width = domain.u1 - domain.u0;
  const double height = domain.v1 - domain.v0;
  choice.Guaranteed = s.Guaranteed;
  const double rho = CellAspect(s, width, height);
  choice.CellAspect = rho;
  const double hv = LargestCellHeight(s, rho, height, request);
  const double maxRes = static_cast<double>(std::max(1, request.MaximumResolution));
  const double nv = std::ceil(height / hv * (1.0 - 1e-12));
  const double nu = std::ceil(width / (rho * hv) * (1.0 - 1e-12));
  choice.Capped = nv > maxRes || nu > maxRes;
  choice.NV = static_cast<int>(std::max(1.0, std::min(nv, maxRes)));
  choice.NU = static_cast<int>(std::max(1.0, std::min(nu, maxRes)));
  LatticeBounds bound(surface, domain, s, request);
  const double cells = static_cast<double>(choice.NU) * choice.NV;
  if (request.ChordalTolerance > 0.0 && !choice.Capped && cells <= 4e6 && choice.NV > 1)
  {
    Coarsen(s, domain, request, bound, choice);
  }
  DensityChoice fewest = choice;
  if (request.CellShape == DensityRequest::Shape::FewestCells &&
    (request.ChordalTolerance > 0.0 || request.MaximumEdgeLength > 0.0) &&
    ChooseFewestCells(s, domain, request, bound, fewest) &&
    (choice.Capped ||
      static_cast<double>(fewest.NU) * fewest.NV < static_cast<double>(choice.NU) * choice.NV))
  {
    fewest.Capped = false;
    choice = fewest;
  }
  const double hvChosen = height / choice.NV;
  choice.DeviationBound = bound(choice.NU, choice.NV);
  choice.EdgeLengthBound =
    EdgePerHv(s, (width / choice.NU) / hvChosen, request.NodeSnapFraction) * hvChosen;
  return choice;
}

// The lattice for `request` (ChooseDensity without SnapWithinSlack) from the samples s.
DensityChoice ChooseSampled(
  const Surface& surface, const Domain& domain, const DensityRequest& request, const Sampled& s)
{
  DensityChoice choice = ChooseWith(surface, domain, request, s);
  choice.NodeSnapFraction = request.NodeSnapFraction;
  Sampled guess = s;
  if (!request.DistanceToSurface || !(request.ChordalTolerance > 0.0) ||
    !surface.DistanceBounds(0.0, 0.0, guess.Second))
    return choice;
  // The distance bounds hold for cells up to a size, and grow with it: from the lattice their
  // second-order part alone gives (no coarser can do), for each row count the fewest columns
  // whose bound for their own cell size meets the tolerance; the fewest cells of those.
  const DensityChoice first = ChooseWith(surface, domain, request, guess);
  const double width = domain.u1 - domain.u0, height = domain.v1 - domain.v0;
  const double snap = request.NodeSnapFraction, grow = 1.0 + 2.0 * snap;
  const int maxRes = std::max(1, request.MaximumResolution);
  Sampled at = s;
  auto meets = [&](int nu, int nv)
  {
    const double hu = width / nu, hv = height / nv;
    if (request.MaximumEdgeLength > 0.0 &&
      EdgePerHv(s, hu / hv, snap) * hv > request.MaximumEdgeLength)
      return false;
    return surface.DistanceBounds(grow * hu, grow * hv, at.Second) &&
      LatticeBound(at, domain, nu, nv, snap) <= request.ChordalTolerance;
  };
  double best = static_cast<double>(choice.NU) * choice.NV;
  int bestU = 0, bestV = 0;
  for (int nv = first.NV; nv <= maxRes;
       nv = nv < 64 ? nv + 1 : static_cast<int>(std::ceil(nv * 1.03)))
  {
    if (static_cast<double>(nv) * first.NU >= best)
      break;
    // Columns by doubling from the guess while they can still mean fewer cells, then by
    // bisection: each test costs a bound over every cell.
    int lo = first.NU - 1, hi = first.NU; // hi meets the tolerance, lo does not (or is below)
    bool found = false;
    while (static_cast<double>(hi) * nv < best && !(found = meets(hi, nv)) && hi < maxRes)
    {
      lo = hi;
      hi = std::min(maxRes, 2 * hi);
    }
    if (!found)
      continue;
    while (hi - lo > 1)
    {
      const int mid = lo + (hi - lo) / 2;
      (meets(mid, nv) ? hi : lo) = mid;
    }
    if (static_cast<double>(hi) * nv < best)
    {
      best = static_cast<double>(hi) * nv;
      bestU = hi;
      bestV = nv;
    }
  }
  if (bestU == 0)
    return choice;
  surface.DistanceBounds(grow * width / bestU, grow * height / bestV, at.Second);
  choice.NU = bestU;
  choice.NV = bestV;
  choice.Capped = false;
  choice.CellAspect = (width / bestU) / (height / bestV);
  choice.DeviationBound = LatticeBound(at, domain, bestU, bestV, snap);
  choice.EdgeLengthBound = EdgePerHv(s, choice.CellAspect, snap) * height / bestV;
  return choice;
}

// Bounds on the deviation and the edge length of lattice nu x nv for request (its snap
// fraction included): the smaller of the same-(u,v) and, where asked and known, the
// distance-to-surface bound (a distance to the surface is never more than to the point at the
// same (u,v)).
std::pair<double, double> BoundsAt(const Surface& surface, const Domain& domain,
  const DensityRequest& request, const Sampled& s, int nu, int nv)
{
  const double hu = (domain.u1 - domain.u0) / nu, hv = (domain.v1 - domain.v0) / nv;
  const double snap = request.NodeSnapFraction, grow = 1.0 + 2.0 * snap;
  LatticeBounds same(surface, domain, s, request);
  double deviation = same(nu, nv);
  Sampled at = s;
  if (request.DistanceToSurface && surface.DistanceBounds(grow * hu, grow * hv, at.Second))
    deviation = std::min(deviation, LatticeBound(at, domain, nu, nv, snap));
  return { deviation, EdgePerHv(s, hu / hv, snap) * hv };
}

} // namespace

DensityChoice ChooseDensity(
  const Surface& surface, const Domain& domain, const DensityRequest& request)
{
  const Sampled s = Sample(surface, domain, std::max(4, request.MinimumSamples));
  if (!request.SnapWithinSlack || !(request.NodeSnapFraction > 0.0) ||
    !(request.ChordalTolerance > 0.0 || request.MaximumEdgeLength > 0.0))
    return ChooseSampled(surface, domain, request, s);
  // The lattice as if nodes never moved; then as much of the snap fraction as its slack
  // under the limits allows (the bounds grow at most as (1 + 2 f)^2 and 1 + f), halved until
  // the bounds with it hold (a snapped node's cell may reach where the surface bends more).
  DensityRequest unsnapped = request;
  unsnapped.NodeSnapFraction = 0.0;
  DensityChoice choice = ChooseSampled(surface, domain, unsnapped, s);
  double f = choice.Capped ? 0.0 : request.NodeSnapFraction;
  const double tol = request.ChordalTolerance, maxLength = request.MaximumEdgeLength;
  if (tol > 0.0 && choice.DeviationBound > 0.0)
    f = std::min(f, 0.5 * (std::sqrt(tol / choice.DeviationBound) - 1.0));
  if (maxLength > 0.0 && choice.EdgeLengthBound > 0.0)
    f = std::min(f, maxLength / choice.EdgeLengthBound - 1.0);
  for (; f >= 1e-3; f *= 0.5)
  {
    DensityRequest snapped = request;
    snapped.NodeSnapFraction = f;
    const auto bounds = BoundsAt(surface, domain, snapped, s, choice.NU, choice.NV);
    if ((tol > 0.0 && bounds.first > tol) || (maxLength > 0.0 && bounds.second > maxLength))
      continue;
    choice.NodeSnapFraction = f;
    choice.DeviationBound = bounds.first;
    choice.EdgeLengthBound = bounds.second;
    return choice;
  }
  choice.NodeSnapFraction = 0.0;
  return choice;
}

} // namespace lattice
