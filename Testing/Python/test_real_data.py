"""Reading the real data of ../shared/data (skipped where it is absent)."""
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
