#!/usr/bin/python3
"""The architecture stage as a user runs it: `toporoot hierarchy` (reading,
cycle breaking, hierarchy, traits, writing tree.vtp, CSV and RSML), whole
process, on the CT crown's skeleton and on the skeleton written by the
original TopoRoot for sample 591-4 (its levels ignored), with the per-vertex
level agreement and the nodal root counts of both. One JSON line each.

usage: Benchmarks/architecture.py [--data ../shared/data] [--build build] [--runs 3]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time


def run(command):
    """Runs a preparation step; exits on failure."""
    p = subprocess.run(command, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(command), p.stderr))


def hierarchy(cli, skeleton, out, runs, extra=()):
    outputs = ["--out", os.path.join(out, "tree.vtp"), "--traits", os.path.join(out, "traits.csv"),
               "--roots", os.path.join(out, "roots.csv"), "--rsml", os.path.join(out, "roots.rsml")]
    times, peaks, stdout = [], [], ""
    for _ in range(runs):
        # A fresh process each run; RUSAGE_CHILDREN keeps the largest child, so
        # run the measurement in a child Python that reports its own child.
        probe = subprocess.run([sys.executable, "-c", (
            "import resource, subprocess, sys, time\n"
            "t = time.perf_counter()\n"
            "p = subprocess.run(sys.argv[1:], capture_output=True, text=True)\n"
            "dt = time.perf_counter() - t\n"
            "sys.stdout.write('%f %f\\n' % (dt, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024))\n"
            "sys.stdout.write(p.stdout)\n"
            "sys.exit(p.returncode)\n"), cli, "hierarchy", skeleton, *outputs, "--format", "json", "--no-progress",
            *extra],
            capture_output=True, text=True)
        if probe.returncode != 0:
            sys.exit("failed on %s:\n%s" % (skeleton, probe.stderr))
        first, stdout = probe.stdout.split("\n", 1)
        seconds, peak = map(float, first.split())
        times.append(seconds)
        peaks.append(peak)
    rows = {r["group"]: r for r in map(json.loads, stdout.strip().splitlines())}
    per_level = {g: r["count"] for g, r in rows.items() if g not in ("laterals", "all roots")}
    return sorted(times)[len(times) // 2], max(peaks), per_level


def agreement(build, tree, ply):
    sys.path.insert(0, os.path.join(build, "lib", "python3", "dist-packages"))
    import toporoot
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    r = vtkXMLPolyDataReader()
    r.SetFileName(tree)
    r.Update()
    p = toporoot.vtkTopoRootPLYReader()
    p.SetFileName(ply)
    p.Update()
    ours = r.GetOutput().GetPointData().GetArray("Level")
    theirs = p.GetOutput().GetPointData().GetArray("OriginalLevel")
    n = theirs.GetNumberOfTuples()
    agree = sum(ours.GetValue(i) == max(theirs.GetValue(i) - 1, 0) for i in range(n))
    annotated = p.GetOutput().GetFieldData().GetArray("AnnotatedRootsPerLevel")
    return 100.0 * agree / n, annotated.GetValue(1)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", default=os.path.join(here, "..", "..", "shared", "data"))
    parser.add_argument("--build", default=os.path.join(here, "..", "build"))
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    cli = os.path.join(args.build, "bin", "toporoot")
    with tempfile.TemporaryDirectory() as tmp:
        ct = os.path.join(args.data, "ct-maize-root-crown")
        if os.path.isdir(ct):
            seg, skel = os.path.join(tmp, "seg.vti"), os.path.join(tmp, "skel.vtp")
            run([cli, "simplify", ct, "--S", "15", "--N", "11", "--K", "19", "--fill-hollow", "--out", seg,
                 "--no-progress"])
            run([cli, "skeleton", seg, "--out", skel, "--no-progress"])
            seconds, peak, per_level = hierarchy(cli, skel, tmp, args.runs)
            print(json.dumps({"name": "architecture", "input": "CT crown skeleton (filled, 11/15/19)",
                              "seconds": round(seconds, 3), "peak_rss_mib": round(peak, 1),
                              "roots_per_level": per_level}))
        else:
            print("architecture.py: %s not found; skipping the CT crown" % ct, file=sys.stderr)
        ply = os.path.join(args.data, "toporoot-output", "591-4-topo-with-plane.ply")
        if os.path.exists(ply):
            # The thesis' labelling (--continuation reach, with its stem) as the
            # original tool has it, and ours (the defaults).
            for label, extra in (("thesis' labelling (--continuation reach)", ["--continuation", "reach"]),
                                 ("default labelling", [])):
                seconds, peak, per_level = hierarchy(cli, ply, tmp, args.runs, extra)
                share, original_nodal = agreement(args.build, os.path.join(tmp, "tree.vtp"), ply)
                print(json.dumps({"name": "architecture", "input": "591-4 skeleton of the original TopoRoot",
                                  "labelling": label, "seconds": round(seconds, 3), "peak_rss_mib": round(peak, 1),
                                  "roots_per_level": per_level, "level_agreement_percent": round(share, 1),
                                  "nodal_roots_ours": per_level.get("nodal"),
                                  "nodal_roots_original": original_nodal}))
        else:
            print("architecture.py: %s not found; skipping 591-4" % ply, file=sys.stderr)


if __name__ == "__main__":
    main()
