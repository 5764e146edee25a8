cmake_minimum_required(VERSION 3.25)
project(towsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TOWSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TOWSIM_BUILD_BENCHMARKS "Build tests/bench (Google Benchmark; not run by ctest)" ON)
option(TOWSIM_WERROR "Treat warnings as errors" OFF)
option(TOWSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOWSIM_FUZZ "Build the libFuzzer target tests/fuzz (clang; see scripts/fuzz.sh)" OFF)
if(TOWSIM_SANITIZE)
  # Every target of ours; the system libraries (Bullet, Mesa) stay uninstrumented. UBSan
  # findings abort, so a test that triggers one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are PRIVATE to our targets: this interface target is linked privately.
add_library(towsim_warnings INTERFACE)
target_compile_options(towsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${TOWSIM_WERROR}>:-Werror>)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
# Bullet in double precision. pkg-config carries -DBT_USE_DOUBLE_PRECISION, which becomes a
# PUBLIC definition of towsim::engine, so everything that includes our Bullet-facing headers
# agrees on btScalar. (CMake's FindBullet gives the float build without the definition.)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# NLopt's C++ interface: the derivative-free optimisers of `towsim tune`.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)

add_subdirectory(hydro)
add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(cli)

if(TOWSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
