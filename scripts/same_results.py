#!/usr/bin/env python3
"""Checks that two builds of toporoot give the same results on the benchmark volumes:
Betti numbers and costs of `betti` and `simplify`, and the segmentation, skeleton,
hierarchy and trait tables of `analyze` on the CT crown, array by array.

    scripts/same_results.py OLD_TOPOROOT NEW_TOPOROOT [--data ../shared/data]

For a refactoring (a move, a library replacing hand-written code): build the commit
before it (`git worktree add /tmp/before <commit>` and build there), then compare. Run
times and dates are left out of the comparison; everything else must be identical.
Exits 1 and names what differs.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def commands(data):
    crown = os.path.join(data, "ct-maize-root-crown")
    head = os.path.join(data, "volumes", "HeadMRVolume.mhd")
    iron = os.path.join(data, "volumes", "ironProt.vtk")
    return [
        ("betti_head.json", ["betti", head, "--threshold", "100", "--format", "json"]),
        ("simplify_head.json", ["simplify", head, "--S", "100", "--N", "60", "--K", "160", "--time-limit", "1000",
                                "--format", "json", "--out", "{out}/head.vti"]),
        ("simplify_iron.json", ["simplify", iron, "--S", "100", "--N", "50", "--K", "150", "--time-limit", "1000",
                                "--format", "json", "--out", "{out}/iron.vti"]),
        ("simplify_crown.json", ["simplify", crown, "--S", "15", "--N", "11", "--K", "19", "--fill-hollow",
                                 "--format", "json", "--out", "{out}/crown_seg.vti"]),
        ("analyze.txt", ["analyze", crown, "--out", "{out}/crown"]),
    ]


def run_all(cli, data, out):
    os.makedirs(out, exist_ok=True)
    for name, words in commands(data):
        p = subprocess.run([cli, *[w.format(out=out) for w in words], "--no-progress"],
                           capture_output=True, text=True, timeout=1800)
        if p.returncode != 0:
            sys.exit("%s %s failed: %s" % (cli, words[0], p.stderr.strip()))
        with open(os.path.join(out, name), "w") as f:
            f.write(p.stdout)


def without_times(text):
    text = re.sub(r'"seconds":\s*[0-9.eE+-]+', '"seconds": 0', text)
    return re.sub(r"\b[0-9]+\.[0-9]+ s\b", "- s", text)


def arrays(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader
    reader = vtkXMLImageDataReader() if path.endswith(".vti") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    found = {}
    for kind, attributes in (("point", data.GetPointData()), ("cell", data.GetCellData())):
        for i in range(attributes.GetNumberOfArrays()):
            a = attributes.GetArray(i)
            if a is not None:
                found[kind + " " + a.GetName()] = vtk_to_numpy(a).tobytes()
    if path.endswith(".vtp"):
        found["points"] = vtk_to_numpy(data.GetPoints().GetData()).tobytes()
        found["lines"] = vtk_to_numpy(data.GetLines().GetConnectivityArray()).tobytes()
    return found


def compare(a, b):
    differences = []
    for name in sorted(os.listdir(a)):
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if os.path.isdir(pa):
            differences += compare(pa, pb)
        elif not os.path.exists(pb):
            differences.append(name + ": missing in the new results")
        elif name.endswith((".vti", ".vtp")):
            old, new = arrays(pa), arrays(pb)
            for key in sorted(set(old) | set(new)):
                if old.get(key) != new.get(key):
                    differences.append("%s: %s differs" % (name, key))
        elif name.endswith((".json", ".csv", ".txt")) and name != "summary.json":
            if without_times(open(pa).read()) != without_times(open(pb).read()):
                differences.append(name + " differs")
    return differences


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--data", default=os.path.join(HERE, "..", "..", "shared", "data"))
    args = parser.parse_args()
    if not os.path.isdir(args.data):
        sys.exit("same_results.py: the benchmark volumes are in %s, which is not here" % args.data)
    with tempfile.TemporaryDirectory(prefix="toporoot-same-") as tmp:
        for label, cli in (("old", args.old), ("new", args.new)):
            run_all(os.path.abspath(cli), args.data, os.path.join(tmp, label))
        differences = compare(os.path.join(tmp, "old"), os.path.join(tmp, "new"))
    for d in differences:
        print(d)
    print("same results" if not differences else "%d differences" % len(differences))
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
