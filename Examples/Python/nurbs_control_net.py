# A NURBS surface from a control net made with numpy: a wavy sheet, cubic in u and quadratic in
# v, with one raised and weighted control point; trimmed by a 64-gon from vtkmodules and meshed
# so that it stays within 1e-3 of the surface (the lattice density follows from the tolerance).
import numpy as np
from vtkmodules.vtkFiltersSources import vtkRegularPolygonSource

import latticetriangulation as lt

nu, nv, degree_u, degree_v = 7, 5, 3, 2
x, y = np.meshgrid(np.linspace(0.0, 2.0, nu), np.linspace(0.0, 1.0, nv), indexing="ij")
z = 0.2 * np.sin(np.pi * x) * np.cos(np.pi * y)
weights = np.ones((nu, nv))
z[3, 2], weights[3, 2] = 0.6, 4.0  # a bump: the surface is pulled towards this point


def clamped_knots(count, degree):
    """Uniform knots repeated degree + 1 times at the ends: the surface meets the net's corners."""
    return np.concatenate([np.zeros(degree), np.linspace(0.0, 1.0, count - degree + 1),
                           np.ones(degree)])


surface = lt.vtkParametricNURBSSurface()
surface.SetDegreeU(degree_u)
surface.SetDegreeV(degree_v)
surface.SetKnotsU(nu + degree_u + 1, clamped_knots(nu, degree_u))  # the domain: [0, 1] x [0, 1]
surface.SetKnotsV(nv + degree_v + 1, clamped_knots(nv, degree_v))
surface.SetNumberOfControlPoints(nu, nv)
for i in range(nu):
    for j in range(nv):
        surface.SetControlPoint(i, j, x[i, j], y[i, j], z[i, j], weights[i, j])
if surface.GetErrorMessage():  # e.g. a knot vector that does not fit the net
    raise SystemExit(surface.GetErrorMessage())

trim = vtkRegularPolygonSource()  # a loop in (u, v): one polygon, no second copy as a polyline
trim.SetCenter(0.5, 0.5, 0.0)
trim.SetRadius(0.45)
trim.SetNumberOfSides(64)
trim.GeneratePolylineOff()

mesh = lt.vtkTrimmedSurfaceTriangulator()
mesh.SetParametricFunction(surface)
mesh.SetInputConnection(trim.GetOutputPort())
mesh.SetChordalTolerance(1e-3)
mesh.GenerateChordalDeviationOn()  # measure it: cell array "ChordalDeviation"
output = lt.update(mesh)
largest, mean = mesh.GetMeasuredDeviation()
print("%d triangles on a %d x %d lattice, chordal deviation at most %.2e (mean %.2e)"
      % ((output.GetNumberOfPolys(),) + mesh.GetResolutionUsed() + (largest, mean)))
if not 0.0 < largest <= mesh.GetChordalTolerance():
    raise SystemExit("the mesh is not within the tolerance")
