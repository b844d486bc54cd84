#!/usr/bin/env python3
"""Root identity on architectures unlike the thesis' protocol: per-root
matching (Benchmarks/root_matching.py) over families of phantoms.

    Benchmarks/identity.py --toporoot build/bin/toporoot --out identity/ --seeds 3-5

Families (`toporoot phantom`; centimetres):
- protocol: the thesis' crowns (--species protocol), h = 0.05;
- maize: whole maize plants at their real size (--species maize): stems of
  2.5-4 mm radius, nodal roots 4-6 times thinner, short top-whorl nodal
  roots, laterals reaching beyond their parent;
- maize-crown: the same plants excavated, every root cut 9-11 cm below the
  seed (drawn per seed);
- taproot: a dicot (--species taproot), analysed with --taproot.
The voxel size of the plants is 0.4, 0.5 or 0.3 mm by seed (seed 1, 2, 3,
then again), the noise 0, half a voxel and a voxel (uniform in [-e, e]).

Every phantom is analysed with the stated protocol parameters (S = -h/4,
N = -h, K = 0, --min-aspect 4; docs/accuracy.md), never tuned per
phantom. Parameters were chosen on seeds 1-2; docs/accuracy.md reports seeds 3-5.

Writes identity_runs.csv (one row per phantom), identity.md (per family and
overall: means of recall, precision, F1, nodal recall and precision, level
agreement, nodal and root count errors and total length error, next to the
targets) and prints the table. A phantom whose analysis fails counts with
recall 0 and errors 1.
"""
import argparse
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import root_matching  # noqa: E402

FAMILIES = {
    "protocol": {"phantom": ["--species", "protocol"], "analyze": [], "voxel": lambda seed: 0.05},
    "maize": {"phantom": ["--species", "maize"], "analyze": [], "voxel": None},
    "maize-crown": {"phantom": ["--species", "maize", "--excavation", None], "analyze": [], "voxel": None},
    "taproot": {"phantom": ["--species", "taproot"], "analyze": ["--taproot"], "voxel": None},
}
PLANT_VOXELS = [0.04, 0.05, 0.03]
# The targets ("done when"): at least, or (errors) at most.
TARGETS = {"recall": (">=", 0.85), "precision": (">=", 0.85), "nodal_recall": (">=", 0.80),
           "nodal_precision": (">=", 0.80), "level_agreement": (">=", 0.80), "nodal_count_error": ("<=", 0.10),
           "visible_nodal_count_error": ("<=", 0.10), "stem_length_error": ("<=", 0.10),
           "total_length_error": ("<=", 0.10)}
SHOWN = ["recall", "precision", "f1", "nodal_recall", "nodal_precision", "level_agreement", "nodal_count_error",
         "visible_nodal_count_error", "root_count_error", "total_length_error", "stem_length_error"]


def seeds_of(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.extend(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def protocol_thresholds(h, k_over_h):
    return ["--S", repr(-h / 4), "--N", repr(-h), "--K", repr(k_over_h * h), "--min-aspect", "4"]


def analyse_case(toporoot, family, seed, noise_voxels, out, k_over_h, extra, analyzer=None):
    spec = FAMILIES[family]
    h = spec["voxel"](seed) if spec["voxel"] else PLANT_VOXELS[(seed - 1) % len(PLANT_VOXELS)]
    e = noise_voxels * h
    case = os.path.join(out, f"{family}-seed{seed}-e{noise_voxels:g}")
    phantom_args = [a if a is not None else repr(9 + 2 * ((seed * 0.618034) % 1)) for a in spec["phantom"]]
    started = time.time()
    p = run([toporoot, "phantom", "--out", case, "--seed", str(seed), "--voxel-size", repr(h), "--noise", repr(e),
             "--format", "csv", "--no-progress"] + phantom_args)
    if p.returncode != 0:
        raise RuntimeError("phantom failed: " + p.stderr)
    analysis = os.path.join(case, "analysis")
    a = run([analyzer or toporoot, "analyze", os.path.join(case, "image.vti"), "--out", analysis, "--unit", "cm", "--format", "csv",
             "--no-progress"] + protocol_thresholds(h, k_over_h) + spec["analyze"] + extra)
    row = {"family": family, "seed": seed, "voxel": h, "noise": e, "noise_voxels": noise_voxels}
    if a.returncode != 0:
        result = root_matching.failed_result()
        row["error"] = a.stderr.strip().splitlines()[-1] if a.stderr.strip() else "failed"
    else:
        result = root_matching.match_folders(os.path.join(case, "truth"), analysis, h)
        summary = json.load(open(os.path.join(analysis, "summary.json")))
        row["seconds"] = round(summary.get("seconds", 0), 2)
        row["error"] = ""
    for key in SHOWN + ["true_roots", "found_roots", "nodal_true", "nodal_found"]:
        if key in result:
            row[key] = result[key]
    row["wall_seconds"] = round(time.time() - started, 2)
    for f in ("image.vti",):
        path = os.path.join(case, f)
        if os.path.exists(path):
            os.remove(path)
    return row


def rematch(out):
    """The figures again, from the truth and analysis folders kept in `out`."""
    rows = []
    with open(os.path.join(out, "identity_runs.csv"), newline="") as f:
        for old in csv.DictReader(f):
            case = os.path.join(out, f"{old['family']}-seed{old['seed']}-e{float(old['noise_voxels']):g}")
            row = {k: old[k] for k in ("family", "seed", "voxel", "noise", "noise_voxels", "error")}
            row["seed"] = int(row["seed"])
            if old["error"] or not os.path.exists(os.path.join(case, "analysis", "roots.csv")):
                result = root_matching.failed_result()
            else:
                result = root_matching.match_folders(os.path.join(case, "truth"), os.path.join(case, "analysis"),
                                                     float(old["voxel"]))
            for key in SHOWN + ["true_roots", "found_roots", "nodal_true", "nodal_found"]:
                if key in result:
                    row[key] = result[key]
            rows.append(row)
    with open(os.path.join(out, "identity_runs.csv"), "w", newline="") as f:
        keys = []
        for r in rows:
            keys.extend(k for k in r if k not in keys)
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    return rows


def table(rows, families):
    header = ["family", "phantoms"] + SHOWN
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    groups = [(f, [r for r in rows if r["family"] == f]) for f in families] + [("all", rows)]
    for name, group in groups:
        if not group:
            continue
        cells = [name, str(len(group))]
        for key in SHOWN:
            m = root_matching.mean_of(group, key)
            cells.append("-" if math.isnan(m) else f"{m:.3f}")
        lines.append("| " + " | ".join(cells) + " |")
    target = ["target", ""] + [("%s %.2f" % TARGETS[k]) if k in TARGETS else "" for k in SHOWN]
    lines.append("| " + " | ".join(target) + " |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--out", default="identity")
    parser.add_argument("--seeds", default="3-5", help="e.g. 1-2 (where parameters were chosen) or 3-5 (held out)")
    parser.add_argument("--families", default=",".join(FAMILIES))
    parser.add_argument("--noise", default="0,0.5,1", help="noise amplitudes in voxels")
    parser.add_argument("--K", type=float, default=0.0, help="kernel threshold in voxels (default 0)")
    parser.add_argument("--extra", default="", help="more options for 'toporoot analyze'")
    parser.add_argument("--keep", action="store_true", help="keep the truth and analyses")
    parser.add_argument("--rematch", action="store_true",
                        help="no analyses: match again the truth and analyses kept (--keep) in --out")
    parser.add_argument("--analyzer", help="another toporoot to run 'analyze' with (an earlier build, say); "
                        "the phantoms still come from --toporoot")
    args = parser.parse_args()
    families = args.families.split(",")
    for f in families:
        if f not in FAMILIES:
            sys.exit(f"unknown family {f}; known: {', '.join(FAMILIES)}")
    os.makedirs(args.out, exist_ok=True)
    if args.rematch:
        rows = rematch(args.out)
        families = [f for f in families if any(r["family"] == f for r in rows)]
        text = table(rows, families)
        with open(os.path.join(args.out, "identity.md"), "w") as f:
            f.write(f"seeds {args.seeds}, noise {args.noise} voxels (matched again from the kept analyses)\n\n{text}\n")
        print(text)
        return 0
    rows = []
    for family in families:
        for seed in seeds_of(args.seeds):
            for nv in [float(x) for x in args.noise.split(",")]:
                row = analyse_case(args.toporoot, family, seed, nv, args.out, args.K, args.extra.split(), args.analyzer)
                rows.append(row)
                print(f"{family} seed {seed} noise {nv:g} voxel: recall {row['recall']:.3f} precision "
                      f"{row['precision']:.3f} nodal {row['nodal_recall']:.3f}/{row['nodal_precision']:.3f} "
                      f"level {row['level_agreement']:.3f} nodal count {row['nodal_count_error']:.3f}"
                      + (f"  FAILED: {row['error']}" if row.get("error") else ""), flush=True)
                if not args.keep:
                    shutil.rmtree(os.path.join(args.out, f"{family}-seed{seed}-e{nv:g}"), ignore_errors=True)
    keys = []
    for r in rows:
        keys.extend(k for k in r if k not in keys)
    with open(os.path.join(args.out, "identity_runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    text = table(rows, families)
    with open(os.path.join(args.out, "identity.md"), "w") as f:
        f.write(f"seeds {args.seeds}, noise {args.noise} voxels, S = -h/4, N = -h, K = {args.K:g} h, "
                f"--min-aspect 4 {args.extra}".rstrip() + f"\n\n{text}\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
