# Unit tests mirror lib/: tests/<part>/<unit>_test.cpp tests lib/<part>/<unit>.
include(GoogleTest)
function(softpair_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE softpair_lib GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

softpair_test(analysis_curve_test analysis/curve_test.cpp)
softpair_test(analysis_critical_test analysis/critical_test.cpp)
softpair_test(analysis_shear_pair_test analysis/shear_pair_test.cpp)
softpair_test(analysis_migration_test analysis/migration_test.cpp)
softpair_test(analysis_pair_trajectory_test analysis/pair_trajectory_test.cpp)
softpair_test(analysis_pair_approach_test analysis/pair_approach_test.cpp)
softpair_test(analysis_pair_map_test analysis/pair_map_test.cpp)
softpair_test(analysis_oscillation_test analysis/oscillation_test.cpp)
softpair_test(analysis_pair_dynamics_test analysis/pair_dynamics_test.cpp)
softpair_test(analysis_outline_test analysis/outline_test.cpp)
softpair_test(analysis_pair_claims_test analysis/pair_claims_test.cpp)
softpair_test(analysis_duct_migration_summary_test analysis/duct_migration_summary_test.cpp)
softpair_test(analysis_duct_pair_summary_test analysis/duct_pair_summary_test.cpp)
softpair_test(analysis_stokes_drag_test analysis/stokes_drag_test.cpp)
softpair_test(lattice_collision_test lattice/collision_test.cpp)
softpair_test(lattice_fluid_test lattice/fluid_test.cpp)
softpair_test(boundary_box_test boundary/box_test.cpp)
softpair_test(coupling_kernels_test coupling/kernels_test.cpp)
softpair_test(coupling_immersed_boundary_test coupling/immersed_boundary_test.cpp)
softpair_test(perf_bandwidth_test perf/bandwidth_test.cpp)
softpair_test(perf_bench_test perf/bench_test.cpp)
softpair_test(perf_capsule_bench_test perf/capsule_bench_test.cpp)
softpair_test(io_hdf5_series_test io/hdf5_series_test.cpp)
softpair_test(io_checkpoint_test io/checkpoint_test.cpp)
softpair_test(scene_scene_test scene/scene_test.cpp)
softpair_test(run_capsule_flow_test run/capsule_flow_test.cpp)
softpair_test(run_sweep_test run/sweep_test.cpp)
softpair_test(run_slurm_test run/slurm_test.cpp)
add_subdirectory(membrane)

# The quick validation ladder runs with the unit tests (make test); each rung
# exits non-zero when a case misses its tolerance.
add_test(NAME validate_fluid_quick COMMAND softpair validate fluid --quick --json)
set_tests_properties(validate_fluid_quick PROPERTIES TIMEOUT 900)

# The CLI refuses bad input with a one-line message and exit status 2.
add_test(NAME cli_bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:softpair>)
add_test(NAME validate_membrane COMMAND softpair validate membrane --json)
add_test(NAME validate_capsule_shear_quick COMMAND softpair validate capsule-shear --quick --json)
set_tests_properties(validate_capsule_shear_quick PROPERTIES TIMEOUT 1800)
add_test(NAME validate_shear_pair_quick COMMAND softpair validate shear-pair --quick --json)
add_test(NAME validate_duct_migration_quick COMMAND softpair validate duct-migration --quick --json)
set_tests_properties(validate_shear_pair_quick PROPERTIES TIMEOUT 1800)
# Checkpoint/restart bit-identity, SIGTERM, corrupt checkpoints (issue 4).
add_test(NAME run_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/resume.sh $<TARGET_FILE:softpair>)
set_tests_properties(run_resume PROPERTIES TIMEOUT 600)
add_test(NAME scene_shipped_scenes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene/shipped_scenes.sh $<TARGET_FILE:softpair>
         ${CMAKE_SOURCE_DIR}/data/scenes ${CMAKE_SOURCE_DIR}/reproductions/fig02/scenes
         ${CMAKE_SOURCE_DIR}/reproductions/fig04/scenes ${CMAKE_SOURCE_DIR}/reproductions/fig07/scenes
         ${CMAKE_SOURCE_DIR}/reproductions/fig09/scenes)
# Sweeps (issue 14): reuse, re-run on changed overrides, resume after SIGTERM
# and SIGKILL (bit-identical), failures kept, status file, bad sweep files.
add_test(NAME run_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/sweep.sh $<TARGET_FILE:softpair>)
set_tests_properties(run_sweep PROPERTIES TIMEOUT 300)
# Two runs through a real one-node Slurm cluster: job array, requeue at the
# time limit, bit-identical to a local sweep (issue 18; root, Debian's Slurm).
# The report: claims table from summaries, failures named, committed report current (issue 18).
add_test(NAME paper_report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper/report.sh ${CMAKE_SOURCE_DIR})
add_test(NAME run_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/slurm.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(run_slurm PROPERTIES TIMEOUT 1200)
# The committed Fig. 2 results re-plot through the sweep without running anything.
add_test(NAME run_fig07_tables COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/fig07_tables.sh $<TARGET_FILE:softpair> ${CMAKE_SOURCE_DIR})
add_test(NAME run_fig02_reuse COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/fig02_reuse.sh $<TARGET_FILE:softpair> ${CMAKE_SOURCE_DIR})
add_test(NAME run_failure COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/failure.sh $<TARGET_FILE:softpair>)
add_test(NAME io_xdmf_demo COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/io/xdmf_demo.sh $<TARGET_FILE:softpair>
         ${CMAKE_SOURCE_DIR}/data/scenes/demo_capsule_shear.toml)
# The half box by symmetry against the whole box (issue 14).
add_test(NAME run_half_box COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/half_box.sh $<TARGET_FILE:softpair>)
set_tests_properties(run_half_box PROPERTIES TIMEOUT 300)
# Stop when decided: bit-identical to the unstopped run up to the stop (issue 13).
add_test(NAME run_stop_when COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/stop_when.sh $<TARGET_FILE:softpair>)
add_test(NAME run_extend COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/extend.sh $<TARGET_FILE:softpair>)
set_tests_properties(run_stop_when PROPERTIES TIMEOUT 300)
# The hydrodynamic radius correction shrinks the mesh a run builds (issue 15).
add_test(NAME run_radius_correction COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/radius_correction.sh $<TARGET_FILE:softpair>)
