#!/usr/bin/env python3
"""The peer of `toporoot skeleton`: scikit-image's 3D skeletonize (Lee et al.
1994 thinning) of a binary mask, as a Python user would run it: read the
mask (.vti array Label, or .mhd), skeletonize, save the skeleton voxels as
.npy. It gives voxels only (no graph, branches, pruning or radius).

usage: skeleton_skimage.py <mask.vti | mask.mhd> <out.npy>
"""
import sys

import numpy as np
from skimage.morphology import skeletonize
from vtkmodules.util.numpy_support import vtk_to_numpy


def main():
    path = sys.argv[1]
    if path.endswith(".vti"):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader as Reader
    else:
        from vtkmodules.vtkIOImage import vtkMetaImageReader as Reader
    r = Reader()
    r.SetFileName(path)
    r.Update()
    image = r.GetOutput()
    nx, ny, nz = image.GetDimensions()
    data = image.GetPointData()
    array = data.GetArray("Label") or data.GetScalars()
    mask = vtk_to_numpy(array).reshape(nz, ny, nx) > 0
    skeleton = skeletonize(mask)
    np.save(sys.argv[2], np.argwhere(skeleton).astype(np.int32))
    print(f"skeleton voxels {np.count_nonzero(skeleton)}")


if __name__ == "__main__":
    main()
