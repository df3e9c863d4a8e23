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

// For surfaces that cannot bound their distance themselves (NURBS): the normal parts of the
// second derivatives per block of a grid of nodes over the domain (twice the same-(u,v)
// grid's pieces per direction, 16 to 64) with a 10 % margin, each block's same-(u,v) bound,
// how fast the normal turns and the smallest stretch of the parametrisation (the same
// margin). Not guaranteed (sampled),
// as the same-(u,v) bounds of surfaces without control nets are not.
struct NormalFacts
{
  bool Usable = false;
  Surface::SecondDerivativeGrid Blocks;             // the node cells; M: the normal parts
  std::vector<Surface::SecondDerivativeBound> Full; // per block: the same-(u,v) bound
  double TurnU = 0.0, TurnV = 0.0;                  // |n_u|, |n_v|
  double Sigma = 0.0;                               // smallest singular value of [S_u S_v]
};

NormalFacts SampleNormalFacts(
  const Surface& surface, const Domain& d, const Surface::SecondDerivativeGrid& grid)
{
  NormalFacts f;
  const std::size_t pu = grid.U.size() - 1, pv = grid.V.size() - 1;
  f.Sigma = std::numeric_limits<double>::infinity();
  const double margin = 1.1;
  // Nodes over the domain: twice the pieces that meet it per direction, 16 to 64.
  auto meeting = [](const std::vector<double>& b, double x0, double x1)
  {
    int n = 0;
    for (std::size_t k = 0; k + 1 < b.size(); ++k)
      n += b[k + 1] >= x0 && b[k] <= x1 ? 1 : 0;
    return n;
  };
  const int nu = std::clamp(2 * meeting(grid.U, d.u0, d.u1), 16, 64);
  const int nv = std::clamp(2 * meeting(grid.V, d.v0, d.v1), 16, 64);
  auto cross = [](const double x[3], const double y[3], double out[3])
  {
    out[0] = x[1] * y[2] - x[2] * y[1];
    out[1] = x[2] * y[0] - x[0] * y[2];
    out[2] = x[0] * y[1] - x[1] * y[0];
  };
  auto dot = [](const double x[3], const double y[3])
  { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  f.Blocks.U.resize(static_cast<std::size_t>(nu) + 1);
  f.Blocks.V.resize(static_cast<std::size_t>(nv) + 1);
  for (int i = 0; i <= nu; ++i)
    f.Blocks.U[static_cast<std::size_t>(i)] = i == nu ? d.u1 : d.u0 + (d.u1 - d.u0) * i / nu;
  for (int j = 0; j <= nv; ++j)
    f.Blocks.V[static_cast<std::size_t>(j)] = j == nv ? d.v1 : d.v0 + (d.v1 - d.v0) * j / nv;
  std::vector<Surface::SecondDerivativeBound> node(static_cast<std::size_t>((nu + 1) * (nv + 1)));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
    {
      const double u = f.Blocks.U[static_cast<std::size_t>(i)];
      const double v = f.Blocks.V[static_cast<std::size_t>(j)];
      double p[3], su[3], sv[3], suu[3], suv[3], svv[3];
      SurfaceDerivatives(surface, d, u, v, p, su, sv);
      SurfaceSecondDerivatives(surface, d, u, v, suu, suv, svv);
      double w[3];
      cross(su, sv, w);
      const double lw = Norm(w);
      if (!(lw > 1e-12 * Norm(su) * Norm(sv)) || !std::isfinite(lw))
        return f; // a pole or an apex: no bound from these facts
      const double n[3] = { w[0] / lw, w[1] / lw, w[2] / lw };
      node[static_cast<std::size_t>(j * (nu + 1) + i)] = { std::abs(dot(n, suu)),
        std::abs(dot(n, suv)), std::abs(dot(n, svv)) };
      // n_u = (w_u - (n . w_u) n) / |w|, w_u = S_uu x S_v + S_u x S_uv (and so for v).
      for (int dir = 0; dir < 2; ++dir)
      {
        double x[3], y[3], wd[3];
        cross(dir == 0 ? suu : suv, sv, x);
        cross(su, dir == 0 ? suv : svv, y);
        for (int c = 0; c < 3; ++c)
          wd[c] = x[c] + y[c];
        const double along = dot(n, wd);
        for (int c = 0; c < 3; ++c)
          wd[c] -= along * n[c];
        double& turn = dir == 0 ? f.TurnU : f.TurnV;
        turn = std::max(turn, margin * Norm(wd) / lw);
      }
      const double e = dot(su, su), g = dot(sv, sv), fm = dot(su, sv);
      const double lambda = 0.5 * (e + g) - std::sqrt(0.25 * (e - g) * (e - g) + fm * fm);
      f.Sigma = std::min(f.Sigma, std::sqrt(std::max(0.0, lambda)) / margin);
    }
  // Each block (node cell): the largest normal parts at its corners, with the margin, and the
  // largest same-(u,v) bound of the grid's pieces it meets.
  const std::size_t blocks = static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv);
  f.Blocks.M.assign(blocks, { 0.0, 0.0, 0.0 });
  f.Full.assign(blocks, { 0.0, 0.0, 0.0 });
  for (int b = 0; b < nv; ++b)
    for (int a = 0; a < nu; ++a)
    {
      auto& q = f.Blocks.M[static_cast<std::size_t>(b * nu + a)];
      for (int c = 0; c < 4; ++c)
      {
        const auto& x = node[static_cast<std::size_t>((b + c / 2) * (nu + 1) + a + c % 2)];
        q.Muu = std::max(q.Muu, margin * x.Muu);
        q.Muv = std::max(q.Muv, margin * x.Muv);
        q.Mvv = std::max(q.Mvv, margin * x.Mvv);
      }
    }
  auto blockRange = [](const std::vector<double>& lines, double x0, double x1)
  {
    const int n = static_cast<int>(lines.size()) - 1;
    int lo = static_cast<int>(std::upper_bound(lines.begin(), lines.end(), x0) - lines.begin()) - 1;
    int hi = static_cast<int>(std::lower_bound(lines.begin(), lines.end(), x1) - lines.begin());
    lo = std::clamp(lo, 0, n - 1);
    return std::make_pair(lo, std::clamp(hi, lo + 1, n));
  };
  for (std::size_t j = 0; j < pv; ++j)
    for (std::size_t i = 0; i < pu; ++i)
    {
      const double u0 = std::max(d.u0, grid.U[i]), u1 = std::min(d.u1, grid.U[i + 1]);
      const double v0 = std::max(d.v0, grid.V[j]), v1 = std::min(d.v1, grid.V[j + 1]);
      if (!(u1 >= u0 && v1 >= v0))
        continue;
      const auto& m = grid.M[j * pu + i];
      const auto ru = blockRange(f.Blocks.U, u0, u1);
      const auto rv = blockRange(f.Blocks.V, v0, v1);
      for (int b = rv.first; b < rv.second; ++b)
        for (int a = ru.first; a < ru.second; ++a)
        {
          auto& x = f.Full[static_cast<std::size_t>(b * nu + a)];
          x.Muu = std::max(x.Muu, m.Muu);
          x.Muv = std::max(x.Muv, m.Muv);
          x.Mvv = std::max(x.Mvv, m.Mvv);
        }
    }
  f.Usable =
    f.Sigma > 0.0 && std::isfinite(f.Sigma) && std::isfinite(f.TurnU) && std::isfinite(f.TurnV);
  return f;
}

// Distance bounds from NormalFacts for cells up to hu x hv (Surface::DistanceBounds' meaning):
// the flat point F = S(x) + E, |E| <= Form(full). Its normal part n(x) . E is within the
// normal parts of the second derivatives plus how far the normal turns within the cell times
// their whole size. Within |E_t| of S(x) the surface is a graph over its tangent plane there
// (the normal turns by less than a right angle: turn |E_t| / sigma < 1/2) whose height is at
// most kappa |E_t|^2, kappa <= (Nuu + Nuv + Nvv) / sigma^2 its largest normal curvature. Where
// that does not hold, or is no smaller than the same-(u,v) bound, that bound.
void SampledDistanceBounds(
  const NormalFacts& f, double hu, double hv, Surface::SecondDerivativeGrid& out)
{
  out.U = f.Blocks.U;
  out.V = f.Blocks.V;
  out.M = f.Full;
  if (!f.Usable)
    return;
  const double turn = f.TurnU * hu + f.TurnV * hv;
  double largest = 0.0, normal = 0.0;
  for (std::size_t k = 0; k < f.Full.size(); ++k)
  {
    const auto& m = f.Full[k];
    const auto& q = f.Blocks.M[k];
    largest = std::max(largest, FlatCellDeviation(m.Muu, m.Muv, m.Mvv, hu, hv));
    normal = std::max(normal, q.Muu + q.Muv + q.Mvv);
  }
  const double kappa = normal / (f.Sigma * f.Sigma);
  if (!((f.TurnU + f.TurnV) * largest / f.Sigma < 0.5 && kappa * largest < 0.5))
    return;
  // kappa |E_t|^2 as a multiple of each block's own bound: a cell within one block has |E| at
  // most that block's Form, a cell across blocks the largest of theirs.
  const double graph = largest > 0.0 ? kappa * largest : 0.0;
  for (std::size_t k = 0; k < f.Full.size(); ++k)
  {
    const auto& m = f.Full[k];
    const auto& q = f.Blocks.M[k];
    const Surface::SecondDerivativeBound b{ q.Muu + (turn + graph) * m.Muu,
      q.Muv + (turn + graph) * m.Muv, q.Mvv + (turn + graph) * m.Mvv };
    if ((hu > 0.0 || hv > 0.0) &&
      !(FlatCellDeviation(b.Muu, b.Muv, b.Mvv, hu, hv) <
        FlatCellDeviation(m.Muu, m.Muv, m.Mvv, hu, hv)))
      continue;
    out.M[k] = b;
  }
}

// Surface::DistanceBounds where the surface gives them, else SampledDistanceBounds (its
// normal facts sampled once, on first use).
class DistanceSource
{
public:
  DistanceSource(const Surface& surface, const Domain& domain, const Sampled& s)
    : Surf(surface)
    , Dom(domain)
    , S(s)
  {
    Surface::SecondDerivativeGrid probe;
    this->Own = surface.DistanceBounds(0.0, 0.0, probe);
  }
  /// Whether the surface gives its own (closed-form) bounds.
  bool Closed() const { return this->Own; }
  bool operator()(double hu, double hv, Surface::SecondDerivativeGrid& out)
  {
    if (this->Own)
      return this->Surf.DistanceBounds(hu, hv, out);
    if (this->S.Second.M.empty())
      return false;
    if (!this->HaveFacts)
    {
      this->Facts = SampleNormalFacts(this->Surf, this->Dom, this->S.Second);
      this->HaveFacts = true;
    }
    if (!this->Facts.Usable)
      return false;
    SampledDistanceBounds(this->Facts, hu, hv, out);
    return true;
  }

private:
  const Surface& Surf;
  const Domain& Dom;
  const Sampled& S;
  bool Own = false;
  bool HaveFacts = false;
  NormalFacts Facts;
};

// The lattice for `request` (ChooseDensity without SnapWithinSlack) from the samples s.
DensityChoice ChooseSampled(const Surface& surface, const Domain& domain,
  const DensityRequest& request, const Sampled& s, DistanceSource& distance)
{
  DensityChoice choice = ChooseWith(surface, domain, request, s);
  choice.NodeSnapFraction = request.NodeSnapFraction;
  Sampled guess = s;
  if (!request.DistanceToSurface || !(request.ChordalTolerance > 0.0) ||
    !distance(0.0, 0.0, guess.Second))
    return choice;
  // The distance bounds hold for cells up to a size, and grow with it: from the lattice their
  // second-order part alone gives (no coarser can do), for each row count the fewest columns
  // whose bound for their own cell size meets the tolerance; the fewest cells of those.
  // (Sampled bounds come on fine grids, where that lattice costs more than the search: from
  // one cell there.)
  DensityChoice first;
  if (distance.Closed())
    first = ChooseWith(surface, domain, request, guess);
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
    return distance(grow * hu, grow * hv, at.Second) &&
      LatticeBound(at, domain, nu, nv, snap) <= request.ChordalTolerance;
  };
  double best = static_cast<double>(choice.NU) * choice.NV;
  int bestU = 0, bestV = 0;
  // The fewest columns for each row count fall as rows are added: for the first row count
  // they are found by doubling from the guess, then bisection; for each further one the count
  // so far is tested, then lower by galloping and bisection (each test costs a bound over
  // every cell).
  int columns = 0; // the fewest for the rows so far (0: none found yet)
  for (int nv = first.NV; nv <= maxRes;
       nv = nv < 64 ? nv + 1 : static_cast<int>(std::ceil(nv * 1.03)))
  {
    if (static_cast<double>(nv) * first.NU >= best)
      break;
    int lo = first.NU - 1, hi = first.NU; // hi meets the tolerance, lo does not (or is below)
    bool found = false;
    if (columns > 0 && meets(columns, nv))
    {
      hi = columns;
      found = true;
      for (int step = 1; hi - step > lo; step *= 2)
      {
        if (!meets(hi - step, nv))
        {
          lo = hi - step;
          break;
        }
        hi -= step;
      }
    }
    else
    {
      if (columns > 0) // the bound is not quite monotone in the cell size: upwards from there
      {
        lo = columns;
        hi = std::min(maxRes, 2 * columns);
      }
      while (static_cast<double>(hi) * nv < best && !(found = meets(hi, nv)) && hi < maxRes)
      {
        lo = hi;
        hi = std::min(maxRes, 2 * hi);
      }
    }
    if (!found)
      continue;
    while (hi - lo > 1)
    {
      const int mid = lo + (hi - lo) / 2;
      (meets(mid, nv) ? hi : lo) = mid;
    }
    columns = hi;
    if (static_cast<double>(hi) * nv < best)
    {
      best = static_cast<double>(hi) * nv;
      bestU = hi;
      bestV = nv;
    }
    // No fewer columns than the guess's: more rows would only add cells.
    if (hi <= first.NU)
      break;
  }
  if (bestU == 0)
    return choice;
  distance(grow * width / bestU, grow * height / bestV, at.Second);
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
  const DensityRequest& request, const Sampled& s, DistanceSource& distance, int nu, int nv)
{
  const double hu = (domain.u1 - domain.u0) / nu, hv = (domain.v1 - domain.v0) / nv;
  const double snap = request.NodeSnapFraction, grow = 1.0 + 2.0 * snap;
  LatticeBounds same(surface, domain, s, request);
  double deviation = same(nu, nv);
  Sampled at = s;
  if (request.DistanceToSurface && distance(grow * hu, grow * hv, at.Second))
    deviation = std::min(deviation, LatticeBound(at, domain, nu, nv, snap));
  return { deviation, EdgePerHv(s, hu / hv, snap) * hv };
}

} // namespace

DensityChoice ChooseDensity(
  const Surface& surface, const Domain& domain, const DensityRequest& request)
{
  const Sampled s = Sample(surface, domain, std::max(4, request.MinimumSamples));
  DistanceSource distance(surface, domain, s);
  if (!request.SnapWithinSlack || !(request.NodeSnapFraction > 0.0) ||
    !(request.ChordalTolerance > 0.0 || request.MaximumEdgeLength > 0.0))
    return ChooseSampled(surface, domain, request, s, distance);
  // The lattice as if nodes never moved; then as much of the snap fraction as its slack
  // under the limits allows (the bounds grow at most as (1 + 2 f)^2 and 1 + f), halved until
  // the bounds with it hold (a snapped node's cell may reach where the surface bends more).
  DensityRequest unsnapped = request;
  unsnapped.NodeSnapFraction = 0.0;
  DensityChoice choice = ChooseSampled(surface, domain, unsnapped, s, distance);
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
    const auto bounds = BoundsAt(surface, domain, snapped, s, distance, choice.NU, choice.NV);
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
