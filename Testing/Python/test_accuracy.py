"""The accuracy protocol's CI configurations, judged per trait and per root.

- Benchmarks/accuracy.py --config small: two synthetic crowns of 6 nodal
  roots with laterals at noise 0 and 0.04 cm, analysed by the CLI and
  compared with their ground truth, trait by trait and root by root.
- Benchmarks/identity.py on a maize plant and a taproot plant (seed 1, no
  noise): found roots matched one to one to true roots by tip.
The bounds are what the protocols measured with room; the tables of docs/accuracy.md
have the full runs."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

from toporoot_testing import cli, run_tests

BENCHMARKS = os.path.join(os.path.dirname(__file__), "..", "..", "Benchmarks")

# trait -> (largest mean relative error at e = 0, at e = 0.04), in %.
# Measured with the protocol's stated parameters (S = -h/4, N = -h, K = 0,
# aspect 4): 0 / 0 for the counts, total length 0.6 / 4.7, lateral length
# 6.0 / 2.7, nodal average length 1.8 / 5.5, tip angle 3.3 / 3.0, stem
# length 2.3 / 7.2 (23 % at e = 0.04 before the skeleton left the stem's
# caps). With the thresholds of an earlier round (S = 0, aspect 5) the total
# root count was 5 / 20, the lateral length 18 / 25 and the tip angle
# 0.6 / 22: these bounds fail there.
BOUNDS = {
    "nodal root count": (5, 10),
    "total root count": (5, 10),
    "total length": (6, 10),
    "lateral total length": (8, 12),
    "nodal average length": (6, 12),
    "first-order lateral tip angle": (5, 8),
    "stem length": (6, 12),
}

# family -> figure -> lowest value (seed 1, no noise). Measured: maize recall
# 0.922, nodal recall and precision 0.913, level agreement 0.795; taproot
# 0.952, 1.000, 1.000. The analysis of main before this round (c4d9807, its
# protocol's K = +h) gave maize 0.879 / 0.043 / 0.024 / 0.584 and taproot
# 0.881 / 0 / - / 0.297 (its stem ran on into nodal roots, its primary root
# into a lateral): the nodal and level bounds fail there.
IDENTITY_BOUNDS = {
    "maize": {"recall": 0.88, "nodal_recall": 0.80, "nodal_precision": 0.80, "level_agreement": 0.70},
    "taproot": {"recall": 0.90, "nodal_recall": 0.99, "level_agreement": 0.90},
}


class AccuracySmokeTest(unittest.TestCase):
    def test_small_protocol_within_bounds(self):
        out = tempfile.mkdtemp(prefix="toporoot-accuracy-")
        p = subprocess.run([sys.executable, os.path.join(BENCHMARKS, "accuracy.py"), "--toporoot", cli(),
                            "--config", "small", "--systems", "2", "--noise", "0,0.04", "--out", out],
                           capture_output=True, text=True, timeout=900)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "accuracy.csv"), newline="") as f:
            errors = {(r["trait"], float(r["noise"])): float(r["mean_error_percent"]) for r in csv.DictReader(f)}
        for trait, (at0, at4) in BOUNDS.items():
            self.assertLessEqual(errors[(trait, 0.0)], at0, trait + " at e = 0")
            self.assertLessEqual(errors[(trait, 0.04)], at4, trait + " at e = 0.04")
        # Per root: one whorl of six nodal roots with laterals is found root
        # for root (measured 1.000 everywhere).
        with open(os.path.join(out, "identity.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 4)
        for row in rows:
            for key in ("recall", "precision", "nodal_recall", "nodal_precision", "level_agreement"):
                self.assertGreaterEqual(float(row[key]), 0.95, f"{key} of seed {row['seed']} at e = {row['noise']}")
        self.assertTrue(os.path.exists(os.path.join(out, "accuracy.md")))

    def test_root_identity_on_plants(self):
        out = tempfile.mkdtemp(prefix="toporoot-identity-")
        p = subprocess.run([sys.executable, os.path.join(BENCHMARKS, "identity.py"), "--toporoot", cli(),
                            "--families", "maize,taproot", "--seeds", "1", "--noise", "0", "--out", out],
                           capture_output=True, text=True, timeout=900)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "identity_runs.csv"), newline="") as f:
            rows = {r["family"]: r for r in csv.DictReader(f)}
        for family, bounds in IDENTITY_BOUNDS.items():
            self.assertEqual(rows[family]["error"], "", family)
            for key, lowest in bounds.items():
                self.assertGreaterEqual(float(rows[family][key]), lowest, f"{family} {key}")


if __name__ == "__main__":
    run_tests()
