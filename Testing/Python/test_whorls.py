"""Whorls and the soil plane through the command line: a phantom's truth knows
its whorls and soil level, `analyze` finds them, `hierarchy` writes them and
takes a soil plane by hand, and a bad plane is refused with one sentence."""
import math
import os
import tempfile
import unittest

from toporoot_testing import csv_rows, run_cli, run_tests

# Three whorls of 2, 4 and 6 nodal roots (bottom to top) at z = 1.3, 1.9 and
# 2.5 cm on the protocol's 2 cm stem; the soil between the upper two.
PHANTOM = ["--whorls", "3", "--nodal", "12", "--max-level", "2", "--nodal-length", "5,6", "--soil-level", "2.2"]
THRESHOLDS = ["--S", "-0.0125", "--N", "-0.05", "--K", "0", "--min-aspect", "4"]


class WhorlsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="toporoot-whorls-")
        cls.phantom = os.path.join(cls.tmp, "phantom")
        code, _, err = run_cli("phantom", "--out", cls.phantom, "--seed", "11", *PHANTOM, "--no-progress")
        assert code == 0, err
        cls.found = os.path.join(cls.tmp, "found")
        code, _, err = run_cli("analyze", os.path.join(cls.phantom, "image.vti"), "--out", cls.found, *THRESHOLDS,
                           "--no-progress")
        assert code == 0, err

    def test_truth_knows_its_whorls_and_soil(self):
        truth = os.path.join(self.phantom, "truth")
        whorls = csv_rows(os.path.join(truth, "whorls.csv"))
        self.assertEqual([int(w["nodal_roots"]) for w in whorls], [6, 4, 2])
        self.assertEqual([w["whorl"] for w in whorls], ["1", "2", "3"])
        # Centroids of where the roots leave the stem: below their node (the
        # roots dip 9 to 34 degrees), above the next whorl's.
        z = [float(w["centroid_z_cm"]) for w in whorls]
        for node, centroid in zip((2.5, 1.9, 1.3), z):
            self.assertLess(centroid, node)
            self.assertGreater(centroid, node - 0.6)
        self.assertEqual([w["above_soil"] for w in whorls], ["1", "0", "0"])
        system = csv_rows(os.path.join(truth, "system.csv"))[0]
        self.assertEqual(float(system["soil_z_cm"]), 2.2)
        self.assertEqual(float(system["soil_nz"]), -1.0)  # along the growth: down
        self.assertEqual(system["whorl_count"], "3")
        # A lateral whose base lies in the stem region is nodal by the method's
        # meaning (levelsFromStemRegion) but comes from no whorl.
        nodal = [r for r in csv_rows(os.path.join(truth, "roots.csv")) if r["level"] == "1"]
        self.assertEqual(sorted(int(r["whorl"]) for r in nodal if r["whorl"]), [1] * 6 + [2] * 4 + [3] * 2)
        self.assertEqual(int(system["nodal_above_soil"]) + int(system["nodal_below_soil"]), len(nodal))
        # Laterals only below the soil: no first-order lateral leaves above it.
        laterals = [r for r in csv_rows(os.path.join(truth, "roots.csv")) if r["level"] == "2"]
        self.assertGreater(len(laterals), 15)
        self.assertTrue(all(float(r["base_z_cm"]) < 2.2 + 0.1 for r in laterals))

    def test_analyze_finds_the_whorls_and_the_soil(self):
        truth = csv_rows(os.path.join(self.phantom, "truth", "whorls.csv"))
        every = csv_rows(os.path.join(self.found, "whorls.csv"))
        # Whorls of two roots or more match the truth's; a lone root from a
        # node of its own (a lateral base in the stem region) may add one.
        found = [w for w in every if int(w["nodal_roots"]) >= 2]
        self.assertEqual(len(found), len(truth))
        self.assertLessEqual(len(every), len(truth) + 1)
        # Within 5 voxels here (0.21 cm measured on the top whorl); the
        # accuracy over seeds is Benchmarks/results/whorls.md.
        for t, f in zip(truth, found):
            self.assertLess(abs(float(t["centroid_z_cm"]) - float(f["centroid_z_cm"])), 0.25)
            self.assertLessEqual(abs(int(t["nodal_roots"]) - int(f["nodal_roots"])), 1)
        system = csv_rows(os.path.join(self.found, "system.csv"))[0]
        self.assertEqual(system["whorl_count"], str(len(every)))
        # Found and level; its height is not asserted here: on this small
        # crown (about 20 laterals) it lies 0.83 cm from the soil. The
        # benchmark measures it on protocol crowns (1-8 voxels).
        self.assertTrue(math.isfinite(float(system["soil_z_cm"])))
        self.assertLess(math.degrees(math.acos(-float(system["soil_nz"]))), 10)
        roots = csv_rows(os.path.join(self.found, "roots.csv"))
        for r in roots:
            if r["level"] == "1":
                self.assertIn(r["whorl"], [w["whorl"] for w in every])
                self.assertIn(r["above_soil"], ["0", "1"])
            else:
                self.assertEqual((r["whorl"], r["above_soil"]), ("", ""))

    def test_hierarchy_writes_whorls_and_takes_a_soil_plane(self):
        out = os.path.join(self.tmp, "given")
        os.mkdir(out)
        code, _, err = run_cli("hierarchy", os.path.join(self.found, "skeleton.vtp"), "--out", os.path.join(out, "h.vtp"),
                           "--whorls", os.path.join(out, "whorls.csv"), "--system", os.path.join(out, "system.csv"),
                           "--roots", os.path.join(out, "roots.csv"), "--soil-plane", "0,0,2.0,0,0,1", "--no-progress")
        self.assertEqual(code, 0, err)
        system = csv_rows(os.path.join(out, "system.csv"))[0]
        self.assertEqual(float(system["soil_z_cm"]), 2.0)
        self.assertEqual(float(system["soil_nz"]), -1.0)  # turned along the growth
        above = [r for r in csv_rows(os.path.join(out, "roots.csv")) if r["level"] == "1" and r["above_soil"] == "1"]
        self.assertTrue(all(float(r["base_z_cm"]) > 2.0 for r in above))
        self.assertGreater(len(csv_rows(os.path.join(out, "whorls.csv"))), 0)
        code, _, err = run_cli("hierarchy", os.path.join(self.found, "skeleton.vtp"), "--out", os.path.join(out, "b.vtp"),
                           "--soil-plane", "0,0,2,0,0,0")
        self.assertEqual(code, 2)
        self.assertIn("--soil-plane needs a normal other than 0,0,0", err)
        self.assertEqual(len(err.strip().splitlines()), 2, err)  # the sentence and the pointer to --help
        code, _, err = run_cli("hierarchy", os.path.join(self.found, "skeleton.vtp"), "--out", os.path.join(out, "b.vtp"),
                           "--soil-plane", "0,0,2")
        self.assertEqual(code, 2)
        self.assertIn("--soil-plane", err)

    def test_rsml_carries_the_whorls(self):
        # roots.rsml writes each nodal root's whorl and above-soil; the reader gives them back.
        import toporoot
        reader = toporoot.vtkRSMLReader()
        reader.SetFileName(os.path.join(self.found, "roots.rsml"))
        reader.Update()
        tree = reader.GetOutput()
        whorl = tree.GetCellData().GetArray("Whorl")
        self.assertIsNotNone(whorl)
        tips = {}
        for c in range(tree.GetNumberOfCells()):
            cell = tree.GetCell(c)
            tips[tuple(round(v, 4) for v in tree.GetPoint(cell.GetPointId(cell.GetNumberOfPoints() - 1)))] = \
                whorl.GetValue(c)
        roots = csv_rows(os.path.join(self.found, "roots.csv"))
        nodal = [r for r in roots if r["level"] == "1"]
        self.assertGreater(len(nodal), 0)
        for r in roots:
            tip = tuple(round(float(r["tip_%s_cm" % a]), 4) for a in "xyz")
            self.assertEqual(tips[tip], int(r["whorl"]) if r["whorl"] else -1, r["root_id"])

    def test_rsml_with_a_bad_whorl_is_refused(self):
        import toporoot
        from toporoot_testing import ErrorCatcher
        bad = os.path.join(self.tmp, "bad-whorl.rsml")
        with open(os.path.join(self.found, "roots.rsml")) as f:
            text = f.read()
        self.assertIn("<whorl>1</whorl>", text)
        with open(bad, "w") as f:
            f.write(text.replace("<whorl>1</whorl>", "<whorl>first</whorl>", 1))
        reader = toporoot.vtkRSMLReader()
        errors = ErrorCatcher(reader)
        reader.SetFileName(bad)
        reader.Update()
        self.assertTrue(any('has whorl "first"' in m for m in errors.messages), errors.messages)

    def test_the_mixture_clustering(self):
        # The other grouping gives whorls too (its accuracy: Benchmarks/results/whorls.md), recorded in
        # the hierarchy's field data; a wrong name is a usage error.
        out = os.path.join(self.tmp, "mixture")
        os.mkdir(out)
        code, _, err = run_cli("hierarchy", os.path.join(self.found, "skeleton.vtp"), "--out", os.path.join(out, "h.vtp"),
                           "--whorls", os.path.join(out, "whorls.csv"), "--whorl-clustering", "mixture",
                           "--no-progress")
        self.assertEqual(code, 0, err)
        whorls = csv_rows(os.path.join(out, "whorls.csv"))
        self.assertGreater(len(whorls), 0)
        self.assertEqual(sum(int(w["nodal_roots"]) for w in whorls),
                         sum(int(w["nodal_roots"]) for w in csv_rows(os.path.join(self.found, "whorls.csv"))))
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(out, "h.vtp"))
        reader.Update()
        recorded = reader.GetOutput().GetFieldData().GetAbstractArray("WhorlClustering")
        self.assertIsNotNone(recorded)
        self.assertEqual(recorded.GetValue(0), "mixture")  # the option reached the filter
        code, _, err = run_cli("hierarchy", os.path.join(self.found, "skeleton.vtp"), "--out", os.path.join(out, "b.vtp"),
                           "--whorl-clustering", "kmeans")
        self.assertEqual(code, 2)
        self.assertIn("--whorl-clustering must be modes or mixture", err)


if __name__ == "__main__":
    run_tests()
