"""Example: Betti numbers of a thresholded image from pvpython or Python.

    pvpython betti_of_image.py <image or slice directory> <threshold> [plugin]

With a plugin path (build/lib/paraview-5.11/plugins/TopoRoot/TopoRoot.so) the
ParaView proxies are used, as in the GUI; without one, the `toporoot` Python
package (on PYTHONPATH) runs the same VTK filters directly.
"""
import sys


def with_plugin(path, threshold, plugin):
    from paraview import servermanager
    from paraview.simple import LoadPlugin
    LoadPlugin(plugin, remote=False, ns=globals())
    reader = TopoRootImageStackReader(FileName=path)  # noqa: F821
    reader.UpdatePipeline()  # so that the filter's Scalars default to the image's array
    betti = TopoRootBettiNumbers(Input=reader, Threshold=threshold)  # noqa: F821
    return servermanager.Fetch(betti)


def with_package(path, threshold):
    import toporoot
    reader = toporoot.vtkImageStackReader()
    reader.SetFileName(path)
    betti = toporoot.vtkBettiNumbers()
    betti.SetThreshold(threshold)
    betti.SetInputConnection(reader.GetOutputPort())
    betti.Update()
    return betti.GetOutput()


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    path, threshold = sys.argv[1], float(sys.argv[2])
    table = with_plugin(path, threshold, sys.argv[3]) if len(sys.argv) == 4 \
        else with_package(path, threshold)
    for column in ("Beta0", "Beta1", "Beta2", "EulerCharacteristic"):
        print(column, "=", table.GetValueByName(0, column).ToInt())
