# A CAD model (STEP, IGES or BREP, read through OCCT) meshed watertight within 1e-3 of its size
# and written as STL:  pvpython cad_model_to_stl.py MODEL.step [OUT.stl]  (default: MODEL.stl
# in the current folder). The CAD reader is built with ParaView and OCCT: use pvpython.
import os
import sys

from vtkmodules.vtkIOGeometry import vtkSTLWriter

import latticetriangulation as lt

if len(sys.argv) < 2:
    raise SystemExit("usage: cad_model_to_stl.py MODEL.step|.stp|.iges|.igs|.brep [OUT.stl]")
model = sys.argv[1]
stl = sys.argv[2] if len(sys.argv) > 2 else os.path.splitext(os.path.basename(model))[0] + ".stl"

reader = lt.vtkCADReader()
reader.SetFileName(model)
lt.update(reader)  # raises lt.MeshingError naming the file if it cannot be read
mesh = lt.vtkTrimmedSurfaceTriangulator()
mesh.SetInputConnection(reader.GetOutputPort())
mesh.SetRelativeTolerance(1e-3)  # chordal tolerance: 1e-3 of the model's bounding-box diagonal
mesh.SharedPointsOn()  # one point per location: a closed solid's mesh has no boundary edge
output = lt.update(mesh)
writer = vtkSTLWriter()
writer.SetInputData(output)
writer.SetFileName(stl)
writer.Write()
if writer.GetErrorCode():  # VTK's writers report failure only so
    raise SystemExit("could not write " + stl)
print("%d faces, %d triangles, %d boundary edges: %s"
      % (reader.GetNumberOfFaces(), output.GetNumberOfPolys(), mesh.GetNumberOfBoundaryEdges(), stl))
