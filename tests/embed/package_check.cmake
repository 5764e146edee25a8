# ctest package_host: installs this build into a scratch prefix, then configures, builds and runs
# tests/embed/package_host against it (its CMakeLists checks the package's link interface and
# scope), and checks that towsim.pc requires Eigen and Bullet only.
#   cmake -DBUILD=<build dir> -DSRC=<source dir> -DWORK=<scratch> -DCXX=<compiler>
#         -DBULLET_PC=<bullet pkg-config module> -P package_check.cmake
foreach(var BUILD SRC WORK CXX BULLET_PC)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "package_check.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} -S ${SRC}/tests/embed/package_host -B ${WORK}/host
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${WORK}/prefix)
message(STATUS "${out}")
run(${CMAKE_COMMAND} --build ${WORK}/host)
run(${WORK}/host/package_host)
message(STATUS "${out}")
set(ENV{PKG_CONFIG_PATH} ${WORK}/prefix/lib/pkgconfig)
run(pkg-config --print-requires towsim)
string(REPLACE "\n" " " requires "${out}")
string(STRIP "${requires}" requires)
if(NOT requires STREQUAL "eigen3 ${BULLET_PC}")
  message(FATAL_ERROR "towsim.pc requires '${requires}', not Eigen and Bullet only")
endif()
message(STATUS "towsim.pc requires: ${requires}")
