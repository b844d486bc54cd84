"""Resolution independence (Benchmarks/resolution.py): one synthetic crown of
10 nodal roots rendered at 0.04 and 0.02 cm voxels (noise 0.01 cm drawn per
voxel at each) must give the same roots and, within 5 %, the same total root
length and skeleton length, each within 5 % of the ground truth's. The
The table in docs/benchmarks.md has three systems, with and without laterals."""
import json
import os
import subprocess
import sys
import unittest

from toporoot_testing import cli, run_tests

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "Benchmarks", "resolution.py")
OVERSAMPLED = os.path.join(os.path.dirname(__file__), "..", "..", "Benchmarks", "oversampled.py")


class ResolutionTest(unittest.TestCase):
    def test_two_voxel_sizes_agree(self):
        p = subprocess.run([sys.executable, SCRIPT, "--toporoot", cli(), "--seeds", "1", "--configs", "nodal"],
                           capture_output=True, text=True, timeout=900)
        self.assertEqual(p.returncode, 0, p.stderr)
        coarse, fine = [json.loads(line) for line in p.stdout.splitlines() if line.startswith("{")]
        self.assertEqual((coarse["voxel_size"], fine["voxel_size"]), (0.04, 0.02))
        for r in (coarse, fine):
            self.assertEqual(r["roots"], r["true_roots"], r)
            self.assertLess(abs(r["total_length"] / r["true_length"] - 1), 0.05, r)
        self.assertLess(abs(coarse["total_length"] / fine["total_length"] - 1), 0.05)
        self.assertLess(abs(coarse["skeleton_length"] / fine["skeleton_length"] - 1), 0.05)

    def test_resampled_scan_against_the_truth(self):
        """A protocol crown rendered at 0.1 cm and resampled to 0.05 cm
        (Benchmarks/oversampled.py, seed 31): the finer grid finds more true
        roots than the scan it came from, and --resolution 0.1 reads it as
        that scan again (docs/benchmarks.md)."""
        p = subprocess.run([sys.executable, OVERSAMPLED, "--toporoot", cli(), "--seeds", "31", "--factors", "2"],
                           capture_output=True, text=True, timeout=900)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = {r["image"]: r for r in (json.loads(line) for line in p.stdout.splitlines() if line.startswith("{"))}
        coarse, fine = rows["scan at h"], rows["h resampled to h/2"]
        restored = rows["h resampled to h/2, --resolution h"]
        self.assertGreater(fine["recall"], coarse["recall"] + 0.05, (coarse, fine))
        self.assertGreater(fine["precision"], 0.85, fine)
        self.assertLess(abs(restored["recall"] - coarse["recall"]), 0.05, (coarse, restored))
        self.assertLess(abs(restored["found_roots"] / coarse["found_roots"] - 1), 0.1, (coarse, restored))
        self.assertGreater(restored["precision"], 0.9, restored)


if __name__ == "__main__":
    run_tests()
