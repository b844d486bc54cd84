"""The pvpython example renders the coloured hierarchy of a phantom (under
xvfb-run): the screenshot must show the level colours, not a blank view.

usage: pvpython test_rendering.py <TopoRoot.so> <example script> <output folder>
"""
import io
import os
import runpy
import sys
from contextlib import redirect_stdout

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, example, out = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)
png = os.path.join(out, "hierarchy.png")
state = os.path.join(out, "phantom_hierarchy.pvsm")
sys.argv = [example, plugin, png, state]
printed = io.StringIO()
with redirect_stdout(printed):
    runpy.run_path(example, run_name="__main__")
print(printed.getvalue())
if "nodal" not in printed.getvalue():
    print("FAILED: the example printed no per-level traits")
    sys.exit(1)
reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
colours = {tuple(int(c) for c in px) for px in pixels}
# The thesis' colours: stem dark blue, nodal light blue, first-order laterals green.
def near(rgb, target, tol=40):
    return sum(abs(a - b) for a, b in zip(rgb, target)) <= tol
found = {name: any(near(c, rgb) for c in colours)
         for name, rgb in (("stem", (0, 0, 139)), ("nodal", (135, 206, 250)), ("lateral", (0, 160, 0)))}
print("distinct colours:", len(colours), "level colours found:", found)
if len(colours) < 10 or not all(found.values()):
    print("FAILED: the screenshot does not show the coloured hierarchy")
    sys.exit(1)
if not os.path.getsize(state):
    print("FAILED: no state file")
    sys.exit(1)
# The committed state reproduces the figure's pipeline in a fresh session.
from paraview import servermanager  # noqa: E402
from paraview.simple import FindSource, GetSources, LoadState, ResetSession  # noqa: E402,F401
ResetSession()
from paraview.simple import LoadPlugin  # noqa: E402
LoadPlugin(plugin, remote=False, ns=globals())
committed = os.path.join(os.path.dirname(example), "phantom_hierarchy.pvsm")
LoadState(committed)
analyses = [proxy for proxy in GetSources().values() if proxy.GetXMLName() == "TopoRootRootAnalysis"]
if len(analyses) != 1:
    print("FAILED: the committed state has no TopoRoot Root Analysis")
    sys.exit(1)
analyses[0].UpdatePipeline()
table = servermanager.Fetch(analyses[0], idx=3)
if table.GetNumberOfRows() < 3:
    print("FAILED: the state's analysis gives no per-level table")
    sys.exit(1)
print("ok")
