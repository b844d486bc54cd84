vtk_module_add_module(TopoRoot::FiltersTopology
  CLASSES
    vtkBettiNumbers
    vtkNestedTopologicalSimplification
    vtkTopologicalSimplification
  NOWRAP_CLASSES
    vtkTopoRootArrayRange
    vtkTopoRootFieldData
    vtkTopoRootImageInput
    vtkTopoRootProgress
    vtkTopoRootThreads)
vtk_module_link(TopoRoot::FiltersTopology PUBLIC toporoot::Core)
