"""The whorls example renders (under xvfb-run) the hierarchy, the whorls'
centroids and the soil plane: the screenshot must show the plane's brown and
the centroids' magenta over the level colours, and the example must print the
whorls table.

usage: pvpython test_rendering_whorls.py <TopoRoot.so> <example script> <output folder>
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
png = os.path.join(out, "whorls.png")
sys.argv = [example, plugin, png]
printed = io.StringIO()
with redirect_stdout(printed):
    runpy.run_path(example, run_name="__main__")
print(printed.getvalue())
if "whorl 1:" not in printed.getvalue():
    print("FAILED: the example printed no whorls")
    sys.exit(1)
reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)


def share(target, tol=60):
    return float(((abs(pixels - target)).sum(axis=1) <= tol).mean())


# The plane's brown blended 45 % over white, and the glyphs' shaded magenta.
soil = share((0.45 * 140 + 0.55 * 255, 0.45 * 89 + 0.55 * 255, 0.45 * 38 + 0.55 * 255))
magenta = max(share((217 * f, 26 * f, 153 * f), 80) for f in (0.5, 0.7, 0.9, 1.0))
stem = share((0, 0, 139))
print("soil %.3f, centroids %.4f, stem %.4f of the pixels" % (soil, magenta, stem))
if soil < 0.05 or magenta < 0.0005 or stem < 0.0005:
    print("FAILED: the screenshot does not show the soil plane, the whorls' centroids and the hierarchy")
    sys.exit(1)
print("ok")
