#!/usr/bin/python3
"""A lower bound for the components any simplification of {I >= S} can leave.

Every labelling keeps the kernel {I >= K} and stays inside the neighbourhood
{I >= N}, so two kernel voxels in different 26-components of the neighbourhood
can never be joined: b0 >= the number of components of {I >= N} that hold a
kernel voxel. Computed with scipy, independently of TopoRoot's code.

usage: PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
       Benchmarks/lower_bound.py [image] [--N 11] [--K 19]
(default image: ../shared/data/ct-maize-root-crown)
"""
import argparse
import json
import os

import numpy
from scipy import ndimage


def components_lower_bound(values, n, k):
    labels, _ = ndimage.label(values >= n, structure=numpy.ones((3, 3, 3), bool))
    return int(numpy.unique(labels[(values >= k) & (labels > 0)]).size)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("image", nargs="?",
                        default=os.path.join(here, "..", "..", "shared", "data", "ct-maize-root-crown"))
    parser.add_argument("--N", type=float, default=11)
    parser.add_argument("--K", type=float, default=19)
    args = parser.parse_args()
    import toporoot
    from vtkmodules.util import numpy_support
    reader = toporoot.vtkImageStackReader()
    reader.SetFileName(args.image)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
    print(json.dumps({"name": "lower-bound/b0", "input": os.path.basename(os.path.normpath(args.image)),
                      "N": args.N, "K": args.K,
                      "b0_at_least": components_lower_bound(values, args.N, args.K)}))


if __name__ == "__main__":
    main()
