#!/usr/bin/env python3
"""Turns the JSON lines of toporoot-bench into the Markdown tables of docs/benchmarks.md.

    Benchmarks/run.sh --only simplify | python3 Benchmarks/table.py
"""
import json
import sys


def simplify_rows(rows):
    print("| data | N / S / K | mode | Betti before | Betti after | total after | geometric cost "
          "| cut / fill voxels | nodes (kernel / cut / fill) | pieces (largest) | exact / heuristic free nodes "
          "| seconds (candidates + graph + solve + Betti) | peak RSS |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        phases = " + ".join("%.2f" % r["seconds_" + p] for p in ("candidates", "graph", "solve", "betti"))
        print("| %s | %g / %g / %g (%s) | %s | %s | %s | %d | %.0f | %d / %d | %d / %d / %d | %d (%d) | %d / %d "
              "| %.2f (%s) | %.0f MiB |" % (
                  r["input"], r["N"], r["S"], r["K"], r["thresholds"], r["name"].split("/")[1],
                  r["betti_before"], r["betti_after"], r["total_after"], r["geometric_cost"],
                  r["cut_voxels"], r["fill_voxels"], r["kernel_nodes"], r["cut_nodes"], r["fill_nodes"],
                  r["pieces"], r["largest_piece"], r["free_exact"], r["free_heuristic"], r["seconds"],
                  phases, r["peak_rss_mib"]))


def main():
    rows = [json.loads(line) for line in sys.stdin if line.startswith("{")]
    simplify = [r for r in rows if r["name"].startswith("simplify/")]
    if simplify:
        simplify_rows(simplify)
    others = [r for r in rows if not r["name"].startswith("simplify/")]
    for r in others:
        print(json.dumps(r))


if __name__ == "__main__":
    main()
