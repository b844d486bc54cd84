"""Nested simplification of level sets of an image, as in docs/algorithms.md (Nested shapes).

    PYTHONPATH=build/lib/python3/dist-packages python3 Examples/Python/nested_level_sets.py \
        ../shared/data/volumes/HeadMRVolume.mhd 50 80 110 [nest.vti]

prints one line per shape (Betti numbers before and after) and, with a last
argument ending in .vti, writes the simplified nesting index there.
"""
import sys

import toporoot
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter


def main(path, levels, out=None):
    reader = toporoot.vtkImageStackReader()
    reader.SetFileName(path)
    nested = toporoot.vtkNestedTopologicalSimplification()
    nested.SetInputConnection(reader.GetOutputPort())
    nested.SetNumberOfLevels(len(levels))
    for i, level in enumerate(levels):
        nested.SetLevel(i, level)
    nested.SetStrategy(0)  # beam search, B = 1
    nested.Update()
    table = nested.GetOutputDataObject(1)
    for row in range(table.GetNumberOfRows()):
        value = lambda name: table.GetValueByName(row, name).ToString()  # noqa: E731
        betti = lambda suffix: "/".join(value("b%d_%s" % (k, suffix)) for k in range(3))  # noqa: E731
        print("shape %s: Betti %s -> %s" % (value("shape"), betti("before"), betti("after")))
    if out:
        writer = vtkXMLImageDataWriter()
        writer.SetInputConnection(nested.GetOutputPort(0))
        writer.SetFileName(out)
        writer.Write()


if __name__ == "__main__":
    args = sys.argv[1:]
    out = args.pop() if args and args[-1].endswith(".vti") else None
    main(args[0], [float(a) for a in args[1:]], out)
