#!/usr/bin/env python3
"""Side by side: the mean relative error up to e = 0.04 and up to e = 0.08 cm
of several runs of Benchmarks/accuracy.py (each its accuracy.csv), next to the
thesis' figures, as a Markdown table.

    Benchmarks/accuracy_compare.py "S = 0, aspect 5=runs/s0/accuracy.csv" \
        "S = -h/4, aspect 4=runs/stated/accuracy.csv"
"""
import csv
import statistics
import sys

TRAITS = ["nodal root count", "total root count", "total length", "lateral root count",
          "first-order lateral emergence angle", "first-order lateral midpoint angle",
          "first-order lateral tip angle"]
# The thesis (3.5.2): mean relative error up to e = 0.04 and up to e = 0.08 cm ("-": not given).
THESIS = {"nodal root count": ("8.3", "10.3"), "total root count": ("21.5", "-"), "total length": ("25.0", "-"),
          "lateral root count": ("22.2", "37.0"), "first-order lateral emergence angle": ("3.4", "3.0"),
          "first-order lateral midpoint angle": ("4.1", "4.0"), "first-order lateral tip angle": ("5.4", "5.9")}


def main():
    runs = [arg.rsplit("=", 1) for arg in sys.argv[1:]]
    if not runs or any(len(r) != 2 for r in runs):
        sys.exit(__doc__)
    means = {}
    for label, path in runs:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                means.setdefault((label, row["trait"]), []).append(
                    (float(row["noise"]), float(row["mean_error_percent"])))
    print("| trait (mean % up to e = 0.04 / 0.08) | " + " | ".join(label for label, _ in runs) + " | thesis |")
    print("|---|" + "---|" * (len(runs) + 1))
    for trait in TRAITS:
        cells = []
        for label, _ in runs:
            v = means.get((label, trait), [])
            low = [m for e, m in v if e <= 0.04 + 1e-9]
            high = [m for e, m in v if e <= 0.08 + 1e-9]
            cells.append(f"{statistics.mean(low):.1f} / {statistics.mean(high):.1f}" if low else "-")
        cells.append(" / ".join(THESIS[trait]))
        print(f"| {trait} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
