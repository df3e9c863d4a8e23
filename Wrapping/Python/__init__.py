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
    vtkErrorMacro calls, without VTK's file, line and object prefix), ``warnings`` the warnings
    it reported before failing."""

    def __init__(self, algorithm, messages, warned=(), input_failed=False):
        self.messages = list(messages)
        self.warnings = list(warned)
        if self.messages:
            what = "; ".join(self.messages)
        elif input_failed:
            what = "an input's update failed (VTK printed its errors)"
        else:
            what = "the update failed without a message"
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

    A failed update raises ``MeshingError`` carrying the algorithm's error messages (none when
    it was an input that failed: VTK prints that input's errors). Otherwise the warnings it
    reported become Python warnings of category ``MeshingWarning``. While it runs, the
    algorithm's messages, and its executive's report that it failed, go to Python instead of
    VTK's output window."""
    errors, warned, reported_failure = [], [], []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, text):
        errors.append(_message(text))

    @calldata_type(VTK_STRING)
    def on_warning(caller, event, text):
        warned.append(_message(text))

    @calldata_type(VTK_STRING)
    def on_executive_error(caller, event, text):
        reported_failure.append(text)  # "Algorithm ... returned failure for request: ..."

    executive = algorithm.GetExecutive()
    observed = [(algorithm, algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)),
                (algorithm, algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)),
                (executive, executive.AddObserver(vtkCommand.ErrorEvent, on_executive_error))]
    try:
        succeeded = algorithm.Update(port, None)
    finally:
        for owner, tag in observed:
            owner.RemoveObserver(tag)
    if errors or not succeeded:
        raise MeshingError(algorithm, errors, warned, input_failed=not reported_failure)
    for text in warned:
        warnings.warn("%s: %s" % (algorithm.GetClassName(), text), MeshingWarning, stacklevel=2)
    return algorithm.GetOutputDataObject(port)
