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
option(TOWSIM_PYTHON "Build the Python module `import towsim` (python/; skipped with a message \
when pybind11 or the Python headers are missing; docs/python.md)" ON)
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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
# Bullet's precision. Double (Debian's bullet-float64) by default; single (Debian's default
# `bullet`) for hosts built on it. pkg-config's flags (-DBT_USE_DOUBLE_PRECISION for double)
# become PUBLIC usage requirements of towsim::engine, with TOWSIM_BULLET_DOUBLE, which
# engine/bullet_precision.h checks against btScalar: a host compiled with the other precision
# fails to build. (CMake's FindBullet gives the float build without any definition.)
set(TOWSIM_BULLET_PRECISION double CACHE STRING "Bullet precision: double or single")
set_property(CACHE TOWSIM_BULLET_PRECISION PROPERTY STRINGS double single)
if(TOWSIM_BULLET_PRECISION STREQUAL "double")
  set(TOWSIM_BULLET_PC bullet-float64)
  set(TOWSIM_BULLET_DOUBLE 1)
elseif(TOWSIM_BULLET_PRECISION STREQUAL "single")
  set(TOWSIM_BULLET_PC bullet)
  set(TOWSIM_BULLET_DOUBLE 0)
else()
  message(FATAL_ERROR "TOWSIM_BULLET_PRECISION must be double or single, got "
                      "'${TOWSIM_BULLET_PRECISION}'")
endif()
include(cmake/towsimDependencies.cmake)
towsim_pkg_config_target(towsim::bullet ${TOWSIM_BULLET_PC} REQUIRED)

# Every header is included as "towsim/<layer>/<file>.h", in towsim's own source as in a host's,
# so that a host's own engine/ or scene/ folder cannot shadow ours. The build tree's
# include/towsim/<layer> are links to the source folders; the installed tree has the headers
# there.
set(TOWSIM_BUILD_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
set(TOWSIM_LAYERS hydro engine scene meshio sim study render cli)
file(MAKE_DIRECTORY ${TOWSIM_BUILD_INCLUDE_DIR}/towsim)
foreach(layer IN LISTS TOWSIM_LAYERS)
  if(NOT IS_SYMLINK ${TOWSIM_BUILD_INCLUDE_DIR}/towsim/${layer})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${layer} ${TOWSIM_BUILD_INCLUDE_DIR}/towsim/${layer}
         SYMBOLIC)
  endif()
endforeach()
# towsim_layer_includes(<target>): the include root of a towsim library target.
function(towsim_layer_includes target)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${TOWSIM_BUILD_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()
include(GNUInstallDirs)

# The layers, each a folder and a target, dependencies pointing down (docs/architecture.md):
#   hydro (Eigen) <- engine (Bullet) <- scene (yaml-cpp), meshio (assimp) <- sim <- study (NLopt)
#   <- render (OSMesa) <- cli (CLI11).
add_subdirectory(hydro)
add_subdirectory(engine)
add_subdirectory(scene)
add_subdirectory(meshio)
add_subdirectory(sim)
add_subdirectory(study)
add_subdirectory(render)
add_subdirectory(cli)

if(TOWSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After tests/: python/ registers its pytest files with ctest (label `python`).
if(TOWSIM_PYTHON)
  add_subdirectory(python)
endif()

# Installation: headers under include/towsim/<layer>/, the libraries, a CMake package and
# pkg-config files. find_package(towsim) gives towsim::hydro and towsim::engine, which need
# Bullet and Eigen only; the components `scene` (scene files, yaml-cpp) and `meshio` (hull
# meshes, assimp) are opted into with find_package(towsim COMPONENTS scene meshio).
include(CMakePackageConfigHelpers)
set(TOWSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/towsim)
install(DIRECTORY hydro engine scene meshio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/towsim
        FILES_MATCHING PATTERN "*.h")
install(TARGETS towsim_hydro towsim_engine EXPORT towsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT towsimTargets NAMESPACE towsim:: DESTINATION ${TOWSIM_CMAKE_DIR})
install(TARGETS towsim_scene EXPORT towsimSceneTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT towsimSceneTargets NAMESPACE towsim:: DESTINATION ${TOWSIM_CMAKE_DIR})
install(TARGETS towsim_meshio EXPORT towsimMeshioTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT towsimMeshioTargets NAMESPACE towsim:: DESTINATION ${TOWSIM_CMAKE_DIR})
install(FILES cmake/towsimDependencies.cmake DESTINATION ${TOWSIM_CMAKE_DIR})
configure_package_config_file(cmake/towsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/towsimConfig.cmake INSTALL_DESTINATION ${TOWSIM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/towsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/towsimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/towsimConfigVersion.cmake
        DESTINATION ${TOWSIM_CMAKE_DIR})
foreach(pc towsim towsim-scene towsim-meshio)
  configure_file(cmake/${pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
