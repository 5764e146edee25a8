# A host compiled with the other Bullet precision must fail to build, with towsim's message.
add_executable(towsim_precision_mismatch EXCLUDE_FROM_ALL precision_mismatch.cc)
target_link_libraries(towsim_precision_mismatch PRIVATE towsim::engine)
add_test(NAME precision_mismatch_fails_to_build
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target towsim_precision_mismatch)
set_tests_properties(precision_mismatch_fails_to_build PROPERTIES
  PASS_REGULAR_EXPRESSION "towsim was built with (double|single)-precision Bullet")

# The installed package as a host sees it (tests/embed/package_host). Not under the sanitizers:
# a host would have to build with them too.
if(NOT TOWSIM_SANITIZE)
  add_test(NAME package_host COMMAND ${CMAKE_COMMAND}
    -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_check -DCXX=${CMAKE_CXX_COMPILER}
    -DBULLET_PC=${TOWSIM_BULLET_PC} -P ${CMAKE_CURRENT_SOURCE_DIR}/package_check.cmake)
  set_tests_properties(package_host PROPERTIES LABELS package)
endif()
