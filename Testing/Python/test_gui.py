"""Run inside the ParaView GUI (paraview --script=test_gui.py): load the plugin, apply the
filter, render it in the GUI's view. Paths come from LT_PLUGIN, LT_DATA and LT_OUT; the process
exits with 0 only when the filter produced triangles and a screenshot was written."""
import os
import traceback

status = 1
try:
    from paraview.simple import (GetActiveViewOrCreate, LoadPlugin, Render, ResetCamera,
                                 SaveScreenshot, Show, XMLPolyDataReader, servermanager)
    LoadPlugin(os.environ["LT_PLUGIN"], remote=False, ns=globals())
    reader = XMLPolyDataReader(FileName=[os.path.join(os.environ["LT_DATA"], "disk-with-holes.vtp")])
    f = TrimmedSurfaceTriangulator(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    f.TrimCoordinates = "Normalized [0,1]"
    Show(f)
    view = GetActiveViewOrCreate("RenderView")
    ResetCamera()
    Render()
    shot = os.path.join(os.environ["LT_OUT"], "gui.png")
    SaveScreenshot(shot, view, ImageResolution=[600, 400])
    cells = servermanager.Fetch(f).GetNumberOfCells()
    print("GUI: filter produced", cells, "triangles")
    status = 0 if cells > 0 and os.path.getsize(shot) > 0 else 1
except Exception:
    traceback.print_exc()
os._exit(status)  # leave the GUI's event loop
