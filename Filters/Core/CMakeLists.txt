# toporoot::Core — every algorithm, in plain C++17 (no VTK, no ITK), so it can be
# tested alone and linked into the VTK modules, the CLI and the benchmarks.
add_library(TopoRootCore STATIC
  BettiNumbers.cpp
  ConnectedComponents.cpp
  CurveSkeleton.cpp
  DistanceTransform.cpp
  FileSeries.cpp
  GeometricCost.cpp
  Grid.cpp
  Histogram.cpp
  HollowStemFill.cpp
  LabellingSolver.cpp
  Morphology.cpp
  RootPhantom.cpp
  SimplePoint.cpp
  SimplificationCandidates.cpp
  TopologicalSimplification.cpp
  TopologyGraph.cpp
  TopologyPreservingFront.cpp
)
add_library(toporoot::Core ALIAS TopoRootCore)
configure_file(Version.h.in "${CMAKE_CURRENT_BINARY_DIR}/Version.h" @ONLY)
target_include_directories(TopoRootCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:include/toporoot>)
target_compile_features(TopoRootCore PUBLIC cxx_std_17)
# Linked into shared VTK modules, so position independent.
set_target_properties(TopoRootCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(Threads REQUIRED)
target_link_libraries(TopoRootCore PUBLIC Threads::Threads)

if(NOT TOPOROOT_CORE_ONLY)
  # Same export set as the VTK modules, which link it.
  install(TARGETS TopoRootCore EXPORT TopoRoot
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  install(FILES
    AnalyticShapes.h BettiNumbers.h ConnectedComponents.h CurveSkeleton.h DistanceTransform.h FileSeries.h
    GeometricCost.h Grid.h Histogram.h HollowStemFill.h LabellingSolver.h Morphology.h
    Parallel.h Progress.h RootPhantom.h SimplePoint.h SimplificationCandidates.h TopologicalSimplification.h
    TopologyGraph.h TopologyPreservingFront.h UnionFind.h
    "${CMAKE_CURRENT_BINARY_DIR}/Version.h"
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/toporoot")
endif()

# The simple-point test counts bits; every x86-64 CPU of the last 15 years has
# POPCNT, and without the flag GCC calls a slow generic routine.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mpopcnt TOPOROOT_HAVE_MPOPCNT)
if(TOPOROOT_HAVE_MPOPCNT)
  target_compile_options(TopoRootCore PUBLIC -mpopcnt)
endif()
