# Imported targets for towsim's pkg-config dependencies, named in towsim's namespace
# (towsim::bullet, towsim::assimp, towsim::nlopt), used by towsim's own build and by its
# installed package alike. Each is made inside a function, so none of pkg-config's result
# variables (BULLET_LIBRARIES, …) reaches the caller's scope and no PkgConfig:: target is
# defined: a host's own FindBullet or pkg_check_modules results stay as they were.
include_guard(GLOBAL)
find_package(PkgConfig REQUIRED QUIET)

# towsim_pkg_config_target(<target> <pkg-config module> [REQUIRED])
function(towsim_pkg_config_target target module)
  if(TARGET ${target})
    return()
  endif()
  pkg_check_modules(_towsim_pc QUIET ${module})
  if(NOT _towsim_pc_FOUND)
    if("REQUIRED" IN_LIST ARGN)
      message(FATAL_ERROR "towsim: pkg-config module '${module}' not found (for ${target})")
    endif()
    return()
  endif()
  add_library(${target} INTERFACE IMPORTED)
  set_target_properties(${target} PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_towsim_pc_INCLUDE_DIRS}"
    INTERFACE_COMPILE_OPTIONS "${_towsim_pc_CFLAGS_OTHER}"
    INTERFACE_LINK_LIBRARIES "${_towsim_pc_LINK_LIBRARIES}"
    INTERFACE_LINK_OPTIONS "${_towsim_pc_LDFLAGS_OTHER}")
endfunction()
