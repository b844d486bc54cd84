# Every command in a static library, so that the fuzz targets (Testing/Fuzz)
# run the command line in-process; the program is main.cxx around it.
add_library(toporoot_cli STATIC
  AnalysisOptions.cxx
  AnalyzeCommand.cxx
  BatchCommand.cxx
  BatchSamples.cxx
  BatchTables.cxx
  BettiCommand.cxx
  CommandDispatch.cxx
  CommandLine.cxx
  CsvTable.cxx
  DemoCommand.cxx
  FieldText.cxx
  HierarchyCommand.cxx
  HugePages.cxx
  JsonObject.cxx
  NestedCommand.cxx
  OutputFiles.cxx
  PhantomCommand.cxx
  Pipeline.cxx
  ResultTable.cxx
  SimplifyCommand.cxx
  SkeletonCommand.cxx
  ThresholdSweep.cxx
  TraitColumns.cxx)
target_include_directories(toporoot_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# nlohmann-json: every JSON the CLI writes (summary.json, --format json).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(toporoot_cli PUBLIC
  toporoot::Core
  TopoRoot::FiltersCommon
  TopoRoot::FiltersRoot
  TopoRoot::FiltersAnalysis
  TopoRoot::FiltersTopology
  TopoRoot::IO
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::IOXML
  nlohmann_json::nlohmann_json)
add_executable(toporoot main.cxx)
target_link_libraries(toporoot PRIVATE toporoot_cli)
install(TARGETS toporoot RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
