"""The ParaView plugin in pvpython: proxy definitions and a run on a torus.

usage: pvpython test_plugin.py <path to TopoRoot.so>
"""
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, ProgrammableSource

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
reader = pxm.GetPrototypeProxy("sources", "TopoRootImageStackReader")
check(reader is not None and reader.GetXMLLabel() == "TopoRoot Image Stack Reader",
      "reader proxy is registered")
for name, label in (("TopoRootTopologicalSimplification", "TopoRoot Topological Simplification"),
                    ("TopoRootHollowStemFill", "TopoRoot Hollow Stem Fill"),
                    ("TopoRootRootSkeleton", "TopoRoot Root Skeleton")):
    p = pxm.GetPrototypeProxy("filters", name)
    check(p is not None and p.GetXMLLabel() == label, "%s is registered as '%s'" % (name, label))
    if p is not None:
        menu = p.GetHints().FindNestedElementByName("ShowInMenu")
        check(menu is not None and menu.GetAttribute("category") == "TopoRoot",
              "%s is in the TopoRoot menu category" % name)

# A torus voxelised by a programmable source, through the plugin's filter.
source = ProgrammableSource(OutputDataSetType="vtkImageData")
source.ScriptRequestInformation = """
from paraview import util
util.SetOutputWholeExtent(self, [0, 39, 0, 39, 0, 15])
"""
source.Script = """
import numpy
from vtkmodules.util import numpy_support
x, y, z = numpy.mgrid[0:40, 0:40, 0:16]
rho = numpy.hypot(x - 19.5, y - 19.5) - 12
mask = (rho ** 2 + (z - 7.5) ** 2 <= 4.5 ** 2).astype(numpy.uint8)
out = self.GetOutput()
out.SetDimensions(40, 40, 16)
a = numpy_support.numpy_to_vtk(mask.transpose(2, 1, 0).ravel(), deep=True)
a.SetName("Mask")
out.GetPointData().SetScalars(a)
"""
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

# Both root filters on a small crop of the real CT scan (skipped without the data).
import os  # noqa: E402
from paraview.simple import ExtractSubset, OutputPort  # noqa: E402

data = os.environ.get("TOPOROOT_DATA_DIR", "")
ct = os.path.join(data, "ct-maize-root-crown")
if os.path.isdir(ct):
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
    check(seg.GetPointData().GetArray("Label") is not None, "segmentation has Label")
    check(seg.GetPointData().GetArray("Edit") is not None, "segmentation has Edit")
    check(fd.GetAbstractArray("Mode").GetValue(0) == "global", "field data records the mode")
    candidates = servermanager.Fetch(simplify, idx=1)
    check(candidates.GetPointData().GetArray("Candidate") is not None, "candidate map output")
    skeleton = TopoRootRootSkeleton(Input=OutputPort(simplify, 0))  # noqa: F821
    skeleton.Mask = ["POINTS", "Label"]
    skeleton.UpdatePipeline()
    lines = servermanager.Fetch(skeleton)
    sfd = lines.GetFieldData()
    print("CT crop skeleton: branches", sfd.GetArray("Branches").GetValue(0),
          "components", sfd.GetArray("Components").GetValue(0), "cycles", sfd.GetArray("Cycles").GetValue(0))
    check(sfd.GetArray("Components").GetValue(0) == after[0], "skeleton components = b0 of the segmentation")
    check(lines.GetPointData().GetArray("Radius") is not None, "skeleton has Radius")
else:
    print("SKIPPED part: real CT data not found at", ct)

if failures:
    sys.exit(1)
print("plugin test passed")
