"""Reading the real data of ../shared/data (skipped where it is absent)."""
import os
import sys
import unittest

import toporoot
from toporoot_testing import require_data, run_tests


class RealDataTest(unittest.TestCase):
    def test_ct_maize_root_crown(self):
        path = require_data("ct-maize-root-crown")
        reader = toporoot.vtkImageStackReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        self.assertEqual(image.GetDimensions(), (375, 375, 471))
        self.assertEqual(reader.GetNumberOfFiles(), 471)
        self.assertEqual(image.GetPointData().GetScalars().GetDataTypeSize(), 1)
        lo, hi = image.GetPointData().GetScalars().GetRange()
        self.assertLess(lo, 15)
        self.assertGreater(hi, 15)

    def test_automatic_thresholds_of_the_crown_are_warned(self):
        """The histogram's rules put K one grey level above S on the crown,
        which leaves 139 components and 77 handles: the analysis says so, on
        stderr and in summary.json, and records what it decided."""
        import json
        import subprocess
        import tempfile
        from toporoot_testing import cli
        out = tempfile.mkdtemp(prefix="toporoot-crown-")
        p = subprocess.run([cli(), "analyze", require_data("ct-maize-root-crown"), "--out", out, "--no-progress",
                            "--format", "csv"], capture_output=True, text=True, timeout=600)
        self.assertEqual(p.returncode, 0, p.stderr)
        summary = json.load(open(os.path.join(out, "summary.json")))
        self.assertEqual(summary["kernel_threshold"] - summary["shape_threshold"], 1)
        warnings = summary["warnings"]
        self.assertTrue(any("one grey level above S" in w for w in warnings), warnings)
        self.assertTrue(any("handles" in w for w in warnings), warnings)
        for w in warnings:
            self.assertIn("toporoot analyze: warning: " + w, p.stderr)
        self.assertIn("Otsu", summary["decisions"]["shape_threshold"])
        self.assertIn("stem", summary["decisions"])

    def test_components_lower_bound(self):
        """The bound in docs/algorithms.md, b0 >= 16 for the crown at N = 11, K = 19
        (Benchmarks/lower_bound.py, scipy) and the kernel test behind it."""
        import numpy
        from vtkmodules.util import numpy_support
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "Benchmarks"))
        from lower_bound import components_lower_bound
        reader = toporoot.vtkImageStackReader()
        reader.SetFileName(require_data("ct-maize-root-crown"))
        reader.Update()
        image = reader.GetOutput()
        nx, ny, nz = image.GetDimensions()
        values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
        self.assertEqual(components_lower_bound(values, 11, 19), 16)
        # Two kernels in separate neighbourhood components stay apart; one
        # kernel-free component does not count.
        toy = numpy.zeros((5, 5, 9))
        toy[1:4, 1:4, 0:2] = 20
        toy[1:4, 1:4, 3:5] = 20
        toy[1:4, 1:4, 6:8] = 12
        self.assertEqual(components_lower_bound(toy, 11, 19), 2)

    def test_volumes(self):
        expected = {
            ("volumes", "ironProt.vtk"): (68, 68, 68),
            ("volumes", "HeadMRVolume.mhd"): (48, 62, 42),
            ("volumes", "headsq", "quarter.nhdr"): (64, 64, 93),
        }
        for parts, dims in expected.items():
            reader = toporoot.vtkImageStackReader()
            reader.SetFileName(require_data(*parts))
            reader.Update()
            self.assertEqual(reader.GetOutput().GetDimensions(), dims, parts)


if __name__ == "__main__":
    run_tests()
