"""Whorls and the soil plane of a phantom crown in ParaView: the hierarchy
coloured by level, each whorl's centroid as a sphere sized by its nodal
roots, and the soil plane as a translucent square; the whorls table printed.

    pvpython Examples/ParaView/phantom_whorls.py build/lib/paraview-5.11/plugins/TopoRoot/TopoRoot.so \
        [whorls.png]

The phantom has three whorls (2, 4 and 6 nodal roots) and soil at 2.2 cm:
its nodal roots bear laterals only below it.
"""
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveCamera, GetActiveViewOrCreate, Glyph, LoadPlugin, OutputPort, Render, ResetCamera,
                             SaveScreenshot, Show)

LoadPlugin(sys.argv[1], remote=False, ns=globals())
screenshot = sys.argv[2] if len(sys.argv) > 2 else "whorls.png"

phantom = TopoRootRootPhantom(Whorls=3, NodalRoots=12, MaximumLevel=2, NodalLengthRange=[5, 6],  # noqa: F821
                              SoilLevel=2.2, Seed=11)
analysis = TopoRootRootAnalysis(Input=OutputPort(phantom, 0))  # noqa: F821
analysis.AutomaticShapeThreshold = 0
analysis.ShapeThreshold = -0.0125
analysis.AutomaticNeighbourhoodThreshold = 0
analysis.NeighbourhoodThreshold = -0.05
analysis.AutomaticKernelThreshold = 0
analysis.KernelThreshold = 0
analysis.MinimumAspectRatio = 4
whorls = TopoRootRootWhorls(Input=OutputPort(analysis, 2))  # noqa: F821

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [800, 600]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
hierarchy = Show(OutputPort(whorls, 0), view)
ColorBy(hierarchy, ("CELLS", "Level"))
hierarchy.LineWidth = 3
spheres = Glyph(Input=OutputPort(whorls, 2), GlyphType="Sphere", ScaleArray=["POINTS", "NodalRoots"],
                ScaleFactor=0.12, GlyphMode="All Points")
centroids = Show(spheres, view)
centroids.ColorArrayName = ["POINTS", ""]
centroids.DiffuseColor = [0.85, 0.1, 0.6]  # magenta: no level has it
soil = Show(OutputPort(whorls, 3), view)
soil.ColorArrayName = ["POINTS", ""]
soil.DiffuseColor = [0.55, 0.35, 0.15]  # soil brown
soil.Opacity = 0.45
view.CameraPosition = [0, -30, 9]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
GetActiveCamera().Dolly(1.9)
Render(view)
SaveScreenshot(screenshot, view, ImageResolution=[800, 600])

table = servermanager.Fetch(whorls, idx=1)
for r in range(table.GetNumberOfRows()):
    print("whorl %d: %d nodal roots at height %.2f cm, %s the soil" % (
        table.GetValueByName(r, "whorl").ToInt(), table.GetValueByName(r, "nodal_roots").ToInt(),
        table.GetValueByName(r, "height").ToDouble(),
        "above" if table.GetValueByName(r, "above_soil").ToInt() == 1 else "below"))
