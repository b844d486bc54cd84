"""Long filters report progress and stop when asked to (AbortExecute)."""
import unittest

import numpy
from scipy import ndimage
from vtkmodules.vtkCommonCore import vtkCommand

import toporoot
from toporoot_testing import run_tests


def volume():
    rng = numpy.random.default_rng(9)
    return ndimage.uniform_filter(rng.random((48, 44, 40)), size=3).astype(numpy.float32)


def simplifier():
    f = toporoot.vtkTopologicalSimplification()
    f.SetInputData(toporoot.image_from_array(volume()))
    f.SetShapeThreshold(0.5)
    f.AutomaticNeighbourhoodThresholdOff()
    f.SetNeighbourhoodThreshold(0.47)
    f.AutomaticKernelThresholdOff()
    f.SetKernelThreshold(0.53)
    return f


def skeletoniser():
    # A thick cylinder (radius 26): thinning takes some thirty levels, so its
    # progress is reported several times along the way.
    x, y, z = numpy.mgrid[0:64, 0:64, 0:72]
    rod = ((x - 31.5) ** 2 + (y - 31.5) ** 2 < 26 ** 2) & (z > 4) & (z < 67)
    f = toporoot.vtkRootSkeleton()
    f.SetInputData(toporoot.image_from_array(rod.astype(numpy.uint8)))
    return f


class ProgressTest(unittest.TestCase):
    def test_progress_rises_to_one(self):
        for make in (simplifier, skeletoniser):
            f = make()
            seen = []
            f.AddObserver(vtkCommand.ProgressEvent, lambda o, e: seen.append(o.GetProgress()))
            f.Update()
            self.assertGreater(len(seen), 3, make.__name__)
            self.assertEqual(seen, sorted(seen), make.__name__)
            self.assertAlmostEqual(seen[-1], 1.0, msg=make.__name__)

    def test_abort_stops_with_empty_output(self):
        for make, empty in ((simplifier, lambda o: o.GetPointData().GetNumberOfArrays() == 0),
                            (skeletoniser, lambda o: o.GetNumberOfPoints() == 0)):
            f = make()
            seen = []

            # Abort mid-run: after progress has been reported several times
            # (not at the first poll), and check the filter then stops.
            def stop(caller, event):
                seen.append(caller.GetProgress())
                if caller.GetProgress() >= 0.4 and not caller.GetAbortExecute():
                    caller.SetAbortExecute(1)
                    seen.append("abort")

            f.AddObserver(vtkCommand.ProgressEvent, stop)
            f.Update()
            self.assertIn("abort", seen, make.__name__)
            before = seen[:seen.index("abort")]
            self.assertGreaterEqual(len([p for p in before if 0 < p < 0.4]), 2, (make.__name__, seen))
            after = [p for p in seen[seen.index("abort") + 1:] if p < 1.0]
            self.assertLessEqual(len(after), 2, (make.__name__, seen))  # it stops, not runs on to the end
            self.assertTrue(empty(f.GetOutput()), make.__name__)
            # The filter works again once the request is withdrawn.
            f.RemoveAllObservers()
            f.SetAbortExecute(0)
            f.Modified()
            f.Update()
            self.assertFalse(empty(f.GetOutput()), make.__name__)


if __name__ == "__main__":
    run_tests()
