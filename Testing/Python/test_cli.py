"""The toporoot command line: good runs, and one readable sentence on bad input."""
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy
from vtkmodules.vtkIOImage import vtkMetaImageWriter, vtkPNGWriter

import toporoot
from toporoot_testing import cli, run_tests


def run(*args):
    p = subprocess.run([cli(), *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


class CliTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="toporoot-cli-")
        x, y, z = numpy.mgrid[0:30, 0:30, 0:12]
        rho = numpy.hypot(x - 14.5, y - 14.5) - 9
        torus = numpy.where(rho ** 2 + (z - 5.5) ** 2 <= 3.5 ** 2, 200, 20).astype(numpy.uint8)
        cls.torus = os.path.join(cls.tmp, "torus.mha")
        writer = vtkMetaImageWriter()
        writer.SetInputData(toporoot.image_from_array(torus))
        writer.SetFileName(cls.torus)
        writer.Write()
        # The same ring, dimmer on one side: only the bright half is kernel.
        cls.halfring = os.path.join(cls.tmp, "halfring.mha")
        dim = numpy.where((torus == 200) & (x >= 15), 120, torus).astype(numpy.uint8)
        writer = vtkMetaImageWriter()
        writer.SetInputData(toporoot.image_from_array(dim))
        writer.SetFileName(cls.halfring)
        writer.Write()
        cls.slice = os.path.join(cls.tmp, "slice.png")
        png = vtkPNGWriter()
        png.SetInputData(toporoot.image_from_array(torus[:, :, 5:6]))
        png.SetFileName(cls.slice)
        png.Write()
        cls.broken = os.path.join(cls.tmp, "broken")
        os.makedirs(cls.broken)
        with open(os.path.join(cls.broken, "0001.png"), "wb") as f:
            f.write(b"\x89PNG but truncated")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def assertOneSentenceError(self, code, err, fragment, expected_code=1):
        self.assertEqual(code, expected_code, err)
        lines = err.strip().splitlines()
        self.assertEqual(len(lines), 1 if expected_code == 1 else 2, err)
        self.assertIn(fragment, lines[0])
        self.assertTrue(lines[0].startswith("toporoot "), err)

    def test_help(self):
        code, out, _ = run("--help")
        self.assertEqual(code, 0)
        self.assertIn("betti", out)
        code, out, _ = run("betti", "--help")
        self.assertEqual(code, 0)
        self.assertIn("--threshold", out)
        self.assertIn("--connectivity", out)
        code, _, err = run()
        self.assertEqual(code, 2)
        self.assertIn("usage", err)

    def test_version(self):
        code, out, _ = run("--version")
        self.assertEqual(code, 0)
        self.assertEqual(out.strip(), "toporoot " + toporoot.__version__)

    def test_demo(self):
        code, out, err = run("demo")
        self.assertEqual(code, 0, err)
        self.assertIn("torus", out)
        self.assertNotIn("MISMATCH", out)
        self.assertEqual(out.count(" ok"), 10)

    def test_betti_torus(self):
        before = digest(self.torus)
        for connectivity in ("26", "6"):
            code, out, err = run("betti", self.torus, "--threshold", "100",
                                 "--connectivity", connectivity, "--format", "json")
            self.assertEqual(code, 0, err)
            row = json.loads(out)
            self.assertEqual((row["beta0"], row["beta1"], row["beta2"]), (1, 1, 0))
            self.assertEqual(row["dimensions"], "30x30x12")
        self.assertEqual(digest(self.torus), before)

    def test_betti_table_and_csv(self):
        code, out, _ = run("betti", self.torus, "--threshold=100")
        self.assertEqual(code, 0)
        self.assertEqual(len(out.strip().splitlines()), 3)  # header, rule, row
        code, out, _ = run("betti", self.torus, "--threshold", "100", "--format", "csv")
        self.assertEqual(out.splitlines()[0],
                         "input,dimensions,threshold,connectivity,beta0,beta1,beta2,euler")

    def test_missing_file(self):
        code, _, err = run("betti", os.path.join(self.tmp, "missing.mha"), "--threshold", "1")
        self.assertOneSentenceError(code, err, "does not exist")

    def test_not_3d(self):
        code, _, err = run("betti", self.slice, "--threshold", "100")
        self.assertOneSentenceError(code, err, "3D image")

    def test_threshold_outside_range(self):
        code, _, err = run("betti", self.torus, "--threshold", "250")
        self.assertOneSentenceError(code, err, "above the largest value")
        code, _, err = run("betti", self.torus, "--threshold", "3")
        self.assertOneSentenceError(code, err, "every voxel")

    def test_unreadable_png(self):
        code, _, err = run("betti", self.broken, "--threshold", "1")
        self.assertOneSentenceError(code, err, "0001.png")

    def test_simplify(self):
        out = os.path.join(self.tmp, "seg.vti")
        candidates = os.path.join(self.tmp, "candidates.vti")
        before = digest(self.halfring)
        code, stdout, err = run("simplify", self.halfring, "--S", "100", "--N", "30", "--K", "150",
                                "--out", out, "--candidates", candidates, "--format", "json")
        self.assertEqual(code, 0, err)
        row = json.loads(stdout)
        self.assertEqual(row["betti_before"], "1/1/0")
        # Nothing lies between N and S, so no fill exists: the dim half is cut.
        self.assertEqual(row["betti_after"], "1/0/0")
        self.assertGreater(row["voxels_cut"], 0)
        self.assertEqual(digest(self.halfring), before)
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader
        reader = vtkXMLImageDataReader()
        reader.SetFileName(out)
        reader.Update()
        self.assertIsNotNone(reader.GetOutput().GetPointData().GetArray("Label"))
        self.assertIsNotNone(reader.GetOutput().GetPointData().GetArray("Edit"))
        self.assertTrue(os.path.exists(candidates))

    def test_simplify_bad_input(self):
        out = os.path.join(self.tmp, "seg2.vti")
        code, _, err = run("simplify", self.torus, "--S", "100", "--N", "150", "--out", out)
        self.assertOneSentenceError(code, err, "N <= S <= K")
        code, _, err = run("simplify", self.torus, "--S", "100", "--out", self.torus)
        self.assertOneSentenceError(code, err, "must name a .vti file", expected_code=2)
        same = os.path.join(self.tmp, "input.vti")
        code, _, err = run("simplify", same, "--S", "1", "--out", same)
        self.assertOneSentenceError(code, err, "refusing to overwrite", expected_code=2)
        code, _, err = run("simplify", self.torus, "--S", "100", "--out", out, "--mode", "magic")
        self.assertOneSentenceError(code, err, "must be one of", expected_code=2)
        code, _, err = run("simplify", self.slice, "--S", "100", "--out", out)
        self.assertOneSentenceError(code, err, "3D image")
        self.assertFalse(os.path.exists(out))

    def tube(self):
        """A tube with a dark core closed by caps at 60 (between N and S)."""
        x, y, z = numpy.mgrid[0:21, 0:21, 0:24]
        r = numpy.hypot(x - 10, y - 10)
        tube = numpy.zeros(x.shape, numpy.uint8)
        tube[(r <= 7.5) & (z >= 2) & (z < 22)] = 100
        tube[(r <= 4.5) & (z >= 4) & (z < 20)] = 40
        tube[(r <= 4.5) & ((z == 2) | (z == 3) | (z == 20) | (z == 21))] = 60
        path = os.path.join(self.tmp, "tube.mha")
        writer = vtkMetaImageWriter()
        writer.SetInputData(toporoot.image_from_array(tube))
        writer.SetFileName(path)
        writer.Write()
        return path

    def test_fill_hollow(self):
        path = self.tube()
        out = os.path.join(self.tmp, "filled.vti")
        code, stdout, err = run("fill-hollow", path, "--S", "80", "--N", "50", "--out", out,
                                "--format", "json")
        self.assertEqual(code, 0, err)
        row = json.loads(stdout)
        self.assertEqual(row["voids_filled"], 1)
        self.assertGreater(row["voxels_changed"], 0)
        code, _, err = run("fill-hollow", path, "--S", "80", "--N", "90", "--out", out)
        self.assertOneSentenceError(code, err, "must not exceed")

    def test_unwritable_output_fails_before_computing(self):
        code, _, err = run("simplify", self.torus, "--S", "100", "--out", "/proc/x.vti")
        self.assertOneSentenceError(code, err, "not writable")
        code, _, err = run("skeleton", self.torus, "--out", "/proc/x.vtp")
        self.assertOneSentenceError(code, err, "not writable")
        code, _, err = run("fill-hollow", self.torus, "--S", "100", "--out", "/proc/x.vti")
        self.assertOneSentenceError(code, err, "not writable")
        self.assertEqual([f for f in os.listdir(self.tmp) if f.startswith(".toporoot")], [])

    def test_thread_count_from_vtk_settings_changes_no_result(self):
        # A noisy phantom goes through the parallel rasteriser, distance
        # transform and Betti numbers at 1 and 2 threads: TOPOROOT_THREADS
        # sets exactly that many (VTK_SMP_MAX_THREADS would give one worker
        # twice on a 1-core machine), and the skeleton records it.
        outputs = []
        for threads in ("1", "2"):
            folder = os.path.join(self.tmp, "threads" + threads)
            env = dict(os.environ, TOPOROOT_THREADS=threads)
            for cmd in ([cli(), "phantom", "--out", folder, "--whorls", "1", "--nodal", "4", "--max-level", "2",
                         "--nodal-length", "1,2", "--noise", "0.02", "--no-progress"],
                        [cli(), "simplify", os.path.join(folder, "image.vti"), "--S", "0", "--N=-0.05", "--K", "0.05",
                         "--out", os.path.join(folder, "seg.vti"), "--no-progress"],
                        [cli(), "skeleton", os.path.join(folder, "seg.vti"), "--out", os.path.join(folder, "skel.vtp"),
                         "--no-progress"]):
                p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
                self.assertEqual(p.returncode, 0, p.stderr)
            # The skeleton file also carries the simplification's timings: compare its geometry.
            from vtkmodules.util.numpy_support import vtk_to_numpy
            from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(folder, "skel.vtp"))
            reader.Update()
            skeleton = reader.GetOutput()
            self.assertEqual(skeleton.GetFieldData().GetArray("Threads").GetValue(0), int(threads))
            outputs.append((digest(os.path.join(folder, "image.vti")),
                            vtk_to_numpy(skeleton.GetPoints().GetData()).tobytes(),
                            vtk_to_numpy(skeleton.GetPointData().GetArray("Radius")).tobytes(),
                            vtk_to_numpy(skeleton.GetLines().GetConnectivityArray()).tobytes()))
        self.assertGreater(len(outputs[0][1]), 0)
        self.assertEqual(outputs[0], outputs[1])
        # VTK's own cap holds too.
        folder = os.path.join(self.tmp, "threads1")
        p = subprocess.run([cli(), "skeleton", os.path.join(folder, "seg.vti"), "--out",
                            os.path.join(folder, "capped.vtp"), "--no-progress"], capture_output=True, text=True,
                           env=dict(os.environ, VTK_SMP_MAX_THREADS="1"), timeout=300)
        self.assertEqual(p.returncode, 0, p.stderr)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(folder, "capped.vtp"))
        reader.Update()
        self.assertEqual(reader.GetOutput().GetFieldData().GetArray("Threads").GetValue(0), 1)

    def test_runs_under_a_launcher(self):
        # The huge-pages restart must not exec the launcher (ld.so here,
        # valgrind alike) with our arguments.
        loader = "/lib64/ld-linux-x86-64.so.2"
        if not os.path.exists(loader):
            self.skipTest("no x86-64 dynamic loader at " + loader)
        p = subprocess.run([loader, cli(), "--version"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(p.stdout.startswith("toporoot "), p.stdout)

    def test_output_folder_with_a_trailing_slash(self):
        # "DIR/" names DIR itself: its parent is the working folder, which exists.
        p = subprocess.run([cli(), "phantom", "--out", "slash/", "--whorls", "1", "--nodal", "3", "--max-level", "1",
                            "--nodal-length", "1,2", "--no-progress", "--format", "csv"],
                           cwd=self.tmp, capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "slash", "image.vti")))
        p = subprocess.run([cli(), "phantom", "--out", "missing/below/", "--no-progress"], cwd=self.tmp,
                           capture_output=True, text=True)
        self.assertOneSentenceError(p.returncode, p.stderr, "does not exist", expected_code=2)

    def test_fill_hollow_and_simplify_share_one_automatic_n(self):
        path = self.tube()
        code, stdout, err = run("fill-hollow", path, "--S", "80", "--out",
                                os.path.join(self.tmp, "f.vti"), "--format", "json")
        self.assertEqual(code, 0, err)
        n_fill = json.loads(stdout)["N"]
        code, stdout, err = run("simplify", path, "--S", "80", "--K", "100", "--fill-hollow",
                                "--out", os.path.join(self.tmp, "s.vti"), "--format", "json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(stdout)["N"], n_fill)
        # From the filled image's own histogram N would have been different:
        # the proof that the rule matters on this input.
        code, stdout, err = run("simplify", os.path.join(self.tmp, "f.vti"), "--S", "80", "--K", "100",
                                "--out", os.path.join(self.tmp, "s2.vti"), "--format", "json")
        self.assertEqual(code, 0, err)
        self.assertNotEqual(json.loads(stdout)["N"], n_fill)

    def test_usage_errors(self):
        code, _, err = run("betti", self.torus)
        self.assertOneSentenceError(code, err, "--threshold is required", expected_code=2)
        code, _, err = run("betti", self.torus, "--threshold", "abc")
        self.assertOneSentenceError(code, err, "must be a number", expected_code=2)
        code, _, err = run("betti", self.torus, "--threshold", "1", "--connectivity", "18")
        self.assertOneSentenceError(code, err, "must be one of 26, 6", expected_code=2)
        code, _, err = run("betti", self.torus, "--threshold", "1", "--bogus")
        self.assertOneSentenceError(code, err, "unknown option --bogus", expected_code=2)
        code, _, err = run("frobnicate")
        self.assertEqual(code, 2)
        self.assertIn("unknown command", err)


if __name__ == "__main__":
    run_tests()
