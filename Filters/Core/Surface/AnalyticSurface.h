// The elementary surfaces of CAD models (planes, cylinders, cones, spheres, tori), evaluated
// exactly in their own parameters, as OCCT's ElSLib does: a face keeps the (u,v) curves of
// its file, no NURBS conversion.
#ifndef LatticeTriangulation_AnalyticSurface_h
#define LatticeTriangulation_AnalyticSurface_h

#include "Lattice.h"
#include "Surface.h"

#include <array>
#include <string>

namespace lattice
{

/// One elementary surface in a frame (Origin; XAxis, YAxis, ZAxis unit and orthogonal, the
/// frame may be left-handed), with C(u) = cos u X + sin u Y:
///   Plane     S = O + u X + v Y
///   Cylinder  S = O + R C(u) + v Z
///   Cone      S = O + (R + v sin a) C(u) + v cos a Z      (a = SemiAngle, |a| < pi/2)
///   Sphere    S = O + R cos v C(u) + R sin v Z
///   Torus     S = O + (R + r cos v) C(u) + r sin v Z      (r = MinorRadius)
/// Range: the part of the (u,v) plane the face uses (its loops' bounds); these surfaces are
/// unbounded or periodic, so it is what ParameterDomain() gives.
struct AnalyticSurfaceData
{
  enum class Kind
  {
    None,
    Plane,
    Cylinder,
    Cone,
    Sphere,
    Torus
  };
  Kind Type = Kind::None;
  std::array<double, 3> Origin{ { 0.0, 0.0, 0.0 } };
  std::array<double, 3> XAxis{ { 1.0, 0.0, 0.0 } };
  std::array<double, 3> YAxis{ { 0.0, 1.0, 0.0 } };
  std::array<double, 3> ZAxis{ { 0.0, 0.0, 1.0 } };
  double Radius = 0.0;
  double MinorRadius = 0.0;
  double SemiAngle = 0.0;
  Domain Range;
};

/// The kind's name ("Plane", ..., "Torus"; "None"), and back (Kind::None for other names).
const char* AnalyticKindName(AnalyticSurfaceData::Kind kind);
AnalyticSurfaceData::Kind AnalyticKindFromName(const std::string& name);

class AnalyticSurface : public Surface
{
public:
  /// An invalid surface (see Error()) evaluates to the origin.
  explicit AnalyticSurface(const AnalyticSurfaceData& data);
  /// Empty when the data is a valid surface, else what is wrong (kind, axes not unit and
  /// orthogonal, radii, angle, range not finite or empty).
  const std::string& Error() const { return this->Message; }
  const AnalyticSurfaceData& Data() const { return this->D; }
  Domain ParameterDomain() const { return this->D.Range; }

  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override;
  bool HasSecondDerivatives() const override { return true; }
  void EvaluateSecond(
    double u, double v, double duu[3], double duv[3], double dvv[3]) const override;
  /// Exact bounds over the range, one cell (the radii of curvature are constant or bounded
  /// by the radii: |S_uu| <= R + r, |S_uv| <= r, |S_vv| <= r for a torus, ...).
  bool SecondDerivativeBounds(SecondDerivativeGrid& out) const override;
  /// From the normal curvatures (n . S_uu, n . S_uv, n . S_vv; the cross term of these
  /// parametrisations is tangential, so the bound cut across a cone's or torus's cells is the
  /// sagitta's alone), per eighth of the v range, plus what the normal turns within a cell
  /// times the tangential parts, plus the second-order error of sliding the flat triangle's
  /// tangential offset back onto the surface (README, Accuracy). A piece where that is no
  /// smaller than the same-(u,v) bound (near a pole) takes that one.
  bool DistanceBounds(double hu, double hv, SecondDerivativeGrid& out) const override;
  /// Closed form: to the plane, the cylinder's or sphere's radius, the cone's generator line
  /// or the torus's tube circle in the half-plane through p (both sheets of a cone or of a
  /// spindle torus).
  bool DistanceTo(const double p[3], double& distance) const override;
  /// Few: the surfaces vary smoothly at most once per quarter turn.
  int SuggestedSamples(bool alongV) const override;

private:
  AnalyticSurfaceData D;
  std::string Message;
};

} // namespace lattice

#endif
