vtk_module_add_module(TopoRoot::IO
  CLASSES
    vtkImageStackReader
    vtkRSMLReader
    vtkRSMLWriter
    vtkTopoRootPLYReader)
vtk_module_link(TopoRoot::IO PRIVATE toporoot::Core ${ITK_LIBRARIES})
vtk_module_include(TopoRoot::IO PRIVATE ${ITK_INCLUDE_DIRS})
if(TOPOROOT_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  vtk_module_compile_options(TopoRoot::IO PRIVATE
    -include "${CMAKE_SOURCE_DIR}/Testing/Fuzz/ItkWithClang.h")
endif()
