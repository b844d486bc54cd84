#!/usr/bin/env python3
"""The CT root crown at its own size and resampled 2x per axis (8x the
voxels, as a lab's finer scan would be), each CLI step run as a user runs it
(whole process, /usr/bin/time -v, reading and writing included):
  betti     toporoot betti <scan> --threshold 15
  simplify  toporoot simplify <scan> --S 15 --N 11 --K 19 --fill-hollow --out seg.vti
  skeleton  toporoot skeleton seg.vti --out skel.vtp
One JSON line per step and size: seconds, peak memory, bytes of peak memory
per input voxel, the time ratio 2x / 1x, and what the step found (Betti
numbers; skeleton branches and total length in world units, which must not
depend on the voxel size beyond what the data justifies).

Resampling: trilinear (scipy.ndimage.zoom, order 1) onto a grid of twice the
samples per axis with half the spacing (0.5), written as MetaImage uint8.

    PYTHONPATH=build/lib/python3/dist-packages python3 Benchmarks/scale.py --toporoot build/bin/toporoot
"""
import argparse
import csv
import glob
import io
import json
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from process_time import timed  # noqa: E402


def write_mhd(path, volume, spacing):
    """MetaImage header + raw data; volume is (z, y, x) uint8."""
    raw = os.path.basename(path)[:-4] + ".raw"
    nz, ny, nx = volume.shape
    with open(path, "w") as f:
        f.write("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                "DimSize = %d %d %d\nElementSpacing = %g %g %g\nElementType = MET_UCHAR\n"
                "ElementDataFile = %s\n" % (nx, ny, nz, spacing, spacing, spacing, raw))
    volume.tofile(os.path.join(os.path.dirname(path), raw))


def csv_row(stdout):
    return next(csv.DictReader(io.StringIO(stdout)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--data", default=os.path.join(HERE, "..", "..", "shared", "data"))
    parser.add_argument("--factors", default="1,2", help="resampling factors per axis")
    parser.add_argument("--work", help="directory for the resampled scans (default: a temporary one)")
    args = parser.parse_args()
    ct = os.path.join(args.data, "ct-maize-root-crown")
    if not os.path.isdir(ct):
        print("the CT root crown is not in %s" % args.data, file=sys.stderr)
        return 77
    import numpy as np
    from scipy import ndimage
    from skimage import io as skio

    slices = sorted(glob.glob(os.path.join(ct, "*.png")))
    original = np.stack([skio.imread(s) for s in slices])
    work = args.work or tempfile.mkdtemp(prefix="toporoot-scale-")
    os.makedirs(work, exist_ok=True)
    cli = os.path.abspath(args.toporoot)
    first = {}
    try:
        for factor in [int(f) for f in args.factors.split(",")]:
            scan = os.path.join(work, "crown_x%d.mhd" % factor)
            if not os.path.exists(scan):
                volume = original if factor == 1 else ndimage.zoom(original, factor, order=1)
                write_mhd(scan, np.ascontiguousarray(volume, dtype=np.uint8), 1.0 / factor)
                del volume
            voxels = int(np.prod(original.shape)) * factor ** 3
            seg = os.path.join(work, "seg_x%d.vti" % factor)
            steps = [
                ("betti", [cli, "betti", scan, "--threshold", "15", "--format", "csv"]),
                ("simplify --fill-hollow", [cli, "simplify", scan, "--S", "15", "--N", "11", "--K", "19",
                                            "--fill-hollow", "--out", seg, "--format", "csv", "--no-progress"]),
                ("skeleton", [cli, "skeleton", seg, "--out", os.path.join(work, "skel_x%d.vtp" % factor),
                              "--format", "csv", "--no-progress"]),
            ]
            for name, cmd in steps:
                seconds, peak_mb, out = timed(cmd)
                row = {"step": name, "factor": factor, "voxels": voxels, "seconds": round(seconds, 2),
                       "peak_mb": round(peak_mb), "bytes_per_voxel": round(peak_mb * 2 ** 20 / voxels, 1)}
                found = csv_row(out)
                if name == "betti":
                    row["betti"] = "/".join(found[k] for k in ("beta0", "beta1", "beta2"))
                elif name.startswith("simplify"):
                    row["betti_after"] = found["betti_after"]
                else:
                    row["branches"] = int(found["branches"])
                    row["total_length"] = float(found["total_length"])
                if factor == 1:
                    first[name] = seconds
                elif name in first:
                    row["time_ratio"] = round(seconds / first[name], 2)
                print(json.dumps(row), flush=True)
    finally:
        if not args.work:
            shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
