"""pvpython: load the plugin by path; File > Open (OpenDataFile) on CAD files uses its reader."""
import os
import sys

from paraview.simple import LoadPlugin, OpenDataFile, servermanager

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


reader = open_model(os.path.join(generated, "box-with-hole.brep"), 7)
if reader is not None:
    # Heal off re-executes and gives the same faces.
    reader.Heal = 0
    reader.UpdatePipeline()
    if block(servermanager.Fetch(reader), "Faces").GetNumberOfBlocks() != 7:
        failures.append("Heal off changed the face count")

if os.path.isdir(corpus):
    for name in sorted(os.listdir(corpus)):
        if name.lower().endswith(EXTENSIONS):
            open_model(os.path.join(corpus, name))
else:
    print("no CAD corpus at %s: only the generated model" % corpus)

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("CAD plugin test passed")
