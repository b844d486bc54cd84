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


def euler(mask, connectivity):
    """Euler characteristic by counting the cells of the shape's cubical complex
    directly (numpy, independent of the library under test):
    26: the union of closed voxel cubes; a cell (vertex, edge, square, cube of
    the voxel grid's corner lattice) belongs to it when one of the voxels
    around it does. 6: the complex on voxel centres; a cell belongs to it when
    all its corner voxels do."""
    m = numpy.asarray(mask, dtype=bool)
    chi = 0
    for offsets in ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1),
                    (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1)):
        # Cells spanned along the axes where offsets is 1 ...
        dim = sum(offsets)
        if connectivity == 26:
            # ... around which the voxels of a 2 x ... block (the axes where
            # offsets is 0) are OR-ed: a corner lattice cell touches them.
            p = numpy.pad(m, 1)
            cell = numpy.zeros(tuple(n - 1 + o for n, o in zip(p.shape, offsets)), dtype=bool)
            for shift in numpy.ndindex(*(2 - o for o in offsets)):
                sl = tuple(slice(s_, s_ + c) for s_, c in zip(shift, cell.shape))
                cell |= p[sl]
        else:
            # ... whose 2^dim voxels all belong to the shape.
            cell = numpy.ones(tuple(n - o for n, o in zip(m.shape, offsets)), dtype=bool)
            for shift in numpy.ndindex(*(o + 1 for o in offsets)):
                sl = tuple(slice(s_, s_ + c) for s_, c in zip(shift, cell.shape))
                cell &= m[sl]
        chi += (-1) ** dim * int(numpy.count_nonzero(cell))
    return chi


def betti(mask, connectivity):
    if connectivity == 26:
        return gudhi_betti_closed_cubes(mask)
    padded = numpy.zeros(tuple(s + 2 for s in mask.shape), dtype=bool)
    padded[1:-1, 1:-1, 1:-1] = mask
    c0, c1, c2 = gudhi_betti_closed_cubes(~padded)
    return (c2, c1, c0 - 1)
