"""Corrections by hand through the command line: `analyze --edits` replays an
edits file to the same tables on every re-run, with edits named by tips from
roots.csv; an edit whose root is gone is reported; an edits file from another
sample, or one that is not an edits file, is refused with one sentence; and
`batch` replays <name>.edits.json beside each sample (--ignore-edits leaves
it out)."""
import filecmp
import json
import os
import shutil
import tempfile
import unittest

from toporoot_testing import csv_rows, run_cli, run_tests

THRESHOLDS = ["--S", "-0.0125", "--N", "-0.05", "--K", "0", "--min-aspect", "4"]
PHANTOM = ["--whorls", "2", "--nodal", "8", "--max-level", "2", "--nodal-length", "3,4"]
TABLES = ("roots.csv", "traits.csv", "system.csv", "whorls.csv")


def tip(row):
    return [float(row["tip_%s_cm" % a]) for a in "xyz"]


class EditsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="toporoot-edits-")
        for seed, name in ((11, "a"), (12, "b")):
            code, _, err = run_cli("phantom", "--out", os.path.join(cls.tmp, name), "--seed", str(seed), *PHANTOM,
                               "--no-progress")
            assert code == 0, err
        cls.image = os.path.join(cls.tmp, "a", "image.vti")
        cls.plain = os.path.join(cls.tmp, "plain")
        code, _, err = run_cli("analyze", cls.image, "--out", cls.plain, *THRESHOLDS, "--no-progress")
        assert code == 0, err
        cls.roots = csv_rows(os.path.join(cls.plain, "roots.csv"))
        with open(os.path.join(cls.plain, "summary.json")) as f:
            cls.fingerprint = json.load(f)["input"]["fingerprint"]

    def edits_file(self, edits, fingerprint=None, name="edits.json"):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            json.dump({"format": "toporoot-edits", "version": 1, "sample": "a",
                       "fingerprint": self.fingerprint if fingerprint is None else fingerprint,
                       "unit": "cm", "edits": edits}, f)
        return path

    def analyze(self, out, *extra):
        return run_cli("analyze", self.image, "--out", os.path.join(self.tmp, out), *THRESHOLDS, "--no-progress", *extra)

    def test_replay_gives_the_same_tables(self):
        nodal = [r for r in self.roots if r["level"] == "1"]
        lateral = [r for r in self.roots if r["level"] == "2" and r["parent_id"] != nodal[0]["root_id"]]
        path = self.edits_file([{"action": "delete", "tip": tip(nodal[0])},
                                {"action": "mark_nodal", "tip": tip(lateral[0])}])
        for out in ("once", "twice"):
            code, _, err = self.analyze(out, "--edits", path)
            self.assertEqual(code, 0, err)
        for table in TABLES:
            self.assertTrue(filecmp.cmp(os.path.join(self.tmp, "once", table), os.path.join(self.tmp, "twice", table),
                                        shallow=False), table)
        edited = csv_rows(os.path.join(self.tmp, "once", "roots.csv"))
        gone = [r for r in self.roots if r["parent_id"] == nodal[0]["root_id"]]
        self.assertEqual(len(edited), len(self.roots) - 1 - len(gone))
        self.assertEqual(sum(r["level"] == "1" for r in edited), len(nodal) - 1 + 1)
        made_nodal = [r for r in edited if tip(r) == tip(lateral[0])]
        self.assertEqual([r["level"] for r in made_nodal], ["1"])
        with open(os.path.join(self.tmp, "once", "summary.json")) as f:
            summary = json.load(f)["edits"]
        self.assertEqual((summary["applied"], summary["not_applied"]), (2, 0))
        # The hierarchy on disk marks what was edited.
        self.assertIn("Edited", open(os.path.join(self.tmp, "once", "hierarchy.vtp"), errors="replace").read())

    def test_no_edits_change_nothing(self):
        code, _, err = self.analyze("none", "--edits", self.edits_file([], name="none.json"))
        self.assertEqual(code, 0, err)
        for table in TABLES:
            self.assertTrue(filecmp.cmp(os.path.join(self.plain, table), os.path.join(self.tmp, "none", table),
                                        shallow=False), table)

    def test_an_edit_whose_root_is_gone_is_reported(self):
        path = self.edits_file([{"action": "delete", "tip": [50, 50, 50]}], name="stale.json")
        code, _, err = self.analyze("stale", "--edits", path)
        self.assertEqual(code, 0, err)
        self.assertIn("Edit 1 does not apply", err)
        self.assertIn("gone or has moved", err)
        with open(os.path.join(self.tmp, "stale", "summary.json")) as f:
            summary = json.load(f)["edits"]
        self.assertEqual((summary["applied"], summary["not_applied"]), (0, 1))
        self.assertIn("does not apply", summary["report"][0])

    def test_edits_of_another_sample_are_refused(self):
        path = self.edits_file([{"action": "delete", "tip": tip(self.roots[1])}], fingerprint="0123456789abcdef",
                               name="other.json")
        code, _, err = self.analyze("other", "--edits", path)
        self.assertNotEqual(code, 0)
        self.assertIn("made on another sample", err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "other", "summary.json")))
        # The fingerprint is the image's: sample b's own analysis names another one.
        code, _, err = run_cli("analyze", os.path.join(self.tmp, "b", "image.vti"), "--out", os.path.join(self.tmp, "b-out"),
                           *THRESHOLDS, "--no-progress", "--edits", self.edits_file([], name="a-only.json"))
        self.assertNotEqual(code, 0)
        self.assertIn("made on another sample", err)

    def test_bad_edits_files_get_one_sentence(self):
        bad = os.path.join(self.tmp, "bad.json")
        for text, words in (("{not json", "not JSON"), ('{"format": "rsml"}', "not a TopoRoot edits file"),
                            ('{"format": "toporoot-edits", "version": 1, "edits": [{"action": "prune", "tip": [1, 2, 3]}]}',
                             "'prune' is not an edit")):
            with open(bad, "w") as f:
                f.write(text)
            code, _, err = self.analyze("bad", "--edits", bad)
            self.assertNotEqual(code, 0, err)
            self.assertIn(words, err)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
        code, _, err = self.analyze("bad", "--edits", os.path.join(self.tmp, "missing.json"))
        self.assertNotEqual(code, 0)
        self.assertIn("cannot read the edits file", err)

    def test_batch_replays_the_edits_beside_each_sample(self):
        samples = os.path.join(self.tmp, "samples")
        os.makedirs(samples, exist_ok=True)
        shutil.copy(self.image, os.path.join(samples, "a.vti"))
        shutil.copy(os.path.join(self.tmp, "b", "image.vti"), os.path.join(samples, "b.vti"))
        nodal = [r for r in self.roots if r["level"] == "1"]
        shutil.copy(self.edits_file([{"action": "delete", "tip": tip(nodal[0])}], name="batch.json"),
                    os.path.join(samples, "a.edits.json"))
        out = os.path.join(self.tmp, "batch")
        code, _, err = run_cli("batch", samples, "--out", out, *THRESHOLDS, "--no-progress")
        self.assertEqual(code, 0, err)
        one = os.path.join(self.tmp, "one")
        code, _, err = run_cli("analyze", self.image, "--out", one, *THRESHOLDS, "--no-progress",
                           "--edits", os.path.join(samples, "a.edits.json"))
        self.assertEqual(code, 0, err)
        for table in TABLES:
            self.assertTrue(filecmp.cmp(os.path.join(one, table), os.path.join(out, "samples", "a", table),
                                        shallow=False), table)
        with open(os.path.join(out, "samples", "b", "summary.json")) as f:
            self.assertNotIn("edits", json.load(f), "b has no edits file")
        # Run again: done, skipped; edit the file: a is analysed again.
        code, _, err = run_cli("batch", samples, "--out", out, *THRESHOLDS, "--no-progress")
        self.assertIn("a: skipped", err)
        with open(os.path.join(samples, "a.edits.json"), "w") as f:
            json.dump({"format": "toporoot-edits", "version": 1, "fingerprint": self.fingerprint, "edits": []}, f)
        code, _, err = run_cli("batch", samples, "--out", out, *THRESHOLDS, "--no-progress")
        self.assertEqual(code, 0, err)
        self.assertIn("a: analysed again", err)
        self.assertTrue(filecmp.cmp(os.path.join(self.plain, "roots.csv"),
                                    os.path.join(out, "samples", "a", "roots.csv"), shallow=False))
        # --ignore-edits: the plain analysis, whatever the file says.
        shutil.copy(os.path.join(self.tmp, "batch.json"), os.path.join(samples, "a.edits.json"))
        ignored = os.path.join(self.tmp, "ignored")
        code, _, err = run_cli("batch", samples, "--out", ignored, *THRESHOLDS, "--no-progress", "--ignore-edits")
        self.assertEqual(code, 0, err)
        self.assertTrue(filecmp.cmp(os.path.join(self.plain, "roots.csv"),
                                    os.path.join(ignored, "samples", "a", "roots.csv"), shallow=False))


if __name__ == "__main__":
    run_tests()
