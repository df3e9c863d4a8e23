"""The wrapped package in pvpython: the triangulator as an ordinary VTK class, trims from numpy
arrays, and bad input reaching the Python caller as an error event and an empty output.

Usage: pvpython test_python_module.py PYTHON_PACKAGE_DIR
"""
import math
import sys

sys.path.insert(0, sys.argv[1])

import numpy as np  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray  # noqa: E402
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus  # noqa: E402
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402

import latticetriangulation as lt  # noqa: E402

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def loops_polydata(loops):
    """A polydata of closed polylines, one per (n, 2) array of normalised (u, v)."""
    xyz = np.vstack([np.column_stack([loop, np.zeros(len(loop))]) for loop in loops])
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz), deep=True))
    offsets = np.cumsum([0] + [len(loop) for loop in loops])
    lines = vtkCellArray()
    lines.SetData(numpy_to_vtkIdTypeArray(offsets.astype(np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(np.arange(offsets[-1], dtype=np.int64), deep=True))
    trims = vtkPolyData()
    trims.SetPoints(points)
    trims.SetLines(lines)
    return trims


def circle(cu, cv, r, n):
    a = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    return np.column_stack([cu + r * np.cos(a), cv + r * np.sin(a)])


# Every class is there and is a VTK object.
for name in ("vtkTrimmedSurfaceTriangulator", "vtkParametricNURBSSurface", "vtkParametricPlane",
             "vtkParametricFunctionCatalog"):
    check(hasattr(lt, name), "class " + name)

# A trimmed torus: a disk with a hole, in normalised (u, v).
trims = loops_polydata([circle(0.5, 0.5, 0.4, 200), circle(0.5, 0.5, 0.15, 80)])
t = lt.vtkTrimmedSurfaceTriangulator()
t.SetParametricFunction(vtkParametricTorus())
t.SetInputData(trims)
t.SetTrimCoordinatesToNormalized()
t.SetResolution(64, 64)
t.Update()
mesh = dsa.WrapDataObject(t.GetOutput())
triangles = t.GetOutput().GetNumberOfPolys()
check(triangles > 2 * 64 * 64 * 0.3, "trimmed torus triangles: %d" % triangles)
normals = mesh.PointData["Normals"]
check(normals is not None and normals.shape == (t.GetOutput().GetNumberOfPoints(), 3),
      "Normals array")
lengths = np.linalg.norm(np.asarray(normals), axis=1)
check(np.allclose(lengths, 1.0, atol=1e-5), "unit normals")
# The (u, v) area of the region, from the mesh's parametric coordinates: pi (0.4^2 - 0.15^2)
# of the unit square, to the polygons' accuracy.
t.GenerateParametricCoordinatesOn()
t.Update()
uv = np.asarray(dsa.WrapDataObject(t.GetOutput()).PointData["UV"])
cells = dsa.WrapDataObject(t.GetOutput()).Polygons.reshape(-1, 4)[:, 1:]
domain = [0.0, 2.0 * math.pi, 0.0, 2.0 * math.pi]
a, b, c = uv[cells[:, 0]], uv[cells[:, 1]], uv[cells[:, 2]]
area = 0.5 * np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) -
                    (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])).sum()
area /= (domain[1] - domain[0]) * (domain[3] - domain[2])
expected = 200 / 2 * math.sin(2 * math.pi / 200) * 0.4 ** 2 - 80 / 2 * math.sin(
    2 * math.pi / 80) * 0.15 ** 2
check(abs(area - expected) < 1e-9, "(u,v) area %.12f, polygons %.12f" % (area, expected))

# Bad input: a trim point that is not a number. The error reaches Python through an observer,
# the output is empty.
errors = []
bad = loops_polydata([np.array([[0.1, 0.1], [0.9, 0.1], [float("nan"), 0.9]])])
t2 = lt.vtkTrimmedSurfaceTriangulator()
t2.SetParametricFunction(vtkParametricTorus())
t2.SetInputData(bad)
t2.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
t2.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
t2.Update()
check(len(errors) > 0, "an error event for a NaN trim point")
check(t2.GetOutput().GetNumberOfPolys() == 0, "empty output for a NaN trim point")

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("python module: all checks passed")
