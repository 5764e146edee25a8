# A host compiled with the other Bullet precision must fail to build, with towsim's message.
add_executable(towsim_precision_mismatch EXCLUDE_FROM_ALL precision_mismatch.cc)
target_link_libraries(towsim_precision_mismatch PRIVATE towsim::engine)
add_test(NAME precision_mismatch_fails_to_build
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target towsim_precision_mismatch)
set_tests_properties(precision_mismatch_fails_to_build PROPERTIES
  PASS_REGULAR_EXPRESSION "towsim was built with (double|single)-precision Bullet")
