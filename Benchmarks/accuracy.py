#!/usr/bin/env python3
"""The thesis' accuracy protocol (3.5): synthetic root systems with known
architecture, rendered as signed distance images at increasing noise, analysed
by `toporoot analyze`, each trait compared with the ground truth.

    Benchmarks/accuracy.py --toporoot build/bin/toporoot --out accuracy/ \
        --systems 5 --noise 0,0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08

prints, per noise level and trait, the mean and standard deviation of the
relative error |ours - truth| / truth over the systems, writes the same as
accuracy.csv and accuracy.md, and plots accuracy.png. Counts hide missed and
surplus roots that cancel, so every analysis is also judged per root: found
roots matched one to one to true roots by tip (Benchmarks/root_matching.py:
recall, precision, nodal recall and precision, level agreement), in
identity.csv and a second table of accuracy.md. `--config small` is the CI
smoke configuration (one whorl of 6 nodal roots with laterals, ~160^3).

Parameters (stated; the thesis used S = 0 with N below and K above): S = -h/4,
N = -h and K = 0 for a voxel size h, at every noise level, and the skeleton's
aspect rule at 4 (`--min-aspect 4`: the skeleton's pruning of bumps and
cycle breaking's of detached pieces; the CLI's default is 5). S = -h/4 keeps
a voxel whose centre lies within a quarter voxel outside a root, i.e. one
at least about a quarter inside it: a root thinner than a voxel (the fine
laterals, 0.02 cm at h = 0.05 cm) then shows as a chain of voxels instead of
isolated dots, which the simplification would delete as islands. N = -h
lets the simplification fill one voxel around the roots to join what is
left of such chains. The distance transform measures a one-voxel-thick root as
about one voxel thick whatever its true radius, so the aspect rule asks such
a branch for a protrusion of 5 voxels at 5 and 4 at 4: the fine laterals are
0.2-0.6 cm (4-12 voxels). K = 0 (it was +h): the kernel is then every voxel
inside a root, so the simplification cannot cut a root thinner than a voxel
where roots touch (it cut the primary root of a maize plant below the stem);
the handles it leaves are broken on the skeleton, where crossings pass over
(chosen on Benchmarks/identity.py's seeds 1-2: recall 0.842 -> 0.878, nodal
recall 0.764 -> 0.832, level agreement 0.683 -> 0.735). docs/accuracy.md "Synthetic
roots and the accuracy protocol" has the tables of each choice.
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import root_matching  # noqa: E402

# Trait name -> how to read it from an analysis or truth folder.
TRAITS = [
    ("nodal root count", "levels", "nodal", "count"),
    ("nodal total length", "levels", "nodal", "total_length"),
    ("nodal average length", "levels", "nodal", "average_length"),
    ("nodal emergence angle", "levels", "nodal", "average_emergence_angle"),
    ("nodal tip angle", "levels", "nodal", "average_tip_angle"),
    ("lateral root count", "levels", "laterals", "count"),
    ("lateral total length", "levels", "laterals", "total_length"),
    ("first-order lateral count", "levels", "lateral 1", "count"),
    ("first-order lateral emergence angle", "levels", "lateral 1", "average_emergence_angle"),
    ("first-order lateral midpoint angle", "levels", "lateral 1", "average_midpoint_angle"),
    ("first-order lateral tip angle", "levels", "lateral 1", "average_tip_angle"),
    ("total root count", "system", None, "root_count"),
    ("total length", "system", None, "total_length"),
    ("stem length", "system", None, "stem_length"),
    ("depth", "system", None, "depth"),
    ("width", "system", None, "width"),
    ("convex hull volume", "system", None, "convex_hull_volume"),
]

# The thesis' figures to beat (mean relative error, %, up to e = 0.04 cm).
THESIS = {
    "nodal root count": 8.3,
    "total root count": 21.5,
    "total length": 25.0,
    "first-order lateral emergence angle": 3.4,
    "first-order lateral midpoint angle": 4.1,
    "first-order lateral tip angle": 5.4,
}

CONFIGS = {
    # The protocol: 5-6 whorls, 31-69 nodal roots, laterals and fine laterals.
    "full": ["--voxel-size", "0.05"],
    # The protocol at half the voxel size (8x the voxels): fine laterals 0.8 voxel wide.
    "fine": ["--voxel-size", "0.025"],
    # CI: one whorl of 6 nodal roots, 3-4 cm long, with first-order laterals.
    "small": ["--voxel-size", "0.05", "--whorls", "1", "--nodal", "6", "--max-level", "2",
              "--nodal-length", "3,4"],
}


def read_csv(path):
    return root_matching.read_trait_csv(path)


def number(cell):
    """A table cell as a number; an empty cell (no value) as NaN."""
    return float(cell) if cell != "" else math.nan


def trait_values(folder):
    levels = {row["group"]: row for row in read_csv(os.path.join(folder, "traits.csv"))}
    system = read_csv(os.path.join(folder, "system.csv"))[0]
    values = {}
    for name, table, group, column in TRAITS:
        if table == "levels":
            row = levels.get(group)
            values[name] = number(row[column]) if row else (0.0 if column == "count" else math.nan)
        else:
            values[name] = number(system[column])
    return values


def run(cmd):
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        raise RuntimeError(" ".join(cmd) + " failed:\n" + result.stderr)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--out", default="accuracy")
    parser.add_argument("--systems", type=int, default=5, help="root systems (seeds 1..n)")
    parser.add_argument("--noise", default="0,0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08")
    parser.add_argument("--config", choices=sorted(CONFIGS), default="full")
    parser.add_argument("--keep", action="store_true", help="keep the images and analyses")
    parser.add_argument("--extra", default="", help="more options for 'toporoot analyze'")
    parser.add_argument("--S", type=float, help="shape threshold (default: minus a quarter of the voxel size)")
    parser.add_argument("--N", type=float, help="neighbourhood threshold (default: minus the voxel size)")
    parser.add_argument("--K", type=float, help="kernel threshold (default: 0)")
    parser.add_argument("--min-aspect", type=float, default=4.0,
                        help="skeleton: prune end branches shorter than this many times their radius (default 4)")
    args = parser.parse_args()
    noise_levels = [float(e) for e in args.noise.split(",")]
    os.makedirs(args.out, exist_ok=True)
    voxel = float(CONFIGS[args.config][1])
    thresholds = ["--S", repr(-voxel / 4 if args.S is None else args.S), "--N", repr(-voxel if args.N is None else args.N),
                  "--K", repr(0.0 if args.K is None else args.K)]
    errors = {}  # (noise, trait) -> [relative errors]
    runs = []
    identity = []  # one row of per-root figures per analysis
    for seed in range(1, args.systems + 1):
        for e in noise_levels:
            case = os.path.join(args.out, f"seed{seed}-e{e:g}")
            started = time.time()
            # The thesis compares with the simulated architecture's own levels.
            run([args.toporoot, "phantom", "--out", case, "--seed", str(seed), "--noise", repr(e),
                 "--format", "csv", "--no-progress", "--generated-levels"] + CONFIGS[args.config])
            analysis = os.path.join(case, "analysis")
            run([args.toporoot, "analyze", os.path.join(case, "image.vti"), "--out", analysis, "--unit", "cm",
                 "--format", "csv", "--no-progress", "--min-aspect", repr(args.min_aspect)]
                + thresholds + args.extra.split())
            truth = trait_values(os.path.join(case, "truth"))
            ours = trait_values(analysis)
            matched = root_matching.match_folders(os.path.join(case, "truth"), analysis, voxel)
            identity.append({"seed": seed, "noise": e, **{k: matched[k] for k in root_matching.SUMMARY}})
            summary = json.load(open(os.path.join(analysis, "summary.json")))
            for name, *_ in TRAITS:
                t, o = truth[name], ours[name]
                if t and math.isfinite(t) and math.isfinite(o):
                    errors.setdefault((e, name), []).append(abs(o - t) / abs(t))
            runs.append({"seed": seed, "noise": e, "seconds": round(time.time() - started, 2),
                         "analyze_seconds": round(summary["seconds"], 2),
                         "truth_roots": truth["total root count"], "roots": ours["total root count"],
                         "truth_nodal": truth["nodal root count"], "nodal": ours["nodal root count"]})
            print(f"seed {seed} e {e:g}: nodal {ours['nodal root count']:g}/{truth['nodal root count']:g}, "
                  f"roots {ours['total root count']:g}/{truth['total root count']:g}, "
                  f"length {ours['total length']:.1f}/{truth['total length']:.1f}, "
                  f"recall {matched['recall']:.3f}, precision {matched['precision']:.3f}, "
                  f"nodal {matched['nodal_recall']:.3f}/{matched['nodal_precision']:.3f}, "
                  f"level {matched['level_agreement']:.3f}, {summary['seconds']:.1f} s", flush=True)
            if not args.keep:
                for root, dirs, files in os.walk(case, topdown=False):
                    for f in files:
                        if f.endswith((".vti", ".vtp", ".rsml")):
                            os.remove(os.path.join(root, f))

    rows = []
    for name, *_ in TRAITS:
        for e in noise_levels:
            v = errors.get((e, name), [])
            if v:
                rows.append({"trait": name, "noise": e, "mean_error_percent": 100 * statistics.mean(v),
                             "sd_percent": 100 * (statistics.stdev(v) if len(v) > 1 else 0.0), "samples": len(v)})
    with open(os.path.join(args.out, "accuracy.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(runs[0]))
        w.writeheader()
        w.writerows(runs)
    with open(os.path.join(args.out, "identity.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(identity[0]))
        w.writeheader()
        w.writerows(identity)

    # The table: mean (sd) relative error in %, one column per noise level,
    # and the mean up to e = 0.04 cm next to the thesis' figure.
    header = ["trait"] + [f"e={e:g}" for e in noise_levels] + ["mean e<=0.04", "thesis e<=0.04"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for name, *_ in TRAITS:
        cells = [name]
        upto = []
        for e in noise_levels:
            v = errors.get((e, name), [])
            if v:
                cells.append(f"{100 * statistics.mean(v):.1f} ({100 * (statistics.stdev(v) if len(v) > 1 else 0):.1f})")
                if e <= 0.04 + 1e-9:
                    upto.extend(v)
            else:
                cells.append("-")
        cells.append(f"{100 * statistics.mean(upto):.1f}" if upto else "-")
        cells.append(f"{THESIS[name]:.1f}" if name in THESIS else "")
        lines.append("| " + " | ".join(cells) + " |")
    table = "\n".join(lines)
    # Per root: the mean over the systems at each noise level.
    shown = ["recall", "precision", "f1", "nodal_recall", "nodal_precision", "level_agreement",
             "matched_length_error", "matched_emergence_angle_error", "matched_tip_angle_error"]
    lines = ["| per root | " + " | ".join(f"e={e:g}" for e in noise_levels) + " |",
             "|" + "---|" * (len(noise_levels) + 1)]
    for key in shown:
        cells = [key]
        for e in noise_levels:
            m = root_matching.mean_of([r for r in identity if r["noise"] == e], key)
            cells.append("-" if math.isnan(m) else f"{m:.3f}")
        lines.append("| " + " | ".join(cells) + " |")
    per_root = "\n".join(lines)
    with open(os.path.join(args.out, "accuracy.md"), "w") as f:
        f.write(f"config {args.config}, {args.systems} systems, thresholds {' '.join(thresholds)}, "
                f"--min-aspect {args.min_aspect:g} {args.extra}".rstrip() + f"\n\n{table}\n\n{per_root}\n")
    print(table)
    print(per_root)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot", file=sys.stderr)
        return 0
    shown = ["nodal root count", "total root count", "total length", "first-order lateral emergence angle",
             "first-order lateral tip angle", "nodal average length", "lateral total length"]
    fig, ax = plt.subplots(figsize=(8, 5))
    for name in shown:
        xs = [e for e in noise_levels if errors.get((e, name))]
        means = [100 * statistics.mean(errors[(e, name)]) for e in xs]
        sds = [100 * (statistics.stdev(errors[(e, name)]) if len(errors[(e, name)]) > 1 else 0) for e in xs]
        ax.errorbar(xs, means, yerr=sds, marker="o", capsize=3, label=name)
    ax.set_xlabel("noise amplitude e (cm)")
    ax.set_ylabel("relative error (%)")
    ax.set_title(f"TopoRoot on synthetic crowns ({args.systems} systems, config {args.config})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "accuracy.png"), dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
