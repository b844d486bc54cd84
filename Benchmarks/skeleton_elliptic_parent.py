#!/usr/bin/env python3
"""A known limitation of the curve skeleton, measured: a thin root (radius 2
voxels) leaving a flattened parent (an elliptic cylinder, semi-axes a x b)
perpendicularly, along the ellipse's major or minor axis, protruding
`beyond` voxels past the parent's surface. Prints the skeleton's ends and
branch lengths with the default pruning and with pruning off. A round
parent, or a lateral along the minor axis, gives 3 ends (the parent's two and
the lateral's); along the major axis of a 12 x 6 parent the skeleton has 2
ends and one branch of 78-87 voxels: the lateral's branch slides along the
parent's medial sheet (equal distances, ties by voxel index) and meets the
axis near the parent's end, and that short arm is pruned.

    PYTHONPATH=build/lib/python3/dist-packages python3 Benchmarks/skeleton_elliptic_parent.py
"""
import numpy

import toporoot
from vtkmodules.util.numpy_support import vtk_to_numpy


def skeleton(a, b, beyond, along_major, **settings):
    r = 2
    n = 2 * max(a, b) + beyond + 20
    x, y, z = numpy.mgrid[0:n, 0:n, 0:60].astype(float)
    c = n / 2
    parent = (((x - c) / a) ** 2 + ((y - c) / b) ** 2 <= 1) & (z > 3) & (z < 56)
    if along_major:
        lateral = ((y - c) ** 2 + (z - 30) ** 2 <= r * r) & (x >= c) & (x <= c + a + beyond)
    else:
        lateral = ((x - c) ** 2 + (z - 30) ** 2 <= r * r) & (y >= c) & (y <= c + b + beyond)
    f = toporoot.vtkRootSkeleton()
    f.SetInputData(toporoot.image_from_array((parent | lateral).astype(numpy.uint8)))
    for name, value in settings.items():
        getattr(f, "Set" + name)(value)
    f.Update()
    out = f.GetOutput()
    lengths = sorted(round(float(v), 1) for v in vtk_to_numpy(out.GetCellData().GetArray("Length")))
    return int(out.GetFieldData().GetArray("Ends").GetValue(0)), lengths


def main():
    off = dict(PruneRatio=0, MinimumAspectRatio=0, NoiseVoxels=0)
    for a, b in ((10, 10), (12, 6)):
        for major in (True, False):
            for beyond in (12, 24):
                print("parent %d x %d, lateral along the %s axis, %d voxels beyond: default %s, pruning off %s" % (
                    a, b, "major" if major else "minor", beyond, skeleton(a, b, beyond, major),
                    skeleton(a, b, beyond, major, **off)))


if __name__ == "__main__":
    main()
