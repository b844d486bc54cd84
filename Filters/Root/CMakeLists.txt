vtk_module_add_module(TopoRoot::FiltersRoot
  CLASSES
    vtkHollowStemFill
    vtkRootCycleBreaking
    vtkRootHierarchy
    vtkRootSkeleton
    vtkRootSkeletonData
    vtkRootTraits)
vtk_module_link(TopoRoot::FiltersRoot PRIVATE toporoot::Core)
