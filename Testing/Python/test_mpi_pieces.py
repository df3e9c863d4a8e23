"""Pieces under MPI: `mpiexec -n 2 pvbatch test_mpi_pieces.py write PLUGIN DATA OUT` meshes a
trimmed torus on two ranks and writes OUT/torus.pvtp (one piece per rank); `pvpython
test_mpi_pieces.py check PLUGIN DATA OUT` reads it back and compares it with the serial mesh:
the same triangles, none twice, each rank's piece non-empty and different."""
import os
import shutil
import sys

from paraview.simple import (LoadPlugin, SaveData, XMLPolyDataReader, servermanager)

mode, plugin, data, out = sys.argv[1:5]
# pvbatch: the data server (every rank) meshes the pieces; pvpython: the built-in session.
LoadPlugin(plugin, remote=(mode == "write"), ns=globals())


def mesher():
    reader = XMLPolyDataReader(FileName=[os.path.join(data, "disk-with-holes.vtp")])
    f = TrimmedSurfaceTriangulator(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    f.ParametricFunction = "Torus"
    f.Resolution = [120, 90]
    f.TrimCoordinates = "Normalized [0,1]"
    return f


def triangles(mesh):
    """Each triangle as its three points (rotated to start at the smallest), sorted."""
    out = []
    pts = mesh.GetPoints()
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        t = [tuple(pts.GetPoint(ids.GetId(k))) for k in range(3)]
        m = t.index(min(t))
        out.append(tuple(t[m:] + t[:m]))
    return sorted(out)


if mode == "write":
    pm = servermanager.vtkProcessModule.GetProcessModule()
    ranks = pm.GetNumberOfLocalPartitions()
    if ranks != 2:
        print("FAIL: expected 2 MPI ranks, got %d" % ranks)
    else:
        # The check step finds the pieces; no sys.exit here: the other rank must shut down
        # with the session.
        shutil.rmtree(out, ignore_errors=True)  # no pieces left from an earlier run
        os.makedirs(out)
        SaveData(os.path.join(out, "torus.pvtp"), proxy=mesher())
        print("wrote %s on %d ranks" % (os.path.join(out, "torus.pvtp"), ranks))


def check():
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    failures = []
    serial = mesher()
    serial.UpdatePipeline()
    expected = triangles(servermanager.Fetch(serial))
    pieces_dir = os.path.join(out, "torus")
    files = sorted(os.listdir(pieces_dir)) if os.path.isdir(pieces_dir) else []
    if len(files) != 2:
        failures.append("expected 2 piece files in %s, got %s" % (pieces_dir, files))
    together = []
    parts = []
    for name in files:
        r = vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(pieces_dir, name))
        r.Update()
        mine = triangles(r.GetOutput())
        if not mine:
            failures.append("piece %s is empty" % name)
        parts.append(set(mine))
        together.extend(mine)
    if len(parts) == 2 and parts[0] & parts[1]:
        failures.append("%d triangles in both pieces" % len(parts[0] & parts[1]))
    if sorted(together) != expected:
        failures.append("pieces together: %d triangles, serial %d, equal sets: %s" %
                        (len(together), len(expected), set(together) == set(expected)))
    for f in failures:
        print("FAIL: " + f)
    if failures:
        sys.exit(1)
    print("OK: %d triangles in %d pieces equal the serial mesh" % (len(together), len(files)))


if mode == "check":
    check()
