# toporoot::Core — every algorithm, in plain C++17 (no VTK, no ITK; Eigen for
# linear algebra, Qhull for hulls, zlib for the image checks, nlohmann-json for the edits file), so it can be tested alone and linked into the VTK
# modules, the CLI and the benchmarks.
add_library(TopoRootCore STATIC
  # Common
  Common/CsvText.cpp
  Common/DistanceTransform.cpp
  Common/Grid.cpp
  Common/KernelDensity.cpp
  Common/MaskedValues.cpp
  Common/SampleFingerprint.cpp
  Common/Morphology.cpp
  Common/StrictNumbers.cpp
  # Topology
  Topology/BettiNumbers.cpp
  Topology/ConnectedComponents.cpp
  Topology/SimplePoint.cpp
  Topology/TopologyPreservingFront.cpp
  Topology/VoxelCycles.cpp
  # Segmentation
  Segmentation/Histogram.cpp
  Segmentation/HollowStemFill.cpp
  Segmentation/ThresholdPlateau.cpp
  # Simplification
  Simplification/BridgeCandidates.cpp
  Simplification/ConstrainedLabelling.cpp
  Simplification/ExactSolver.cpp
  Simplification/GeometricCost.cpp
  Simplification/LabellingProblem.cpp
  Simplification/LabellingSolver.cpp
  Simplification/LocalSearch.cpp
  Simplification/NestedSearch.cpp
  Simplification/NestedSimplification.cpp
  Simplification/PieceDecomposition.cpp
  Simplification/PieceState.cpp
  Simplification/SimplificationCandidates.cpp
  Simplification/TopologicalSimplification.cpp
  Simplification/TopologyGraph.cpp
  # Skeleton
  Skeleton/CurveSkeleton.cpp
  Skeleton/PointGraph.cpp
  Skeleton/RootSkeleton.cpp
  Skeleton/SkeletonBranches.cpp
  Skeleton/SkeletonGraph.cpp
  Skeleton/SkeletonTips.cpp
  # Architecture
  Architecture/AnalysisWarnings.cpp
  Architecture/ConvexHull.cpp
  Architecture/CycleBreaking.cpp
  Architecture/HierarchyEdits.cpp
  Architecture/HierarchyEditsFile.cpp
  Architecture/RootContinuation.cpp
  Architecture/RootCrossings.cpp
  Architecture/RootHierarchy.cpp
  Architecture/RootTraits.cpp
  Architecture/RootWhorls.cpp
  Architecture/SoilPlane.cpp
  Architecture/StemAxis.cpp
  Architecture/StemDetection.cpp
  # Synthetic
  Synthetic/PlantRootSystem.cpp
  Synthetic/RootDrafts.cpp
  Synthetic/RootPhantom.cpp
  Synthetic/RootRasterizer.cpp
  Synthetic/SyntheticRootSystem.cpp
  # Formats
  Formats/FileSeries.cpp
  Formats/InflatedSize.cpp
  Formats/TiffFileCheck.cpp
  Formats/TopoRootPly.cpp
  Formats/VolumeFileChecks.cpp
  Formats/XmlNesting.cpp
)
add_library(toporoot::Core ALIAS TopoRootCore)
configure_file(Common/Version.h.in "${CMAKE_CURRENT_BINARY_DIR}/Version.h" @ONLY)
# One folder per stage of the pipeline, in layers: a folder includes only its
# own headers and those of the folders it builds on (docs/architecture.md;
# checked by the test core.layers). Headers are included by name.
set(TOPOROOT_CORE_STAGES
  Common Topology Segmentation Simplification Skeleton Architecture Synthetic Formats)
foreach(_stage IN LISTS TOPOROOT_CORE_STAGES)
  target_include_directories(TopoRootCore PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${_stage}>)
endforeach()
target_include_directories(TopoRootCore PUBLIC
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
# nlohmann-json (header only, in .cpp files only): the edits file (the CLI uses it too).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(TopoRootCore PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_link_libraries(TopoRootCore PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)

if(NOT TOPOROOT_CORE_ONLY OR TOPOROOT_FUZZ)
  # Same export set as the VTK modules, which link it (the fuzz build has them too).
  install(TARGETS TopoRootCore EXPORT TopoRoot
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  # The public interface: algorithms and what their declarations need (the
  # test core.layers checks that every header an installed one includes is
  # installed too). Test fixtures (AnalyticShapes.h) and the demo's phantom
  # (RootPhantom.h) stay out, as do the solver's internal units.
  install(FILES
    Common/DistanceTransform.h Common/Grid.h Common/Morphology.h Common/Parallel.h Common/Progress.h
    Common/UnionFind.h Common/ScalarField.h Common/MaskedValues.h Common/SparseVoxelMap.h Common/VoxelArray.h Common/VoxelBits.h
    Topology/BettiNumbers.h Topology/ConnectedComponents.h Topology/SimplePoint.h
    Topology/TopologyPreservingFront.h
    Segmentation/Histogram.h Segmentation/HollowStemFill.h
    Simplification/ConstrainedLabelling.h Simplification/GeometricCost.h
    Simplification/LabellingProblem.h Simplification/LabellingSolver.h Simplification/NestedSearch.h
    Simplification/NestedSimplification.h Simplification/SimplificationCandidates.h
    Simplification/TopologicalSimplification.h Simplification/TopologyGraph.h
    Skeleton/CurveSkeleton.h Skeleton/PointGraph.h Skeleton/RootSkeleton.h
    Skeleton/SkeletonBranches.h
    Architecture/ConvexHull.h Architecture/CycleBreaking.h Architecture/HierarchyEdits.h Architecture/HierarchyEditsFile.h
    Architecture/RootHierarchy.h
    Architecture/RootTraits.h Architecture/StemDetection.h
    Architecture/RootWhorls.h Architecture/SoilPlane.h Architecture/StemAxis.h
    Architecture/RootCrossings.h Architecture/RootContinuation.h
    Synthetic/RootRasterizer.h Synthetic/SyntheticRootSystem.h
    Formats/FileSeries.h Formats/TopoRootPly.h
    Common/SampleFingerprint.h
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
