#!/usr/bin/env python3
"""Mutation run over the command line: real and generated inputs of every
format the CLI reads (VTK XML images and skeletons, MetaImage, NRRD, NIfTI,
PNG slices, RSML, the original TopoRoot's PLY), mutated (bit flips, byte
insertions and deletions, truncation, repeated chunks, numbers replaced by
extreme ones) and read by `toporoot betti` or `toporoot hierarchy`. This
reaches the VTK, ITK and libpng readers behind our own checks, which the
libFuzzer targets (Testing/Fuzz) do not link.

Each run must end by itself within the time limit, with exit code 0, 1 or
2, and on failure print one line that has no "std::" in it. Anything else
(a signal, a hang, a malformed message) is a finding: the mutant is kept in
OUT/findings with what happened.

    python3 Benchmarks/mutate_inputs.py --toporoot build/bin/toporoot --minutes 10 --out mutate
"""
import argparse
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data")
NUMBER = re.compile(rb"-?\d+(\.\d+)?(e-?\d+)?")
EXTREMES = [b"0", b"-1", b"4294967296", b"2147483648", b"-2147483649", b"1e308", b"nan", b"inf", b"-0",
            b"99999999999999999999", b"1e-320", b"0.5"]


def png(width, height, rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\0" + bytes(r) for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def seeds(cli, work):
    """(name, bytes, command) for each seed input; command is 'betti' or 'hierarchy'."""
    out = []
    phantom = os.path.join(work, "phantom")
    subprocess.run([cli, "phantom", "--out", phantom, "--whorls", "1", "--nodal", "3", "--max-level", "2",
                    "--voxel-size", "0.1", "--no-progress"], check=True, capture_output=True)
    out.append(("image.vti", open(os.path.join(phantom, "image.vti"), "rb").read(), "betti"))
    out.append(("hierarchy.vtp", open(os.path.join(phantom, "truth", "hierarchy.vtp"), "rb").read(), "hierarchy"))
    out.append(("roots.rsml", open(os.path.join(phantom, "truth", "roots.rsml"), "rb").read(), "hierarchy"))
    cube = bytes((x * y + z) % 200 for z in range(8) for y in range(8) for x in range(8))
    out.append(("cube.mha", b"ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementSpacing = 1 1 1\n"
                b"ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + cube, "betti"))
    out.append(("cube.nrrd", b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nspacings: 1 1 1\n"
                b"encoding: raw\n\n" + cube, "betti"))
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, 8, 8, 8, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 2, 8)
    struct.pack_into("<8f", h, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)
    struct.pack_into("<f", h, 112, 1.0)
    struct.pack_into("<hh", h, 252, 1, 1)
    struct.pack_into("<4f", h, 280, 1, 0, 0, 0)
    struct.pack_into("<4f", h, 296, 0, 1, 0, 0)
    struct.pack_into("<4f", h, 312, 0, 0, 1, 0)
    h[344:348] = b"n+1\0"
    out.append(("cube.nii", bytes(h) + bytes(4) + cube, "betti"))
    out.append(("slice.png", png(8, 8, [[(x * y) % 200 for x in range(8)] for y in range(8)]), "betti"))
    fuzz = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing", "Fuzz", "corpus", "ply")
    for name in sorted(os.listdir(fuzz)):
        out.append((name, open(os.path.join(fuzz, name), "rb").read(), "hierarchy"))
    small = os.path.join(DATA, "rsml", "arabidopsis-simple.rsml")
    if os.path.exists(small):
        out.append(("arabidopsis.rsml", open(small, "rb").read(), "hierarchy"))
    return out


def mutate(data, rng):
    data = bytearray(data)
    for _ in range(rng.choice([1, 1, 2, 3, 8])):
        kind = rng.randrange(7)
        if not data:
            data = bytearray(b"\0")
        k = rng.randrange(len(data))
        if kind == 0:
            data[k] ^= 1 << rng.randrange(8)
        elif kind == 1:
            data[k] = rng.randrange(256)
        elif kind == 2:
            data[k:k] = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 8)))
        elif kind == 3:
            del data[k:k + rng.randrange(1, 64)]
        elif kind == 4:
            data = data[:k]
        elif kind == 5:
            n = rng.randrange(1, 256)
            data[k:k] = data[k:k + n] * rng.randrange(1, 50)
        else:
            numbers = list(NUMBER.finditer(bytes(data[:65536])))
            if numbers:
                m = rng.choice(numbers)
                data[m.start():m.end()] = rng.choice(EXTREMES)
    return bytes(data)


def judge(p, timed_out):
    if timed_out:
        return "hang"
    if p.returncode < 0:
        return "signal %d" % -p.returncode
    if p.returncode not in (0, 1, 2):
        return "exit code %d" % p.returncode
    if p.returncode == 0:
        return None
    lines = [line for line in p.stderr.splitlines() if line.strip()]
    if "std::" in p.stderr:
        return "message with std::"
    if p.returncode == 1 and len(lines) != 1:
        return "message of %d lines" % len(lines)
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toporoot", default="build/bin/toporoot")
    parser.add_argument("--minutes", type=float, default=10)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=30, help="seconds a run may take")
    parser.add_argument("--out", default="mutate")
    args = parser.parse_args()
    cli = os.path.abspath(args.toporoot)
    rng = random.Random(args.seed)
    os.makedirs(os.path.join(args.out, "findings"), exist_ok=True)
    work = tempfile.mkdtemp(prefix="toporoot-mutate-")
    counts, findings = {}, {}
    try:
        inputs = seeds(cli, work)
        end = time.time() + 60 * args.minutes
        k = 0
        while time.time() < end:
            name, data, command = inputs[k % len(inputs)]
            k += 1
            mutant = mutate(data, rng)
            folder = os.path.join(work, "case")
            shutil.rmtree(folder, ignore_errors=True)
            os.makedirs(folder)
            path = os.path.join(folder, name)
            if name.endswith(".png"):  # a stack of the mutant and two good slices
                for j, slice_data in enumerate((data, mutant, data)):
                    with open(os.path.join(folder, "%03d.png" % j), "wb") as f:
                        f.write(slice_data)
                path = folder
            else:
                with open(path, "wb") as f:
                    f.write(mutant)
            cmd = [cli, command, path, "--no-progress"]
            cmd += ["--threshold", "1"] if command == "betti" else ["--out", os.path.join(work, "out.vtp")]
            timed_out = False
            try:
                p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=args.timeout,
                                   preexec_fn=lambda: __import__("resource").setrlimit(
                                       __import__("resource").RLIMIT_AS, (4 << 30, 4 << 30)))
            except subprocess.TimeoutExpired as e:
                p, timed_out = e, True
            counts[name] = counts.get(name, 0) + 1
            verdict = judge(p, timed_out)
            if verdict:
                key = (name, verdict)
                findings[key] = findings.get(key, 0) + 1
                if findings[key] <= 3:
                    stem = "%s-%s-%d" % (name, re.sub(r"\W+", "_", verdict), findings[key])
                    with open(os.path.join(args.out, "findings", stem), "wb") as f:
                        f.write(mutant)
                    with open(os.path.join(args.out, "findings", stem + ".txt"), "w") as f:
                        f.write(" ".join(cmd) + "\n" + verdict + "\n" + (p.stderr or "")[-4000:] + "\n")
                print("%s: %s: %s" % (name, verdict, ((p.stderr or "").strip().splitlines() or [""])[-1][:200]),
                      flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    lines = ["Mutation run (`%s`): %d runs in %g minutes." % (" ".join(["Benchmarks/mutate_inputs.py"] + sys.argv[1:]),
                                                              sum(counts.values()), args.minutes), "",
             "| input | runs | findings |", "|---|---|---|"]
    for name in sorted(counts):
        found = ", ".join("%s: %d" % (v, n) for (m, v), n in sorted(findings.items()) if m == name) or "0"
        lines.append("| %s | %d | %s |" % (name, counts[name], found))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "mutate.md"), "w") as f:
        f.write(text)
    print(text)
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
