add_executable(toporoot
  BettiCommand.cxx
  CommandLine.cxx
  DemoCommand.cxx
  Pipeline.cxx
  ResultTable.cxx
  main.cxx)
target_link_libraries(toporoot PRIVATE
  toporoot::Core
  TopoRoot::FiltersTopology
  TopoRoot::IO
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel)
install(TARGETS toporoot RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
