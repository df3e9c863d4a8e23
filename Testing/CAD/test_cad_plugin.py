"""pvpython: load the plugin by path; File > Open (OpenDataFile) on CAD files uses its reader;
the Trimmed Surface Triangulator meshes what it read (FaceId, closed with SharedPoints) and
re-meshes on a new tolerance without re-reading the file."""
import os
import sys

from paraview.simple import LoadPlugin, OpenDataFile, servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersCore import vtkFeatureEdges

plugin, generated, corpus = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False, ns=globals())

EXTENSIONS = (".step", ".stp", ".iges", ".igs", ".brep")
failures = []


def block(multiblock, name):
    for i in range(multiblock.GetNumberOfBlocks()):
        meta = multiblock.GetMetaData(i)
        if meta is not None and meta.Get(multiblock.NAME()) == name:
            return multiblock.GetBlock(i)
    return None


def open_model(path, expected_faces=None):
    reader = OpenDataFile(path)
    if reader is None:
        failures.append("%s: OpenDataFile found no reader" % path)
        return None
    if reader.GetXMLName() != "CADReader":
        failures.append("%s: opened by %s, not the CAD reader" % (path, reader.GetXMLName()))
        return None
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    faces = block(data, "Faces") if data is not None else None
    if faces is None or block(data, "Edges") is None or block(data, "Vertices") is None:
        failures.append("%s: no Vertices/Edges/Faces blocks" % path)
        return None
    count = faces.GetNumberOfBlocks()
    if count == 0 or (expected_faces is not None and count != expected_faces):
        failures.append("%s: %d faces, expected %s" % (path, count, expected_faces or "> 0"))
    reader.UpdatePropertyInformation()
    print("%s: %d faces, %d healing fixes" % (os.path.basename(path), count,
                                               reader.GetProperty("HealingFixes").GetData()))
    return reader


def edge_counts(mesh):
    """(boundary, non-manifold) edges of the triangles: edges used by exactly one triangle and
    by more than two, counted by vtkFeatureEdges over the mesh's points as they are."""
    counts = []
    for boundary in (True, False):
        edges = vtkFeatureEdges()
        edges.SetInputData(mesh)
        edges.SetBoundaryEdges(boundary)
        edges.SetNonManifoldEdges(not boundary)
        edges.SetFeatureEdges(False)
        edges.SetManifoldEdges(False)
        edges.Update()
        counts.append(edges.GetOutput().GetNumberOfCells())
    return counts


class Executions:
    """Counts the runs of a pipeline object: the executive fires StartEvent on the algorithm
    each time its RequestData is about to run (not on a mere Update of an up-to-date one)."""

    def __init__(self, algorithm):
        self.count = 0
        algorithm.AddObserver(vtkCommand.StartEvent, self.started)

    def started(self, caller, event):
        self.count += 1


def mesh_model(reader, path):
    """Meshes the model the reader read at 1e-3 then 1e-4 of its diagonal."""
    name = os.path.basename(path)
    faces = block(servermanager.Fetch(reader), "Faces").GetNumberOfBlocks()
    tri = TrimmedSurfaceTriangulator(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    tri.RelativeTolerance = 1e-3
    tri.UpdatePipeline()
    mesh = servermanager.Fetch(tri)
    triangles = mesh.GetNumberOfCells()
    if triangles == 0 or mesh.GetNumberOfPolys() != triangles:
        failures.append("%s: %d cells, %d polygons: expected triangles only, > 0"
                        % (name, triangles, mesh.GetNumberOfPolys()))
        return
    face_id = mesh.GetCellData().GetArray("FaceId")
    if face_id is None:
        failures.append("%s: no cell array FaceId" % name)
    else:
        present = set(int(v) for v in vtk_to_numpy(face_id))
        if present != set(range(1, faces + 1)):
            failures.append("%s: FaceId values %s, expected every face 1..%d"
                            % (name, sorted(present)[:20], faces))

    # SharedPoints: one point per location, so a closed solid has no boundary edge.
    tri.SharedPoints = 1
    tri.UpdatePipeline()
    shared = servermanager.Fetch(tri)
    boundary, non_manifold = edge_counts(shared)
    if shared.GetNumberOfCells() != triangles or boundary != 0 or non_manifold != 0:
        failures.append("%s, SharedPoints: %d triangles (%d without), %d boundary and %d "
                        "non-manifold edges, expected the same triangles, 0 and 0"
                        % (name, shared.GetNumberOfCells(), triangles, boundary, non_manifold))

    # A finer tolerance re-meshes, and only re-meshes: the reader must not re-read the file.
    # Two witnesses: StartEvent observers on the VTK objects behind the proxies (the builtin
    # session runs them in this process) count executions, and the reader's output data object
    # keeps its modification time (a re-read would rebuild it and bump GetMTime()).
    reader_runs = Executions(reader.GetClientSideObject())
    tri_runs = Executions(tri.GetClientSideObject())
    read_output = reader.GetClientSideObject().GetOutputDataObject(0)
    read_mtime = read_output.GetMTime()
    tri.RelativeTolerance = 1e-4
    tri.UpdatePipeline()
    fine = servermanager.Fetch(tri)
    fine_boundary, fine_non_manifold = edge_counts(fine)
    if tri_runs.count != 1 or fine.GetNumberOfCells() <= triangles:
        failures.append("%s, 1e-4: the triangulator ran %d times, %d triangles (1e-3: %d); "
                        "expected 1 run and more triangles"
                        % (name, tri_runs.count, fine.GetNumberOfCells(), triangles))
    if reader_runs.count != 0 or read_output.GetMTime() != read_mtime:
        failures.append("%s: changing RelativeTolerance re-ran the reader (%d runs, output "
                        "MTime %d -> %d)" % (name, reader_runs.count, read_mtime,
                                             read_output.GetMTime()))
    if fine_boundary != 0 or fine_non_manifold != 0:
        failures.append("%s, 1e-4, SharedPoints: %d boundary and %d non-manifold edges"
                        % (name, fine_boundary, fine_non_manifold))
    print("%s: meshed, %d faces: 1e-3 %d triangles, 1e-4 %d triangles (reader runs %d, "
          "triangulator runs %d)" % (name, faces, triangles, fine.GetNumberOfCells(),
                                     reader_runs.count, tri_runs.count))


MESHED_CORPUS_MODELS = ("screw.step",)

box = os.path.join(generated, "box-with-hole.brep")
reader = open_model(box, 7)
if reader is not None:
    # Heal off re-executes and gives the same faces.
    reader.Heal = 0
    reader.UpdatePipeline()
    if block(servermanager.Fetch(reader), "Faces").GetNumberOfBlocks() != 7:
        failures.append("Heal off changed the face count")
    mesh_model(reader, box)

if os.path.isdir(corpus):
    for name in sorted(os.listdir(corpus)):
        if name.lower().endswith(EXTENSIONS):
            reader = open_model(os.path.join(corpus, name))
            if reader is not None and name in MESHED_CORPUS_MODELS:
                mesh_model(reader, os.path.join(corpus, name))
else:
    print("no CAD corpus at %s: only the generated model" % corpus)

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("CAD plugin test passed")
