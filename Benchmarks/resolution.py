#!/usr/bin/env python3
"""Resolution independence: the same synthetic root systems rendered at a
voxel size h and at h / 2 (noise of the same world amplitude, drawn per voxel
at each), analysed with thresholds S = 0, N = -h, K = +h (the accuracy protocol's
of the round that made results/resolution.md; the protocol now states S = -h/4
and aspect 4, see Benchmarks/accuracy.py), and compared with each other and with the ground truth:
skeleton branches and length, root count and total root length.

    python3 Benchmarks/resolution.py --toporoot build/bin/toporoot --out Benchmarks/results/resolution.md

Configurations: "nodal" (2 whorls of 10 nodal roots, 3-4 cm, no laterals:
every root at least 2.5 voxels thick at h = 0.04 cm) and "laterals" (the same
with first-order laterals of 0.04 cm, one voxel thick at h = 0.04 cm, so the
coarse grid cannot be expected to see them as the fine one does).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import root_matching  # noqa: E402

CONFIGS = {
    "nodal": ["--whorls", "2", "--nodal", "10", "--max-level", "1", "--nodal-length", "3,4"],
    "laterals": ["--whorls", "2", "--nodal", "10", "--max-level", "2", "--nodal-length", "3,4"],
}


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(" ".join(cmd) + " failed:\n" + p.stderr)


def skeleton_figures(path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    fd = r.GetOutput().GetFieldData()
    return int(fd.GetArray("Branches").GetValue(0)), fd.GetArray("TotalLength").GetValue(0)


def system(path):
    row = root_matching.read_trait_csv(path)[0]
    return int(row["root_count"]), float(row["total_length"])


def measure(cli, work, config, seed, h, noise):
    d = os.path.join(work, "%s-%d-%g" % (config, seed, h))
    os.makedirs(d, exist_ok=True)
    run([cli, "phantom", "--out", os.path.join(d, "p"), "--seed", str(seed), "--voxel-size", str(h),
         "--noise", str(noise), "--no-progress", "--format", "csv"] + CONFIGS[config])
    run([cli, "analyze", os.path.join(d, "p", "image.vti"), "--out", os.path.join(d, "a"), "--S", "0",
         "--N=%g" % -h, "--K", str(h), "--no-progress", "--format", "csv"])
    branches, skeleton_length = skeleton_figures(os.path.join(d, "a", "skeleton.vtp"))
    roots, length = system(os.path.join(d, "a", "system.csv"))
    true_roots, true_length = system(os.path.join(d, "p", "truth", "system.csv"))
    shutil.rmtree(d, ignore_errors=True)
    return {"config": config, "seed": seed, "voxel_size": h, "branches": branches,
            "skeleton_length": round(skeleton_length, 3), "roots": roots, "true_roots": true_roots,
            "total_length": round(length, 3), "true_length": round(true_length, 3)}


def percent(a, b):
    return 100.0 * (a - b) / b


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--voxel-size", type=float, default=0.04, help="coarse voxel size h (cm); fine = h / 2")
    parser.add_argument("--noise", type=float, default=0.01, help="noise amplitude (cm)")
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--configs", default="nodal,laterals")
    parser.add_argument("--out", help="markdown table to write")
    args = parser.parse_args()
    cli = os.path.abspath(args.toporoot)
    work = tempfile.mkdtemp(prefix="toporoot-resolution-")
    lines = ["| configuration | seed | h (cm) | skeleton branches | skeleton length | roots (truth) | "
             "total length (truth) | length error | coarse vs fine: roots, length |",
             "|---|---|---|---|---|---|---|---|---|"]
    try:
        for config in args.configs.split(","):
            for seed in [int(s) for s in args.seeds.split(",")]:
                coarse = measure(cli, work, config, seed, args.voxel_size, args.noise)
                fine = measure(cli, work, config, seed, args.voxel_size / 2, args.noise)
                for r in (coarse, fine):
                    r["length_error_percent"] = round(percent(r["total_length"], r["true_length"]), 1)
                    print(json.dumps(r), flush=True)
                diff_roots = round(percent(coarse["roots"], fine["roots"]), 1) if fine["roots"] else None
                diff_length = round(percent(coarse["total_length"], fine["total_length"]), 1)
                for r, last in ((coarse, ""), (fine, "%+.1f %%, %+.1f %%" % (diff_roots or 0, diff_length))):
                    lines.append("| %s | %d | %g | %d | %.2f | %d (%d) | %.2f (%.2f) | %+.1f %% | %s |" % (
                        config, seed, r["voxel_size"], r["branches"], r["skeleton_length"], r["roots"],
                        r["true_roots"], r["total_length"], r["true_length"], r["length_error_percent"], last))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    table = "\n".join(lines) + "\n"
    print(table)
    if args.out:
        with open(args.out, "w") as f:
            f.write("Resolution independence (`%s`)\n\n" % " ".join(["Benchmarks/resolution.py"] + sys.argv[1:]))
            f.write(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
