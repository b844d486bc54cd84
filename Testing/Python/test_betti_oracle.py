"""Our Betti numbers against GUDHI's cubical complexes on random volumes
(see gudhi_oracle.py for how the 6-connected case maps through duality).
"""
import random
import unittest

import numpy

import toporoot
from gudhi_oracle import betti as oracle
from gudhi_oracle import euler as euler_by_cell_count
from toporoot_testing import run_tests

CASES_PER_CONNECTIVITY = 250


def ours(mask, connectivity):
    image = toporoot.image_from_array(mask.astype(numpy.uint8), name="Mask")
    betti = toporoot.vtkBettiNumbers()
    betti.SetInputData(image)
    betti.SetConnectivity(connectivity)
    betti.SetThreshold(0.5)
    betti.Update()
    row = toporoot.table_row(betti.GetOutput())
    return (int(row["Beta0"]), int(row["Beta1"]), int(row["Beta2"])), int(row["EulerCharacteristic"])


class OracleTest(unittest.TestCase):
    def check_random(self, connectivity, seed, densities):
        rng = random.Random(seed)
        nontrivial = [0, 0, 0]
        for case in range(CASES_PER_CONNECTIVITY):
            shape = tuple(rng.randint(2, 9) for _ in range(3))
            density = rng.uniform(*densities)
            noise = numpy.random.default_rng(seed * 1000 + case).random(shape)
            if case % 2:
                mask = noise < density
            else:
                # A solid block riddled with small holes: many cavities and tunnels.
                mask = noise >= rng.uniform(0.03, 0.3)
                mask[:rng.randint(0, 2), :, :] = False
                mask[:, -rng.randint(1, 2):, :] = False
            if not mask.any() or mask.all():
                mask.flat[0] = not mask.flat[0]
            expected = oracle(mask, connectivity)
            got, euler = ours(mask, connectivity)
            self.assertEqual(got, expected,
                             "case %d shape %s density %.2f connectivity %d"
                             % (case, shape, density, connectivity))
            # Our chi (2 x 2 x 2 block table) against a direct count of the
            # complex's cells, and GUDHI's Betti numbers against that count
            # (Euler-Poincare: a check of the oracle itself).
            counted = euler_by_cell_count(mask, connectivity)
            self.assertEqual(euler, counted, "case %d connectivity %d" % (case, connectivity))
            self.assertEqual(expected[0] - expected[1] + expected[2], counted)
            for i in range(3):
                nontrivial[i] += expected[i] > (1 if i == 0 else 0)
        # The random cases must exercise islands, handles and cavities.
        for i, count in enumerate(nontrivial):
            self.assertGreater(count, 10, "too few cases with nontrivial beta%d" % i)

    def test_connectivity_26(self):
        self.check_random(26, seed=1, densities=(0.2, 0.85))

    def test_connectivity_6(self):
        self.check_random(6, seed=2, densities=(0.35, 0.9))

    def test_analytic_torus(self):
        x, y, z = numpy.mgrid[0:30, 0:30, 0:12]
        rho = numpy.hypot(x - 14.5, y - 14.5) - 9
        mask = rho ** 2 + (z - 5.5) ** 2 <= 3.2 ** 2
        for connectivity in (26, 6):
            self.assertEqual(oracle(mask, connectivity), (1, 1, 0))
            self.assertEqual(ours(mask, connectivity)[0], (1, 1, 0))


if __name__ == "__main__":
    run_tests()
