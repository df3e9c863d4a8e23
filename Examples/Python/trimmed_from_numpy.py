# A torus trimmed by Data/disk-with-holes.vtp, meshed by the wrapped VTK classes. Run with the
# package on PYTHONPATH (README "Python (VTK classes)"); prints the triangle count.
import os

import latticetriangulation as lt
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")
trims = vtkXMLPolyDataReader()
trims.SetFileName(os.path.join(data, "disk-with-holes.vtp"))
mesh = lt.vtkTrimmedSurfaceTriangulator()
mesh.SetParametricFunction(vtkParametricTorus())
mesh.SetInputConnection(trims.GetOutputPort())
mesh.SetTrimCoordinatesToNormalized()
mesh.SetResolution(128, 96)
failed = []
mesh.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: failed.append(event))
mesh.Update()
if failed or mesh.GetOutput().GetNumberOfPolys() == 0:
    raise SystemExit("meshing failed")
print(mesh.GetOutput().GetNumberOfPolys(), "triangles")
