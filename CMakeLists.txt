cmake_minimum_required(VERSION 3.16)
# C is enabled because ParaView's HDF5 find module compiles C.
project(TopoRoot VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TOPOROOT_CORE_ONLY
  "Build only Filters/Core and its tests (used for the sanitizer build)" OFF)
option(TOPOROOT_USE_PARAVIEW
  "Build against ParaView and its VTK (plugin included); OFF uses a plain VTK" ON)
option(TOPOROOT_SANITIZER_TESTS
  "Add a test that builds and runs the core tests with ASan and UBSan" ON)
option(TOPOROOT_FUZZ
  "Build the libFuzzer targets and their tests (core only, with clang; used for the fuzz build)" OFF)
option(TOPOROOT_FUZZ_CLI
  "With TOPOROOT_FUZZ: also build the VTK modules and the command line, and fuzz the CLI's readers" ON)

include(GNUInstallDirs)
include(CTest)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Installed programs (bin/) and Python modules (lib/python3/dist-packages/toporoot/)
# find the TopoRoot libraries relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../..")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Where tests and benchmarks look for the real data (optional).
set(TOPOROOT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder with the real data sets (tests needing it skip without it)")

add_subdirectory(Filters/Core)

macro(toporoot_find_vtk_and_itk)
  if(TOPOROOT_USE_PARAVIEW)
    find_package(ParaView REQUIRED)
    set(TOPOROOT_VTK_PYTHON_DIR "${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")
  else()
    find_package(VTK REQUIRED)
  endif()
  find_package(ITK REQUIRED COMPONENTS
    ITKCommon ITKIOImageBase ITKIOPNG ITKIOTIFF ITKIOMeta ITKIONRRD ITKIONIFTI)
endmacro()

if(TOPOROOT_CORE_ONLY)
  if(BUILD_TESTING AND TOPOROOT_FUZZ)
    # The fuzz build of the CLI's readers: the VTK modules (not wrapped) and
    # the commands, all built with the fuzzer's instrumentation.
    if(TOPOROOT_FUZZ_CLI)
      toporoot_find_vtk_and_itk()
      include(TopoRootModules)
      add_subdirectory(Apps/toporoot)
    endif()
    add_subdirectory(Testing/Fuzz)
  elseif(BUILD_TESTING)
    add_subdirectory(Testing/Cxx)
  endif()
  return()
endif()

toporoot_find_vtk_and_itk()
include(TopoRootModules)

add_subdirectory(Apps/toporoot)
if(TOPOROOT_USE_PARAVIEW)
  include(TopoRootPlugin)
endif()
add_subdirectory(Examples)
add_subdirectory(Benchmarks)
if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
