"""Hostile input through the command line: every malformed file is refused
with one readable sentence (exit 1, no 'std::' text), quickly and without
large allocations, and nothing is written in its place. Each case here was
crashed on, or silently misread, before (main c4d9807)."""
import os
import shutil
import struct
import zlib
import subprocess
import tempfile
import time
import unittest

from toporoot_testing import cli, run_tests

PLY_HEADER = ("ply\nformat ascii 1.0\nelement vertex {n}\nproperty float x\nproperty float y\n"
              "property float z\nproperty float radius\nelement edge {e}\nproperty int vertex1\n"
              "property int vertex2\nend_header\n")


def rsml(roots):
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<rsml><metadata><unit>cm</unit></metadata>'
            '<scene><plant>' + roots + '</plant></scene></rsml>\n')


def root(points, level=None, diameters=None, inner=""):
    props = '<properties><level value="%s"/></properties>' % level if level is not None else ""
    geometry = "<geometry><polyline>" + "".join(
        '<point x="%s" y="%s" z="%s"/>' % p for p in points) + "</polyline></geometry>"
    functions = ""
    if diameters is not None:
        functions = ('<functions><function name="diameter" domain="polyline">' +
                     "".join('<sample value="%s"/>' % d for d in diameters) + "</function></functions>")
    return "<root>" + props + geometry + functions + inner + "</root>"


STRAIGHT = [(0, 0, 0), (0, 0, 1), (0, 0, 2)]


class HostileInputTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="toporoot-hostile-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def write_bytes(self, name, data):
        path = os.path.join(self.tmp, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def refused(self, args, fragment, seconds=30, out=True):
        out = os.path.join(self.tmp, "out.vtp") if out else os.path.join(self.tmp, "none")
        start = time.monotonic()
        p = subprocess.run([cli(), *args] + (["--out", out] if out.endswith(".vtp") else []),
                           capture_output=True, text=True, timeout=seconds)
        self.assertLess(time.monotonic() - start, seconds)
        self.assertEqual(p.returncode, 1, p.stderr)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn(fragment, lines[0])
        self.assertNotIn("std::", p.stderr)
        self.assertFalse(os.path.exists(out), "a result was written for a refused input")
        return lines[0]

    def test_merge_reads_only_batch_tables(self):
        # Found by fuzz_cli_merge: a second folder's status.csv with other
        # columns segfaulted the merge (its rows were read by the first
        # header); a sample in two folders' status was taken twice.
        traits = "sample,total_length\nplant1,1.5\n"
        cases = [("sample,seconds\nplant1,2\n", None, "is not the status table of a batch"),
                 ("", None, "is not the status table of a batch"),
                 ("sample,status\nplant1,done\n", "sample,status,reason\nplant2,failed,x\n",
                  "other columns than the first folder's"),
                 ("sample,status\nplant1,done\n", "sample,status\nplant1,failed\n", "more than one folder")]
        for k, (status_a, status_b, fragment) in enumerate(cases):
            folders = []
            for name, status in (("a", status_a), ("b", status_b)):
                if status is None:
                    continue
                folder = os.path.join(self.tmp, "merge%d%s" % (k, name))
                os.makedirs(folder)
                with open(os.path.join(folder, "traits.csv"), "w") as f:
                    f.write(traits if name == "a" else traits.replace("plant1", "plant2"))
                with open(os.path.join(folder, "status.csv"), "w") as f:
                    f.write(status)
                folders.append(folder)
            out = os.path.join(self.tmp, "merged%d" % k)
            p = subprocess.run([cli(), "batch", "--merge", *folders, "--out", out], capture_output=True, text=True,
                               timeout=60)
            self.assertEqual(p.returncode, 1, p.stderr)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
            self.assertIn(fragment, p.stderr)
            self.assertFalse(os.path.exists(out), "the merge made its folder before refusing")

    def test_rsml_read_when_well_formed(self):
        path = self.write("good.rsml", rsml(root(STRAIGHT, level=1, diameters=[0.2, 0.2, 0.1],
                                                 inner=root([(0, 0, 1), (1, 0, 1)], level=2))))
        p = subprocess.run([cli(), "hierarchy", path, "--out", os.path.join(self.tmp, "h.vtp")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_rsml_non_numeric_coordinate(self):
        # Read as 0 (atof) before.
        self.refused(["hierarchy", self.write("abc.rsml", rsml(root([(0, 0, 0), ("abc", 0, 1)])))],
                     'x="abc", which is not a finite number')
        self.refused(["hierarchy", self.write("nan.rsml", rsml(root([(0, 0, 0), (0, "nan", 1)])))],
                     "not a finite number")

    def test_rsml_huge_level(self):
        # A row per level up to it: about 48 GB before.
        self.refused(["hierarchy", self.write("level.rsml", rsml(root(STRAIGHT, level=2147483647)))],
                     "a level is a whole number from 0 to 1000")
        self.refused(["hierarchy", self.write("level2.rsml", rsml(root(STRAIGHT, level="2.5")))],
                     "a level is a whole number")

    def test_rsml_diameters_per_point(self):
        # Radius 0 everywhere before, silently.
        self.refused(["hierarchy", self.write("d.rsml", rsml(root(STRAIGHT, diameters=[0.2, 0.1])))],
                     "2 diameter samples for 3 points")
        self.refused(["hierarchy", self.write("dn.rsml", rsml(root(STRAIGHT, diameters=[0.2, "x", 0.1])))],
                     "not a number of at least 0")

    def test_rsml_nested_deep(self):
        # 20 000 nested roots overflowed the stack.
        depth = 20000
        text = rsml("<root>" * depth + "</root>" * depth)
        self.refused(["hierarchy", self.write("deep.rsml", text)], "more than 1000 deep")

    def test_ply_self_loops(self):
        # A segmentation fault in cycle breaking before.
        path = self.write("loops.ply", PLY_HEADER.format(n=3, e=2) + "0 0 0 1\n0 0 1 1\n0 0 2 1\n1 1\n1 1\n")
        self.refused(["hierarchy", path], "no extent")

    def test_ply_huge_declared_count(self):
        # std::bad_alloc before: the declared count was allocated first.
        path = self.write("huge.ply", PLY_HEADER.format(n=4000000000, e=1) + "0 0 0 1\n")
        self.refused(["hierarchy", path], "more than TopoRoot indexes")
        path = self.write("big.ply", PLY_HEADER.format(n=100000000, e=1) + "0 0 0 1\n")
        self.refused(["hierarchy", path], "bytes after the header can hold")

    # Images: each refused by our own header check before ITK, VTK or libpng.
    def betti_refused(self, path, fragment):
        return self.refused(["betti", path, "--threshold", "1"], fragment, out=False)

    def metaimage(self, name, header_lines, raw=None):
        text = "".join(line + "\n" for line in header_lines)
        if raw is None:
            return self.write(name, text)
        return self.write_bytes(name, text.encode() + raw)

    def test_metaimage_header_is_plain_text_each_field_once(self):
        # Found by fuzz_cli_images: with ElementType twice (the first wrong)
        # MetaIO read the first, our check the last, and MetaIO printed four
        # lines of its own before our sentence.
        self.write_bytes("d.raw", bytes(8))
        lines = ["ObjectType = Image", "NDims = 3", "DimSize = 2 2 2", "ElementType = Image",
                 "ElementType = MET_UCHAR", "ElementDataFile = d.raw"]
        self.betti_refused(self.metaimage("twice.mhd", lines), "ElementType twice in its header")
        self.betti_refused(self.metaimage("bytes.mhd", ["ObjectType = Image\x7f"] + lines[1:3] + lines[4:]),
                           "not plain text")

    def test_metaimage_file_series_checked(self):
        # Found by fuzz_cli_images: a malformed series pattern, or a series with
        # a file missing, was read as an image of whatever memory held, and
        # MetaIO printed its own line.
        for k in range(1, 5):
            self.write_bytes("sl%02d.raw" % k, bytes((k * j) % 5 for j in range(16)))
        lines = ["ObjectType = Image", "NDims = 3", "DimSize = 4 4 4", "ElementType = MET_UCHAR"]
        ok = self.metaimage("series.mhd", lines + ["ElementDataFile = sl%02d.raw 1 4 1"])
        p = subprocess.run([cli(), "betti", ok, "--threshold", "1"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stderr, "")
        self.betti_refused(self.metaimage("pattern.mhd", lines + ["ElementDataFile = data.ra%w"]),
                           "a series is 'pattern first last step'")
        self.betti_refused(self.metaimage("format.mhd", lines + ["ElementDataFile = sl%s.raw 1 4 1"]),
                           "which is not one %d")
        self.betti_refused(self.metaimage("count.mhd", lines + ["ElementDataFile = sl%02d.raw 1 3 1"]),
                           "names 3 files in its series for 4 slices")
        os.remove(os.path.join(self.tmp, "sl04.raw"))
        self.betti_refused(ok, "cannot be read")

    def test_metaimage_well_formed_is_read(self):
        self.write_bytes("ok.raw", bytes(k % 7 for k in range(8 * 8 * 8)))
        path = self.metaimage("ok.mhd", ["ObjectType = Image", "NDims = 3", "DimSize = 8 8 8",
                                         "ElementType = MET_UCHAR", "ElementDataFile = ok.raw"])
        p = subprocess.run([cli(), "betti", path, "--threshold", "1"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_metaimage_short_raw(self):
        # Read as a padded image before: Betti numbers out of nothing.
        self.write_bytes("short.raw", bytes(10000))
        path = self.metaimage("short.mhd", ["ObjectType = Image", "NDims = 3", "DimSize = 100 100 100",
                                            "ElementType = MET_UCHAR", "ElementDataFile = short.raw"])
        e = self.betti_refused(path, "holds 10000 bytes of image data")
        self.assertIn("1000000 bytes", e)
        self.assertIn("truncated", e)
        self.write_bytes("long.raw", bytes(2000))
        path = self.metaimage("long.mhd", ["NDims = 3", "DimSize = 10 10 10", "ElementType = MET_UCHAR",
                                           "ElementDataFile = long.raw"])
        self.betti_refused(path, "larger than declared")
        path = self.metaimage("local.mha", ["NDims = 3", "DimSize = 10 10 10", "ElementType = MET_SHORT",
                                            "ElementDataFile = LOCAL"], raw=bytes(1000))
        self.betti_refused(path, "truncated")

    def test_metaimage_huge_and_malformed_headers(self):
        # Killed by signal 6 before.
        path = self.metaimage("huge.mha", ["NDims = 3", "DimSize = 100000 100000 100000",
                                           "ElementType = MET_UCHAR", "ElementDataFile = LOCAL"], raw=bytes(10))
        e = self.betti_refused(path, "not enough memory for a 100000x100000x100000 image")
        self.assertIn("1e+15 voxels", e)
        # A negative NDims hung ITK.
        path = self.metaimage("neg.mha", ["NDims = -3", "DimSize = 2 2 2", "ElementType = MET_UCHAR",
                                          "ElementDataFile = LOCAL"], raw=bytes(8))
        self.betti_refused(path, "a MetaImage has 1 to 16 dimensions")
        path = self.metaimage("dims.mha", ["NDims = 3", "DimSize = 2 x 2", "ElementType = MET_UCHAR",
                                           "ElementDataFile = LOCAL"], raw=bytes(8))
        self.betti_refused(path, "sizes are whole numbers")
        path = self.metaimage("spacing.mha", ["NDims = 3", "DimSize = 2 2 2", "ElementSpacing = 1 nan 1",
                                              "ElementType = MET_UCHAR", "ElementDataFile = LOCAL"], raw=bytes(8))
        self.betti_refused(path, "spacings are finite numbers above 0")

    def nifti(self, name, dims=(4, 4, 4), data=None, srow_x=(1.0, 0.0, 0.0, 0.0), pixdim=1.0):
        header = bytearray(348)
        struct.pack_into("<i", header, 0, 348)
        struct.pack_into("<8h", header, 40, len(dims), *dims, *([1] * (7 - len(dims))))
        struct.pack_into("<hh", header, 70, 2, 8)  # uint8, 8 bits
        struct.pack_into("<8f", header, 76, 1.0, pixdim, pixdim, pixdim, 1, 1, 1, 1)
        struct.pack_into("<f", header, 108, 352.0)
        struct.pack_into("<f", header, 112, 1.0)
        struct.pack_into("<hh", header, 252, 0, 1)  # qform 0, sform 1
        struct.pack_into("<4f", header, 280, *srow_x)
        struct.pack_into("<4f", header, 296, 0.0, 1.0, 0.0, 0.0)
        struct.pack_into("<4f", header, 312, 0.0, 0.0, 1.0, 0.0)
        header[344:348] = b"n+1\0"
        voxels = dims[0] * dims[1] * dims[2]
        return self.write_bytes(name, bytes(header) + bytes(4) + (data if data is not None else bytes(k % 7 for k in range(voxels))))

    def accepted(self, path, dims):
        p = subprocess.run([cli(), "betti", path, "--threshold", "1", "--format", "csv"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn(dims, p.stdout)
        self.assertEqual(p.stderr, "")  # nothing printed by the libraries behind our checks

    def test_compressed_data_is_inflated_and_counted(self):
        # ITK allocates the declared image before it inflates and leaves what
        # the stream does not fill as zeros: a stream of half the voxels, or
        # cut in the middle, was read as an image; 17 bytes declaring 1500^3
        # voxels allocated 3.4 GB.
        import gzip
        voxels = bytes((k * 37) % 251 for k in range(16 * 16 * 16))
        stream = zlib.compress(voxels)

        def mha(name, data, dims="16 16 16"):
            return self.write_bytes(name, b"ObjectType = Image\nNDims = 3\nDimSize = " + dims.encode() +
                                    b"\nElementType = MET_UCHAR\nCompressedData = True\nCompressedDataSize = %d\n"
                                    b"ElementDataFile = LOCAL\n" % len(data) + data)
        self.accepted(mha("ok.mha", stream), "16x16x16")
        self.betti_refused(mha("half.mha", zlib.compress(voxels[:2048])), "inflates to 2048 bytes")
        self.betti_refused(mha("cut.mha", stream[:len(stream) // 2]), "the file is truncated")
        self.betti_refused(mha("huge.mha", zlib.compress(bytes(1000)), "1500 1500 1500"),
                           "zlib cannot expand to the 1500x1500x1500 voxels")
        self.betti_refused(mha("more.mha", zlib.compress(voxels + voxels)), "larger than declared")
        # What VTK's MetaImage writer compresses is read.
        import numpy
        import toporoot
        from vtkmodules.vtkIOImage import vtkMetaImageWriter
        writer = vtkMetaImageWriter()
        writer.SetInputData(toporoot.image_from_array(numpy.arange(6 * 5 * 4, dtype=numpy.uint16).reshape(6, 5, 4)))
        writer.SetFileName(os.path.join(self.tmp, "vtk.mha"))
        writer.SetCompression(True)
        writer.Write()
        self.accepted(os.path.join(self.tmp, "vtk.mha"), "6x5x4")
        # NRRD with gzip encoding, attached and detached.
        header = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 16 16 16\nencoding: gzip\n"
        self.accepted(self.write_bytes("ok.nrrd", header.encode() + b"\n" + gzip.compress(voxels)), "16x16x16")
        self.betti_refused(self.write_bytes("half.nrrd", header.encode() + b"\n" + gzip.compress(voxels[:100])),
                           "inflates to 100 bytes")
        self.write_bytes("cut.raw.gz", gzip.compress(voxels)[:300])
        self.betti_refused(self.write("cut.nhdr", header + "data file: cut.raw.gz\n"), "the file is truncated")
        # .nii.gz: the header is read from inside the stream, and the data counted.
        with open(self.nifti("plain.nii"), "rb") as f:
            nifti = f.read()
        self.accepted(self.write_bytes("ok.nii.gz", gzip.compress(nifti)), "4x4x4")
        self.betti_refused(self.write_bytes("short.nii.gz", gzip.compress(nifti[:-20])), "the file is truncated")
        # gzip members one after the other (cat a.gz b.gz) are one file.
        self.accepted(self.write_bytes("members.nii.gz", gzip.compress(nifti[:400]) + gzip.compress(nifti[400:])),
                      "4x4x4")
        with open(self.nifti("nan.nii", srow_x=(float("nan"), 0.0, 0.0, 0.0)), "rb") as f:
            self.betti_refused(self.write_bytes("sform.nii.gz", gzip.compress(f.read())), "non-finite orientation")

    def tiff(self, name, pages):
        """A little-endian TIFF, one strip per page; each page is (tags, pixel bytes), tags {tag: value} of
        SHORT values, with StripOffsets and StripByteCounts added unless given."""
        out = bytearray(b"II*\0\0\0\0\0")
        directories = []
        for tags, pixels in pages:
            strip = len(out)
            out += pixels
            entries = dict(tags)
            entries.setdefault(273, strip)
            entries.setdefault(279, len(pixels))
            directories.append(entries)
        if len(out) % 2:
            out += b"\0"
        at = len(out)
        struct.pack_into("<I", out, 4, at)
        for k, entries in enumerate(directories):
            size = 2 + 12 * len(entries) + 4
            out += struct.pack("<H", len(entries))
            for tag in sorted(entries):
                out += struct.pack("<HHII", tag, 4 if tag in (273, 279) else 3, 1, entries[tag])
            out += struct.pack("<I", at + size if k + 1 < len(directories) else 0)
            at += size
        return self.write_bytes(name, bytes(out))

    def test_tiff_pages_checked(self):
        # Found by fuzz_cli_images: ITK sizes every page of a multi-page TIFF
        # by the first, and a second page without BitsPerSample (1 bit by
        # default) overflowed its scanline buffer.
        page = {256: 4, 257: 4, 258: 8, 259: 1, 262: 1, 277: 1}
        pixels = bytes(k % 3 for k in range(16))
        self.accepted(self.tiff("ok.tif", [(page, pixels), (page, pixels)]), "4x4x2")
        # Found by fuzz_cli_images: libtiff (inside ITK) printed its warnings to the terminal.
        self.accepted(self.tiff("tag.tif", [({**page, 512: 1}, pixels), (page, pixels)]), "4x4x2")
        no_bits = {t: v for t, v in page.items() if t != 258}
        self.betti_refused(self.tiff("bits.tif", [(page, pixels), (no_bits, pixels)]),
                           "(page 2) has 1 bits per sample")
        self.betti_refused(self.tiff("size.tif", [(page, pixels), ({**page, 256: 2}, pixels[:8])]),
                           "unlike the first page")
        self.betti_refused(self.tiff("outside.tif", [({**page, 273: 100000}, pixels)]), "outside the file")
        self.betti_refused(self.tiff("cut.tif", [(page, pixels), (page, pixels[:5])]), "the file is truncated")
        self.betti_refused(self.tiff("rgb.tif", [({**page, 277: 3, 262: 2}, pixels * 3)]),
                           "3 samples per pixel")
        with open(self.tiff("loop.tif", [(page, pixels)]), "r+b") as f:
            data = bytearray(f.read())
            first = struct.unpack_from("<I", data, 4)[0]
            struct.pack_into("<I", data, len(data) - 4, first)  # the last page points back to the first
            f.seek(0)
            f.write(data)
        self.betti_refused(os.path.join(self.tmp, "loop.tif"), "form a loop")

    def test_json_holds_any_name(self):
        # The hand-written JSON writer dropped control characters (and a
        # "nan" cell went out as a bare nan): names now round-trip.
        import json
        self.write_bytes("ok.raw", bytes(k % 7 for k in range(8 * 8 * 8)))
        name = "odd\tna\x01me \"q\" \u00e4.mhd"
        path = self.metaimage(name, ["ObjectType = Image", "NDims = 3", "DimSize = 8 8 8",
                                     "ElementType = MET_UCHAR", "ElementDataFile = ok.raw"])
        p = subprocess.run([cli(), "betti", path, "--threshold", "1", "--format", "json"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        row = json.loads(p.stdout.strip())
        self.assertEqual(row["input"], path)
        self.assertEqual(row["beta0"], 1)

    def test_content_must_match_the_name(self):
        # Found by fuzz_cli_images: ITK picks its reader by content and our
        # checks go by the name, so a PNG named .vtp reached libpng unchecked
        # (and aborted the process on a bad chunk).
        with open(self.write_bytes("p.png", self.png()), "rb") as f:
            png = f.read()
        self.betti_refused(self.write_bytes("p.vtp", png[:40]), "holds a PNG image but is not named .png")
        self.betti_refused(self.write_bytes("p.dat", png), "holds a PNG image but is not named .png")

    def test_nifti_checked(self):
        p = subprocess.run([cli(), "betti", self.nifti("ok.nii"), "--threshold", "1"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        # A non-finite sform aborted in ITK's matrix code.
        self.betti_refused(self.nifti("sform.nii", srow_x=(float("nan"), 0.0, 0.0, 0.0)),
                           "non-finite orientation")
        self.betti_refused(self.nifti("pixdim.nii", pixdim=float("inf")), "non-finite voxel spacing")
        # Truncated data was accepted.
        self.betti_refused(self.nifti("short.nii", data=bytes(10)), "truncated")
        # An unknown data type made the NIfTI library print its own error to the terminal.
        with open(self.nifti("type.nii"), "rb") as f:
            data = bytearray(f.read())
        struct.pack_into("<h", data, 70, 3)
        self.betti_refused(self.write_bytes("type3.nii", bytes(data)), "which is no NIfTI-1 type")

    def test_nrrd_checked(self):
        # 9 bytes segfaulted VTK's NRRD reader, tried after ITK refused the file.
        self.betti_refused(self.write("nine.nrrd", "NRRD0004\n"), "ends inside its NRRD header")
        # A header without its final newline hung.
        self.betti_refused(self.write("open.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n"
                                                   "encoding: raw"), "ends inside its NRRD header")
        self.betti_refused(self.write_bytes("short.nrrd", b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\n"
                                                         b"encoding: raw\n\n" + bytes(10)), "truncated")
        # Found by fuzz_cli_images: a NUL in "spacings" hung VTK's NRRD reader (ITK refuses it).
        self.betti_refused(self.write_bytes("nul.nrrd", b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n"
                                                       b"spacings: 1 1 \0\nencoding: raw\n\n" + bytes(8)),
                           "control character")
        self.betti_refused(self.write_bytes("word.nrrd", b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n"
                                                        b"spacings: 1 1 x\nencoding: raw\n\n" + bytes(8)),
                           "not a list of numbers")
        self.betti_refused(self.write("sizes.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 -4 4\n"
                                                    "encoding: raw\n\n"), "whole numbers of at least 1")
        path = self.write_bytes("ok.nrrd", b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\n"
                                           b"encoding: raw\n\n" + bytes(k % 7 for k in range(64)))
        p = subprocess.run([cli(), "betti", path, "--threshold", "1"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_nrrd_fallback_only_reads_what_the_header_declares(self):
        # Found by fuzz_cli_images: a detached 2D header of shorts without
        # "endian", which ITK refuses, segfaulted VTK's NRRD reader (the
        # fallback); ITK's own reason is the answer now.
        self.write_bytes("data.raw", bytes(40))
        self.betti_refused(self.write("flat.nhdr", "NRRD0004\ntype: short\ndimension: 2\nsizes: 2 2\n"
                                                   "encoding: raw\ndata file: data.raw\n"), "require endian info")
        # "space" with "spacings" (ITK refuses it) made VTK's reader take a
        # 2x2x2 volume for 2 components of a 2x2 image (it reads a short
        # first axis as components).
        self.write_bytes("cube.raw", bytes(range(8)))
        self.betti_refused(self.write("space.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n"
                                                    "spacings: 1 1 1\nspace: 3D-left-handed\nencoding: raw\n"
                                                    "data file: cube.raw\n"), "nrrdSpacingStatusScalarWithSpace")
        # The same deviation on a volume VTK reads as declared (VTK's headsq
        # data has it) is still read.
        self.write_bytes("volume.raw", bytes(k % 5 for k in range(16 * 5 * 4)))
        path = self.write("volume.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 16 5 4\nspacings: 1 1 2\n"
                                         "space: 3D-left-handed\nencoding: raw\ndata file: volume.raw\n")
        p = subprocess.run([cli(), "betti", path, "--threshold", "1", "--format", "csv"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("16x5x4", p.stdout)

    def png(self, width=8, height=8):
        def chunk(kind, data):
            return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
        rows = b"".join(b"\0" + bytes(range(width)) for _ in range(height))
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))

    def test_png_slices_checked(self):
        good = self.png()
        stack = os.path.join(self.tmp, "stack")
        os.makedirs(stack)
        for k in range(3):
            with open(os.path.join(stack, "%03d.png" % k), "wb") as f:
                f.write(good)
        p = subprocess.run([cli(), "betti", stack, "--threshold", "1"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        # Any libpng error aborted the process: a bad CRC, a slice cut short.
        damaged = bytearray(good)
        damaged[good.index(b"IDAT") + 6] ^= 0xFF
        with open(os.path.join(stack, "001.png"), "wb") as f:
            f.write(bytes(damaged))
        self.betti_refused(stack, "has a damaged IDAT chunk")
        with open(os.path.join(stack, "001.png"), "wb") as f:
            f.write(good[:len(good) - 20])
        self.betti_refused(stack, "is cut short")

    def test_vti_nested_deep(self):
        depth = 20000
        path = self.write("deep.vti", '<?xml version="1.0"?>\n<VTKFile type="ImageData">' + "<a>" * depth +
                          "</a>" * depth + "</VTKFile>\n")
        self.betti_refused(path, "more than 64 deep")

    def test_time_limits(self):
        # The VTK filters did not validate TimeLimit: infinity was undefined
        # behaviour, 1e10 s a deadline in the past.
        import numpy
        import toporoot
        volume = numpy.zeros((10, 10, 10), numpy.uint8)
        volume[2:8, 2:8, 2:8] = 200
        volume[5, 5, 5] = 0  # a cavity to fill
        image = toporoot.image_from_array(volume)
        for limit, ok in ((float("inf"), True), (1e10, True), (float("nan"), False), (-1.0, False)):
            f = toporoot.vtkTopologicalSimplification()
            f.SetInputData(image)
            f.SetShapeThreshold(100)
            f.SetTimeLimit(limit)
            f.GlobalWarningDisplayOff()
            self.assertEqual(bool(f.GetExecutive().Update()), ok, limit)
            if ok:
                reached = f.GetOutput().GetFieldData().GetArray("TimeLimitReached")
                self.assertEqual(int(reached.GetValue(0)), 0, limit)
        cube = os.path.join(self.tmp, "cube.vti")
        from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
        w = vtkXMLImageDataWriter()
        w.SetInputData(image)
        w.SetFileName(cube)
        w.Write()
        out = os.path.join(self.tmp, "s.vti")
        p = subprocess.run([cli(), "simplify", cube, "--out", out, "--S", "100", "--time-limit", "inf",
                            "--no-progress"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        for bad in ("nan", "-1", "abc"):
            p = subprocess.run([cli(), "simplify", cube, "--out", out + bad + ".vti", "--S", "100",
                                "--time-limit", bad], capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("--time-limit must be a number of seconds, at least 0 (inf: no limit)", p.stderr)

    def test_out_of_memory_is_one_sentence(self):
        # "Std::bad_alloc." before, from every filter.
        import resource

        def limit():
            resource.setrlimit(resource.RLIMIT_AS, (1500 * 2 ** 20, 1500 * 2 ** 20))
        p = subprocess.run([cli(), "phantom", "--out", os.path.join(self.tmp, "big"), "--voxel-size", "0.02",
                            "--no-progress"], capture_output=True, text=True, timeout=120, preexec_fn=limit)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        self.assertIn("Not enough memory for vtkRootPhantomSource", p.stderr)
        self.assertNotIn("std::", p.stderr)

    def test_full_disk_leaves_no_partial_result(self):
        # A file size limit (as a full disk) killed the process with SIGXFSZ
        # and left a partial temporary file.
        import resource
        phantom = os.path.join(self.tmp, "p")
        p = subprocess.run([cli(), "phantom", "--out", phantom, "--whorls", "1", "--nodal", "4", "--max-level", "1",
                            "--no-progress"], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)

        def limit():
            resource.setrlimit(resource.RLIMIT_FSIZE, (100000, 100000))
        out = os.path.join(self.tmp, "a")
        p = subprocess.run([cli(), "analyze", os.path.join(phantom, "image.vti"), "--out", out, "--no-progress"],
                           capture_output=True, text=True, timeout=300, preexec_fn=limit)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        self.assertIn("size limit", p.stderr)
        left = os.listdir(out) if os.path.isdir(out) else []
        self.assertFalse([f for f in left if ".tmp-" in f], left)
        self.assertNotIn("summary.json", left)

    def read_only_folder(self):
        """A folder on a read-only tmpfs (root may mount one), or one without
        write permission (others); None where neither holds."""
        folder = os.path.join(self.tmp, "read-only")
        os.makedirs(folder)
        if os.geteuid() != 0:
            os.chmod(folder, 0o555)
            return folder
        p = subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=1m", "tmpfs", folder], capture_output=True)
        return folder if p.returncode == 0 else None

    def test_read_only_output_folder_is_refused_before_any_work(self):
        folder = self.read_only_folder()
        if folder is None:
            self.skipTest("cannot make a read-only folder here (root without the right to mount)")
        try:
            os.makedirs(os.path.join(self.tmp, "samples"))
            self.write_bytes(os.path.join("samples", "ok.raw"), bytes(k % 7 for k in range(8 * 8 * 8)))
            image = self.metaimage(os.path.join("samples", "ok.mhd"),
                                   ["ObjectType = Image", "NDims = 3", "DimSize = 8 8 8",
                                    "ElementType = MET_UCHAR", "ElementDataFile = ok.raw"])
            why = "read-only file system" if os.geteuid() == 0 else "not writable"
            for args in (["analyze", image, "--out", folder],
                         ["analyze", image, "--out", os.path.join(folder, "new")],
                         ["simplify", image, "--out", os.path.join(folder, "s.vti")],
                         ["batch", os.path.dirname(image), "--out", folder]):
                p = subprocess.run([cli(), *args, "--no-progress"], capture_output=True, text=True, timeout=60)
                self.assertEqual(p.returncode, 1, (args, p.stderr))
                self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
                self.assertTrue(why in p.stderr or "cannot create the folder" in p.stderr, p.stderr)
        finally:
            if os.geteuid() == 0:
                subprocess.run(["umount", folder])

    def vtk_image(self, name, array='<DataArray type="UInt8" Name="I" format="ascii">0 1 2 3 4 5 6 7</DataArray>',
                  spacing="1 1 1", extent="0 1 0 1 0 1"):
        return self.write(name, '<?xml version="1.0"?>\n<VTKFile type="ImageData" version="1.0" '
                          'byte_order="LittleEndian"><ImageData WholeExtent="%s" Origin="0 0 0" Spacing="%s">'
                          '<Piece Extent="%s"><PointData Scalars="I">%s</PointData></Piece></ImageData>'
                          '</VTKFile>\n' % (extent, spacing, extent, array))

    def test_vtk_xml_checked(self):
        p = subprocess.run([cli(), "betti", self.vtk_image("ok.vti"), "--threshold", "1"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        # Each of these segfaulted or aborted VTK's XML reader, or was accepted.
        self.betti_refused(self.vtk_image("type.vti", '<DataArray type="Quux" Name="I" format="ascii">0</DataArray>'),
                           "of type 'Quux'")
        self.betti_refused(self.vtk_image("tuples.vti", '<DataArray type="Float64" Name="I" format="binary" '
                                                       'NumberOfTuples="900000000000">AAAA</DataArray>'),
                           "more than its")
        self.betti_refused(self.vtk_image("components.vti", '<DataArray type="UInt8" Name="I" format="ascii" '
                                                           'NumberOfComponents="99999999">0</DataArray>'),
                           "components")
        self.betti_refused(self.vtk_image("spacing.vti", spacing="1 abc 1"), "not three finite numbers above 0")
        # Found by fuzz_cli_images: a binary String array whose size field promises more
        # bytes than it holds segfaulted VTK's reader; a short numeric one was read as if whole.
        import base64
        framed = lambda data, size=None: base64.b64encode(struct.pack("<I", len(data) if size is None else size)
                                                          + data).decode()
        def field_strings(name, payload):
            return self.write(name, '<?xml version="1.0"?>\n<VTKFile type="ImageData" version="1.0"><ImageData '
                              'WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1"><FieldData><DataArray '
                              'type="String" Name="S" NumberOfTuples="2" format="binary">%s</DataArray></FieldData>'
                              '<Piece Extent="0 1 0 1 0 1"><PointData Scalars="I"><DataArray type="UInt8" Name="I" '
                              'format="ascii">0 1 2 3 4 5 6 7</DataArray></PointData></Piece></ImageData></VTKFile>\n'
                              % payload)
        self.betti_refused(field_strings("strings.vti", framed(b"ab", size=100)), "the file is truncated")
        self.betti_refused(field_strings("nul.vti", framed(b"abc\0")), "strings whose data ends 1")
        p = subprocess.run([cli(), "betti", field_strings("two.vti", framed(b"a\0b\0")), "--threshold", "1"],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.betti_refused(self.vtk_image("short.vti", '<DataArray type="UInt8" Name="I" format="binary">%s'
                                                       '</DataArray>' % framed(bytes(3), size=8)), "holds 3")
        self.betti_refused(self.vtk_image("extent.vti", extent="0 100000 0 100000 0 100000"), "not enough memory")
        # The same check guards the skeleton input of 'hierarchy'.
        path = self.write("bad.vtp", '<?xml version="1.0"?>\n<VTKFile type="PolyData"><PolyData>'
                                     '<Piece NumberOfPoints="99999999999999" NumberOfLines="1"></Piece>'
                                     '</PolyData></VTKFile>\n')
        self.refused(["hierarchy", path], "NumberOfPoints")

    def legacy(self, name, dims="2 2 2", spacing="1 1 1", points="8", scalars="SCALARS I unsigned_char 1",
               data=bytes(range(8)), mode="BINARY"):
        head = ("# vtk DataFile Version 3.0\nimage\n%s\nDATASET STRUCTURED_POINTS\nDIMENSIONS %s\n"
                "SPACING %s\nORIGIN 0 0 0\nPOINT_DATA %s\n%s\nLOOKUP_TABLE default\n"
                % (mode, dims, spacing, points, scalars))
        return self.write_bytes(name, head.encode() + data)

    def test_reader_messages_are_one_clean_line(self):
        # Found by fuzz_cli_images: VTK's message quoted a control byte of the
        # file to the terminal ("Unrecognized keyword: dimen\x06"), after a
        # warning line, so a failure took two lines.
        path = self.write_bytes("keyword.vtk", b"# vtk DataFile Version 3.0\nimage\nBINARY\n"
                                               b"DATASET STRUCTURED_POINTS\nDIMEN\x06\x00\x00\x00S 2 2 2\n")
        p = subprocess.run([cli(), "betti", path, "--threshold", "1"], capture_output=True, timeout=60)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(p.stderr.count(b"\n"), 1, p.stderr)
        self.assertFalse([c for c in p.stderr.rstrip(b"\n") if c < 0x20], p.stderr)
        self.assertIn(b"error: ", p.stderr)

    def test_legacy_vtk_checked(self):
        p = subprocess.run([cli(), "betti", self.legacy("ok.vtk"), "--threshold", "1"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        # Files VTK writes pass, binary and ASCII.
        import numpy
        import toporoot
        from vtkmodules.vtkIOLegacy import vtkStructuredPointsWriter
        volume = numpy.zeros((6, 5, 4), numpy.uint16)
        volume[1:5, 1:4, 1:3] = 300
        for binary in (True, False):
            w = vtkStructuredPointsWriter()
            w.SetInputData(toporoot.image_from_array(volume))
            path = os.path.join(self.tmp, "written-%d.vtk" % binary)
            w.SetFileName(path)
            if binary:
                w.SetFileTypeToBinary()
            w.Write()
            p = subprocess.run([cli(), "betti", path, "--threshold", "100", "--format", "csv"],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn(",1,0,0,", p.stdout.replace(" ", ""))
        # VTK 1.0 files have blank lines before the file type (the bundled ironProt.vtk).
        old_style = self.write_bytes("v1.vtk", b"# vtk DataFile Version 1.0\nIron\n\nBINARY\n\nDATASET STRUCTURED_POINTS\n"
                                               b"DIMENSIONS 2 2 2\nASPECT_RATIO 1 1 1\nORIGIN 0 0 0\n\n"
                                               b"POINT_DATA 8\nSCALARS s unsigned_char\nLOOKUP_TABLE default\n" +
                                     bytes(range(8)))
        p = subprocess.run([cli(), "betti", old_style, "--threshold", "1"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.betti_refused(self.legacy("short.vtk", data=bytes(3)), "more than the 3 bytes after its header hold")
        self.betti_refused(self.legacy("points.vtk", points="9"), "POINT_DATA 9 for DIMENSIONS 2x2x2")
        self.betti_refused(self.legacy("huge.vtk", dims="100000 100000 100000", points="1000000000000000"),
                           "not enough memory")
        self.betti_refused(self.legacy("spacing.vtk", spacing="1 nan 1"), "not three finite numbers above 0")
        self.betti_refused(self.legacy("type.vtk", scalars="SCALARS I quux 1"), "not a name, a VTK type")


if __name__ == "__main__":
    run_tests()
