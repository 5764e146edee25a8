find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(towsim_hydro_tests
  hydro/waves_test.cc
  hydro/irregular_waves_test.cc
  hydro/directional_sea_test.cc
  hydro/attitude_test.cc
  hydro/sections_test.cc
  hydro/section_clip_test.cc
  hydro/hydrostatics_test.cc
  hydro/section_radiation_test.cc
  hydro/section_reference.cc
  hydro/tabulated_section_test.cc
  hydro/hull_mesh_test.cc
  hydro/lifting_surface_test.cc
  hydro/strip_body_test.cc
  hydro/strip_body_3d_test.cc
  hydro/catenary_test.cc
  hydro/catenary_shooting_test.cc
  hydro/lumped_cable_test.cc
  hydro/cable_3d_test.cc
  hydro/added_mass_test.cc
  hydro/radiation_memory_test.cc
)
target_link_libraries(towsim_hydro_tests PRIVATE towsim::hydro GTest::gtest_main towsim_warnings)
gtest_discover_tests(towsim_hydro_tests DISCOVERY_TIMEOUT 60)

# The layers above hydro, each folder mirroring its source folder.
add_executable(towsim_engine_tests
  engine/pid_test.cc
  engine/control_test.cc
  sim/control_sim_test.cc
  sim/six_dof_sim_test.cc
  engine/bullet_test.cc
  engine/host_frame_test.cc
  engine/game_host_test.cc
  engine/joint_solver_test.cc
  engine/six_dof_test.cc
  engine/beam_sea_rao_test.cc
  engine/track_autopilot_test.cc
  engine/lumped_cable_action_test.cc
  engine/strip_memory_test.cc
  scene/scene_io_test.cc
  meshio/hull_mesh_io_test.cc
  study/stats_test.cc
  study/run_test.cc
  study/metrics_test.cc
)
target_link_libraries(towsim_engine_tests PRIVATE towsim::study towsim::meshio GTest::gtest_main
                      towsim_warnings)
target_compile_definitions(towsim_engine_tests PRIVATE
  TOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(towsim_engine_tests DISCOVERY_TIMEOUT 60)

# The reference paper's Section 5: full runs, label `reproduction`.
add_executable(towsim_reproduction_tests study/reproduction_test.cc)
target_link_libraries(towsim_reproduction_tests PRIVATE towsim::study GTest::gtest_main
                      towsim_warnings)
target_compile_definitions(towsim_reproduction_tests PRIVATE
  TOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(towsim_reproduction_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS reproduction)

# PID tuning on the reference schedule: tens of full runs, label `tuning`.
add_executable(towsim_tuning_tests study/tuning_test.cc)
target_link_libraries(towsim_tuning_tests PRIVATE towsim::study GTest::gtest_main
                      towsim_warnings)
target_compile_definitions(towsim_tuning_tests PRIVATE TOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(towsim_tuning_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tuning)

# No heap allocation in the step loop. Its own executable: it replaces the global operator
# new/delete, which must not reach the other tests.
add_executable(towsim_alloc_tests perf/alloc_test.cc)
target_link_libraries(towsim_alloc_tests PRIVATE towsim::sim GTest::gtest_main towsim_warnings)
target_compile_definitions(towsim_alloc_tests PRIVATE TOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(towsim_alloc_tests DISCOVERY_TIMEOUT 60)

# Seakeeping: RAOs from time-domain runs against closed forms and a potential-flow table, label
# `seakeeping`.
add_executable(towsim_seakeeping_tests study/rao_test.cc sim/sea_state_test.cc
  study/potential_flow_test.cc study/rao_beam_test.cc
  engine/seakeeping_verification_test.cc)
target_link_libraries(towsim_seakeeping_tests PRIVATE towsim::study towsim::meshio GTest::gtest_main
                      towsim_warnings)
target_compile_definitions(towsim_seakeeping_tests PRIVATE
  TOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(towsim_seakeeping_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS seakeeping)

add_subdirectory(fuzz)
add_subdirectory(embed)

add_test(NAME cli_smoke COMMAND ${CMAKE_COMMAND}
  -DTOWSIM=$<TARGET_FILE:towsim> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_smoke
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_smoke.cmake)

add_subdirectory(render)

if(TOWSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
