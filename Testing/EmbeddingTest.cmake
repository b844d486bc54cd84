# An installed TopoRoot as a user meets it: `cmake --install` into a fresh
# prefix, Examples/Cxx configured and built as a separate CMake project with
# find_package(TopoRoot), run on an image made by the installed CLI, and the
# installed plugin found by pvpython through PV_PLUGIN_PATH.
#   cmake -DBUILD=<build dir> -DSOURCE=<source dir> -DWORK=<scratch dir> -DGENERATOR=Ninja -P EmbeddingTest.cmake
foreach(v BUILD SOURCE WORK GENERATOR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${prefix}")
if(EXISTS "${prefix}/include/toporoot/AnalyticShapes.h" OR EXISTS "${prefix}/include/toporoot/RootPhantom.h")
  message(FATAL_ERROR "test fixtures were installed")
endif()
run("${CMAKE_COMMAND}" -S "${SOURCE}/Examples/Cxx" -B "${WORK}/example" -G "${GENERATOR}"
  -DCMAKE_BUILD_TYPE=Release "-DTopoRoot_DIR=${prefix}/lib/cmake/toporoot")
run("${CMAKE_COMMAND}" --build "${WORK}/example")

# An image from the installed CLI: one whorl of six nodal roots, no laterals.
run("${prefix}/bin/toporoot" phantom --out "${WORK}/phantom" --whorls 1 --nodal 6 --max-level 1
  --nodal-length 3,4 --no-progress --format csv)
run("${WORK}/example/toporoot-example-betti" "${WORK}/phantom/image.vti" 0)
if(NOT run_output MATCHES "Beta0 = 1\n")
  message(FATAL_ERROR "the example did not find one component: ${run_output}")
endif()
message(STATUS "example: ${run_output}")

find_program(PVPYTHON pvpython)
if(NOT PVPYTHON)
  message(FATAL_ERROR "pvpython is not installed, so the installed plugin cannot be checked")
endif()
file(GLOB plugin_dirs "${prefix}/lib/paraview-*/plugins/TopoRoot")
if(NOT plugin_dirs)
  message(FATAL_ERROR "no plugin installed under ${prefix}/lib/paraview-*/plugins/TopoRoot")
endif()
list(GET plugin_dirs 0 plugin_dir)
set(ENV{PV_PLUGIN_PATH} "${plugin_dir}")
run("${PVPYTHON}" --force-offscreen-rendering -c
  "from paraview.simple import *\nLoadDistributedPlugin('TopoRoot', remote=False, ns=globals())\nprint('plugin', TopoRootRootAnalysis)")
if(NOT run_output MATCHES "plugin")
  message(FATAL_ERROR "pvpython did not load the installed plugin: ${run_output}")
endif()
