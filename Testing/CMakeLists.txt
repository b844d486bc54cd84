add_subdirectory(Cxx)
add_subdirectory(Python)

# Core's layering, read from the sources: no VTK or ITK, each stage folder
# including only the stages it builds on, installed headers self-contained.
add_test(NAME source.layers
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/check_layers.py")

# A test that configures, builds and tests the project again, core only, in
# build/<folder> with the extra CMake options given, so that one `ctest` run
# covers the nested build too.
function(toporoot_nested_build_test name folder)
  set(_launcher "")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(_launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
  endif()
  add_test(NAME ${name}
    COMMAND "${CMAKE_CTEST_COMMAND}"
      --build-and-test "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/${folder}"
      --build-generator "${CMAKE_GENERATOR}"
      --build-noclean
      --build-options
        -DTOPOROOT_CORE_ONLY=ON
        -DCMAKE_BUILD_TYPE=RelWithDebInfo
        ${ARGN}
        ${_launcher}
      --test-command "${CMAKE_CTEST_COMMAND}" --output-on-failure -j2)
  set_tests_properties(${name} PROPERTIES TIMEOUT 1800)
endfunction()

# The core tests again, built with ASan + UBSan. Core only: it stays quick.
if(TOPOROOT_SANITIZER_TESTS)
  set(_sanitize "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
  toporoot_nested_build_test(core.sanitizers sanitizers
    "-DCMAKE_CXX_FLAGS=${_sanitize}"
    "-DCMAKE_EXE_LINKER_FLAGS=${_sanitize}")
endif()

# The libFuzzer targets (Testing/Fuzz) in a nested clang build with ASan and
# UBSan, each run briefly on its seed corpus. Needs clang with its runtime
# (Debian: clang, libclang-rt-14-dev; scripts/setup.sh installs them).
find_program(TOPOROOT_CLANGXX NAMES clang++-14 clang++)
find_program(TOPOROOT_CLANG NAMES clang-14 clang)
if(TOPOROOT_CLANGXX AND TOPOROOT_CLANG)
  set(_fuzz "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g")
  toporoot_nested_build_test(fuzz.targets fuzz
    -DTOPOROOT_FUZZ=ON
    "-DCMAKE_CXX_COMPILER=${TOPOROOT_CLANGXX}"
    "-DCMAKE_C_COMPILER=${TOPOROOT_CLANG}"
    "-DCMAKE_CXX_FLAGS=${_fuzz}"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
else()
  message(STATUS "clang not found: no fuzz test (scripts/setup.sh installs it)")
endif()

# Embedding: install, then build Examples/Cxx on its own against the prefix.
if(TOPOROOT_USE_PARAVIEW)
  add_test(NAME install.embedding
    COMMAND "${CMAKE_COMMAND}" -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_SOURCE_DIR}
      -DWORK=${CMAKE_BINARY_DIR}/embedding -DGENERATOR=${CMAKE_GENERATOR}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/EmbeddingTest.cmake")
  set_tests_properties(install.embedding PROPERTIES TIMEOUT 900)
endif()
