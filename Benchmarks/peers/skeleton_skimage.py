#!/usr/bin/env python3
"""The peer of `toporoot skeleton`: scikit-image's 3D skeletonize (Lee et al.
1994 thinning) of a binary mask, as a Python user would run it: read the
mask (.vti array Label, or .mhd), skeletonize, save the skeleton voxels as
.npy. It gives voxels only (no graph, branches, pruning or radius).

usage: skeleton_skimage.py <mask.vti | mask.mhd> <out.npy>
"""
import os
import sys

import numpy as np
from skimage.morphology import skeletonize

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from volume_io import read_volume  # noqa: E402


def main():
    mask = read_volume(sys.argv[1], "Label") > 0
    skeleton = skeletonize(mask)
    np.save(sys.argv[2], np.argwhere(skeleton).astype(np.int32))
    print(f"skeleton voxels {np.count_nonzero(skeleton)}")


if __name__ == "__main__":
    main()
