#!/usr/bin/env python3
"""Each CLI command on the CT root crown as a user runs it (whole process,
reading and writing included, /usr/bin/time -v, median of --runs), paired in
the same run with the tool a user would pick instead, and the ratio of ours
to theirs:
  betti     toporoot betti <CT> --threshold 15   vs  scipy labelling + cell-count chi (peers/betti_scipy.py)
  simplify  toporoot simplify <CT> --S 15 --N 11 --K 19 [--fill-hollow]  (no peer; phases from the field data)
  skeleton  toporoot skeleton seg.vti            vs  scikit-image skeletonize (peers/skeleton_skimage.py)
  analyze   toporoot analyze <CT> --S 15 --N 11 --K 19   (no peer; steps from summary.json)
One JSON line each.

    python3 Benchmarks/whole_process.py --toporoot build/bin/toporoot --data ../shared/data
"""
import argparse
import json
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from process_time import median_run  # noqa: E402


def field(path, names):
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    fd = r.GetOutput().GetFieldData()
    return {n: round(fd.GetArray(n).GetComponent(0, 0), 2) for n in names if fd.GetArray(n)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--data", default=os.path.join(HERE, "..", "..", "shared", "data"))
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    ct = os.path.join(args.data, "ct-maize-root-crown")
    if not os.path.isdir(ct):
        print("the CT root crown is not in %s" % args.data, file=sys.stderr)
        return 77
    work = tempfile.mkdtemp(prefix="toporoot-whole-")
    python = sys.executable
    cli = os.path.abspath(args.toporoot)

    def report(name, ours, theirs=None, peer=None, extra=None):
        (s, mb, _), walls = ours
        row = {"command": name, "seconds": round(s, 2), "peak_mb": round(mb), "runs": walls}
        if theirs:
            (ps, pmb, _), pwalls = theirs
            row.update({"peer": peer, "peer_seconds": round(ps, 2), "peer_peak_mb": round(pmb), "peer_runs": pwalls,
                        "time_ratio": round(s / ps, 2), "memory_ratio": round(mb / pmb, 2)})
        row.update(extra or {})
        print(json.dumps(row), flush=True)

    report("toporoot betti --threshold 15",
           median_run([cli, "betti", ct, "--threshold", "15", "--format", "csv"], args.runs),
           median_run([python, os.path.join(HERE, "peers", "betti_scipy.py"), ct, "15"], args.runs),
           "scipy.ndimage.label + cell-count Euler characteristic (slices read with scikit-image)")

    plain = os.path.join(work, "plain.vti")
    report("toporoot simplify --S 15 --N 11 --K 19",
           median_run([cli, "simplify", ct, "--S", "15", "--N", "11", "--K", "19", "--out", plain,
                       "--format", "csv", "--no-progress"], args.runs),
           extra={"phases_seconds": field(plain, ["SecondsCandidates", "SecondsGraph", "SecondsSolve",
                                                  "SecondsBetti"])})

    seg = os.path.join(work, "seg.vti")
    simplify = median_run([cli, "simplify", ct, "--S", "15", "--N", "11", "--K", "19", "--fill-hollow", "--out", seg,
                           "--format", "csv", "--no-progress"], args.runs)
    report("toporoot simplify --S 15 --N 11 --K 19 --fill-hollow", simplify,
           extra={"phases_seconds": field(seg, ["SecondsCandidates", "SecondsGraph", "SecondsSolve", "SecondsBetti"])})

    report("toporoot skeleton seg.vti",
           median_run([cli, "skeleton", seg, "--out", os.path.join(work, "skel.vtp"), "--format", "csv",
                       "--no-progress"], args.runs),
           median_run([python, os.path.join(HERE, "peers", "skeleton_skimage.py"), seg,
                       os.path.join(work, "skimage.npy")], args.runs),
           "scikit-image skeletonize (voxels only: no graph, pruning or radius)")

    out = os.path.join(work, "analysis")
    analyze = median_run([cli, "analyze", ct, "--out", out, "--S", "15", "--N", "11", "--K", "19", "--format", "csv",
                          "--no-progress"], args.runs)
    steps = json.load(open(os.path.join(out, "summary.json")))["steps"]
    report("toporoot analyze --S 15 --N 11 --K 19", analyze,
           extra={"steps": {s["step"]: round(s["seconds"], 2) for s in steps}})
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
