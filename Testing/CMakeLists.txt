add_subdirectory(Cxx)
add_subdirectory(Python)

# The core tests again, built with ASan + UBSan in a nested build, so one
# `ctest` run covers both. Core only: it stays quick.
if(TOPOROOT_SANITIZER_TESTS)
  set(_sanitize "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
  set(_launcher "")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(_launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
  endif()
  add_test(NAME core.sanitizers
    COMMAND "${CMAKE_CTEST_COMMAND}"
      --build-and-test "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/sanitizers"
      --build-generator "${CMAKE_GENERATOR}"
      --build-noclean
      --build-options
        -DTOPOROOT_CORE_ONLY=ON
        -DCMAKE_BUILD_TYPE=RelWithDebInfo
        "-DCMAKE_CXX_FLAGS=${_sanitize}"
        "-DCMAKE_EXE_LINKER_FLAGS=${_sanitize}"
        ${_launcher}
      --test-command "${CMAKE_CTEST_COMMAND}" --output-on-failure -j2)
  set_tests_properties(core.sanitizers PROPERTIES TIMEOUT 1800)
endif()

# The libFuzzer targets (Testing/Fuzz) in a nested clang build with ASan and
# UBSan, each run briefly on its seed corpus. Needs clang with its runtime
# (Debian: clang, libclang-rt-14-dev; scripts/setup.sh installs them).
find_program(TOPOROOT_CLANGXX NAMES clang++-14 clang++)
find_program(TOPOROOT_CLANG NAMES clang-14 clang)
if(TOPOROOT_CLANGXX AND TOPOROOT_CLANG)
  set(_fuzz "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g")
  add_test(NAME fuzz.targets
    COMMAND "${CMAKE_CTEST_COMMAND}"
      --build-and-test "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/fuzz"
      --build-generator "${CMAKE_GENERATOR}"
      --build-noclean
      --build-options
        -DTOPOROOT_CORE_ONLY=ON
        -DTOPOROOT_FUZZ=ON
        -DCMAKE_BUILD_TYPE=RelWithDebInfo
        "-DCMAKE_CXX_COMPILER=${TOPOROOT_CLANGXX}"
        "-DCMAKE_C_COMPILER=${TOPOROOT_CLANG}"
        "-DCMAKE_CXX_FLAGS=${_fuzz}"
        "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
        ${_launcher}
      --test-command "${CMAKE_CTEST_COMMAND}" --output-on-failure -j2)
  set_tests_properties(fuzz.targets PROPERTIES TIMEOUT 1800)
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
