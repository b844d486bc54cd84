"""Small conveniences for using the filters from Python and NumPy."""


def _python_value(variant):
    if variant.IsFloat() or variant.IsDouble():
        return variant.ToDouble()
    if variant.IsNumeric():
        return variant.ToLongLong()
    return variant.ToString()


def table_row(table, row=0):
    """Returns one row of a vtkTable as a {column name: value} dict."""
    return {table.GetColumnName(c): _python_value(table.GetValue(row, c))
            for c in range(table.GetNumberOfColumns())}


def image_from_array(array, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), name="Intensity"):
    """Wraps a 3D NumPy array indexed [x, y, z] as a vtkImageData with one point array.

    The values are copied, so the array may be freed afterwards.
    """
    import numpy
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonDataModel import vtkImageData

    array = numpy.asarray(array)
    if array.ndim != 3:
        raise ValueError("image_from_array needs a 3D array, got %d dimensions" % array.ndim)
    image = vtkImageData()
    image.SetDimensions(*array.shape)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    # VTK stores x fastest: Fortran order of an [x, y, z] array.
    flat = numpy.ascontiguousarray(array.transpose(2, 1, 0)).ravel()
    vtk_array = numpy_support.numpy_to_vtk(flat, deep=True)
    vtk_array.SetName(name)
    image.GetPointData().SetScalars(vtk_array)
    return image
