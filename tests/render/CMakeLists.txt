# towsim::render: the neutral visual scene and models (no GL), and the OSMesa backend.
add_executable(towsim_render_tests
  visual_scene_test.cc
  models_test.cc
  scene_builder_test.cc
  osmesa_renderer_test.cc
  six_dof_test.cc
)
target_link_libraries(towsim_render_tests PRIVATE towsim::render towsim::study GTest::gtest_main towsim_warnings)
target_compile_definitions(towsim_render_tests PRIVATE TOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(towsim_render_tests DISCOVERY_TIMEOUT 60)

# `towsim render` as a user runs it: snapshots, frames, --from-run, errors.
add_test(NAME render_smoke COMMAND ${CMAKE_COMMAND}
  -DTOWSIM=$<TARGET_FILE:towsim> -DSRC=${PROJECT_SOURCE_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render_smoke
  -P ${CMAKE_CURRENT_SOURCE_DIR}/render_smoke.cmake)

# Ctrl-C (SIGINT to the process group) during `towsim render --video`: exit 130, and the video is
# finished by ffmpeg and decodes, or removed. A few seconds; skipped without ffmpeg/ffprobe.
add_test(NAME render_interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_interrupt.sh
  $<TARGET_FILE:towsim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/render_interrupt)
set_tests_properties(render_interrupt PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
