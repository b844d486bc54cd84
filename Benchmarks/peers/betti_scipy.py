#!/usr/bin/env python3
"""The peer of `toporoot betti`: Betti numbers of {I >= T} with scipy, as a
Python user would compute them. Reads the image (a slice folder through
scikit-image, a 3D file through VTK), labels the shape (26-connected) and the
background (6-connected, the border outside) with scipy.ndimage.label, and
takes chi from the cell counts of the union of closed voxel cubes:
beta1 = beta0 + beta2 - chi.

usage: betti_scipy.py <slice folder | .mhd/.vti> <threshold>
"""
import os
import sys

import numpy as np
from scipy import ndimage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from volume_io import read_volume  # noqa: E402


def euler(mask):
    """chi of the union of closed unit cubes on the voxels of `mask`."""
    p = np.pad(mask, 1)
    n = [s + 1 for s in mask.shape]  # lattice points per axis
    def any_of(offsets, sizes):
        out = np.zeros(sizes, dtype=bool)
        for o in offsets:
            out |= p[o[0]:o[0] + sizes[0], o[1]:o[1] + sizes[1], o[2]:o[2] + sizes[2]]
        return np.count_nonzero(out)
    two = (0, 1)
    vertices = any_of([(a, b, c) for a in two for b in two for c in two], n)
    edges = 0
    faces = 0
    for axis in range(3):
        sizes = list(n)
        sizes[axis] = mask.shape[axis]
        # an edge along `axis` touches the 4 voxels around it; a face across
        # the other two axes touches the 2 voxels on either side.
        offsets = []
        for a in two:
            for b in two:
                o = [a, b]
                o.insert(axis, 1)
                offsets.append(tuple(o))
        edges += any_of(offsets, sizes)
        sizes = [s for s in mask.shape]
        sizes[axis] = n[axis]
        offsets = []
        for a in two:
            o = [1, 1]
            o.insert(axis, a)
            offsets.append(tuple(o))
        faces += any_of(offsets, sizes)
    return vertices - edges + faces - np.count_nonzero(mask)


def main():
    image = read_volume(sys.argv[1])
    mask = image >= float(sys.argv[2])
    _, b0 = ndimage.label(mask, structure=np.ones((3, 3, 3)))
    _, background = ndimage.label(np.pad(~mask, 1, constant_values=True))
    b2 = background - 1
    chi = euler(mask)
    print(f"beta0 {b0} beta1 {b0 + b2 - chi} beta2 {b2} euler {chi}")


if __name__ == "__main__":
    main()
