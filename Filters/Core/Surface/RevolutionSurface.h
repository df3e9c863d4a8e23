// Surfaces of revolution about z, scaled in x and y: VTK's torus (f(v) sin u, f(v) cos u, g(v)),
// f = R + r cos v, g = r sin v, and ellipsoid (X f(v) cos u, Y f(v) sin u, g(v)), f = sin v,
// g = Z cos v. Their u and v parts separate, so a lattice row costs one sin/cos of v and one sincos
// of u per point instead of four trigonometric calls behind a virtual call (EvaluateRow). The
// arithmetic follows VTK's Evaluate operation for operation, so points and derivatives are
// bitwise VTK's.
#ifndef LatticeTriangulation_RevolutionSurface_h
#define LatticeTriangulation_RevolutionSurface_h

#include "Surface.h"

namespace lattice
{

class RevolutionSurface : public Surface
{
public:
  enum class Profile
  {
    Torus,    // (f sin u, f cos u, g): f = R + r cos v, g = r sin v
    Ellipsoid // (X f cos u, Y f sin u, g): f = sin v, g = Z cos v
  };
  /// vtkParametricTorus(RingRadius R, CrossSectionRadius r).
  static RevolutionSurface Torus(double ringRadius, double crossSectionRadius);
  /// vtkParametricEllipsoid(XRadius, YRadius, ZRadius).
  static RevolutionSurface Ellipsoid(double x, double y, double z);

  void Evaluate(double u, double v, double p[3], double du[3], double dv[3]) const override;
  bool HasFastRows() const override { return true; }
  void EvaluateRow(
    double v, Span<const double> us, double* points, double* du, double* dv) const override;

private:
  RevolutionSurface(Profile profile, double x, double y, double a, double b);
  // f(v), f'(v), g(v), g'(v), as VTK computes them.
  void ProfileAt(double v, double& f, double& df, double& g, double& dg) const;

  Profile Kind;
  double X, Y; // scale of x and y (1 for the torus)
  double A, B; // torus: R, r; ellipsoid: Z, unused
};

} // namespace lattice

#endif
