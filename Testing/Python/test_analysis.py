"""The product end to end: `toporoot phantom`, `toporoot analyze` and `toporoot
batch` (parallel, resumable after a kill, sharded and merged), every output
written and readable, and one sentence with a non-zero exit on bad input
before any long computation."""
import csv
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter, vtkXMLPolyDataReader

import toporoot
from toporoot_testing import cli, csv_rows as rows, data_dir, run_cli as run, run_tests

SMALL = ["--whorls", "1", "--nodal", "6", "--max-level", "2", "--nodal-length", "3,4"]
THRESHOLDS = ["--S", "0", "--N", "-0.05", "--K", "0.05"]


class AnalysisTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="toporoot-analysis-")
        cls.samples = os.path.join(cls.tmp, "samples")
        os.mkdir(cls.samples)
        for seed in (1, 2, 3, 4):
            folder = os.path.join(cls.tmp, "phantom%d" % seed)
            code, out, err = run("phantom", "--out", folder, "--seed", str(seed), "--format", "csv", *SMALL)
            assert code == 0, err
            shutil.copy(os.path.join(folder, "image.vti"), os.path.join(cls.samples, "plant%d.vti" % seed))
        cls.phantom = os.path.join(cls.tmp, "phantom1")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def assertOneSentenceError(self, code, err, fragment, expected_code=1):
        self.assertEqual(code, expected_code, err)
        lines = err.strip().splitlines()
        self.assertEqual(len(lines), 1 if expected_code == 1 else 2, err)
        self.assertIn(fragment, lines[0])

    def test_phantom_writes_image_and_truth(self):
        reader = vtkXMLImageDataReader()
        reader.SetFileName(os.path.join(self.phantom, "image.vti"))
        reader.Update()
        image = reader.GetOutput()
        self.assertIsNotNone(image.GetPointData().GetArray("SignedDistance"))
        self.assertAlmostEqual(image.GetSpacing()[0], 0.05)
        lo, hi = image.GetPointData().GetArray("SignedDistance").GetRange()
        self.assertAlmostEqual(lo, -0.25, places=5)
        self.assertAlmostEqual(hi, 1.0, delta=0.03)  # the stem's axis, 1 cm inside
        levels = {r["group"]: r for r in rows(os.path.join(self.phantom, "truth", "traits.csv"))}
        self.assertEqual(int(levels["nodal"]["count"]), 6)
        self.assertGreater(int(levels["lateral 1"]["count"]), 0)
        truth_roots = rows(os.path.join(self.phantom, "truth", "roots.csv"))
        self.assertEqual(len(truth_roots), int(levels["all roots"]["count"]) + 1)
        # The truth's RSML reads back with the same roots.
        rsml = toporoot.vtkRSMLReader()
        rsml.SetFileName(os.path.join(self.phantom, "truth", "roots.rsml"))
        rsml.Update()
        self.assertEqual(rsml.GetOutput().GetNumberOfCells(), len(truth_roots))

    def test_analyze_end_to_end(self):
        out = os.path.join(self.tmp, "analysis")
        code, stdout, err = run("analyze", os.path.join(self.phantom, "image.vti"), "--out", out, "--unit", "cm",
                                "--format", "csv", *THRESHOLDS)
        self.assertEqual(code, 0, err)
        for name in ("segmentation.vti", "skeleton.vtp", "hierarchy.vtp", "traits.csv", "roots.csv",
                     "system.csv", "roots.rsml", "summary.json"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 0, name)
        self.assertEqual([f for f in os.listdir(out) if ".tmp-" in f], [], "no temporary left")
        # Nodal root count within 10 % of the truth at e = 0 (here exact).
        ours = {r["group"]: r for r in rows(os.path.join(out, "traits.csv"))}
        truth = {r["group"]: r for r in rows(os.path.join(self.phantom, "truth", "traits.csv"))}
        self.assertLessEqual(abs(int(ours["nodal"]["count"]) - int(truth["nodal"]["count"])),
                             0.1 * int(truth["nodal"]["count"]))
        total, true_total = float(ours["all roots"]["total_length_cm"]), float(truth["all roots"]["total_length_cm"])
        # 1.1 % measured at e = 0 (it was allowed 15 %).
        self.assertLess(abs(total - true_total) / true_total, 0.025)
        # Per-root table with the hierarchy issue's columns.
        roots = rows(os.path.join(out, "roots.csv"))
        self.assertIn("level", roots[0])
        self.assertIn("length_cm", roots[0])
        self.assertIn("diameter_cm", roots[0])
        # Readable outputs.
        seg = vtkXMLImageDataReader()
        seg.SetFileName(os.path.join(out, "segmentation.vti"))
        seg.Update()
        betti = seg.GetOutput().GetFieldData().GetArray("BettiAfter")
        self.assertEqual(int(betti.GetComponent(0, 0)), 1)
        tree = vtkXMLPolyDataReader()
        tree.SetFileName(os.path.join(out, "hierarchy.vtp"))
        tree.Update()
        # One polyline per root of roots.csv, and the stem region's other parts.
        cells = tree.GetOutput()
        region = cells.GetCellData().GetArray("StemRegion")
        self.assertEqual(sum(1 for c in range(cells.GetNumberOfCells()) if region.GetValue(c) == 0), len(roots))
        # summary.json: inputs, parameters, figures, steps with seconds and memory, version.
        summary = json.load(open(os.path.join(out, "summary.json")))
        image = vtkXMLImageDataReader()
        image.SetFileName(os.path.join(self.phantom, "image.vti"))
        image.Update()
        self.assertEqual(summary["input"]["dimensions"], list(image.GetOutput().GetDimensions()))
        # Each step's own figures, once: nothing a later section repeats from an earlier one.
        sections = ("segmentation", "skeleton", "hierarchy")
        for k, later in enumerate(sections):
            for earlier in sections[:k]:
                repeated = [key for key, value in summary[later].items() if summary[earlier].get(key) == value]
                self.assertEqual(repeated, [], (later, earlier))
        self.assertEqual(summary["skeleton"]["Components"], 1)
        self.assertIn("ComponentsBefore", summary["hierarchy"])
        # The system traits under the names (and units) of system.csv.
        with open(os.path.join(out, "system.csv"), newline="") as f:
            self.assertEqual(list(summary["system"]), next(csv.reader(f)))
        self.assertEqual(summary["shape_threshold"], 0)
        self.assertEqual(summary["neighbourhood_threshold"], -0.05)
        steps = [s["step"] for s in summary["steps"]]
        self.assertEqual(steps[0], "read")
        self.assertEqual(steps[-1], "write")
        for step in ("simplification", "skeleton", "hierarchy", "traits"):
            self.assertIn(step, steps)
        for s in summary["steps"]:
            self.assertGreaterEqual(s["seconds"], 0)
            self.assertGreater(s["peak_memory_mb"], 0)
        self.assertIn("toporoot_version", summary)
        self.assertEqual(summary["segmentation"]["BettiAfter"], [1, 0, 0])
        # RSML: the roots read back, and the file is valid against the
        # schema (the schema is in the shared data: skipped without it).
        rsml = toporoot.vtkRSMLReader()
        rsml.SetFileName(os.path.join(out, "roots.rsml"))
        rsml.Update()
        self.assertEqual(rsml.GetOutput().GetNumberOfCells(), len(roots))

    def test_sweep_finds_a_plateau_and_says_what_it_decided(self):
        out = os.path.join(self.tmp, "sweep")
        code, _, err = run("analyze", os.path.join(self.phantom, "image.vti"), "--out", out, "--unit", "cm",
                           "--format", "csv", "--N", "-0.05", "--K", "0.05", "--sweep=-0.03:0.03:0.01")
        self.assertEqual(code, 0, err)
        sweep = rows(os.path.join(out, "sweep.csv"))
        self.assertEqual([float(r["S"]) for r in sweep], [-0.03, -0.02, -0.01, 0, 0.01, 0.02, 0.03])
        self.assertIn("<svg", open(os.path.join(out, "sweep.svg")).read())
        summary = json.load(open(os.path.join(out, "summary.json")))
        self.assertEqual(summary["sweep"]["plateau_found"], 1)
        chosen = summary["sweep"]["chosen_S"]
        self.assertTrue(summary["sweep"]["plateau_from"] <= chosen <= summary["sweep"]["plateau_to"])
        # The analysis ran at the S chosen, and says so.
        self.assertEqual(summary["shape_threshold"], chosen)
        self.assertIn("plateau", summary["decisions"]["shape_threshold"])
        in_plateau = [r for r in sweep if r["in_plateau"] == "1"]
        counts = [int(r["nodal_roots"]) for r in in_plateau]
        self.assertLessEqual(max(counts) - min(counts), max(1, 0.2 * min(counts)))
        self.assertIsInstance(summary["warnings"], list)
        for key in ("mode", "stem", "growth_direction", "continuation"):
            self.assertIn(key, summary["decisions"])
        # A range that is no range is one sentence.
        code, _, err = run("analyze", os.path.join(self.phantom, "image.vti"), "--out", out + "2", "--sweep", "5:1:1")
        self.assertOneSentenceError(code, err, "--sweep must be", 2)

    def test_analysis_segmentation_equals_simplify(self):
        # The analysis makes its Edit array itself, after the skeleton (the
        # simplification inside it leaves it out): Label and Edit must be those
        # of `simplify --fill-hollow` on the same image, on a noisy phantom
        # where the simplification cuts and fills.
        folder = os.path.join(self.tmp, "noisy")
        code, _, err = run("phantom", "--out", folder, "--seed", "5", "--noise", "0.04", "--format", "csv", *SMALL)
        self.assertEqual(code, 0, err)
        image = os.path.join(folder, "image.vti")
        out = os.path.join(self.tmp, "noisy-analysis")
        code, _, err = run("analyze", image, "--out", out, "--format", "csv", *THRESHOLDS)
        self.assertEqual(code, 0, err)
        seg = os.path.join(self.tmp, "noisy-seg.vti")
        code, _, err = run("simplify", image, "--out", seg, "--fill-hollow", "--format", "csv", *THRESHOLDS)
        self.assertEqual(code, 0, err)

        def arrays(path):
            reader = vtkXMLImageDataReader()
            reader.SetFileName(path)
            reader.Update()
            data = reader.GetOutput().GetPointData()
            return {name: vtk_to_numpy(data.GetArray(name)).copy() for name in ("Label", "Edit")}, data

        ours, data = arrays(os.path.join(out, "segmentation.vti"))
        theirs, _ = arrays(seg)
        self.assertEqual(data.GetScalars().GetName(), "Label")
        self.assertTrue((ours["Label"] == theirs["Label"]).all())
        self.assertTrue((ours["Edit"] == theirs["Edit"]).all())
        self.assertGreater(int((ours["Edit"] != 0).sum()), 0, "nothing was edited: the test checks nothing")
        self.assertEqual(tuple(data.GetArray("Edit").GetRange()), (float(ours["Edit"].min()), float(ours["Edit"].max())))

    def test_analysis_rsml_is_valid(self):
        if not data_dir() or not os.path.exists(os.path.join(data_dir(), "rsml", "rsml.xsd")):
            self.skipTest("the RSML schema (shared data rsml/rsml.xsd) is not on this machine")
        self.assertIsNotNone(shutil.which("xmllint"), "xmllint (libxml2-utils) is installed by scripts/setup.sh")
        out = os.path.join(self.tmp, "analysis-rsml")
        code, _, err = run("analyze", os.path.join(self.phantom, "image.vti"), "--out", out, "--unit", "cm",
                           "--format", "csv", *THRESHOLDS)
        self.assertEqual(code, 0, err)
        for path in (os.path.join(out, "roots.rsml"), os.path.join(self.phantom, "truth", "roots.rsml")):
            check = subprocess.run(["xmllint", "--noout", "--schema", os.path.join(data_dir(), "rsml", "rsml.xsd"),
                                    path], capture_output=True, text=True)
            self.assertEqual(check.returncode, 0, check.stderr)

    def test_analyze_downsamples(self):
        out = os.path.join(self.tmp, "down")
        code, _, err = run("analyze", os.path.join(self.phantom, "image.vti"), "--out", out, "--downsample", "2",
                           "--format", "csv", "--S", "0", "--N", "-0.1", "--K", "0.1")
        self.assertEqual(code, 0, err)
        summary = json.load(open(os.path.join(out, "summary.json")))
        self.assertEqual(summary["steps"][1]["step"], "downsample")
        seg = vtkXMLImageDataReader()
        seg.SetFileName(os.path.join(out, "segmentation.vti"))
        seg.Update()
        self.assertAlmostEqual(seg.GetOutput().GetSpacing()[0], 0.1)
        full = summary["input"]["dimensions"]
        self.assertEqual(list(seg.GetOutput().GetDimensions()), [d // 2 for d in full])
        ours = {r["group"]: r for r in rows(os.path.join(out, "traits.csv"))}
        self.assertEqual(int(ours["nodal"]["count"]), 6)

    def test_bad_input_one_sentence_before_computing(self):
        image = os.path.join(self.phantom, "image.vti")
        out = os.path.join(self.tmp, "bad")
        code, _, err = run("analyze", os.path.join(self.tmp, "missing"), "--out", out)
        self.assertOneSentenceError(code, err, "does not exist")
        code, _, err = run("analyze", image, "--out", out, "--S", "0", "--N", "1")
        self.assertOneSentenceError(code, err, "N <= S", expected_code=2)
        code, _, err = run("analyze", image, "--out", out, "--S", "0", "--K", "-1")
        self.assertOneSentenceError(code, err, "S <= K", expected_code=2)
        code, _, err = run("analyze", image, "--out", "/proc", *THRESHOLDS)
        self.assertOneSentenceError(code, err, "not writable")
        code, _, err = run("analyze", image, "--out", "/nonexistent/folder/out", *THRESHOLDS)
        self.assertOneSentenceError(code, err, "does not exist", expected_code=2)
        # The input itself among the outputs: refused, the input untouched.
        folder = os.path.join(self.tmp, "self")
        os.makedirs(folder, exist_ok=True)
        inside = os.path.join(folder, "segmentation.vti")
        shutil.copy(image, inside)
        before = os.path.getmtime(inside), os.path.getsize(inside)
        code, _, err = run("analyze", inside, "--out", folder, *THRESHOLDS)
        self.assertOneSentenceError(code, err, "refusing to overwrite", expected_code=2)
        self.assertEqual((os.path.getmtime(inside), os.path.getsize(inside)), before)
        # A slice folder with an unreadable slice.
        slices = os.path.join(self.tmp, "slices")
        os.makedirs(slices, exist_ok=True)
        for k in range(3):
            with open(os.path.join(slices, "%04d.png" % k), "wb") as f:
                f.write(b"not a png at all")
        started = time.time()
        code, _, err = run("analyze", slices, "--out", os.path.join(self.tmp, "slices-out"))
        self.assertEqual(code, 1, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertLess(time.time() - started, 30)
        # Results inside a slice folder would be read as slices next time.
        code, _, err = run("analyze", slices, "--out", os.path.join(slices, "out"))
        self.assertOneSentenceError(code, err, "inside", expected_code=2)

    def test_step_failure_is_one_sentence(self):
        # S above the image's largest value: the hollow fill refuses it, and
        # the user reads that sentence, not the executive's dump.
        code, _, err = run("analyze", os.path.join(self.phantom, "image.vti"), "--out",
                           os.path.join(self.tmp, "too-high"), "--S", "5")
        self.assertOneSentenceError(code, err, "above the largest value")
        self.assertNotIn("0x", err)
        # Infinite values are refused like NaN.
        import numpy
        values = numpy.zeros((20, 20, 20), dtype=numpy.float32)
        values[5:15, 5:15, 5:15] = 1
        values[10, 10, 10] = numpy.inf
        path = os.path.join(self.tmp, "inf.vti")
        writer = vtkXMLImageDataWriter()
        writer.SetInputData(toporoot.image_from_array(values))
        writer.SetFileName(path)
        writer.Write()
        code, _, err = run("analyze", path, "--out", os.path.join(self.tmp, "inf-out"))
        self.assertOneSentenceError(code, err, "infinite values")

    def test_analyze_wildcard_of_slices(self):
        # A wildcard pattern, as the help says, of PNG slices of a phantom.
        from vtkmodules.vtkImagingCore import vtkImageShiftScale
        from vtkmodules.vtkIOImage import vtkPNGWriter
        folder = os.path.join(self.tmp, "png-slices")
        os.makedirs(folder, exist_ok=True)
        reader = vtkXMLImageDataReader()
        reader.SetFileName(os.path.join(self.phantom, "image.vti"))
        scale = vtkImageShiftScale()  # distance -0.25..1 cm -> 8-bit, 0 cm at 50
        scale.SetInputConnection(reader.GetOutputPort())
        scale.SetShift(0.25)
        scale.SetScale(200)
        scale.SetOutputScalarTypeToUnsignedChar()
        scale.ClampOverflowOn()
        writer = vtkPNGWriter()
        writer.SetInputConnection(scale.GetOutputPort())
        writer.SetFilePrefix(os.path.join(folder, "slice"))
        writer.SetFilePattern("%s%04d.png")
        writer.Write()
        out = os.path.join(self.tmp, "wildcard")
        code, _, err = run("analyze", os.path.join(folder, "slice*.png"), "--out", out,
                           "--S", "50", "--N", "40", "--K", "60", "--format", "csv")
        self.assertEqual(code, 0, err)
        ours = {r["group"]: r for r in rows(os.path.join(out, "traits.csv"))}
        self.assertEqual(int(ours["nodal"]["count"]), 6)

    def test_batch_forwards_values_equal_to_the_samples_path(self):
        # The samples folder is named like an option's value: "0".
        os.makedirs(os.path.join(self.tmp, "cwd"), exist_ok=True)
        target = os.path.join(self.tmp, "cwd", "0")
        if not os.path.exists(target):
            os.makedirs(target)
            shutil.copy(os.path.join(self.samples, "plant1.vti"), target)
        p = subprocess.run([cli(), "batch", "0", "--out", "out", "--S", "0", "--N", "-0.05", "--K", "0.05",
                            "--no-fill-hollow"], cwd=os.path.join(self.tmp, "cwd"), capture_output=True, text=True,
                           timeout=600)
        self.assertEqual(p.returncode, 0, p.stderr)
        summary = json.load(open(os.path.join(self.tmp, "cwd", "out", "samples", "plant1", "summary.json")))
        self.assertEqual(summary["shape_threshold"], 0)
        self.assertEqual(summary["hierarchy"]["FillHollow"], 0)

    def batch(self, out, *extra, **kwargs):
        return run("batch", self.samples, "--out", out, "-j", "2", *THRESHOLDS, *extra, **kwargs)

    def test_batch_with_a_corrupt_sample(self):
        samples = os.path.join(self.tmp, "with-corrupt")
        shutil.copytree(self.samples, samples)
        with open(os.path.join(samples, "broken.vti"), "w") as f:
            f.write("<VTKFile> truncated")
        out = os.path.join(self.tmp, "batch-corrupt")
        code, _, err = run("batch", samples, "--out", out, "-j", "2", *THRESHOLDS)
        self.assertEqual(code, 1, err)
        status = {r["sample"]: r for r in rows(os.path.join(out, "status.csv"))}
        self.assertEqual(status["broken"]["status"], "failed")
        self.assertTrue(status["broken"]["reason"], "the reason is recorded")
        for k in (1, 2, 3, 4):
            self.assertEqual(status["plant%d" % k]["status"], "done")
        table = rows(os.path.join(out, "traits.csv"))
        self.assertEqual([r["sample"] for r in table], ["plant1", "plant2", "plant3", "plant4"])
        self.assertEqual([r["nodal_count"] for r in table], ["6"] * 4)
        self.assertIn("1 failed", err)

    def test_batch_killed_and_resumed_equals_uninterrupted(self):
        whole = os.path.join(self.tmp, "batch-whole")
        code, _, err = self.batch(whole)
        self.assertEqual(code, 0, err)
        with open(os.path.join(whole, "traits.csv")) as f:
            expected = f.read()
        self.assertEqual(len(expected.strip().splitlines()), 5)
        # Killed (the whole process group, as Ctrl-C would) once a sample is done.
        killed = os.path.join(self.tmp, "batch-killed")
        p = subprocess.Popen([cli(), "batch", self.samples, "--out", killed, "-j", "1", *THRESHOLDS],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        first = os.path.join(killed, "samples", "plant1", "summary.json")
        deadline = time.time() + 120
        while not os.path.exists(first) and time.time() < deadline and p.poll() is None:
            time.sleep(0.05)
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        self.assertTrue(os.path.exists(first))
        done_before = [s for s in os.listdir(os.path.join(killed, "samples"))
                       if os.path.exists(os.path.join(killed, "samples", s, "summary.json"))]
        self.assertLess(len(done_before), 4, "killed before the end")
        code, _, err = run("batch", self.samples, "--out", killed, "-j", "2", *THRESHOLDS)
        self.assertEqual(code, 0, err)
        self.assertIn("skipped", err)
        with open(os.path.join(killed, "traits.csv")) as f:
            self.assertEqual(f.read(), expected)
        status = {r["sample"]: r["status"] for r in rows(os.path.join(killed, "status.csv"))}
        self.assertEqual(status["plant1"], "skipped")
        # Shards of a job array (the Slurm example, as two array tasks would
        # run it), merged: the same table.
        script = os.path.join(os.path.dirname(__file__), "..", "..", "Examples", "Slurm", "toporoot-array.sh")
        results = os.path.join(self.tmp, "array")
        env = dict(os.environ, PATH=os.path.dirname(cli()) + os.pathsep + os.environ["PATH"],
                   SLURM_ARRAY_TASK_COUNT="2", SLURM_CPUS_PER_TASK="2")
        shards = []
        for i in (1, 2):
            env["SLURM_ARRAY_TASK_ID"] = str(i)
            p = subprocess.run(["bash", script, self.samples, results, *THRESHOLDS], env=env,
                               capture_output=True, text=True, timeout=600)
            self.assertEqual(p.returncode, 0, p.stderr)
            folder = os.path.join(results, "shard-%d" % i)
            self.assertEqual(len(rows(os.path.join(folder, "traits.csv"))), 2)
            shards.append(folder)
        merged = os.path.join(self.tmp, "merged")
        code, _, err = run("batch", "--merge", *shards, "--out", merged)
        self.assertEqual(code, 0, err)
        with open(os.path.join(merged, "traits.csv")) as f:
            self.assertEqual(f.read(), expected)
        code, _, err = run("batch", self.samples, "--out", merged, "--shard", "3/2")
        self.assertOneSentenceError(code, err, "--shard", expected_code=2)

    def test_batch_killed_alone_leaves_no_sample_running(self):
        # kill -9 of the batch process alone (not its group) at several
        # moments: its samples' processes end with it, and the same command
        # again gives the uninterrupted tables.
        whole = os.path.join(self.tmp, "batch-whole-2")
        code, _, err = self.batch(whole)
        self.assertEqual(code, 0, err)
        with open(os.path.join(whole, "traits.csv")) as f:
            expected = f.read()
        for k, delay in enumerate((0.3, 1.0, 2.5)):
            out = os.path.join(self.tmp, "batch-kill9-%d" % k)
            p = subprocess.Popen([cli(), "batch", self.samples, "--out", out, "-j", "2", *THRESHOLDS],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(delay)
            if k == 0:
                self.assertIsNone(p.poll(), "the batch ended before it could be killed")
            p.kill()
            p.wait()
            time.sleep(1.0)
            survivors = []
            for pid in os.listdir("/proc"):
                try:
                    with open("/proc/%s/cmdline" % pid, "rb") as f:
                        if out.encode() in f.read():
                            survivors.append(pid)
                except (OSError, ValueError):
                    pass
            self.assertEqual(survivors, [], "samples still running after the batch was killed at %g s" % delay)
            code, _, err = self.batch(out)
            self.assertEqual(code, 0, err)
            with open(os.path.join(out, "traits.csv")) as f:
                self.assertEqual(f.read(), expected, "killed at %g s" % delay)

    def test_batch_records_options_and_locks_its_folder(self):
        import fcntl
        out = os.path.join(self.tmp, "batch-options")
        code, _, err = self.batch(out)
        self.assertEqual(code, 0, err)
        with open(os.path.join(out, "traits.csv")) as f:
            before = f.read()
        # The same command: every sample skipped.
        code, _, err = self.batch(out)
        self.assertEqual(code, 0, err)
        self.assertIn("4 skipped", err)
        # Other options: each sample analysed again, and said so (it kept
        # the old results and said "skipped" before).
        code, _, err = self.batch(out, "--min-aspect", "8")
        self.assertEqual(code, 0, err)
        self.assertEqual(err.count("analysed again"), 4, err)
        self.assertIn("0 skipped", err)
        with open(os.path.join(out, "samples", "plant1", "options.txt")) as f:
            # As parsed, by name: "--min-aspect 8" and "--min-aspect=8" in any order are the same options.
            self.assertIn("--min-aspect=8\n", f.read())
        # A second batch on a folder being written is refused.
        with open(os.path.join(out, ".batch.lock"), "a") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            code, _, err = self.batch(out)
            self.assertOneSentenceError(code, err, "another batch is writing")
        # --merge takes its folders up to the next option, -j included.
        code, _, err = run("batch", "--merge", out, "-j", "2", "--out", os.path.join(self.tmp, "merged-j"))
        self.assertEqual(code, 0, err)
        self.assertEqual(before.count("\n"), 5)

    def test_tables_parse_back_whatever_the_sample_names(self):
        # RFC 4180 in every table: a quote was wrapped but not doubled, header
        # names never quoted, and a newline in a name split a row.
        names = ['pl"a,nt', "pl\u00e4nt\nzwei", "plant 'drei'; x"]
        samples = os.path.join(self.tmp, "odd-names")
        os.makedirs(samples, exist_ok=True)
        for name in names:
            shutil.copy(os.path.join(self.samples, "plant1.vti"), os.path.join(samples, name + ".vti"))
        out = os.path.join(self.tmp, "batch-odd")
        code, _, err = run("batch", samples, "--out", out, "-j", "2", *THRESHOLDS)
        self.assertEqual(code, 0, err)
        for table in ("traits.csv", "status.csv"):
            with open(os.path.join(out, table), newline="", encoding="utf-8") as f:
                parsed = list(csv.DictReader(f))
            self.assertEqual(sorted(r["sample"] for r in parsed), sorted(names), table)
        with open(os.path.join(out, "traits.csv"), newline="", encoding="utf-8") as f:
            self.assertEqual({r["nodal_count"] for r in csv.DictReader(f)}, {"6"})
        # The merge reads them back as written.
        merged = os.path.join(self.tmp, "batch-odd-merged")
        code, _, err = run("batch", "--merge", out, "--out", merged)
        self.assertEqual(code, 0, err)
        with open(os.path.join(out, "traits.csv"), "rb") as a, open(os.path.join(merged, "traits.csv"), "rb") as b:
            self.assertEqual(a.read(), b.read())


if __name__ == "__main__":
    run_tests()
