# A trimmed torus meshed in pieces under MPI, one band of lattice rows per rank, written as one
# .pvtp with a piece per rank:  mpiexec -n 2 pvbatch mesh_in_pieces.py [PLUGIN] [OUT.pvtp]
# (defaults: this checkout's build, torus.pvtp). The pieces together are the serial mesh.
import os
import sys

from paraview.simple import *

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
plugin = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    root, "build", "lib", "paraview-plugins", "LatticeTriangulation", "LatticeTriangulation.so")
out = sys.argv[2] if len(sys.argv) > 2 else "torus.pvtp"

LoadPlugin(plugin, remote=True, ns=globals())  # remote: every rank of the data server
trims = XMLPolyDataReader(FileName=[os.path.join(root, "Data", "disk-with-holes.vtp")])
mesh = TrimmedSurfaceTriangulator(Input=trims, ParametricFunction="Torus",
                                  Resolution=[1000, 1000], TrimCoordinates="Normalized [0,1]")
SaveData(out, proxy=mesh)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("%d triangles in %d pieces: %s" % (mesh.GetDataInformation().GetNumberOfCells(), ranks, out))
