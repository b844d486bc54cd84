vtk_module_add_module(TopoRoot::FiltersRoot
  CLASSES
    vtkHollowStemFill
    vtkRootSkeleton)
vtk_module_link(TopoRoot::FiltersRoot PRIVATE toporoot::Core)
