"""The wrapped package (on PYTHONPATH) in pvpython or python3: the triangulator as an ordinary
VTK class, trims from numpy arrays, and bad input reaching the Python caller: an error event
and an empty output, `update` raising MeshingError with the filter's message and turning its
warnings into Python warnings, and array arguments of the wrong length refused.

Usage: python test_python_module.py
"""
import math
import sys
import warnings

import numpy as np
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkRegularPolygonSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import latticetriangulation as lt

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


def raised(mesh):
    """The MeshingError lt.update(mesh) raises, or None."""
    try:
        lt.update(mesh)
    except lt.MeshingError as error:
        return error
    return None


def torus_mesher(trims=None):
    mesh = lt.vtkTrimmedSurfaceTriangulator()
    mesh.SetParametricFunction(vtkParametricTorus())
    if trims is not None:
        mesh.SetInputData(trims)
    mesh.SetTrimCoordinatesToNormalized()
    return mesh


# Every class is there and is a VTK object.
for name in ("vtkTrimmedSurfaceTriangulator", "vtkParametricNURBSSurface", "vtkParametricPlane",
             "vtkParametricFunctionCatalog"):
    check(hasattr(lt, name), "class " + name)

# A trimmed torus: a disk with a hole, in normalised (u, v).
trims = loops_polydata([circle(0.5, 0.5, 0.4, 200), circle(0.5, 0.5, 0.15, 80)])
t = torus_mesher(trims)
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

# Bad input: a trim point that is not a number.
bad = loops_polydata([np.array([[0.1, 0.1], [0.9, 0.1], [float("nan"), 0.9]])])


# update(): a good mesh is returned, as the filter's output.
good = torus_mesher(trims)
check(lt.update(good) is good.GetOutput() and good.GetOutput().GetNumberOfPolys() == triangles,
      "update returns the output")

# update(): the filter's own error message, without VTK's prefix, in the exception.
error = raised(torus_mesher(bad))
check(error is not None and error.messages == ["trim loop 0 has a NaN or infinite coordinate"],
      "MeshingError for a NaN trim point: %r" % (error and error.messages))
check(error is not None and str(error).startswith("vtkTrimmedSurfaceTriangulator: trim loop 0"),
      "MeshingError text names the class and the problem: %s" % error)
nothing = lt.vtkTrimmedSurfaceTriangulator()
error = raised(nothing)
check(error is not None and error.messages[0].startswith("No parametric function"),
      "MeshingError without a parametric function: %s" % error)
check(nothing.GetOutput().GetNumberOfPolys() == 0, "empty output without a parametric function")
nurbs = lt.vtkParametricNURBSSurface()
nurbs.SetNumberOfControlPoints(3, 3)  # the default patch's knots need 7 x 7
mesh = lt.vtkTrimmedSurfaceTriangulator()
mesh.SetParametricFunction(nurbs)
error = raised(mesh)
check(error is not None and error.messages[0].startswith("The NURBS surface is invalid"),
      "MeshingError for an invalid NURBS net: %s" % error)
# An input that fails: raised too, though the filter itself reported nothing.
reader = vtkXMLPolyDataReader()
reader.SetFileName("/nonexistent/trims.vtp")
mesh = torus_mesher()
mesh.SetInputConnection(reader.GetOutputPort())
error = raised(mesh)
check(error is not None and error.messages == [], "MeshingError for a failed input: %s" % error)
check(error is not None and "an input's update failed" in str(error),
      "MeshingError says the input failed: %s" % error)

# Without update(): Update(0, None) returns 0 when the update fails, an observer declared with
# calldata_type receives the filter's message text, and the output is empty.
texts = []


@calldata_type(VTK_STRING)
def on_error(caller, event, text):
    texts.append(text)


plain = torus_mesher(bad)
plain.AddObserver(vtkCommand.ErrorEvent, on_error)
check(plain.Update(0, None) == 0, "Update(0, None) returns 0 for a NaN trim point")
check(len(texts) == 1 and "trim loop 0 has a NaN or infinite coordinate" in texts[0],
      "the error observer receives the message: %s" % texts)
check(plain.GetOutput().GetNumberOfPolys() == 0, "empty output for a NaN trim point")
plain.SetInputData(trims)
check(plain.Update(0, None) == 1, "Update(0, None) returns 1 once the input is good")

# A warning raised as an error (warnings.simplefilter("error", ...)) does not hide a failure:
# the MeshingError comes first and carries the warnings.
with warnings.catch_warnings():
    warnings.simplefilter("error", lt.MeshingWarning)
    crossing = loops_polydata([np.array([[0.1, 0.1], [0.9, 0.9], [0.9, 0.1], [0.1, 0.9]]),
                               np.array([[0.2, 0.2], [0.3, 0.2], [float("inf"), 0.3]])])
    try:
        lt.update(torus_mesher(crossing))
        check(False, "a NaN loop beside a crossing one fails")
    except lt.MeshingError as failure:
        check(failure.messages == ["trim loop 1 has a NaN or infinite coordinate"],
              "the failure's message: %s" % failure.messages)
    except lt.MeshingWarning as warning:
        check(False, "a warning hid the failure: %s" % warning)

# The CAD reader, where it is built: an unreadable file raises MeshingError naming it.
if hasattr(lt, "vtkCADReader"):
    cad = lt.vtkCADReader()
    cad.SetFileName("/nonexistent/part.step")
    error = raised(cad)
    check(error is not None and "/nonexistent/part.step" in str(error),
          "MeshingError naming an unreadable CAD file: %s" % error)

# update(): warnings become Python warnings and the mesh is made from the rest. A polygon
# source's default output is the loop twice (polygon and polyline): they cancel.
polygon = vtkRegularPolygonSource()
polygon.SetCenter(0.5, 0.5, 0.0)
polygon.SetRadius(0.3)
mesh = torus_mesher()
mesh.SetInputConnection(polygon.GetOutputPort())
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    output = lt.update(mesh)
texts = [str(w.message) for w in caught if issubclass(w.category, lt.MeshingWarning)]
check(any("even-odd rule" in t for t in texts) and any("zero area" in t for t in texts),
      "warnings for a loop given twice: %s" % texts)
check(output.GetNumberOfPolys() == 0, "a loop given twice bounds nothing")
polygon.GeneratePolylineOff()
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    output = lt.update(mesh)
ours = [w for w in caught if issubclass(w.category, lt.MeshingWarning)]
check(not ours and output.GetNumberOfPolys() > 0, "one loop: a mesh and no warning: %s" % ours)
check(mesh.HasObserver(vtkCommand.ErrorEvent) == 0 and mesh.HasObserver(vtkCommand.WarningEvent) == 0,
      "update leaves no observer behind")

# Arrays of the wrong length are refused before they reach C++ (size hints).
for call, args in ((nurbs.SetKnotsU, (10, [0.0] * 8)), (nurbs.SetKnotsV, (3, [0.0] * 4)),
                   (nurbs.SetToSurfaceOfRevolution, (3, [1.0, 0.0, 1.0, 1.0], math.pi))):
    try:
        call(*args)
        check(False, "%s refuses an array of the wrong length" % call.__name__)
    except TypeError:
        pass

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("python module: all checks passed")
