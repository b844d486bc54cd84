#!/usr/bin/env python3
"""Whole-process figures of `toporoot analyze` as a user runs it: wall time and
peak memory from /usr/bin/time -v (reading and writing included), and the
per-step seconds and peak memory from summary.json, on the CT root crown and
on a phantom crown of 512 voxels along its longest axis. Median of --runs.

    Benchmarks/analyze_timing.py --toporoot build/bin/toporoot --data ../shared/data
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from process_time import timed  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data"))
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--only", choices=["ct", "phantom"], help="one of the two inputs")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="toporoot-timing-")
    cases = []
    ct = os.path.join(args.data, "ct-maize-root-crown")
    if args.only == "phantom":
        pass
    elif os.path.isdir(ct):
        cases.append(("CT root crown (375x375x471, uint8)", ct, ["--S", "15", "--N", "11", "--K", "19"]))
    else:
        print("the CT root crown is not in %s: skipping it" % args.data, file=sys.stderr)
    if args.only != "ct":
        phantom = os.path.join(work, "phantom")
        # The protocol's crown (seed 1) at 512 voxels along its longest axis.
        subprocess.run([args.toporoot, "phantom", "--out", phantom, "--seed", "1", "--voxel-size", "0.034",
                        "--noise", "0.02", "--no-progress", "--format", "csv"], check=True, capture_output=True)
        cases.append(("phantom crown, e = 0.02 cm", os.path.join(phantom, "image.vti"),
                      ["--S", "0", "--N", "-0.034", "--K", "0.034"]))
    for name, path, thresholds in cases:
        runs = []
        for k in range(args.runs):
            out = os.path.join(work, "out%d" % k)
            seconds, peak, _ = timed([args.toporoot, "analyze", path, "--out", out, "--no-progress", "--format", "csv"]
                                     + thresholds)
            runs.append((seconds, peak, json.load(open(os.path.join(out, "summary.json")))))
        runs.sort(key=lambda r: r[0])
        wall, peak, summary = runs[len(runs) // 2]
        dims = "x".join(str(d) for d in summary["input"]["dimensions"])
        steps = ", ".join("%s %.2f" % (s["step"], s["seconds"]) for s in summary["steps"])
        print(json.dumps({"input": name, "dimensions": dims, "wall_seconds": round(wall, 2),
                          "peak_memory_mb": round(peak), "walls": [round(r[0], 2) for r in runs],
                          "steps": steps, "betti_after": summary["segmentation"]["BettiAfter"]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
