vtk_module_add_module(TopoRoot::FiltersAnalysis
  CLASSES
    vtkRootAnalysis
    vtkRootPhantomSource)
vtk_module_link(TopoRoot::FiltersAnalysis PRIVATE toporoot::Core)
