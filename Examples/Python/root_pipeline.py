"""Example: the TopoRoot pipeline, as plain VTK filters from Python.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Examples/Python/root_pipeline.py <image or slice directory> S N K [out_prefix]

Reads the image, fills hollow stems, simplifies the topology of {I >= S} with
candidates between N and K, skeletonises the result, breaks its cycles, labels
the hierarchy, computes the traits and prints what each step found. With
out_prefix, writes <out_prefix>-segmentation.vti, <out_prefix>-skeleton.vtp,
<out_prefix>-hierarchy.vtp and <out_prefix>.rsml.
"""
import sys

import toporoot


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    values = [a.GetComponent(0, i) for i in range(a.GetNumberOfComponents())]
    return "/".join("%g" % v for v in values)


def main(path, s, n, k, out_prefix=None):
    reader = toporoot.vtkImageStackReader()
    reader.SetFileName(path)

    hollow = toporoot.vtkHollowStemFill()
    hollow.SetInputConnection(reader.GetOutputPort())
    hollow.SetShapeThreshold(s)
    hollow.AutomaticNeighbourhoodThresholdOff()
    hollow.SetNeighbourhoodThreshold(n)

    simplify = toporoot.vtkTopologicalSimplification()
    simplify.SetInputConnection(hollow.GetOutputPort())
    simplify.SetShapeThreshold(s)
    simplify.AutomaticNeighbourhoodThresholdOff()
    simplify.SetNeighbourhoodThreshold(n)
    simplify.AutomaticKernelThresholdOff()
    simplify.SetKernelThreshold(k)

    skeleton = toporoot.vtkRootSkeleton()
    skeleton.SetInputConnection(simplify.GetOutputPort(0))
    skeleton.SetInputArrayToProcess(0, 0, 0, 0, "Label")

    breaking = toporoot.vtkRootCycleBreaking()
    breaking.SetInputConnection(skeleton.GetOutputPort())
    hierarchy = toporoot.vtkRootHierarchy()
    hierarchy.SetInputConnection(breaking.GetOutputPort())
    traits = toporoot.vtkRootTraits()
    traits.SetInputConnection(hierarchy.GetOutputPort())
    traits.SetSegmentationConnection(simplify.GetOutputPort(0))
    # VTK reports a failed step (a shape that is no root system has no stem,
    # say) through its error event; keep the first message to print it.
    problems = []
    for algorithm in (breaking, hierarchy, traits):
        algorithm.AddObserver("ErrorEvent", lambda caller, event: problems.append(caller.GetClassName()))
    traits.Update()

    seg = simplify.GetOutput(0)
    skel = skeleton.GetOutput()
    print("hollow fill: %s voids, %s voxels raised to S" % (
        field(hollow.GetOutput(), "VoidsFilled"), field(hollow.GetOutput(), "VoxelsChanged")))
    print("simplification: Betti %s -> %s, geometric cost %s" % (
        field(seg, "BettiBefore"), field(seg, "BettiAfter"), field(seg, "GeometricCost")))
    print("skeleton: %s branches, %s components, %s cycles, total length %s" % (
        field(skel, "Branches"), field(skel, "Components"), field(skel, "Cycles"),
        field(skel, "TotalLength")))
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter

    def write(writer, data, suffix):
        if out_prefix:
            writer.SetInputData(data)
            writer.SetFileName(out_prefix + suffix)
            writer.SetDataModeToBinary()  # appended data is unreadable on Debian 12 (expat)
            writer.Write()

    write(vtkXMLImageDataWriter(), seg, "-segmentation.vti")
    write(vtkXMLPolyDataWriter(), skel, "-skeleton.vtp")
    if problems:
        print("architecture: %s failed (see the message above); is this a root system?" % problems[0])
        return
    print("cycle breaking: kept 1 of %s components, broke %s cycles" % (
        field(breaking.GetOutput(), "ComponentsBefore"), field(breaking.GetOutput(), "CyclesBefore")))
    levels = traits.GetOutputDataObject(0)
    for row in range(levels.GetNumberOfRows()):
        count = levels.GetValueByName(row, "count").ToInt()
        print("  %-10s %4d roots, average length %.1f" % (
            levels.GetValueByName(row, "group").ToString(), count,
            levels.GetValueByName(row, "total_length").ToDouble() / max(1, count)))
    write(vtkXMLPolyDataWriter(), hierarchy.GetOutput(), "-hierarchy.vtp")
    if out_prefix:
        rsml = toporoot.vtkRSMLWriter()
        rsml.SetInputConnection(hierarchy.GetOutputPort())
        rsml.SetFileName(out_prefix + ".rsml")
        rsml.Write()

if __name__ == "__main__":
    if len(sys.argv) not in (5, 6):
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]),
         sys.argv[5] if len(sys.argv) == 6 else None)
