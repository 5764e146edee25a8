# A host project against towsim's installed package, checking what the package promises a host:
#  - find_package(towsim) leaves the host's own variables and targets alone (a host's FindBullet
#    results, PkgConfig:: targets);
#  - the link interface of towsim::engine names Bullet and Eigen only: no yaml-cpp, NLopt or
#    assimp, nor anything else;
#  - towsim's headers, included as towsim/<layer>/..., cannot be shadowed by the host's own
#    engine/scene.h (this folder has one).
# Configured and built by tests/embed/package_check.cmake and scripts/test-embedding.sh.
cmake_minimum_required(VERSION 3.25)
project(towsim_package_host LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The host's own Bullet results, as its FindBullet or pkg_check_modules(BULLET …) left them.
set(BULLET_LIBRARIES "host-bullet-libraries")
set(BULLET_INCLUDE_DIRS "host-bullet-includes")
set(BULLET_FOUND "host-bullet-found")
find_package(towsim 0.1 REQUIRED)
foreach(var BULLET_LIBRARIES BULLET_INCLUDE_DIRS BULLET_FOUND)
  if(NOT ${var} MATCHES "^host-bullet-")
    message(FATAL_ERROR "find_package(towsim) changed the host's ${var} to '${${var}}'")
  endif()
endforeach()
foreach(target PkgConfig::BULLET PkgConfig::NLOPT PkgConfig::ASSIMP PkgConfig::_towsim_pc)
  if(TARGET ${target})
    message(FATAL_ERROR "find_package(towsim) defined ${target} in the host's scope")
  endif()
endforeach()

# Every library towsim::engine brings, recursively: towsim's own targets, Eigen, and Bullet's
# libraries (by path), nothing else.
set(seen "")
set(pending towsim::engine)
while(pending)
  list(POP_FRONT pending item)
  if(item IN_LIST seen)
    continue()
  endif()
  list(APPEND seen ${item})
  if(TARGET ${item})
    get_target_property(libs ${item} INTERFACE_LINK_LIBRARIES)
    if(libs)
      foreach(lib IN LISTS libs)
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
        list(APPEND pending ${lib})
      endforeach()
    endif()
  elseif(NOT item MATCHES "/lib(Bullet[A-Za-z]*|LinearMath)([-_](float64|double))?\\.(so|a)$")
    message(FATAL_ERROR "towsim::engine's link interface names '${item}': only Bullet and "
                        "Eigen belong there")
  endif()
endwhile()
foreach(item IN LISTS seen)
  if(TARGET ${item} AND NOT item MATCHES "^(towsim::(engine|hydro|bullet)|Eigen3::Eigen)$")
    message(FATAL_ERROR "towsim::engine's link interface names the target '${item}'")
  endif()
endforeach()
message(STATUS "towsim::engine links: ${seen}")

add_executable(package_host main.cc)
target_include_directories(package_host PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(package_host PRIVATE towsim::engine)
