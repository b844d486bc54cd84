"""Reading a 3D image into numpy as a Python user would: a folder of slices
through scikit-image, a .vti or .mhd file through VTK."""
import glob
import os

import numpy as np


def read_volume(path, array=None):
    """The image as a (z, y, x) numpy array; `array` names a point array of a
    VTK file (default: its active scalars)."""
    if os.path.isdir(path):
        from skimage import io
        files = sorted(glob.glob(os.path.join(path, "*.png")) + glob.glob(os.path.join(path, "*.tif")))
        return np.stack([io.imread(f) for f in files])
    from vtkmodules.util.numpy_support import vtk_to_numpy
    if path.endswith(".vti"):
        from vtkmodules.vtkIOXML import vtkXMLImageDataReader as Reader
    elif path.endswith((".mhd", ".mha")):
        from vtkmodules.vtkIOImage import vtkMetaImageReader as Reader
    elif path.endswith(".vtk"):
        from vtkmodules.vtkIOLegacy import vtkStructuredPointsReader as Reader
    else:
        raise ValueError("read_volume reads slice folders, .vti, .mhd/.mha and legacy .vtk, not " + path)
    reader = Reader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    if nx * ny * nz <= 1:
        raise ValueError("cannot read " + path)
    data = image.GetPointData()
    values = (data.GetArray(array) if array else None) or data.GetScalars()
    return vtk_to_numpy(values).reshape(nz, ny, nx)
