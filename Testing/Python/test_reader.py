"""vtkImageStackReader on slice stacks and 3D files written here, and on bad input."""
import os
import shutil
import tempfile
import unittest

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import (vtkMetaImageWriter, vtkNIFTIImageWriter, vtkPNGWriter,
                                   vtkTIFFWriter)
from vtkmodules.vtkIOLegacy import vtkStructuredPointsWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

import toporoot
from toporoot_testing import ErrorCatcher, run_tests


def as_array(image):
    """Point scalars of an image as a NumPy array indexed [x, y, z]."""
    nx, ny, nz = image.GetDimensions()
    flat = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return flat.reshape(nz, ny, nx).transpose(2, 1, 0)


def read(path, expect_error=None, **properties):
    reader = toporoot.vtkImageStackReader()
    reader.SetFileName(path)
    for k, v in properties.items():
        getattr(reader, "Set" + k)(v)
    errors = ErrorCatcher(reader)
    reader.Update()
    if expect_error is None:
        assert not errors.messages, errors.messages
    return reader.GetOutput(), errors.messages


def write_slices(values, directory, writer_class, extension):
    """One file per z slice, named slice0, slice1, ... (not zero padded)."""
    os.makedirs(directory, exist_ok=True)
    for z in range(values.shape[2]):
        writer = writer_class()
        writer.SetInputData(toporoot.image_from_array(values[:, :, z:z + 1]))
        writer.SetFileName(os.path.join(directory, "slice%d.%s" % (z, extension)))
        writer.Write()


def write_multipage_tiff(path, values):
    """Uncompressed 16-bit grayscale TIFF, one page per z, rows top (high y) first."""
    import struct
    nx, ny, nz = values.shape
    pages = [numpy.ascontiguousarray(values[:, ::-1, z].T).astype("<u2").tobytes()
             for z in range(nz)]
    out = bytearray(b"II*\x00") + struct.pack("<I", 8)
    entries = 9
    ifd_size = 2 + 12 * entries + 4
    offset = 8
    for z, data in enumerate(pages):
        data_offset = offset + ifd_size
        next_ifd = data_offset + len(data) if z + 1 < nz else 0
        tags = [(256, 3, nx), (257, 3, ny), (258, 3, 16), (259, 3, 1), (262, 3, 1),
                (273, 4, data_offset), (277, 3, 1), (278, 3, ny), (279, 4, len(data))]
        out += struct.pack("<H", entries)
        for tag, kind, value in tags:
            out += struct.pack("<HHII", tag, kind, 1, value)
        out += struct.pack("<I", next_ifd) + data
        offset = next_ifd
    with open(path, "wb") as f:
        f.write(out)


class ReaderTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="toporoot-reader-")
        rng = numpy.random.default_rng(5)
        self.values8 = rng.integers(0, 255, size=(7, 5, 12)).astype(numpy.uint8)
        self.values16 = rng.integers(0, 65535, size=(7, 5, 12)).astype(numpy.uint16)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def path(self, *parts):
        return os.path.join(self.tmp, *parts)

    def test_png_stack_8_and_16_bit_in_natural_order(self):
        for values, name in ((self.values8, "png8"), (self.values16, "png16")):
            # 12 slices named slice0..slice11: natural order, not "slice10" < "slice2".
            write_slices(values, self.path(name), vtkPNGWriter, "png")
            image, _ = read(self.path(name), SliceSpacing=2.5)
            self.assertEqual(image.GetDimensions(), (7, 5, 12))
            self.assertEqual(image.GetSpacing()[2], 2.5)
            self.assertTrue(numpy.array_equal(as_array(image), values), name)
            self.assertEqual(image.GetPointData().GetScalars().GetDataTypeSize(),
                             values.dtype.itemsize)

    def test_tiff_stack_and_pattern(self):
        write_slices(self.values16, self.path("tif"), vtkTIFFWriter, "tif")
        image, _ = read(self.path("tif"))
        self.assertTrue(numpy.array_equal(as_array(image), self.values16))
        # A wildcard picks a subset: slice1, slice10, slice11.
        image, _ = read(self.path("tif", "slice1*.tif"))
        self.assertEqual(image.GetDimensions(), (7, 5, 3))
        self.assertTrue(numpy.array_equal(as_array(image)[:, :, 0], self.values16[:, :, 1]))
        self.assertTrue(numpy.array_equal(as_array(image)[:, :, 2], self.values16[:, :, 11]))

    def test_3d_files_keep_spacing_and_origin(self):
        source = toporoot.image_from_array(self.values16, spacing=(0.5, 0.25, 2.0),
                                           origin=(1.0, -2.0, 3.0))
        writers = {
            "volume.mha": vtkMetaImageWriter,
            "volume.nii": vtkNIFTIImageWriter,
            "volume.nii.gz": vtkNIFTIImageWriter,
            "volume.vti": vtkXMLImageDataWriter,
            "volume.vtk": vtkStructuredPointsWriter,
        }
        for name, writer_class in writers.items():
            writer = writer_class()
            writer.SetInputData(source)
            writer.SetFileName(self.path(name))
            writer.Write()
            image, _ = read(self.path(name))
            self.assertEqual(image.GetDimensions(), (7, 5, 12), name)
            self.assertTrue(numpy.array_equal(as_array(image), self.values16), name)
            for got, want in zip(image.GetSpacing(), (0.5, 0.25, 2.0)):
                self.assertAlmostEqual(got, want, places=5, msg=name)
            if not name.startswith("volume.nii"):  # NIfTI writer stores no origin by default
                for got, want in zip(image.GetOrigin(), (1.0, -2.0, 3.0)):
                    self.assertAlmostEqual(got, want, places=5, msg=name)

    def test_multipage_tiff_is_a_volume(self):
        # Written by hand: VTK's multi-page TIFF writer stores rows bottom first
        # while tagging the pages top-left, so it cannot serve as the reference.
        write_multipage_tiff(self.path("volume.tif"), self.values16)
        image, _ = read(self.path("volume.tif"))
        self.assertEqual(image.GetDimensions(), (7, 5, 12))
        self.assertTrue(numpy.array_equal(as_array(image), self.values16))

    def test_nrrd_header(self):
        raw = self.path("data.raw")
        self.values8.transpose(2, 1, 0).tofile(raw)
        with open(self.path("volume.nhdr"), "w") as f:
            f.write("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 7 5 12\n"
                    "spacings: 1.5 1.5 3\nencoding: raw\ndata file: data.raw\n")
        image, _ = read(self.path("volume.nhdr"))
        self.assertTrue(numpy.array_equal(as_array(image), self.values8))
        self.assertAlmostEqual(image.GetSpacing()[2], 3.0)

    def test_missing_directory(self):
        _, errors = read(self.path("nowhere", "*.png"), expect_error=True)
        self.assertTrue(any("does not exist" in m for m in errors), errors)
        _, errors = read(self.path("nothing.mha"), expect_error=True)
        self.assertTrue(any("does not exist" in m for m in errors), errors)

    def test_empty_directory(self):
        os.makedirs(self.path("empty"))
        _, errors = read(self.path("empty"), expect_error=True)
        self.assertTrue(any("no PNG or TIFF slices" in m for m in errors), errors)

    def test_mixed_slice_sizes(self):
        write_slices(self.values8, self.path("mixed"), vtkPNGWriter, "png")
        other = toporoot.image_from_array(numpy.zeros((4, 4, 1), dtype=numpy.uint8))
        writer = vtkPNGWriter()
        writer.SetInputData(other)
        writer.SetFileName(self.path("mixed", "slice5.png"))
        writer.Write()
        image, errors = read(self.path("mixed"), expect_error=True)
        self.assertTrue(any("all slices must match" in m for m in errors), errors)
        self.assertEqual(image.GetNumberOfPoints(), 0)

    def test_unreadable_png(self):
        os.makedirs(self.path("broken"))
        with open(self.path("broken", "0000.png"), "wb") as f:
            f.write(b"this is not a png file at all")
        _, errors = read(self.path("broken"), expect_error=True)
        self.assertTrue(errors and "0000.png" in errors[0], errors)

    def test_colour_png_is_rejected(self):
        rgb = numpy.zeros((4, 4, 1, 3), dtype=numpy.uint8)
        from vtkmodules.vtkCommonDataModel import vtkImageData
        image = vtkImageData()
        image.SetDimensions(4, 4, 1)
        array = numpy_support.numpy_to_vtk(rgb.reshape(-1, 3), deep=True)
        image.GetPointData().SetScalars(array)
        writer = vtkPNGWriter()
        writer.SetInputData(image)
        writer.SetFileName(self.path("rgb.png"))
        writer.Write()
        _, errors = read(self.path("rgb.png"), expect_error=True)
        self.assertTrue(any("components per pixel" in m for m in errors), errors)


if __name__ == "__main__":
    run_tests()
