#!/usr/bin/env python3
"""Speed-up per step from 1 to N threads: `toporoot analyze` on the CT root crown with
TOPOROOT_THREADS=1 and =N (N: the machine's cores unless given), the median of
--runs runs each, steps read from summary.json. Checks that the results do not depend
on the thread count (the trait tables byte-identical, the segmentation and skeleton
array by array) and prints one JSON line per step, then a Markdown table.

    python3 Benchmarks/threads.py --toporoot build/bin/toporoot [--threads 2] [--runs 3]

Run it on a quiet machine: another job on the cores shows up as a speed-up below 1.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
import same_results  # noqa: E402


def analyse(cli, crown, out, threads):
    env = dict(os.environ, TOPOROOT_THREADS=str(threads))
    p = subprocess.run([cli, "analyze", crown, "--out", out, "--S", "15", "--N", "11", "--K", "19", "--no-progress"],
                       env=env, capture_output=True, text=True, timeout=1800)
    if p.returncode != 0:
        sys.exit("analyze failed: " + p.stderr.strip())
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return {s["step"]: s["seconds"] for s in summary["steps"]}, summary["seconds"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--toporoot", default=os.path.join(HERE, "..", "build", "bin", "toporoot"))
    parser.add_argument("--data", default=os.path.join(HERE, "..", "..", "shared", "data"))
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    crown = os.path.join(args.data, "ct-maize-root-crown")
    if not os.path.isdir(crown):
        sys.exit("threads.py: the CT crown is not in %s" % args.data)
    cli = os.path.abspath(args.toporoot)
    times = {}
    with tempfile.TemporaryDirectory(prefix="toporoot-threads-") as tmp:
        for threads in (1, args.threads):
            runs = [analyse(cli, crown, os.path.join(tmp, "t%d-%d" % (threads, k)), threads) for k in range(args.runs)]
            steps = {name: statistics.median(r[0][name] for r in runs) for name in runs[0][0]}
            steps["whole analysis"] = statistics.median(r[1] for r in runs)
            times[threads] = steps
        differences = same_results.compare(os.path.join(tmp, "t1-0"), os.path.join(tmp, "t%d-0" % args.threads))
    rows = []
    for step in times[1]:
        one, many = times[1][step], times[args.threads].get(step, float("nan"))
        rows.append((step, one, many, one / many if many > 0 else float("nan")))
        print(json.dumps({"name": "threads", "step": step, "seconds_1": round(one, 3),
                          "seconds_%d" % args.threads: round(many, 3), "speedup": round(rows[-1][3], 2)}))
    print("\n| step | 1 thread (s) | %d threads (s) | speed-up |\n|---|---|---|---|" % args.threads)
    for step, one, many, speedup in rows:
        print("| %s | %.2f | %.2f | %.2f |" % (step, one, many, speedup))
    print("\nresults identical across thread counts" if not differences else "DIFFERENCES: " + "; ".join(differences))
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
