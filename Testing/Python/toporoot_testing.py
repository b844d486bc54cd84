"""Shared helpers for the Python tests: locating data, the CLI and the package."""
import os
import sys
import unittest

SKIP = 77  # ctest's SKIP_RETURN_CODE for these tests


def data_dir():
    """The shared real-data folder, or None when it is not on this machine."""
    path = os.environ.get("TOPOROOT_DATA_DIR", "")
    return path if path and os.path.isdir(path) else None


def require_data(*parts):
    """Path inside the data folder; skips the calling test (saying why) when missing."""
    root = data_dir()
    path = os.path.join(root, *parts) if root else None
    if not path or not os.path.exists(path):
        raise unittest.SkipTest("real data %s not found (TOPOROOT_DATA_DIR=%s)"
                                % (os.path.join(*parts), os.environ.get("TOPOROOT_DATA_DIR", "")))
    return path


def smooth_volume(seed, shape=(22, 20, 18)):
    """Uniform noise smoothed over 3 voxels, float32: level sets near 0.5 are
    sponges with many components, handles and cavities."""
    import numpy
    from scipy import ndimage
    rng = numpy.random.default_rng(seed)
    return ndimage.uniform_filter(rng.random(shape), size=3, mode="nearest").astype(numpy.float32)


def as_array(image, name):
    """Point array `name` of a vtkImageData as a NumPy array indexed [x, y, z]."""
    from vtkmodules.util import numpy_support
    nx, ny, nz = image.GetDimensions()
    flat = numpy_support.vtk_to_numpy(image.GetPointData().GetArray(name))
    return flat.reshape(nz, ny, nx).transpose(2, 1, 0)


def cli():
    return os.environ["TOPOROOT_CLI"]


def run_cli(*args, timeout=600):
    """The CLI run with `args`: (exit code, stdout, stderr)."""
    import subprocess
    p = subprocess.run([cli(), *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def csv_rows(path):
    """A CSV file's rows, as dicts by column name."""
    import csv
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class ErrorCatcher:
    """Collects the ErrorEvent messages of a VTK algorithm (and its executive)
    instead of letting VTK print them."""

    def __init__(self, algorithm):
        from vtkmodules.vtkCommonCore import vtkCommand
        self.messages = []
        self.CallDataType = "string0"  # tells VTK to pass the message text
        algorithm.AddObserver(vtkCommand.ErrorEvent, self)
        algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event, message=None):
        self.messages.append(str(message))


def run_tests():
    """unittest.main that exits with SKIP when every test was skipped."""
    program = unittest.main(exit=False, verbosity=2)
    result = program.result
    if not result.wasSuccessful():
        sys.exit(1)
    if result.testsRun and len(result.skipped) == result.testsRun:
        print("SKIPPED: every test of this file was skipped")
        sys.exit(SKIP)
    sys.exit(0)


def phantom_analysis_proxy(ns):
    """ParaView proxies: a small phantom crown (one whorl of 6 nodal roots with
    laterals) and TopoRoot Root Analysis on it with the protocol's thresholds.
    `ns` holds the plugin's proxy constructors (LoadPlugin(..., ns=globals()))."""
    from paraview.simple import OutputPort
    phantom = ns["TopoRootRootPhantom"](Whorls=1, NodalRoots=6, MaximumLevel=2, NodalLengthRange=[3, 4])
    analysis = ns["TopoRootRootAnalysis"](Input=OutputPort(phantom, 0))
    analysis.AutomaticShapeThreshold = 0
    analysis.ShapeThreshold = 0
    analysis.AutomaticNeighbourhoodThreshold = 0
    analysis.NeighbourhoodThreshold = -0.05
    analysis.AutomaticKernelThreshold = 0
    analysis.KernelThreshold = 0.05
    return analysis
