# A torus trimmed by loops made from numpy arrays of (u, v): a square with a round hole, in
# normalised [0,1]^2 coordinates. The mesh is exact in (u, v): its area there is the loops'.
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

import latticetriangulation as lt


def loops_to_polydata(loops):
    """One polygon per (n, 2) array of (u, v); the loop closes by itself."""
    uv = np.concatenate(loops)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.column_stack([uv, np.zeros(len(uv))]), deep=True))
    offsets = np.cumsum([0] + [len(loop) for loop in loops]).astype(np.int64)
    polygons = vtkCellArray()
    polygons.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                     numpy_to_vtkIdTypeArray(np.arange(len(uv), dtype=np.int64), deep=True))
    loops_data = vtkPolyData()
    loops_data.SetPoints(points)
    loops_data.SetPolys(polygons)
    return loops_data


square = np.array([[0.1, 0.1], [0.9, 0.1], [0.9, 0.9], [0.1, 0.9]])
angles = np.linspace(0.0, 2.0 * np.pi, 100, endpoint=False)
hole = np.column_stack([0.5 + 0.25 * np.cos(angles), 0.5 + 0.25 * np.sin(angles)])

mesh = lt.vtkTrimmedSurfaceTriangulator()
mesh.SetParametricFunction(vtkParametricTorus())
mesh.SetInputData(loops_to_polydata([square, hole]))
mesh.SetTrimCoordinatesToNormalized()
mesh.SetResolution(128, 96)
mesh.GenerateParametricCoordinatesOn()  # point array "UV": each point's (u, v)
output = lt.update(mesh)  # raises lt.MeshingError with the filter's message on bad input

uv = vtk_to_numpy(output.GetPointData().GetArray("UV"))
a, b, c = uv[vtk_to_numpy(output.GetPolys().GetConnectivityArray()).reshape(-1, 3).T]
doubled = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
area = 0.5 * np.abs(doubled).sum() / (2.0 * np.pi) ** 2  # the torus's domain: [0, 2 pi]^2
loops_area = 0.8 ** 2 - 50 * np.sin(2.0 * np.pi / 100) * 0.25 ** 2
print("%d triangles, normalised (u,v) area %.12f (loops: %.12f)"
      % (output.GetNumberOfPolys(), area, loops_area))
if abs(area - loops_area) > 1e-9:
    raise SystemExit("the mesh's (u,v) area is not the loops'")
