# The plugin in ParaView's Python (pvpython, or pvbatch): load it, mesh a torus trimmed by
# Data/disk-with-holes.vtp, colour it by its normals' z and save a screenshot. Arguments, both
# optional: the plugin file (default: this checkout's build) and the PNG (default torus.png).
import os
import sys

from paraview.simple import *

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
plugin = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    root, "build", "lib", "paraview-plugins", "LatticeTriangulation", "LatticeTriangulation.so")
png = sys.argv[2] if len(sys.argv) > 2 else "torus.png"

LoadPlugin(plugin, remote=False, ns=globals())
trims = XMLPolyDataReader(FileName=[os.path.join(root, "Data", "disk-with-holes.vtp")])
mesh = TrimmedSurfaceTriangulator(Input=trims)  # defined by LoadPlugin
mesh.ParametricFunction = "Torus"  # the names shown in the GUI list
mesh.TrimCoordinates = "Normalized [0,1]"
mesh.Resolution = [128, 96]
mesh.UpdatePipeline()
triangles = mesh.GetDataInformation().GetNumberOfCells()
if triangles == 0:  # bad input: the error is printed and the output is empty
    raise SystemExit("meshing failed")
display = Show(mesh)
ColorBy(display, ("POINTS", "Normals", "Z"))
if not SaveScreenshot(png, ImageResolution=[800, 600]):
    raise SystemExit("could not save " + png)
print("%d triangles: %s" % (triangles, png))
