// Ready-made NURBS surfaces: exact analytic shapes as rational B-splines and a free-form
// bicubic patch, for presets, examples and tests.
#ifndef LatticeTriangulation_NurbsShapes_h
#define LatticeTriangulation_NurbsShapes_h

#include "Nurbs.h"

namespace lattice
{

/// A clamped uniform knot vector for `count` control points of degree `degree` over [0, 1].
std::vector<double> ClampedUniformKnots(int count, int degree);

/// Sphere of radius r about the origin: u in [0, 1] once around z, v in [0, 1] from the south
/// to the north pole (the shapes' parameters all run over [0, 1]).
NurbsSurfaceData NurbsSphere(double r);
/// Torus about z: major radius R, minor r; u around z, v around the tube.
NurbsSurfaceData NurbsTorus(double R, double r);
/// Cylinder about z of radius r from z = 0 to z = h.
NurbsSurfaceData NurbsCylinder(double r, double h);
/// The profile, control points (x = distance from the z axis, z = height) of a clamped
/// uniform B-spline of degree min(3, count - 1), revolved about z from 0 to `angle` radians.
NurbsSurfaceData NurbsRevolution(const std::vector<double>& xz, double angle);
/// A smooth free-form bicubic patch over [0,1]^2: 7 x 7 control points (4 x 4 spans) with
/// heights of a few bumps.
NurbsSurfaceData NurbsBicubicPatch();

} // namespace lattice

#endif
