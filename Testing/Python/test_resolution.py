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


if __name__ == "__main__":
    run_tests()
