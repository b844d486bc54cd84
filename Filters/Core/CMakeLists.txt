# toporoot::Core — every algorithm, in plain C++17 (no VTK, no ITK; Eigen for
# linear algebra, Qhull for hulls, zlib for the image checks), so it can be tested alone and linked into the VTK
# modules, the CLI and the benchmarks.
add_library(TopoRootCore STATIC
  AnalysisWarnings.cpp
  BettiNumbers.cpp
  BridgeCandidates.cpp
  ConnectedComponents.cpp
  ConstrainedLabelling.cpp
  ConvexHull.cpp
  CsvText.cpp
  CycleBreaking.cpp
  CurveSkeleton.cpp
  DistanceTransform.cpp
  MaskedValues.cpp
  FileSeries.cpp
  GeometricCost.cpp
  Grid.cpp
  ExactSolver.cpp
  Histogram.cpp
  HollowStemFill.cpp
  InflatedSize.cpp
  LabellingProblem.cpp
  LabellingSolver.cpp
  LocalSearch.cpp
  Morphology.cpp
  NestedSearch.cpp
  NestedSimplification.cpp
  PieceDecomposition.cpp
  PieceState.cpp
  PlantRootSystem.cpp
  PointGraph.cpp
  RootContinuation.cpp
  RootDrafts.cpp
  RootCrossings.cpp
  RootHierarchy.cpp
  RootPhantom.cpp
  RootRasterizer.cpp
  RootSkeleton.cpp
  RootTraits.cpp
  SimplePoint.cpp
  SimplificationCandidates.cpp
  SkeletonBranches.cpp
  SkeletonGraph.cpp
  SkeletonTips.cpp
  StemDetection.cpp
  StrictNumbers.cpp
  SyntheticRootSystem.cpp
  ThresholdPlateau.cpp
  TiffFileCheck.cpp
  TopologicalSimplification.cpp
  TopoRootPly.cpp
  TopologyGraph.cpp
  TopologyPreservingFront.cpp
  VoxelCycles.cpp
  VolumeFileChecks.cpp
  XmlNesting.cpp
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
# zlib (already in every process through ITK, VTK and libpng): the image
# checks inflate compressed data to compare it with its header.
find_package(ZLIB REQUIRED)
target_link_libraries(TopoRootCore PRIVATE ZLIB::ZLIB)
# Qhull (reentrant C library): the convex hull's volume.
find_package(Qhull REQUIRED)
target_link_libraries(TopoRootCore PRIVATE Qhull::qhull_r)
# Eigen (header only, in .cpp files only): Core's linear algebra.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(TopoRootCore PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)

if(NOT TOPOROOT_CORE_ONLY OR TOPOROOT_FUZZ)
  # Same export set as the VTK modules, which link it (the fuzz build has them too).
  install(TARGETS TopoRootCore EXPORT TopoRoot
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  # The public interface: algorithms and what their declarations need. Test
  # fixtures (AnalyticShapes.h) and the demo's phantom (RootPhantom.h) stay
  # out, as do the solver's internal units.
  install(FILES
    BettiNumbers.h ConnectedComponents.h ConvexHull.h CurveSkeleton.h CycleBreaking.h
    DistanceTransform.h FileSeries.h PointGraph.h RootHierarchy.h RootSkeleton.h RootTraits.h
    RootRasterizer.h SkeletonBranches.h StemDetection.h SyntheticRootSystem.h TopoRootPly.h
    GeometricCost.h Grid.h Histogram.h HollowStemFill.h LabellingProblem.h LabellingSolver.h
    Morphology.h ConstrainedLabelling.h NestedSearch.h NestedSimplification.h Parallel.h Progress.h SimplePoint.h SimplificationCandidates.h
    TopologicalSimplification.h TopologyGraph.h TopologyPreservingFront.h UnionFind.h
    "${CMAKE_CURRENT_BINARY_DIR}/Version.h"
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/toporoot")
endif()

# The simple-point test counts bits; every x86-64 CPU of the last 15 years has
# POPCNT, and without the flag GCC calls a slow generic routine. Private: our
# own targets that inline SimplePoint.h (tests, benchmarks) add it themselves
# (toporoot_use_popcnt), and installed headers make no demand on consumers.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mpopcnt TOPOROOT_HAVE_MPOPCNT)
function(toporoot_use_popcnt target)
  if(TOPOROOT_HAVE_MPOPCNT)
    target_compile_options(${target} PRIVATE -mpopcnt)
  endif()
endfunction()
toporoot_use_popcnt(TopoRootCore)
