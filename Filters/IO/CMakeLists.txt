vtk_module_add_module(TopoRoot::IO
  CLASSES
    vtkImageStackReader
    vtkRSMLReader
    vtkRSMLWriter
    vtkTopoRootPLYReader)
vtk_module_link(TopoRoot::IO PRIVATE toporoot::Core ${ITK_LIBRARIES})
vtk_module_include(TopoRoot::IO PRIVATE ${ITK_INCLUDE_DIRS})
