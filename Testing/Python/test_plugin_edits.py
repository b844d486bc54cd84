"""Correcting a hierarchy by hand through the plugin, in pvpython: a selection
(of cells, and of a branch point) and an edit of each kind through the
TopoRoot macros, the traits recomputed downstream against values computed
here from the geometry, ParaView's undo, and the saved edits replayed by
`toporoot analyze --edits` to the same tables.

usage: pvpython test_plugin_edits.py <path to TopoRoot.so>
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

from paraview import servermanager
from paraview.simple import LoadPlugin, OutputPort, SetActiveSource
from paraview.modules.vtkRemotingServerManager import vtkSMUndoStack, vtkSMUndoStackBuilder

LoadPlugin(sys.argv[1], remote=False, ns=globals())
from toporoot import edits  # noqa: E402 (after the plugin, whose proxies it makes)

failures = []


def check(condition, message):
    print(("ok: " if condition else "FAILED: ") + message)
    if not condition:
        failures.append(message)


CLI = os.environ["TOPOROOT_CLI"]
THRESHOLDS = ["--S", "-0.0125", "--N", "-0.05", "--K", "0", "--min-aspect", "4"]
tmp = tempfile.mkdtemp(prefix="toporoot-edits-pv-")
subprocess.run([CLI, "phantom", "--out", os.path.join(tmp, "phantom"), "--seed", "11", "--whorls", "2",
                "--nodal", "8", "--max-level", "2", "--nodal-length", "3,4", "--no-progress"],
               check=True, capture_output=True)
image = os.path.join(tmp, "phantom", "image.vti")

# The pipeline a user builds: reader, analysis, then (made by the first
# macro) Hierarchy Edits, and after it Root Whorls and Root Traits.
reader = TopoRootImageStackReader(FileName=image)  # noqa: F821 (LoadPlugin defines the proxies)
analysis = TopoRootRootAnalysis(Input=reader)  # noqa: F821
analysis.AutomaticShapeThreshold = 0
analysis.ShapeThreshold = -0.0125
analysis.AutomaticNeighbourhoodThreshold = 0
analysis.NeighbourhoodThreshold = -0.05
analysis.AutomaticKernelThreshold = 0
analysis.KernelThreshold = 0
analysis.MinimumAspectRatio = 4
analysis.UpdatePipeline()
HIERARCHY = 2

# ParaView's undo stack, as the GUI sets it up.
pxm = servermanager.vtkSMProxyManager.GetProxyManager()
undo = vtkSMUndoStack()
builder = vtkSMUndoStackBuilder()
builder.SetUndoStack(undo)
pxm.SetUndoStackBuilder(builder)


def polylines(tree):
    """Root id -> (level, parent id, [points]) of a hierarchy."""
    cd = tree.GetCellData()
    out = {}
    for c in range(tree.GetNumberOfCells()):
        if cd.GetArray("StemRegion").GetValue(c):
            continue
        cell = tree.GetCell(c)
        out[cd.GetArray("RootId").GetValue(c)] = (
            cd.GetArray("Level").GetValue(c), cd.GetArray("ParentRootId").GetValue(c),
            [tree.GetPoint(cell.GetPointId(i)) for i in range(cell.GetNumberOfPoints())])
    return out


def length(points):
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


def by_tip(roots, tip):
    found = [r for r, (_, _, p) in roots.items() if math.dist(p[-1], tip) < 1e-9]
    return found[0] if found else None


def select(proxy, port, ids, field="CELL"):
    selection = servermanager.sources.IDSelectionSource(IDs=sum(([0, i] for i in ids), []), FieldType=field)
    proxy.SMProxy.SetSelectionInput(port, selection.SMProxy, 0)


def cell_of(tree, root_id):
    cd = tree.GetCellData()
    return [c for c in range(tree.GetNumberOfCells())
            if cd.GetArray("RootId").GetValue(c) == root_id and not cd.GetArray("StemRegion").GetValue(c)][0]


def run_macro(name):
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "ParaView-plugin", "Macros",
                        "TopoRoot %s.py" % name)
    with open(path) as f:
        exec(compile(f.read(), path, "exec"), {"__name__": "__main__"})


def counts(traits):
    table = servermanager.Fetch(traits, idx=0)
    return {table.GetValueByName(r, "group").ToString(): table.GetValueByName(r, "count").ToInt()
            for r in range(table.GetNumberOfRows())}


before = servermanager.Fetch(analysis, idx=HIERARCHY)
roots0 = polylines(before)
check(before.GetFieldData().GetAbstractArray("SampleFingerprint") is not None, "the hierarchy names its sample")
laterals = sorted((r for r, v in roots0.items() if v[0] == 2), key=lambda r: -length(roots0[r][2]))
nodals = sorted((r for r, v in roots0.items() if v[0] == 1), key=lambda r: -length(roots0[r][2]))
check(len(laterals) >= 3 and len(nodals) >= 4, "the phantom has laterals (%d) and nodal roots (%d)"
      % (len(laterals), len(nodals)))

# 1. Mark a lateral nodal: a selected cell, through the macro on the active source.
lateral = laterals[0]
tip_lateral = roots0[lateral][2][-1]
select(analysis, HIERARCHY, [cell_of(before, lateral)])
SetActiveSource(analysis)
editor = edits.apply_to_selection("mark_nodal", analysis)  # the port with the selection: the Hierarchy
check(editor.GetXMLName() == "TopoRootHierarchyEdits", "the first edit made a Hierarchy Edits filter")
whorls = TopoRootRootWhorls(Input=OutputPort(editor, 0))  # noqa: F821
traits = TopoRootRootTraits(Input=OutputPort(whorls, 0), Segmentation=OutputPort(analysis, 0))  # noqa: F821
traits.UpdatePipeline()
after = polylines(servermanager.Fetch(editor))
moved = by_tip(after, tip_lateral)
check(moved is not None and after[moved][0] == 1 and after[moved][1] == 0, "the lateral is now nodal, on the stem")
stem = roots0[0][2]
own = roots0[lateral][2][1:]
nearest = min(stem, key=lambda p: math.dist(p, own[0]))
expected = math.dist(nearest, own[0]) + length(own)
check(moved is not None and abs(length(after[moved][2]) - expected) < 1e-9,
      "its polyline runs from the stem point nearest its first own point: %.6f (computed here %.6f)"
      % (length(after[moved][2]) if moved is not None else -1, expected))
c = counts(traits)
c0 = {"nodal": len(nodals), "lateral 1": len(laterals)}
check(c.get("nodal") == c0["nodal"] + 1 and c.get("lateral 1") == c0["lateral 1"] - 1,
      "the traits follow: %s nodal and %s first-order laterals (were %d and %d)"
      % (c.get("nodal"), c.get("lateral 1"), c0["nodal"], c0["lateral 1"]))
root_table = servermanager.Fetch(traits, idx=1)
row = [r for r in range(root_table.GetNumberOfRows())
       if math.dist([root_table.GetValueByName(r, "tip_" + a).ToDouble() for a in "xyz"], tip_lateral) < 1e-9]
check(len(row) == 1 and root_table.GetValueByName(row[0], "level").ToInt() == 1, "roots table: the root is nodal")

# 2. Undo takes it back; redo makes it again.
check(undo.GetNumberOfUndoSets() >= 1, "the edit is one step of the undo stack")
undo.Undo()
traits.UpdatePipeline()
check(counts(traits).get("nodal") == c0["nodal"], "undo: nodal count back to %d" % c0["nodal"])
undo.Redo()
traits.UpdatePipeline()
check(counts(traits).get("nodal") == c0["nodal"] + 1, "redo: the edit is back")

# 3. Delete a nodal root (with its laterals) by its branch point: a selected point.
current = servermanager.Fetch(editor)
roots1 = polylines(current)
victim = by_tip(roots1, roots0[nodals[0]][2][-1])
children = [r for r, v in roots1.items() if v[1] == victim]
base_point = current.GetCell(cell_of(current, victim)).GetPointId(0)
select(editor, 0, [base_point], field="POINT")
SetActiveSource(editor)
total_before = sum(length(v[2]) for r, v in roots1.items() if v[0] >= 1)
roots_before = sum(1 for v in roots1.values() if v[0] >= 1)
# A branch point on the stem may start more than one root: only delete if it starts just this one.
starting = [r for r, v in roots1.items() if v[2][0] == roots1[victim][2][0]]
check(len(starting) == 1, "the chosen branch point starts one root")
run_macro("Delete Root")
traits.UpdatePipeline()
roots2 = polylines(servermanager.Fetch(editor))
gone = [victim] + children
expected_total = total_before - sum(length(roots1[r][2]) for r in gone)
total_after = sum(length(v[2]) for v in roots2.values() if v[0] >= 1)
check(abs(total_after - expected_total) < 1e-9 and len([v for v in roots2.values() if v[0] >= 1]) ==
      roots_before - len(gone), "delete: %d roots and %.6f of polyline gone, as computed here"
      % (len(gone), total_before - total_after))
system = servermanager.Fetch(traits, idx=2)
check(system.GetValueByName(0, "root_count").ToInt() == roots_before - len(gone),
      "system traits: root_count %d" % system.GetValueByName(0, "root_count").ToInt())

# 4. Attach: a first-order lateral to another nodal root (two cells selected).
current = servermanager.Fetch(editor)
roots3 = polylines(current)
child = by_tip(roots3, roots0[laterals[1]][2][-1])
target = [r for r, v in roots3.items() if v[0] == 1 and r != roots3[child][1]][0]
select(editor, 0, [cell_of(current, child), cell_of(current, target)])
run_macro("Attach Root")
roots4 = polylines(servermanager.Fetch(editor))
child4, target4 = by_tip(roots4, roots3[child][2][-1]), by_tip(roots4, roots3[target][2][-1])
own = roots3[child][2][1:]
start = min(roots3[target][2][1:], key=lambda p: math.dist(p, own[0]))
check(roots4[child4][1] == target4 and roots4[child4][0] == 2 and roots4[child4][2][0] == start,
      "attach: the lateral starts on its new parent's point nearest it")

# 5. Join: a nodal root and one of its laterals become one root at the junction.
current = servermanager.Fetch(editor)
roots5 = polylines(current)
pairs = [(v[1], r) for r, v in roots5.items() if v[0] == 2 and roots5[v[1]][0] == 1]
parent, branch = pairs[0]
junction = roots5[parent][2].index(roots5[branch][2][0])
select(editor, 0, [cell_of(current, parent), cell_of(current, branch)])
run_macro("Join Roots")
traits.UpdatePipeline()
roots6 = polylines(servermanager.Fetch(editor))
joined = by_tip(roots6, roots5[branch][2][-1])
rest = by_tip(roots6, roots5[parent][2][-1])
check(joined is not None and roots6[joined][0] == 1 and
      abs(length(roots6[joined][2]) - length(roots5[parent][2][:junction + 1]) - length(roots5[branch][2])) < 1e-9,
      "join: the nodal root runs on into its lateral")
check(rest is not None and roots6[rest][1] == joined and roots6[rest][0] == 2, "join: its rest is a lateral of it")

# 6. Mark lateral: a nodal root becomes a lateral of the nearest other root.
current = servermanager.Fetch(editor)
roots7 = polylines(current)
nodal = [r for r, v in roots7.items() if v[0] == 1][-1]
select(editor, 0, [cell_of(current, nodal)])
run_macro("Mark Lateral")
roots8 = polylines(servermanager.Fetch(editor))
now = by_tip(roots8, roots7[nodal][2][-1])
check(now is not None and roots8[now][0] == 2, "mark lateral: the root is level 2")

report = servermanager.Fetch(editor, idx=1)
check(report.GetNumberOfRows() == 5 and all(report.GetValueByName(r, "applied").ToInt() for r in range(5)),
      "the report lists the five edits, all applied")

# 7. An edit that no longer applies is reported, not dropped.
doc = edits.document_of(editor)
doc["edits"].append(edits.edit("delete", [99, 99, 99]))
editor.Edits = json.dumps(doc)
editor.UpdatePipeline()
report = servermanager.Fetch(editor, idx=1)
check(report.GetNumberOfRows() == 6 and report.GetValueByName(5, "applied").ToInt() == 0 and
      "gone or has moved" in report.GetValueByName(5, "message").ToString(), "a stale edit is reported")
doc["edits"].pop()
editor.Edits = json.dumps(doc)

# 8. Saved beside the sample (with Root Traits active: the edits filter above
# it is the one saved, none is made) and replayed by the CLI: the same tables.
sources_before = len(servermanager.ProxyManager().GetProxiesInGroup("sources"))
SetActiveSource(traits)
run_macro("Save Edits")
check(len(servermanager.ProxyManager().GetProxiesInGroup("sources")) == sources_before,
      "saving made no filter")
saved = os.path.join(tmp, "phantom", "image.edits.json")
check(os.path.exists(saved), "Save Edits wrote %s" % saved)
traits.UpdatePipeline()
whorls.UpdatePipeline()
out = os.path.join(tmp, "replayed")
p = subprocess.run([CLI, "analyze", image, "--out", out, *THRESHOLDS, "--edits", saved, "--no-progress"],
                   capture_output=True, text=True)
check(p.returncode == 0, "analyze --edits runs: %s" % p.stderr.strip()[-300:])
if p.returncode == 0:
    with open(os.path.join(out, "roots.csv"), newline="") as f:
        cli_rows = list(csv.DictReader(f))
    table = servermanager.Fetch(traits, idx=1)
    pv_rows = [{name: table.GetValueByName(r, name).ToDouble() for name in ("root_id", "level", "length", "tip_x")}
               for r in range(table.GetNumberOfRows())]
    check(len(cli_rows) == len(pv_rows), "the CLI has the same %d roots" % len(pv_rows))
    same = all(int(a["level"]) == int(b["level"]) and
               abs(float(a["length_cm"]) - float(b["length"])) < 1e-6 * max(1.0, float(b["length"])) and
               abs(float(a["tip_x_cm"]) - float(b["tip_x"])) < 1e-9
               for a, b in zip(cli_rows, pv_rows))
    check(same, "and the same level, length and tip for each root, in the same order")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    check(summary["edits"]["applied"] == 5 and summary["edits"]["not_applied"] == 0,
          "summary.json: 5 edits applied")

if failures:
    print("%d checks failed" % len(failures))
    sys.exit(1)
print("all checks passed")
