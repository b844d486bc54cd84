#!/usr/bin/env python3
"""Breaks the code on purpose, once per guarded behaviour, and checks that the test
guarding it fails: a test that passes on broken code guards nothing.

Each mutation replaces one exact piece of source text, rebuilds `build/`, runs the
named ctest tests, and restores the file (always, also on Ctrl-C); the build is made
again at the end. Results go to stdout and to Benchmarks/results/test_mutations.md.

    scripts/break_tests.py [--build build] [--only name,...]

Takes about two minutes per mutation on 2 cores (a rebuild and the tests). Do not run
it beside another build or test run of the same build folder.
"""
import argparse
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name, file, the text to break, what it becomes, the tests (ctest -R), what they guard.
MUTATIONS = [
    ("threads", "Filters/Common/vtkTopoRootThreads.cxx",
     'std::getenv("TOPOROOT_THREADS")', 'std::getenv("TOPOROOT_THREADS_IGNORED")',
     "^python.cli$", "TOPOROOT_THREADS sets exactly n workers, 2 even on a 1-core runner"),
    ("hull volume", "Filters/Core/Architecture/ConvexHull.cpp",
     "  return volume;\n", "  return 1.001 * volume;\n",
     "^core.ConvexHull|^core.RootArchitecture.CrownTraits", "the hull's volume, exact on known shapes"),
    ("width", "Filters/Core/Architecture/RootTraits.cpp",
     "g.width = diameter2D(std::move(across));", "g.width = 0.999 * diameter2D(std::move(across));",
     "^core.RootArchitecture.CrownTraits", "the crown's width, against a brute force over every pair"),
    ("voxel size 5 % off", "Filters/Root/vtkRootSkeleton.cxx",
     "    image->GetSpacing(spacing);\n", "    image->GetSpacing(spacing);\n    for (double& h : spacing)\n      h *= 1.05;\n",
     "^python.analysis$", "total root length within 2.5 % of the truth at e = 0 (the 15 % it was allowed let this through)"),
    ("no progress while thinning", "Filters/Core/Skeleton/CurveSkeleton.cpp",
     "progress.update(std::min(0.99, deleted / std::max(1.0, shape)));", "(void)deleted;",
     "^python.progress$", "abort lands mid-run, after several progress reports"),
    ("stem angles", "Filters/Core/Architecture/RootTraits.cpp",
     "    if (r.level == 0)\n    {\n      // A stem emerges", "    if (false)\n    {\n      // A stem emerges",
     "^python.units$", "a stem's angles are empty cells, not numbers without meaning"),
    ("units in names", "Apps/toporoot/TraitColumns.cxx",
     "  switch (dimensionOf(column))", "  switch (Dimension::None)",
     "^python.units$|^python.analysis$", "every table names its unit"),
    ("summary repeats", "Apps/toporoot/JsonObject.cxx",
     "        inherited = inherited || arrayValue(b) == value;", "        inherited = false;",
     "^python.analysis$", "summary.json holds each step's own figures once"),
]


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, **kw)


def build(folder):
    p = run(["cmake", "--build", folder, "-j2"])
    if p.returncode != 0:
        sys.exit("break_tests.py: the build failed:\n" + p.stdout[-3000:] + p.stderr[-3000:])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--only", default="")
    args = parser.parse_args()
    chosen = [m for m in MUTATIONS if not args.only or m[0] in args.only.split(",")]
    rows = []
    for name, path, old, new, tests, guards in chosen:
        full = os.path.join(ROOT, path)
        with open(full, encoding="utf-8") as f:
            original = f.read()
        if original.count(old) != 1:
            sys.exit("break_tests.py: '%s' is not exactly once in %s: update the mutation" % (old.strip(), path))
        start = time.time()
        try:
            with open(full, "w", encoding="utf-8") as f:
                f.write(original.replace(old, new))
            build(args.build)
            p = run(["ctest", "--test-dir", args.build, "-R", tests, "-j2"])
            failed = [line.split(" - ")[1].split(" (")[0].strip() for line in p.stdout.splitlines()
                      if " - " in line and "(Failed)" in line]
            ran = [line for line in p.stdout.splitlines() if "Test #" in line]
        finally:
            with open(full, "w", encoding="utf-8") as f:
                f.write(original)
        caught = p.returncode != 0 and bool(failed)
        rows.append((name, path, guards, ", ".join(failed) if failed else "none", len(ran), caught))
        print("%-28s %s (%d tests ran, failed: %s; %.0f s)" % (
            name, "caught" if caught else "NOT CAUGHT", len(ran), ", ".join(failed) or "none", time.time() - start),
            flush=True)
    build(args.build)
    out = os.path.join(ROOT, "Benchmarks", "results", "test_mutations.md")
    with open(out, "w", encoding="utf-8") as f:
        f.write("# Tests broken on purpose\n\n"
                "`scripts/break_tests.py` (%s): each row breaks one behaviour in the source, rebuilds,\n"
                "and runs the tests that guard it; every one must fail.\n\n"
                "| mutation | file | guarded behaviour | failing tests | caught |\n|---|---|---|---|---|\n"
                % time.strftime("%Y-%m-%d"))
        for name, path, guards, failed, ran, caught in rows:
            f.write("| %s | `%s` | %s | %s | %s |\n" % (name, path, guards, failed, "yes" if caught else "**no**"))
    print("written", os.path.relpath(out, ROOT))
    return 0 if all(r[-1] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
