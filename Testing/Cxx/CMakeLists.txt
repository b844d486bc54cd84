# GoogleTest suites of the core library (no VTK). They also run in a second
# build with AddressSanitizer and UndefinedBehaviorSanitizer (see Testing/).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(TopoRootCoreTests
  TestBettiNumbers.cpp
  TestCurveSkeleton.cpp
  TestFileSeries.cpp
  TestHierarchyEdits.cpp
  TestHostileInput.cpp
  TestLabellingSolver.cpp
  TestNestedSimplification.cpp
  TestRootArchitecture.cpp
  TestRootIdentity.cpp
  TestRootWhorls.cpp
  TestSimplification.cpp
  TestSimplePoint.cpp
  TestSyntheticRoots.cpp
  TestVoxelStorage.cpp)
target_link_libraries(TopoRootCoreTests PRIVATE toporoot::Core GTest::gtest_main)
toporoot_use_popcnt(TopoRootCoreTests)
gtest_discover_tests(TopoRootCoreTests
  TEST_PREFIX "core."
  DISCOVERY_TIMEOUT 120
  PROPERTIES TIMEOUT 600)
