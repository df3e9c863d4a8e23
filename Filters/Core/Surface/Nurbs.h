// NURBS geometry: B-spline basis functions, rational B-spline surfaces S(u,v) and curves
// C(t) in the (u,v) plane (trim curves), with exact derivatives, and evaluation on a
// tensor-product grid (lattice nodes) with the basis computed once per grid column and row.
#ifndef LatticeTriangulation_Nurbs_h
#define LatticeTriangulation_Nurbs_h

#include "Geometry.h"
#include "Surface.h"

#include <string>
#include <vector>

namespace lattice
{

/// A B-spline basis: degree p and a non-decreasing knot vector of n + p + 1 knots for n
/// control points. Clamped and unclamped knot vectors and interior multiplicities up to p are
/// allowed; the parameter range is [knots[p], knots[n]].
struct BSplineBasis
{
  int Degree = 0;
  std::vector<double> Knots;

  int NumberOfControlPoints() const
  {
    return static_cast<int>(this->Knots.size()) - this->Degree - 1;
  }
  double First() const { return this->Knots[static_cast<std::size_t>(this->Degree)]; }
  double Last() const
  {
    return this->Knots[static_cast<std::size_t>(this->NumberOfControlPoints())];
  }
  /// Empty when valid, else what is wrong ("knot vector of 7 knots for 5 control points of
  /// degree 2 needs 8", "knots decrease at index 3", "knot 0.5 has multiplicity 4 > degree 2
  /// + 1", "degree must be at least 1", "empty parameter range").
  std::string Validate() const;
  /// The knot span index k with Knots[k] <= t < Knots[k+1], p <= k <= n - 1; t is clamped to
  /// the parameter range and t == Last() gives the last non-empty span.
  int Span(double t) const;
  /// The p + 1 non-zero basis functions at t in span k and their derivatives up to order
  /// `order` (<= p; higher ones are 0): ders[d * (p + 1) + r] = d^d N_{k-p+r,p}(t) / dt^d.
  /// (Piegl & Tiller, algorithm A2.3.) ders must hold (order + 1) * (p + 1) values.
  void DerivativeBasis(int span, double t, int order, double* ders) const;
};

/// A (rational) B-spline surface. Control point (i, j), 0 <= i < NU, 0 <= j < NV, is
/// Points[3 * (j * NU + i) + c] with weight Weights[j * NU + i] (all 1 or Weights empty:
/// polynomial). U is the first parameter.
struct NurbsSurfaceData
{
  BSplineBasis U;
  BSplineBasis V;
  std::vector<double> Points;
  std::vector<double> Weights;
};

class NurbsSurface : public Surface
{
public:
  /// An invalid surface (see Error()) evaluates to 0 everywhere.
  explicit NurbsSurface(NurbsSurfaceData data);
  /// Empty when the data is a valid surface, else a message naming the problem (knot
  /// vectors, number of points/weights, non-positive or non-finite weights, NaN/Inf points).
  const std::string& Error() const { return this->Message; }
  bool IsRational() const { return this->Rational; }
  const NurbsSurfaceData& Data() const { return this->D; }
  /// The parameter domain [U.First(), U.Last()] x [V.First(), V.Last()].
  Domain ParameterDomain() const;

  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override;
  bool HasSecondDerivatives() const override { return true; }
  void EvaluateSecond(
    double u, double v, double duu[3], double duv[3], double dvv[3]) const override;
  /// The control-net bounds (polynomial surfaces only).
  bool SecondDerivativeBounds(SecondDerivativeGrid& out) const override;
  /// At interior knots of multiplicity >= the degree: the largest difference between the
  /// one-sided first derivatives, sampled at 65 points along the knot line, + 10 %.
  void DerivativeJumps(double& ju, double& jv) const override;
  /// Eight samples per knot span.
  int SuggestedSamples(bool alongV) const override;
  bool HasFastRows() const override { return this->Message.empty(); }
  void EvaluateRow(
    double v, Span<const double> us, double* points, double* du, double* dv) const override;
  /// Position, first and second derivatives (each 3 values; any may be null).
  void Evaluate2(double u, double v, double p[3], double du[3], double dv[3], double duu[3],
    double duv[3], double dvv[3]) const;
  /// Positions and first derivatives at all grid points (us[i], vs[j]), i fastest:
  /// out[3 * (j * us.size() + i)]; the basis is evaluated once per us[i] and once per vs[j].
  /// Any output may be null.
  void EvaluateGrid(
    Span<const double> us, Span<const double> vs, double* points, double* du, double* dv) const;

  /// Bounds of the second derivatives over one knot-span patch [U0,U1] x [V0,V1].
  struct PatchBounds
  {
    double U0, U1, V0, V1;
    double Muu, Muv, Mvv; // max |S_uu|, |S_uv|, |S_vv| over the patch
  };
  /// For polynomial surfaces: per non-empty knot-span patch, bounds from the control nets of
  /// the derivative surfaces S_uu, S_uv, S_vv (themselves B-splines; convex hull property),
  /// so they are guaranteed. Returns false (and leaves `out` empty) for rational surfaces.
  bool ControlNetBounds(std::vector<PatchBounds>& out) const;

private:
  NurbsSurfaceData D;
  std::string Message;
  bool Rational = false;
};

/// A (rational) B-spline curve in the (u,v) plane: control point k is Points[k] with weight
/// Weights[k] (empty: all 1).
struct NurbsCurveData
{
  BSplineBasis Basis;
  std::vector<Vec2> Points;
  std::vector<double> Weights;
};

class NurbsCurve
{
public:
  explicit NurbsCurve(NurbsCurveData data);
  const std::string& Error() const { return this->Message; }
  const NurbsCurveData& Data() const { return this->D; }
  double First() const { return this->D.Basis.First(); }
  double Last() const { return this->D.Basis.Last(); }
  /// Point and first derivative at t (derivative may be null).
  Vec2 Evaluate(double t, Vec2* derivative = nullptr) const;

private:
  NurbsCurveData D;
  std::string Message;
  bool Rational = false;
};

/// A (rational) B-spline curve in 3D: control point k is Points[3k..3k+2], weight Weights[k]
/// (empty: all 1). Used as the profile of surfaces of revolution.
struct NurbsCurve3Data
{
  BSplineBasis Basis;
  std::vector<double> Points;
  std::vector<double> Weights;
};

/// An exact circular arc of radius r about `center` in the plane spanned by the unit,
/// orthogonal vectors x and y, from angle a0 to a1 (radians, a0 < a1 <= a0 + 2 pi): rational
/// quadratic with one segment per quarter turn or less (Piegl & Tiller A7.1).
NurbsCurve3Data CircularArc(
  const double center[3], const double x[3], const double y[3], double r, double a0, double a1);

/// The surface swept by revolving `profile` about the axis through `origin` with direction
/// `axis` (need not be unit) from angle a0 to a1 (radians, a0 < a1 <= a0 + 2 pi), exactly:
/// u runs around the axis (rational quadratic, CircularArc's knots), v is the profile's
/// parameter (Piegl & Tiller A8.1). The weights are the products of the arc's and the profile's.
NurbsSurfaceData Revolve(const NurbsCurve3Data& profile, const double origin[3],
  const double axis[3], double a0, double a1);

} // namespace lattice

#endif
