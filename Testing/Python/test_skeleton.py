"""vtkRootSkeleton from Python and the skeleton CLI: topology, geometry, bad input."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy
from scipy import ndimage
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import toporoot
from gudhi_oracle import betti as oracle
from toporoot_testing import ErrorCatcher, cli, require_data, run_tests


def skeleton_of(values, **properties):
    f = toporoot.vtkRootSkeleton()
    f.SetInputData(toporoot.image_from_array(values))
    for k, v in properties.items():
        getattr(f, "Set" + k)(v)
    errors = ErrorCatcher(f)
    f.Update()
    return f.GetOutput(), errors.messages


def y_of_three_tubes():
    """Three tubes of radius 3, 24 long, from one point 120 degrees apart."""
    x, y, z = numpy.mgrid[0:60, 0:60, 0:16]
    mask = numpy.zeros(x.shape, bool)
    for angle in (0.0, 2.0944, 4.18879):
        for t in numpy.linspace(0, 24, 200):
            cx, cy = 30 + t * numpy.cos(angle), 30 + t * numpy.sin(angle)
            mask |= (x - cx) ** 2 + (y - cy) ** 2 + (z - 8) ** 2 <= 9
    return mask


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


class SkeletonTest(unittest.TestCase):
    def test_topology_matches_gudhi_on_random_shapes(self):
        rng = numpy.random.default_rng(4)
        for trial in range(12):
            smooth = ndimage.gaussian_filter(rng.random((40, 36, 30)), 2.0)
            mask = smooth > numpy.quantile(smooth, 0.7)
            # The skeleton theorem is for shapes without cavities: fill them.
            mask = ndimage.binary_fill_holes(mask)
            b0, b1, b2 = oracle(mask, 26)
            self.assertEqual(b2, 0)
            out, errors = skeleton_of(mask.astype(numpy.uint8))
            self.assertEqual(errors, [])
            self.assertEqual((field(out, "Components"), field(out, "Cycles")), (b0, b1), trial)

    def test_topology_on_real_crops(self):
        reader = toporoot.vtkImageStackReader()
        reader.SetFileName(require_data("ct-maize-root-crown"))
        reader.Update()
        image = reader.GetOutput()
        nx, ny, nz = image.GetDimensions()
        values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
        values = values.transpose(2, 1, 0)
        for window in ((slice(120, 220), slice(60, 160), slice(0, 80)),
                       (slice(150, 230), slice(100, 180), slice(200, 280))):
            crop = toporoot.image_from_array(values[window].astype(numpy.float32))
            simplify = toporoot.vtkTopologicalSimplification()
            simplify.SetInputData(crop)
            simplify.SetShapeThreshold(15)
            simplify.AutomaticNeighbourhoodThresholdOff()
            simplify.SetNeighbourhoodThreshold(11)
            simplify.AutomaticKernelThresholdOff()
            simplify.SetKernelThreshold(19)
            skeleton = toporoot.vtkRootSkeleton()
            skeleton.SetInputConnection(simplify.GetOutputPort(0))
            skeleton.SetInputArrayToProcess(0, 0, 0, 0, "Label")
            skeleton.Update()
            seg = simplify.GetOutput(0)
            label = numpy_support.vtk_to_numpy(seg.GetPointData().GetArray("Label"))
            label = label.reshape(seg.GetDimensions()[::-1]).transpose(2, 1, 0).astype(bool)
            b0, b1, b2 = oracle(label, 26)
            out = skeleton.GetOutput()
            self.assertEqual(field(out, "Components"), b0, window)
            if b2 == 0:  # cycles equal handles for shapes without cavities
                self.assertEqual(field(out, "Cycles"), b1, window)
            # The raw threshold, full of handles (cavities filled first).
            raw = ndimage.binary_fill_holes(values[window] >= 15)
            b0, b1, b2 = oracle(raw, 26)
            self.assertEqual(b2, 0)
            self.assertGreater(b1, 0)
            out, errors = skeleton_of(raw.astype(numpy.uint8))
            self.assertEqual(errors, [])
            self.assertEqual((field(out, "Components"), field(out, "Cycles")), (b0, b1), window)

    def test_polylines_radius_and_shared_junctions(self):
        mask = y_of_three_tubes()
        out, errors = skeleton_of(mask.astype(numpy.uint8) * 255)
        self.assertEqual(errors, [])
        self.assertEqual(out.GetNumberOfLines(), 3)
        self.assertEqual(field(out, "Junctions"), 1)
        # The three lines share their junction point.
        lines = out.GetLines()
        ids = numpy_support.vtk_to_numpy(lines.GetConnectivityArray())
        offsets = numpy_support.vtk_to_numpy(lines.GetOffsetsArray())
        ends = [ids[offsets[i]] for i in range(3)] + [ids[offsets[i + 1] - 1] for i in range(3)]
        self.assertEqual(max(ends.count(e) for e in ends), 3)
        radius = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("Radius"))
        self.assertTrue(((radius > 1.5) & (radius < 4.5)).mean() > 0.8)
        self.assertEqual(out.GetCellData().GetArray("BranchId").GetNumberOfTuples(), 3)

    def test_every_mask_type_gives_the_same_skeleton(self):
        # A byte mask is read where it is, other types are copied to bytes:
        # the same Y of three tubes either way, whatever the nonzero value.
        mask = y_of_three_tubes()
        outputs = []
        for values in (mask.astype(numpy.uint8), mask.astype(numpy.uint8) * 255, mask.astype(numpy.int8) * 7,
                       mask.astype(numpy.int16) * 300, mask.astype(numpy.float32)):
            out, errors = skeleton_of(values)
            self.assertEqual(errors, [], values.dtype)
            outputs.append(numpy_support.vtk_to_numpy(out.GetPoints().GetData()).copy())
        self.assertGreater(len(outputs[0]), 50)
        for other in outputs[1:]:
            self.assertTrue(numpy.array_equal(outputs[0], other))

    def test_resolution_prunes_only_beyond_the_voxel(self):
        # A thin side branch (radius 1) on a thick tube (radius 5): kept with the
        # voxel's resolution, pruned when nothing below 4 voxels is resolved.
        x, y, z = numpy.mgrid[0:70, 0:46, 0:40]
        mask = ((x >= 5) & (x <= 65) & ((y - 20) ** 2 + (z - 20) ** 2 <= 25)) | \
            (((x - 35) ** 2 + (z - 20) ** 2 <= 1) & (y >= 20) & (y <= 38))
        measured, _ = skeleton_of(mask.astype(numpy.uint8))
        same, _ = skeleton_of(mask.astype(numpy.uint8), Resolution=1.0)
        coarse, _ = skeleton_of(mask.astype(numpy.uint8), Resolution=4.0)
        self.assertEqual(field(measured, "Branches"), 3)
        self.assertTrue(numpy.array_equal(numpy_support.vtk_to_numpy(measured.GetPoints().GetData()),
                                          numpy_support.vtk_to_numpy(same.GetPoints().GetData())))
        self.assertEqual(field(coarse, "Branches"), 1)
        self.assertEqual(field(coarse, "Resolution"), 4.0)

    def test_spacing_gives_world_units(self):
        x, y, z = numpy.mgrid[0:50, 0:21, 0:21]
        mask = ((x >= 5) & (x <= 44) & ((y - 10) ** 2 + (z - 10) ** 2 <= 16)).astype(numpy.uint8)
        f = toporoot.vtkRootSkeleton()
        f.SetInputData(toporoot.image_from_array(mask, spacing=(0.1, 0.1, 0.1)))
        f.Update()
        self.assertAlmostEqual(field(f.GetOutput(), "TotalLength"), 4.0, delta=0.6)

    def test_bad_input(self):
        _, errors = skeleton_of(numpy.zeros((8, 8, 8), numpy.uint8))
        self.assertTrue(any("empty" in e for e in errors), errors)
        _, errors = skeleton_of(numpy.arange(512, dtype=numpy.float32).reshape(8, 8, 8))
        self.assertTrue(any("not a binary mask" in e for e in errors), errors)
        _, errors = skeleton_of(numpy.ones((8, 8, 1), numpy.uint8))
        self.assertTrue(any("3D image" in e for e in errors), errors)
        one = numpy.zeros((5, 5, 5), numpy.uint8)
        one[2, 2, 2] = 1
        out, errors = skeleton_of(one)
        self.assertEqual(errors, [])
        self.assertEqual((out.GetNumberOfPoints(), out.GetNumberOfVerts(), out.GetNumberOfLines()), (1, 1, 0))
        out, errors = skeleton_of(numpy.ones((12, 10, 8), numpy.uint8))
        self.assertEqual(errors, [])
        self.assertEqual(field(out, "Components"), 1)


class SkeletonCliTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="toporoot-skeleton-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_cli(self, *args):
        p = subprocess.run([cli(), *args], capture_output=True, text=True, timeout=300)
        return p.returncode, p.stdout, p.stderr

    def test_simplify_then_skeleton(self):
        from vtkmodules.vtkIOImage import vtkMetaImageWriter
        x, y, z = numpy.mgrid[0:40, 0:40, 0:16]
        rho = numpy.hypot(x - 19.5, y - 19.5) - 12
        ring = numpy.where(rho ** 2 + (z - 7.5) ** 2 <= 4.5 ** 2, 200, 10).astype(numpy.uint8)
        image = os.path.join(self.tmp, "ring.mha")
        w = vtkMetaImageWriter()
        w.SetInputData(toporoot.image_from_array(ring))
        w.SetFileName(image)
        w.Write()
        seg = os.path.join(self.tmp, "seg.vti")
        code, _, err = self.run_cli("simplify", image, "--S", "100", "--N", "50", "--K", "250",
                                    "--out", seg, "--no-progress")
        # K above the maximum: no kernel, refused.
        self.assertEqual(code, 1, err)
        code, _, err = self.run_cli("simplify", image, "--S", "100", "--N", "50", "--K", "200",
                                    "--out", seg, "--no-progress")
        self.assertEqual(code, 0, err)
        skel = os.path.join(self.tmp, "skel.vtp")
        code, out, err = self.run_cli("skeleton", seg, "--out", skel, "--format", "json")
        self.assertEqual(code, 0, err)
        row = json.loads(out)
        self.assertEqual((row["components"], row["cycles"]), (1, 1))
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(skel)
        reader.Update()
        self.assertGreater(reader.GetOutput().GetNumberOfPoints(), 10)
        self.assertIsNotNone(reader.GetOutput().GetPointData().GetArray("Radius"))
        code, _, err = self.run_cli("skeleton", seg, "--out", os.path.join(self.tmp, "x.vti"))
        self.assertEqual(code, 2)
        self.assertIn(".vtp", err)
        code, _, err = self.run_cli("skeleton", seg, "--out", skel, "--array", "Nope")
        self.assertEqual(code, 1)
        self.assertIn("no point array 'Nope'", err)
        code, _, err = self.run_cli("skeleton", image, "--out", skel)
        self.assertEqual(code, 1)
        self.assertIn("not a binary mask", err)
        for bad in ("0", "-1", "nan"):
            code, _, err = self.run_cli("skeleton", seg, "--out", skel, "--resolution", bad)
            self.assertEqual(code, 2, bad)
            self.assertIn("--resolution must be a", err.splitlines()[0])
        code, _, err = self.run_cli("analyze", image, "--out", os.path.join(self.tmp, "a"), "--resolution", "0")
        self.assertEqual(code, 2)
        self.assertIn("--resolution must be a positive length", err)


if __name__ == "__main__":
    run_tests()
