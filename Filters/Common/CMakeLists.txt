# Helpers of the VTK adapters, not filters: nothing here is wrapped.
vtk_module_add_module(TopoRoot::FiltersCommon
  NOWRAP_CLASSES
    vtkTopoRootArrayRange
    vtkTopoRootFieldData
    vtkTopoRootImageInput
    vtkTopoRootProgress
    vtkTopoRootRequest
    vtkTopoRootThreads
  HEADERS
    vtkTopoRootTable.h)
vtk_module_link(TopoRoot::FiltersCommon PUBLIC toporoot::Core)
