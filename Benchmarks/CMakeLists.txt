# Speed and memory harness: prints one JSON line per measurement. Never part
# of the tests (no timing is asserted anywhere); run Benchmarks/run.sh.
add_executable(toporoot-bench
  BenchmarkMain.cxx
  Measurement.cxx)
target_link_libraries(toporoot-bench PRIVATE
  toporoot::Core
  TopoRoot::IO
  VTK::CommonCore
  VTK::CommonDataModel)
target_compile_definitions(toporoot-bench PRIVATE
  TOPOROOT_DEFAULT_DATA_DIR="${TOPOROOT_DATA_DIR}")
toporoot_use_popcnt(toporoot-bench)
