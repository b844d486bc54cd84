#!/usr/bin/env python3
"""Checks the layering of Filters/Core (docs/architecture.md), from the sources.

- Core includes no VTK, ITK or other TopoRoot module: it builds and tests alone.
- Each stage folder includes only its own headers and those of the stages it
  builds on (the table below), so the tree reads as the pipeline.
- Every header that an installed header includes is installed too.

Exits 1 with one line per breach. Run as the ctest test `source.layers`.
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORE = os.path.join(ROOT, "Filters", "Core")

# What each stage may include besides itself. A stage is one idea; the arrows
# are the pipeline's (Architecture reads skeletons, the phantoms build
# hierarchies) and nothing points back.
BUILDS_ON = {
    "Common": set(),
    "Topology": {"Common"},
    "Segmentation": {"Common", "Topology"},
    "Simplification": {"Common", "Topology"},
    "Skeleton": {"Common", "Topology"},
    "Architecture": {"Common", "Topology", "Skeleton"},
    "Synthetic": {"Common", "Topology", "Skeleton", "Architecture"},
    "Formats": {"Common"},
}
GENERATED = {"Version.h"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
FOREIGN = re.compile(r"^(vtk|itk|Itk|pq|vtkm|TopoRoot\w*Module\.h)")


def core_files():
    """{file name: stage} for every source of Core, and the folders found."""
    stage_of = {}
    for stage in sorted(os.listdir(CORE)):
        folder = os.path.join(CORE, stage)
        if not os.path.isdir(folder):
            continue
        for name in sorted(os.listdir(folder)):
            if name.endswith((".h", ".cpp", ".h.in")):
                stage_of[name] = stage
    return stage_of


def includes(stage, name):
    with open(os.path.join(CORE, stage, name), encoding="utf-8") as f:
        return INCLUDE.findall(f.read())


def installed_headers():
    with open(os.path.join(CORE, "CMakeLists.txt"), encoding="utf-8") as f:
        text = f.read()
    listed = re.search(r"install\(FILES\n(.*?)DESTINATION", text, re.S)
    if not listed:
        return None
    return {os.path.basename(w.strip('"')) for w in listed.group(1).split() if w.strip('"').endswith(".h")}


def main():
    problems = []
    stage_of = core_files()
    loose = [n for n in os.listdir(CORE) if n.endswith((".h", ".cpp"))]
    if loose:
        problems.append("Filters/Core holds files outside a stage folder: " + ", ".join(sorted(loose)))
    for stage in sorted(set(stage_of.values()) - set(BUILDS_ON)):
        problems.append(f"Filters/Core/{stage} is not a known stage (add it to BUILDS_ON and docs)")
    headers = {n for n in stage_of if n.endswith(".h")}
    for name, stage in sorted(stage_of.items()):
        allowed = BUILDS_ON.get(stage, set()) | {stage}
        for inc in includes(stage, name):
            if FOREIGN.match(inc):
                problems.append(f"Filters/Core/{stage}/{name} includes {inc}: Core has no VTK or ITK")
            elif inc in headers and stage_of[inc] not in allowed:
                problems.append(
                    f"Filters/Core/{stage}/{name} includes {inc} of {stage_of[inc]}, "
                    f"which {stage} does not build on")
    installed = installed_headers()
    if installed is None:
        problems.append("Filters/Core/CMakeLists.txt: no install(FILES ...) list found")
    else:
        for name in sorted(installed - headers - GENERATED):
            problems.append(f"the install list names {name}, which Core does not have")
        todo = sorted(installed & headers)
        seen = set(todo)
        while todo:
            name = todo.pop()
            for inc in includes(stage_of[name], name):
                if inc in headers and inc not in seen:
                    problems.append(f"installed {name} includes {inc}, which is not installed")
                    seen.add(inc)
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"{len(stage_of)} files in {len(set(stage_of.values()))} stages; layering and install list hold")
    return 0


if __name__ == "__main__":
    sys.exit(main())
