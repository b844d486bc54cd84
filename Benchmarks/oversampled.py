#!/usr/bin/env python3
"""Scans resampled finer than they were taken: do we find roots that are not
there, and does `--resolution` (the smallest detail the scan resolves) stop it?

    /usr/bin/python3 Benchmarks/oversampled.py --toporoot build/bin/toporoot \\
        --out Benchmarks/results/oversampled.md

The protocol's crowns (`toporoot phantom`, cm) are rendered at a coarse voxel h
(default 0.1 cm) with noise of half a voxel, then resampled linearly 2 and 4
times finer per axis (onto the finer grid through the same sample points, so
no information is added: what Benchmarks/scale.py does to the CT crown). Each
is analysed with the protocol's thresholds at h (S = -h/4, N = -h, K = 0,
--min-aspect 4; the intensities are still those of the h scan), by default
and with `--resolution h`. For contrast, the same crowns rendered natively at
h/2 and h/4 (a truly finer scan; noise of half their own voxel, thresholds at
their own voxel) are analysed by default.

Every analysis is matched to the phantom's truth by tip
(Benchmarks/root_matching.py) with the coarse voxel's tolerance and neutral
roots, so the rows are comparable: recall, precision, nodal count and root
count against the truth, total length error. Seeds 31-33 by default (not used
to choose any parameter).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import root_matching  # noqa: E402


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(" ".join(cmd) + " failed:\n" + p.stderr)


def resample(src, dst, factor):
    """Writes the image `src` (.vti) resampled `factor` times finer per axis
    by linear interpolation onto the grid through the same samples."""
    import numpy as np
    from scipy import ndimage
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter
    reader = vtkXMLImageDataReader()
    reader.SetFileName(src)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    volume = numpy_support.vtk_to_numpy(scalars).reshape(nz, ny, nx)
    shape = tuple(factor * (n - 1) + 1 for n in (nz, ny, nx))
    fine = ndimage.zoom(volume, [s / n for s, n in zip(shape, volume.shape)], order=1, grid_mode=False)
    assert fine.shape == shape, fine.shape
    out = vtkImageData()
    out.SetDimensions(shape[2], shape[1], shape[0])
    out.SetSpacing(*[s / factor for s in image.GetSpacing()])
    out.SetOrigin(image.GetOrigin())
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(fine, dtype=np.float32).ravel(), deep=1)
    array.SetName(scalars.GetName())
    out.GetPointData().SetScalars(array)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(dst)
    writer.SetInputData(out)
    writer.Write()


def length_error_of(found, truth):
    total = lambda d: float(root_matching.read_trait_csv(os.path.join(d, "system.csv"))[0]["total_length"])
    return total(found) / total(truth) - 1


def thresholds(h):
    return ["--S", repr(-h / 4), "--N", repr(-h), "--K", "0", "--min-aspect", "4"]


def analyse(cli, image, out, h, extra):
    run([cli, "analyze", image, "--out", out, "--no-progress", "--format", "csv"] + thresholds(h) + extra)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--voxel-size", type=float, default=0.1, help="the coarse voxel h (cm)")
    parser.add_argument("--noise", type=float, default=0.5, help="noise amplitude in coarse voxels")
    parser.add_argument("--factors", default="2,4")
    parser.add_argument("--seeds", default="31,32,33")
    parser.add_argument("--out", help="markdown table to write")
    args = parser.parse_args()
    cli = os.path.abspath(args.toporoot)
    h = args.voxel_size
    factors = [int(f) for f in args.factors.split(",")]
    work = tempfile.mkdtemp(prefix="toporoot-oversampled-")
    rows = []
    try:
        for seed in [int(s) for s in args.seeds.split(",")]:
            def phantom(voxel):
                d = os.path.join(work, "p%d-%g" % (seed, voxel))
                run([cli, "phantom", "--out", d, "--seed", str(seed), "--voxel-size", repr(voxel),
                     "--noise", repr(args.noise * voxel), "--no-progress", "--format", "csv"])
                return d
            coarse = phantom(h)
            truth = os.path.join(coarse, "truth")
            cases = [("scan at h", os.path.join(coarse, "image.vti"), h, [])]
            for f in factors:
                fine = os.path.join(work, "up%d-%d.vti" % (seed, f))
                resample(os.path.join(coarse, "image.vti"), fine, f)
                cases.append(("h resampled to h/%d" % f, fine, h, []))
                cases.append(("h resampled to h/%d, --resolution h" % f, fine, h, ["--resolution", repr(h)]))
            for f in factors:
                native = phantom(h / f)
                cases.append(("scan at h/%d" % f, os.path.join(native, "image.vti"), h / f, []))
            for name, image, thresholds_voxel, extra in cases:
                out = os.path.join(work, "a")
                analyse(cli, image, out, thresholds_voxel, extra)
                m = root_matching.match_folders(truth, out, h)
                rows.append((seed, name, m, length_error_of(out, truth)))
                print(json.dumps(dict({k: m[k] for k in ("recall", "precision", "found_roots", "nodal_found",
                                                         "nodal_true", "true_roots")},
                                      seed=seed, image=name, length_error=round(length_error_of(out, truth), 4))),
                      flush=True)
                shutil.rmtree(out, ignore_errors=True)
            for f in factors:
                os.remove(os.path.join(work, "up%d-%d.vti" % (seed, f)))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    lines = ["| seed | image | recall | precision | nodal found (true) | roots found (true) | total length error |",
             "|---|---|---|---|---|---|---|"]
    for seed, name, m, length_error in rows:
        lines.append("| %d | %s | %.3f | %.3f | %d (%d) | %d (%d) | %+.1f %% |" % (
            seed, name, m["recall"], m["precision"], m["nodal_found"], m["nodal_true"],
            m["found_roots"], m["true_roots"] + m["neutral_true_roots"], 100 * length_error))
    table = "\n".join(lines) + "\n"
    print(table)
    if args.out:
        with open(args.out, "w") as f:
            f.write("Scans resampled finer than they were taken (`%s`)\n\n" % " ".join(
                ["Benchmarks/oversampled.py"] + sys.argv[1:]))
            f.write(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
