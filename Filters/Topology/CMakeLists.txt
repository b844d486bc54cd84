vtk_module_add_module(TopoRoot::FiltersTopology
  CLASSES
    vtkBettiNumbers
    vtkNestedTopologicalSimplification
    vtkTopologicalSimplification)
vtk_module_link(TopoRoot::FiltersTopology PRIVATE toporoot::Core)
