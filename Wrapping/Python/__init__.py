"""LatticeTriangulation: trimmed parametric surfaces to triangle meshes, as VTK classes.

    from latticetriangulation import vtkTrimmedSurfaceTriangulator

The classes connect to VTK's own (``vtkmodules``): import this package in the Python whose VTK
the project was built against (pvpython/pvbatch for a ParaView build, python3 with VTK 9.1 for
a standalone one).
"""
from .LatticeTriangulationFilters import *  # noqa: F401,F403

try:
    from .LatticeTriangulationIOCAD import *  # noqa: F401,F403
except ImportError:  # built without OpenCASCADE
    pass
