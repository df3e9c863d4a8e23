#include "Nurbs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace lattice
{

namespace
{
// Fixed-size stack buffers keep evaluation allocation-free and const-thread-safe.
constexpr int MaxDegree = 15;
constexpr int MaxP1 = MaxDegree + 1;
constexpr double Pi = 3.14159265358979323846;

template<typename... T>
std::string Cat(const T&... parts)
{
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

std::string KnotCountMessage(const BSplineBasis& b, std::size_t controlPoints)
{
  const std::size_t need = controlPoints + static_cast<std::size_t>(b.Degree) + 1;
  if (b.Knots.size() == need)
    return {};
  return Cat("knot vector of ", b.Knots.size(), " knots for ", controlPoints,
    " control points of degree ", b.Degree, " needs ", need);
}

// NaN goes to First() so that evaluation never indexes with a garbage span.
double ClampParameter(const BSplineBasis& b, double t)
{
  const double lo = b.First();
  const double hi = b.Last();
  if (!(t >= lo))
    return lo;
  return t > hi ? hi : t;
}

// Derivative index e of S^(a,b): 0 (0,0), 1 (1,0), 2 (0,1), 3 (2,0), 4 (1,1), 5 (0,2).
constexpr int DA[6] = { 0, 1, 0, 2, 1, 0 };
constexpr int DB[6] = { 0, 0, 1, 0, 1, 2 };

// V-combination of control column i for derivative orders 0..nb-1 in homogeneous coordinates
// (w*x, w*y, w*z, w) when rational. Evaluate and EvaluateGrid share this and SumU so that
// they agree bitwise.
template<bool Rat>
inline void ColumnV(const double* pts, const double* w, int nu, int q, int kv, int i,
  const double* nv, int nb, double* out)
{
  constexpr int Dim = Rat ? 4 : 3;
  for (int x = 0; x < nb * Dim; ++x)
    out[x] = 0.0;
  for (int l = 0; l <= q; ++l)
  {
    const std::size_t idx = static_cast<std::size_t>(kv - q + l) * static_cast<std::size_t>(nu) +
      static_cast<std::size_t>(i);
    const double* P = pts + 3 * idx;
    double h[4];
    if (Rat)
    {
      const double ww = w[idx];
      h[0] = ww * P[0];
      h[1] = ww * P[1];
      h[2] = ww * P[2];
      h[3] = ww;
    }
    else
    {
      h[0] = P[0];
      h[1] = P[1];
      h[2] = P[2];
    }
    for (int b = 0; b < nb; ++b)
    {
      const double n = nv[b * (q + 1) + l];
      for (int c = 0; c < Dim; ++c)
        out[b * Dim + c] += n * h[c];
    }
  }
}

template<int Dim>
inline void SumU(const double* n, int p, const double* col, int stride, double* out)
{
  for (int c = 0; c < Dim; ++c)
  {
    double s = 0.0;
    for (int k = 0; k <= p; ++k)
      s += n[k] * col[k * stride + c];
    out[c] = s;
  }
}

// Homogeneous derivatives H[e] (e < ne, ne = 3 or 6) to Euclidean ones (quotient rule).
template<bool Rat>
inline void ToEuclid(const double H[6][4], int ne, double S[6][3])
{
  if (!Rat)
  {
    for (int e = 0; e < ne; ++e)
      for (int c = 0; c < 3; ++c)
        S[e][c] = H[e][c];
    return;
  }
  const double W = H[0][3];
  for (int c = 0; c < 3; ++c)
  {
    S[0][c] = H[0][c] / W;
    S[1][c] = (H[1][c] - H[1][3] * S[0][c]) / W;
    S[2][c] = (H[2][c] - H[2][3] * S[0][c]) / W;
  }
  if (ne < 6)
    return;
  for (int c = 0; c < 3; ++c)
  {
    S[3][c] = (H[3][c] - 2.0 * H[1][3] * S[1][c] - H[3][3] * S[0][c]) / W;
    S[4][c] = (H[4][c] - H[1][3] * S[2][c] - H[2][3] * S[1][c] - H[4][3] * S[0][c]) / W;
    S[5][c] = (H[5][c] - 2.0 * H[2][3] * S[2][c] - H[5][3] * S[0][c]) / W;
  }
}

// S[e] for e < (d == 1 ? 3 : 6) at (u, v).
template<bool Rat>
void EvaluatePoint(const NurbsSurfaceData& D, double u, double v, int d, double S[6][3])
{
  constexpr int Dim = Rat ? 4 : 3;
  const int p = D.U.Degree;
  const int q = D.V.Degree;
  const int nu = D.U.NumberOfControlPoints();
  u = ClampParameter(D.U, u);
  v = ClampParameter(D.V, v);
  const int ku = D.U.Span(u);
  const int kv = D.V.Span(v);
  double Nu[3 * MaxP1];
  double Nv[3 * MaxP1];
  D.U.DerivativeBasis(ku, u, d, Nu);
  D.V.DerivativeBasis(kv, v, d, Nv);
  const int nb = d + 1;
  double col[MaxP1 * 3 * Dim];
  for (int k = 0; k <= p; ++k)
    ColumnV<Rat>(
      D.Points.data(), D.Weights.data(), nu, q, kv, ku - p + k, Nv, nb, col + k * nb * Dim);
  const int ne = d == 1 ? 3 : 6;
  double H[6][4] = {};
  for (int e = 0; e < ne; ++e)
    SumU<Dim>(Nu + DA[e] * (p + 1), p, col + DB[e] * Dim, nb * Dim, H[e]);
  ToEuclid<Rat>(H, ne, S);
}

template<bool Rat>
void EvaluateGridT(const NurbsSurfaceData& D, Span<const double> us, Span<const double> vs,
  double* points, double* du, double* dv)
{
  constexpr int Dim = Rat ? 4 : 3;
  const int p = D.U.Degree;
  const int q = D.V.Degree;
  const int nu = D.U.NumberOfControlPoints();
  const std::size_t p1 = static_cast<std::size_t>(p + 1);
  const std::size_t nus = us.size();
  std::vector<int> ku(nus);
  std::vector<double> Nu(nus * 2 * p1);
  int iMin = nu;
  int iMax = -1;
  for (std::size_t i = 0; i < nus; ++i)
  {
    const double u = ClampParameter(D.U, us[i]);
    ku[i] = D.U.Span(u);
    D.U.DerivativeBasis(ku[i], u, 1, &Nu[i * 2 * p1]);
    iMin = std::min(iMin, ku[i] - p);
    iMax = std::max(iMax, ku[i]);
  }
  if (iMax < 0)
    return;
  const int nb = dv ? 2 : 1;
  constexpr int stride = 2 * Dim;
  std::vector<double> C(static_cast<std::size_t>(nu) * stride);
  double Nv[2 * MaxP1];
  for (std::size_t j = 0; j < vs.size(); ++j)
  {
    const double v = ClampParameter(D.V, vs[j]);
    const int kv = D.V.Span(v);
    D.V.DerivativeBasis(kv, v, 1, Nv);
    // Only the columns that the u-spans use.
    for (int i = iMin; i <= iMax; ++i)
      ColumnV<Rat>(D.Points.data(), D.Weights.data(), nu, q, kv, i, Nv, nb,
        &C[static_cast<std::size_t>(i) * stride]);
    for (std::size_t i = 0; i < nus; ++i)
    {
      const double* N = &Nu[i * 2 * p1];
      const double* col = &C[static_cast<std::size_t>(ku[i] - p) * stride];
      double H[6][4] = {};
      SumU<Dim>(N, p, col, stride, H[0]);
      if (du)
        SumU<Dim>(N + p1, p, col, stride, H[1]);
      if (dv)
        SumU<Dim>(N, p, col + Dim, stride, H[2]);
      double S[6][3];
      ToEuclid<Rat>(H, 3, S);
      const std::size_t o = 3 * (j * nus + i);
      for (int c = 0; c < 3; ++c)
      {
        if (points)
          points[o + c] = S[0][c];
        if (du)
          du[o + c] = S[1][c];
        if (dv)
          dv[o + c] = S[2][c];
      }
    }
  }
}

double Norm3(const double* a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// Control points of the derivative of a B-spline along one index: count-1 points
// degree * (P[i+1] - P[i]) / (knots[i+degree+1] - knots[i+1]) (0 where the denominator is 0:
// that basis function vanishes identically). `first` is the knot offset of the input net.
std::vector<double> DifferenceNet(const std::vector<double>& P, int nu, int nv, bool alongU,
  const std::vector<double>& knots, int degree, int first)
{
  const int mu = alongU ? nu - 1 : nu;
  const int mv = alongU ? nv : nv - 1;
  std::vector<double> out(static_cast<std::size_t>(3 * std::max(mu, 0) * std::max(mv, 0)));
  for (int j = 0; j < mv; ++j)
    for (int i = 0; i < mu; ++i)
    {
      const int a = j * nu + i;
      const int b = alongU ? a + 1 : a + nu;
      const int idx = alongU ? i : j;
      const double den = knots[static_cast<std::size_t>(idx + degree + 1 + first)] -
        knots[static_cast<std::size_t>(idx + 1 + first)];
      const double f = den > 0.0 ? degree / den : 0.0;
      for (int c = 0; c < 3; ++c)
        out[static_cast<std::size_t>(3 * (j * mu + i) + c)] =
          f * (P[static_cast<std::size_t>(3 * b + c)] - P[static_cast<std::size_t>(3 * a + c)]);
    }
  return out;
}

double MaxNorm(const std::vector<double>& net, int mu, int i0, int i1, int j0, int j1)
{
  double m = 0.0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      m = std::max(m, Norm3(&net[static_cast<std::size_t>(3 * (j * mu + i))]));
  return m;
}
} // namespace

std::string BSplineBasis::Validate() const
{
  const int p = this->Degree;
  if (p < 1)
    return "degree must be at least 1";
  if (p > MaxDegree)
    return Cat("degree ", p, " exceeds the supported maximum ", MaxDegree);
  const std::size_t m = this->Knots.size();
  const std::size_t minKnots = 2 * static_cast<std::size_t>(p) + 2;
  if (m < minKnots)
    return Cat("knot vector of ", m, " knots for degree ", p, " needs at least ", minKnots, " (",
      p + 1, " control points)");
  for (std::size_t k = 0; k < m; ++k)
    if (!std::isfinite(this->Knots[k]))
      return Cat("knot at index ", k, " is not finite");
  for (std::size_t k = 1; k < m; ++k)
    if (this->Knots[k] < this->Knots[k - 1])
      return Cat("knots decrease at index ", k);
  for (std::size_t k = 0; k < m;)
  {
    std::size_t e = k + 1;
    while (e < m && this->Knots[e] == this->Knots[k])
      ++e;
    if (e - k > static_cast<std::size_t>(p) + 1)
      return Cat("knot ", this->Knots[k], " has multiplicity ", e - k, " > degree ", p, " + 1");
    k = e;
  }
  if (!(this->First() < this->Last()))
    return "empty parameter range";
  return {};
}

int BSplineBasis::Span(double t) const
{
  const int p = this->Degree;
  const int n = this->NumberOfControlPoints();
  if (p < 0 || n <= p)
    return std::max(p, 0);
  const double* U = this->Knots.data();
  if (!(t >= U[p])) // also NaN
    t = U[p];
  if (t >= U[n])
  {
    int k = n - 1;
    while (k > p && U[k] == U[k + 1])
      --k;
    return k;
  }
  // Invariant U[lo] <= t < U[hi].
  int lo = p;
  int hi = n;
  while (hi - lo > 1)
  {
    const int mid = (lo + hi) / 2;
    if (t < U[mid])
      hi = mid;
    else
      lo = mid;
  }
  return lo;
}

void BSplineBasis::DerivativeBasis(int span, double t, int order, double* ders) const
{
  const int p = this->Degree;
  const int p1 = p + 1;
  if (p < 0 || p > MaxDegree || order < 0)
  {
    for (int x = 0; x < std::max(order + 1, 0) * std::max(p1, 0); ++x)
      ders[x] = 0.0;
    return;
  }
  const double* U = this->Knots.data();
  // A2.3: ndu holds the basis functions (upper triangle) and knot differences (lower).
  double ndu[MaxP1][MaxP1];
  double left[MaxP1];
  double right[MaxP1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j)
  {
    left[j] = t - U[span + 1 - j];
    right[j] = U[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r)
    {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j)
    ders[j] = ndu[j][p];
  const int n = std::min(order, p);
  double a[2][MaxP1];
  for (int r = 0; r <= p; ++r)
  {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k)
    {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k)
      {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = r - 1 <= pk ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j)
      {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk)
      {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k * p1 + r] = d;
      std::swap(s1, s2);
    }
  }
  double f = p;
  for (int k = 1; k <= n; ++k)
  {
    for (int j = 0; j <= p; ++j)
      ders[k * p1 + j] *= f;
    f *= p - k;
  }
  for (int k = n + 1; k <= order; ++k)
    for (int j = 0; j <= p; ++j)
      ders[k * p1 + j] = 0.0;
}

NurbsSurface::NurbsSurface(NurbsSurfaceData data)
  : D(std::move(data))
{
  std::string e = this->D.U.Validate();
  if (!e.empty())
  {
    this->Message = "U: " + e;
    return;
  }
  e = this->D.V.Validate();
  if (!e.empty())
  {
    this->Message = "V: " + e;
    return;
  }
  const std::size_t nu = static_cast<std::size_t>(this->D.U.NumberOfControlPoints());
  const std::size_t nv = static_cast<std::size_t>(this->D.V.NumberOfControlPoints());
  const std::size_t count = nu * nv;
  if (this->D.Points.size() != 3 * count)
  {
    this->Message = Cat("Points has ", this->D.Points.size(),
      " values but the knot vectors (U: ", this->D.U.Knots.size(), " knots, degree ",
      this->D.U.Degree, "; V: ", this->D.V.Knots.size(), " knots, degree ", this->D.V.Degree,
      ") imply ", nu, " x ", nv, " control points, i.e. ", 3 * count, " values");
    return;
  }
  if (!this->D.Weights.empty() && this->D.Weights.size() != count)
  {
    this->Message =
      Cat("Weights has ", this->D.Weights.size(), " values for ", count, " control points");
    return;
  }
  for (std::size_t k = 0; k < this->D.Weights.size(); ++k)
  {
    const double w = this->D.Weights[k];
    if (!std::isfinite(w) || !(w > 0.0))
    {
      this->Message = Cat("weight of control point (", k % nu, ", ", k / nu, ") is ", w,
        "; weights must be finite and > 0");
      return;
    }
    if (w != 1.0)
      this->Rational = true;
  }
  for (std::size_t k = 0; k < 3 * count; ++k)
    if (!std::isfinite(this->D.Points[k]))
    {
      const std::size_t c = k / 3;
      this->Message = Cat("control point (", c % nu, ", ", c / nu, ") is not finite");
      return;
    }
}

Domain NurbsSurface::ParameterDomain() const
{
  if (!this->Message.empty())
    return Domain{};
  return Domain{ this->D.U.First(), this->D.U.Last(), this->D.V.First(), this->D.V.Last() };
}

void NurbsSurface::Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const
{
  this->Evaluate2(u, v, p, du, dv, nullptr, nullptr, nullptr);
}

void NurbsSurface::Evaluate2(double u, double v, double p[3], double du[3], double dv[3],
  double duu[3], double duv[3], double dvv[3]) const
{
  double* out[6] = { p, du, dv, duu, duv, dvv };
  double S[6][3] = {};
  if (this->Message.empty())
  {
    const int d = (duu || duv || dvv) ? 2 : 1;
    if (this->Rational)
      EvaluatePoint<true>(this->D, u, v, d, S);
    else
      EvaluatePoint<false>(this->D, u, v, d, S);
  }
  for (int e = 0; e < 6; ++e)
    if (out[e])
      for (int c = 0; c < 3; ++c)
        out[e][c] = S[e][c];
}

void NurbsSurface::EvaluateGrid(
  Span<const double> us, Span<const double> vs, double* points, double* du, double* dv) const
{
  if (!this->Message.empty())
  {
    const std::size_t n = 3 * us.size() * vs.size();
    for (double* o : { points, du, dv })
      if (o)
        std::fill(o, o + n, 0.0);
    return;
  }
  if (this->Rational)
    EvaluateGridT<true>(this->D, us, vs, points, du, dv);
  else
    EvaluateGridT<false>(this->D, us, vs, points, du, dv);
}

bool NurbsSurface::ControlNetBounds(std::vector<PatchBounds>& out) const
{
  out.clear();
  if (this->Rational || !this->Message.empty())
    return false;
  const BSplineBasis& U = this->D.U;
  const BSplineBasis& V = this->D.V;
  const int p = U.Degree;
  const int q = V.Degree;
  const int nu = U.NumberOfControlPoints();
  const int nv = V.NumberOfControlPoints();
  // Derivative nets: S_u has nu-1 x nv points on knots U[1..], S_uu nu-2 x nv on U[2..], etc.
  const std::vector<double> su = DifferenceNet(this->D.Points, nu, nv, true, U.Knots, p, 0);
  const std::vector<double> sv = DifferenceNet(this->D.Points, nu, nv, false, V.Knots, q, 0);
  const std::vector<double> suv = DifferenceNet(su, nu - 1, nv, false, V.Knots, q, 0);
  std::vector<double> suu;
  std::vector<double> svv;
  if (p >= 2)
    suu = DifferenceNet(su, nu - 1, nv, true, U.Knots, p - 1, 1);
  if (q >= 2)
    svv = DifferenceNet(sv, nu, nv - 1, false, V.Knots, q - 1, 1);
  for (int l = q; l < nv; ++l)
  {
    const double v0 = V.Knots[static_cast<std::size_t>(l)];
    const double v1 = V.Knots[static_cast<std::size_t>(l + 1)];
    if (!(v0 < v1))
      continue;
    for (int k = p; k < nu; ++k)
    {
      const double u0 = U.Knots[static_cast<std::size_t>(k)];
      const double u1 = U.Knots[static_cast<std::size_t>(k + 1)];
      if (!(u0 < u1))
        continue;
      // On span (k, l) the derivative of order (a, b) uses indices k-p..k-a, l-q..l-b.
      PatchBounds b{ u0, u1, v0, v1, 0.0, 0.0, 0.0 };
      if (p >= 2)
        b.Muu = MaxNorm(suu, nu - 2, k - p, k - 2, l - q, l);
      b.Muv = MaxNorm(suv, nu - 1, k - p, k - 1, l - q, l - 1);
      if (q >= 2)
        b.Mvv = MaxNorm(svv, nu, k - p, k, l - q, l - 2);
      out.push_back(b);
    }
  }
  return true;
}

NurbsCurve::NurbsCurve(NurbsCurveData data)
  : D(std::move(data))
{
  this->Message = this->D.Basis.Validate();
  if (this->Message.empty())
    this->Message = KnotCountMessage(this->D.Basis, this->D.Points.size());
  if (!this->Message.empty())
    return;
  const std::size_t n = this->D.Points.size();
  if (!this->D.Weights.empty() && this->D.Weights.size() != n)
  {
    this->Message =
      Cat("Weights has ", this->D.Weights.size(), " values for ", n, " control points");
    return;
  }
  for (std::size_t k = 0; k < this->D.Weights.size(); ++k)
  {
    const double w = this->D.Weights[k];
    if (!std::isfinite(w) || !(w > 0.0))
    {
      this->Message = Cat("weight ", k, " is ", w, "; weights must be finite and > 0");
      return;
    }
    if (w != 1.0)
      this->Rational = true;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(this->D.Points[k].u) || !std::isfinite(this->D.Points[k].v))
    {
      this->Message = Cat("control point ", k, " is not finite");
      return;
    }
}

Vec2 NurbsCurve::Evaluate(double t, Vec2* derivative) const
{
  if (!this->Message.empty())
  {
    if (derivative)
      *derivative = Vec2{};
    return Vec2{};
  }
  const BSplineBasis& B = this->D.Basis;
  const int p = B.Degree;
  t = ClampParameter(B, t);
  const int k = B.Span(t);
  double N[2 * MaxP1];
  B.DerivativeBasis(k, t, 1, N);
  double h[2][3] = {};
  for (int r = 0; r <= p; ++r)
  {
    const std::size_t idx = static_cast<std::size_t>(k - p + r);
    const double w = this->Rational ? this->D.Weights[idx] : 1.0;
    const Vec2& P = this->D.Points[idx];
    for (int o = 0; o < 2; ++o)
    {
      const double nw = N[o * (p + 1) + r] * w;
      h[o][0] += nw * P.u;
      h[o][1] += nw * P.v;
      h[o][2] += nw;
    }
  }
  if (!this->Rational)
  {
    if (derivative)
      *derivative = Vec2{ h[1][0], h[1][1] };
    return Vec2{ h[0][0], h[0][1] };
  }
  const Vec2 c{ h[0][0] / h[0][2], h[0][1] / h[0][2] };
  if (derivative)
    *derivative = Vec2{ (h[1][0] - h[1][2] * c.u) / h[0][2], (h[1][1] - h[1][2] * c.v) / h[0][2] };
  return c;
}

NurbsCurve3Data CircularArc(
  const double center[3], const double x[3], const double y[3], double r, double a0, double a1)
{
  NurbsCurve3Data arc;
  double theta = a1 - a0;
  if (!(theta > 0.0) || !std::isfinite(a0) || !std::isfinite(a1))
    return arc; // invalid (degree 0): callers' validation reports it
  const bool full = theta >= 2.0 * Pi;
  theta = std::min(theta, 2.0 * Pi);
  const int narcs = theta <= 0.5 * Pi ? 1 : theta <= Pi ? 2 : theta <= 1.5 * Pi ? 3 : 4;
  const double dtheta = theta / narcs;
  const double w1 = std::cos(0.5 * dtheta);
  const double rm = r / w1; // distance of the middle control point from the centre
  auto point = [&](double rad, double angle, double* out)
  {
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    for (int k = 0; k < 3; ++k)
      out[k] = center[k] + rad * (c * x[k] + s * y[k]);
  };
  const int n = 2 * narcs + 1;
  arc.Basis.Degree = 2;
  arc.Points.resize(3 * static_cast<std::size_t>(n));
  arc.Weights.assign(static_cast<std::size_t>(n), 1.0);
  point(r, a0, &arc.Points[0]);
  for (int i = 1; i <= narcs; ++i)
  {
    const double angle = a0 + i * dtheta;
    point(rm, angle - 0.5 * dtheta, &arc.Points[static_cast<std::size_t>(3 * (2 * i - 1))]);
    arc.Weights[static_cast<std::size_t>(2 * i - 1)] = w1;
    point(r, angle, &arc.Points[static_cast<std::size_t>(3 * (2 * i))]);
  }
  if (full) // close exactly: cos/sin of a0 + 2 pi are off by an ulp
    std::copy(arc.Points.begin(), arc.Points.begin() + 3, arc.Points.end() - 3);
  arc.Basis.Knots = { 0.0, 0.0, 0.0 };
  for (int i = 1; i < narcs; ++i)
  {
    const double k = static_cast<double>(i) / narcs;
    arc.Basis.Knots.push_back(k);
    arc.Basis.Knots.push_back(k);
  }
  arc.Basis.Knots.insert(arc.Basis.Knots.end(), { 1.0, 1.0, 1.0 });
  return arc;
}

NurbsSurfaceData Revolve(const NurbsCurve3Data& profile, const double origin[3],
  const double axis[3], double a0, double a1)
{
  NurbsSurfaceData s;
  const double len = Norm3(axis);
  const std::size_t nv = profile.Points.size() / 3;
  if (!(len > 0.0) || !std::isfinite(len) || profile.Points.size() % 3 != 0 ||
    (!profile.Weights.empty() && profile.Weights.size() != nv))
    return s; // invalid (degree 0): NurbsSurface reports it
  const double T[3] = { axis[0] / len, axis[1] / len, axis[2] / len };
  // Any unit vector orthogonal to T, used where a profile point lies on the axis (r = 0).
  double ortho[3];
  {
    const int m = std::fabs(T[0]) <= std::fabs(T[1]) && std::fabs(T[0]) <= std::fabs(T[2])
      ? 0
      : (std::fabs(T[1]) <= std::fabs(T[2]) ? 1 : 2);
    double e[3] = { 0.0, 0.0, 0.0 };
    e[m] = 1.0;
    const double d = e[0] * T[0] + e[1] * T[1] + e[2] * T[2];
    for (int c = 0; c < 3; ++c)
      ortho[c] = e[c] - d * T[c];
    const double l = Norm3(ortho);
    for (double& c : ortho)
      c /= l;
  }
  s.V = profile.Basis;
  std::size_t nu = 0;
  for (std::size_t j = 0; j < nv; ++j)
  {
    const double* P = &profile.Points[3 * j];
    const double t =
      (P[0] - origin[0]) * T[0] + (P[1] - origin[1]) * T[1] + (P[2] - origin[2]) * T[2];
    double O[3];
    double X[3];
    for (int c = 0; c < 3; ++c)
    {
      O[c] = origin[c] + t * T[c];
      X[c] = P[c] - O[c];
    }
    const double r = Norm3(X);
    for (int c = 0; c < 3; ++c)
      X[c] = r > 0.0 ? X[c] / r : ortho[c];
    const double Y[3] = { T[1] * X[2] - T[2] * X[1], T[2] * X[0] - T[0] * X[2],
      T[0] * X[1] - T[1] * X[0] };
    const NurbsCurve3Data arc = CircularArc(O, X, Y, r, a0, a1);
    if (j == 0)
    {
      s.U = arc.Basis;
      nu = arc.Weights.size();
      s.Points.reserve(3 * nu * nv);
      s.Weights.reserve(nu * nv);
    }
    const double wj = profile.Weights.empty() ? 1.0 : profile.Weights[j];
    s.Points.insert(s.Points.end(), arc.Points.begin(), arc.Points.end());
    for (double w : arc.Weights)
      s.Weights.push_back(w * wj);
  }
  return s;
}

void NurbsSurface::EvaluateSecond(
  double u, double v, double duu[3], double duv[3], double dvv[3]) const
{
  this->Evaluate2(u, v, nullptr, nullptr, nullptr, duu, duv, dvv);
}

bool NurbsSurface::SecondDerivativeBounds(SecondDerivativeGrid& out) const
{
  std::vector<PatchBounds> patches;
  if (!this->ControlNetBounds(patches) || patches.empty())
    return false;
  out = SecondDerivativeGrid();
  for (const PatchBounds& b : patches)
  {
    out.U.push_back(b.U0);
    out.U.push_back(b.U1);
    out.V.push_back(b.V0);
    out.V.push_back(b.V1);
  }
  for (std::vector<double>* breaks : { &out.U, &out.V })
  {
    std::sort(breaks->begin(), breaks->end());
    breaks->erase(std::unique(breaks->begin(), breaks->end()), breaks->end());
  }
  const std::size_t nu = out.U.size() - 1, nv = out.V.size() - 1;
  out.M.assign(nu * nv, { 0.0, 0.0, 0.0 });
  for (const PatchBounds& b : patches)
  {
    const std::size_t i =
      static_cast<std::size_t>(std::lower_bound(out.U.begin(), out.U.end(), b.U0) - out.U.begin());
    const std::size_t j =
      static_cast<std::size_t>(std::lower_bound(out.V.begin(), out.V.end(), b.V0) - out.V.begin());
    out.M[j * nu + i] = { b.Muu, b.Muv, b.Mvv };
  }
  return true;
}

int NurbsSurface::SuggestedSamples(bool alongV) const
{
  const BSplineBasis& b = alongV ? this->D.V : this->D.U;
  if (!this->Message.empty())
    return 64;
  int spans = 0;
  for (int k = b.Degree; k < b.NumberOfControlPoints(); ++k)
    if (b.Knots[static_cast<std::size_t>(k + 1)] > b.Knots[static_cast<std::size_t>(k)])
      ++spans;
  return 8 * std::max(1, spans);
}

void NurbsSurface::EvaluateRow(
  double v, Span<const double> us, double* points, double* du, double* dv) const
{
  this->EvaluateGrid(us, Span<const double>(&v, 1), points, du, dv);
}

void NurbsSurface::DerivativeJumps(double& ju, double& jv) const
{
  ju = jv = 0.0;
  if (!this->Message.empty())
    return;
  for (int direction = 0; direction < 2; ++direction)
  {
    const BSplineBasis& b = direction == 0 ? this->D.U : this->D.V;
    const BSplineBasis& other = direction == 0 ? this->D.V : this->D.U;
    double& jump = direction == 0 ? ju : jv;
    const int last = b.NumberOfControlPoints();
    for (int k = b.Degree + 1; k < last;)
    {
      int m = 1;
      while (k + m < last &&
        b.Knots[static_cast<std::size_t>(k + m)] == b.Knots[static_cast<std::size_t>(k)])
        ++m;
      const double t = b.Knots[static_cast<std::size_t>(k)];
      if (m >= b.Degree && t > b.First() && t < b.Last())
      {
        const double before = std::nextafter(t, b.First());
        for (int s = 0; s <= 64; ++s)
        {
          const double w = other.First() + (other.Last() - other.First()) * s / 64.0;
          double p[3], a[3], av[3], c[3], cv[3];
          if (direction == 0)
          {
            this->Evaluate(before, w, p, a, av);
            this->Evaluate(t, w, p, c, cv);
          }
          else
          {
            this->Evaluate(w, before, p, av, a);
            this->Evaluate(w, t, p, cv, c);
          }
          jump = std::max(jump,
            1.1 * Norm3(std::array<double, 3>{ a[0] - c[0], a[1] - c[1], a[2] - c[2] }.data()));
        }
      }
      k += m;
    }
  }
}

} // namespace lattice
