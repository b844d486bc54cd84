"""The ParaView plugin in pvpython: proxy definitions, and every filter run
through its proxy on generated images; with --real-data, the root filters on a
crop of the CT scan instead (exit code 77, skipped, without the data).

usage: pvpython test_plugin.py <path to TopoRoot.so> [--real-data]
"""
import os
import sys

from paraview import servermanager
from paraview.simple import ExtractSubset, LoadPlugin, OutputPort, ProgrammableSource
from toporoot_testing import phantom_analysis_proxy

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


# The XML: label, menu category and properties as users see them.
pxm = servermanager.ProxyManager()
proto = pxm.GetPrototypeProxy("filters", "TopoRootBettiNumbers")
check(proto is not None, "filter proxy TopoRootBettiNumbers is registered")
if proto is not None:
    check(proto.GetXMLLabel() == "TopoRoot Betti Numbers", "label is 'TopoRoot Betti Numbers'")
    menu = proto.GetHints().FindNestedElementByName("ShowInMenu")
    check(menu is not None and menu.GetAttribute("category") == "TopoRoot",
          "Betti Numbers is in the TopoRoot menu category")
    for name in ("Threshold", "Connectivity", "SelectInputScalars"):
        check(proto.GetProperty(name) is not None, "property %s exists" % name)
for name, label in (("TopoRootImageStackReader", "TopoRoot Image Stack Reader"),
                    ("TopoRootRSMLReader", "TopoRoot RSML Reader"),
                    ("TopoRootPLYReader", "TopoRoot PLY Skeleton Reader")):
    reader = pxm.GetPrototypeProxy("sources", name)
    check(reader is not None and reader.GetXMLLabel() == label, "reader proxy %s is registered" % name)
check(pxm.GetPrototypeProxy("writers", "TopoRootRSMLWriter") is not None, "RSML writer is registered")
check(pxm.GetPrototypeProxy("sources", "TopoRootRootPhantom") is not None, "phantom source is registered")
# File > Open offers the image reader for 3D files.
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
types = [t for t in factory.GetSupportedFileTypes(servermanager.ActiveConnection.Session).split(";;")
         if "TopoRoot Image Stack Reader" in t]
for extension in ("mha", "mhd", "nrrd", "nii", "nii.gz"):
    check(types and "*." + extension in types[0].split("(")[-1],
          "File > Open offers the TopoRoot reader for .%s (%s)" % (extension, types))
# ... and opens a folder (of slices) with it.
import tempfile  # noqa: E402
folder = tempfile.mkdtemp(prefix="toporoot-slices-")
session = servermanager.ActiveConnection.Session
check(factory.CanReadFile(folder, session) and factory.GetReaderName() == "TopoRootImageStackReader",
      "File > Open reads a folder with the TopoRoot reader")
os.rmdir(folder)
# Every property of every proxy is documented (the GUI's tooltips).
for group, name in (("sources", "TopoRootImageStackReader"), ("sources", "TopoRootRootPhantom"),
                    ("filters", "TopoRootRootAnalysis"), ("filters", "TopoRootTopologicalSimplification"),
                    ("filters", "TopoRootNestedTopologicalSimplification"),
                    ("filters", "TopoRootRootSkeleton"), ("filters", "TopoRootRootHierarchy"),
                    ("filters", "TopoRootRootTraits"), ("filters", "TopoRootRootWhorls"),
                    ("filters", "TopoRootHierarchyEdits"), ("writers", "TopoRootRSMLWriter")):
    p = pxm.GetPrototypeProxy(group, name)
    it = p.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        prop = it.GetProperty()
        if not prop.GetInformationOnly() and not prop.GetIsInternal():
            doc = prop.GetDocumentation()
            check(doc is not None and doc.GetDescription(), "%s.%s has a tooltip" % (name, it.GetKey()))
        it.Next()
for name, label in (("TopoRootTopologicalSimplification", "TopoRoot Topological Simplification"),
                    ("TopoRootNestedTopologicalSimplification", "TopoRoot Nested Topological Simplification"),
                    ("TopoRootHollowStemFill", "TopoRoot Hollow Stem Fill"),
                    ("TopoRootRootSkeleton", "TopoRoot Root Skeleton"),
                    ("TopoRootRootCycleBreaking", "TopoRoot Root Cycle Breaking"),
                    ("TopoRootRootHierarchy", "TopoRoot Root Hierarchy"),
                    ("TopoRootRootTraits", "TopoRoot Root Traits"),
                    ("TopoRootRootWhorls", "TopoRoot Root Whorls"),
                    ("TopoRootHierarchyEdits", "TopoRoot Hierarchy Edits"),
                    ("TopoRootRootAnalysis", "TopoRoot Root Analysis")):
    p = pxm.GetPrototypeProxy("filters", name)
    check(p is not None and p.GetXMLLabel() == label, "%s is registered as '%s'" % (name, label))
    if p is not None:
        menu = p.GetHints().FindNestedElementByName("ShowInMenu")
        check(menu is not None and menu.GetAttribute("category") == "TopoRoot",
              "%s is in the TopoRoot menu category" % name)



def programmable_image(expression, name, extent):
    """A vtkImageData source computing `expression` (numpy, on x, y, z) as point array `name`."""
    source = ProgrammableSource(OutputDataSetType="vtkImageData")
    source.ScriptRequestInformation = """
from paraview import util
util.SetOutputWholeExtent(self, [0, %d, 0, %d, 0, %d])
""" % tuple(n - 1 for n in extent)
    source.Script = """
import numpy
from vtkmodules.util import numpy_support
x, y, z = numpy.mgrid[0:%d, 0:%d, 0:%d]
values = %s
out = self.GetOutput()
out.SetDimensions(%d, %d, %d)
a = numpy_support.numpy_to_vtk(values.transpose(2, 1, 0).ravel(), deep=True)
a.SetName("%s")
out.GetPointData().SetScalars(a)
""" % (tuple(extent) + (expression,) + tuple(extent) + (name,))
    return source


def check_segmentation_and_skeleton(simplify, seg):
    """The simplification's two outputs, then a skeleton proxy on it; returns the skeleton."""
    check(seg.GetPointData().GetArray("Label") is not None, "segmentation has Label")
    check(seg.GetPointData().GetArray("Edit") is not None, "segmentation has Edit")
    check(seg.GetFieldData().GetAbstractArray("Mode").GetValue(0) == "global", "field data records the mode")
    candidates = servermanager.Fetch(simplify, idx=1)
    check(candidates.GetPointData().GetArray("Candidate") is not None, "candidate map output")
    skeleton = TopoRootRootSkeleton(Input=OutputPort(simplify, 0))  # noqa: F821
    skeleton.Mask = ["POINTS", "Label"]
    skeleton.UpdatePipeline()
    return servermanager.Fetch(skeleton)


def run_generated():
    # A torus through the Betti filter, both connectivities.
    source = programmable_image(
        "(((numpy.hypot(x - 19.5, y - 19.5) - 12) ** 2 + (z - 7.5) ** 2 <= 4.5 ** 2)).astype(numpy.uint8)",
        "Mask", (40, 40, 16))
    betti = TopoRootBettiNumbers(Input=source)  # noqa: F821 (defined by LoadPlugin)
    betti.Scalars = ["POINTS", "Mask"]
    betti.Threshold = 0.5
    betti.Connectivity = 26
    betti.UpdatePipeline()
    table = servermanager.Fetch(betti)
    values = [table.GetValueByName(0, c).ToInt() for c in ("Beta0", "Beta1", "Beta2")]
    check(values == [1, 1, 0], "torus Betti numbers are 1 1 0, got %s" % values)
    check(table.GetFieldData().GetArray("BettiNumbers") is not None, "field data holds BettiNumbers")
    betti.Connectivity = 6
    betti.UpdatePipeline()
    table = servermanager.Fetch(betti)
    values = [table.GetValueByName(0, c).ToInt() for c in ("Beta0", "Beta1", "Beta2")]
    check(values == [1, 1, 0], "torus Betti numbers (6-connected) are 1 1 0, got %s" % values)

    # Two nested tori (the outer one thicker) as level sets 0.5 and 1.5 of
    # one image: both handles go, the shapes stay nested, the table has a
    # row per shape and the total.
    rings = programmable_image(
        "(((numpy.hypot(x - 19.5, y - 19.5) - 12) ** 2 + (z - 7.5) ** 2 <= 4.5 ** 2).astype(numpy.float32)"
        " + ((numpy.hypot(x - 19.5, y - 19.5) - 12) ** 2 + (z - 7.5) ** 2 <= 2.5 ** 2))",
        "Rings", (40, 40, 16))
    nested = TopoRootNestedTopologicalSimplification(Input=rings)  # noqa: F821
    nested.Scalars = ["POINTS", "Rings"]
    nested.Levels = [0.5, 1.5]
    nested.GeometricCost = 0
    nested.UpdatePipeline()
    table = servermanager.Fetch(nested, idx=1)
    check(table.GetNumberOfRows() == 3, "nested table: two shapes and the total")
    after = [table.GetValueByName(r, "b1_after").ToInt() for r in range(2)]
    before = [table.GetValueByName(r, "b1_before").ToInt() for r in range(2)]
    check(before == [1, 1] and after == [0, 0], "nested tori lose their handles (%s -> %s)" % (before, after))
    index = servermanager.Fetch(nested, idx=0).GetPointData().GetArray("NestingIndex")
    check(index is not None and index.GetRange() == (0.0, 2.0), "nesting index output")

    # A grayscale tube (wall 100) with a dark core (40) closed by caps at 60,
    # and beside it a bar (100) joined to the wall by a dim connector (60):
    # hollow fill, simplification (joins the bar) and skeleton by their proxies.
    r = "numpy.hypot(x - 12, y - 12)"
    bar = "(abs(y - 12) <= 1) & (abs(z - 20) <= 1)"
    tube = ("numpy.select([({r} <= 3.5) & (z >= 4) & (z < 36),"
            " ({r} <= 6.5) & (z >= 2) & (z < 38) & ({r} > 3.5),"
            " ({r} <= 3.5) & (z >= 2) & (z < 38),"
            " (x >= 20) & (x <= 27) & {bar},"
            " (x >= 18) & (x <= 19) & {bar}],"
            " [40, 100, 60, 100, 60], 5).astype(numpy.uint8)").format(r=r, bar=bar)
    gray = programmable_image(tube, "Intensity", (32, 24, 40))
    hollow = TopoRootHollowStemFill(Input=gray)  # noqa: F821
    hollow.Scalars = ["POINTS", "Intensity"]
    hollow.ShapeThreshold = 80
    hollow.AutomaticNeighbourhoodThreshold = 0
    hollow.NeighbourhoodThreshold = 50
    hollow.UpdatePipeline()
    filled = servermanager.Fetch(hollow)
    check(filled.GetFieldData().GetArray("VoidsFilled").GetValue(0) == 1, "the tube's hollow is filled")
    simplify = TopoRootTopologicalSimplification(Input=hollow)  # noqa: F821
    simplify.Scalars = ["POINTS", "Intensity"]
    simplify.ShapeThreshold = 80
    simplify.AutomaticNeighbourhoodThreshold = 0
    simplify.NeighbourhoodThreshold = 50
    simplify.AutomaticKernelThreshold = 0
    simplify.KernelThreshold = 90
    simplify.UpdatePipeline()
    seg = servermanager.Fetch(simplify, idx=0)
    fd = seg.GetFieldData()
    before = [int(fd.GetArray("BettiBefore").GetComponent(0, i)) for i in range(3)]
    after = [int(fd.GetArray("BettiAfter").GetComponent(0, i)) for i in range(3)]
    print("generated tube: Betti before", before, "after", after)
    check(before == [2, 0, 0], "tube and bridge arm are two components, got %s" % before)
    check(after == [1, 0, 0], "simplified to one component without handles, got %s" % after)
    lines = check_segmentation_and_skeleton(simplify, seg)
    sfd = lines.GetFieldData()
    check(sfd.GetArray("Components").GetValue(0) == 1, "skeleton of the tube is connected")
    check(sfd.GetArray("Cycles").GetValue(0) == 0, "skeleton has no cycle")
    check(lines.GetNumberOfCells() >= 1 and lines.GetPointData().GetArray("Radius") is not None,
          "skeleton has branches with Radius")

    # The architecture proxies on a skeleton made by a programmable source: a
    # stem (radius 8) with four nodal roots (1.2), each with two laterals (0.4).
    skeleton_source = ProgrammableSource(OutputDataSetType="vtkPolyData")
    skeleton_source.Script = """
import math
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
points, radius, lines = vtkPoints(), vtkFloatArray(), vtkCellArray()
radius.SetName("Radius")
def add(p, r):
    radius.InsertNextValue(r)
    return points.InsertNextPoint(p)
def line(start, d, n, r):
    p0 = points.GetPoint(start)
    ids = [start] + [add([p0[k] + t * d[k] for k in range(3)], r) for t in range(1, n + 1)]
    lines.InsertNextCell(len(ids))
    for i in ids:
        lines.InsertCellPoint(i)
    return ids
stem = [add((0, 0, z), 8.0) for z in range(81)]
lines.InsertNextCell(len(stem))
for i in stem:
    lines.InsertCellPoint(i)
for k in range(4):
    a = k * math.pi / 2
    nodal = line(stem[40], (0.866 * math.cos(a), 0.866 * math.sin(a), 0.5), 100, 1.2)
    for t, side in ((40, 1), (70, -1)):
        line(nodal[t], (-side * math.sin(a), side * math.cos(a), 0), 20, 0.4)
out = self.GetOutput()
out.SetPoints(points)
out.SetLines(lines)
out.GetPointData().AddArray(radius)
"""
    breaking = TopoRootRootCycleBreaking(Input=skeleton_source)  # noqa: F821
    hierarchy = TopoRootRootHierarchy(Input=breaking)  # noqa: F821
    traits = TopoRootRootTraits(Input=hierarchy)  # noqa: F821
    traits.UpdatePipeline()
    tree = servermanager.Fetch(hierarchy)
    per_level = tree.GetFieldData().GetArray("RootsPerLevel")
    counts = [per_level.GetValue(i) for i in range(per_level.GetNumberOfTuples())] if per_level else None
    check(counts == [1, 4, 8], "hierarchy of the generated skeleton: roots per level 1 4 8, got %s" % counts)
    table = servermanager.Fetch(traits, idx=0)
    groups = [table.GetValueByName(r, "group").ToString() for r in range(table.GetNumberOfRows())]
    check(groups == ["stem", "nodal", "lateral 1", "laterals", "all roots"], "traits groups, got %s" % groups)
    system = servermanager.Fetch(traits, idx=2)
    check(system.GetValueByName(0, "root_count").ToInt() == 12, "system table counts 12 roots")

    # One click: a phantom crown through the whole analysis by its proxy.
    analysis = phantom_analysis_proxy(globals())
    analysis.UpdatePipeline()
    levels = servermanager.Fetch(analysis, idx=3)
    rows = {levels.GetValueByName(r, "group").ToString(): r for r in range(levels.GetNumberOfRows())}
    check("nodal" in rows and levels.GetValueByName(rows["nodal"], "count").ToInt() == 6,
          "the analysis of a 6-nodal-root phantom finds 6 nodal roots")
    steps = servermanager.Fetch(analysis, idx=6)
    check(steps.GetNumberOfRows() >= 6, "the analysis logs its steps")
    tree = servermanager.Fetch(analysis, idx=2)
    check(tree.GetCellData().GetArray("LevelColour") is not None, "the hierarchy output is coloured by level")
    check_level_colour_map(analysis, tree)


def check_level_colour_map(analysis, tree):
    """Shown, the hierarchy is coloured by Level with the categorical level
    colours (set by the plugin on load): the same RGB as LevelColour, the
    same as the preset file beside the plugin; the user's settings win."""
    import builtins
    import json
    from paraview.simple import GetActiveViewOrCreate, GetColorTransferFunction, Show
    view = GetActiveViewOrCreate("RenderView")
    shown = Show(OutputPort(analysis, 2), view)
    check(list(shown.ColorArrayName) == ["POINTS", "Level"], "shown, the hierarchy is coloured by Level, got %s"
          % list(shown.ColorArrayName))
    lut = shown.LookupTable
    check(lut is not None and lut.InterpretValuesAsCategories == 1, "the Level colour map is categorical")
    if lut is None:
        return
    annotations = list(lut.Annotations)
    check(annotations[:6] == ["0", "stem", "1", "nodal", "2", "lateral 1"],
          "the Level colour map names the levels, got %s" % annotations[:6])
    indexed = list(lut.IndexedColors)
    level, colour = tree.GetCellData().GetArray("Level"), tree.GetCellData().GetArray("LevelColour")
    seen = set()
    for c in range(tree.GetNumberOfCells()):
        lv = int(level.GetValue(c))
        if lv < 0 or lv in seen:
            continue
        seen.add(lv)
        if str(lv) not in annotations[0::2]:
            check(False, "level %d has no entry in the Level colour map" % lv)
            continue
        slot = annotations[0::2].index(str(lv))
        expected = [colour.GetComponent(c, k) / 255.0 for k in range(3)]
        got = indexed[3 * slot:3 * slot + 3]
        check(builtins.all(abs(a - b) < 1e-3 for a, b in zip(expected, got)),
              "level %d: colour map %s, LevelColour %s" % (lv, got, expected))
    check(len(seen) >= 3, "the phantom's hierarchy has levels 0, 1, 2, got %s" % sorted(seen))
    preset = json.load(open(os.path.join(os.path.dirname(plugin), "TopoRootLevels.json")))[0]
    check(preset["Annotations"] == annotations, "TopoRootLevels.json names the levels as the default map")
    check(builtins.all(abs(a - b) < 1e-3 for a, b in zip(preset["IndexedColors"], indexed))
          and len(preset["IndexedColors"]) == len(indexed), "TopoRootLevels.json has the default map's colours")
    # Settings at ParaView's site-file priority (1; the user's file is higher) override the plugin's.
    from paraview.modules.vtkRemotingServerManager import vtkSMSettings
    from paraview.simple import ResetSession
    vtkSMSettings.GetInstance().AddCollectionFromString(
        '{"array_lookup_tables": {"Level": {"PVLookupTable": {"IndexedColors": [1, 1, 0]}}}}', 1.0)
    ResetSession()
    user = GetColorTransferFunction("Level")
    check(list(user.IndexedColors) == [1, 1, 0], "the user's Level colours win over the plugin's, got %s"
          % list(user.IndexedColors)[:6])


def run_real_data(ct):
    """The root filters on a small crop of the real CT scan."""
    stack = TopoRootImageStackReader(FileName=ct)  # noqa: F821
    crop = ExtractSubset(Input=stack, VOI=[120, 219, 60, 159, 0, 79])
    hollow = TopoRootHollowStemFill(Input=crop)  # noqa: F821
    hollow.Scalars = ["POINTS", "Intensity"]
    hollow.ShapeThreshold = 15
    hollow.AutomaticNeighbourhoodThreshold = 0
    hollow.NeighbourhoodThreshold = 11
    simplify = TopoRootTopologicalSimplification(Input=hollow)  # noqa: F821
    simplify.Scalars = ["POINTS", "Intensity"]
    simplify.ShapeThreshold = 15
    simplify.AutomaticNeighbourhoodThreshold = 0
    simplify.NeighbourhoodThreshold = 11
    simplify.AutomaticKernelThreshold = 0
    simplify.KernelThreshold = 19
    simplify.UpdatePipeline()
    filled = servermanager.Fetch(hollow)
    check(filled.GetFieldData().GetArray("VoidsFilled") is not None, "hollow fill reports VoidsFilled")
    seg = servermanager.Fetch(simplify, idx=0)
    fd = seg.GetFieldData()
    before = [fd.GetArray("BettiBefore").GetComponent(0, i) for i in range(3)]
    after = [fd.GetArray("BettiAfter").GetComponent(0, i) for i in range(3)]
    print("CT crop: Betti before", before, "after", after,
          "cost", fd.GetArray("GeometricCost").GetValue(0))
    check(sum(after) < sum(before), "the crop's topology is simplified")
    lines = check_segmentation_and_skeleton(simplify, seg)
    sfd = lines.GetFieldData()
    print("CT crop skeleton: branches", sfd.GetArray("Branches").GetValue(0),
          "components", sfd.GetArray("Components").GetValue(0), "cycles", sfd.GetArray("Cycles").GetValue(0))
    check(sfd.GetArray("Components").GetValue(0) == after[0], "skeleton components = b0 of the segmentation")
    check(lines.GetPointData().GetArray("Radius") is not None, "skeleton has Radius")


if "--real-data" in sys.argv:
    ct = os.path.join(os.environ.get("TOPOROOT_DATA_DIR", ""), "ct-maize-root-crown")
    if not os.path.isdir(ct):
        print("SKIPPED: real CT data not found at", ct)
        sys.exit(77)
    run_real_data(ct)
else:
    run_generated()
if failures:
    sys.exit(1)
print("plugin test passed")
