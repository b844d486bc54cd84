"""Betti numbers of voxel shapes from GUDHI cubical complexes: the independent oracle.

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
import gudhi
import numpy


def gudhi_betti_closed_cubes(mask):
    """Betti numbers of the union of closed cubes of mask (a 3D bool array)."""
    values = numpy.where(mask, 0.0, 1.0)
    complex_ = gudhi.CubicalComplex(top_dimensional_cells=values)
    complex_.compute_persistence(homology_coeff_field=2, min_persistence=-1)
    b = complex_.persistent_betti_numbers(0.0, 0.0)
    b = list(b) + [0] * (3 - len(b))
    return tuple(int(x) for x in b[:3])


def betti(mask, connectivity):
    if connectivity == 26:
        return gudhi_betti_closed_cubes(mask)
    padded = numpy.zeros(tuple(s + 2 for s in mask.shape), dtype=bool)
    padded[1:-1, 1:-1, 1:-1] = mask
    c0, c1, c2 = gudhi_betti_closed_cubes(~padded)
    return (c2, c1, c0 - 1)
