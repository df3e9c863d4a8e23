# An accuracy-driven mesh of the trimmed NURBS file Data/bent-plate.vtm: within 1e-3 of the
# surface, each triangle coloured by its measured chordal deviation, rendered off-screen to a
# PNG (the first argument, else chordal-deviation.png). Without a display, run it under xvfb-run.
import os
import sys

import vtkmodules.vtkRenderingFreeType  # the colour legend's text
import vtkmodules.vtkRenderingOpenGL2  # the render window's implementation
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)

import latticetriangulation as lt

data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")
png = sys.argv[1] if len(sys.argv) > 1 else "chordal-deviation.png"
tolerance = 1e-3

plate = vtkXMLMultiBlockDataReader()  # blocks Surface (the control net) and Trims
plate.SetFileName(os.path.join(data, "bent-plate.vtm"))
mesh = lt.vtkTrimmedSurfaceTriangulator()
mesh.SetInputConnection(plate.GetOutputPort())
mesh.SetChordalTolerance(tolerance)
mesh.GenerateChordalDeviationOn()
output = lt.update(mesh)

colours = vtkLookupTable()  # blue (0) to red (the tolerance)
colours.SetHueRange(0.667, 0.0)
colours.Build()
mapper = vtkPolyDataMapper()
mapper.SetInputData(output)
mapper.SetScalarModeToUseCellFieldData()
mapper.SelectColorArray("ChordalDeviation")
mapper.SetLookupTable(colours)
mapper.SetScalarRange(0.0, tolerance)
actor = vtkActor()
actor.SetMapper(mapper)
legend = vtkScalarBarActor()
legend.SetLookupTable(colours)
legend.SetTitle("deviation")
legend.SetLabelFormat("%.1e")
renderer = vtkRenderer()
renderer.AddActor(actor)
renderer.AddActor2D(legend)
renderer.SetBackground(0.2, 0.2, 0.25)
renderer.GetActiveCamera().Elevation(-40.0)
renderer.ResetCamera()
window = vtkRenderWindow()
window.SetOffScreenRendering(True)
window.SetSize(800, 600)
window.AddRenderer(renderer)
window.Render()
image = vtkWindowToImageFilter()
image.SetInput(window)
writer = vtkPNGWriter()
writer.SetInputConnection(image.GetOutputPort())
writer.SetFileName(png)
writer.Write()
if writer.GetErrorCode():  # VTK's writers report failure only so
    raise SystemExit("could not write " + png)
largest = mesh.GetMeasuredDeviation()[0]
print("%d triangles, deviation at most %.2e of %.0e: %s"
      % (output.GetNumberOfPolys(), largest, tolerance, png))
if not 0.0 < largest <= tolerance:
    raise SystemExit("the mesh is not within the tolerance")
