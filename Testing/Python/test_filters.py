"""The toporoot package as plain VTK filters (system python3 + ParaView's VTK)."""
import unittest

import numpy
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData

import toporoot
from toporoot_testing import ErrorCatcher, as_array, run_tests


def torus_image():
    x, y, z = numpy.mgrid[0:40, 0:40, 0:16]
    rho = numpy.hypot(x - 19.5, y - 19.5) - 12
    inside = rho ** 2 + (z - 7.5) ** 2 <= 4.5 ** 2
    # A grayscale image: 100 inside, 10 outside.
    return toporoot.image_from_array(numpy.where(inside, 100, 10).astype(numpy.uint8))


def betti_filter(image, threshold, connectivity=26):
    f = toporoot.vtkBettiNumbers()
    f.SetInputData(image)
    f.SetThreshold(threshold)
    f.SetConnectivity(connectivity)
    return f


class BettiFilterTest(unittest.TestCase):
    def test_torus_table_and_field_data(self):
        f = betti_filter(torus_image(), 50)
        f.Update()
        table = f.GetOutput()
        row = toporoot.table_row(table)
        self.assertEqual((row["Beta0"], row["Beta1"], row["Beta2"]), (1, 1, 0))
        self.assertEqual(row["EulerCharacteristic"], 0)
        fd = table.GetFieldData()
        self.assertEqual([fd.GetArray("BettiNumbers").GetComponent(0, i) for i in range(3)],
                         [1, 1, 0])
        self.assertEqual(fd.GetArray("Threshold").GetValue(0), 50)
        self.assertEqual(fd.GetAbstractArray("TopoRootVersion").GetValue(0), toporoot.__version__)

    def test_bit_array_mask(self):
        """A vtkBitArray (outside vtkTemplateMacro's types) is read, not skipped."""
        from vtkmodules.vtkCommonCore import vtkBitArray
        image = torus_image()
        values = image.GetPointData().GetScalars()
        bits = vtkBitArray()
        bits.SetName("mask")
        bits.SetNumberOfTuples(values.GetNumberOfTuples())
        for i in range(values.GetNumberOfTuples()):
            bits.SetValue(i, 1 if values.GetValue(i) > 50 else 0)
        mask = vtkImageData()
        mask.CopyStructure(image)
        mask.GetPointData().SetScalars(bits)
        f = betti_filter(mask, 0.5)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertEqual(errors.messages, [])
        row = toporoot.table_row(f.GetOutput())
        self.assertEqual((row["Beta0"], row["Beta1"], row["Beta2"]), (1, 1, 0))

    def test_threshold_selects_shape(self):
        # Below the background value every voxel is in the shape: reported, not computed.
        f = betti_filter(torus_image(), 5)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertTrue(any("every voxel" in m for m in errors.messages), errors.messages)
        f = betti_filter(torus_image(), 101)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertTrue(any("empty" in m for m in errors.messages), errors.messages)

    def test_rejects_2d_image(self):
        image = toporoot.image_from_array(numpy.ones((10, 10, 1), dtype=numpy.uint8))
        f = betti_filter(image, 0.5)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertTrue(any("3D image" in m for m in errors.messages), errors.messages)
        self.assertEqual(f.GetOutput().GetNumberOfColumns(), 0)

    def test_rejects_nan(self):
        image = vtkImageData()
        image.SetDimensions(4, 4, 4)
        values = vtkFloatArray()
        values.SetName("density")
        values.SetNumberOfTuples(64)
        for i in range(64):
            values.SetValue(i, float(i))
        values.SetValue(10, float("nan"))
        image.GetPointData().SetScalars(values)
        f = betti_filter(image, 20)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertTrue(any("NaN" in m for m in errors.messages), errors.messages)

    def test_rejects_bad_connectivity(self):
        f = betti_filter(torus_image(), 50, connectivity=18)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertTrue(any("6 or 26" in m for m in errors.messages), errors.messages)

    def test_missing_scalars(self):
        image = vtkImageData()
        image.SetDimensions(4, 4, 4)
        f = betti_filter(image, 1)
        errors = ErrorCatcher(f)
        f.Update()
        self.assertTrue(any("no scalar array" in m for m in errors.messages), errors.messages)

    def test_input_is_not_modified(self):
        """Every filter leaves every value of its input as it was."""
        from vtkmodules.util import numpy_support
        image = torus_image()
        before = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).copy()
        mtime = image.GetMTime()
        filters = [betti_filter(image, 50)]
        for make in (toporoot.vtkTopologicalSimplification, toporoot.vtkHollowStemFill):
            f = make()
            f.SetInputData(image)
            f.SetShapeThreshold(50)
            filters.append(f)
        skeleton = toporoot.vtkRootSkeleton()
        skeleton.SetInputData(image)
        filters.append(skeleton)
        for f in filters:
            f.Update()
            after = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
            self.assertTrue(numpy.array_equal(before, after), f.GetClassName())
            self.assertEqual(image.GetPointData().GetNumberOfArrays(), 1, f.GetClassName())
        self.assertEqual(image.GetMTime(), mtime)

    def test_hollow_fill_in_place_only_when_its_input_is_released(self):
        """A hollow ball (inside 0; shell 100, but 30 over a cap, so open at
        S = 50 and closed at N = 20) is filled the same copied or in place; in
        place only when the producer releases its data after the fill, and
        then its array is the output's."""
        from vtkmodules.util import numpy_support
        from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
        x, y, z = numpy.mgrid[0:24, 0:24, 0:24]
        r = numpy.sqrt((x - 11.5) ** 2 + (y - 11.5) ** 2 + (z - 11.5) ** 2)
        ball = numpy.where(r <= 6, 0, numpy.where(r <= 9, numpy.where(x > 17, 30, 100), 0)).astype(numpy.uint8)

        def fill(release):
            image = toporoot.image_from_array(ball.copy())
            producer = vtkTrivialProducer()
            producer.SetOutput(image)
            if release:
                producer.ReleaseDataFlagOn()
            f = toporoot.vtkHollowStemFill()
            f.SetInputConnection(producer.GetOutputPort())
            f.SetShapeThreshold(50)
            f.AutomaticNeighbourhoodThresholdOff()
            f.SetNeighbourhoodThreshold(20)
            array = image.GetPointData().GetScalars()
            before = numpy_support.vtk_to_numpy(array).copy()
            f.Update()
            out = f.GetOutput().GetPointData().GetScalars()
            return image, array, before, out, numpy_support.vtk_to_numpy(out).copy()

        image, array, before, out, copied = fill(False)
        self.assertGreater(int((copied != before).sum()), 100)  # the inside was raised to S
        self.assertTrue(numpy.array_equal(numpy_support.vtk_to_numpy(array), before))
        self.assertNotEqual(out.GetAddressAsString("vtkDataArray"), array.GetAddressAsString("vtkDataArray"))
        image, array, before, out, in_place = fill(True)
        self.assertTrue(numpy.array_equal(in_place, copied))
        self.assertEqual(out.GetAddressAsString("vtkDataArray"), array.GetAddressAsString("vtkDataArray"))
        self.assertEqual(image.GetNumberOfPoints(), 0)  # released by the pipeline, as asked

    def test_released_reader_reads_its_file_again_after_an_in_place_fill(self):
        """A .vti reader whose output is released is filled in place; a second
        run at another S reads the file again, as if nothing had been filled."""
        import os
        import tempfile
        from vtkmodules.util import numpy_support
        from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
        x, y, z = numpy.mgrid[0:24, 0:24, 0:24]
        r = numpy.sqrt((x - 11.5) ** 2 + (y - 11.5) ** 2 + (z - 11.5) ** 2)
        ball = numpy.where(r <= 6, 0, numpy.where(r <= 9, numpy.where(x > 17, 30, 100), 0)).astype(numpy.uint8)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "ball.vti")
            w = vtkXMLImageDataWriter()
            w.SetFileName(path)
            w.SetInputData(toporoot.image_from_array(ball))
            w.Write()

            def fill(s, release):
                reader = toporoot.vtkImageStackReader()
                reader.SetFileName(path)
                if release:
                    reader.ReleaseDataFlagOn()
                f = toporoot.vtkHollowStemFill()
                f.SetInputConnection(reader.GetOutputPort())
                f.AutomaticNeighbourhoodThresholdOff()
                f.SetNeighbourhoodThreshold(20)
                return reader, f

            changed = {}
            for s_value in (50, 40):
                _, fresh = fill(s_value, False)
                fresh.SetShapeThreshold(s_value)
                fresh.Update()
                changed[s_value] = fresh.GetOutput().GetFieldData().GetArray("VoxelsChanged").GetValue(0)
            self.assertGreater(changed[50], 100)
            reader, f = fill(50, True)
            f.SetShapeThreshold(50)
            f.Update()
            self.assertEqual(f.GetOutput().GetFieldData().GetArray("VoxelsChanged").GetValue(0), changed[50])
            f.SetShapeThreshold(40)
            f.Update()
            self.assertEqual(f.GetOutput().GetFieldData().GetArray("VoxelsChanged").GetValue(0), changed[40])
            reader.ReleaseDataFlagOff()
            reader.Modified()
            reader.Update()
            values = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
            self.assertEqual(sorted(numpy.unique(values).tolist()), [0, 30, 100])  # the file, unfilled

    def test_analysis_under_the_global_release_flag(self):
        """With vtkDataObject's global release flag on, the analysis gives what it
        gives without (its own chain runs with the flag off) and leaves the flag on."""
        from vtkmodules.util import numpy_support
        from vtkmodules.vtkCommonDataModel import vtkDataObject

        def analyse():
            source = toporoot.vtkRootPhantomSource()
            source.SetSeed(3)
            source.SetWhorls(2)
            source.SetNodalRoots(8)
            source.SetMaximumLevel(2)
            source.SetVoxelSize(0.1)
            a = toporoot.vtkRootAnalysis()
            a.SetInputConnection(source.GetOutputPort())
            a.AutomaticShapeThresholdOff()
            a.SetShapeThreshold(-0.025)
            a.AutomaticNeighbourhoodThresholdOff()
            a.SetNeighbourhoodThreshold(-0.1)
            a.AutomaticKernelThresholdOff()
            a.SetKernelThreshold(0)
            a.Update()
            label = numpy_support.vtk_to_numpy(a.GetSegmentation().GetPointData().GetArray("Label")).copy()
            return label, a.GetHierarchy().GetNumberOfCells(), toporoot.table_row(a.GetSystemTraits())

        plain = analyse()
        vtkDataObject.SetGlobalReleaseDataFlag(1)
        try:
            released = analyse()
            self.assertEqual(vtkDataObject.GetGlobalReleaseDataFlag(), 1)
        finally:
            vtkDataObject.SetGlobalReleaseDataFlag(0)
        self.assertGreater(int(plain[0].sum()), 1000)
        self.assertTrue(numpy.array_equal(plain[0], released[0]))
        self.assertEqual(plain[1], released[1])
        self.assertEqual(plain[2], released[2])

    def test_cell_data_scalars(self):
        # A label map on cells: dimensions are the cell counts.
        image = vtkImageData()
        image.SetDimensions(6, 6, 6)  # 5x5x5 cells
        values = vtkFloatArray()
        values.SetName("cells")
        values.SetNumberOfTuples(125)
        for i in range(125):
            values.SetValue(i, 1.0 if i == 62 else 0.0)  # the centre cell only
        image.GetCellData().SetScalars(values)
        f = betti_filter(image, 0.5)
        f.SetInputArrayToProcess(0, 0, 0, 1, "cells")  # 1 = cell association
        f.Update()
        row = toporoot.table_row(f.GetOutput())
        self.assertEqual((row["Beta0"], row["Beta1"], row["Beta2"]), (1, 0, 0))


def noisy_torus(dtype, scale=1):
    """The torus with +-40 noise (handles and islands to remove), as `dtype`."""
    rng = numpy.random.default_rng(4)
    x, y, z = numpy.mgrid[0:40, 0:40, 0:16]
    rho = numpy.hypot(x - 19.5, y - 19.5) - 12
    inside = rho ** 2 + (z - 7.5) ** 2 <= 4.5 ** 2
    values = numpy.where(inside, 140, 60) + rng.integers(-40, 41, size=inside.shape)
    return toporoot.image_from_array((values * scale).astype(dtype))


class StorageTest(unittest.TestCase):
    """Intensities read in their own type (or converted when the core cannot
    read the type as it is), outputs adopted from the core, ranges stored."""

    def simplify(self, image, scale=1):
        f = toporoot.vtkTopologicalSimplification()
        f.SetInputData(image)
        f.SetShapeThreshold(100 * scale)
        f.AutomaticNeighbourhoodThresholdOff()
        f.AutomaticKernelThresholdOff()
        f.SetNeighbourhoodThreshold(80 * scale)
        f.SetKernelThreshold(120 * scale)
        f.Update()
        return f

    def test_every_input_type_gives_the_same_result(self):
        reference = self.simplify(noisy_torus(numpy.uint8))
        label = as_array(reference.GetOutput(0), "Label")
        self.assertGreater(int(numpy.abs(as_array(reference.GetOutput(0), "Edit")).sum()), 0)
        # int64 has no view in the core: it goes through the float copy.
        for dtype, scale in ((numpy.int16, 1), (numpy.uint16, 100), (numpy.float32, 0.01),
                             (numpy.float64, 1), (numpy.int64, 1)):
            other = self.simplify(noisy_torus(dtype, scale), scale)
            numpy.testing.assert_array_equal(as_array(other.GetOutput(0), "Label"), label, err_msg=str(dtype))

    def test_automatic_thresholds_select_their_own_bin_for_doubles(self):
        # Values such as 10.1 round up in float; the automatic N and K come from
        # a float histogram, so float64 data must segment as its float32 copy.
        values = as_array(noisy_torus(numpy.float64), "Intensity") / 10.0
        for s in (9.0, 9.7, 10.0, 11.0):
            results = []
            for dtype in (numpy.float32, numpy.float64):
                f = toporoot.vtkTopologicalSimplification()
                f.SetInputData(toporoot.image_from_array(values.astype(dtype)))
                f.SetShapeThreshold(s)
                f.Update()
                results.append(as_array(f.GetOutput(0), "Label"))
                kernel = f.GetOutput(0).GetFieldData().GetArray("KernelThreshold").GetValue(0)
                self.assertGreater(kernel, s)
            numpy.testing.assert_array_equal(results[0], results[1], err_msg="S = %g" % s)

    def test_without_candidate_map_the_segmentation_is_the_same(self):
        image = noisy_torus(numpy.uint8)
        full = self.simplify(image)
        f = toporoot.vtkTopologicalSimplification()
        f.SetInputData(image)
        f.SetShapeThreshold(100)
        f.AutomaticNeighbourhoodThresholdOff()
        f.AutomaticKernelThresholdOff()
        f.SetNeighbourhoodThreshold(80)
        f.SetKernelThreshold(120)
        f.GenerateCandidateMapOff()
        f.Update()
        for name in ("Label", "Edit"):
            numpy.testing.assert_array_equal(as_array(f.GetOutput(0), name), as_array(full.GetOutput(0), name))
        candidates = f.GetOutput(1)
        self.assertEqual(candidates.GetPointData().GetNumberOfArrays(), 0)
        self.assertEqual(candidates.GetDimensions(), full.GetOutput(1).GetDimensions())
        self.assertEqual(candidates.GetFieldData().GetArray("GeometricCost").GetValue(0),
                         full.GetOutput(1).GetFieldData().GetArray("GeometricCost").GetValue(0))
        # The node map is sparse inside; NodeId, made from it, holds every
        # node of the graph, and the voxels of a node share its class.
        node = as_array(full.GetOutput(1), "NodeId").ravel()
        code = as_array(full.GetOutput(1), "Candidate").ravel()
        nodes = full.GetOutput(1).GetFieldData().GetArray("Nodes")
        total = sum(int(nodes.GetValue(k)) for k in range(nodes.GetNumberOfTuples() * nodes.GetNumberOfComponents()))
        self.assertEqual(sorted(set(node.tolist())), list(range(total)))
        voxel_class = numpy.array([0, 1, 2, 2, 3, 3])[code]
        for n in numpy.unique(node):
            self.assertEqual(len(numpy.unique(voxel_class[node == n])), 1, n)

    def test_output_ranges_are_the_values_ranges(self):
        f = self.simplify(noisy_torus(numpy.uint8))
        for port, name in ((0, "Label"), (0, "Edit"), (1, "Candidate"), (1, "NodeId")):
            out = f.GetOutput(port)
            values = as_array(out, name)
            self.assertEqual(tuple(out.GetPointData().GetArray(name).GetRange()),
                             (float(values.min()), float(values.max())), name)
        # A modified array gets its range recomputed, not the stored one.
        edit = f.GetOutput(0).GetPointData().GetArray("Edit")
        edit.SetValue(0, 5)
        edit.Modified()
        self.assertEqual(edit.GetRange()[1], 5.0)


if __name__ == "__main__":
    run_tests()
