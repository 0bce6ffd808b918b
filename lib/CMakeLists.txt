# One library organised by physics; every folder's sources are listed here so a
# reader sees the whole library in one place.
add_library(softpair_lib STATIC
  lattice/fluid.cpp
  boundary/box.cpp
  coupling/immersed_boundary.cpp
  coupling/kernels.cpp
  analysis/critical.cpp
  analysis/critical_summary.cpp
  analysis/curve.cpp
  analysis/duct_flow.cpp
  analysis/duct_migration_summary.cpp
  analysis/duct_pair_summary.cpp
  analysis/fit.cpp
  analysis/migration.cpp
  analysis/outline.cpp
  analysis/pair_claims.cpp
  analysis/oscillation.cpp
  analysis/pair_dynamics.cpp
  analysis/pair_dynamics_summary.cpp
  analysis/pair_approach.cpp
  analysis/pair_map.cpp
  analysis/pair_trajectory.cpp
  analysis/shear_pair.cpp
  analysis/shear_pair_summary.cpp
  analysis/stokes_drag.cpp
  io/checkpoint.cpp
  io/files.cpp
  io/hdf5_series.cpp
  io/snapshots.cpp
  perf/bandwidth.cpp
  perf/bench.cpp
  perf/capsule_bench.cpp
  run/capsule_flow.cpp
  run/run_record.cpp
  run/scene_run.cpp
  run/stop_rule.cpp
  run/slurm.cpp
  run/sweep.cpp
  run/version.cpp
  scene/duct_flow.cpp
  scene/scene.cpp
)
target_include_directories(softpair_lib PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_compile_options(softpair_lib PUBLIC ${SOFTPAIR_FLAGS})
add_dependencies(softpair_lib softpair_git_commit)
target_include_directories(softpair_lib PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(softpair_lib PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen GSL::gsl)
target_include_directories(softpair_lib PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(softpair_lib PUBLIC ${HDF5_C_LIBRARIES})

# The CLI: argument parsing only, everything else is in the library.
add_executable(softpair cli/main.cpp cli/args.cpp)
target_link_libraries(softpair PRIVATE softpair_lib softpair_validation)
set_target_properties(softpair PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_subdirectory(membrane)
target_link_libraries(softpair_lib PUBLIC softpair_membrane)
