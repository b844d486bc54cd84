# A VTK application embedding the TopoRoot filters like any VTK module.
add_executable(toporoot-example-betti BettiOfImage.cxx)
target_link_libraries(toporoot-example-betti PRIVATE
  TopoRoot::FiltersTopology TopoRoot::IO VTK::CommonCore VTK::CommonDataModel)
