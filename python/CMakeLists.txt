# The Python module `import towsim` (docs/python.md): two pybind11 extensions and the pure-Python
# package around them.
#   towsim._core    scenes, runs, stepping, the catenary, RAOs, run metrics (no OSMesa)
#   towsim._render  the off-screen renderer, imported only when something renders
# The build tree's python/ folder is a ready package: PYTHONPATH=<build>/python. `cmake --install`
# puts it under TOWSIM_PYTHON_INSTALL_DIR (relative to CMAKE_INSTALL_PREFIX unless absolute):
# /usr/local/lib/python3.11/dist-packages on Debian 12, where /usr/bin/python3 looks.

# The interpreter: Debian's /usr/bin/python3 (with python3-numpy, python3-pandas, python3-pytest)
# when there is one, rather than whichever python3 is first on PATH. Found before pybind11, so
# pybind11 uses CMake's FindPython3 for it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of towsim's module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "towsim: the Python module is not built (needs Python 3 development files and "
                 "pybind11: Debian's python3-dev pybind11-dev; or -DTOWSIM_PYTHON=OFF)")
  return()
endif()
message(STATUS "towsim: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# Debian's /usr/bin/python3 reads /usr/local/lib/python3.X/dist-packages (its sys.path; the
# version-less /usr/lib/python3/dist-packages is for Debian's own packages, under /usr).
set(TOWSIM_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE PATH
    "Where cmake --install puts the towsim package (relative to CMAKE_INSTALL_PREFIX unless absolute)")

# The static libraries go into shared extension modules, so they are compiled position
# independent; -fno-semantic-interposition keeps the code the compiler makes for the executables
# (calls inside a library stay direct and inlinable, as under Debian's default -fPIE).
foreach(lib towsim_hydro towsim_engine towsim_scene towsim_meshio towsim_sim towsim_study
            towsim_render_scene towsim_render)
  set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

set(TOWSIM_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/towsim)
file(MAKE_DIRECTORY ${TOWSIM_PYTHON_PACKAGE_DIR})

# NO_EXTRAS: no LTO (its serial-LTRANS notes are the only output of an otherwise clean build).
pybind11_add_module(towsim_python_core MODULE NO_EXTRAS src/core_module.cc)
set_target_properties(towsim_python_core PROPERTIES OUTPUT_NAME _core CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${TOWSIM_PYTHON_PACKAGE_DIR})
target_link_libraries(towsim_python_core PRIVATE towsim::study towsim_warnings)

pybind11_add_module(towsim_python_render MODULE NO_EXTRAS src/render_module.cc)
set_target_properties(towsim_python_render PROPERTIES OUTPUT_NAME _render
                      CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${TOWSIM_PYTHON_PACKAGE_DIR})
target_link_libraries(towsim_python_render PRIVATE towsim::render towsim_warnings)

# The pure-Python files, linked into the build tree's package (edits show without a build).
file(GLOB TOWSIM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/towsim/*.py)
foreach(src IN LISTS TOWSIM_PYTHON_SOURCES)
  get_filename_component(name ${src} NAME)
  if(NOT IS_SYMLINK ${TOWSIM_PYTHON_PACKAGE_DIR}/${name})
    file(CREATE_LINK ${src} ${TOWSIM_PYTHON_PACKAGE_DIR}/${name} SYMBOLIC)
  endif()
endforeach()
add_custom_target(towsim_python ALL DEPENDS towsim_python_core towsim_python_render)

install(TARGETS towsim_python_core towsim_python_render
        LIBRARY DESTINATION ${TOWSIM_PYTHON_INSTALL_DIR}/towsim)
install(FILES ${TOWSIM_PYTHON_SOURCES} DESTINATION ${TOWSIM_PYTHON_INSTALL_DIR}/towsim)

# pytest, one ctest test per file (label `python`), against the build tree's package.
if(TOWSIM_BUILD_TESTS)
  file(GLOB TOWSIM_PYTHON_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test IN LISTS TOWSIM_PYTHON_TESTS)
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};TOWSIM_CLI=$<TARGET_FILE:towsim>;TOWSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
