# libFuzzer targets of every input the project parses: without VTK, the
# TopoRoot PLY skeleton and annotations (through the architecture stage),
# the image header checks that guard ITK, VTK and libpng, the XML nesting
# scan, CSV, strict numbers and command-line options; with VTK and ITK
# (TOPOROOT_FUZZ_CLI), the command line's image, skeleton, RSML and table
# inputs. Built in a nested clang build (TOPOROOT_FUZZ) with ASan and UBSan;
# each target runs TOPOROOT_FUZZ_SECONDS on its seed corpus
# (Testing/Fuzz/corpus/<name>) as a ctest test. Benchmarks/fuzz.sh runs them
# longer.
set(TOPOROOT_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs as a test")
set(_targets ply image_headers xml_nesting csv numbers cli_options)
foreach(_name IN LISTS _targets)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE toporoot::Core)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
endforeach()
# With TOPOROOT_FUZZ_CLI, the command line itself, in-process (FuzzCommandLine.h):
# its image, skeleton, RSML and table inputs through the VTK, ITK and libpng
# readers it calls. Only our own code is instrumented for coverage; a crash
# or abort inside those libraries is caught all the same.
if(TARGET toporoot_cli)
  foreach(_name IN ITEMS cli_images cli_hierarchy cli_merge)
    add_executable(fuzz_${_name} fuzz_${_name}.cpp)
    target_link_libraries(fuzz_${_name} PRIVATE toporoot_cli)
    target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
    list(APPEND _targets ${_name})
  endforeach()
endif()
set(_seeds_cli_images image_headers)
foreach(_name IN LISTS _targets)
  set(_corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus-${_name}")
  set(_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_name}")
  foreach(_more IN LISTS _seeds_${_name})
    list(APPEND _seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_more}")
  endforeach()
  # Found inputs go to a scratch corpus; the seeds in the source tree stay.
  # Their output is closed (-close_fd_mask): the CLI targets print tables.
  add_test(NAME fuzz.${_name}
    COMMAND "${CMAKE_COMMAND}" -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
      $<TARGET_FILE:fuzz_${_name}> -max_total_time=${TOPOROOT_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10
      -max_len=65536 -print_final_stats=1 -close_fd_mask=1 "${_corpus}" ${_seeds})
  set_tests_properties(fuzz.${_name} PROPERTIES TIMEOUT 900)
  file(MAKE_DIRECTORY "${_corpus}")
endforeach()

# The command line's parser is the CLI's own file, which needs nothing else.
target_sources(fuzz_cli_options PRIVATE "${CMAKE_SOURCE_DIR}/Apps/toporoot/CommandLine.cxx")
target_include_directories(fuzz_cli_options PRIVATE "${CMAKE_SOURCE_DIR}/Apps/toporoot")
