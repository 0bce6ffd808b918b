# Membrane unit tests: tests/membrane/<unit>_test.cpp tests lib/membrane/<unit>.
include(GoogleTest)
foreach(unit mesh elasticity bending volume repulsion capsule mirror)
  add_executable(membrane_${unit}_test ${unit}_test.cpp)
  target_link_libraries(membrane_${unit}_test PRIVATE softpair_membrane GTest::gtest GTest::gtest_main)
  target_compile_options(membrane_${unit}_test PRIVATE ${SOFTPAIR_FLAGS})
  # Test data (OFF files written by the tests) go to the build tree.
  gtest_discover_tests(membrane_${unit}_test DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
