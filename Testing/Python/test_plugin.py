"""pvpython: load the plugin by path, run the filter on a sample, check its output."""
import os
import sys

from paraview.simple import (LoadPlugin, XMLMultiBlockDataReader, XMLPolyDataReader,
                             servermanager)

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

reader = XMLPolyDataReader(FileName=[os.path.join(data, "disk-with-holes.vtp")])
f = TrimmedSurfaceTriangulator(Input=reader)  # noqa: F821 (defined by LoadPlugin)
f.ParametricFunction = "Torus"
f.Resolution = [40, 30]
f.TrimCoordinates = "Normalized [0,1]"
f.UpdatePipeline()
mesh = servermanager.Fetch(f)

failures = []
if mesh.GetNumberOfCells() == 0:
    failures.append("empty mesh")
# UV and LatticeCell only when asked for.
for name in ("UV",):
    if mesh.GetPointData().GetArray(name) is not None:
        failures.append("point array %s present with its option off" % name)
if mesh.GetCellData().GetArray("LatticeCell") is not None:
    failures.append("cell array LatticeCell present with its option off")
f.GenerateParametricCoordinates = 1
f.GenerateLatticeCells = 1
f.UpdatePipeline()
mesh = servermanager.Fetch(f)
for name in ("Normals", "TCoords", "UV"):
    if mesh.GetPointData().GetArray(name) is None:
        failures.append("missing point array " + name)
if mesh.GetCellData().GetArray("LatticeCell") is None:
    failures.append("missing cell array LatticeCell")
cells = mesh.GetCellData().GetArray("LatticeCell")
if cells is not None and cells.GetRange()[1] >= 40 * 30:
    failures.append("LatticeCell out of range")

# Changing the surface re-executes; the plane gives the (u,v) mesh itself.
f.ParametricFunction = "Plane"
f.Resolution = [10, 10]
f.UpdatePipeline()
flat = servermanager.Fetch(f)
bounds = flat.GetBounds()
if flat.GetNumberOfCells() == 0 or bounds[4] != 0.0 or bounds[5] != 0.0 or bounds[1] > 1.0:
    failures.append("plane output not in the unit square: %s" % (bounds,))

# Bad input through the plugin: an error (printed by VTK), an empty output, no crash.
for bad in ([0, 10], [1000000, 1000000]):
    f.Resolution = bad
    f.UpdatePipeline()
    empty = servermanager.Fetch(f)
    if empty.GetNumberOfCells() != 0 or empty.GetNumberOfPoints() != 0:
        failures.append("resolution %s should give an empty output" % (bad,))
    if f.GetDataInformation().GetNumberOfCells() != 0:  # what the README tells scripts to test
        failures.append("resolution %s: the data information should count no cells" % (bad,))
f.Resolution = [10, 10]
f.UpdatePipeline()
if servermanager.Fetch(f).GetNumberOfCells() != flat.GetNumberOfCells():
    failures.append("the filter does not recover after bad input")

# NURBS: the rational sphere preset to a chordal tolerance, with the deviation measured.
f.ParametricFunction = "NURBS surface"
f.ParametricFunction.Shape = "Sphere (rational)"
f.ChordalTolerance = 1e-3
f.GenerateChordalDeviation = 1
f.UpdatePipeline()
sphere = servermanager.Fetch(f)
deviation = sphere.GetCellData().GetArray("ChordalDeviation")
if sphere.GetNumberOfCells() == 0 or deviation is None:
    failures.append("NURBS sphere: empty mesh or no ChordalDeviation")
elif deviation.GetRange()[1] > 1e-3:
    failures.append("NURBS sphere deviation %g above the tolerance" % deviation.GetRange()[1])
f.UpdatePropertyInformation()
used = f.GetProperty("ResolutionUsed")
if list(used) != [sphere.GetFieldData().GetArray("LatticeResolution").GetValue(k) for k in (0, 1)]:
    failures.append("ResolutionUsed %s does not match the field data" % (list(used),))

# A trimmed NURBS file: the multiblock goes straight into the filter.
vtm = XMLMultiBlockDataReader(FileName=[os.path.join(data, "bent-plate.vtm")])
g = TrimmedSurfaceTriangulator(Input=vtm)  # noqa: F821
g.ChordalTolerance = 1e-3
g.UpdatePipeline()
plate = servermanager.Fetch(g)
if plate.GetNumberOfCells() < 1000:
    failures.append("bent-plate.vtm gave %d triangles" % plate.GetNumberOfCells())

print("cells", mesh.GetNumberOfCells(), "plane cells", flat.GetNumberOfCells(),
      "NURBS sphere", sphere.GetNumberOfCells(), "bent plate", plate.GetNumberOfCells())
for msg in failures:
    print("FAIL:", msg)
sys.exit(1 if failures else 0)
