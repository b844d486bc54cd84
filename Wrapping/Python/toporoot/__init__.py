"""TopoRoot: plant root architecture from 3D images, as VTK filters.

Every filter is a VTK algorithm and chains with any other VTK or ParaView
pipeline object::

    import toporoot
    reader = toporoot.vtkImageStackReader()
    reader.SetFileName("ct-slices/")
    betti = toporoot.vtkBettiNumbers()
    betti.SetThreshold(15)
    betti.SetInputConnection(reader.GetOutputPort())
    betti.Update()
    print(toporoot.table_row(betti.GetOutput()))
"""

import sys as _sys

try:
    import vtkmodules.vtkCommonCore  # noqa: F401
except ImportError as _error:  # a Python without ParaView's VTK
    raise ImportError(
        "toporoot needs ParaView's VTK, which this Python (%s) does not have: run it with Debian's "
        "/usr/bin/python3 (package python3-paraview) or with pvpython" % _sys.executable) from _error

from .TopoRootFiltersTopology import *  # noqa: F401,F403
from .TopoRootFiltersRoot import *  # noqa: F401,F403
from .TopoRootIO import *  # noqa: F401,F403
from .TopoRootFiltersAnalysis import *  # noqa: F401,F403

from ._helpers import image_from_array, table_row  # noqa: F401

__version__ = "@PROJECT_VERSION@"
