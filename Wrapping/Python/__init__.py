"""LatticeTriangulation: trimmed parametric surfaces to triangle meshes, as VTK classes.

    import latticetriangulation as lt
    mesh = lt.vtkTrimmedSurfaceTriangulator()
    ...
    output = lt.update(mesh)   # raises lt.MeshingError with the filter's message on bad input

The classes connect to VTK's own (``vtkmodules``): import this package in the Python whose VTK
the project was built against (pvpython/pvbatch for a ParaView build, python3 with VTK 9.1 for
a standalone one).
"""
import re
import warnings

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand

from .LatticeTriangulationFilters import *  # noqa: F401,F403

try:
    from .LatticeTriangulationIOCAD import *  # noqa: F401,F403
except ImportError:  # built without OpenCASCADE
    pass


class MeshingError(RuntimeError):
    """An update failed. ``messages`` holds the errors the algorithm reported (the text of its
    vtkErrorMacro calls, without VTK's file, line and object prefix)."""

    def __init__(self, algorithm, messages):
        self.messages = list(messages)
        what = "; ".join(self.messages) if self.messages else (
            "an input's update failed (its errors were printed by VTK)")
        super().__init__("%s: %s" % (algorithm.GetClassName(), what))


class MeshingWarning(UserWarning):
    """A warning an algorithm reported during ``update`` (input changed, a bound reached)."""


# VTK's message text: "ERROR: In file.cxx, line 502\nvtkClass (0x55d9...): the message\n\n".
_VTK_PREFIX = re.compile(r"^(?:ERROR|Warning|Generic Warning): In .*?, line \d+\n"
                         r"(?:\S+ \(0x[0-9a-fA-F]+\): )?", re.DOTALL)


def _message(text):
    return _VTK_PREFIX.sub("", text or "").strip()


def update(algorithm, port=0):
    """Update ``algorithm`` (any vtkAlgorithm) and return its output on ``port``.

    Errors the algorithm reports raise ``MeshingError`` carrying their messages, as does a
    failed update of an input; its warnings become Python warnings of category
    ``MeshingWarning``. While it runs, the algorithm's own messages go to Python instead of
    VTK's output window."""
    errors, warned = [], []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, text):
        errors.append(_message(text))

    @calldata_type(VTK_STRING)
    def on_warning(caller, event, text):
        warned.append(_message(text))

    tags = [algorithm.AddObserver(vtkCommand.ErrorEvent, on_error),
            algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)]
    try:
        succeeded = algorithm.Update(port, None)
    finally:
        for tag in tags:
            algorithm.RemoveObserver(tag)
    for text in warned:
        warnings.warn("%s: %s" % (algorithm.GetClassName(), text), MeshingWarning, stacklevel=2)
    if errors or not succeeded:
        raise MeshingError(algorithm, errors)
    return algorithm.GetOutputDataObject(port)
