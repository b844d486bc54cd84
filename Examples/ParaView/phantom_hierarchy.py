"""A figure in the spirit of the thesis' Fig. 3.9 on a generated phantom crown:
the hierarchy coloured by level (stem dark blue, nodal light blue, laterals
green), over a translucent segmentation, with the per-level traits printed.

    pvpython Examples/ParaView/phantom_hierarchy.py build/lib/paraview-5.11/plugins/TopoRoot/TopoRoot.so \
        [hierarchy.png] [phantom_hierarchy.pvsm]

The optional state file can be reopened in the ParaView GUI (File > Load State)
once the plugin is loaded (Tools > Manage Plugins).
"""
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, Contour, GetActiveViewOrCreate, LoadPlugin, OutputPort, Render, ResetCamera,
                             SaveScreenshot, SaveState, Show)

LoadPlugin(sys.argv[1], remote=False, ns=globals())
screenshot = sys.argv[2] if len(sys.argv) > 2 else "hierarchy.png"

phantom = TopoRootRootPhantom(Whorls=2, NodalRoots=12, MaximumLevel=2, NodalLengthRange=[4, 6], Noise=0.02)  # noqa: F821
analysis = TopoRootRootAnalysis(Input=OutputPort(phantom, 0))  # noqa: F821
analysis.AutomaticShapeThreshold = 0
analysis.ShapeThreshold = 0
analysis.AutomaticNeighbourhoodThreshold = 0
analysis.NeighbourhoodThreshold = -0.05
analysis.AutomaticKernelThreshold = 0
analysis.KernelThreshold = 0.05

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [800, 600]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
# Shown, the hierarchy is coloured by point Level in the thesis' colours (the
# plugin's default map); by cell Level each root has one colour to its base
# (point colours fade over a root's first segment, whose base is its parent's).
hierarchy = Show(OutputPort(analysis, 2), view)
ColorBy(hierarchy, ("CELLS", "Level"))
hierarchy.LineWidth = 3
surface = Contour(Input=OutputPort(analysis, 0), ContourBy=["POINTS", "Label"], Isosurfaces=[0.5])
shell = Show(surface, view)
shell.Opacity = 0.15
shell.DiffuseColor = [0.6, 0.6, 0.6]
ColorBy(shell, None)
view.CameraPosition = [0, -30, 6]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
Render(view)
SaveScreenshot(screenshot, view, ImageResolution=[800, 600])

levels = servermanager.Fetch(analysis, idx=3)
for r in range(levels.GetNumberOfRows()):
    print("%-10s %4d roots, total length %7.2f cm" % (levels.GetValueByName(r, "group").ToString(),
                                                      levels.GetValueByName(r, "count").ToInt(),
                                                      levels.GetValueByName(r, "total_length").ToDouble()))
if len(sys.argv) > 3:
    SaveState(sys.argv[3])
