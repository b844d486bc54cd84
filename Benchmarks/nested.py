#!/usr/bin/env python3
"""Nested shape simplification (thesis ch. 4, Table 4.1) on level-set sequences
of the real volumes and of the CT root crown, and on a synthetic root that
thickens over time: per strategy, total Betti numbers before and after,
geometric cost, search seconds, and how far independent per-shape
simplification is from nested.

    PYTHONPATH=build/lib/python3/dist-packages python3 Benchmarks/nested.py \
        --data ../shared/data --out Benchmarks/results/nested.md

Columns: "alone violations" is the number of voxels of a shape outside the next
shape when each level is simplified alone by vtkTopologicalSimplification (one
brightest voxel as kernel, the whole grid as neighbourhood, the same cost):
what nesting-unaware simplification breaks. "conflicts" are those of the
initial labelling L(∅, ∅) on the nesting-aware candidates. Search seconds
exclude the candidates (common to all strategies), as in Table 4.1; the
candidate seconds are given once per sequence. The second beam row compares
the two readings of the thesis' rule for the conflict to split on (beam B=1).
"""
import argparse
import os
import sys
import time

import numpy
from vtkmodules.util import numpy_support

import toporoot
from vtkmodules.vtkCommonDataModel import vtkImageData

# (label, strategy, beam width, conflict choice)
STRATEGIES = [("beam B=1", 0, 1, 0), ("beam B=1, smallest-difference split", 0, 1, 1),
              ("beam B=4", 0, 4, 0), ("propagation", 1, 1, 0), ("optimal", 2, 1, 0)]


def read(path):
    r = toporoot.vtkImageStackReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def as_array(image, name=None):
    nx, ny, nz = image.GetDimensions()
    a = image.GetPointData().GetArray(name) if name else image.GetPointData().GetScalars()
    return numpy_support.vtk_to_numpy(a).reshape(nz, ny, nx).transpose(2, 1, 0)


def field(data, name, c=0):
    return data.GetFieldData().GetArray(name).GetComponent(0, c)


def betti_total(table, suffix):
    return int(sum(table.GetValueByName(table.GetNumberOfRows() - 1, "b%d_%s" % (k, suffix)).ToDouble()
                   for k in range(3)))


def alone_violations(image, levels, time_limit, extra):
    """Voxels of shape i outside shape i+1 when each level is simplified alone,
    with the sequence's kernel and neighbourhood (by default one brightest
    voxel and the whole grid)."""
    values = as_array(image)
    kernel = numpy.zeros(values.shape, numpy.uint8)
    kernel[numpy.unravel_index(numpy.argmax(values), values.shape)] = 1
    if extra.get("UseKernelThreshold"):
        kernel = (values >= extra["KernelThreshold"]).astype(numpy.uint8)
    everything = numpy.ones(values.shape, numpy.uint8)
    if extra.get("UseNeighbourhoodThreshold"):
        everything = (values >= extra["NeighbourhoodThreshold"]).astype(numpy.uint8)
    work = vtkImageData()
    work.DeepCopy(image)
    for name, mask in (("kernel", kernel), ("all", everything)):
        a = numpy_support.numpy_to_vtk(numpy.ascontiguousarray(mask.transpose(2, 1, 0)).ravel(), deep=True)
        a.SetName(name)
        work.GetPointData().AddArray(a)
    shapes = []
    for level in sorted(levels, reverse=True):
        s = toporoot.vtkTopologicalSimplification()
        s.SetInputData(work)
        s.SetShapeThreshold(level)
        s.SetCandidateMethod(1)
        s.SetKernelArrayName("kernel")
        s.SetNeighbourhoodArrayName("all")
        s.SetTimeLimit(time_limit)
        s.Update()
        shapes.append(as_array(s.GetOutput(), "Label").astype(bool))
    return sum(int((shapes[i] & ~shapes[i + 1]).sum()) for i in range(len(shapes) - 1))


def run(image, levels, strategy, width, choice, time_limit, extra):
    f = toporoot.vtkNestedTopologicalSimplification()
    f.SetInputData(image)
    f.SetNumberOfLevels(len(levels))
    for i, level in enumerate(levels):
        f.SetLevel(i, level)
    f.SetStrategy(strategy)
    f.SetBeamWidth(width)
    f.SetConflictChoice(choice)
    f.SetTimeLimit(time_limit)
    for key, value in extra.items():
        getattr(f, "Set" + key)(value)
    start = time.perf_counter()
    f.Update()
    seconds = time.perf_counter() - start
    out = f.GetOutput(0)
    if out.GetPointData().GetArray("NestingIndex") is None:
        raise RuntimeError("the nested filter failed")
    return f, seconds


def phantom_series(steps):
    """A synthetic root system (one whorl of 6 nodal roots 3-4 cm long, with
    laterals; 0.05 cm voxels) as a signed distance with noise of amplitude
    0.06 cm; shape t = {D >= -(steps - t + 1) * h / 2}: the roots thicken by
    half a voxel per time step, the noise making every shape porous."""
    p = toporoot.vtkRootPhantomSource()
    p.SetWhorls(1)
    p.SetNodalRoots(6)
    p.SetMaximumLevel(2)
    p.SetNodalLengthRange(3, 4)
    p.SetNoise(0.06)
    p.Update()
    image = vtkImageData()
    image.DeepCopy(p.GetOutput(0))
    h = image.GetSpacing()[0]
    return image, [-(steps - t + 1) * h / 2 for t in range(1, steps + 1)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "data"))
    ap.add_argument("--out", help="write the table as Markdown here")
    ap.add_argument("--time-limit", type=float, default=300, help="seconds per search")
    ap.add_argument("--only", help="run the sequences whose name contains this")
    args = ap.parse_args()

    sequences = []
    head = os.path.join(args.data, "volumes", "HeadMRVolume.mhd")
    headsq = os.path.join(args.data, "volumes", "headsq", "quarter.nhdr")
    crown = os.path.join(args.data, "ct-maize-root-crown")
    if os.path.exists(head):
        image = read(head)
        for levels in ((50, 90, 130), (40, 60, 80, 100, 120), (40, 55, 70, 85, 100, 115, 130)):
            sequences.append(("HeadMRVolume %d levels" % len(levels), image, levels, {}))
    if os.path.exists(headsq):
        image = read(headsq)
        for levels in ((800, 1200, 1600), (700, 1000, 1300, 1600, 1900), (600, 850, 1100, 1350, 1600, 1850, 2100)):
            sequences.append(("headsq %d levels" % len(levels), image, levels, {}))
    if os.path.exists(crown):
        sequences.append(("CT root crown 4 levels", read(crown), (13, 15, 17, 19),
                          dict(UseKernelThreshold=True, KernelThreshold=19,
                               UseNeighbourhoodThreshold=True, NeighbourhoodThreshold=11)))
    if not args.only or args.only in "synthetic root":
        image, levels = phantom_series(4)
        sequences.append(("synthetic root, 4 time steps", image, levels, {}))
    if not os.path.exists(head):
        print("note: %s not found; only the synthetic sequence runs" % args.data, file=sys.stderr)

    lines = ["| sequence | voxels | Betti before | alone violations | conflicts | candidates s |"
             " strategy | Betti after | geometric cost | vs optimal | search s | states |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, image, levels, extra in sequences:
        if args.only and args.only not in name:
            continue
        dims = image.GetDimensions()
        violations = alone_violations(image, levels, 60, extra)
        results = []
        for label, strategy, width, choice in STRATEGIES:
            if strategy == 2 and "CT" in name:
                continue  # 4 levels of the crown: thousands of conflicts, beyond exhaustive search
            f, seconds = run(image, levels, strategy, width, choice, args.time_limit, extra)
            out, table = f.GetOutput(0), f.GetOutputDataObject(1)
            results.append((label, betti_total(table, "before"), betti_total(table, "after"),
                            field(out, "GeometricCost"), field(out, "SecondsSearch"),
                            field(out, "SecondsCandidates"), int(field(out, "InitialConflicts")),
                            int(field(out, "StatesExpanded")), int(field(out, "TimeLimitReached")), seconds))
            print(name, results[-1], flush=True)
        optimal = [r for r in results if r[0] == "optimal" and not r[8]]
        for k, (label, before, after, cost, search, candidates, conflicts, states, limited, _) in enumerate(results):
            ratio = "-"
            if optimal and after != optimal[0][2]:
                ratio = "Betti %+d" % (after - optimal[0][2])
            elif optimal and optimal[0][3] > 0:
                ratio = "%.3f" % (cost / optimal[0][3])
            lines.append("| %s | %s | %d | %d | %d | %.1f | %s%s | %d | %.0f | %s | %.2f | %d |" % (
                name if k == 0 else "", "x".join(map(str, dims)) if k == 0 else "", before, violations,
                conflicts, candidates, label, " (time limit)" if limited else "", after, cost, ratio,
                search, states))
    text = "\n".join(lines)
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
