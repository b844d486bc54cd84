#!/usr/bin/env python3
"""The CT root crown at its own size and resampled 2x and 4x per axis (8x and
64x the voxels, as a lab's finer scans would be), analysed as a user runs it:

  toporoot analyze <scan> --S 15 --N 11 --K 19

whole process (/usr/bin/time -v, reading and writing included; at 1x the
median of --repeats runs). One JSON line
per factor: wall seconds, peak memory, peak bytes per voxel, the time ratio to
1x, each step's seconds and peak memory (from summary.json; a step's peak is
the process's highest so far, so a step that allocates less than an earlier
one shows the earlier figure), and the traits that must not depend on the
voxel size beyond what the data justifies: nodal roots, roots, total root
length (world units), skeleton branches and length, each with its change
against 1x.

--commands betti,simplify,skeleton adds those CLI steps run on their own.

Resampling (resample_slabs): trilinear onto a grid of f times the samples per
axis with 1/f the spacing, the corners of the grid kept where they are (the
mapping of scipy.ndimage.zoom, order 1), computed and written one output
slice at a time: the 4x scan (1500 x 1500 x 1884, 4.2 G voxels) is never in
memory. Values are rounded to the nearest integer and written as MetaImage
uint8; the scans are kept in --work for later runs (default: a temporary
folder, removed at the end).

    PYTHONPATH=build/lib/python3/dist-packages python3 Benchmarks/scale.py --toporoot build/bin/toporoot \\
        --factors 1,2,4 --work /tmp/toporoot-scale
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


def mhd_header(path, shape, spacing):
    """MetaImage header for a (z, y, x) uint8 volume in <name>.raw beside it."""
    raw = os.path.basename(path)[:-4] + ".raw"
    nz, ny, nx = shape
    with open(path, "w") as f:
        f.write("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                "DimSize = %d %d %d\nElementSpacing = %g %g %g\nElementType = MET_UCHAR\n"
                "ElementDataFile = %s\n" % (nx, ny, nz, spacing, spacing, spacing, raw))
    return os.path.join(os.path.dirname(path), raw)


def linear_weights(n_in, n_out):
    """For each output sample: the two input samples around it and the weight
    of the second (output i sits at input i (n_in - 1) / (n_out - 1))."""
    import numpy as np
    position = np.arange(n_out, dtype=np.float64) * (n_in - 1) / max(1, n_out - 1)
    low = np.minimum(np.floor(position).astype(np.int64), n_in - 2)
    return low, low + 1, (position - low).astype(np.float32)


def resample_slabs(volume, factor, path, spacing):
    """Writes `volume` (z, y, x) resampled `factor` times per axis to the
    MetaImage `path`, one output slice at a time."""
    import numpy as np
    nz, ny, nx = volume.shape
    shape = (nz * factor, ny * factor, nx * factor)
    raw = mhd_header(path, shape, spacing)
    z0, z1, wz = linear_weights(nz, shape[0])
    y0, y1, wy = linear_weights(ny, shape[1])
    x0, x1, wx = linear_weights(nx, shape[2])
    with open(raw, "wb") as out:
        for k in range(shape[0]):
            plane = (1 - wz[k]) * volume[z0[k]].astype(np.float32) + wz[k] * volume[z1[k]].astype(np.float32)
            rows = (1 - wy)[:, None] * plane[y0] + wy[:, None] * plane[y1]
            slab = (1 - wx)[None, :] * rows[:, x0] + wx[None, :] * rows[:, x1]
            out.write(np.clip(np.rint(slab), 0, 255).astype(np.uint8).tobytes())


def csv_row(stdout):
    return next(csv.DictReader(io.StringIO(stdout)))


def analysis_figures(out):
    """Traits of an analyze output folder that must not depend on the voxel size."""
    summary = json.load(open(os.path.join(out, "summary.json")))
    system = next(csv.DictReader(open(os.path.join(out, "system.csv"))))
    levels = list(csv.DictReader(open(os.path.join(out, "traits.csv"))))
    length_column = next(c for c in system if c.startswith("total_length"))
    return summary, {
        "nodal_roots": sum(int(r["count"]) for r in levels if r["group"] == "nodal"),
        "roots": int(system["root_count"]),
        "total_length": round(float(system[length_column]), 1),
        "skeleton_branches": summary["skeleton"]["Branches"],
        "skeleton_length": round(summary["skeleton"]["TotalLength"], 1),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--data", default=os.path.join(HERE, "..", "..", "shared", "data"))
    parser.add_argument("--factors", default="1,2,4", help="resampling factors per axis")
    parser.add_argument("--commands", default="", help="also run these CLI steps alone: betti,simplify,skeleton")
    parser.add_argument("--repeats", type=int, default=3, help="runs of the 1x scan (its median is taken)")
    parser.add_argument("--work", help="directory for the resampled scans (default: a temporary one)")
    args = parser.parse_args()
    ct = os.path.join(args.data, "ct-maize-root-crown")
    if not os.path.isdir(ct):
        print("the CT root crown is not in %s" % args.data, file=sys.stderr)
        return 77
    import numpy as np
    from skimage import io as skio

    slices = sorted(glob.glob(os.path.join(ct, "*.png")))
    original = np.stack([skio.imread(s) for s in slices])
    work = args.work or tempfile.mkdtemp(prefix="toporoot-scale-")
    os.makedirs(work, exist_ok=True)
    cli = os.path.abspath(args.toporoot)
    thresholds = ["--S", "15", "--N", "11", "--K", "19"]
    commands = [c for c in args.commands.split(",") if c]
    first, first_traits = {}, None
    try:
        for factor in [int(f) for f in args.factors.split(",")]:
            scan = os.path.join(work, "crown_x%d.mhd" % factor)
            if not os.path.exists(scan):
                if factor == 1:
                    with open(mhd_header(scan, original.shape, 1.0), "wb") as f:
                        f.write(np.ascontiguousarray(original, dtype=np.uint8).tobytes())
                else:
                    resample_slabs(original, factor, scan, 1.0 / factor)
            voxels = int(np.prod(original.shape)) * factor ** 3
            out = os.path.join(work, "analysis_x%d" % factor)
            # The smallest scan is run --repeats times and its median taken:
            # a few seconds vary more from run to run than minutes do.
            runs = sorted((timed([cli, "analyze", scan, "--out", out, "--no-progress", "--format", "csv"]
                                 + thresholds) for _ in range(args.repeats if factor == 1 else 1)),
                          key=lambda r: r[0])
            seconds, peak_mb, _ = runs[len(runs) // 2]
            summary, traits = analysis_figures(out)
            row = {"command": "analyze", "factor": factor, "voxels": voxels, "seconds": round(seconds, 2),
                   "peak_mb": round(peak_mb), "bytes_per_voxel": round(peak_mb * 2 ** 20 / voxels, 2),
                   "steps": [{"step": s["step"], "seconds": round(s["seconds"], 2),
                              "peak_mb": round(s["peak_memory_mb"])} for s in summary["steps"]],
                   "traits": traits}
            if factor == 1:
                first["analyze"], first_traits = seconds, traits
            else:
                if "analyze" in first:
                    row["time_ratio"] = round(seconds / first["analyze"], 2)
                if first_traits:
                    row["change_vs_1x"] = {k: "%+.1f %%" % (100.0 * (v / first_traits[k] - 1))
                                           for k, v in traits.items() if first_traits[k]}
            print(json.dumps(row), flush=True)

            seg = os.path.join(work, "seg_x%d.vti" % factor)
            steps = {
                "betti": [cli, "betti", scan, "--threshold", "15", "--format", "csv"],
                "simplify": [cli, "simplify", scan] + thresholds + ["--fill-hollow", "--out", seg, "--format", "csv",
                                                                    "--no-progress"],
                "skeleton": [cli, "skeleton", seg, "--out", os.path.join(work, "skel_x%d.vtp" % factor),
                             "--format", "csv", "--no-progress"],
            }
            for name in commands:
                seconds, peak_mb, stdout = timed(steps[name])
                row = {"command": name, "factor": factor, "voxels": voxels, "seconds": round(seconds, 2),
                       "peak_mb": round(peak_mb), "bytes_per_voxel": round(peak_mb * 2 ** 20 / voxels, 2)}
                found = csv_row(stdout)
                if name == "betti":
                    row["betti"] = "/".join(found[k] for k in ("beta0", "beta1", "beta2"))
                elif name == "simplify":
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
