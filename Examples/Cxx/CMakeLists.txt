# A VTK application embedding the TopoRoot filters like any VTK module. Built
# inside the TopoRoot tree, or on its own against an installed TopoRoot:
#   cmake -S Examples/Cxx -B example -DTopoRoot_DIR=<prefix>/lib/cmake/toporoot
if(NOT TARGET TopoRoot::FiltersTopology)
  cmake_minimum_required(VERSION 3.16)
  project(TopoRootExample LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  find_package(TopoRoot REQUIRED)
endif()
add_executable(toporoot-example-betti BettiOfImage.cxx)
target_link_libraries(toporoot-example-betti PRIVATE
  TopoRoot::FiltersTopology TopoRoot::IO VTK::CommonCore VTK::CommonDataModel)
