# Builds the VTK modules of TopoRoot and their Python wrapping (package `toporoot`).
set(TOPOROOT_MODULE_FILES
  "${CMAKE_SOURCE_DIR}/Filters/Common/vtk.module"
  "${CMAKE_SOURCE_DIR}/Filters/Topology/vtk.module"
  "${CMAKE_SOURCE_DIR}/Filters/Root/vtk.module"
  "${CMAKE_SOURCE_DIR}/Filters/IO/vtk.module"
  "${CMAKE_SOURCE_DIR}/Filters/Analysis/vtk.module")

vtk_module_scan(
  MODULE_FILES      ${TOPOROOT_MODULE_FILES}
  REQUEST_MODULES   TopoRoot::FiltersCommon TopoRoot::FiltersTopology TopoRoot::FiltersRoot TopoRoot::IO
                    TopoRoot::FiltersAnalysis
  PROVIDES_MODULES  TOPOROOT_MODULES
  ENABLE_TESTS      OFF)

# VTK modules are shared libraries, loaded by the CLI, Python and the plugin.
set(BUILD_SHARED_LIBS ON)
vtk_module_build(
  MODULES               ${TOPOROOT_MODULES}
  INSTALL_EXPORT        TopoRoot
  ARCHIVE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION   "${CMAKE_INSTALL_INCLUDEDIR}/toporoot"
  CMAKE_DESTINATION     "${CMAKE_INSTALL_LIBDIR}/cmake/toporoot"
  LIBRARY_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION   "${CMAKE_INSTALL_BINDIR}"
  VERSION               "${PROJECT_VERSION}"
  SOVERSION             "1"
  USE_EXTERNAL          ON)

# The fuzz build needs the modules only.
if(TOPOROOT_FUZZ)
  return()
endif()

# Python: the wrapped modules go to <build>/lib/python3/dist-packages/toporoot,
# next to a hand-written __init__.py that re-exports every class.
set(TOPOROOT_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
vtk_module_wrap_python(
  MODULES             ${TOPOROOT_MODULES}
  TARGET              TopoRoot::Python
  WRAPPED_MODULES     TOPOROOT_WRAPPED_MODULES
  INSTALL_EXPORT      TopoRootPython
  PYTHON_PACKAGE      "toporoot"
  MODULE_DESTINATION  "${TOPOROOT_PYTHON_DESTINATION}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/toporoot"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)
add_subdirectory("${CMAKE_SOURCE_DIR}/Wrapping/Python" "${CMAKE_BINARY_DIR}/Wrapping/Python")

# The CMake package: <prefix>/lib/cmake/toporoot/TopoRootConfig.cmake.
include(CMakePackageConfigHelpers)
configure_file("${CMAKE_SOURCE_DIR}/cmake/TopoRootConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/TopoRootConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/TopoRootConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/TopoRootConfig.cmake" "${CMAKE_BINARY_DIR}/TopoRootConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/toporoot")
