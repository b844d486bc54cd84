"""vtkNestedTopologicalSimplification from Python and `toporoot nested`, checked
against GUDHI and against independent per-shape simplification.

Every output shape {NestingIndex in 1..i} has the Betti numbers GUDHI computes
from its voxels, equal to those the filter reports; every strategy and input
mode (level sets, nesting index, masks) gives nested results between the kernel
and the neighbourhood; per-shape simplification with vtkTopologicalSimplification
is shown to break nesting on the same data; bad input gives one clear error.
"""
import os
import subprocess
import tempfile
import unittest

import numpy
from vtkmodules.util import numpy_support

import toporoot
from gudhi_oracle import betti as oracle
from toporoot_testing import ErrorCatcher, as_array, cli, require_data, run_tests, smooth_volume

STRATEGIES = {"beam": 0, "propagation": 1, "optimal": 2}


def add_array(image, name, values):
    a = numpy_support.numpy_to_vtk(numpy.ascontiguousarray(values.transpose(2, 1, 0)).ravel(), deep=True)
    a.SetName(name)
    image.GetPointData().AddArray(a)


def column(table, name):
    a = table.GetColumnByName(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def nested(inputs, mode=0, levels=(), strategy="beam", **extra):
    f = toporoot.vtkNestedTopologicalSimplification()
    for image in inputs:
        f.AddInputData(image)
    f.SetInputMode(mode)
    f.SetNumberOfLevels(len(levels))
    for i, level in enumerate(levels):
        f.SetLevel(i, level)
    f.SetStrategy(STRATEGIES[strategy])
    for key, value in extra.items():
        getattr(f, "Set" + key)(value)
    errors = ErrorCatcher(f)
    f.Update()
    return f, errors.messages


class NestedOracleTest(unittest.TestCase):
    def check(self, f, count, connectivity=26):
        """Each output shape against GUDHI and the table; returns the shapes."""
        out = f.GetOutput(0)
        table = f.GetOutputDataObject(1)
        index = as_array(out, "NestingIndex").astype(int)
        self.assertEqual(table.GetNumberOfRows(), count + 1)
        self.assertEqual(column(table, "shape")[-1], "total")
        shapes = []
        for i in range(1, count + 1):
            shape = (index >= 1) & (index <= i)
            b = oracle(shape, connectivity)
            self.assertEqual(b, tuple(int(column(table, "b%d_after" % k)[i - 1]) for k in range(3)), i)
            shapes.append(shape)
        return shapes

    def test_level_sets_every_strategy(self):
        for seed in range(4):
            values = smooth_volume(seed, (24, 22, 20))
            levels = (0.46, 0.5, 0.54)
            image = toporoot.image_from_array(values)
            for strategy in STRATEGIES:
                f, errors = nested([image], levels=levels, strategy=strategy, TimeLimit=30)
                self.assertEqual(errors, [])
                shapes = self.check(f, 3)
                table = f.GetOutputDataObject(1)
                before = after = 0
                for i, level in enumerate(sorted(levels, reverse=True)):
                    b = oracle(values >= level, 26)
                    self.assertEqual(b, tuple(int(column(table, "b%d_before" % k)[i]) for k in range(3)))
                    before += sum(b)
                    after += sum(oracle(shapes[i], 26))
                # These are sponges (level sets of smoothed noise near its median):
                # large pieces get the local search, which may leave a few handles.
                self.assertLess(after, before / 20, (seed, strategy))
                # The kernel (one brightest voxel) stays; nothing is lost outside the grid.
                self.assertTrue(shapes[0][numpy.unravel_index(numpy.argmax(values), values.shape)])

    def test_six_connectivity(self):
        values = smooth_volume(11, (24, 22, 20))
        f, errors = nested([toporoot.image_from_array(values)], levels=(0.47, 0.52), Connectivity=6)
        self.assertEqual(errors, [])
        self.check(f, 2, connectivity=6)

    def test_masks_and_index_agree(self):
        values = smooth_volume(5, (24, 22, 20))
        masks = [values >= 0.55, values >= 0.5, values >= 0.45]
        images = []
        for m in masks:
            images.append(toporoot.image_from_array(m.astype(numpy.uint8)))
        f, errors = nested(images, mode=2)
        self.assertEqual(errors, [])
        by_masks = as_array(f.GetOutput(0), "NestingIndex")
        self.check(f, 3)
        index = numpy.zeros(values.shape, numpy.uint16)
        for i in reversed(range(3)):
            index[masks[i]] = i + 1
        g, errors = nested([toporoot.image_from_array(index)], mode=1)
        self.assertEqual(errors, [])
        self.assertTrue(numpy.array_equal(as_array(g.GetOutput(0), "NestingIndex"), by_masks))

    def test_kernel_and_neighbourhood_are_respected(self):
        values = smooth_volume(6, (24, 22, 20))
        image = toporoot.image_from_array(values)
        f, errors = nested([image], levels=(0.5, 0.46), UseKernelThreshold=True, KernelThreshold=0.56,
                           UseNeighbourhoodThreshold=True, NeighbourhoodThreshold=0.43)
        self.assertEqual(errors, [])
        index = as_array(f.GetOutput(0), "NestingIndex").astype(int)
        self.assertTrue((index[values >= 0.56] == 1).all())
        self.assertTrue((index[values < 0.43] == 0).all())
        self.check(f, 2)

    def test_independent_simplification_breaks_nesting(self):
        """On a level-set sequence where simplifying each level alone (the
        single-shape filter, one kernel voxel, the whole grid as neighbourhood)
        gives shapes that are not nested, the nested filter's are, and as simple."""
        values = smooth_volume(21, (30, 28, 26))
        levels = (0.53, 0.5, 0.47)
        brightest = numpy.zeros(values.shape, numpy.uint8)
        brightest[numpy.unravel_index(numpy.argmax(values), values.shape)] = 1
        image = toporoot.image_from_array(values)
        add_array(image, "kernel", brightest)
        add_array(image, "all", numpy.ones(values.shape, numpy.uint8))
        alone = []
        for level in sorted(levels, reverse=True):
            s = toporoot.vtkTopologicalSimplification()
            s.SetInputData(image)
            s.SetShapeThreshold(level)
            s.SetCandidateMethod(1)
            s.SetKernelArrayName("kernel")
            s.SetNeighbourhoodArrayName("all")
            s.Update()
            alone.append(as_array(s.GetOutput(), "Label").astype(bool))
        violations = sum(int((alone[i] & ~alone[i + 1]).sum()) for i in range(len(levels) - 1))
        self.assertGreater(violations, 0)
        f, errors = nested([image], levels=levels, GeometricCost=1)  # |I - level|, as alone
        self.assertEqual(errors, [])
        shapes = self.check(f, 3)
        # As simple as the shapes simplified alone, give or take a handle the
        # local search leaves in these sponges.
        nested_total = sum(sum(oracle(shape, 26)) for shape in shapes)
        alone_total = sum(sum(oracle(shape, 26)) for shape in alone)
        self.assertLessEqual(nested_total, alone_total + 3)

    def test_real_volumes(self):
        for parts, levels in ((("volumes", "HeadMRVolume.mhd"), (50, 80, 110)),
                              (("volumes", "headsq", "quarter.nhdr"), (700, 1100, 1500))):
            reader = toporoot.vtkImageStackReader()
            reader.SetFileName(require_data(*parts))
            f = toporoot.vtkNestedTopologicalSimplification()
            f.SetInputConnection(reader.GetOutputPort())
            f.SetNumberOfLevels(len(levels))
            for i, level in enumerate(levels):
                f.SetLevel(i, level)
            errors = ErrorCatcher(f)
            f.Update()
            self.assertEqual(errors.messages, [], parts)
            self.check(f, len(levels))

    def test_bad_input(self):
        values = smooth_volume(8, (24, 22, 20))
        image = toporoot.image_from_array(values)
        cases = [
            (dict(levels=()), "No levels"),
            (dict(levels=(0.5, 0.5)), "twice"),
            (dict(levels=(5.0,)), "empty"),
            (dict(levels=(0.5,), UseKernelThreshold=True, KernelThreshold=0.4), "KernelThreshold"),
            (dict(levels=(0.5,), UseNeighbourhoodThreshold=True, NeighbourhoodThreshold=0.6),
             "NeighbourhoodThreshold"),
            (dict(levels=(0.5,), KernelArrayName="nothing"), "kernel array"),
        ]
        for extra, fragment in cases:
            f, errors = nested([image], **extra)
            self.assertTrue(errors, extra)
            self.assertIn(fragment, errors[0], extra)
            self.assertEqual(f.GetOutput(0).GetPointData().GetArray("NestingIndex"), None)
        a = toporoot.image_from_array((values >= 0.5).astype(numpy.uint8))
        b = toporoot.image_from_array((values >= 0.55).astype(numpy.uint8))
        f, errors = nested([a, b], mode=2)  # outer first: not nested
        self.assertIn("not nested", errors[0])
        f, errors = nested([toporoot.image_from_array(values * 3.5)], mode=1)
        self.assertIn("whole numbers", errors[0])
        f, errors = nested([a, b], mode=0, levels=(0.5,))
        self.assertIn("MASKS", errors[0])


class NestedCliTest(unittest.TestCase):
    def run_cli(self, *args):
        return subprocess.run([cli(), "nested", *args, "--no-progress"], capture_output=True, text=True)

    def test_levels_table_and_output(self):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter
        values = smooth_volume(2, (24, 22, 20))
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "image.vti")
            w = vtkXMLImageDataWriter()
            w.SetInputData(toporoot.image_from_array(values))
            w.SetFileName(path)
            w.Write()
            out = os.path.join(d, "nest.vti")
            table = os.path.join(d, "shapes.csv")
            r = self.run_cli(path, "--levels", "0.46,0.54,0.5", "--out", out, "--table", table,
                             "--strategy", "optimal")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("total", r.stdout)
            reader = vtkXMLImageDataReader()
            reader.SetFileName(out)
            reader.Update()
            index = as_array(reader.GetOutput(), "NestingIndex").astype(int)
            for i, level in enumerate((0.54, 0.5, 0.46)):
                after = oracle((index >= 1) & (index <= i + 1), 26)
                self.assertLess(sum(after), sum(oracle(values >= level, 26)))
            with open(table) as t:
                lines = t.read().splitlines()
            self.assertEqual(len(lines), 5)
            self.assertTrue(lines[0].startswith("shape,level,b0_before"))
            # Bad input: one sentence, non-zero exit, nothing written.
            os.remove(out)
            r = self.run_cli(path, "--levels", "0.5,x", "--out", out)
            self.assertEqual(r.returncode, 2)
            self.assertIn("--levels", r.stderr)
            r = self.run_cli(path, "--levels", "9", "--out", out)
            self.assertEqual(r.returncode, 1)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertFalse(os.path.exists(out))
            r = self.run_cli(path, "--out", path)
            self.assertNotEqual(r.returncode, 0)


if __name__ == "__main__":
    run_tests()
