// NURBS basis, surfaces and curves against an independent Cox-de Boor reference, analytic
// surfaces (circle, cylinder, sphere, torus), derivative bounds and validation messages.
#include "Nurbs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

using lattice::BSplineBasis;
using lattice::NurbsCurve;
using lattice::NurbsCurveData;
using lattice::NurbsSurface;
using lattice::NurbsSurfaceData;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// ---- Reference: Cox-de Boor straight from the definition (0/0 := 0). At t == Last the
// degree-0 functions use the intervals (u_i, u_{i+1}] (left limit), elsewhere [u_i, u_{i+1}).
double RefN(const std::vector<double>& U, int i, int p, double t, bool left)
{
  const std::size_t a = static_cast<std::size_t>(i);
  if (p == 0)
    return (left ? (U[a] < t && t <= U[a + 1]) : (U[a] <= t && t < U[a + 1])) ? 1.0 : 0.0;
  const double d1 = U[a + static_cast<std::size_t>(p)] - U[a];
  const double d2 = U[a + static_cast<std::size_t>(p) + 1] - U[a + 1];
  double r = 0.0;
  if (d1 != 0.0)
    r += (t - U[a]) / d1 * RefN(U, i, p - 1, t, left);
  if (d2 != 0.0)
    r += (U[a + static_cast<std::size_t>(p) + 1] - t) / d2 * RefN(U, i + 1, p - 1, t, left);
  return r;
}

// k-th derivative: N^(k)_{i,p} = p (N^(k-1)_{i,p-1} / d1 - N^(k-1)_{i+1,p-1} / d2).
double RefDN(const std::vector<double>& U, int i, int p, int k, double t, bool left)
{
  if (k == 0)
    return RefN(U, i, p, t, left);
  if (p == 0)
    return 0.0;
  const std::size_t a = static_cast<std::size_t>(i);
  const double d1 = U[a + static_cast<std::size_t>(p)] - U[a];
  const double d2 = U[a + static_cast<std::size_t>(p) + 1] - U[a + 1];
  double r = 0.0;
  if (d1 != 0.0)
    r += p / d1 * RefDN(U, i, p - 1, k - 1, t, left);
  if (d2 != 0.0)
    r -= p / d2 * RefDN(U, i + 1, p - 1, k - 1, t, left);
  return r;
}

// All n basis functions and their derivatives 0..2 at t: out[k][i].
std::vector<std::vector<double>> RefBasis(const BSplineBasis& b, double t)
{
  const int n = b.NumberOfControlPoints();
  const bool left = t == b.Last();
  std::vector<std::vector<double>> out(3, std::vector<double>(static_cast<std::size_t>(n)));
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < n; ++i)
      out[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] =
        RefDN(b.Knots, i, b.Degree, k, t, left);
  return out;
}

struct RefResult
{
  double S[6][3]; // (0,0), (1,0), (0,1), (2,0), (1,1), (0,2)
  double Mag[6];  // error scale of each, see RefSurface
};

// Sum over all control points in homogeneous coordinates, then the quotient rule.
// Error scale of S^(a,b): R * A_a * B_b with R = max |P| and A_a = sum_i |N_i^(a)(u)| (likewise
// B_b), the size of the polynomial terms that are summed (observed errors stay below ~2e-14 of
// it also for weights in [0.2, 5]).
RefResult RefSurface(const NurbsSurfaceData& d, double u, double v)
{
  const int nu = d.U.NumberOfControlPoints();
  const int nv = d.V.NumberOfControlPoints();
  const auto Nu = RefBasis(d.U, u);
  const auto Nv = RefBasis(d.V, v);
  static const int DA[6] = { 0, 1, 0, 2, 1, 0 };
  static const int DB[6] = { 0, 0, 1, 0, 1, 2 };
  double H[6][4] = {};
  double R = 0.0;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
    {
      const std::size_t idx = static_cast<std::size_t>(j * nu + i);
      const double w = d.Weights.empty() ? 1.0 : d.Weights[idx];
      const double* P = &d.Points[3 * idx];
      R = std::max(R, std::sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]));
      for (int e = 0; e < 6; ++e)
      {
        const double n = Nu[static_cast<std::size_t>(DA[e])][static_cast<std::size_t>(i)] *
          Nv[static_cast<std::size_t>(DB[e])][static_cast<std::size_t>(j)] * w;
        for (int c = 0; c < 3; ++c)
          H[e][c] += n * P[c];
        H[e][3] += n;
      }
    }
  RefResult r;
  const double W = H[0][3];
  for (int c = 0; c < 3; ++c)
  {
    const double S0 = H[0][c] / W;
    const double Su = (H[1][c] - H[1][3] * S0) / W;
    const double Sv = (H[2][c] - H[2][3] * S0) / W;
    r.S[0][c] = S0;
    r.S[1][c] = Su;
    r.S[2][c] = Sv;
    r.S[3][c] = (H[3][c] - 2 * H[1][3] * Su - H[3][3] * S0) / W;
    r.S[4][c] = (H[4][c] - H[1][3] * Sv - H[2][3] * Su - H[4][3] * S0) / W;
    r.S[5][c] = (H[5][c] - 2 * H[2][3] * Sv - H[5][3] * S0) / W;
  }
  for (int e = 0; e < 6; ++e)
  {
    double A = 0.0;
    double B = 0.0;
    for (double x : Nu[static_cast<std::size_t>(DA[e])])
      A += std::fabs(x);
    for (double x : Nv[static_cast<std::size_t>(DB[e])])
      B += std::fabs(x);
    r.Mag[e] = R * std::max(A, 1.0) * std::max(B, 1.0);
  }
  return r;
}

// The reference's own derivatives (quotient rule) against central differences of it, where
// (u, v) +- h stays inside one knot span (the pieces are smooth there).
void CheckReferenceByDifferences(const NurbsSurfaceData& d, double u, double v, const RefResult& r)
{
  auto spanLength = [](const BSplineBasis& b, double t)
  {
    const int k = b.Span(t);
    return b.Knots[static_cast<std::size_t>(k + 1)] - b.Knots[static_cast<std::size_t>(k)];
  };
  const double hu = 1e-4 * spanLength(d.U, u);
  const double hv = 1e-4 * spanLength(d.V, v);
  if (d.U.Span(u - hu) != d.U.Span(u + hu) || d.V.Span(v - hv) != d.V.Span(v + hv) ||
    u - hu < d.U.First() || u + hu > d.U.Last() || v - hv < d.V.First() || v + hv > d.V.Last())
    return;
  const RefResult a = RefSurface(d, u + hu, v), b = RefSurface(d, u - hu, v);
  const RefResult c = RefSurface(d, u, v + hv), e = RefSurface(d, u, v - hv);
  for (int k = 0; k < 3; ++k)
  {
    // Central differences are accurate to O(h^2) times third derivatives.
    EXPECT_NEAR((a.S[0][k] - b.S[0][k]) / (2 * hu), r.S[1][k], 1e-5 * r.Mag[1]);
    EXPECT_NEAR((c.S[0][k] - e.S[0][k]) / (2 * hv), r.S[2][k], 1e-5 * r.Mag[2]);
    EXPECT_NEAR((a.S[1][k] - b.S[1][k]) / (2 * hu), r.S[3][k], 1e-5 * r.Mag[3]);
    EXPECT_NEAR((c.S[1][k] - e.S[1][k]) / (2 * hv), r.S[4][k], 1e-5 * r.Mag[4]);
    EXPECT_NEAR((c.S[2][k] - e.S[2][k]) / (2 * hv), r.S[5][k], 1e-5 * r.Mag[5]);
  }
}

// ---- Random data.
std::vector<double> RandomKnots(std::mt19937& rng, int p, int n, bool clamped, bool multiple)
{
  std::uniform_real_distribution<double> step(0.2, 1.5);
  std::uniform_int_distribution<int> mult(1, std::max(1, multiple ? p : 1));
  const std::size_t total = static_cast<std::size_t>(n + p + 1);
  for (;;)
  {
    std::vector<double> U;
    double x = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
    if (clamped)
      U.assign(static_cast<std::size_t>(p + 1), x);
    while (U.size() < total - (clamped ? static_cast<std::size_t>(p + 1) : 0))
    {
      x += step(rng);
      const int m = mult(rng);
      for (int k = 0; k < m && U.size() < total - (clamped ? static_cast<std::size_t>(p + 1) : 0);
           ++k)
        U.push_back(x);
    }
    if (clamped)
    {
      x += step(rng);
      U.insert(U.end(), static_cast<std::size_t>(p + 1), x);
    }
    BSplineBasis b{ p, U };
    if (b.Validate().empty())
      return U;
  }
}

NurbsSurfaceData RandomSurface(std::mt19937& rng, int p, int q, bool clamped, bool multiple,
  int weights /* 0: empty, 1: all 1, 2: random */)
{
  std::uniform_int_distribution<int> extra(0, 4);
  const int nu = p + 1 + extra(rng);
  const int nv = q + 1 + extra(rng);
  NurbsSurfaceData d;
  d.U = BSplineBasis{ p, RandomKnots(rng, p, nu, clamped, multiple) };
  d.V = BSplineBasis{ q, RandomKnots(rng, q, nv, clamped, multiple) };
  std::uniform_real_distribution<double> coord(-10.0, 10.0);
  std::uniform_real_distribution<double> weight(0.2, 5.0);
  for (int k = 0; k < 3 * nu * nv; ++k)
    d.Points.push_back(coord(rng));
  if (weights == 1)
    d.Weights.assign(static_cast<std::size_t>(nu * nv), 1.0);
  else if (weights == 2)
    for (int k = 0; k < nu * nv; ++k)
      d.Weights.push_back(weight(rng));
  return d;
}

// Parameters to test: random ones plus the ends and every knot in range.
std::vector<double> TestParameters(std::mt19937& rng, const BSplineBasis& b, int count)
{
  std::uniform_real_distribution<double> t(b.First(), b.Last());
  std::vector<double> out{ b.First(), b.Last() };
  for (double k : b.Knots)
    if (k > b.First() && k < b.Last())
      out.push_back(k);
  while (static_cast<int>(out.size()) < count)
    out.push_back(t(rng));
  return out;
}

double Norm(const double* a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

void Cross(const double* a, const double* b, double* c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Normalize(double* a)
{
  const double n = Norm(a);
  for (int c = 0; c < 3; ++c)
    a[c] /= n;
}

// A random orthonormal frame (axis, e1, e2).
void RandomFrame(std::mt19937& rng, double a[3], double e1[3], double e2[3])
{
  std::normal_distribution<double> g;
  for (int c = 0; c < 3; ++c)
    a[c] = g(rng);
  Normalize(a);
  double r[3] = { g(rng), g(rng), g(rng) };
  const double d = Dot(r, a);
  for (int c = 0; c < 3; ++c)
    e1[c] = r[c] - d * a[c];
  Normalize(e1);
  Cross(a, e1, e2);
}
} // namespace

TEST(NurbsBasis, SpanRules)
{
  // Interior double knot 1 (empty span 3), clamped ends.
  BSplineBasis b{ 2, { 0, 0, 0, 1, 1, 2, 3, 3, 3 } };
  ASSERT_EQ(b.Validate(), "");
  EXPECT_EQ(b.Span(0.0), 2);
  EXPECT_EQ(b.Span(0.5), 2);
  EXPECT_EQ(b.Span(1.0), 4);
  EXPECT_EQ(b.Span(1.5), 4);
  EXPECT_EQ(b.Span(2.0), 5);
  EXPECT_EQ(b.Span(3.0), 5);
  EXPECT_EQ(b.Span(-7.0), 2);
  EXPECT_EQ(b.Span(9.0), 5);
  EXPECT_EQ(b.Span(std::nan("")), 2);
  // Unclamped: range [U2, U4] = [2, 4].
  BSplineBasis c{ 2, { 0, 1, 2, 3, 4, 5, 6 } };
  ASSERT_EQ(c.Validate(), "");
  EXPECT_EQ(c.First(), 2.0);
  EXPECT_EQ(c.Last(), 4.0);
  EXPECT_EQ(c.Span(0.0), 2);
  EXPECT_EQ(c.Span(3.0), 3);
  EXPECT_EQ(c.Span(4.0), 3);
  EXPECT_EQ(c.Span(10.0), 3);
  // U[n-1] == U[n]: t == Last must skip the empty span n-1.
  BSplineBasis e{ 2, { 0, 0, 0, 1, 2, 2, 2, 3 } };
  ASSERT_EQ(e.Validate(), "");
  EXPECT_EQ(e.Last(), 2.0);
  EXPECT_EQ(e.Span(2.0), 3);
}

TEST(NurbsBasis, MatchesCoxDeBoor)
{
  std::mt19937 rng(7);
  double maxErr = 0.0;
  for (int s = 0; s < 60; ++s)
  {
    const int p = 1 + s % 5;
    const int n = p + 1 + s % 4;
    BSplineBasis b{ p, RandomKnots(rng, p, n, s % 2 == 0, (s / 2) % 2 == 0) };
    const int order = std::min(p + 1, 3); // also one order above p (must be 0)
    for (double t : TestParameters(rng, b, 60))
    {
      const int k = b.Span(t);
      ASSERT_TRUE(b.Knots[static_cast<std::size_t>(k)] < b.Knots[static_cast<std::size_t>(k + 1)]);
      std::vector<double> ders(static_cast<std::size_t>((order + 1) * (p + 1)));
      b.DerivativeBasis(k, t, order, ders.data());
      const auto ref = RefBasis(b, t);
      double sum = 0.0;
      for (int r = 0; r <= p; ++r)
        sum += ders[static_cast<std::size_t>(r)];
      EXPECT_NEAR(sum, 1.0, 1e-14);
      for (int d = 0; d <= order; ++d)
      {
        // Scale of the order-d derivative: (p / shortest span)^d.
        double h = 1e300;
        for (std::size_t i = 0; i + 1 < b.Knots.size(); ++i)
          if (b.Knots[i + 1] > b.Knots[i])
            h = std::min(h, b.Knots[i + 1] - b.Knots[i]);
        const double scale = std::pow(p / h, d);
        for (int r = 0; r <= p; ++r)
        {
          const double want = d <= 2
            ? ref[static_cast<std::size_t>(d)][static_cast<std::size_t>(k - p + r)]
            : RefDN(b.Knots, k - p + r, p, d, t, t == b.Last());
          const double got = ders[static_cast<std::size_t>(d * (p + 1) + r)];
          const double err = std::fabs(got - want) / scale;
          maxErr = std::max(maxErr, err);
          EXPECT_LE(err, 1e-13) << "p=" << p << " d=" << d << " t=" << t;
        }
      }
    }
  }
  std::printf("basis: max relative error %.3g\n", maxErr);
}

// Positions, first and second derivatives of random surfaces against the reference, and
// Evaluate's first derivatives against Evaluate2's.
TEST(NurbsSurface, MatchesReference)
{
  std::mt19937 rng(12345);
  double maxErr[6] = {};
  int samples = 0;
  for (int s = 0; s < 48; ++s)
  {
    const int p = 1 + s % 5;
    const int q = 1 + (s / 5 + s) % 5;
    const bool clamped = s % 2 == 0;
    const bool multiple = (s / 2) % 2 == 0;
    const int weights = (s / 4) % 3;
    const NurbsSurfaceData d = RandomSurface(rng, p, q, clamped, multiple, weights);
    const NurbsSurface surf(d);
    ASSERT_EQ(surf.Error(), "");
    EXPECT_EQ(surf.IsRational(), weights == 2);
    const auto us = TestParameters(rng, d.U, 45);
    const auto vs = TestParameters(rng, d.V, 45);
    for (std::size_t k = 0; k < us.size(); ++k)
      for (std::size_t m = 0; m < 1 + k % 2; ++m) // pair us[k] with one or two vs
      {
        const double u = us[k];
        const double v = vs[(k * 7 + m * 13) % vs.size()];
        double S[6][3];
        surf.Evaluate2(u, v, S[0], S[1], S[2], S[3], S[4], S[5]);
        double p1[3], du1[3], dv1[3];
        surf.Evaluate(u, v, p1, du1, dv1);
        const RefResult ref = RefSurface(d, u, v);
        if (m == 0)
          CheckReferenceByDifferences(d, u, v, ref);
        for (int e = 0; e < 6; ++e)
          for (int c = 0; c < 3; ++c)
          {
            const double err = std::fabs(S[e][c] - ref.S[e][c]) / ref.Mag[e];
            maxErr[e] = std::max(maxErr[e], err);
            ASSERT_LE(err, 1e-12) << "surface " << s << " p=" << p << " q=" << q << " e=" << e
                                  << " u=" << u << " v=" << v;
          }
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_EQ(p1[c], S[0][c]);
          EXPECT_EQ(du1[c], S[1][c]);
          EXPECT_EQ(dv1[c], S[2][c]);
        }
        ++samples;
      }
  }
  std::printf("surface: %d samples, max relative errors S %.3g Su %.3g Sv %.3g Suu %.3g Suv "
              "%.3g Svv %.3g\n",
    samples, maxErr[0], maxErr[1], maxErr[2], maxErr[3], maxErr[4], maxErr[5]);
  EXPECT_GE(samples, 2000);
}

TEST(NurbsSurface, OutOfRangeParametersClamp)
{
  std::mt19937 rng(3);
  const NurbsSurface surf(RandomSurface(rng, 3, 2, false, true, 2));
  const lattice::Domain dom = surf.ParameterDomain();
  double a[3], b[3];
  surf.Evaluate(dom.u0 - 5.0, dom.v1 + 5.0, a, nullptr, nullptr);
  surf.Evaluate(dom.u0, dom.v1, b, nullptr, nullptr);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(a[c], b[c]);
  surf.Evaluate(std::nan(""), dom.v0, a, nullptr, nullptr);
  EXPECT_TRUE(std::isfinite(a[0]));
}

TEST(NurbsSurface, GridMatchesPointwise)
{
  std::mt19937 rng(99);
  for (int s = 0; s < 12; ++s)
  {
    const NurbsSurfaceData d =
      RandomSurface(rng, 1 + s % 5, 1 + (s * 3) % 5, s % 2 == 0, s % 3 == 0, s % 3);
    const NurbsSurface surf(d);
    ASSERT_EQ(surf.Error(), "");
    auto us = TestParameters(rng, d.U, 37);
    auto vs = TestParameters(rng, d.V, 23);
    us.push_back(d.U.First() - 1.0); // clamped like Evaluate
    std::shuffle(us.begin(), us.end(), rng);
    const std::size_t n = us.size() * vs.size();
    std::vector<double> P(3 * n), Du(3 * n), Dv(3 * n), P2(3 * n);
    surf.EvaluateGrid(us, vs, P.data(), Du.data(), Dv.data());
    surf.EvaluateGrid(us, vs, P2.data(), nullptr, nullptr);
    std::size_t exact = 0;
    for (std::size_t j = 0; j < vs.size(); ++j)
      for (std::size_t i = 0; i < us.size(); ++i)
      {
        double p[3], du[3], dv[3];
        surf.Evaluate(us[i], vs[j], p, du, dv);
        const std::size_t o = 3 * (j * us.size() + i);
        const double sp = std::max(Norm(p), 1.0), su = std::max(Norm(du), 1.0),
                     sv = std::max(Norm(dv), 1.0);
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_NEAR(P[o + c], p[c], 1e-13 * sp);
          EXPECT_NEAR(Du[o + c], du[c], 1e-13 * su);
          EXPECT_NEAR(Dv[o + c], dv[c], 1e-13 * sv);
          EXPECT_EQ(P2[o + c], P[o + c]);
          exact += (P[o + c] == p[c]) + (Du[o + c] == du[c]) + (Dv[o + c] == dv[c]);
        }
      }
    // The grid shares Evaluate's summation order, so it is expected to be bitwise equal.
    EXPECT_EQ(exact, 9 * n);
  }
}

TEST(NurbsCurve, MatchesReference)
{
  std::mt19937 rng(4242);
  for (int s = 0; s < 30; ++s)
  {
    const int p = 1 + s % 5;
    const int n = p + 1 + s % 5;
    NurbsCurveData d;
    d.Basis = BSplineBasis{ p, RandomKnots(rng, p, n, s % 2 == 0, s % 3 == 0) };
    std::uniform_real_distribution<double> coord(-5.0, 5.0), weight(0.2, 5.0);
    for (int k = 0; k < n; ++k)
    {
      d.Points.push_back({ coord(rng), coord(rng) });
      if (s % 4 < 2)
        d.Weights.push_back(weight(rng));
    }
    const NurbsCurve curve(d);
    ASSERT_EQ(curve.Error(), "");
    for (double t : TestParameters(rng, d.Basis, 80))
    {
      const auto N = RefBasis(d.Basis, t);
      double h[2][3] = {};
      double wmin = 1e300, wmax = 0.0;
      for (int k = 0; k < n; ++k)
      {
        const std::size_t i = static_cast<std::size_t>(k);
        const double w = d.Weights.empty() ? 1.0 : d.Weights[i];
        wmin = std::min(wmin, w);
        wmax = std::max(wmax, w);
        for (int o = 0; o < 2; ++o)
        {
          const double nw = N[static_cast<std::size_t>(o)][i] * w;
          h[o][0] += nw * d.Points[i].u;
          h[o][1] += nw * d.Points[i].v;
          h[o][2] += nw;
        }
      }
      const double cu = h[0][0] / h[0][2], cv = h[0][1] / h[0][2];
      const double du = (h[1][0] - h[1][2] * cu) / h[0][2];
      const double dv = (h[1][1] - h[1][2] * cv) / h[0][2];
      double A1 = 0.0;
      for (double x : N[1])
        A1 += std::fabs(x);
      const double rho = wmax / wmin;
      const double s0 = 5.0 * rho, s1 = 5.0 * std::max(A1, 1.0) * rho * rho;
      lattice::Vec2 der;
      const lattice::Vec2 c = curve.Evaluate(t, &der);
      EXPECT_NEAR(c.u, cu, 1e-12 * s0);
      EXPECT_NEAR(c.v, cv, 1e-12 * s0);
      EXPECT_NEAR(der.u, du, 1e-12 * s1);
      EXPECT_NEAR(der.v, dv, 1e-12 * s1);
    }
  }
}

TEST(NurbsCurve, CircleIsExact)
{
  const double center[3] = { 0.3, -0.2, 0.0 };
  const double x[3] = { 1, 0, 0 };
  const double y[3] = { 0, 1, 0 };
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ang(-10.0, 10.0), len(0.01, 2 * Pi);
  for (int s = 0; s < 12; ++s)
  {
    const double r = 3.7;
    const double a0 = s == 0 ? 0.0 : ang(rng);
    const double a1 = a0 + (s < 2 ? 2 * Pi : len(rng));
    const lattice::NurbsCurve3Data arc = lattice::CircularArc(center, x, y, r, a0, a1);
    NurbsCurveData d;
    d.Basis = arc.Basis;
    d.Weights = arc.Weights;
    for (std::size_t k = 0; k < arc.Weights.size(); ++k)
    {
      EXPECT_EQ(arc.Points[3 * k + 2], 0.0);
      d.Points.push_back({ arc.Points[3 * k], arc.Points[3 * k + 1] });
    }
    const NurbsCurve curve(d);
    ASSERT_EQ(curve.Error(), "");
    EXPECT_EQ(d.Basis.Degree, 2);
    EXPECT_LE(d.Points.size(), 9u);
    const bool full = a1 - a0 == 2 * Pi;
    double prev = 0.0;
    for (int k = 0; k < 1000; ++k)
    {
      const double t = curve.First() + (curve.Last() - curve.First()) * k / 999.0;
      lattice::Vec2 der;
      const lattice::Vec2 c = curve.Evaluate(t, &der);
      const double du = c.u - center[0], dv = c.v - center[1];
      EXPECT_NEAR(std::hypot(du, dv), r, 1e-14 * r);
      // Tangent perpendicular to the radius, turning counter-clockwise.
      const double dl = std::hypot(der.u, der.v);
      EXPECT_NEAR((du * der.u + dv * der.v) / (dl * r), 0.0, 1e-13);
      EXPECT_GT(du * der.v - dv * der.u, 0.0);
      // The angle from a0, in [0, 2 pi), grows monotonically up to a1 - a0.
      double phi = std::fmod(std::atan2(dv, du) - a0, 2 * Pi);
      if (phi < 0)
        phi += 2 * Pi;
      if (phi > 2 * Pi - 1e-9 && (k == 0 || !full))
        phi -= 2 * Pi; // the start, a hair below a0
      if (k == 999 && full)
        continue;
      if (k == 0)
      {
        EXPECT_NEAR(phi, 0.0, 1e-13);
      }
      EXPECT_GE(phi, prev - 1e-13);
      EXPECT_LE(phi, a1 - a0 + 1e-13);
      prev = phi;
    }
    const lattice::Vec2 end = curve.Evaluate(curve.Last());
    EXPECT_NEAR(end.u, center[0] + r * std::cos(a1), 1e-14 * r);
    EXPECT_NEAR(end.v, center[1] + r * std::sin(a1), 1e-14 * r);
    if (full) // closed exactly
    {
      EXPECT_TRUE(curve.Evaluate(curve.First()) == end);
    }
  }
}

// Revolved analytic surfaces: implicit equation and normal direction at random parameters.
struct AnalyticCase
{
  const char* Name;
  NurbsSurfaceData Data;
  // Distance residual (0 on the surface) and the outward unit normal at x.
  std::function<double(const double*)> Residual;
  std::function<void(const double*, double*)> Normal;
};

TEST(NurbsSurface, RevolvedSurfacesAreExact)
{
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> off(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial)
  {
    double a[3], e1[3], e2[3];
    RandomFrame(rng, a, e1, e2);
    const double c[3] = { off(rng), off(rng), off(rng) };
    const double axis[3] = { 2.5 * a[0], 2.5 * a[1], 2.5 * a[2] }; // not unit on purpose
    const double R = 3.0, r = 1.2, z0 = -1.5, z1 = 2.0;
    const double a0 = trial % 2 ? -0.7 : 0.0;
    const double a1 = trial % 2 ? 2.9 : 2 * Pi;
    auto local = [&](const double* x, double& rho, double& z, double* radial)
    {
      double d[3] = { x[0] - c[0], x[1] - c[1], x[2] - c[2] };
      z = Dot(d, a);
      for (int k = 0; k < 3; ++k)
        radial[k] = d[k] - z * a[k];
      rho = Norm(radial);
      for (int k = 0; k < 3; ++k)
        radial[k] /= rho;
    };
    std::vector<AnalyticCase> cases;
    {
      lattice::NurbsCurve3Data line;
      line.Basis = BSplineBasis{ 1, { 0, 0, 1, 1 } };
      for (double z : { z0, z1 })
        for (int k = 0; k < 3; ++k)
          line.Points.push_back(c[k] + R * e1[k] + z * a[k]);
      cases.push_back({ "cylinder", lattice::Revolve(line, c, axis, a0, a1),
        [&](const double* x)
        {
          double rho, z, rad[3];
          local(x, rho, z, rad);
          return (rho - R) / R;
        },
        [&](const double* x, double* n)
        {
          double rho, z;
          local(x, rho, z, n);
        } });
    }
    {
      const lattice::NurbsCurve3Data half = lattice::CircularArc(c, e1, a, R, -Pi / 2, Pi / 2);
      cases.push_back({ "sphere", lattice::Revolve(half, c, axis, a0, a1),
        [&](const double* x)
        {
          const double d[3] = { x[0] - c[0], x[1] - c[1], x[2] - c[2] };
          return (Norm(d) - R) / R;
        },
        [&](const double* x, double* n)
        {
          for (int k = 0; k < 3; ++k)
            n[k] = x[k] - c[k];
          Normalize(n);
        } });
    }
    {
      const double tc[3] = { c[0] + R * e1[0], c[1] + R * e1[1], c[2] + R * e1[2] };
      const lattice::NurbsCurve3Data circle = lattice::CircularArc(tc, e1, a, r, 0.0, 2 * Pi);
      cases.push_back({ "torus", lattice::Revolve(circle, c, axis, a0, a1),
        [&](const double* x)
        {
          double rho, z, rad[3];
          local(x, rho, z, rad);
          return (std::hypot(rho - R, z) - r) / (R + r);
        },
        [&](const double* x, double* n)
        {
          double rho, z, rad[3];
          local(x, rho, z, rad);
          for (int k = 0; k < 3; ++k)
            n[k] = x[k] - (c[k] + R * rad[k]);
          Normalize(n);
        } });
    }
    for (const AnalyticCase& ac : cases)
    {
      const NurbsSurface surf(ac.Data);
      ASSERT_EQ(surf.Error(), "") << ac.Name;
      EXPECT_TRUE(surf.IsRational());
      const lattice::Domain dom = surf.ParameterDomain();
      std::uniform_real_distribution<double> U(dom.u0, dom.u1), V(dom.v0, dom.v1);
      for (int k = 0; k < 500; ++k)
      {
        const double u = k < 4 ? (k % 2 ? dom.u1 : dom.u0) : U(rng);
        const double v = k < 4 ? (k < 2 ? dom.v0 : dom.v1) : V(rng);
        double x[3], du[3], dv[3], n[3], na[3];
        surf.Evaluate(u, v, x, du, dv);
        EXPECT_NEAR(ac.Residual(x), 0.0, 1e-13) << ac.Name << " u=" << u << " v=" << v;
        Cross(du, dv, n);
        const double nl = Norm(n);
        if (Norm(du) < 1e-3 * R)
          continue; // sphere poles: du vanishes
        for (int j = 0; j < 3; ++j)
          n[j] /= nl;
        ac.Normal(x, na);
        double cr[3];
        Cross(n, na, cr);
        EXPECT_LT(Norm(cr), 1e-12) << ac.Name << " u=" << u << " v=" << v;
        EXPECT_GT(Dot(n, na), 0.0) << ac.Name;
      }
      // Angle a0 and a1 ends: the surface starts a0 away from the profile's meridian.
      double x0[3];
      surf.Evaluate(dom.u0, 0.5 * (dom.v0 + dom.v1), x0, nullptr, nullptr);
      double rho, z, rad[3];
      local(x0, rho, z, rad);
      EXPECT_NEAR(Dot(rad, e1), std::cos(a0), 1e-13) << ac.Name;
      EXPECT_NEAR(Dot(rad, e2), std::sin(a0), 1e-13) << ac.Name;
    }
  }
}

TEST(NurbsSurface, ControlNetBoundsHold)
{
  std::mt19937 rng(77);
  for (int s = 0; s < 30; ++s)
  {
    const int p = 1 + s % 5;
    const int q = 1 + (s / 5 + 2 * s) % 5;
    const NurbsSurfaceData d = RandomSurface(rng, p, q, s % 2 == 0, (s / 2) % 2 == 0, s % 2);
    const NurbsSurface surf(d);
    ASSERT_EQ(surf.Error(), "");
    std::vector<NurbsSurface::PatchBounds> bounds;
    ASSERT_TRUE(surf.ControlNetBounds(bounds));
    int nonEmpty = 0;
    for (int k = d.U.Degree; k < d.U.NumberOfControlPoints(); ++k)
      for (int l = d.V.Degree; l < d.V.NumberOfControlPoints(); ++l)
        nonEmpty +=
          d.U.Knots[static_cast<std::size_t>(k)] < d.U.Knots[static_cast<std::size_t>(k + 1)] &&
          d.V.Knots[static_cast<std::size_t>(l)] < d.V.Knots[static_cast<std::size_t>(l + 1)];
    EXPECT_EQ(static_cast<int>(bounds.size()), nonEmpty);
    for (const auto& b : bounds)
    {
      ASSERT_LT(b.U0, b.U1);
      ASSERT_LT(b.V0, b.V1);
      if (p == 1)
      {
        EXPECT_EQ(b.Muu, 0.0);
      }
      if (q == 1)
      {
        EXPECT_EQ(b.Mvv, 0.0);
      }
      const double tol = 1e-12 * (b.Muu + b.Muv + b.Mvv + 10.0);
      // Dense samples over [U0, U1) x [V0, V1): at U1 the next patch's one-sided value applies.
      const int m = 24;
      double mx[3] = {};
      for (int j = 0; j <= m; ++j)
        for (int i = 0; i <= m; ++i)
        {
          const double u = i < m ? b.U0 + (b.U1 - b.U0) * i / m : std::nextafter(b.U1, b.U0);
          const double v = j < m ? b.V0 + (b.V1 - b.V0) * j / m : std::nextafter(b.V1, b.V0);
          double uu[3], uv[3], vv[3];
          surf.Evaluate2(u, v, nullptr, nullptr, nullptr, uu, uv, vv);
          mx[0] = std::max(mx[0], Norm(uu));
          mx[1] = std::max(mx[1], Norm(uv));
          mx[2] = std::max(mx[2], Norm(vv));
        }
      EXPECT_LE(mx[0], b.Muu + tol) << "p=" << p << " q=" << q;
      EXPECT_LE(mx[1], b.Muv + tol) << "p=" << p << " q=" << q;
      EXPECT_LE(mx[2], b.Mvv + tol) << "p=" << p << " q=" << q;
    }
  }
}

TEST(NurbsSurface, ControlNetBoundsAreTight)
{
  // Bezier patch x = u, y = v, z = u^3 + u v on [0,1]^2 (cubic in u, linear in v):
  // S_uu = (0, 0, 6u), S_uv = (0, 0, 1), S_vv = 0; the net bounds are 6, 1, 0 exactly.
  NurbsSurfaceData d;
  d.U = BSplineBasis{ 3, { 0, 0, 0, 0, 1, 1, 1, 1 } };
  d.V = BSplineBasis{ 1, { 0, 0, 1, 1 } };
  const double zu3[4] = { 0, 0, 0, 1 };      // Bernstein coefficients of u^3
  const double zuv[2][4] = { { 0, 0, 0, 0 }, // of u v: v = 0
    { 0, 1.0 / 3, 2.0 / 3, 1 } };            // v = 1
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i)
      d.Points.insert(d.Points.end(), { i / 3.0, double(j), zu3[i] + zuv[j][i] });
  const NurbsSurface surf(d);
  ASSERT_EQ(surf.Error(), "");
  std::vector<NurbsSurface::PatchBounds> b;
  ASSERT_TRUE(surf.ControlNetBounds(b));
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].Muu, 6.0, 1e-14);
  EXPECT_NEAR(b[0].Muv, 1.0, 1e-14);
  EXPECT_EQ(b[0].Mvv, 0.0);
  double uu[3], uv[3];
  surf.Evaluate2(1.0, 0.5, nullptr, nullptr, nullptr, uu, uv, nullptr);
  EXPECT_NEAR(uu[2], 6.0, 1e-13);
  EXPECT_NEAR(uv[2], 1.0, 1e-13);

  // Linear in u (degree 1) with random v dependence: Muu == 0 exactly.
  std::mt19937 rng(8);
  NurbsSurfaceData l = RandomSurface(rng, 1, 3, false, true, 0);
  const NurbsSurface ls(l);
  ASSERT_TRUE(ls.ControlNetBounds(b));
  for (const auto& pb : b)
  {
    EXPECT_EQ(pb.Muu, 0.0);
    EXPECT_GT(pb.Mvv, 0.0);
  }

  // Rational: no bounds.
  const NurbsSurface rs(RandomSurface(rng, 2, 2, true, false, 2));
  EXPECT_FALSE(rs.ControlNetBounds(b));
  EXPECT_TRUE(b.empty());
}

TEST(NurbsValidate, Messages)
{
  auto has = [](const std::string& msg, const char* word)
  { return msg.find(word) != std::string::npos; };
  EXPECT_TRUE(has(BSplineBasis{ 0, { 0, 1 } }.Validate(), "degree must be at least 1"));
  EXPECT_TRUE(has(BSplineBasis{ 2, { 0, 0, 0, 1, 1 } }.Validate(), "5 knots"));
  const std::string dec = BSplineBasis{ 2, { 0, 0, 0, 0.5, 0.4, 1, 1, 1 } }.Validate();
  EXPECT_TRUE(has(dec, "knots decrease at index 4")) << dec;
  const std::string mul = BSplineBasis{ 2, { 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1 } }.Validate();
  EXPECT_TRUE(has(mul, "knot 0.5 has multiplicity 4 > degree 2 + 1")) << mul;
  EXPECT_EQ((BSplineBasis{ 2, { 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1 } }.Validate()), "");
  EXPECT_TRUE(has(BSplineBasis{ 1, { 0, 1, 1, 1 } }.Validate(), "multiplicity 3"));
  EXPECT_TRUE(has(BSplineBasis{ 1, { 0, 1, 1, 2 } }.Validate(), "empty parameter range"));
  EXPECT_TRUE(has(BSplineBasis{ 1, { 0, 0, std::nan(""), 1 } }.Validate(), "not finite"));
  EXPECT_TRUE(has(BSplineBasis{ 16, std::vector<double>(34, 0.0) }.Validate(), "maximum"));

  // Curve: wrong knot count for its control points.
  NurbsCurveData cd;
  cd.Basis = BSplineBasis{ 2, { 0, 0, 0, 0.5, 1, 1, 1 } };
  cd.Points.assign(5, lattice::Vec2{});
  EXPECT_EQ(
    NurbsCurve(cd).Error(), "knot vector of 7 knots for 5 control points of degree 2 needs 8");
  cd.Points.resize(4);
  EXPECT_EQ(NurbsCurve(cd).Error(), "");
  cd.Weights = { 1, 2, -1, 1 };
  EXPECT_TRUE(has(NurbsCurve(cd).Error(), "weight 2 is -1"));
  cd.Weights.clear();
  cd.Points[1].v = std::nan("");
  EXPECT_TRUE(has(NurbsCurve(cd).Error(), "control point 1 is not finite"));
  EXPECT_EQ(NurbsCurve(cd).Evaluate(0.5).u, 0.0);

  // Surface.
  std::mt19937 rng(1);
  const NurbsSurfaceData good = RandomSurface(rng, 2, 3, true, false, 2);
  ASSERT_EQ(NurbsSurface(good).Error(), "");
  std::vector<std::pair<NurbsSurfaceData, const char*>> bad;
  NurbsSurfaceData d = good;
  d.U.Knots.push_back(d.U.Knots.back() + 1.0); // one knot too many for the points
  bad.push_back({ d, "knot" });
  d = good;
  d.V.Knots[4] = d.V.Knots[3] - 0.1;
  bad.push_back({ d, "V: knots decrease at index 4" });
  d = good;
  d.U.Knots.insert(d.U.Knots.begin(), d.U.Knots.front());
  bad.push_back({ d, "U: knot" }); // multiplicity 4 > 2 + 1
  d = good;
  d.Weights[5] = -0.5;
  bad.push_back({ d, "is -0.5" });
  d = good;
  d.Weights[2] = std::numeric_limits<double>::infinity();
  bad.push_back({ d, "weights must be finite" });
  d = good;
  d.Weights.pop_back();
  bad.push_back({ d, "Weights has" });
  d = good;
  d.Points[7] = std::nan("");
  bad.push_back({ d, "control point (2, 0) is not finite" });
  d = good;
  d.Points.pop_back();
  bad.push_back({ d, "Points has" });
  for (const auto& [data, word] : bad)
  {
    const NurbsSurface s(data);
    EXPECT_TRUE(has(s.Error(), word)) << "got '" << s.Error() << "' want '" << word << "'";
    double x[3] = { 1, 1, 1 }, du[3], dv[3], uu[3], uv[3], vv[3];
    s.Evaluate(0.3, 0.4, x, du, dv);
    s.Evaluate2(0.3, 0.4, x, du, dv, uu, uv, vv);
    EXPECT_EQ(x[0], 0.0);
    EXPECT_EQ(uv[2], 0.0);
    std::vector<double> us{ 0.1, 0.2 }, vs{ 0.3 }, g(6, 1.0);
    s.EvaluateGrid(us, vs, g.data(), nullptr, g.data());
    EXPECT_EQ(g[5], 0.0);
    std::vector<NurbsSurface::PatchBounds> pb;
    EXPECT_FALSE(s.ControlNetBounds(pb));
    s.ParameterDomain();
  }
  const std::string mulMsg = NurbsSurface(bad[2].first).Error();
  EXPECT_TRUE(has(mulMsg, "multiplicity 4")) << mulMsg;
  // Degenerate inputs of the constructions give invalid, not crashing, surfaces.
  const double o[3] = { 0, 0, 0 }, zero[3] = { 0, 0, 0 }, x[3] = { 1, 0, 0 }, y[3] = { 0, 1, 0 };
  EXPECT_NE(
    NurbsSurface(lattice::Revolve(lattice::CircularArc(o, x, y, 1, 0, 1), o, zero, 0, 1)).Error(),
    "");
  EXPECT_NE(
    NurbsCurve(NurbsCurveData{ lattice::CircularArc(o, x, y, 1, 1, 1).Basis, {}, {} }).Error(), "");
}
