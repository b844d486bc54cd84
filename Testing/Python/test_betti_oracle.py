"""Our Betti numbers against GUDHI's cubical complexes on random volumes.

The oracle is gudhi.CubicalComplex (Debian python3-gudhi) built from the voxels
as top-dimensional cells with filtration 0 (shape) and 1 (background); the
Betti numbers of the sublevel set at 0 are those of the union of closed voxel
cubes, i.e. of the 26-connected shape.

GUDHI 3.7 has no vertex-based (V-construction) complex, so the 6-connected
case goes through Alexander duality: pad the grid with one background layer,
take the complement Y (26-connected, since the shape is 6-connected) and
compute its closed-cube complex C(Y) with GUDHI. In the 3-sphere the open set
"shape" is the complement of C(Y) plus the outside, which gives
    b0(shape) = b2(C(Y)),  b1(shape) = b1(C(Y)),  b2(shape) = b0(C(Y)) - 1.
"""
import random
import unittest

import gudhi
import numpy

import toporoot
from toporoot_testing import run_tests

CASES_PER_CONNECTIVITY = 250


def gudhi_betti_closed_cubes(mask):
    """Betti numbers of the union of closed cubes of mask (a 3D bool array)."""
    values = numpy.where(mask, 0.0, 1.0)
    complex_ = gudhi.CubicalComplex(top_dimensional_cells=values)
    complex_.compute_persistence(homology_coeff_field=2, min_persistence=-1)
    b = complex_.persistent_betti_numbers(0.0, 0.0)
    b = list(b) + [0] * (3 - len(b))
    return tuple(int(x) for x in b[:3])


def oracle(mask, connectivity):
    if connectivity == 26:
        return gudhi_betti_closed_cubes(mask)
    padded = numpy.zeros(tuple(s + 2 for s in mask.shape), dtype=bool)
    padded[1:-1, 1:-1, 1:-1] = mask
    c0, c1, c2 = gudhi_betti_closed_cubes(~padded)
    return (c2, c1, c0 - 1)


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
            self.assertEqual(euler, got[0] - got[1] + got[2])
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
