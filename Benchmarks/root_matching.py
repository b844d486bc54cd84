#!/usr/bin/env python3
"""Per-root accuracy: found roots matched one to one to true roots by tip.

    Benchmarks/root_matching.py TRUTH_DIR FOUND_DIR --voxel-size h [--unit-mm 10]

reads roots.csv of both folders (the columns `toporoot analyze` and `toporoot
phantom` write) and prints recall, precision, F1, nodal recall and precision,
level agreement and the per-root errors of matched roots, per level and over
all roots, as JSON. Benchmarks/accuracy.py calls `match_folders` on every
phantom; the definitions are those of ../shared/notes/accuracy-matching.md:

- Levels: 0 stem (never matched), 1 nodal (or the primary root in taproot
  mode), k + 1 a root branching from a level-k root, on both sides as the
  files give them (the phantom's truth already labels a root whose base is in
  the stem region nodal).
- Roots that no method could see do not count against recall ("neutral"): a
  nodal root whose tip stays within max(2.5 mm, 6 h) of the stem's surface,
  and a lateral (level >= 2) shorter than max(1.5 mm, 4 h). The stem is the
  truth's level-0 rows, each taken as the segment from its base to its tip
  with its mean radius (our phantoms' stems are straight). A found root
  matched to a neutral root counts as neither found nor false.
- Matching: a found and a true root match when their tips are within the
  tolerance (5 h by default: 2 mm at 0.4 mm voxels); pairs are taken closest
  first, one to one (ties by the order of the files).
- recall = matched true / counted true; precision = matched found / (found -
  neutral matches); nodal recall / precision the same for pairs nodal on both
  sides; level agreement = share of matched pairs (neutral ones excluded) with
  the same level; count errors |found - true| / true for nodal roots and all
  roots; total length error over all roots; and the count errors over the
  roots that count (visible_*: neutral true roots and the found roots
  matched to them left out).
- A failed analysis counts as recall 0 and error 1 (`failed_result`).
"""
import argparse
import csv
import json
import math
import os
import statistics
import sys


# Trait columns whose CSV names carry a unit ("length_cm", "volume_mm3",
# "tip_angle_deg"; Apps/toporoot/TraitColumns.h): the benchmarks compare
# tables in one unit, and read them by the trait's own name.
_UNIT_BASES = ("length", "radius", "diameter", "depth", "width", "volume", "surface_area",
               "base_x", "base_y", "base_z", "tip_x", "tip_y", "tip_z")


def trait_name(column):
    """A trait table's column name without its unit: total_length_cm -> total_length."""
    if column.endswith("_angle_deg"):
        return column[:-len("_deg")]
    head, _, unit = column.rpartition("_")
    if head and unit.isalnum() and any(head == b or head.endswith("_" + b) for b in _UNIT_BASES):
        return head
    return column


def read_trait_csv(path):
    """Rows of a trait table (traits.csv, roots.csv, system.csv) as dicts by trait name."""
    with open(path, newline="") as f:
        return [{trait_name(k): v for k, v in r.items()} for r in csv.DictReader(f)]


def read_roots(folder):
    """Rows of roots.csv as dicts of floats (ids and levels as ints; a stem's empty parent -1)."""
    rows = []
    for r in read_trait_csv(os.path.join(folder, "roots.csv")):
        row = {k: float(v) for k, v in r.items() if v not in ("", None) and k != "level_name"}
        row.setdefault("parent_id", -1)
        for k in ("root_id", "parent_id", "level"):
            row[k] = int(row[k])
        row["tip"] = (row["tip_x"], row["tip_y"], row["tip_z"])
        row["base"] = (row["base_x"], row["base_y"], row["base_z"])
        rows.append(row)
    return rows


def _segment_distance(p, a, b):
    ab = [b[i] - a[i] for i in range(3)]
    ap = [p[i] - a[i] for i in range(3)]
    denominator = sum(c * c for c in ab)
    t = 0.0 if denominator == 0 else max(0.0, min(1.0, sum(ap[i] * ab[i] for i in range(3)) / denominator))
    return math.dist(p, [a[i] + t * ab[i] for i in range(3)])


def distance_to_stem_surface(point, stems):
    """Distance from `point` to the nearest stem's surface (negative inside)."""
    if not stems:
        return math.inf
    return min(_segment_distance(point, s["base"], s["tip"]) - s["radius"] for s in stems)


def neutral_truth(truth, voxel, unit_mm):
    """Per true root (level >= 1): whether no method could see it."""
    mm = 1.0 / unit_mm  # one millimetre in world units
    near_stem = max(2.5 * mm, 6 * voxel)
    short_lateral = max(1.5 * mm, 4 * voxel)
    stems = [r for r in truth if r["level"] == 0]
    flags = {}
    for r in truth:
        if r["level"] == 1:
            flags[r["root_id"]] = bool(stems) and distance_to_stem_surface(r["tip"], stems) < near_stem
        elif r["level"] >= 2:
            flags[r["root_id"]] = r["length"] < short_lateral
    return flags


def match_tips(truth, found, tolerance):
    """One-to-one pairs (truth index, found index, distance), closest first."""
    candidates = []
    for i, t in enumerate(truth):
        for j, f in enumerate(found):
            d = math.dist(t["tip"], f["tip"])
            if d <= tolerance:
                candidates.append((d, i, j))
    candidates.sort()
    used_t, used_f, pairs = set(), set(), []
    for d, i, j in candidates:
        if i in used_t or j in used_f:
            continue
        used_t.add(i)
        used_f.add(j)
        pairs.append((i, j, d))
    return pairs


def _ratio(a, b):
    return a / b if b else math.nan


def _f1(recall, precision):
    if not (recall + precision > 0) or math.isnan(recall) or math.isnan(precision):
        return math.nan if math.isnan(recall) or math.isnan(precision) else 0.0
    return 2 * recall * precision / (recall + precision)


def match_roots(truth, found, voxel, unit_mm=10.0, tolerance=None):
    """The per-root figures of one phantom (see the module's docstring)."""
    tolerance = 5 * voxel if tolerance is None else tolerance
    neutral = neutral_truth(truth, voxel, unit_mm)
    t_roots = [r for r in truth if r["level"] >= 1]
    f_roots = [r for r in found if r["level"] >= 1]
    pairs = match_tips(t_roots, f_roots, tolerance)
    counted_pairs = [(i, j, d) for i, j, d in pairs if not neutral[t_roots[i]["root_id"]]]
    neutral_found = len(pairs) - len(counted_pairs)
    counted_true = [r for r in t_roots if not neutral[r["root_id"]]]
    result = {"tolerance": tolerance, "true_roots": len(counted_true), "neutral_true_roots": len(t_roots) - len(counted_true),
              "found_roots": len(f_roots), "neutral_found_roots": neutral_found, "matched": len(counted_pairs)}
    result["recall"] = _ratio(len(counted_pairs), len(counted_true))
    result["precision"] = _ratio(len(counted_pairs), len(f_roots) - neutral_found)
    result["f1"] = _f1(result["recall"], result["precision"])
    # Nodal: a pair nodal on both sides.
    nodal_pairs = [p for p in counted_pairs if t_roots[p[0]]["level"] == 1 and f_roots[p[1]]["level"] == 1]
    nodal_true = sum(1 for r in counted_true if r["level"] == 1)
    neutral_nodal_found = sum(1 for i, j, d in pairs if neutral[t_roots[i]["root_id"]] and f_roots[j]["level"] == 1)
    nodal_found = sum(1 for r in f_roots if r["level"] == 1) - neutral_nodal_found
    result["nodal_true"], result["nodal_found"], result["nodal_matched"] = nodal_true, nodal_found, len(nodal_pairs)
    result["nodal_recall"] = _ratio(len(nodal_pairs), nodal_true)
    result["nodal_precision"] = _ratio(len(nodal_pairs), nodal_found)
    result["nodal_f1"] = _f1(result["nodal_recall"], result["nodal_precision"])
    result["level_agreement"] = _ratio(
        sum(1 for i, j, d in counted_pairs if t_roots[i]["level"] == f_roots[j]["level"]), len(counted_pairs))
    # Counts and lengths over all roots, as the count tables do (nothing neutral).
    all_nodal_true = sum(1 for r in t_roots if r["level"] == 1)
    all_nodal_found = sum(1 for r in f_roots if r["level"] == 1)
    result["nodal_count_error"] = _ratio(abs(all_nodal_found - all_nodal_true), all_nodal_true)
    result["root_count_error"] = _ratio(abs(len(f_roots) - len(t_roots)), len(t_roots))
    # The same over the roots that count (true roots a method can see; found
    # roots less those matched to roots it cannot).
    result["visible_nodal_count_error"] = _ratio(abs(nodal_found - nodal_true), nodal_true)
    result["visible_root_count_error"] = _ratio(abs(len(f_roots) - neutral_found - len(counted_true)),
                                                len(counted_true))
    true_length = sum(r["length"] for r in t_roots)
    result["total_length_error"] = _ratio(abs(sum(r["length"] for r in f_roots) - true_length), true_length)
    true_stem = sum(r["length"] for r in truth if r["level"] == 0)
    result["stem_length_error"] = _ratio(abs(sum(r["length"] for r in found if r["level"] == 0) - true_stem),
                                         true_stem) if true_stem > 0 else math.nan
    # Per-root errors of matched pairs.
    length_errors = [abs(f_roots[j]["length"] - t_roots[i]["length"]) / t_roots[i]["length"]
                     for i, j, d in counted_pairs if t_roots[i]["length"] > 0]
    result["matched_length_error"] = statistics.median(length_errors) if length_errors else math.nan
    for angle in ("emergence_angle", "tip_angle"):
        errors = [abs(f_roots[j][angle] - t_roots[i][angle]) for i, j, d in counted_pairs]
        result["matched_" + angle + "_error"] = statistics.median(errors) if errors else math.nan
    # Per level (of the truth for recall, of ours for precision).
    levels = {}
    for level in sorted({r["level"] for r in counted_true} | {r["level"] for r in f_roots}):
        t_level = sum(1 for r in counted_true if r["level"] == level)
        f_level = sum(1 for r in f_roots if r["level"] == level) - sum(
            1 for i, j, d in pairs if neutral[t_roots[i]["root_id"]] and f_roots[j]["level"] == level)
        same = sum(1 for i, j, d in counted_pairs if t_roots[i]["level"] == level and f_roots[j]["level"] == level)
        matched_t = [(i, j) for i, j, d in counted_pairs if t_roots[i]["level"] == level]
        levels[level] = {
            "true": t_level, "found": f_level, "recall": _ratio(len(matched_t), t_level),
            "precision": _ratio(sum(1 for i, j, d in counted_pairs if f_roots[j]["level"] == level), f_level),
            "same_level_recall": _ratio(same, t_level), "same_level_precision": _ratio(same, f_level),
            "level_agreement": _ratio(sum(1 for i, j in matched_t if f_roots[j]["level"] == level), len(matched_t)),
            "matched_length_error": statistics.median(
                [abs(f_roots[j]["length"] - t_roots[i]["length"]) / t_roots[i]["length"] for i, j in matched_t])
            if matched_t else math.nan}
        levels[level]["f1"] = _f1(levels[level]["recall"], levels[level]["precision"])
    result["levels"] = levels
    return result


def failed_result():
    """A phantom whose analysis failed: recall 0 and error 1, never skipped."""
    return {"recall": 0.0, "precision": 0.0, "f1": 0.0, "nodal_recall": 0.0, "nodal_precision": 0.0,
            "nodal_f1": 0.0, "level_agreement": 0.0, "nodal_count_error": 1.0, "visible_nodal_count_error": 1.0,
            "root_count_error": 1.0, "visible_root_count_error": 1.0, "total_length_error": 1.0,
            "stem_length_error": 1.0, "failed": True,
            "levels": {}}


def match_folders(truth_dir, found_dir, voxel, unit_mm=10.0, tolerance=None):
    return match_roots(read_roots(truth_dir), read_roots(found_dir), voxel, unit_mm, tolerance)


# The figures averaged over phantoms, in the order the tables show them.
SUMMARY = ["recall", "precision", "f1", "nodal_recall", "nodal_precision", "level_agreement", "nodal_count_error",
           "visible_nodal_count_error", "root_count_error", "total_length_error", "stem_length_error",
           "matched_length_error",
           "matched_emergence_angle_error", "matched_tip_angle_error"]


def mean_of(results, key):
    values = [r[key] for r in results if key in r and not math.isnan(r[key])]
    return statistics.mean(values) if values else math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("truth")
    parser.add_argument("found")
    parser.add_argument("--voxel-size", type=float, required=True)
    parser.add_argument("--unit-mm", type=float, default=10.0, help="millimetres per world unit (10 for cm)")
    parser.add_argument("--tolerance", type=float, help="tip tolerance in world units (default 5 voxels)")
    args = parser.parse_args()
    print(json.dumps(match_folders(args.truth, args.found, args.voxel_size, args.unit_mm, args.tolerance), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
