"""vtkTopologicalSimplification and vtkHollowStemFill from Python, checked against GUDHI.

Every reported Betti number (before and after) must equal GUDHI's on the voxels,
for random smooth volumes, both connectivities and every mode, and on crops of
the real data; bad input must give one clear error and no output.
"""
import unittest

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData

import toporoot
from gudhi_oracle import betti as oracle
from toporoot_testing import ErrorCatcher, as_array, require_data, run_tests, smooth_volume

MODES = {"global": 0, "cut": 1, "fill": 2, "greedy": 3}


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return tuple(int(a.GetComponent(0, i)) for i in range(a.GetNumberOfComponents()))


def simplify(image, s, n=None, k=None, mode="global", connectivity=26, **extra):
    f = toporoot.vtkTopologicalSimplification()
    f.SetInputData(image)
    f.SetShapeThreshold(s)
    if n is not None:
        f.AutomaticNeighbourhoodThresholdOff()
        f.SetNeighbourhoodThreshold(n)
    if k is not None:
        f.AutomaticKernelThresholdOff()
        f.SetKernelThreshold(k)
    f.SetMode(MODES[mode])
    f.SetConnectivity(connectivity)
    for key, value in extra.items():
        getattr(f, "Set" + key)(value)
    errors = ErrorCatcher(f)
    f.Update()
    return f, errors.messages


class SimplifyOracleTest(unittest.TestCase):
    def check_against_gudhi(self, values, s, n, k, connectivity, mode):
        image = toporoot.image_from_array(values)
        f, errors = simplify(image, s, n, k, mode, connectivity)
        self.assertEqual(errors, [])
        out = f.GetOutput()
        label = as_array(out, "Label").astype(bool)
        edit = as_array(out, "Edit").astype(int)
        shape = values >= s
        self.assertEqual(field(out, "BettiBefore"), oracle(shape, connectivity))
        self.assertEqual(field(out, "BettiAfter"), oracle(label, connectivity))
        self.assertTrue(numpy.array_equal(edit, label.astype(int) - shape.astype(int)))
        # Cuts only inside the shape and outside the kernel; fills only inside N.
        self.assertFalse((label & (values < n)).any())
        self.assertTrue(label[values >= k].all())
        return field(out, "BettiAfter"), out.GetFieldData().GetArray("GeometricCost").GetValue(0)

    def test_random_volumes_all_modes(self):
        for seed in range(8):
            values = smooth_volume(seed)
            for connectivity in (26, 6):
                results = {}
                for mode in MODES:
                    results[mode] = self.check_against_gudhi(values, 0.5, 0.47, 0.53, connectivity, mode)
                total = {m: sum(b) for m, (b, _) in results.items()}
                self.assertLessEqual(total["global"], min(total.values()))

    def test_real_crops(self):
        crops = [
            (("volumes", "ironProt.vtk"), 128, None),
            (("volumes", "HeadMRVolume.mhd"), 60, None),
            (("ct-maize-root-crown",), 15, (slice(150, 200), slice(80, 130), slice(0, 50))),
        ]
        for parts, s, window in crops:
            reader = toporoot.vtkImageStackReader()
            reader.SetFileName(require_data(*parts))
            reader.Update()
            values = as_array(reader.GetOutput(), reader.GetOutput().GetPointData().GetScalars().GetName())
            if window is not None:
                values = values[window]
            values = values.astype(numpy.float32)
            image = toporoot.image_from_array(values)
            for connectivity in (26, 6):
                f, errors = simplify(image, s, connectivity=connectivity)
                self.assertEqual(errors, [], parts)
                out = f.GetOutput()
                self.assertEqual(field(out, "BettiBefore"), oracle(values >= s, connectivity), parts)
                self.assertEqual(field(out, "BettiAfter"),
                                 oracle(as_array(out, "Label").astype(bool), connectivity), parts)

    def test_morphological_mode(self):
        values = (smooth_volume(3) >= 0.5).astype(numpy.float32)
        image = toporoot.image_from_array(values)
        f, errors = simplify(image, 0.5, CandidateMethod=2, MorphologicalRadius=1.5)
        self.assertEqual(errors, [])
        out = f.GetOutput()
        self.assertEqual(field(out, "BettiAfter"), oracle(as_array(out, "Label").astype(bool), 26))
        self.assertLess(sum(field(out, "BettiAfter")), sum(field(out, "BettiBefore")))

    def test_mask_mode(self):
        values = smooth_volume(4)
        image = toporoot.image_from_array(values)
        for name, mask in (("kernel", values >= 0.55), ("nbhd", values >= 0.45)):
            a = numpy_support.numpy_to_vtk(
                numpy.ascontiguousarray(mask.astype(numpy.uint8).transpose(2, 1, 0)).ravel(), deep=True)
            a.SetName(name)
            image.GetPointData().AddArray(a)
        f, errors = simplify(image, 0.5, CandidateMethod=1, KernelArrayName="kernel",
                             NeighbourhoodArrayName="nbhd")
        self.assertEqual(errors, [])
        out = f.GetOutput()
        label = as_array(out, "Label").astype(bool)
        self.assertEqual(field(out, "BettiAfter"), oracle(label, 26))
        self.assertTrue(label[values >= 0.55].all())
        self.assertFalse((label & (values < 0.45)).any())


class AutomaticThresholdTest(unittest.TestCase):
    def test_float_data_gets_fills(self):
        """On a [0, 1] float volume the automatic N lies below S (a level is
        1/255 of the range there), so fills exist; before, N was S."""
        values = smooth_volume(9, (30, 28, 26))
        values = numpy.where(values < 0.47, 0.0, values)  # a dark background, the mode, as in CT
        values = (values / values.max()).astype(numpy.float32)
        s = float(numpy.quantile(values[values > 0], 0.5))
        f, errors = simplify(toporoot.image_from_array(values), s)
        self.assertEqual(errors, [])
        out = f.GetOutput()
        n = out.GetFieldData().GetArray("NeighbourhoodThreshold").GetValue(0)
        self.assertLess(n, s)
        self.assertGreater(field(out, "CandidateVoxels")[2], 0)  # fill voxels
        # The same segmentation as the volume scaled by 1000 (any scale).
        g, errors = simplify(toporoot.image_from_array((values * 1000).astype(numpy.float32)), s * 1000)
        self.assertEqual(errors, [])
        numpy.testing.assert_array_equal(as_array(out, "Label"), as_array(g.GetOutput(), "Label"))


class BadInputTest(unittest.TestCase):
    def assertError(self, image, fragment, **kwargs):
        f, errors = simplify(image, **kwargs)
        self.assertTrue(any(fragment in e for e in errors), errors)
        self.assertEqual(f.GetOutput().GetPointData().GetNumberOfArrays(), 0)

    def test_thresholds_out_of_order(self):
        image = toporoot.image_from_array(smooth_volume(1))
        self.assertError(image, "N <= S <= K", s=0.5, n=0.6, k=0.7)
        self.assertError(image, "N <= S <= K", s=0.5, n=0.4, k=0.45)

    def test_thresholds_outside_range(self):
        image = toporoot.image_from_array(smooth_volume(1))
        self.assertError(image, "above the largest value", s=5.0)
        self.assertError(image, "every voxel", s=-1.0)
        self.assertError(image, "No shape voxel is in the kernel", s=0.5, n=0.4, k=2.0)

    def test_2d_constant_and_nan(self):
        self.assertError(toporoot.image_from_array(numpy.ones((9, 9, 1), numpy.float32)), "3D image", s=0.5)
        self.assertError(toporoot.image_from_array(numpy.zeros((6, 6, 6), numpy.float32)),
                         "shape would be empty", s=0.5)
        self.assertError(toporoot.image_from_array(numpy.ones((6, 6, 6), numpy.float32)), "constant", s=1.0)
        image = vtkImageData()
        image.SetDimensions(5, 5, 5)
        values = vtkFloatArray()
        values.SetName("v")
        values.SetNumberOfTuples(125)
        for i in range(125):
            values.SetValue(i, float(i % 7))
        values.SetValue(3, float("nan"))
        image.GetPointData().SetScalars(values)
        self.assertError(image, "NaN", s=3.0)

    def test_input_untouched(self):
        values = smooth_volume(2)
        image = toporoot.image_from_array(values)
        before = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).copy()
        simplify(image, 0.5)
        hollow = toporoot.vtkHollowStemFill()
        hollow.SetInputData(image)
        hollow.SetShapeThreshold(0.5)
        hollow.Update()
        self.assertTrue(numpy.array_equal(before, numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())))


class HollowStemFillTest(unittest.TestCase):
    def test_tube_with_dark_core(self):
        x, y, z = numpy.mgrid[0:25, 0:25, 0:30]
        r = numpy.hypot(x - 12, y - 12)
        values = numpy.zeros(x.shape, numpy.uint8)
        values[(r <= 8.5) & (z >= 2) & (z < 28)] = 100   # wall
        values[(r <= 5) & (z >= 4) & (z < 26)] = 40      # dark core
        values[(r <= 5) & ((z == 2) | (z == 3) | (z == 26) | (z == 27))] = 60  # caps: closed at N only
        image = toporoot.image_from_array(values)
        f = toporoot.vtkHollowStemFill()
        f.SetInputData(image)
        f.SetShapeThreshold(80)
        f.AutomaticNeighbourhoodThresholdOff()
        f.SetNeighbourhoodThreshold(50)
        f.Update()
        out = f.GetOutput()
        filled = as_array(out, "Intensity")
        self.assertEqual(out.GetPointData().GetScalars().GetDataType(), image.GetPointData().GetScalars().GetDataType())
        self.assertEqual(field(out, "VoidsFilled"), (1,))
        self.assertTrue((filled[values == 40] >= 80).all())
        self.assertEqual(oracle(filled >= 80, 26), (1, 0, 0))
        # Only the core and the caps closing it changed.
        changed = filled != values
        self.assertTrue(((values == 40) | (values == 60))[changed].all())

    def test_solid_shape_unchanged(self):
        values = numpy.zeros((16, 16, 16), numpy.float32)
        values[3:13, 3:13, 3:13] = 100
        image = toporoot.image_from_array(values)
        f = toporoot.vtkHollowStemFill()
        f.SetInputData(image)
        f.SetShapeThreshold(80)
        f.AutomaticNeighbourhoodThresholdOff()
        f.SetNeighbourhoodThreshold(50)
        f.Update()
        out = f.GetOutput()
        self.assertEqual(field(out, "VoxelsChanged"), (0,))
        self.assertTrue(numpy.array_equal(as_array(out, "Intensity"), values))

    def test_n_above_s_is_an_error(self):
        f = toporoot.vtkHollowStemFill()
        f.SetInputData(toporoot.image_from_array(smooth_volume(0)))
        f.SetShapeThreshold(0.5)
        f.AutomaticNeighbourhoodThresholdOff()
        f.SetNeighbourhoodThreshold(0.6)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertTrue(any("must not exceed" in e for e in errors.messages), errors.messages)


if __name__ == "__main__":
    run_tests()
