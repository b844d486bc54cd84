"""Example: the TopoRoot pipeline so far, as plain VTK filters from Python.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Examples/Python/root_pipeline.py <image or slice directory> S N K [out_prefix]

Reads the image, fills hollow stems, simplifies the topology of {I >= S} with
candidates between N and K, skeletonises the result and prints what each step
found. With out_prefix, writes <out_prefix>-segmentation.vti and
<out_prefix>-skeleton.vtp.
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
    skeleton.Update()

    seg = simplify.GetOutput(0)
    skel = skeleton.GetOutput()
    print("hollow fill: %s voids, %s voxels raised to S" % (
        field(hollow.GetOutput(), "VoidsFilled"), field(hollow.GetOutput(), "VoxelsChanged")))
    print("simplification: Betti %s -> %s, geometric cost %s" % (
        field(seg, "BettiBefore"), field(seg, "BettiAfter"), field(seg, "GeometricCost")))
    print("skeleton: %s branches, %s components, %s cycles, total length %s" % (
        field(skel, "Branches"), field(skel, "Components"), field(skel, "Cycles"),
        field(skel, "TotalLength")))

    if out_prefix:
        from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter
        for writer, data, suffix in ((vtkXMLImageDataWriter(), seg, "-segmentation.vti"),
                                     (vtkXMLPolyDataWriter(), skel, "-skeleton.vtp")):
            writer.SetInputData(data)
            writer.SetFileName(out_prefix + suffix)
            writer.SetDataModeToBinary()  # appended data is unreadable on Debian 12 (expat)
            writer.Write()


if __name__ == "__main__":
    if len(sys.argv) not in (5, 6):
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]),
         sys.argv[5] if len(sys.argv) == 6 else None)
