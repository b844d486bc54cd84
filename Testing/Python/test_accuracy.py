"""The accuracy protocol's CI configuration (Benchmarks/accuracy.py --config
small): two synthetic crowns of 6 nodal roots with laterals at noise 0 and
0.04 cm, analysed by the CLI and compared with their ground truth. The bounds
are what the protocol measured on this configuration with room for the
spread between systems; the README's table has the full protocol."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

from toporoot_testing import cli, run_tests

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "Benchmarks", "accuracy.py")

# trait -> (largest mean relative error at e = 0, at e = 0.04), in %.
# Measured with the protocol's stated parameters (S = -h/4, aspect 4): 0 / 0
# for the counts, total length 1.8 / 4.8, lateral length 3.5 / 5.2, nodal
# average length 2.7 / 6.4, tip angle 1.0 / 1.8. With the thresholds of the
# previous round (S = 0, aspect 5) the total root count was 5 / 20, the lateral
# length 18 / 25 and the tip angle 0.6 / 22: these bounds fail there.
BOUNDS = {
    "nodal root count": (5, 10),
    "total root count": (5, 10),
    "total length": (6, 10),
    "lateral total length": (8, 12),
    "nodal average length": (6, 12),
    "first-order lateral tip angle": (5, 8),
}


class AccuracySmokeTest(unittest.TestCase):
    def test_small_protocol_within_bounds(self):
        out = tempfile.mkdtemp(prefix="toporoot-accuracy-")
        p = subprocess.run([sys.executable, SCRIPT, "--toporoot", cli(), "--config", "small", "--systems", "2",
                            "--noise", "0,0.04", "--out", out], capture_output=True, text=True, timeout=900)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "accuracy.csv"), newline="") as f:
            errors = {(r["trait"], float(r["noise"])): float(r["mean_error_percent"]) for r in csv.DictReader(f)}
        for trait, (at0, at4) in BOUNDS.items():
            self.assertLessEqual(errors[(trait, 0.0)], at0, trait + " at e = 0")
            self.assertLessEqual(errors[(trait, 0.04)], at4, trait + " at e = 0.04")
        self.assertTrue(os.path.exists(os.path.join(out, "accuracy.md")))


if __name__ == "__main__":
    run_tests()
