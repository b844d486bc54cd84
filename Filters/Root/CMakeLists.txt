vtk_module_add_module(TopoRoot::FiltersRoot
  CLASSES
    vtkHollowStemFill
    vtkRootCycleBreaking
    vtkRootHierarchy
    vtkRootHierarchyEdits
    vtkRootSkeleton
    vtkRootSkeletonData
    vtkRootTraits
    vtkRootWhorls)
# Public: vtkRootSkeletonData.h hands out the core's skeleton and hierarchy types.
vtk_module_link(TopoRoot::FiltersRoot PUBLIC toporoot::Core)
