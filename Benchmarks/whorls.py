#!/usr/bin/env python3
"""Whorls and the soil plane against phantoms that know theirs.

Protocol crowns (toporoot phantom: 5-6 whorls 0.6 cm apart on a 2 cm stem,
31-69 nodal roots 3-4 cm long, first-order laterals), voxel 0.05 cm, noise
0 and one voxel (0.05 cm). Seeds 11-12 chose the parameters (the kernel's
0.1 stem radii, the valley ratio 0.6); seeds 21-26 are held out and
reported. Per crown: whorls found against true, each true whorl matched to
ours in order of height when the counts agree (else to the nearest),
height error (of the centroids along the stem, z), and the share of true
whorls whose nodal root count is exact. With --soil-level 2.8 (between the
whorls at 2.5 and 3.1 cm): the soil plane's height and tilt
error, and above/below agreement of the nodal roots matched by tip.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Benchmarks/whorls.py [--cli build/bin/toporoot]
        [--out DIR] [--seeds 21,22] [--clustering modes|mixture]
"""
import argparse, csv, math, os, subprocess, sys, tempfile

TUNING = [11, 12]
HELD_OUT = [21, 22, 23, 24, 25, 26]
VOXEL = 0.05


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def value(row, prefix):
    for key, cell in row.items():
        if key == prefix or key.startswith(prefix + "_"):
            return float(cell) if cell != "" else math.nan
    raise KeyError(prefix)


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def nodal_matches(found_dir, truth_dir):
    """Our nodal roots, the true ones, and each of ours with the true root whose tip is nearest."""
    mine = [r for r in rows(os.path.join(found_dir, "roots.csv")) if r["level"] == "1"]
    true = [r for r in rows(os.path.join(truth_dir, "roots.csv")) if r["level"] == "1"]
    tip = lambda r: [value(r, "tip_x"), value(r, "tip_y"), value(r, "tip_z")]
    return mine, true, [(r, min(true, key=lambda q: math.dist(tip(q), tip(r)))) for r in mine]


def compare(found_dir, truth_dir):
    ours = rows(os.path.join(found_dir, "whorls.csv"))
    truth = rows(os.path.join(truth_dir, "whorls.csv"))
    z = lambda r: value(r, "centroid_z")
    pairs = []
    if len(ours) == len(truth):
        pairs = list(zip(truth, ours))
    else:
        for t in truth:
            pairs.append((t, min(ours, key=lambda o: abs(z(o) - z(t)))))
    errors = [abs(z(o) - z(t)) / VOXEL for t, o in pairs]
    exact = sum(1 for t, o in pairs if int(value(t, "nodal_roots")) == int(value(o, "nodal_roots")))
    # Nodal roots in the right whorl: ours matched to the true roots by tip,
    # our whorl mapped to the true one it was paired with.
    mapped = {int(value(o, "whorl")): int(value(t, "whorl")) for t, o in pairs} if len(ours) == len(truth) else {}
    mine, true, matches = nodal_matches(found_dir, truth_dir)
    right = sum(1 for r, m in matches if r["whorl"] != "" and mapped.get(int(r["whorl"])) == int(m["whorl"] or -1))
    # Nodal roots: true, found, and found without the roots of single-root
    # whorls (the rejection of roots that emerge from no whorl).
    single = sum(int(value(o, "nodal_roots")) for o in ours if int(value(o, "nodal_roots")) == 1)
    counts = (len(true), len(mine), len(mine) - single)
    return len(truth), len(ours), max(errors), exact / len(truth), right / max(1, len(mine)), counts


def soil(found_dir, truth_dir):
    s = rows(os.path.join(found_dir, "system.csv"))[0]
    t = rows(os.path.join(truth_dir, "system.csv"))[0]
    n = [value(s, k) for k in ("soil_nx", "soil_ny", "soil_nz")]
    tn = [value(t, k) for k in ("soil_nx", "soil_ny", "soil_nz")]
    tilt = math.degrees(math.acos(max(-1, min(1, sum(a * b for a, b in zip(n, tn))))))
    # Height error: our plane's point from the true plane, along its normal.
    p = [value(s, k) for k in ("soil_x", "soil_y", "soil_z")]
    tp = [value(t, k) for k in ("soil_x", "soil_y", "soil_z")]
    offset = abs(sum((a - b) * c for a, b, c in zip(p, tp, tn))) / VOXEL
    # Above/below of nodal roots, matched by tip.
    ours, _, matches = nodal_matches(found_dir, truth_dir)
    agree = sum(1 for r, m in matches if r["above_soil"] == m["above_soil"])
    return offset, tilt, agree / max(1, len(ours))


def original(cli, folder, out, clustering):
    """Our whorls and plane on the original tool's 591-4 skeleton (its levels
    ignored) against its own: whorls as stem-path vertex ids, the plane as a
    point and PCA axes (the first the normal)."""
    ply = os.path.join(folder, "591-4-topo-with-plane.ply")
    notes = os.path.join(folder, "591-4-topo-with-plane-annotations.txt")
    if not os.path.exists(ply):
        print(f"(no {ply}: the comparison with the original tool is skipped)")
        return
    lines = open(ply).read().split("\n")
    head = lines.index("end_header")
    count = int(next(l for l in lines if l.startswith("element vertex")).split()[2])
    names = [l.split()[2] for l in lines[:head] if l.startswith("property float32") or l.startswith("property int32")]
    zi = names.index("z")
    z = [float(l.split()[zi]) for l in lines[head + 1:head + 1 + count]]
    a = open(notes).read().split("\n")
    w0, w1 = a.index("Whorls:") + 1, a.index("Nodal roots above and below soil:")
    theirs = [sum(z[int(v)] for v in l.split()) / len(l.split()) for l in a[w0:w1] if l.strip()]
    p0 = a.index("Plane parameters:") + 1
    point = [float(x) for x in a[p0].split()]
    normal = [float(x) for x in a[p0 + 2].split()]
    run([cli, "hierarchy", ply, "--out", os.path.join(out, "591-4.vtp"), "--whorls", os.path.join(out, "591-4-whorls.csv"),
         "--system", os.path.join(out, "591-4-system.csv"), "--no-progress", *clustering])
    ours = rows(os.path.join(out, "591-4-whorls.csv"))
    s = rows(os.path.join(out, "591-4-system.csv"))[0]
    p = [value(s, k) for k in ("soil_x", "soil_y", "soil_z")]
    n = [value(s, k) for k in ("soil_nx", "soil_ny", "soil_nz")]
    off = abs(sum((x - y) * c for x, y, c in zip(p, point, normal)))
    tilt = math.degrees(math.acos(min(1, abs(sum(x * y for x, y in zip(n, normal))))))
    big = [w for w in ours if int(value(w, "nodal_roots")) >= 2]
    heights = ", ".join("%.0f" % value(w, "centroid_z") for w in big)
    print(f"\n591-4 (original TopoRoot's skeleton): its whorls {len(theirs)} at z "
          f"{', '.join(f'{v:.0f}' for v in theirs)}; ours {len(ours)} ({len(big)} of two roots or more) at z "
          f"{heights}; our soil plane {off:.1f} voxels from theirs, "
          f"{tilt:.1f} degrees apart")


def soil_sensitivity(out, data):
    """The soil line's smoothing (vtkRootWhorls SoilBandwidthFactor, 0.5 stem
    radii, chosen on seeds 11-12) against the error of the plane's height on
    every crown of this run and on 591-4, to show how much rests on it. Needs
    the `toporoot` package (PYTHONPATH=build/lib/python3/dist-packages)."""
    try:
        import toporoot
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    except ImportError:
        print("\n(no toporoot package on PYTHONPATH: the soil smoothing sweep is skipped)")
        return

    def load(path):
        r = vtkXMLPolyDataReader()
        r.SetFileName(path)
        r.Update()
        return r.GetOutput()

    def offset(h, factor, point, normal):
        w = toporoot.vtkRootWhorls()
        w.SetInputData(h)
        w.SetSoilBandwidthFactor(factor)
        w.Update()
        a = w.GetOutput().GetFieldData().GetArray("SoilPlane")
        return abs(sum((a.GetValue(i) - point[i]) * normal[i] for i in range(3)))

    factors = (0.5, 0.35, 0.25, 0.15)
    print("\n| soil smoothing (stem radii) | tuning crowns: worst / mean height error (voxels) | held out: worst / mean | 591-4 (voxels) |")
    print("|---|---|---|---|")
    notes = os.path.join(data, "toporoot-output", "591-4-topo-with-plane-annotations.txt")
    original_plane = None
    if os.path.exists(notes) and os.path.exists(os.path.join(out, "591-4.vtp")):
        a = open(notes).read().split("\n")
        p0 = a.index("Plane parameters:") + 1
        original_plane = ([float(x) for x in a[p0].split()], [float(x) for x in a[p0 + 2].split()])
    crowns = []
    for name in sorted(os.listdir(out)):
        if name.endswith("-found"):
            t = rows(os.path.join(out, name[:-len("-found")], "truth", "system.csv"))[0]
            crowns.append((int(name[1:].split("-")[0]), load(os.path.join(out, name, "hierarchy.vtp")),
                           [value(t, k) for k in ("soil_x", "soil_y", "soil_z")],
                           [value(t, k) for k in ("soil_nx", "soil_ny", "soil_nz")]))
    for f in factors:
        errors = {"tuning": [], "held out": []}
        for seed, h, point, normal in crowns:
            errors["tuning" if seed in TUNING else "held out"].append(offset(h, f, point, normal) / VOXEL)
        cells = [f"{max(e):.1f} / {sum(e) / len(e):.1f}" if e else "-" for e in errors.values()]
        real = f"{offset(load(os.path.join(out, '591-4.vtp')), f, *original_plane):.1f}" if original_plane else "-"
        print(f"| {f:g} | {cells[0]} | {cells[1]} | {real} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(os.path.dirname(__file__), "..", "build", "bin", "toporoot"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--seeds", default=None, help="comma list (default: tuning and held-out seeds)")
    ap.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data"))
    ap.add_argument("--clustering", default="modes", choices=("modes", "mixture"), help="--whorl-clustering")
    a = ap.parse_args()
    clustering = ["--whorl-clustering", a.clustering]
    seeds = [int(s) for s in a.seeds.split(",")] if a.seeds else TUNING + HELD_OUT
    out = a.out or tempfile.mkdtemp(prefix="whorls-")
    os.makedirs(out, exist_ok=True)
    print(f"Whorls clustered by {a.clustering} (--whorl-clustering {a.clustering}).\n")
    print("| seed | set | noise (voxels) | whorls true / found | worst height error (voxels) | whorls with exact nodal count | nodal roots in the right whorl | nodal roots true / found / without single-root whorls | soil height error (voxels) | soil tilt (deg) | nodal above/below agree |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    totals = {"tuning": [0, 0, 0, 0], "held out": [0, 0, 0, 0]}  # runs, exact counts, |found - true|, |rejected - true|
    for seed in seeds:
        for noise in (0.0, 0.05):
            tag = f"s{seed}-e{noise}"
            phantom, found = os.path.join(out, tag), os.path.join(out, tag + "-found")
            run([a.cli, "phantom", "--out", phantom, "--seed", str(seed), "--noise", str(noise), "--max-level", "2",
                 "--nodal-length", "3,4", "--soil-level", "2.8", "--no-progress"])
            run([a.cli, "analyze", os.path.join(phantom, "image.vti"), "--out", found, "--S", str(-VOXEL / 4),
                 "--N", str(-VOXEL), "--K", "0", "--min-aspect", "4", "--no-progress", *clustering])
            t, f, err, exact, right, (n_true, n_found, n_kept) = compare(found, os.path.join(phantom, "truth"))
            offset, tilt, agree = soil(found, os.path.join(phantom, "truth"))
            kind = "tuning" if seed in TUNING else "held out"
            print(f"| {seed} | {kind} | {noise / VOXEL:g} | {t} / {f} | {err:.1f} | {100 * exact:.0f} % | {100 * right:.0f} % | {n_true} / {n_found} / {n_kept} | {offset:.1f} | {tilt:.1f} | {100 * agree:.0f} % |",
                  flush=True)
            tot = totals[kind]
            tot[0] += 1
            tot[1] += t == f
            tot[2] += abs(n_found - n_true)
            tot[3] += abs(n_kept - n_true)
    for kind, (runs, exact_counts, err_all, err_kept) in totals.items():
        if runs:
            print(f"\n{kind}: whorl count exact in {exact_counts} of {runs}; nodal count off by {err_all / runs:.1f} "
                  f"on average, {err_kept / runs:.1f} without the roots of single-root whorls", end="")
    print()
    original(a.cli, os.path.join(a.data, "toporoot-output"), out, clustering)
    if a.clustering == "modes":
        soil_sensitivity(out, a.data)


if __name__ == "__main__":
    sys.exit(main())
