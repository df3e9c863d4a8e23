"""A PNG an example rendered is a picture of a mesh: the expected size, at least a tenth of it
not the background (the corner pixel's colour), and many colours there (shading or a colour
map, not a flat silhouette).

usage: python check_png.py IMAGE.png WIDTH HEIGHT
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

path, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = vtkPNGReader()
if not reader.CanReadFile(path):
    sys.exit("FAIL: %s is not a readable PNG" % path)
reader.SetFileName(path)
reader.Update()
image = reader.GetOutput()
dims = image.GetDimensions()
pixels = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(np.int32)
background = pixels[0]
foreground = pixels[np.abs(pixels - background).sum(axis=1) > 24]
colours = len(np.unique(foreground, axis=0))
print("%s: %d x %d, %.1f %% not background, %d colours there"
      % (path, dims[0], dims[1], 100.0 * len(foreground) / len(pixels), colours))
if dims[:2] != (width, height):
    sys.exit("FAIL: expected %d x %d" % (width, height))
if len(foreground) < 0.1 * len(pixels) or colours < 100:
    sys.exit("FAIL: not a picture of a shaded or coloured mesh")
