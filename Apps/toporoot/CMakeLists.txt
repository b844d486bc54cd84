add_executable(toporoot
  BettiCommand.cxx
  CommandLine.cxx
  DemoCommand.cxx
  HierarchyCommand.cxx
  Pipeline.cxx
  ResultTable.cxx
  SimplifyCommand.cxx
  SkeletonCommand.cxx
  main.cxx)
target_link_libraries(toporoot PRIVATE
  toporoot::Core
  TopoRoot::FiltersRoot
  TopoRoot::FiltersAnalysis
  TopoRoot::FiltersTopology
  TopoRoot::IO
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::IOXML)
install(TARGETS toporoot RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
