cmake_minimum_required(VERSION 3.20)
# C is enabled because CMake's FindHDF5 probes with the C compiler.
project(SoftPair VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The fluid kernel is memory-bound; -march=native lets GCC use the machine's
# vector width. Results are bit-identical for any thread count of one build,
# not across builds for different machines.
option(SOFTPAIR_NATIVE "Optimise for the build machine (-march=native)" ON)
set(SOFTPAIR_FLAGS -O3 -Wall -Wextra -Wno-unknown-pragmas)
if(SOFTPAIR_NATIVE)
  list(APPEND SOFTPAIR_FLAGS -march=native)
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GTest REQUIRED)

# The commit every output records (provenance), refreshed at each build.
add_custom_target(softpair_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/git_commit.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_commit.hpp)

add_subdirectory(lib)
add_subdirectory(validation)

enable_testing()
add_subdirectory(tests)
