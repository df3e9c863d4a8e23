"""Run inside the ParaView GUI (paraview --script=test_cad_gui.py): load the plugin, open a CAD
corpus model through OpenDataFile (the plugin's CAD reader), mesh it with the Trimmed Surface
Triangulator, colour it by FaceId in the GUI's view and save a screenshot. Paths come from
LT_PLUGIN, LT_CAD_MODEL and LT_OUT. Exits with 0 when the filter produced triangles with FaceId
over every face and the screenshot was written and is not blank, 77 (skipped) when the model
is missing, else 1."""
import os
import traceback


def say(text):
    """To the process's stdout (the GUI sends print() to its Output Messages window)."""
    os.write(1, (text + "\n").encode())


status = 1
try:
    model = os.environ["LT_CAD_MODEL"]
    if not os.path.isfile(model):
        say("SKIPPED: no CAD corpus model at %s" % model)
        os._exit(77)
    from paraview.simple import (ColorBy, GetActiveViewOrCreate, LoadPlugin, OpenDataFile,
                                 Render, ResetCamera, SaveScreenshot, Show, servermanager)
    from vtkmodules.vtkIOImage import vtkPNGReader
    LoadPlugin(os.environ["LT_PLUGIN"], remote=False, ns=globals())
    reader = OpenDataFile(model)
    if reader is None or reader.GetXMLName() != "CADReader":
        raise RuntimeError("%s: not opened by the CAD reader (%s)"
                           % (model, reader.GetXMLName() if reader else "no reader"))
    mesh = TrimmedSurfaceTriangulator(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    mesh.RelativeTolerance = 1e-3
    view = GetActiveViewOrCreate("RenderView")
    display = Show(mesh, view)
    ColorBy(display, ("CELLS", "FaceId"))
    display.RescaleTransferFunctionToDataRange(True, False)
    view.CameraPosition = [1.0, -1.5, 1.2]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera()
    Render()
    shot = os.path.join(os.environ["LT_OUT"], "cad-gui.png")
    if os.path.exists(shot):
        os.remove(shot)
    SaveScreenshot(shot, view, ImageResolution=[800, 600])

    output = servermanager.Fetch(mesh)
    triangles = output.GetNumberOfPolys()
    model_blocks = servermanager.Fetch(reader)
    faces = 0
    for i in range(model_blocks.GetNumberOfBlocks()):
        meta = model_blocks.GetMetaData(i)
        if meta is not None and meta.Get(model_blocks.NAME()) == "Faces":
            faces = model_blocks.GetBlock(i).GetNumberOfBlocks()
    face_id = output.GetCellData().GetArray("FaceId")
    id_range = face_id.GetRange() if face_id is not None else None
    # Not blank: some pixels differ from the background of the image's corner.
    png = vtkPNGReader()
    png.SetFileName(shot)
    png.Update()
    image = png.GetOutput()
    scalars = image.GetPointData().GetScalars()
    corner = scalars.GetTuple(0)
    drawn = sum(1 for k in range(0, scalars.GetNumberOfTuples(), 7)
                if scalars.GetTuple(k) != corner) * 7
    pixels = scalars.GetNumberOfTuples()
    say("GUI: %s: %d faces, %d triangles, FaceId range %s; screenshot %s: %d bytes, %d x %d, "
          "about %.0f%% drawn" % (os.path.basename(model), faces, triangles, id_range, shot,
                                  os.path.getsize(shot), image.GetDimensions()[0],
                                  image.GetDimensions()[1], 100.0 * drawn / max(pixels, 1)))
    ok = (triangles > 0 and triangles == output.GetNumberOfCells() and faces > 0 and
          id_range is not None and id_range == (1.0, float(faces)) and
          os.path.getsize(shot) > 0 and drawn > 0.02 * pixels)
    status = 0 if ok else 1
except Exception:
    say(traceback.format_exc())
os._exit(status)  # leave the GUI's event loop
