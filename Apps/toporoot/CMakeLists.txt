add_executable(toporoot
  AnalysisOptions.cxx
  AnalyzeCommand.cxx
  BatchCommand.cxx
  BettiCommand.cxx
  CsvTable.cxx
  CommandLine.cxx
  DemoCommand.cxx
  HierarchyCommand.cxx
  JsonObject.cxx
  PhantomCommand.cxx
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
