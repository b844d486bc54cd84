# libFuzzer targets of every input the project parses without VTK: the
# TopoRoot PLY skeleton and annotations (through the architecture stage),
# the image header checks that guard ITK, VTK and libpng, the XML nesting
# scan, CSV, strict numbers and command-line options. Built in a nested
# clang build (TOPOROOT_FUZZ, core only) with ASan and UBSan; each target
# runs TOPOROOT_FUZZ_SECONDS on its seed corpus (Testing/Fuzz/corpus/<name>)
# as a ctest test. Benchmarks/fuzz.sh runs them longer.
set(TOPOROOT_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs as a test")
set(_targets ply image_headers xml_nesting csv numbers cli_options)
foreach(_name IN LISTS _targets)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE toporoot::Core)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  set(_corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus-${_name}")
  # Found inputs go to a scratch corpus; the seeds in the source tree stay.
  add_test(NAME fuzz.${_name}
    COMMAND "${CMAKE_COMMAND}" -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1
      $<TARGET_FILE:fuzz_${_name}> -max_total_time=${TOPOROOT_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10
      -max_len=65536 -print_final_stats=1 "${_corpus}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name}")
  set_tests_properties(fuzz.${_name} PROPERTIES TIMEOUT 900)
  file(MAKE_DIRECTORY "${_corpus}")
endforeach()
# The command line's parser is the CLI's own file, which needs nothing else.
target_sources(fuzz_cli_options PRIVATE "${CMAKE_SOURCE_DIR}/Apps/toporoot/CommandLine.cxx")
target_include_directories(fuzz_cli_options PRIVATE "${CMAKE_SOURCE_DIR}/Apps/toporoot")
